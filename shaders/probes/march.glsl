// march.glsl — probe: the library's marcher, normals and a tiny fixed-step reference march
// (first sign change of the field, refined by bisection) along host-chosen rays.
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

uniform float uRefStep = 0.0;

void main() {
    vec4 a = probeIn0();
    vec4 b = probeIn1();
    vec3 ro = a.xyz;
    float tmax = a.w;
    vec3 rd = normalize(b.xyz);
    March r = march(ro, rd, 0.0, tmax, 1.0);
    int evals = gEvals;
    vec3 p = ro + rd * r.t;
    vec3 n = hitNormal(r, p, r.t);
    int normalEvals = gEvals - evals;
    float tref = -1.0;
    if (uRefStep > 0.0) {
        for (float t = 0.0; t <= tmax; t += uRefStep) {
            if (map(ro + rd * t) < 0.0) {
                float lo = max(0.0, t - uRefStep), hi = t;
                for (int k = 0; k < 40; k++) {
                    float mid = 0.5 * (lo + hi);
                    if (map(ro + rd * mid) < 0.0) hi = mid; else lo = mid;
                }
                tref = hi;
                break;
            }
        }
    }
    bool bad = isnan(r.t) || isinf(r.t) || any(isnan(n)) || any(isinf(n));
    probeWrite(vec4(r.t, flag(r.hit), flag(r.exhausted), float(r.steps)),
               vec4(flag(r.stalled), flag(r.plane), float(evals), flag(bad)),
               vec4(n, length(n)),
               vec4(tref, float(normalEvals), 0.0, 0.0));
}
