// primitives.glsl — probe: the library's SDFs at host-chosen points (uPrim picks one).
#include "../lib/prelude.glsl"
#include "harness.glsl"

uniform int uPrim;

float prim(vec3 p) {
    if (uPrim == 0) return sdSphere(p, 1.0);
    if (uPrim == 1) return sdBox(p, vec3(1.0, 0.5, 0.25));
    if (uPrim == 2) return sdRoundBox(p, vec3(1.0, 0.5, 0.5), 0.2);
    if (uPrim == 3) return sdTorus(p, vec2(1.0, 0.25));
    if (uPrim == 4) return sdCapsule(p, vec3(-0.5, 0.0, 0.0), vec3(0.5, 0.2, 0.0), 0.3);
    if (uPrim == 5) return sdCappedCylinder(p, 1.0, 0.5);
    if (uPrim == 6) return sdOctahedron(p, 1.0);
    if (uPrim == 7) return sdPlane(p, normalize(vec3(1.0, 2.0, 2.0)), -0.5);
    if (uPrim == 8) return sdCone(p, normalize(vec2(0.5, 1.0)), 1.0);
    if (uPrim == 10) return sdHexPrism(p, vec2(0.6, 0.4));
    if (uPrim == 11) return sdEllipsoid(p, vec3(1.0, 0.5, 0.25));
    // 12, 13: uniform scale by 1e-3 and 1e3 of a box (distance multiplied back)
    if (uPrim == 12) return opScaled(sdBox(scaleUniform(p, 1e-3), vec3(1.0, 0.5, 0.25)), 1e-3);
    if (uPrim == 13) return opScaled(sdBox(scaleUniform(p, 1e3), vec3(1.0, 0.5, 0.25)), 1e3);
    // 14: spheres of radius 0.5 repeated every 2 units, centred on the lattice points
    if (uPrim == 14) return sdSphere(opRepetition(p, vec3(2.0)), 0.5);
    // 9: non-uniform scale of a unit sphere (an ellipsoid bound)
    vec3 s = vec3(1.0, 0.5, 0.25);
    if (uPrim == 9) return opScaledNonUniform(sdSphere(scaleNonUniform(p, s), 1.0), s);
    // An index no row has: NaN, which the case reports as a failure, never another shape.
    return uintBitsToFloat(0x7fc00000u);
}

void main() {
    vec3 p = probeIn0().xyz;
    float d = prim(p);
    probeWrite(vec4(d, flag(isnan(d) || isinf(d)), 0.0, 0.0), vec4(0.0), vec4(0.0), vec4(0.0));
}
