// corner.glsl — a concave corner (floor and two walls) with objects touching them: the
// stage for the ambient-occlusion (Obr. 8) and shadow (Obr. 9) figures. The view is shown
// twice side by side: the left copy one way, the right copy the other (uSplit picks which).
#include "../lib/prelude.glsl"

uniform int uSplit = 0;   // @slider(0, 1)

#define SCENE_PLANE_Y -1.0
#define SCENE_OPTIONS
#define SCENE_GRID vec2(2.0, 1.0)

Material scenePlaneMaterial(vec3 p) {
    return mat(vec3(0.62));
}

Hit sceneObjects(vec3 p) {
    Material wall = mat(vec3(0.62, 0.6, 0.58));
    Hit h = Hit(sdPlane(p, vec3(0.0, 0.0, 1.0), 2.5), wall);
    h = opUnion(h, Hit(sdPlane(p, vec3(1.0, 0.0, 0.0), 3.0), wall));
    h = opUnion(h, Hit(sdSphere(translate(p, vec3(-1.2, -0.2, -0.5)), 0.8), mat(vec3(0.9, 0.45, 0.35))));
    h = opUnion(h, Hit(sdBox(translate(p, vec3(1.2, -0.4, -1.4)), vec3(0.6)), mat(vec3(0.35, 0.55, 0.9))));
    h = opUnion(h, Hit(sdTorus(translate(p, vec3(0.3, -0.8, 0.8)), vec2(0.5, 0.2)), mat(vec3(0.5, 0.85, 0.4))));
    h = opUnion(h, Hit(sdCappedCylinder(translate(p, vec3(-2.4, 0.0, -1.9)), 1.0, 0.3), mat(vec3(0.9, 0.8, 0.4))));
    return h;
}

// Left copy vs right copy: 0 AO on | off, 1 soft | hard shadows.
void sceneOptions(vec2 uv, inout ShadeOptions o) {
    bool left = uv.x < 0.5;
    if (uSplit == 0) o.ao = left;
    if (uSplit == 1) o.shadows = left ? 2 : 1;
}

int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(-2.2, 2.8, 1.8), vec3(1.0), 0.9); }

#include "../lib/main.glsl"
