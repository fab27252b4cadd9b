//! Each exported pass as Shadertoy's WebGL2 compiles it: Shadertoy's own header (GLSL ES
//! 3.00, its uniforms, each channel declared as its input's sampler type), the Common code,
//! the pass, and Shadertoy's `main` for that kind of pass. The driver compiles this text
//! before an export is called done; [`webgl_lint`] refuses what WebGL2 refuses and a desktop
//! driver's ES compiler lets through. GL-free: strings in, strings out.

use std::sync::OnceLock;

use regex::Regex;

use super::check;
use super::out::{Exported, Origin, Pass, PassRole};
use super::rewrite::Line;
use super::ExportError;

/// Shadertoy's header before the channels (its order, as its page writes it).
const HEADER: &str = "#version 300 es
#ifdef GL_ES
precision highp float;
precision highp int;
precision mediump sampler3D;
#endif
#define HW_PERFORMANCE 1
uniform vec3 iResolution;
uniform float iTime;
uniform float iChannelTime[4];
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform vec3 iChannelResolution[4];
uniform int iFrame;
uniform float iTimeDelta;
uniform float iFrameRate;";

const IMAGE_MAIN: &str = "out vec4 shadertoy_out_color;
void main() {
    shadertoy_out_color = vec4(1.0, 1.0, 1.0, 1.0);
    vec4 color = vec4(1e20);
    mainImage(color, gl_FragCoord.xy);
    shadertoy_out_color = vec4(color.xyz, 1.0);
}";

const BUFFER_MAIN: &str = "out vec4 shadertoy_out_color;
void main() {
    shadertoy_out_color = vec4(1.0, 1.0, 1.0, 1.0);
    vec4 color = vec4(1e20);
    mainImage(color, gl_FragCoord.xy);
    shadertoy_out_color = color;
}";

const CUBE_MAIN: &str = "uniform vec4 unViewport;
uniform vec3 unCorners[5];
out vec4 shadertoy_out_color;
void main() {
    shadertoy_out_color = vec4(1.0, 1.0, 1.0, 1.0);
    vec4 color = vec4(1e20);
    vec3 ro = unCorners[4];
    vec2 uv = (gl_FragCoord.xy - unViewport.xy) / unViewport.zw;
    vec3 rd = normalize(mix(mix(unCorners[0], unCorners[1], uv.x), mix(unCorners[3], unCorners[2], uv.x), uv.y) - ro);
    mainCubemap(color, gl_FragCoord.xy - unViewport.xy, ro, rd);
    shadertoy_out_color = color;
}";

const SOUND_MAIN: &str = "uniform float iBlockOffset;
out vec4 outColor;
void main() {
    float t = iBlockOffset + ((gl_FragCoord.x - 0.5) + (gl_FragCoord.y - 0.5) * 512.0) / iSampleRate;
    vec2 y = MARCHLAB_SOUND_CALL;
    vec2 v = floor((0.5 + 0.5 * y) * 65536.0);
    vec2 vl = mod(v, 256.0) / 255.0;
    vec2 vh = floor(v / 256.0) / 255.0;
    outColor = vec4(vl.x, vh.x, vl.y, vh.y);
}";

/// One pass wrapped as Shadertoy wraps it, and where each of its lines came from.
#[derive(Clone, Debug)]
pub struct WebglSource {
    /// Which pass.
    pub role: PassRole,
    /// The whole fragment shader.
    pub text: String,
    /// Per line of `text`: the user's file and line (`None`: Shadertoy's wrapper or code
    /// the exporter wrote), and the line in the exported pass (0: not the pass's own).
    pub lines: Vec<(Origin, u32)>,
}

/// `pass` of `exported` as Shadertoy's WebGL2 compiles it.
pub fn webgl_source(exported: &Exported, pass: &Pass) -> WebglSource {
    let mut text = String::new();
    let mut lines: Vec<(Origin, u32)> = Vec::new();
    let mut push = |t: &str, origin: Origin, own: u32| {
        text.push_str(t);
        text.push('\n');
        lines.push((origin, own));
    };
    for l in HEADER.lines() {
        push(l, None, 0);
    }
    for c in 0..4 {
        push(
            &format!("uniform {} iChannel{c};", pass.sampler(c)),
            None,
            0,
        );
    }
    if let Some((common, origins)) = &exported.common {
        for (i, l) in common.lines().enumerate() {
            push(l, origins.get(i).cloned().flatten(), 0);
        }
    }
    for (i, l) in pass.code.lines().enumerate() {
        push(l, pass.origins.get(i).cloned().flatten(), i as u32 + 1);
    }
    let main = match pass.role {
        PassRole::Image => IMAGE_MAIN.to_string(),
        PassRole::Buffer(_) => BUFFER_MAIN.to_string(),
        PassRole::Cube => CUBE_MAIN.to_string(),
        PassRole::Sound => SOUND_MAIN.replace(
            "MARCHLAB_SOUND_CALL",
            if crate::dialects::shadertoy::sound::by_time(&pass.code) {
                "mainSound(t)"
            } else {
                "mainSound(int(t * iSampleRate + 0.5), t)"
            },
        ),
    };
    for l in main.lines() {
        push(l, None, 0);
    }
    WebglSource {
        role: pass.role,
        text,
        lines,
    }
}

/// What WebGL2 refuses in `source` although a desktop driver's GLSL ES 3.00 compiler may
/// accept it: each rule named, at the user's file and line.
pub fn webgl_lint(source: &WebglSource) -> Result<(), ExportError> {
    let lines: Vec<Line> = source
        .text
        .lines()
        .zip(&source.lines)
        .map(|(t, (origin, _))| Line {
            text: t.to_string(),
            at: origin.clone(),
        })
        .collect();
    let user: Vec<&Line> = lines.iter().filter(|l| l.at.is_some()).collect();
    let mut depth = 0i32;
    for l in &user {
        let code = l.text.split("//").next().unwrap_or("");
        if depth == 0 {
            if let Some(m) = global_out().captures(code) {
                return Err(refused(l, format!("a pass may not declare its own output (`out {} {}`): Shadertoy declares the pass's one output and WebGL2 refuses a second without a location; write the colour to mainImage's `fragColor`", &m[1], &m[2])));
            }
        }
        if let Some(name) = entry_macro()
            .captures(code)
            .and_then(|c| c.get(1).or_else(|| c.get(2)))
        {
            let name = name.as_str();
            let what = if name == "main" {
                "`#define main …` renames the `void main()` Shadertoy writes after your code, so the pass has no main: delete the define".to_string()
            } else {
                format!("a function-like macro named `{name}`: Shadertoy calls `{name}(…)` after your code, and the macro turns that call into a definition; define the function `{name}` instead")
            };
            return Err(refused(l, what));
        }
        if let Some(m) = es1_builtin().captures(code) {
            if !defines_fn(&user, &m[1]) {
                return Err(refused(l, format!("`{}` is a GLSL ES 1.00 built-in that GLSL ES 3.00 (WebGL2, Shadertoy) does not have: write `{}`", &m[1], es3_name(&m[1]))));
            }
        }
        if let Some(m) = array_of_arrays().find(code) {
            return Err(refused(l, format!("arrays of arrays (`{}`) are GLSL ES 3.10; WebGL2 compiles GLSL ES 3.00: flatten it to one array (index i * N + j)", m.as_str().trim())));
        }
        depth += code.matches('{').count() as i32 - code.matches('}').count() as i32;
    }
    let expanded = marchlab_shader::macros::expand_lines(
        &lines.iter().map(|l| l.text.as_str()).collect::<Vec<_>>(),
    );
    let expanded: Vec<Line> = expanded
        .into_iter()
        .zip(&lines)
        .map(|(text, l)| Line {
            text,
            at: l.at.clone(),
        })
        .collect();
    check::struct_choice(&expanded)
}

fn refused(l: &Line, what: String) -> ExportError {
    let (file, line) =
        l.at.clone()
            .unwrap_or_else(|| (std::path::PathBuf::from("<marchlab generated>"), 0));
    ExportError::Construct { file, line, what }
}

/// Whether the user's lines define a function `name` (it then shadows no built-in).
fn defines_fn(lines: &[&Line], name: &str) -> bool {
    let Ok(decl) = Regex::new(&format!(
        r"^\s*(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+{name}\s*\("
    )) else {
        return false;
    };
    lines.iter().any(|l| {
        decl.captures(&l.text)
            .is_some_and(|c| !["return", "else", "case"].contains(&&c[1]))
    })
}

/// The GLSL ES 3.00 name of an ES 1.00 texture built-in.
fn es3_name(es1: &str) -> &'static str {
    match es1 {
        n if n.contains("Proj") && n.contains("Lod") => "textureProjLod",
        n if n.contains("Proj") => "textureProj",
        n if n.contains("Grad") => "textureGrad",
        n if n.contains("Lod") => "textureLod",
        _ => "texture",
    }
}

fn es1_builtin() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    R.get_or_init(|| {
        Regex::new(r"\b(texture2D(?:Lod|Proj|ProjLod)?(?:EXT)?|textureCube(?:Lod)?(?:EXT)?|texture2DGradEXT|textureCubeGradEXT|shadow2D(?:Proj)?(?:EXT)?)\s*\(")
            .expect("pattern")
    })
}

/// `#define mainImage(…)` (golfed), `#define mainSound(…)`, `#define mainCubemap(…)`,
/// `#define main …`: each breaks the call Shadertoy's `main` makes.
fn entry_macro() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    R.get_or_init(|| {
        Regex::new(
            r"^\s*#\s*define\s+(mainImage|mainSound|mainCubemap)\(|^\s*#\s*define\s+(main)\b",
        )
        .expect("pattern")
    })
}

fn global_out() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    R.get_or_init(|| {
        Regex::new(r"^\s*(?:layout\s*\([^)]*\)\s*)?(?:(?:highp|mediump|lowp|flat|smooth|centroid)\s+)*out\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)")
            .expect("pattern")
    })
}

fn array_of_arrays() -> &'static Regex {
    static R: OnceLock<Regex> = OnceLock::new();
    R.get_or_init(|| {
        // A declaration's type or name followed by two sizes: `float a[2][3]`, `vec3[2][2]`.
        Regex::new(r"\b(?:float|int|uint|bool|[iub]?vec[234]|mat[234](?:x[234])?)\s*(?:\w+\s*)?\[[^\]\[]*\]\s*\[")
            .expect("pattern")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(code: &str) -> WebglSource {
        let exported = Exported::single(
            "t".into(),
            (
                code.into(),
                super::super::origins_of(std::path::Path::new("p.glsl"), code),
            ),
            Vec::new(),
            Vec::new(),
        );
        webgl_source(&exported, &exported.passes[0])
    }

    #[test]
    fn each_webgl2_rule_is_refused_at_its_line_and_legal_code_is_not() {
        let main = "void mainImage(out vec4 o, in vec2 u) { o = vec4(0.0); }\n";
        for (code, want) in [
            ("out vec4 outColor;\n", "p.glsl:1: error: a pass may not declare its own output"),
            ("float g[2][3];\n", "p.glsl:1: error: arrays of arrays"),
            ("#define mainImage(o, u) void mainImage(out vec4 o, vec2 u)\n", "p.glsl:1: error: a function-like macro named `mainImage`"),
            ("#define main mainImage\n", "p.glsl:1: error: `#define main …`"),
            ("vec4 f() { return texture2D(iChannel0, vec2(0.0)); }\n", "p.glsl:1: error: `texture2D` is a GLSL ES 1.00 built-in"),
            ("vec4 f() {\n    return texture2D(iChannel0, vec2(0.0));\n}\n", "p.glsl:2: error: `texture2D` is a GLSL ES 1.00 built-in"),
            ("void f() {\n    vec3[2][2] a;\n}\n", "p.glsl:2: error: arrays of arrays"),
            ("struct H { float d; };\n#define PICK(a, b) (a.d < b.d ? a : b)\nH f(H a, H b) {\n    return PICK(a, b);\n}\n", "p.glsl:4: error: `?:` choosing between structs"),
        ] {
            let e = webgl_lint(&source(&format!("{code}{main}"))).expect_err(code).to_string();
            assert!(e.starts_with(want), "{code}: {e}");
        }
        for ok in [
            "float m(mat3 a) { return a[0][1]; }\n",
            "void g(out float x) { x = 1.0; }\n",
            "float v[4];\n",
            "vec4 textureCube(vec2 p) { return vec4(p, 0.0, 1.0); }\nvec4 g() { return textureCube(vec2(1.0)); }\n",
            "struct H { float d; };\nH f(H a, H b) { return H(a.d < b.d ? a.d : b.d); }\n",
        ] {
            assert!(webgl_lint(&source(&format!("{ok}{main}"))).is_ok(), "{ok}");
        }
    }

    #[test]
    fn the_wrap_is_shadertoys_and_maps_each_line_back() {
        let s = source("void mainImage(out vec4 o, in vec2 u) {\n    o = vec4(1.0);\n}\n");
        assert!(s.text.starts_with("#version 300 es\n"));
        assert!(s.text.contains("uniform sampler2D iChannel3;\n"));
        assert!(s.text.contains("mainImage(color, gl_FragCoord.xy);"));
        let at = s
            .text
            .lines()
            .position(|l| l == "    o = vec4(1.0);")
            .expect("line");
        assert_eq!(s.lines[at], (Some(("p.glsl".into(), 2)), 2));
    }
}
