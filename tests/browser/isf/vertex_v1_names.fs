/*{
    "DESCRIPTION": "marchlab's own: a version 2 file whose vertex stage uses the version 1 names, which makes the file version 1 as the reference renderer infers it",
    "ISFVSN": "2",
    "INPUTS": [
        { "NAME": "turn", "TYPE": "float", "DEFAULT": 0.15, "MIN": 0.0, "MAX": 1.0 }
    ]
}*/

varying vec2 turned;

void main() {
    vec2 c = turned - 0.5;
    float ring = step(0.5, fract(length(c) * 6.0));
    gl_FragColor = vec4(fract(turned * 3.0), ring, 1.0);
}
