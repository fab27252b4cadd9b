// thin_scene.glsl — selftest's cone pre-pass case: poles and beads far thinner than a
// pre-pass tile (and than a pixel), over a ground plane seen at a grazing angle.
#include "../lib/prelude.glsl"

#define SCENE_PLANE_Y -1.0

Material scenePlaneMaterial(vec3 p) {
    return mat(vec3(0.6));
}

Hit sceneObjects(vec3 p) {
    vec3 q = p;
    q.x -= 0.25 * clamp(round(q.x / 0.25), -16.0, 16.0);
    float pole = max(length(q.xz) - 0.006, abs(p.y) - 1.0);
    float bead = length(vec3(q.x, p.y - 0.3, q.z - 1.5)) - 0.01;
    return Hit(min(pole, bead), mat(vec3(0.9)));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
