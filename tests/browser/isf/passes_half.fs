/*{
  "DESCRIPTION": "marchlab's test of ISF passes: a first pass into a target of a third of the output's height and half its width (RENDERSIZE and PASSINDEX are the pass's), the output reading it between its texels with IMG_NORM_PIXEL and its size with IMG_SIZE",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "INPUTS": [
    { "NAME": "split", "TYPE": "float", "DEFAULT": 2.0, "MIN": 1.0, "MAX": 4.0 }
  ],
  "PASSES": [
    { "TARGET": "small", "WIDTH": "$WIDTH/$split", "HEIGHT": "floor($HEIGHT/3)" },
    {}
  ]
}*/

void main() {
    if (PASSINDEX == 0) {
        // Stripes a texel wide: the output, reading between them, blends neighbours.
        vec2 texel = floor(gl_FragCoord.xy);
        float stripe = mod(texel.x + texel.y, 2.0);
        gl_FragColor = vec4(stripe, isf_FragNormCoord.x, RENDERSIZE.y / 255.0, 1.0);
    } else {
        vec4 h = IMG_NORM_PIXEL(small, isf_FragNormCoord * 0.9 + 0.05);
        vec2 size = IMG_SIZE(small);
        gl_FragColor = vec4(h.r, h.g * 0.5 + 0.5 * sin(TIME), size.x / 255.0 + h.b, 1.0);
    }
}
