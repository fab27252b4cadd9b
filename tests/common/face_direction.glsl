// The direction GL maps face `face`'s point `st` (0..1, rows in memory order) to: the
// host's face_direction (crates/scene/src/shadertoy/cubemap.rs), for the cubemap tests.
vec3 faceDirection(int face, vec2 st) {
    vec2 c = st * 2.0 - 1.0;
    float s = c.x, t = c.y;
    if (face == 0) return vec3(1.0, -t, -s);
    if (face == 1) return vec3(-1.0, -t, s);
    if (face == 2) return vec3(s, 1.0, t);
    if (face == 3) return vec3(s, -1.0, -t);
    if (face == 4) return vec3(s, -t, 1.0);
    return vec3(-s, -t, -1.0);
}
