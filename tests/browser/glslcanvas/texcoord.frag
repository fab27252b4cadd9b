// glslCanvas's varying: v_texcoord runs 0..1 across the canvas.
#ifdef GL_ES
precision mediump float;
#endif

uniform float u_time;
varying vec2 v_texcoord;

void main() {
    gl_FragColor = vec4(v_texcoord, fract(u_time * 0.37), 1.0);
}
