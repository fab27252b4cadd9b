// textures.glsl — colour from position and normal (thesis 4.2.7): triplanar mapping of an
// image texture (a sampler the preset binds) and procedural patterns.

// Triplanar: sample the three axis planes, weight by |n|^3 (as the thesis does), repeat.
vec3 triplanar(sampler2D tex, vec3 p, vec3 n, float scale) {
    vec3 w = pow(abs(n), vec3(3.0));
    w /= max(w.x + w.y + w.z, 1e-6);
    vec3 xy = texture(tex, fract(p.xy * scale)).rgb;
    vec3 xz = texture(tex, fract(p.xz * scale)).rgb;
    vec3 yz = texture(tex, fract(p.yz * scale)).rgb;
    return xy * w.z + xz * w.y + yz * w.x;
}

// Checkerboard on the xz plane with cell size s.
float checker(vec3 p, float s) {
    vec2 c = floor(p.xz / s);
    return mod(c.x + c.y, 2.0);
}

// Value noise, cheap hash (procedural marble/wood patterns).
float hash13(vec3 p) {
    p = fract(p * 0.1031);
    p += dot(p, p.zyx + 31.32);
    return fract((p.x + p.y) * p.z);
}

float valueNoise(vec3 p) {
    vec3 i = floor(p), f = fract(p);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(mix(hash13(i), hash13(i + vec3(1, 0, 0)), f.x),
                   mix(hash13(i + vec3(0, 1, 0)), hash13(i + vec3(1, 1, 0)), f.x), f.y),
               mix(mix(hash13(i + vec3(0, 0, 1)), hash13(i + vec3(1, 0, 1)), f.x),
                   mix(hash13(i + vec3(0, 1, 1)), hash13(i + vec3(1, 1, 1)), f.x), f.y), f.z);
}

vec3 marble(vec3 p) {
    float n = valueNoise(p * 2.0) * 0.5 + valueNoise(p * 4.0) * 0.25 + valueNoise(p * 8.0) * 0.125;
    float v = 0.5 + 0.5 * sin(p.x * 3.0 + n * 6.0);
    return mix(vec3(0.35, 0.33, 0.32), vec3(0.95, 0.94, 0.9), v);
}
