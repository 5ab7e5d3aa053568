// tool: glslcanvas; time: 1.25
#ifdef GL_ES
precision mediump float;
#endif

#define PI 3.14159265358979323846
#define TILES 4.0

uniform vec2 u_resolution;
uniform float u_time;

vec2 rotate2D(vec2 _st, float _angle) {
    _st -= 0.5;
    _st = mat2(cos(_angle), -sin(_angle), sin(_angle), cos(_angle)) * _st;
    _st += 0.5;
    return _st;
}

vec2 tile(vec2 _st, float _zoom) {
    _st *= _zoom;
    return fract(_st);
}

float stripes(vec2 st, float width) {
    return step(st.x, width) + step(1.0 - width, st.x);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st.x *= u_resolution.x / u_resolution.y;
    vec2 cell = floor(st * TILES);
    st = tile(st, TILES);
    st = rotate2D(st, PI * 0.25 * (mod(cell.x + cell.y, 2.0) * 2.0 - 1.0) + u_time * 0.1);
    float d = length(st - 0.5);
    vec3 color = vec3(stripes(st, 0.2)) * vec3(0.9, 0.3, 0.2) + vec3(smoothstep(0.3, 0.28, d)) * 0.5;
    gl_FragColor = vec4(color, 1.0);
}
