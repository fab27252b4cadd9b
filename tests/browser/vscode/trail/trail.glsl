// The buffer: half of its last frame ("self") blended with a moving pattern, cells a few
// pixels wide so the filters differ.
#iChannel0 "self"

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec4 last = texelFetch(iChannel0, ivec2(fragCoord), 0);
    vec2 cell = floor(fragCoord / 3.0);
    float checker = mod(cell.x + cell.y, 2.0);
    vec3 now = vec3(checker, fract(fragCoord.x * 0.07 + iTime), 0.5 + 0.5 * sin(float(iFrame) + fragCoord.y * 0.3));
    fragColor = vec4(mix(last.rgb, now, 0.5), 1.0);
}
