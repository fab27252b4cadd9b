/*{
  "DESCRIPTION": "an ISF v1 file (vv_FragNormCoord), upgraded as the spec says",
  "CREDIT": "marchlab tests",
  "CATEGORIES": ["Generator"],
  "INPUTS": [
    { "NAME": "speed", "TYPE": "float", "DEFAULT": 1.5, "MIN": 0.0, "MAX": 4.0 }
  ]
}*/

void main() {
    vec2 uv = vv_FragNormCoord * 2.0 - 1.0;
    float a = atan(uv.y, uv.x) + TIME * speed;
    float v = 0.5 + 0.5 * cos(a * 5.0 + length(uv) * 9.0);
    gl_FragColor = vec4(v, uv.x * 0.5 + 0.5, fract(TIME * 0.37), 1.0);
}
