// optics.glsl — probe: refraction directions, Fresnel, and the double refraction through
// a sphere (needs FX_REFRACTION). uMode 0: a = (d, n1), b = (normal, n2);
// uMode 1: a = ray origin, b = ray direction into the scene-0 sphere of index uIor.
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

uniform int uMode;
uniform float uIor = 1.5;

void main() {
    vec4 a = probeIn0();
    vec4 b = probeIn1();
    if (uMode == 0) {
        bool tir;
        vec3 d = normalize(a.xyz);
        vec3 n = normalize(b.xyz);
        vec3 t = refractDir(d, n, a.w, b.w, tir);
        float f = fresnelSchlick(-dot(d, n), a.w, b.w);
        probeWrite(vec4(t, flag(tir)), vec4(f, length(t), 0.0, 0.0), vec4(0.0), vec4(0.0));
        return;
    }
    vec3 ro = a.xyz;
    vec3 rd = normalize(b.xyz);
    March r = march(ro, rd, 0.0, 100.0, 1.0);
    vec3 p = ro + rd * r.t;
    vec3 n = calcNormal(p, r.t);
    vec3 q, d;
    float inside = refractThrough(p, rd, n, uIor, surfaceOffset(r.t), r.t, q, d);
    probeWrite(vec4(d, inside), vec4(q, flag(r.hit)), vec4(0.0), vec4(0.0));
}
