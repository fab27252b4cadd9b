// smooth_blend.glsl — thesis Obr. 3: a box and a sphere joined by a smooth union; the
// smoothness k is a slider (0 = hard union).
#include "../lib/prelude.glsl"

uniform float uSmoothK = 0.5;   // @slider(0.001, 2.0)
uniform float uOffset = 0.9;    // @slider(0, 2)

#define SCENE_PLANE_Y -1.2

Material scenePlaneMaterial(vec3 p) {
    return mat(mix(vec3(0.3), vec3(0.6), checker(p, 1.0)));
}

Hit sceneObjects(vec3 p) {
    Hit box = Hit(sdBox(translate(p, vec3(-uOffset * 0.5, 0.0, 0.0)), vec3(0.7)), mat(vec3(0.25, 0.5, 0.9)));
    Hit ball = Hit(sdSphere(translate(p, vec3(uOffset * 0.5, 0.1, 0.0)), 0.8), mat(vec3(0.95, 0.4, 0.3)));
    return opSmoothUnion(box, ball, uSmoothK);
}

int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0); }

#include "../lib/main.glsl"
