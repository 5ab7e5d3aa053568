// tool: glslcanvas; time: 1; textures: u_tex0=../exemplars/bricks.png
// An image in The Book of Shaders' way: glslCanvas's u_tex0, read with GLSL ES 1.00's
// texture2D, scrolled with time and rippled.
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_tex0;
uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st.y += 0.02 * sin(st.x * 12.0);
    vec2 uv = st * vec2(1.5, 1.0) + vec2(0.1 * u_time, 0.0);
    vec4 color = texture2D(u_tex0, uv);
    gl_FragColor = vec4(color.rgb, 1.0);
}
