// demo1.glsl — thesis scene "Ukázka 1" (4.6.1, Obr. 16): nine objects built with this
// library's SDFs, transforms and combinations on a 3x3 grid, under three lights whose
// colours change periodically.
#include "../lib/prelude.glsl"

uniform float uBlend = 0.35;       // @slider(0.01, 1.0)
uniform float uTwist = 1.2;        // @slider(-4, 4)
uniform float uBend = 0.35;        // @slider(-1, 1)
uniform float uColorSpeed = 0.6;   // @slider(0, 4)

#define SCENE_PLANE_Y -1.0
#define SCENE_BOUND vec4(0.0, 0.2, 0.0, 6.0)

Material scenePlaneMaterial(vec3 p) {
    return mat(mix(vec3(0.22, 0.23, 0.26), vec3(0.55, 0.56, 0.6), checker(p, 1.0)));
}

vec3 cell(vec3 p, int i, int j) {
    return translate(p, vec3(float(i) * 3.0, 0.0, float(j) * 3.0));
}

Hit sceneObjects(vec3 p) {
    // 1 smooth union of a box and a sphere (Obr. 3)
    vec3 q = cell(p, -1, -1);
    Hit h = opSmoothUnion(Hit(sdBox(q, vec3(0.55)), mat(vec3(0.9, 0.35, 0.25))),
                          Hit(sdSphere(translate(q, vec3(0.5, 0.45, 0.3)), 0.55), mat(vec3(0.95, 0.8, 0.3))), uBlend);
    // 2 twisted box (distance divided by the twist's Lipschitz factor)
    q = cell(p, 0, -1);
    h = opUnion(h, Hit(opLipschitzBounded(sdBox(twist(q, uTwist), vec3(0.4, 0.95, 0.4)), twistLipschitz(q, uTwist), q, 1.11), mat(vec3(0.3, 0.75, 0.4))));
    // 3 torus rotated about x
    q = rotate(cell(p, 1, -1), vec3(1.0, 0.0, 0.0), radians(70.0));
    h = opUnion(h, Hit(sdTorus(q, vec2(0.65, 0.22)), matMirror(vec3(0.8, 0.8, 0.9), 0.4)));
    // 4 bent plank (Lipschitz-corrected too)
    q = cell(p, -1, 0);
    h = opUnion(h, Hit(opLipschitzBounded(sdRoundBox(opCheapBend(q, uBend), vec3(0.95, 0.12, 0.45), 0.05), bendLipschitz(q, uBend), q, 1.07), mat(vec3(0.7, 0.5, 0.3))));
    // 5 octahedron spinning
    q = rotateY(cell(p, 0, 0), radians(iTime * 30.0));
    h = opUnion(h, Hit(sdOctahedron(translate(q, vec3(0.0, 0.1, 0.0)), 0.9), mat(vec3(0.35, 0.5, 0.95))));
    // 6 cylinder with a sphere carved out (difference)
    q = cell(p, 1, 0);
    h = opUnion(h, opSubtraction(Hit(sdSphere(translate(q, vec3(0.0, 0.8, 0.0)), 0.55), mat(vec3(1.0))),
                                 Hit(sdCappedCylinder(q, 0.8, 0.6), mat(vec3(0.85, 0.85, 0.8)))));
    // 7 intersection of a sphere and a box, mirrored by symmetry into a pair
    q = symmetry(cell(p, -1, 1), vec3(1.0, 0.0, 0.0));
    q = translate(q, vec3(0.55, 0.0, 0.0));
    h = opUnion(h, opIntersection(Hit(sdSphere(q, 0.5), mat(vec3(0.9, 0.4, 0.7))), Hit(sdBox(q, vec3(0.4)), mat(vec3(0.9, 0.4, 0.7)))));
    // 8 cone on a capsule stand
    q = cell(p, 0, 1);
    h = opUnion(h, opSmoothUnion(Hit(sdCone(translate(q, vec3(0.0, 0.9, 0.0)), normalize(vec2(0.55, 1.2)), 1.2), mat(vec3(0.95, 0.6, 0.2))),
                                 Hit(sdCapsule(q, vec3(-0.5, -0.8, 0.0), vec3(0.5, -0.8, 0.0), 0.2), mat(vec3(0.4, 0.4, 0.45))), 0.15));
    // 9 limited repetition of non-uniformly scaled spheres (a bound)
    q = cell(p, 1, 1);
    vec3 r = opLimitedRepetition(translate(q, vec3(0.0, -0.45, 0.0)), 0.5, vec3(1.0, 0.0, 1.0));
    vec3 s = vec3(0.2, 0.4, 0.2);
    h = opUnion(h, Hit(opScaledNonUniform(sdSphere(scaleNonUniform(r, s), 1.0), s), mat(vec3(0.3, 0.8, 0.85))));
    return h;
}

int sceneLightCount() { return 3; }

Light sceneLight(int i) {
    float t = iTime * uColorSpeed;
    float ph = float(i) * 2.094;
    vec3 c = 0.6 + 0.4 * cos(vec3(0.0, 2.094, 4.188) + t + ph);
    if (i == 0) return pointLight(vec3(-5.0, 6.0, 5.0), c, 0.7);
    if (i == 1) return pointLight(vec3(6.0, 5.0, 2.0), c, 0.6);
    return spotLight(vec3(0.0, 7.0, -6.0), vec3(0.0, -1.0, 0.8), c, 0.8, radians(25.0), radians(45.0));
}

#include "../lib/main.glsl"
