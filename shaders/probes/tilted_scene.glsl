// tilted_scene.glsl — selftest's cone pre-pass start case: one tilted plane
// (n = normalize(0.3, 1, 0.2), through y = -1) seen almost along its normal, so across a
// pre-pass tile the plane comes nearer on one side: a cone start that grew past its sphere
// lies behind it there.
#include "../lib/prelude.glsl"

Hit sceneObjects(vec3 p) {
    return Hit(dot(p, normalize(vec3(0.3, 1.0, 0.2))) + 1.0, mat(vec3(0.8)));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
