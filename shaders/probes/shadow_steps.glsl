// shadow_steps.glsl — probe: one shadow ray's steps, replayed by the driver. Each pixel is
// (ray, k): the library's shadow ray (shadowBegin / shadowStep, the code shadowRay() runs)
// for k steps, then step k: where it read the field, the value, the penumbra so far. Input
// 1's w packs k * 2 + soft. With PROBE_SETUP the ray is the renderer's own (shadowSetup:
// origin offset, bound test and, with shadow_exit, the clip at the penumbra-inflated bound)
// towards a point light at input 0's xyz + input 1's xyz * maxt.
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

void main() {
    vec4 a = probeIn0();
    vec4 b = probeIn1();
    vec3 ro = a.xyz;
    float maxt = a.w;
    vec3 rd = normalize(b.xyz);
    int code = int(b.w);
    int k = code / 2;
    bool soft = code % 2 == 1;
    float k0 = 0.0;
#ifdef FX_SOFT_SHADOWS
    k0 = uShadowK;
#endif
#ifdef PROBE_SETUP
    ShadeOptions o = defaultOptions();
    o.shadows = soft ? 2 : 1;
    ShadowRay s = shadowSetup(ro, rd, rd, maxt, o);
#else
    ShadowRay s = shadowBegin(ro, rd, 0.01, maxt, soft, k0);
#endif
    for (int i = 0; i < k && !s.done; i++) {
        shadowStep(s, mapShadow(shadowPoint(s), s.rd));
    }
    bool evaluated = !s.done;
    float t = s.t;
    float h = 0.0;
    if (evaluated) {
        h = mapShadow(shadowPoint(s), s.rd);
        shadowStep(s, h);
    }
    probeWrite(vec4(t, h, s.res, s.t),
               vec4(flag(evaluated), flag(s.done), s.lit, s.maxt),
               vec4(s.ro, 0.0),
               vec4(0.0));
}
