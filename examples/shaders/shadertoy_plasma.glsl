// tool: shadertoy; time: 3.5
// A plasma in Shadertoy's form: mainImage, iResolution and iTime used undeclared.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    float t = iTime * 0.5;
    float v = sin(uv.x * 3.0 + t) + sin(uv.y * 4.0 - t) + sin((uv.x + uv.y) * 2.0 + t * 1.3)
            + sin(length(uv) * 5.0 - t * 2.0);
    vec3 col = 0.5 + 0.5 * cos(vec3(0.0, 2.0, 4.0) + v * 1.5);
    fragColor = vec4(col, 1.0);
}
