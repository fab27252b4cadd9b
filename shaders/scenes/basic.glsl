// basic.glsl — the smallest complete scene: a sphere and a box on a ground plane, one
// light. Start a new scene by copying this file.
#include "../lib/prelude.glsl"

#define SCENE_PLANE_Y -1.0
#define SCENE_BOUND vec4(0.0, 0.0, 0.0, 2.5)

Material scenePlaneMaterial(vec3 p) {
    return mat(mix(vec3(0.35), vec3(0.8), checker(p, 1.0)));
}

Hit sceneObjects(vec3 p) {
    Hit s = Hit(sdSphere(translate(p, vec3(-0.8, 0.0, 0.0)), 1.0), mat(vec3(0.9, 0.3, 0.2)));
    Hit b = Hit(sdBox(rotateY(translate(p, vec3(1.3, -0.4, 0.0)), radians(30.0)), vec3(0.6)), mat(vec3(0.2, 0.5, 0.9)));
    return opUnion(s, b);
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
