// library.glsl — every 3D primitive of the library on a grid (as iq's "Raymarching -
// Primitives"), left to right and front to back in sdf.glsl's order, then the GDF
// polyhedra. `marchlab library` lists them. Each sits in a bounding sphere, so the field
// evaluates one shape wherever it is read.
#include "../lib/prelude.glsl"

#define SCENE_PLANE_Y 0.0
#define SCENE_BOUND vec4(0.0, 0.8, 0.0, 11.0)
#define SHAPES 35

Material scenePlaneMaterial(vec3 p) {
    return mat(mix(vec3(0.22, 0.23, 0.26), vec3(0.5, 0.51, 0.55), checker(p, 1.0)));
}

// Shape i of the grid, centred at the origin, about 0.8 in size.
float shape(int i, vec3 p) {
    if (i == 0) return sdSphere(p, 0.7);
    if (i == 1) return sdBox(p, vec3(0.6, 0.5, 0.4));
    if (i == 2) return sdRoundBox(p, vec3(0.6, 0.5, 0.4), 0.15);
    if (i == 3) return sdBoxFrame(p, vec3(0.6, 0.5, 0.4), 0.06);
    if (i == 4) return sdTorus(p, vec2(0.6, 0.18));
    if (i == 5) return sdCappedTorus(p, vec2(sin(2.0), cos(2.0)), 0.55, 0.15);
    if (i == 6) return sdLink(p, 0.3, 0.35, 0.1);
    if (i == 7) return opIntersection(sdCylinder(p, vec3(0.0, 0.0, 0.4)), sdBox(p, vec3(0.8)));
    if (i == 8) return sdCone(p - vec3(0.0, 0.7, 0.0), vec2(sin(0.45), cos(0.45)), 1.4);
    if (i == 9) return opIntersection(sdCone(p - vec3(0.0, 0.7, 0.0), vec2(sin(0.35), cos(0.35))), sdBox(p, vec3(0.8)));
    if (i == 10) return opIntersection(sdPlane(p, normalize(vec3(1.0, 1.0, 0.0)), 0.0), sdSphere(p, 0.7));
    if (i == 11) return sdHexPrism(p, vec2(0.5, 0.4));
    if (i == 12) return sdTriPrism(p, vec2(0.8, 0.4));
    if (i == 13) return sdCapsule(p, vec3(-0.4, -0.4, 0.0), vec3(0.4, 0.4, 0.0), 0.25);
    if (i == 14) return sdVerticalCapsule(p + vec3(0.0, 0.5, 0.0), 1.0, 0.3);
    if (i == 15) return sdCappedCylinder(p, 0.6, 0.45);
    if (i == 16) return sdCappedCylinder(p, vec3(-0.4, -0.5, 0.0), vec3(0.4, 0.5, 0.1), 0.3);
    if (i == 17) return sdRoundedCylinder(p, 0.35, 0.1, 0.5);
    if (i == 18) return sdCappedCone(p, 0.6, 0.6, 0.2);
    if (i == 19) return sdCappedCone(p, vec3(-0.4, -0.5, 0.0), vec3(0.3, 0.5, 0.0), 0.45, 0.15);
    if (i == 20) return sdSolidAngle(p + vec3(0.0, 0.6, 0.0), vec2(sin(0.6), cos(0.6)), 1.2);
    if (i == 21) return sdCutSphere(p, 0.7, 0.25);
    if (i == 22) return sdCutHollowSphere(p, 0.7, 0.25, 0.05);
    if (i == 23) return sdDeathStar(p, 0.7, 0.5, 0.6);
    if (i == 24) return sdRoundCone(p + vec3(0.0, 0.4, 0.0), 0.4, 0.15, 0.8);
    if (i == 25) return sdRoundCone(p, vec3(-0.3, -0.4, 0.0), vec3(0.4, 0.5, 0.0), 0.35, 0.12);
    if (i == 26) return sdEllipsoid(p, vec3(0.7, 0.45, 0.3));
    if (i == 27) return sdVesicaSegment(p, vec3(0.0, -0.6, 0.0), vec3(0.0, 0.6, 0.0), 0.3);
    if (i == 28) return sdRhombus(p, 0.7, 0.4, 0.1, 0.05);
    if (i == 29) return sdOctahedron(p, 0.8);
    if (i == 30) return udTriangle(p, vec3(-0.6, -0.5, 0.0), vec3(0.6, -0.5, 0.0), vec3(0.0, 0.6, 0.2)) - 0.03;
    if (i == 31) return udQuad(p, vec3(-0.5, -0.5, 0.0), vec3(0.5, -0.5, 0.1), vec3(0.5, 0.5, 0.2), vec3(-0.5, 0.5, 0.1)) - 0.03;
    if (i == 32) return fDodecahedron(p, 0.6);
    if (i == 33) return fIcosahedron(p, 0.6);
    return fTruncatedIcosahedron(p, 0.65);
}

// Where shape i stands: rows of 7 along x, 5 rows back along -z.
vec3 shapeCentre(int i) {
    return vec3(float(i % 7) * 2.2 - 6.6, 0.9, -float(i / 7) * 2.2 + 4.4);
}

// Only the shape whose bounding sphere is nearest is evaluated; every other is at least its
// sphere's distance away. min(max(that shape, its sphere), the second-nearest sphere) is a
// bound of the union (a bound shape may read less than its sphere: the max keeps both
// bounds), continuous where the nearest changes (both sides read the same sphere distance
// there), so its slope stays at most that of the shapes.
Hit sceneObjects(vec3 p) {
    int nearest = 0;
    float b1 = INF, b2 = INF;
    for (int i = uZero; i < SHAPES; i++) {
        float b = length(p - shapeCentre(i)) - 1.05;
        if (b < b1) {
            b2 = b1;
            b1 = b;
            nearest = i;
        } else if (b < b2) {
            b2 = b;
        }
    }
    float d = min(max(shape(nearest, p - shapeCentre(nearest)), b1), b2);
    vec3 color = 0.55 + 0.35 * cos(vec3(0.0, 2.1, 4.2) + float(nearest) * 0.9);
    return Hit(d, mat(color));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(4.0, 9.0, 8.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
