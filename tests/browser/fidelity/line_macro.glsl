// __LINE__ counts from the pass's first line as Shadertoy compiles it: the host's lines
// before the pass are part of the count.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    float l = float(__LINE__);
    fragColor = vec4(fract(l / 7.0), fract(l / 13.0), fract(l / 29.0), 1.0);
}
