// GLSL ES 1.00 is what glslCanvas compiles: GL_ES is defined, so this colour and not red.
#ifdef GL_ES
precision mediump float;
#define TINT vec3(0.2, 0.6, 0.9)
#else
#define TINT vec3(1.0, 0.0, 0.0)
#endif

uniform vec2 u_resolution;
uniform float u_time;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
    gl_FragColor = vec4(TINT * (0.5 + 0.5 * cos(u_time + st.x * 6.0)), 1.0);
}
