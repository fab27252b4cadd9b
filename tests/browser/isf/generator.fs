/*{
  "DESCRIPTION": "marchlab's test generator: every input type it runs, at its DEFAULT",
  "CREDIT": "marchlab tests",
  "ISFVSN": "2",
  "CATEGORIES": ["Generator"],
  "INPUTS": [
    { "NAME": "level", "TYPE": "float", "DEFAULT": 0.75, "MIN": 0.0, "MAX": 1.0 },
    { "NAME": "tint", "TYPE": "color", "DEFAULT": [1.0, 0.6, 0.3, 1.0] },
    { "NAME": "rings", "TYPE": "bool", "DEFAULT": true },
    { "NAME": "cells", "TYPE": "long", "VALUES": [2, 4, 8], "LABELS": ["2", "4", "8"], "DEFAULT": 4 },
    { "NAME": "center", "TYPE": "point2D", "DEFAULT": [0.3, 0.6], "MIN": [0.0, 0.0], "MAX": [1.0, 1.0] },
    { "NAME": "flash", "TYPE": "event" }
  ]
}*/

float hash(vec2 p) {
    return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453);
}

void main() {
    vec2 uv = isf_FragNormCoord;
    vec2 px = gl_FragCoord.xy / RENDERSIZE;
    vec2 cell = floor(uv * float(cells));
    float n = 0.0;
    for (int i = 0; i < 3; i++) {
        n += hash(cell + float(i)) / 3.0;
    }
    float d = length(uv - center);
    float r = rings ? 0.5 + 0.5 * sin(d * 40.0 - TIME * 3.0) : 0.5;
    vec3 c = tint.rgb * level * vec3(n, r, mod(px.x * 7.0 + TIME, 1.0));
    if (flash) c = vec3(1.0);
    gl_FragColor = vec4(c, 1.0);
}
