//! `export-shadertoy`'s promises besides the picture: what Shadertoy cannot compile is
//! refused by file and line, a texture's channel is listed, the export keeps only the code
//! it reaches, and it is deterministic and never overwrites a file unasked.

#[path = "common/cli.rs"]
mod cli;
mod common;

use cli::marchlab_ok;

#[test]
fn what_shadertoy_cannot_compile_is_refused_at_its_file_and_line() {
    let dir = tempfile::tempdir().expect("dir");
    let cases = [
        ("desk.glsl", "    double d = double(length(p)) - 1.0;\n    return Hit(float(d), mat(vec3(1.0)));", "desk.glsl:3: error: `double` is desktop GLSL"),
        ("pick.glsl", "    Hit a = Hit(sdSphere(p, 1.0), mat(vec3(1.0)));\n    Hit b = Hit(sdBox(p, vec3(0.8)), mat(vec3(0.5)));\n    return a.d < b.d ? a : b;", "pick.glsl:5: error: `?:` choosing between structs"),
    ];
    for (name, body, want) in cases {
        let shader = common::write(dir.path(), name, &common::scene_with(body));
        let out = dir.path().join(format!("{name}.json"));
        let args = [
            "export-shadertoy",
            "--shader",
            shader.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
        ];
        let (code, text) = cli::marchlab_in(&common::root().join("shaders"), &args, &[]);
        assert_eq!(code, Some(1), "{name}: {text}");
        assert!(text.contains(want), "{name}: {text}");
        assert!(!out.exists(), "{name}: nothing written");
    }
}

#[test]
fn a_preset_with_a_texture_lists_the_channel_to_fill_and_still_compiles() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("demo2.glsl");
    let text = marchlab_ok(
        &common::root(),
        &[
            "export-shadertoy",
            "--preset",
            "demo2",
            "--out",
            out.to_str().expect("utf-8"),
        ],
    );
    assert!(
        text.contains("note: iChannel0: fill with a texture from Shadertoy's media"),
        "{text}"
    );
    assert!(text.contains("phone_screen.png"), "{text}");
    let code = std::fs::read_to_string(&out).expect("read");
    assert!(
        code.lines().take(4).any(|l| l.contains("iChannel0: fill")),
        "the header says it too"
    );
    assert!(
        code.contains("#define uPhoneTexture iChannel0"),
        "the sampler reads the channel"
    );
}

#[test]
fn export_is_deterministic_and_replaces_a_file_only_with_force() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("demo1.glsl");
    let out_s = out.to_str().expect("utf-8");
    marchlab_ok(
        &common::root(),
        &["export-shadertoy", "--preset", "demo1", "--out", out_s],
    );
    let first = std::fs::read(&out).expect("read");
    let (code, text) = cli::marchlab_in(
        &common::root(),
        &["export-shadertoy", "--preset", "demo1", "--out", out_s],
        &[],
    );
    assert_eq!(code, Some(1), "{text}");
    assert!(text.contains("exists; pass --force"), "{text}");
    assert_eq!(
        std::fs::read(&out).expect("read"),
        first,
        "untouched without --force"
    );
    marchlab_ok(
        &common::root(),
        &[
            "export-shadertoy",
            "--preset",
            "demo1",
            "--out",
            out_s,
            "--force",
        ],
    );
    assert_eq!(
        std::fs::read(&out).expect("read"),
        first,
        "same input, same bytes"
    );
    assert!(
        common::names(dir.path())
            .iter()
            .all(|n| !n.contains(".part")),
        "{:?}",
        common::names(dir.path())
    );
}

#[test]
fn the_exported_demo1_keeps_only_the_code_it_reaches() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("demo1.glsl");
    marchlab_ok(
        &common::root(),
        &[
            "export-shadertoy",
            "--preset",
            "demo1",
            "--out",
            out.to_str().expect("utf-8"),
        ],
    );
    let export = std::fs::read_to_string(&out).expect("read");
    let assembled = marchlab_ok(&common::root(), &["assemble", "--preset", "demo1"]);
    let code_bytes = |t: &str| -> usize {
        marchlab_shader::strip_comments(t)
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with("#line"))
            .map(str::len)
            .sum()
    };
    // Code alone (comments, blank lines and indentation aside) and the text as written.
    let reachable = reachable_code(&marchlab_shader::strip_comments(&assembled));
    let ratio = code_bytes(&export) as f64 / reachable as f64;
    let reachable_text = reachable_code(&assembled);
    let text_ratio = export.len() as f64 / reachable_text as f64;
    eprintln!("demo1: export {} code bytes / reachable {reachable} = {ratio:.3}; file {} bytes / reachable text {reachable_text} = {text_ratio:.3}; whole assembly {} code bytes", code_bytes(&export), export.len(), code_bytes(&assembled));
    assert!(ratio <= 1.5, "{ratio}");
    assert!(text_ratio <= 1.5, "{text_ratio}");
    assert!(
        !export.contains("sdMengerSponge("),
        "an unused library function is gone"
    );
    assert!(
        export.contains("float sdBox(vec3 p, vec3 b)"),
        "a used one stays"
    );
}

/// Bytes of the lines (trimmed, blank ones aside) of the functions `main` reaches in an
/// assembled program and of everything outside functions (types, constants, defines).
fn reachable_code(assembled: &str) -> usize {
    let code = marchlab_shader::preprocess::resolve_conditionals(assembled);
    let lines: Vec<&str> = code.lines().collect();
    let header = regex::Regex::new(r"^\s*\w+\s+(\w+)\s*\(").expect("re");
    let calls = regex::Regex::new(r"\b(\w+)\s*\(").expect("re");
    let mut funcs: Vec<(String, usize, usize)> = Vec::new();
    let (mut depth, mut open) = (0i32, None::<(String, usize)>);
    for (i, l) in lines.iter().enumerate() {
        if depth == 0 && open.is_none() && !l.trim_end().ends_with(';') {
            if let Some(c) = header.captures(l) {
                open = Some((c[1].to_string(), i));
            }
        }
        for ch in l.chars() {
            if ch == '{' {
                depth += 1;
            } else if ch == '}' {
                depth -= 1;
                if depth == 0 {
                    if let Some((n, s)) = open.take() {
                        funcs.push((n, s, i));
                    }
                }
            }
        }
    }
    let mut inside = vec![false; lines.len()];
    for (_, s, e) in &funcs {
        inside[*s..=*e].iter_mut().for_each(|b| *b = true);
    }
    let mut todo = vec!["main".to_string()];
    for (i, l) in lines.iter().enumerate() {
        if !inside[i] {
            todo.extend(calls.captures_iter(l).map(|c| c[1].to_string()));
        }
    }
    let mut kept = std::collections::BTreeSet::new();
    while let Some(n) = todo.pop() {
        if kept.insert(n.clone()) {
            for (_, s, e) in funcs.iter().filter(|f| f.0 == n) {
                for l in &lines[*s..=*e] {
                    todo.extend(calls.captures_iter(l).map(|c| c[1].to_string()));
                }
            }
        }
    }
    lines
        .iter()
        .enumerate()
        .filter(|(i, _)| {
            !inside[*i]
                || funcs
                    .iter()
                    .any(|(n, s, e)| kept.contains(n) && (*s..=*e).contains(i))
        })
        .map(|(_, l)| l.trim())
        .filter(|l| !l.is_empty() && !l.starts_with("#line") && !l.starts_with("#version"))
        .map(str::len)
        .sum()
}
