// render.glsl — probe: the renderer's bounce loop (render()) along host-chosen rays; the
// linear colour before gamma. Needs FX_REFLECTION.
#include "../lib/prelude.glsl"
#include "harness.glsl"
#include "scenes.glsl"
#include "../lib/core.glsl"

void main() {
    vec3 ro = probeIn0().xyz;
    vec3 rd = normalize(probeIn1().xyz);
    March first;
    vec3 n;
    vec3 c = render(ro, rd, defaultOptions(), first, n);
    probeWrite(vec4(c, first.hit ? first.t : -1.0), vec4(n, 0.0), vec4(0.0), vec4(0.0));
}
