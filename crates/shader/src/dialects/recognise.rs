//! Which home a fragment shader was written for, read from its source: marchlab's own
//! `main`, a Shadertoy pass (`mainImage`), glslCanvas / glslViewer / The Book of Shaders
//! (`u_time`, `u_resolution`, `gl_FragColor`), GLSL Sandbox (`time`, `resolution`,
//! `gl_FragColor`), ISF (a JSON header comment) or the VS Code "Shader Toy" extension (its
//! `#iChannel0 "…"`, `#iUniform`, `#iKeyboard` directives). marchlab runs the first four (a
//! glslCanvas or GLSL Sandbox file as GLSL ES 1.00, as WebGL 1 compiles it); a file of another is refused at
//! the line that shows it, with how to port it, instead of compiling as something it is not
//! (in marchlab's GLSL 3.30, ES 1.00's `gl_FragColor` goes nowhere and its uniforms are never
//! set: a NaN image that exits 0). GL-free.

use std::sync::OnceLock;

use regex::Regex;

/// A shader's home.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// marchlab's own: a complete `main` writing `fragColor`.
    Marchlab,
    /// A Shadertoy pass: `mainImage` and no `main`.
    Shadertoy,
    /// glslCanvas, glslViewer and The Book of Shaders: `u_resolution`, `u_time`, `u_mouse`.
    GlslCanvas,
    /// GLSL Sandbox and twigl's classic mode: `resolution`, `time`, `mouse`.
    GlslSandbox,
    /// The Interactive Shader Format: a JSON header in the first comment.
    Isf,
    /// The VS Code "Shader Toy" extension: Shadertoy plus in-file directives.
    VsCodeShaderToy,
}

impl Dialect {
    /// Every dialect, in the order the rule tries them.
    pub const ALL: [Dialect; 6] = [
        Self::Isf,
        Self::VsCodeShaderToy,
        Self::Shadertoy,
        Self::GlslCanvas,
        Self::GlslSandbox,
        Self::Marchlab,
    ];

    /// Its `--dialect` name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Marchlab => "marchlab",
            Self::Shadertoy => "shadertoy",
            Self::GlslCanvas => "glslcanvas",
            Self::GlslSandbox => "glslsandbox",
            Self::Isf => "isf",
            Self::VsCodeShaderToy => "vscode",
        }
    }

    /// The dialect `--dialect NAME` names.
    pub fn parse(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|d| d.name() == name)
            .ok_or_else(|| {
                let known: Vec<&str> = Self::ALL.iter().map(|d| d.name()).collect();
                format!("--dialect {name}: unknown; use {}", known.join(", "))
            })
    }

    /// What the user knows it as.
    pub fn title(self) -> &'static str {
        match self {
            Self::Marchlab => "marchlab",
            Self::Shadertoy => "Shadertoy",
            Self::GlslCanvas => "glslCanvas / The Book of Shaders",
            Self::GlslSandbox => "GLSL Sandbox",
            Self::Isf => "ISF (Interactive Shader Format)",
            Self::VsCodeShaderToy => "VS Code Shader Toy",
        }
    }

    /// Whether marchlab runs it.
    pub fn runs(self) -> bool {
        matches!(
            self,
            Self::Marchlab
                | Self::Shadertoy
                | Self::GlslCanvas
                | Self::GlslSandbox
                | Self::Isf
                | Self::VsCodeShaderToy
        )
    }

    /// The `#version` a file of it without one is compiled with, where that is not marchlab's
    /// or Shadertoy's: GLSL ES 1.00 for glslCanvas, GLSL Sandbox and ISF, as WebGL 1 compiles
    /// it.
    pub fn version(self) -> Option<&'static str> {
        matches!(self, Self::GlslCanvas | Self::GlslSandbox | Self::Isf).then_some("#version 100")
    }

    /// How to port a file of this dialect to one marchlab runs.
    pub fn port_hint(self) -> &'static str {
        match self {
            Self::Marchlab
            | Self::Shadertoy
            | Self::GlslCanvas
            | Self::GlslSandbox
            | Self::Isf
            | Self::VsCodeShaderToy => "",
        }
    }
}

/// What [`recognise`] found: the dialect and the 1-based line and text that show it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Recognised {
    /// The dialect.
    pub dialect: Dialect,
    /// The line that shows it (1-based; 1 when nothing in particular does).
    pub line: usize,
    /// What on that line shows it.
    pub marker: String,
    /// Chosen by `--dialect`, not by the rule.
    pub forced: bool,
    /// Another dialect's marker in the same file (dialect, line, text): the rule's choice is
    /// named with how to override it.
    pub also: Option<(Dialect, usize, String)>,
}

/// The dialect of `text`: `forced` (`--dialect`) where the source fits it, else the rule's
/// ([`recognise`]); a forced one the source does not fit is refused saying why.
pub fn choose(text: &str, forced: Option<Dialect>) -> Result<Recognised, String> {
    let found = candidates(text);
    let rule = found.first().cloned().unwrap_or_else(|| marchlab(text));
    let Some(want) = forced else {
        return Ok(Recognised {
            also: found
                .iter()
                // ISF writes gl_FragColor: that alone is no sign of glslCanvas there.
                .filter(|c| !(rule.dialect == Dialect::Isf && c.marker.contains("gl_FragColor")))
                // The extension's files are Shadertoy passes with directives.
                .filter(|c| {
                    !(rule.dialect == Dialect::VsCodeShaderToy && c.dialect == Dialect::Shadertoy)
                })
                .find(|c| c.dialect != rule.dialect && c.dialect != Dialect::Marchlab)
                .map(|c| (c.dialect, c.line, c.marker.clone())),
            ..rule
        });
    };
    let code = crate::strip_comments(text);
    let has = |f: &str| crate::glsl_scan::defines_fn(&code, f);
    let fits = match want {
        Dialect::Shadertoy | Dialect::VsCodeShaderToy => has("mainImage") && !has("main"),
        Dialect::Isf => found.iter().any(|c| c.dialect == Dialect::Isf),
        Dialect::Marchlab | Dialect::GlslCanvas | Dialect::GlslSandbox => has("main"),
    };
    if !fits {
        let lacks = match want {
            Dialect::Shadertoy | Dialect::VsCodeShaderToy => {
                "it defines no `mainImage` (or also a `main`)"
            }
            Dialect::Isf => "it opens with no ISF JSON header",
            _ => "it defines no `main`",
        };
        return Err(format!(
            "--dialect {}: {lacks}; the file reads as {} (`{}`): drop --dialect, or use --dialect {}",
            want.name(),
            rule.dialect.title(),
            rule.marker,
            rule.dialect.name()
        ));
    }
    let at = found.iter().find(|c| c.dialect == want);
    Ok(Recognised {
        dialect: want,
        line: at.map_or(1, |c| c.line),
        marker: at.map_or_else(String::new, |c| c.marker.clone()),
        forced: true,
        also: None,
    })
}

fn re(cell: &'static OnceLock<Regex>, pattern: &str) -> &'static Regex {
    cell.get_or_init(|| Regex::new(pattern).unwrap_or_else(|e| panic!("{pattern}: {e}")))
}

/// The dialect of the fragment shader `text` (a file's own text, includes not followed).
pub fn recognise(text: &str) -> Recognised {
    candidates(text)
        .into_iter()
        .next()
        .unwrap_or_else(|| marchlab(text))
}

fn marchlab(_text: &str) -> Recognised {
    Recognised {
        dialect: Dialect::Marchlab,
        line: 1,
        marker: String::new(),
        forced: false,
        also: None,
    }
}

/// Every dialect whose marker `text` shows, the rule's choice first.
fn candidates(text: &str) -> Vec<Recognised> {
    static ISF: OnceLock<Regex> = OnceLock::new();
    static DIRECTIVE: OnceLock<Regex> = OnceLock::new();
    static CANVAS: OnceLock<Regex> = OnceLock::new();
    static SANDBOX: OnceLock<Regex> = OnceLock::new();
    static FRAG_COLOR: OnceLock<Regex> = OnceLock::new();
    // `at` is a byte offset into `hay`: the text itself, or the text without comments (which
    // keeps every newline where it was), whose matches are shown as the line was written.
    let found = |dialect, hay: &str, at: usize, marker: &str| {
        let line = hay[..at].matches('\n').count() + 1;
        // The line as written (stripping comments also strips a `//` inside a string).
        let written = text.lines().nth(line - 1).unwrap_or("").trim();
        let marker = if marker.is_empty() || std::ptr::eq(hay, text) {
            marker.trim()
        } else {
            written
        };
        Recognised {
            dialect,
            line,
            marker: marker.to_string(),
            forced: false,
            also: None,
        }
    };
    let mut out = Vec::new();
    // ISF: the file opens with a comment whose body is a JSON object naming ISF's keys.
    let isf = re(
        &ISF,
        r#"^\s*/\*\s*\{[\s\S]*?"(ISFVSN|INPUTS|PASSES|CATEGORIES)"\s*:"#,
    );
    if let Some(m) = isf.find(text) {
        out.push(found(
            Dialect::Isf,
            text,
            m.start(),
            "/*{ … } (an ISF JSON header)",
        ));
    }
    let code = crate::strip_comments(text);
    let directive = re(
        &DIRECTIVE,
        r#"(?m)^[ \t]*#[ \t]*(iChannel[0-9](::\w+)?|iUniform|iKeyboard)\b[^\n]*"#,
    );
    if let Some(m) = directive.find(&code) {
        out.push(found(
            Dialect::VsCodeShaderToy,
            &code,
            m.start(),
            m.as_str(),
        ));
    }
    let has_main = crate::glsl_scan::defines_fn(&code, "main");
    if !has_main && crate::glsl_scan::defines_fn(&code, "mainImage") {
        let at = code.find("mainImage").unwrap_or(0);
        out.push(found(Dialect::Shadertoy, &code, at, "mainImage"));
    }
    let canvas = re(
        &CANVAS,
        r"(?m)^[ \t]*uniform\s+\w+\s+(u_time|u_resolution|u_mouse|u_delta|u_date|u_frame|u_tex[0-9])\b[^\n]*",
    );
    let canvas = canvas.find(&code);
    if let Some(m) = canvas {
        out.push(found(Dialect::GlslCanvas, &code, m.start(), m.as_str()));
    }
    let writes_frag_color = re(&FRAG_COLOR, r"\bgl_FragColor\b").find(&code);
    let sandbox = re(
        &SANDBOX,
        r"(?m)^[ \t]*uniform\s+\w+\s+(time|resolution|mouse|surfaceSize|backbuffer)\b[^\n]*",
    );
    let sandbox = sandbox.find(&code).filter(|_| writes_frag_color.is_some());
    if let Some(m) = sandbox {
        out.push(found(Dialect::GlslSandbox, &code, m.start(), m.as_str()));
    }
    if let Some(m) = writes_frag_color.filter(|_| has_main && canvas.is_none() && sandbox.is_none())
    {
        // GLSL ES 1.00's output with none of marchlab's: what glslCanvas runs.
        out.push(found(Dialect::GlslCanvas, &code, m.start(), "gl_FragColor"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_home_is_recognised_at_the_line_that_shows_it_and_near_misses_are_not() {
        let table: &[(&str, Dialect, usize)] = &[
            ("#include \"../lib/prelude.glsl\"\nvoid main() { fragColor = vec4(1.0); }", Dialect::Marchlab, 1),
            ("void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }", Dialect::Shadertoy, 1),
            ("#ifdef GL_ES\nprecision mediump float;\n#endif\nuniform vec2 u_resolution;\nuniform float u_time;\nvoid main() { gl_FragColor = vec4(gl_FragCoord.xy / u_resolution, 0.0, 1.0); }", Dialect::GlslCanvas, 4),
            ("precision highp float;\nvoid main() {\n  gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0);\n}", Dialect::GlslCanvas, 3),
            ("precision mediump float;\nuniform float time;\nuniform vec2 mouse;\nuniform vec2 resolution;\nvoid main() { gl_FragColor = vec4(mouse, sin(time), 1.0); }", Dialect::GlslSandbox, 2),
            ("/*{\n  \"DESCRIPTION\": \"x\",\n  \"INPUTS\": [ { \"NAME\": \"level\", \"TYPE\": \"float\" } ]\n}*/\nvoid main() { gl_FragColor = vec4(level); }", Dialect::Isf, 1),
            ("#iChannel0 \"file://tex.png\"\nvoid mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, p); }", Dialect::VsCodeShaderToy, 1),
            ("#include \"common.glsl\"\n#iUniform float speed = 1.0 in { 0.0, 4.0 }\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(speed); }", Dialect::VsCodeShaderToy, 2),
            // Near misses: a uniform named like a sandbox one in marchlab's own main (no
            // gl_FragColor), a commented-out directive, a Shadertoy pass that mentions
            // gl_FragColor in a comment, a JSON-looking comment that is not ISF.
            ("uniform float time; // @slider(0, 1)\nvoid main() { fragColor = vec4(time); }", Dialect::Marchlab, 1),
            ("// #iChannel0 \"file://a.png\"\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }", Dialect::Shadertoy, 2),
            ("// was gl_FragColor\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }", Dialect::Shadertoy, 2),
            ("/*{ \"note\": 1 }*/\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }", Dialect::Shadertoy, 2),
        ];
        for (text, dialect, line) in table {
            let r = recognise(text);
            assert_eq!((r.dialect, r.line), (*dialect, *line), "{text}: {r:?}");
            assert_eq!(r.dialect.runs(), r.dialect.port_hint().is_empty(), "{text}");
        }
        assert_eq!(recognise(table[2].0).marker, "uniform vec2 u_resolution;");
    }

    #[test]
    fn a_forced_dialect_is_taken_where_the_source_fits_and_a_second_marker_is_named() {
        let both = "precision mediump float;\nuniform float u_time;\nuniform float time;\nvoid main() { gl_FragColor = vec4(sin(time + u_time)); }";
        let rule = choose(both, None).expect("rule");
        assert_eq!(
            (rule.dialect, rule.line, rule.forced),
            (Dialect::GlslCanvas, 2, false)
        );
        assert_eq!(
            rule.also,
            Some((Dialect::GlslSandbox, 3, "uniform float time;".into()))
        );
        let forced = choose(both, Some(Dialect::GlslSandbox)).expect("fits");
        assert_eq!(
            (forced.dialect, forced.line, forced.forced),
            (Dialect::GlslSandbox, 3, true)
        );
        assert_eq!(
            choose(both, Some(Dialect::Marchlab)).expect("fits").dialect,
            Dialect::Marchlab
        );
        let e = choose(both, Some(Dialect::Shadertoy)).expect_err("no mainImage");
        assert!(
            e.starts_with("--dialect shadertoy: it defines no `mainImage`"),
            "{e}"
        );
        assert!(e.ends_with("or use --dialect glslcanvas"), "{e}");
        let pass = "void mainImage(out vec4 c, in vec2 p) { c = vec4(0.0); }";
        assert!(choose(pass, Some(Dialect::GlslCanvas))
            .expect_err("no main")
            .contains("defines no `main`"));
        assert!(choose(pass, Some(Dialect::Isf)).is_err());
        assert_eq!(choose(pass, None).expect("rule").also, None);
        for d in Dialect::ALL {
            assert_eq!(Dialect::parse(d.name()), Ok(d));
        }
        assert!(Dialect::parse("book")
            .expect_err("unknown")
            .contains("use isf, vscode"));
    }
}
