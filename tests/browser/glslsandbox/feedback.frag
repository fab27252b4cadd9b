// marchlab's test of GLSL Sandbox's backbuffer: the last frame (8 bits a channel, read at
// texel centres and between them with the nearest filter, clamped at the edges), shifted
// and blended with a moving pattern.
precision mediump float;
uniform float time;
uniform vec2 resolution;
uniform sampler2D backbuffer;

void main() {
    vec2 uv = gl_FragCoord.xy / resolution;
    vec4 last = texture2D(backbuffer, uv + vec2(1.3, -0.6) / resolution);
    float wave = 0.5 + 0.5 * sin(uv.x * 13.0 + uv.y * 7.0 + time * 3.0);
    vec3 now = vec3(wave, fract(uv.y * 4.0 - time), 1.0 - wave);
    gl_FragColor = vec4(mix(last.rgb, now, 0.45), 1.0);
}
