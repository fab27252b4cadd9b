// marchlab's test of glslCanvas's textures: two pictures named in the comment after their
// samplers (beside this file), one 7x5 (clamped: not a power of two) and one 4x4
// (repeating), each read past its edges and between its texels, with its
// u_texNResolution.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;
uniform sampler2D u_tex0; // textures_odd.png
uniform vec2 u_tex0Resolution;
uniform sampler2D u_tex1; // textures_square.png
uniform vec2 u_tex1Resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    vec4 odd = texture2D(u_tex0, st * 1.4 - 0.2);
    vec4 square = texture2D(u_tex1, st * 2.7 + vec2(0.1 * sin(u_time), 0.0));
    gl_FragColor = vec4(odd.r, square.g, 0.5 * (odd.b + square.b) + u_tex0Resolution.x / 255.0 - u_tex1Resolution.y / 255.0, 1.0);
}
