// A GLSL Sandbox classic: time, resolution and mouse (0..1, in the middle until it moves).
#ifdef GL_ES
precision mediump float;
#endif

uniform float time;
uniform vec2 mouse;
uniform vec2 resolution;

void main(void) {
    vec2 p = (gl_FragCoord.xy / resolution.xy) - mouse;
    float v = sin(p.x * 10.0 + time) + sin(p.y * 10.0 + time * 0.7) + sin((p.x + p.y) * 7.0 - time);
    gl_FragColor = vec4(0.5 + 0.5 * sin(v), 0.5 + 0.5 * sin(v + 2.0), 0.5 + 0.5 * sin(v + 4.0), 1.0);
}
