// glslCanvas's buffers in one file: BUFFER_0 feeds back on itself through a float texture
// (values past 1 and below 0 kept, read nearest a third of a texel off, clamped at the
// edges); BUFFER_1 reads buffer 0 as the last frame left it and itself; the main program
// reads both, also a frame late. Drawn over four frames at one time.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;
uniform sampler2D u_buffer0;
uniform sampler2D u_buffer1;

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution;
#ifdef BUFFER_0
    vec4 last = texture2D(u_buffer0, st + vec2(0.37, -0.31) / u_resolution * 3.0);
    gl_FragColor = vec4(last.r + 0.6, last.g - 0.45, st.x * 3.0 + sin(u_time), 1.0);
#elif defined(BUFFER_1)
    vec4 b0 = texture2D(u_buffer0, st);
    vec4 self1 = texture2D(u_buffer1, st.yx);
    gl_FragColor = vec4(b0.r * 0.25, self1.g + 0.2 + st.y, fract(b0.b), 1.0);
#else
    vec4 b0 = texture2D(u_buffer0, st);
    vec4 b1 = texture2D(u_buffer1, st);
    gl_FragColor = vec4(fract(b0.r * 0.5 + b1.r), clamp(-b0.g * 0.3, 0.0, 1.0), b1.b * 0.5 + fract(b1.g) * 0.5, 1.0);
#endif
}
