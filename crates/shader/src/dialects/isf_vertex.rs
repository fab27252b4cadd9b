//! An ISF file's own vertex stage: the `.vs` beside the `.fs`, wrapped as ISF's reference
//! renderer wraps it (GLSL ES 1.00: `isf_vertShaderInit()` declared before the file and
//! defined after it, setting `gl_Position`, `isf_FragNormCoord` and `isf_fragCoord`; the
//! file's inputs declared as in the fragment stage), with a map so an error names the `.vs`
//! file's own line. marchlab's full-screen triangle feeds it (`a_position`).

use std::path::Path;

use crate::source_map::{Loc, SourceMap};

/// The vertex source for `vs_text` (the file at `vs_path`) of an ISF file whose fragment
/// preamble is `preamble` (its uniform lines are the inputs), v1 names upgraded when `v1`.
pub fn vertex_source(
    preamble: &str,
    vs_text: &str,
    vs_path: &Path,
    v1: bool,
) -> (String, SourceMap) {
    let mut map = SourceMap::new();
    let file = map.file_index(vs_path);
    let mut out = String::new();
    let generated = |out: &mut String, map: &mut SourceMap, line: &str| {
        out.push_str(line);
        out.push('\n');
        map.lines.push(Loc {
            file: 0,
            line: map.lines.len() as u32 + 1,
        });
    };
    for line in [
        "#version 100",
        "precision highp float;",
        "precision highp int;",
        "void isf_vertShaderInit();",
        "attribute vec2 a_position;",
        "uniform int PASSINDEX;",
        "uniform vec2 RENDERSIZE;",
        "varying vec2 isf_FragNormCoord;",
        "vec2 isf_fragCoord;",
    ] {
        generated(&mut out, &mut map, line);
    }
    let builtin = ["PASSINDEX;", "RENDERSIZE;"];
    for line in preamble.lines().filter(|l| l.starts_with("uniform ")) {
        if !builtin.iter().any(|b| line.ends_with(b)) && !line.contains(" TIME") {
            generated(&mut out, &mut map, line);
        }
    }
    if v1 {
        generated(
            &mut out,
            &mut map,
            "#define vv_vertShaderInit isf_vertShaderInit",
        );
        generated(
            &mut out,
            &mut map,
            "#define vv_FragNormCoord isf_FragNormCoord",
        );
    }
    for (i, line) in vs_text.lines().enumerate() {
        out.push_str(line);
        out.push('\n');
        map.lines.push(Loc {
            file,
            line: i as u32 + 1,
        });
    }
    // The definition after the file: what goes wrong there is the file's unfinished end (a
    // missing brace or parenthesis), so it is reported at the file's last line.
    let last = vs_text.lines().count().max(1) as u32;
    for line in [
        "void isf_vertShaderInit(void) {",
        "    gl_Position = vec4(a_position, 0.0, 1.0);",
        "    isf_FragNormCoord = vec2((gl_Position.x + 1.0) / 2.0, (gl_Position.y + 1.0) / 2.0);",
        "    isf_fragCoord = floor(isf_FragNormCoord * RENDERSIZE);",
        "}",
    ] {
        out.push_str(line);
        out.push('\n');
        map.lines.push(Loc { file, line: last });
    }
    (out, map)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_lines_map_to_the_vs_and_the_inputs_are_declared() {
        let preamble = "precision highp float;\nuniform int PASSINDEX;\nuniform vec2 RENDERSIZE;\nuniform float TIME;\nuniform float level = 0.5; // @slider(0.0, 1.0)\n";
        let vs = "varying vec2 warped;\nvoid main() {\n    isf_vertShaderInit();\n    warped = isf_FragNormCoord * level;\n}\n";
        let (src, map) = vertex_source(preamble, vs, Path::new("/x/a.vs"), false);
        assert!(src.starts_with("#version 100\n"));
        assert_eq!(src.matches("uniform vec2 RENDERSIZE;").count(), 1);
        assert!(src.contains("uniform float level = 0.5;"));
        assert!(!src.contains("TIME"));
        let at = src
            .lines()
            .position(|l| l.contains("warped = "))
            .unwrap_or(0) as u32
            + 1;
        assert_eq!(map.output_line(at), Some((Path::new("/x/a.vs"), 4)));
        assert_eq!(map.lines.len(), src.lines().count());
        let (v1, _) = vertex_source(
            preamble,
            "void main() { vv_vertShaderInit(); }",
            Path::new("a.vs"),
            true,
        );
        assert!(v1.contains("#define vv_vertShaderInit isf_vertShaderInit"));
    }
}
