// tool: shadertoy; time: 2; textures: iChannel0=../exemplars/pink_marble.png:mirror
// An image through Shadertoy's iChannel0: a swirl around the centre, the image mirrored at its
// edges, and a vignette.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    vec2 p = uv - 0.5;
    float r = length(p);
    float a = atan(p.y, p.x) + (0.6 - r) * 1.5 * sin(iTime * 0.5);
    vec2 q = 0.5 + r * vec2(cos(a), sin(a)) * 1.2;
    vec3 col = texture(iChannel0, q).rgb * (1.0 - 0.8 * r * r);
    fragColor = vec4(col, 1.0);
}
