// The ghosting scene (bench-interactive's ghost figure, tests/temporal.rs): a sphere
// crossing a checkered ground at 2 units a second (iTime, so no motion vectors), a still
// camera; with NO_SPHERE the background alone (the sphere out of sight).
#include "lib/prelude.glsl"
#define SCENE_PLANE_Y 0.0
Material scenePlaneMaterial(vec3 p) { return mat(mix(vec3(0.25), vec3(0.75), checker(p, 0.5))); }
Hit sceneObjects(vec3 p) {
#ifdef NO_SPHERE
    // Deep under the ground, out of every ray's way: the image is the background alone, but
    // it still reads iTime, so the window draws it as a changing image like the other.
    float y = -100.0;
#else
    float y = 0.6;
#endif
    return Hit(sdSphere(p - vec3(-3.0 + 2.0 * iTime, y, 0.0), 0.6), mat(vec3(0.9, 0.3, 0.2)));
}
int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(2.0, 6.0, 4.0), vec3(1.0), 1.0); }
#include "lib/main.glsl"
