/*{
  "DESCRIPTION": "marchlab's test of an IMPORTED image beside the file (imported_picture.png, 7x5: its size through IMG_SIZE, its texels through IMG_NORM_PIXEL and IMG_PIXEL)",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "INPUTS": [],
  "IMPORTED": { "picture": { "PATH": "imported_picture.png" } }
}*/

void main() {
    vec2 size = IMG_SIZE(picture);
    vec2 uv = isf_FragNormCoord;
    vec4 a = IMG_NORM_PIXEL(picture, uv * 1.2 - 0.1);
    vec4 b = IMG_PIXEL(picture, gl_FragCoord.xy * 0.5);
    gl_FragColor = vec4(a.r, mix(a.g, b.g, 0.5), size.x / 10.0 + size.y / 50.0 * b.b + 0.1 * sin(TIME), 1.0);
}
