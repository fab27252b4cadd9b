// marchlab's test of the VS Code Shader Toy extension's directives: a buffer pass in its own
// file (run before the image, so the image reads this frame's), read between its texels
// with the nearest filter its settings ask for.
#iChannel0 "file://./trail.glsl"
#iChannel0::MagFilter "Nearest"
#iChannel0::MinFilter "Nearest"
#StrictCompatibility

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / iResolution.xy;
    vec4 sharp = texture(iChannel0, uv * 0.37 + 0.1);
    fragColor = vec4(sharp.rgb, 1.0);
}
