// harness.glsl — selftest probes: each pixel is one sample. Inputs come from two RGBA32F
// textures the host fills in f64 → f32; outputs go raw to the RGBA32F stats target,
// one vec4 per pass (uProbeOut selects which).

uniform sampler2D uInput0;
uniform sampler2D uInput1;
uniform int uProbeOut;

vec4 probeIn0() { return texelFetch(uInput0, ivec2(gl_FragCoord.xy), 0); }
vec4 probeIn1() { return texelFetch(uInput1, ivec2(gl_FragCoord.xy), 0); }

void probeWrite(vec4 o0, vec4 o1, vec4 o2, vec4 o3) {
    fragStats = uProbeOut == 0 ? o0 : uProbeOut == 1 ? o1 : uProbeOut == 2 ? o2 : o3;
    fragColor = vec4(0.0, 0.0, 0.0, 1.0);
}

float flag(bool b) { return b ? 1.0 : 0.0; }
