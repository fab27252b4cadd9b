//! Property tests of the GL-free parsers: random and mutated inputs never panic, and the
//! assembler's source map sends every emitted line back to the file and line it came from.
//!
//! `cargo test` runs a bounded number of cases (proptest's 256 per property, or
//! `PROPTEST_CASES`); `PROPTEST_CASES=1000000 cargo test --release --test fuzz` is the long
//! run (docs/fuzz.md).

use std::path::{Path, PathBuf};

use marchlab_scene::preset::Preset;
use marchlab_shader::{assemble, parse_uniforms, AssembleOptions};
use marchlab_shader::{map_location, parse_log};
use marchlab_shader::{SourceMap, LINE_STRIDE};
use proptest::prelude::*;

/// Lines that look like GLSL, includes of the other fuzzed files and directives among them.
fn glsl_line() -> impl Strategy<Value = String> {
    prop_oneof![
        "[ -~]{0,40}",
        Just("void main() {}".to_string()),
        Just("void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }".to_string()),
        (0..4usize).prop_map(|i| format!("#include \"f{i}.glsl\"")),
        Just("#include \"nowhere.glsl\"".to_string()),
        Just("#include <bad>".to_string()),
        Just("#version 330 core".to_string()),
        Just("#ifdef FX_AO".to_string()),
        Just("#endif".to_string()),
        Just("\u{feff}// bom".to_string()),
        "uniform (float|int|bool|vec2|vec3) u[A-Z][a-z]{0,3} = [0-9.,() a-z]{0,12}; // @[a-z]{0,6}\\([-0-9., a-z]{0,16}\\)",
    ]
}

fn glsl_file() -> impl Strategy<Value = String> {
    prop::collection::vec(glsl_line(), 0..30).prop_map(|lines| lines.join("\n"))
}

fn write_tree(dir: &Path, files: &[String]) -> PathBuf {
    for (i, text) in files.iter().enumerate() {
        std::fs::write(dir.join(format!("f{i}.glsl")), text).expect("write");
    }
    dir.join("f0.glsl")
}

/// File `index` of `count` that assembles: it includes only later files (no cycles, no
/// missing names), so the round-trip check sees many successes.
fn assemblable_file(index: usize, count: usize) -> impl Strategy<Value = String> {
    let include = if index + 1 < count {
        (index + 1..count)
            .prop_map(|i| format!("#include \"f{i}.glsl\""))
            .boxed()
    } else {
        Just(String::new()).boxed()
    };
    prop::collection::vec(
        prop_oneof![
            6 => "[ -~&&[^#]]{0,40}",
            2 => include,
            1 => Just("\u{feff}\tx".to_string()),
            1 => Just("  #version 330 core".to_string()),
        ],
        0..30,
    )
    .prop_map(|lines| lines.join("\n"))
}

/// What the zero-initialisation of a Shadertoy pass adds to a line.
fn zero_inits() -> &'static regex::Regex {
    static R: std::sync::OnceLock<regex::Regex> = std::sync::OnceLock::new();
    R.get_or_init(|| {
        regex::Regex::new(r" = [a-z0-9]+\(0\)| [A-Za-z_][A-Za-z0-9_]* = [a-z0-9]+\(0\);")
            .expect("pattern")
    })
}

/// One to four files, each including only later ones.
fn assemblable_tree() -> impl Strategy<Value = Vec<String>> {
    (1..5usize).prop_flat_map(|n| (0..n).map(|i| assemblable_file(i, n)).collect::<Vec<_>>())
}

proptest! {
    #[test]
    fn assembler_never_panics_and_its_map_round_trips(
        files in prop_oneof![assemblable_tree(), prop::collection::vec(glsl_file(), 1..4)]
    ) {
        let dir = tempfile::tempdir().expect("dir");
        let entry = write_tree(dir.path(), &files);
        let opts = AssembleOptions {
            roots: vec![dir.path().to_path_buf()],
            effects: vec!["ao".into()],
            defines: vec![],
            prelude: None,
            ..Default::default()
        };
        let out = match assemble(&entry, &opts) {
            Ok(out) => out,
            Err(e) => {
                // Every failure names a file of the tree.
                prop_assert!(e.location().0.starts_with(dir.path().canonicalize().expect("dir")), "{}", e);
                return Ok(());
            }
        };
        let sources: Vec<(PathBuf, Vec<String>)> = out
            .source_map
            .files
            .iter()
            .map(|f| {
                let text = std::fs::read_to_string(f).unwrap_or_default();
                let text = text.strip_prefix('\u{feff}').unwrap_or(&text).to_string();
                (f.clone(), text.lines().map(str::to_string).collect())
            })
            .collect();
        let emitted: Vec<&str> = out.source.lines().collect();
        prop_assert_eq!(emitted.len(), out.source_map.lines.len());
        for (i, text) in emitted.iter().enumerate() {
            let loc = out.source_map.lines[i];
            if let Some(rest) = text.strip_prefix("#line ") {
                // The directive's number encodes the file it announces.
                let mut w = rest.split_whitespace();
                let n: u32 = w.next().and_then(|n| n.parse().ok()).expect("line number");
                let s: u32 = w.next().and_then(|n| n.parse().ok()).expect("string number");
                if s != 0 {
                    prop_assert_eq!(n / LINE_STRIDE, s);
                    let (file, line) = map_location(&out.source_map, 0, n);
                    prop_assert_eq!(&file, &sources[s as usize].0);
                    prop_assert_eq!(line, n % LINE_STRIDE);
                }
                continue;
            }
            if loc.file == 0 || text.is_empty() {
                continue;
            }
            let lines = &sources[loc.file as usize].1;
            let original = lines.get(loc.line as usize - 1).map(String::as_str);
            // A Shadertoy pass gets WebGL's zeros on its own lines (`= T(0)`, ` x = T(0);`).
            let emitted = if out.shadertoy { zero_inits().replace_all(text, "").into_owned() } else { text.to_string() };
            prop_assert_eq!(Some(emitted.as_str()), original, "output line {} maps to {:?}", i + 1, loc);
            // What a driver reports for this line maps back to the same place.
            let reported = loc.file * LINE_STRIDE + loc.line;
            let (file, line) = map_location(&out.source_map, loc.file, reported);
            prop_assert_eq!(&file, &sources[loc.file as usize].0);
            prop_assert_eq!(line, loc.line);
        }
    }

    #[test]
    fn canvas_buffer_markers_never_panic_and_name_real_lines(
        lines in prop::collection::vec(prop_oneof![
            glsl_line(),
            "#(ifdef|if defined\\(|elif defined\\() ?(DOUBLE_)?BUFFER_[0-9]{0,25}\\)?",
            "uniform sampler2D u_(double)?[bB]uffer[0-9é]{0,4};",
            "\\PC{0,30}",
        ], 0..30),
    ) {
        let text = lines.join("\n");
        let n_lines = text.lines().count().max(1);
        for b in marchlab_shader::dialects::canvas_buffers::canvas_buffers(&text) {
            prop_assert!(b.line >= 1 && b.line <= n_lines, "{:?} of {} lines", b, n_lines);
            prop_assert!(text.lines().nth(b.line - 1).is_some_and(|l| l.contains(&b.number.to_string())));
        }
    }

    #[test]
    fn annotation_parser_never_panics(lines in prop::collection::vec(glsl_line(), 0..40), noise in "\\PC{0,200}") {
        let mut text = lines.join("\n");
        text.push_str(&noise);
        let (specs, diags) = parse_uniforms(&text, &SourceMap::new());
        for s in &specs {
            prop_assert!(s.default.as_f32s().iter().all(|v| v.is_finite()));
        }
        for d in &diags {
            prop_assert!(!d.message.is_empty());
        }
    }

    #[test]
    fn driver_log_parser_never_panics(
        lines in prop::collection::vec(
            prop_oneof![
                "\\PC{0,80}",
                (0..5u32, 0..u32::MAX, 0..300u32).prop_map(|(s, l, c)| format!("{s}:{l}({c}): error: `x' undeclared")),
                (0..5u32, 0..u32::MAX).prop_map(|(s, l)| format!("{s}({l}) : warning C7050: msg")),
                (0..5u32, 0..u32::MAX).prop_map(|(s, l)| format!("ERROR: {s}:{l}: 'x' : bad")),
                Just("0:1(1): error: no matching function for call to `f()'; candidates are:".to_string()),
            ],
            0..20,
        )
    ) {
        let mut map = SourceMap::new();
        map.file_index(Path::new("/s/a.glsl"));
        let log = lines.join("\n");
        let diags = parse_log(&log, &map, Path::new("/s/a.glsl"));
        prop_assert!(diags.len() <= lines.len());
    }

    #[test]
    fn preset_parser_never_panics_on_noise(text in "\\PC{0,400}") {
        let _ = Preset::parse(&text, Path::new("p.toml"));
    }

    #[test]
    fn preset_parser_never_panics_on_mutated_presets(
        which in 0..11usize,
        edits in prop::collection::vec((any::<prop::sample::Index>(), 0..4u8, "[ -~\\n]{0,6}"), 1..6)
    ) {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets");
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .expect("presets")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        let mut text: Vec<char> = std::fs::read_to_string(&files[which % files.len()])
            .expect("read")
            .chars()
            .collect();
        for (at, kind, insert) in edits {
            let i = at.index(text.len().max(1)).min(text.len());
            match kind {
                0 => { text.drain(i..(i + 3).min(text.len())); }
                1 => { text.splice(i..i, insert.chars()); }
                2 => if i < text.len() { text[i] = insert.chars().next().unwrap_or('['); },
                _ => { text.truncate(i); }
            }
        }
        let text: String = text.into_iter().collect();
        if let Err(e) = Preset::parse(&text, Path::new("p.toml")) {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("p.toml:"), "{}", msg);
        }
    }
}

/// The round-trip property above is only worth something if many cases assemble.
#[test]
fn most_fuzzed_trees_assemble() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = assemblable_tree();
    let mut ok = 0;
    for _ in 0..100 {
        let files = strategy.new_tree(&mut runner).expect("tree").current();
        let dir = tempfile::tempdir().expect("dir");
        let entry = write_tree(dir.path(), &files);
        let opts = AssembleOptions {
            roots: vec![dir.path().to_path_buf()],
            ..Default::default()
        };
        ok += usize::from(assemble(&entry, &opts).is_ok());
    }
    assert_eq!(ok, 100, "{ok} of 100 assembled");
}
