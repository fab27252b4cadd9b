/*{
  "DESCRIPTION": "marchlab's test of a PERSISTENT target: each frame blends half of the last frame's trail (8 bits a channel, rounded as WebGL rounds) with a moving pattern; the output shows the trail",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "INPUTS": [],
  "PASSES": [
    { "TARGET": "trail", "PERSISTENT": true },
    {}
  ]
}*/

void main() {
    vec4 last = IMG_THIS_PIXEL(trail);
    if (PASSINDEX == 0) {
        vec2 uv = isf_FragNormCoord;
        float wave = 0.5 + 0.5 * sin(uv.x * 17.0 + uv.y * 5.0 + TIME * 2.0);
        vec3 now = vec3(wave, fract(uv.y * 3.0 + TIME), 1.0 - wave);
        gl_FragColor = vec4(mix(last.rgb, now, 0.5), 1.0);
    } else {
        gl_FragColor = vec4(last.rgb, 1.0);
    }
}
