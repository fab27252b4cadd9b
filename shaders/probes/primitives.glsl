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
    if (uPrim == 5) return sdCylinder(p, 0.5, 1.0);
    if (uPrim == 6) return sdOctahedron(p, 1.0);
    if (uPrim == 7) return sdPlane(p, normalize(vec3(1.0, 2.0, 2.0)), 0.5);
    if (uPrim == 8) return sdCone(p, 0.5, 1.0);
    // 9: non-uniform scale of a unit sphere (an ellipsoid bound)
    vec3 s = vec3(1.0, 0.5, 0.25);
    return opScaledNonUniform(sdSphere(scaleNonUniform(p, s), 1.0), s);
}

void main() {
    vec3 p = probeIn0().xyz;
    float d = prim(p);
    probeWrite(vec4(d, flag(isnan(d) || isinf(d)), 0.0, 0.0), vec4(0.0), vec4(0.0), vec4(0.0));
}
