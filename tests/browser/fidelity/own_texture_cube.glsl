// GLSL ES 3.00 has no textureCube: a pass may name a function of its own so (WebGL2
// compiles it; a desktop driver's ES front end still knows the ES 1.00 built-in).
vec4 textureCube(vec2 p) {
    return vec4(fract(p * 3.0), 0.25, 1.0);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = textureCube(fragCoord / iResolution.xy);
}
