// refraction.glsl — thesis Obr. 14: a glass sphere and a glass cube refract the coloured
// columns and checkered floor behind them: entering, marching the inverted field inside,
// leaving (total internal reflection reflects inside), absorption and Fresnel.
#include "../lib/prelude.glsl"

uniform float uIor = 1.5;   // @slider(1.0, 2.5)

#define SCENE_PLANE_Y -1.0

Material scenePlaneMaterial(vec3 p) {
    return mat(mix(vec3(0.2, 0.2, 0.25), vec3(0.9), checker(p, 0.5)));
}

Hit sceneObjects(vec3 p) {
    Hit h = Hit(sdSphere(translate(p, vec3(-0.9, 0.0, 0.5)), 1.0), matGlass(vec3(0.97, 1.0, 0.98), 0.95, uIor));
    h = opUnion(h, Hit(sdRoundBox(rotateY(translate(p, vec3(1.3, -0.35, 0.8)), radians(30.0)), vec3(0.6), 0.05), matGlass(vec3(0.85, 0.92, 1.0), 0.9, uIor)));
    for (int i = 0; i < 5; i++) {
        float x = -3.0 + 1.5 * float(i);
        vec3 c = 0.55 + 0.45 * cos(vec3(0.0, 2.0, 4.0) + float(i) * 1.3);
        h = opUnion(h, Hit(sdCappedCylinder(translate(p, vec3(x, 0.2, -2.5)), 1.2, 0.3), mat(c)));
    }
    return h;
}

int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(2.0, 5.0, 5.0), vec3(1.0), 1.0); }

#include "../lib/main.glsl"
