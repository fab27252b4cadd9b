/*{
  "DESCRIPTION": "marchlab's test of globals initialised from uniforms, which GLSL ES 1.00 forbids and WebGL's ANGLE accepts (run at the start of main)",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "INPUTS": [
    { "NAME": "zoom", "TYPE": "float", "DEFAULT": 3.0, "MIN": 1.0, "MAX": 8.0 }
  ]
}*/

vec2 center = RENDERSIZE * 0.5;
float phase = TIME * 2.0;
float rings = zoom * 6.2831853;

void main() {
    vec2 p = (gl_FragCoord.xy - center) / RENDERSIZE.y;
    float r = length(p);
    gl_FragColor = vec4(0.5 + 0.5 * sin(r * rings - phase), fract(p.x * zoom + 0.5), 0.5 + 0.5 * cos(phase + p.y * 4.0), 1.0);
}
