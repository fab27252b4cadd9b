// steps.glsl — probe: one primary ray's sphere-tracing steps, replayed by the driver. Each
// pixel is (ray, k): it runs the library's marcher (marchBegin / marchStep, the code march()
// runs) for k steps, then records step k: where it evaluated the field, what it read and
// the step it chose. The host reassembles each ray's steps and checks them in f64.
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

void main() {
    vec4 a = probeIn0();
    vec4 b = probeIn1();
    vec3 ro = a.xyz;
    float tmax = a.w;
    vec3 rd = normalize(b.xyz);
    int k = int(b.w);
    MarchState s = marchBegin(ro, rd, 0.0, tmax, 1.0);
    for (int i = 0; i < k && !s.done; i++) {
        marchStep(s, mapMarch(marchPoint(s)));
    }
    bool evaluated = !s.done;
    float t = s.t;
    float d = 0.0;
    if (evaluated) {
        d = mapMarch(marchPoint(s));
        marchStep(s, d);
    }
    probeWrite(vec4(t, d, s.omega, s.stepLength),
               vec4(flag(evaluated), flag(s.done), flag(s.r.hit), s.r.t),
               vec4(s.t, float(s.r.steps), 0.0, 0.0),
               vec4(0.0));
}
