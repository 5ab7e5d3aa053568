// tool: glslcanvas; time: 2
// Value noise fBm with a polynomial hash (no sine), as shaders that must agree across GPUs use.
#ifdef GL_ES
precision highp float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

#define OCTAVES 4

float hash(vec2 p) {
    vec3 p3 = fract(vec3(p.xyx) * 0.1031);
    p3 += dot(p3, p3.yzx + 33.33);
    return fract((p3.x + p3.y) * p3.z);
}

float noise(vec2 st) {
    vec2 i = floor(st), f = fract(st);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

float fbm(vec2 st) {
    float value = 0.0, amplitude = 0.5;
    for (int i = 0; i < OCTAVES; i++) {
        value += amplitude * noise(st);
        st *= 2.0;
        amplitude *= 0.5;
    }
    return value;
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.y;
    float v = fbm(st * 3.0 + vec2(u_time * 0.1, 0.0));
    gl_FragColor = vec4(mix(vec3(0.1, 0.2, 0.4), vec3(0.9, 0.9, 1.0), v), 1.0);
}
