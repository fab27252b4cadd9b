// lighting.glsl — thesis Obr. 12: the Blinn-Phong components side by side, the view shown
// in a 2x2 grid: top-left ambient, top-right diffuse, bottom-left specular, bottom-right all.
#include "../lib/prelude.glsl"

#define SCENE_PLANE_Y -1.0
#define SCENE_OPTIONS
#define SCENE_GRID vec2(2.0, 2.0)

Material scenePlaneMaterial(vec3 p) {
    return mat(vec3(0.55, 0.55, 0.6));
}

Hit sceneObjects(vec3 p) {
    Hit h = Hit(sdSphere(translate(p, vec3(-1.1, 0.0, 0.0)), 1.0), Material(vec3(0.9, 0.3, 0.25), 0.0, 0.0, 1.5, 0.8, 48.0, 0));
    h = opUnion(h, Hit(sdTorus(rotate(translate(p, vec3(1.3, 0.0, 0.2)), vec3(1.0, 0.0, 0.0), radians(60.0)), vec2(0.7, 0.25)),
                       Material(vec3(0.3, 0.6, 0.95), 0.0, 0.0, 1.5, 0.8, 48.0, 0)));
    return h;
}

void sceneOptions(vec2 uv, inout ShadeOptions o) {
    bool top = uv.y > 0.5, left = uv.x < 0.5;
    o.ambient = (top && left) || (!top && !left);
    o.diffuse = (top && !left) || (!top && !left);
    o.specular = !top;
}

int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(-2.0, 4.0, 4.0), vec3(1.0), 1.0); }

#include "../lib/main.glsl"
