// tool: glslcanvas; time: 0.5
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

float circle(in vec2 st, in float radius) {
    vec2 dist = st - vec2(0.5);
    return 1.0 - smoothstep(radius - (radius * 0.01), radius + (radius * 0.01), dot(dist, dist) * 4.0);
}

float box(in vec2 st, in vec2 size) {
    size = vec2(0.5) - size * 0.5;
    vec2 uv = smoothstep(size, size + vec2(0.001), st);
    uv *= smoothstep(size, size + vec2(0.001), vec2(1.0) - st);
    return uv.x * uv.y;
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    vec3 color = vec3(circle(st, 0.9)) * vec3(0.2, 0.6, 0.9);
    color = mix(color, vec3(1.0, 0.8, 0.1), box(st - vec2(0.15 * sin(u_time), 0.0), vec2(0.25)));
    gl_FragColor = vec4(color, 1.0);
}
