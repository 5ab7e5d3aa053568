// tool: shadertoy; time: 1
// Rings and rays around the centre: atan, mod, smoothstep and a loop.
#define RINGS 6
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = (fragCoord - 0.5 * iResolution.xy) / iResolution.y;
    float r = length(p), a = atan(p.y, p.x);
    float rings = 0.0;
    for (int i = 1; i <= RINGS; i++) {
        float radius = float(i) / float(RINGS) * 0.5;
        rings += smoothstep(0.012, 0.0, abs(r - radius));
    }
    float rays = smoothstep(0.4, 0.5, abs(mod(a * 8.0 / 6.2831853 + iTime * 0.2, 1.0) - 0.5) * 2.0);
    vec3 col = mix(vec3(0.05, 0.05, 0.1), vec3(0.9, 0.7, 0.3), clamp(rings + 0.3 * rays, 0.0, 1.0));
    fragColor = vec4(col, 1.0);
}
