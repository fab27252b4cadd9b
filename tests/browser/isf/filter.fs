/*{
  "DESCRIPTION": "marchlab's test filter: an image input read with each of ISF's image functions, past its edges too",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "CATEGORIES": ["Filter"],
  "INPUTS": [
    { "NAME": "inputImage", "TYPE": "image" },
    { "NAME": "amount", "TYPE": "float", "DEFAULT": 0.4, "MIN": 0.0, "MAX": 1.0 }
  ]
}*/

void main() {
    vec4 here = IMG_THIS_PIXEL(inputImage);
    vec4 same = IMG_THIS_NORM_PIXEL(inputImage);
    // Arguments are plain names: the reference renderer expands these functions with a
    // regular expression that ends an argument at its first comma or parenthesis.
    // Three texels to the right: past the right edge near it (clamped, as ISF's are).
    vec2 toRight = isf_FragNormCoord + vec2(3.0 / RENDERSIZE.x, 0.0);
    vec4 right = IMG_NORM_PIXEL(inputImage, toRight);
    // Two rows down, in pixels: past the bottom edge near it.
    vec2 down = gl_FragCoord.xy - vec2(0.0, 2.0);
    vec4 below = IMG_PIXEL(inputImage, down);
    vec3 c = mix(here.rgb, 1.0 - right.gbr, amount) * 0.5 + below.rgb * 0.25 + same.bgr * 0.25;
    gl_FragColor = vec4(c, 1.0);
}
