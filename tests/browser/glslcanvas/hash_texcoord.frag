// The Book of Shaders' random() of an interpolated coordinate: its last bit decides the
// picture, so the two triangles the host draws with (and their vertex order) must be its own.
#ifdef GL_ES
precision mediump float;
#endif

uniform float u_time;
varying vec2 v_texcoord;

float random(vec2 st) {
    return fract(sin(dot(st.xy, vec2(12.9898, 78.233))) * 43758.5453123);
}

void main() {
    vec2 st = v_texcoord * (3.0 + u_time);
    gl_FragColor = vec4(vec3(random(st)), 1.0);
}
