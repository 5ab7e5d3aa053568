#version 300 es
// tool: glslcanvas; time: 0.75; mouse: 20,12
// GLSL ES 3.00 as glslCanvas also takes it: an `out` colour, and the mouse.
precision highp float;
uniform vec2 u_resolution;
uniform vec2 u_mouse;
uniform float u_time;
out vec4 fragColor;

#if __VERSION__ >= 300
#define LIGHT(d) exp(-(d) * 8.0)
#else
#define LIGHT(d) 0.0
#endif

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    vec2 m = u_mouse / u_resolution;
    float glow = LIGHT(distance(st, m));
    fragColor = vec4(st.x, st.y * 0.5 + 0.25 * sin(u_time), glow, 1.0);
}
