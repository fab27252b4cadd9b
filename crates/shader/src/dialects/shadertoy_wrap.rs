//! The Shadertoy wrapper: the uniforms a pass may read and the `main` that calls its
//! `mainImage`, so a pass pasted from Shadertoy compiles as it is.

use std::fmt::Write as _;

use crate::glsl_scan::declared_uniforms;
use crate::source_map::Loc;

// HW_PERFORMANCE 1, as Shadertoy defines it on desktop: `#if HW_PERFORMANCE==0` picks a
// pass's mobile branch only where Shadertoy would.
const PREAMBLE: &str = "#define HW_PERFORMANCE 1
uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform float iFrameRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
uniform vec2 uTileOffset;
uniform vec2 uJitter;
layout(location = 0) out vec4 marchlab_FragColor;
layout(location = 1) out vec4 marchlab_Stats;";

// A cube pass draws each face in turn (`uCubeFace`, GL's order +X, -X, +Y, -Y, +Z, -Z);
// each texel looks along the direction GL maps to it (`cubemap.rs`'s face_direction).
const MAIN: &str = "#ifdef MARCHLAB_CUBE_PASS
uniform int uCubeFace;
vec3 marchlab_CubeDir(vec2 fc) {
    vec2 c = fc / iResolution.xy * 2.0 - 1.0;
    float s = c.x, t = c.y;
    if (uCubeFace == 0) return vec3(1.0, -t, -s);
    if (uCubeFace == 1) return vec3(-1.0, -t, s);
    if (uCubeFace == 2) return vec3(s, 1.0, t);
    if (uCubeFace == 3) return vec3(s, -1.0, -t);
    if (uCubeFace == 4) return vec3(s, -t, 1.0);
    return vec3(-s, -t, -1.0);
}
#endif
#ifdef MARCHLAB_SOUND_PASS
// Texel (x, y) of a block holds sample uSoundOffset + y * width + x: left and right.
uniform int uSoundOffset;
#endif
void main() {
#ifdef MARCHLAB_SOUND_PASS
    ivec2 marchlab_Texel = ivec2(gl_FragCoord.xy);
    int marchlab_Sample = uSoundOffset + marchlab_Texel.y * int(iResolution.x) + marchlab_Texel.x;
    float marchlab_Time = float(marchlab_Sample) / iSampleRate;
#ifdef MARCHLAB_SOUND_BY_TIME
    vec2 marchlab_Lr = mainSound(marchlab_Time);
#else
    vec2 marchlab_Lr = mainSound(marchlab_Sample, marchlab_Time);
#endif
    marchlab_FragColor = vec4(marchlab_Lr, 0.0, 1.0);
    marchlab_Stats = vec4(0.0);
#else
    vec4 color = vec4(0.0, 0.0, 0.0, 1.0);
    // One name, not an expression: a macro `mainImage(O, u)` may use `u` unparenthesised.
    vec2 marchlab_FragCoord = gl_FragCoord.xy + uTileOffset + uJitter;
#ifdef MARCHLAB_CUBE_PASS
    mainCubemap(color, marchlab_FragCoord, vec3(0.0), normalize(marchlab_CubeDir(marchlab_FragCoord)));
#else
    mainImage(color, marchlab_FragCoord);
#endif
    // Alpha flags NaN/Inf, as marchlab's own scenes do, so a broken pass is counted.
    marchlab_Stats = vec4(0.0, 0.0, 0.0, any(isnan(color)) || any(isinf(color)) ? 1.0 : 0.0);
#ifdef MARCHLAB_BUFFER_PASS
    marchlab_FragColor = color;
#else
    marchlab_FragColor = vec4(color.rgb, 1.0);
#endif
#endif
}";

/// Lines Shadertoy's WebGL2 header puts before Common and the pass (its version, precisions,
/// `HW_PERFORMANCE`, uniforms and four channels, as tests/browser/pass_header.glsl and the
/// exporter's wrapper write them): `__LINE__` counts from there.
pub const SHADERTOY_HEADER_LINES: u32 = 21;

/// The sampler type a channel is declared with, from what it is bound to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ChannelSampler {
    /// Buffers, images, the keyboard, an empty channel.
    #[default]
    Flat,
    /// A volume.
    Volume,
    /// A cubemap.
    Cube,
}

impl ChannelSampler {
    /// The GLSL type.
    pub fn glsl(self) -> &'static str {
        match self {
            Self::Flat => "sampler2D",
            Self::Volume => "sampler3D",
            Self::Cube => "samplerCube",
        }
    }
}

/// The preamble's lines a pass of `body` does not declare itself, one per line, each
/// channel declared as `samplers` says: a shader that declares `iChannel0` itself runs on
/// Shadertoy too.
pub(crate) fn preamble(body: &str, samplers: &[ChannelSampler; 4]) -> String {
    let own = declared_uniforms(body);
    let mut out = String::new();
    for l in PREAMBLE.lines() {
        let name = l
            .trim_end_matches(';')
            .split_whitespace()
            .last()
            .unwrap_or("");
        let name = name.split('[').next().unwrap_or(name);
        if l.starts_with("uniform ") && own.contains(name) {
            continue;
        }
        let channel = name
            .strip_prefix("iChannel")
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|_| l.starts_with("uniform sampler2D"));
        match channel {
            Some(n) => {
                let _ = writeln!(out, "uniform {} iChannel{n};", samplers[n].glsl());
            }
            None => {
                out.push_str(l);
                out.push('\n');
            }
        }
    }
    out
}

/// The `main` that calls a Shadertoy pass's `mainImage`, mapped to the generated file 0.
pub(crate) fn append_main(source: &mut String, lines: &mut Vec<Loc>) {
    let start = lines.len() as u32 + 2;
    let _ = writeln!(source, "#line {start} 0");
    lines.push(Loc {
        file: 0,
        line: start - 1,
    });
    for (i, l) in MAIN.lines().enumerate() {
        source.push_str(l);
        source.push('\n');
        lines.push(Loc {
            file: 0,
            line: start + i as u32,
        });
    }
}
