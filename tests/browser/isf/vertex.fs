/*{
  "DESCRIPTION": "marchlab's test of an ISF vertex stage of its own (vertex.vs beside this file): a varying it writes from isf_FragNormCoord and an input, read here",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "INPUTS": [
    { "NAME": "swirl", "TYPE": "float", "DEFAULT": 0.35, "MIN": 0.0, "MAX": 1.0 }
  ]
}*/

varying vec2 warped;

void main() {
    float r = length(warped);
    float a = atan(warped.y, warped.x) + TIME;
    gl_FragColor = vec4(0.5 + 0.5 * cos(a * 3.0), fract(r * 4.0), 0.5 + 0.5 * sin(r * 9.0 - TIME), 1.0);
}
