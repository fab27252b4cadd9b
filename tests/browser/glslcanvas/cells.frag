// A Book of Shaders pattern (chapters 10-12): a hash, a tiled grid, a loop over the nine
// neighbours for the nearest moving point (cellular noise), smoothstep and mod.
#ifdef GL_ES
precision mediump float;
#endif

uniform vec2 u_resolution;
uniform float u_time;

vec2 random2(vec2 p) {
    return fract(sin(vec2(dot(p, vec2(127.1, 311.7)), dot(p, vec2(269.5, 183.3)))) * 43758.5453);
}

void main() {
    vec2 st = gl_FragCoord.xy / u_resolution.xy;
    st.x *= u_resolution.x / u_resolution.y;
    st *= 4.0;
    vec2 i_st = floor(st);
    vec2 f_st = fract(st);
    float m_dist = 1.0;
    for (int y = -1; y <= 1; y++) {
        for (int x = -1; x <= 1; x++) {
            vec2 neighbor = vec2(float(x), float(y));
            vec2 point = random2(i_st + neighbor);
            point = 0.5 + 0.5 * sin(u_time + 6.2831 * point);
            float dist = length(neighbor + point - f_st);
            m_dist = min(m_dist, dist);
        }
    }
    vec3 color = vec3(m_dist);
    color += 1.0 - step(0.02, m_dist);
    color.r += step(0.98, f_st.x) + step(0.98, f_st.y);
    color *= 0.6 + 0.4 * smoothstep(0.0, 1.0, mod(st.x, 2.0) * 0.5);
    gl_FragColor = vec4(color, 1.0);
}
