// The same shader in two dialects (this one Shadertoy, fbm.frag glslCanvas / The Book of
// Shaders): `marchlab bench --shader bench/dialects/fbm.frag --shader bench/dialects/fbm.glsl`
// shows what each wrapper costs (docs/benchmarks.md).

float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }

float noise(vec2 p) {
    vec2 i = floor(p), f = fract(p);
    vec2 u = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1.0, 0.0)), u.x),
               mix(hash(i + vec2(0.0, 1.0)), hash(i + vec2(1.0, 1.0)), u.x), u.y);
}

vec3 image(vec2 fragCoord, vec2 resolution, float time) {
    vec2 p = fragCoord / resolution.y * 3.0;
    float v = 0.0, a = 0.5;
    for (int i = 0; i < 48; i++) {
        v += a * noise(p + time * 0.1 * float(i));
        p = mat2(1.6, 1.2, -1.2, 1.6) * p;
        a *= 0.92;
    }
    return vec3(v * 0.2, v * 0.15, v * 0.1);
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    fragColor = vec4(image(fragCoord, iResolution.xy, iTime), 1.0);
}
