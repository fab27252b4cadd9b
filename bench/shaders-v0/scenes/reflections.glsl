// reflections.glsl — thesis Obr. 13: multiple reflections between mirror spheres over a
// checkered floor; uBounces limits the bounces (a loop, GLSL has no recursion).
#include "../lib/prelude.glsl"

#define SCENE_PLANE_Y -1.0
#define SCENE_BOUND vec4(0.0, 0.0, 0.0, 3.2)

Material scenePlaneMaterial(vec3 p) {
    return Material(mix(vec3(0.15), vec3(0.85), checker(p, 0.8)), 0.15, 0.0, 1.5, 0.3, 16.0, 0);
}

Hit sceneObjects(vec3 p) {
    Hit h = Hit(sdSphere(translate(p, vec3(-1.05, 0.0, 0.0)), 1.0), matMirror(vec3(0.95, 0.85, 0.7), 0.85));
    h = opUnion(h, Hit(sdSphere(translate(p, vec3(1.05, 0.0, 0.0)), 1.0), matMirror(vec3(0.75, 0.85, 0.95), 0.85)));
    h = opUnion(h, Hit(sdSphere(translate(p, vec3(0.0, 0.0, 1.6)), 0.6), mat(vec3(0.9, 0.25, 0.2))));
    h = opUnion(h, Hit(sdBox(translate(p, vec3(0.0, -0.5, -1.6)), vec3(0.5)), mat(vec3(0.25, 0.8, 0.35))));
    return h;
}

int sceneLightCount() { return 2; }
Light sceneLight(int i) {
    if (i == 0) return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 0.9);
    return pointLight(vec3(-4.0, 3.0, -2.0), vec3(0.6, 0.7, 1.0), 0.5);
}

#include "../lib/main.glsl"
