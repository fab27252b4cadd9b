// reuse_moving_scene.glsl — selftest's depth_reuse cases while moving: a far wall seen
// straight on, the thin sheet of reuse_scene.glsl, and from time 1 on a thin strip in the
// open between them (no poles: last frame's cones reach past it).
#include "../lib/prelude.glsl"

Hit sceneObjects(vec3 p) {
    float wall = sdBox(p - vec3(0.0, 0.0, -2.1), vec3(20.0, 20.0, 0.1));
    vec3 s = p - vec3(0.013, 0.55, 0.5);
    s.xz = mat2(0.8660254, -0.5, 0.5, 0.8660254) * s.xz;
    float sheet = sdBox(s - vec3(0.7, 0.0, 0.0), vec3(0.7, 0.25, 0.0015));
    float strip = iTime >= 1.0 ? sdBox(p - vec3(0.0, -0.35, 1.0), vec3(3.0, 0.004, 0.004)) : INF;
    return Hit(min(wall, min(sheet, strip)), mat(vec3(0.9)));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
