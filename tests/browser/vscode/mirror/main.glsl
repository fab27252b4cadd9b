// marchlab's test of an image pass reading itself ("self": its own last frame), which
// Shadertoy's image pass cannot: the extension renders it into a buffer and shows that.
#iChannel0 "self"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    vec4 last = texture(iChannel0, vec2(1.0 - uv.x, uv.y));
    float ring = 0.5 + 0.5 * sin(length(uv - 0.5) * 30.0 - iTime * 4.0);
    fragColor = vec4(mix(last.rgb, vec3(ring, uv), 0.4), 1.0);
}
