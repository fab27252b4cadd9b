// dots_scene.glsl — selftest's cone pre-pass cases: a wall of dots about two pixels wide
// (at 160x128), several pre-pass cones apart, against the sky: wherever a dot falls in its
// tile (a corner included) a ray that skips it misses.
#include "../lib/prelude.glsl"

Hit sceneObjects(vec3 p) {
    vec3 q = p - vec3(0.0, 0.0, -4.0);
    q.xy -= 1.2 * clamp(round(q.xy / 1.2), -4.0, 4.0);
    return Hit(length(q) - 0.04, mat(vec3(0.9)));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
