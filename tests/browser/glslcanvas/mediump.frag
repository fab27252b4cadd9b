// The Book's usual `precision mediump float` (and ES 1.00's default mediump int in a
// fragment shader), where the precision shows: texel-centre reads of a 7x5 picture, a
// product of large numbers and an int loop counting past mediump's 2^10 steps.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;
uniform sampler2D u_tex0; // textures_odd.png
uniform vec2 u_tex0Resolution;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    vec2 texel = floor(st * u_tex0Resolution * 3.0) / 3.0;
    vec3 pic = texture2D(u_tex0, (texel + 0.5) / u_tex0Resolution).rgb;
    float big = fract(gl_FragCoord.x * 123.4567 + gl_FragCoord.y * 0.3731 + u_time);
    int n = 0;
    for (int i = 0; i < 3000; i++) {
        n += int(st.x * 3.0);
    }
    float m = float(n) / 6000.0;
    gl_FragColor = vec4(pic.r, mix(pic.g, big, 0.5), m, 1.0);
}
