// The Book of Shaders' antialiasing (its 09/lines-thin and dots-zoom): an `#extension` line
// where the file has it, after comments and inside an `#ifdef`, and `dFdx`/`dFdy`, which
// GLSL ES 1.00 has only through OES_standard_derivatives (glslCanvas enables it). marchlab
// puts declarations of its own before the file, so the line must move above them; the
// `#else` branch is a different picture, so a host without the extension shows it.
#ifdef GL_OES_standard_derivatives
#extension GL_OES_standard_derivatives : enable
#endif

#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

float aastep(float threshold, float value) {
#ifdef GL_OES_standard_derivatives
    float afwidth = length(vec2(dFdx(value), dFdy(value))) * 0.70710678118654757;
    return smoothstep(threshold - afwidth, threshold + afwidth, value);
#else
    return 0.25 * step(threshold, value);
#endif
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    float rings = length(st - 0.5) * 12.0 + u_time;
    float v = aastep(0.5, fract(rings));
    gl_FragColor = vec4(v, fract(st.x * 3.0), 0.5 + 0.5 * sin(rings), 1.0);
}
