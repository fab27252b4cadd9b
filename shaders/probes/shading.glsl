// shading.glsl — probe: soft/hard shadows, ambient occlusion and normals at host-chosen
// points (needs FX_SOFT_SHADOWS and FX_AO).
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

void main() {
    vec4 a = probeIn0();
    vec4 b = probeIn1();
    vec3 p = a.xyz;
    vec3 dir = normalize(b.xyz);
    float soft = softShadow(p, dir, a.w, 20.0, uShadowK);
    float hard = hardShadow(p, dir, a.w, 20.0);
    float ao = ambientOcclusion(p, dir);
    vec3 n = calcNormal(p, b.w);
    bool bad = isnan(soft) || isinf(soft) || isnan(ao) || isinf(ao) || any(isnan(n));
    probeWrite(vec4(soft, hard, ao, flag(bad)), vec4(n, length(n)), vec4(0.0), vec4(0.0));
}
