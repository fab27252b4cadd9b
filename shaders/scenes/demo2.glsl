// demo2.glsl — thesis scene "Ukázka 2" (4.6.1, Obr. 17): glasses whose lenses are
// converging (biconvex) lenses that magnify the phone behind them, a phone showing
// triplanar texture mapping, and a mirror.
#include "../lib/prelude.glsl"

uniform float uLensRadius = 1.2;    // @slider(0.6, 4.0)
uniform float uLensIor = 1.5;       // @slider(1.0, 2.4)

#define SCENE_PLANE_Y -1.0
#define SCENE_BOUND vec4(0.0, 0.0, -0.8, 5.5)

const vec3 PHONE_POS = vec3(0.1, -0.05, -0.15);
const vec3 PHONE_HALF = vec3(0.5, 0.95, 0.05);

Material scenePlaneMaterial(vec3 p) {
    return matTextured(vec3(0.6, 0.45, 0.3), 2);
}

// The phone's image and the table's rings: only with the `textures` effect (without it the
// materials keep their base colours and the sampler is compiled out).
#ifdef FX_TEXTURES
#define SCENE_TEXTURES
uniform sampler2D uPhoneTexture;

vec3 sceneTexture(int id, vec3 p, vec3 n, vec3 base) {
    if (id == 1) {
        vec3 local = (p - PHONE_POS) / (2.0 * PHONE_HALF) + 0.5;
        return triplanar(uPhoneTexture, vec3(local.x, 1.0 - local.y, local.z), n, 1.0);
    }
    // Wooden table: procedural rings.
    float rings = fract(length(p.xz * vec2(1.0, 0.25)) * 3.0 + valueNoise(p * 3.0) * 0.6);
    return base * (0.75 + 0.35 * smoothstep(0.2, 0.8, rings));
}
#endif

// Biconvex lens: intersection of two spheres of radius R, clipped to a disc of radius r.
float sdLens(vec3 p, float R, float r, float halfThick) {
    float c = R - halfThick;
    float lens = max(sdSphere(p - vec3(0.0, 0.0, c), R), sdSphere(p + vec3(0.0, 0.0, c), R));
    return max(lens, sdCappedCylinder(p.xzy, 1.0, r));
}

Hit glasses(vec3 p) {
    vec3 q = translate(p, vec3(0.0, 0.05, 0.75));
    vec3 s = symmetry(q, vec3(1.0, 0.0, 0.0));
    vec3 lensP = translate(s, vec3(0.48, 0.0, 0.0));
    float R = uLensRadius;
    float halfThick = R - sqrt(max(R * R - 0.4 * 0.4, 0.0)) + 0.015;
    Hit lens = Hit(sdLens(lensP, R, 0.4, halfThick), matGlass(vec3(0.95, 0.98, 1.0), 0.95, uLensIor));
    Material frame = Material(vec3(0.08, 0.08, 0.09), 0.1, 0.0, 1.5, 1.2, 64.0, 0);
    float rim = sdTorus(lensP.xzy, vec2(0.42, 0.035));
    float bridge = sdCapsule(q, vec3(-0.1, 0.12, 0.0), vec3(0.1, 0.12, 0.0), 0.03);
    float temple = sdCapsule(s, vec3(0.9, 0.1, -0.02), vec3(0.95, 0.1, -1.3), 0.03);
    Hit f = Hit(min(rim, min(bridge, temple)), frame);
    return opUnion(lens, f);
}

Hit phone(vec3 p) {
    vec3 q = translate(p, PHONE_POS);
    float body = sdRoundBox(q, PHONE_HALF, 0.06);
    return Hit(body, matTextured(vec3(0.1), 1));
}

float sdSubtractFrame(vec3 q) {
    return opSubtraction(sdBox(q, vec3(1.0, 1.4, 1.0)), sdBox(q, vec3(1.1, 1.5, 0.06)));
}

Hit mirror(vec3 p) {
    vec3 q = rotateY(translate(p, vec3(-2.4, 0.4, -1.8)), radians(35.0));
    Hit glass = Hit(sdBox(q, vec3(1.0, 1.4, 0.03)), matMirror(vec3(0.9, 0.92, 0.95), 0.9));
    Hit frame = Hit(sdSubtractFrame(q), mat(vec3(0.45, 0.3, 0.15)));
    return opUnion(glass, frame);
}

Hit sceneObjects(vec3 p) {
    return opUnion(opUnion(glasses(p), phone(p)), mirror(p));
}

int sceneLightCount() { return 2; }

Light sceneLight(int i) {
    if (i == 0) return pointLight(vec3(2.5, 4.0, 4.0), vec3(1.0, 0.96, 0.9), 1.0);
    return dirLight(vec3(0.6, -1.0, -0.4), vec3(0.6, 0.7, 0.9), 0.35);
}

#include "../lib/main.glsl"
