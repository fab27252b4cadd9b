//! `marchlab lsp` driven over stdio as an editor drives it, on a real workspace from
//! `marchlab init` and a real Shadertoy project: diagnostics from the driver at the file and
//! line they belong to, unsaved texts, presets, hover, definition, completion, bad input.

#[path = "common/cli.rs"]
mod cli;
mod common;
#[path = "common/lsp.rs"]
mod lsp_client;

use std::path::{Path, PathBuf};

use lsp_client::{uri, Client};
use lsp_types::notification::{DidChangeTextDocument, DidOpenTextDocument, DidSaveTextDocument};
use lsp_types::request::{Completion, GotoDefinition, HoverRequest};
use lsp_types::{
    CompletionParams, CompletionResponse, DiagnosticSeverity, DidChangeTextDocumentParams,
    DidOpenTextDocumentParams, DidSaveTextDocumentParams, GotoDefinitionParams,
    GotoDefinitionResponse, HoverContents, HoverParams, Position, TextDocumentContentChangeEvent,
    TextDocumentIdentifier, TextDocumentItem, TextDocumentPositionParams, Url,
    VersionedTextDocumentIdentifier,
};

/// A workspace from `marchlab init`: (temp dir, workspace folder).
fn workspace() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let ws = dir.path().join("ws");
    let (code, text) = cli::marchlab_in(dir.path(), &["init", "ws"], &[]);
    assert_eq!(code, Some(0), "{text}");
    (dir, ws)
}

fn open(client: &mut Client, path: &Path, text: &str) -> Url {
    let uri = uri(path);
    client.notify::<DidOpenTextDocument>(DidOpenTextDocumentParams {
        text_document: TextDocumentItem::new(uri.clone(), "glsl".into(), 1, text.into()),
    });
    uri
}

fn change(client: &mut Client, uri: &Url, version: i32, text: &str) {
    client.notify::<DidChangeTextDocument>(DidChangeTextDocumentParams {
        text_document: VersionedTextDocumentIdentifier::new(uri.clone(), version),
        content_changes: vec![TextDocumentContentChangeEvent {
            range: None,
            range_length: None,
            text: text.into(),
        }],
    });
}

fn save(client: &mut Client, uri: &Url) {
    client.notify::<DidSaveTextDocument>(DidSaveTextDocumentParams {
        text_document: TextDocumentIdentifier::new(uri.clone()),
        text: None,
    });
}

fn at(uri: &Url, line: u32, character: u32) -> TextDocumentPositionParams {
    TextDocumentPositionParams::new(
        TextDocumentIdentifier::new(uri.clone()),
        Position::new(line, character),
    )
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).expect("read")
}

/// The 0-based line of the first line of `text` containing `part`.
fn line_of(text: &str, part: &str) -> u32 {
    text.lines().position(|l| l.contains(part)).expect("line") as u32
}

#[test]
fn an_error_in_an_included_library_file_is_published_on_that_file_and_fixing_it_clears_it() {
    let (_dir, ws) = workspace();
    let lib = ws.join("shaders/lib/sdf.glsl");
    let good = read(&lib);
    let mut lines: Vec<&str> = good.lines().collect();
    lines.insert(6, "float marchlabBroken() { return undeclaredThing; }");
    std::fs::write(&lib, lines.join("\n") + "\n").expect("break the library");
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    open(&mut client, &scene, &read(&scene));
    let lib_uri = uri(&lib);
    let shown = client.diagnostics(&lib_uri, |p| !p.diagnostics.is_empty());
    let d = shown
        .diagnostics
        .iter()
        .find(|d| d.message.contains("undeclaredThing"))
        .unwrap_or_else(|| panic!("{shown:?}"));
    assert_eq!(d.range.start.line, 6, "{d:?}");
    assert_eq!(d.severity, Some(DiagnosticSeverity::ERROR));
    assert!(
        d.message.contains("preset my_scene"),
        "says which preset: {}",
        d.message
    );
    std::fs::write(&lib, &good).expect("fix the library");
    save(&mut client, &lib_uri);
    client.diagnostics(&lib_uri, |p| p.diagnostics.is_empty());
    let (status, _) = client.shutdown();
    assert!(status.success());
}

#[test]
fn an_unsaved_buffer_is_checked_without_touching_the_disk() {
    let (_dir, ws) = workspace();
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let on_disk = read(&scene);
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let scene_uri = open(&mut client, &scene, &on_disk);
    client.diagnostics(&scene_uri, |p| p.diagnostics.is_empty());
    let broken = on_disk.replace("return opUnion(s, b);", "return opUnion(s, b) +;");
    change(&mut client, &scene_uri, 2, &broken);
    let shown = client.diagnostics(&scene_uri, |p| !p.diagnostics.is_empty());
    let want = line_of(&broken, "opUnion(s, b) +;");
    assert!(
        shown.diagnostics.iter().any(|d| d.range.start.line == want),
        "{shown:?}"
    );
    assert_eq!(
        read(&scene),
        on_disk,
        "the server never writes a user's file"
    );
    change(&mut client, &scene_uri, 3, &on_disk);
    client.diagnostics(&scene_uri, |p| p.diagnostics.is_empty());
    assert!(client.shutdown().0.success());
}

#[test]
fn a_broken_sound_or_cube_pass_is_published_on_its_own_file_on_disk_and_in_memory() {
    let dir = tempfile::tempdir().expect("dir");
    let project = dir.path().join("tune");
    std::fs::create_dir(&project).expect("mkdir");
    common::write(
        &project,
        "image.glsl",
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(1.0);\n}\n",
    );
    common::write(
        &project,
        "sound.glsl",
        "vec2 mainSound(int s, float t) {\n    return vec2(undefinedInSound);\n}\n",
    );
    let mut client = Client::start(dir.path(), serde_json::Value::Null);
    let image = project.join("image.glsl");
    open(&mut client, &image, &read(&image));
    let sound = uri(&project.join("sound.glsl"));
    let shown = client.diagnostics(&sound, |p| !p.diagnostics.is_empty());
    assert!(
        shown
            .diagnostics
            .iter()
            .any(|d| d.range.start.line == 1 && d.message.contains("undefinedInSound")),
        "{shown:?}"
    );
    // Mended in the editor, then broken there without a save.
    let opened = open(
        &mut client,
        &project.join("sound.glsl"),
        "vec2 mainSound(int s, float t) {\n    return vec2(0.0);\n}\n",
    );
    client.diagnostics(&opened, |p| p.diagnostics.is_empty());
    change(
        &mut client,
        &opened,
        2,
        "vec2 mainSond(int s, float t) {\n    return vec2(0.0);\n}\n",
    );
    let shown = client.diagnostics(&opened, |p| !p.diagnostics.is_empty());
    assert!(
        shown.diagnostics[0]
            .message
            .contains("`mainSond` is not `mainSound`"),
        "{shown:?}"
    );
    // A Cube A pass with the wrong entry is told at its own line.
    common::write(&project, "cube_a.glsl", "void mainCubemap(out vec4 c, in vec2 f, in vec3 o, in vec3 d) {\n    c = vec4(d, 1.0);\n}\n");
    let cube = project.join("cube_a.glsl");
    let cube_uri = open(
        &mut client,
        &cube,
        "// cube\nvoid mainCubemap(out vec4 c, in vec2 f) {\n    c = vec4(1.0);\n}\n",
    );
    let shown = client.diagnostics(&cube_uri, |p| !p.diagnostics.is_empty());
    assert_eq!(shown.diagnostics[0].range.start.line, 1, "{shown:?}");
    // Hover names a cubemap channel's real type, and a position inside a surrogate pair
    // is an answer, not the server's end.
    common::write(
        &project,
        "shadertoy.toml",
        "[image]\niChannel0 = { cubemap = \"sky\" }\n",
    );
    let text = "// 😀 iChannel0\nvoid mainImage(out vec4 c, in vec2 f) {\n    c = texture(iChannel0, vec3(f, 1.0));\n}\n";
    let image_uri = uri(&image);
    change(&mut client, &image_uri, 2, text);
    let shown = hover_text(&mut client, &image_uri, 2, 19);
    assert!(shown.contains("uniform samplerCube iChannel0;"), "{shown}");
    for character in 0..8 {
        let _ = client.request::<HoverRequest>(HoverParams {
            text_document_position_params: at(&image_uri, 0, character),
            work_done_progress_params: Default::default(),
        });
    }
    assert!(client.shutdown().0.success());
}

#[test]
fn diagnostics_carry_the_version_for_a_client_that_reads_it_and_each_check_publishes_once() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("whole.glsl");
    std::fs::write(
        &file,
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(1.0);\n}\n",
    )
    .expect("write");
    let caps =
        serde_json::json!({"textDocument": {"publishDiagnostics": {"versionSupport": true}}});
    let mut client = Client::start_full(dir.path(), serde_json::Value::Null, &[], caps);
    let u = open(
        &mut client,
        &file,
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(undefinedA);\n}\n",
    );
    let first = client.diagnostics(&u, |p| !p.diagnostics.is_empty());
    assert_eq!(first.version, Some(1), "{first:?}");
    change(
        &mut client,
        &u,
        5,
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(undefinedB);\n}\n",
    );
    let fifth = client.diagnostics(&u, |p| p.version == Some(5));
    assert!(
        fifth
            .diagnostics
            .iter()
            .any(|d| d.message.contains("undefinedB")),
        "{fifth:?}"
    );
    change(
        &mut client,
        &u,
        6,
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(1.0);\n}\n",
    );
    client.diagnostics(&u, |p| p.version == Some(6) && p.diagnostics.is_empty());
    // Version 5's check ended before version 6's began: any second publication of it
    // would be here by now.
    let again = client
        .pending
        .iter()
        .filter(|m| lsp_client::published(m).is_some_and(|p| p.uri == u && p.version == Some(5)))
        .count();
    assert_eq!(again, 0, "version 5 was published more than once");
    assert!(client.shutdown().0.success());
}

#[test]
fn a_new_unsaved_whole_shader_is_checked_from_the_editors_text() {
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().canonicalize().expect("dir").join("new.glsl");
    let mut client = Client::start(dir.path(), serde_json::Value::Null);
    let u = Url::from_file_path(&file).expect("uri");
    client.notify::<DidOpenTextDocument>(DidOpenTextDocumentParams {
        text_document: TextDocumentItem::new(
            u.clone(),
            "glsl".into(),
            1,
            "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(notYetSaved);\n}\n".into(),
        ),
    });
    let shown = client.diagnostics(&u, |p| !p.diagnostics.is_empty());
    assert!(
        shown
            .diagnostics
            .iter()
            .any(|d| d.range.start.line == 1 && d.message.contains("notYetSaved")),
        "{shown:?}"
    );
    assert!(!file.exists(), "nothing was written");
    assert!(client.shutdown().0.success());
}

#[test]
fn a_malformed_frame_gets_a_parse_error_and_the_server_answers_on() {
    use std::io::{Read, Write};
    let dir = tempfile::tempdir().expect("dir");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_marchlab"))
        .arg("lsp")
        .current_dir(dir.path())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    let frame = |body: &str| format!("Content-Length: {}\r\n\r\n{body}", body.len());
    let mut stdin = child.stdin.take().expect("stdin");
    let input = [
        frame(r#"{"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}}"#),
        frame(r#"{"jsonrpc":"2.0","method":"initialized","params":{}}"#),
        frame(r#"{"jsonrpc":"2.0","id":2,"method":"#),
        frame("[]"),
        frame(r#"{"jsonrpc":"2.0","id":3,"method":"shutdown"}"#),
        frame(r#"{"jsonrpc":"2.0","method":"exit"}"#),
    ]
    .concat();
    stdin.write_all(input.as_bytes()).expect("write");
    drop(stdin);
    let mut out = String::new();
    child
        .stdout
        .take()
        .expect("stdout")
        .read_to_string(&mut out)
        .expect("read");
    let status = child.wait().expect("wait");
    assert!(status.success(), "{status:?}: {out}");
    assert!(
        out.contains(r#""code":-32700"#),
        "a parse error reply: {out}"
    );
    assert!(
        out.contains(r#""code":-32600"#),
        "an invalid request reply: {out}"
    );
    assert!(
        out.contains(r#""id":3"#),
        "and the shutdown after them is answered: {out}"
    );
}

#[test]
fn a_shadertoy_pass_error_is_published_on_the_pass_file() {
    let dir = tempfile::tempdir().expect("dir");
    let project = dir.path().join("sky");
    std::fs::create_dir(&project).expect("mkdir");
    common::write(&project, "image.glsl", "void mainImage(out vec4 c, in vec2 f) {\n    c = texture(iChannel0, f / iResolution.xy);\n}\n");
    common::write(&project, "buffer_a.glsl", "void mainImage(out vec4 c, in vec2 f) {\n    float t = iTime;\n    c = vec4(t, undefinedInA, 0.0, 1.0);\n}\n");
    common::write(
        &project,
        "shadertoy.toml",
        "[image]\niChannel0 = { buffer = \"a\" }\n",
    );
    let mut client = Client::start(dir.path(), serde_json::Value::Null);
    let image = project.join("image.glsl");
    open(&mut client, &image, &read(&image));
    let shown = client.diagnostics(&uri(&project.join("buffer_a.glsl")), |p| {
        !p.diagnostics.is_empty()
    });
    assert!(
        shown
            .diagnostics
            .iter()
            .any(|d| d.range.start.line == 2 && d.message.contains("undefinedInA")),
        "{shown:?}"
    );
    // The settings file's own errors stand at their line.
    let settings = project.join("shadertoy.toml");
    let settings_uri = open(
        &mut client,
        &settings,
        "[image]\n\niChannel0 = { bufer = \"a\" }\n",
    );
    let shown = client.diagnostics(&settings_uri, |p| !p.diagnostics.is_empty());
    assert_eq!(shown.diagnostics[0].range.start.line, 2, "{shown:?}");
    assert!(client.shutdown().0.success());
}

#[test]
fn a_preset_error_is_published_at_its_line_and_clears_when_fixed() {
    let (_dir, ws) = workspace();
    let preset = ws.join("presets/my_scene.toml");
    let good = read(&preset);
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let bad = good.replace("fov = 60.0", "fov = \"wide\"");
    let preset_uri = open(&mut client, &preset, &bad);
    let shown = client.diagnostics(&preset_uri, |p| !p.diagnostics.is_empty());
    assert_eq!(
        shown.diagnostics[0].range.start.line,
        line_of(&bad, "fov ="),
        "{shown:?}"
    );
    let unknown = good.replace("fov = 60.0", "fov = 60.0\nzoom = 2.0");
    change(&mut client, &preset_uri, 2, &unknown);
    let shown = client.diagnostics(&preset_uri, |p| {
        p.diagnostics.iter().any(|d| d.message.contains("zoom"))
    });
    assert_eq!(
        shown.diagnostics[0].range.start.line,
        line_of(&unknown, "zoom"),
        "{shown:?}"
    );
    change(&mut client, &preset_uri, 3, &good);
    client.diagnostics(&preset_uri, |p| p.diagnostics.is_empty());
    assert_eq!(read(&preset), good);
    assert!(client.shutdown().0.success());
}

fn hover_text(client: &mut Client, uri: &Url, line: u32, character: u32) -> String {
    let hover = client
        .request::<HoverRequest>(HoverParams {
            text_document_position_params: at(uri, line, character),
            work_done_progress_params: Default::default(),
        })
        .expect("a hover");
    match hover.contents {
        HoverContents::Markup(m) => m.value,
        other => panic!("{other:?}"),
    }
}

#[test]
fn hover_definition_and_completion_know_the_library_the_uniforms_and_shadertoy() {
    let (_dir, ws) = workspace();
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let text = read(&scene).replace(
        "#define SCENE_PLANE_Y",
        "uniform float uSize = 1.0; // @slider(0.5, 2)\n#define SCENE_PLANE_Y",
    );
    std::fs::write(&scene, &text).expect("write");
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let scene_uri = open(&mut client, &scene, &text);
    let line = line_of(&text, "sdSphere(");
    let col = text
        .lines()
        .nth(line as usize)
        .expect("line")
        .find("sdSphere")
        .expect("col") as u32
        + 2;
    let words = hover_text(&mut client, &scene_uri, line, col);
    assert!(
        words.contains("float sdSphere(vec3 p, float s)")
            && words.contains("exact")
            && words.contains("sdf.glsl"),
        "{words}"
    );
    let uline = line_of(&text, "uniform float uSize");
    let words = hover_text(&mut client, &scene_uri, uline, 16);
    assert!(
        words.contains("slider 0.5 … 2") && words.contains("default 1"),
        "{words}"
    );
    let Some(GotoDefinitionResponse::Array(found)) =
        client.request::<GotoDefinition>(GotoDefinitionParams {
            text_document_position_params: at(&scene_uri, line, col),
            work_done_progress_params: Default::default(),
            partial_result_params: Default::default(),
        })
    else {
        panic!("no definition")
    };
    let sdf = ws.join("shaders/lib/sdf.glsl");
    let def_line = line_of(&read(&sdf), "float sdSphere(vec3 p, float s)");
    assert!(
        found
            .iter()
            .any(|l| l.uri == uri(&sdf) && l.range.start.line == def_line),
        "{found:?}"
    );
    let Some(CompletionResponse::Array(items)) = client.request::<Completion>(CompletionParams {
        text_document_position: at(&scene_uri, line, col),
        work_done_progress_params: Default::default(),
        partial_result_params: Default::default(),
        context: None,
    }) else {
        panic!("no completion")
    };
    let detail = |label: &str| {
        items
            .iter()
            .find(|i| i.label == label)
            .and_then(|i| i.detail.clone())
    };
    assert_eq!(
        detail("sdBox").as_deref(),
        Some("float sdBox(vec3 p, vec3 b)")
    );
    assert!(detail("uSize").is_some(), "annotated uniforms complete");
    // A Shadertoy pass: what its uniforms hold.
    let dir = tempfile::tempdir().expect("dir");
    let pass = common::write(
        dir.path(),
        "toy.glsl",
        "void mainImage(out vec4 c, in vec2 f) {\n    c = vec4(sin(iTime));\n}\n",
    );
    let pass_uri = open(&mut client, &pass, &read(&pass));
    let words = hover_text(&mut client, &pass_uri, 1, 19);
    assert!(
        words.contains("uniform float iTime") && words.contains("seconds"),
        "{words}"
    );
    // A file of another home: hover says what its home's uniform holds, and an ISF
    // file's own input what control it is.
    let book = ws.join("book.frag");
    let book_text = "precision mediump float;\nuniform vec2 u_mouse;\nvoid main() { gl_FragColor = vec4(u_mouse, 0.0, 1.0); }\n";
    std::fs::write(&book, book_text).expect("write");
    let book_uri = open(&mut client, &book, book_text);
    let shown = hover_text(&mut client, &book_uri, 1, 16);
    assert!(
        shown.contains("uniform vec2 u_mouse;") && shown.contains("pixels from the bottom-left"),
        "{shown}"
    );
    let isf = ws.join("gen.fs");
    let isf_text = "/*{ \"INPUTS\": [ { \"NAME\": \"level\", \"TYPE\": \"float\", \"DEFAULT\": 0.5, \"MIN\": 0, \"MAX\": 1 } ] }*/\nvoid main() { gl_FragColor = vec4(level * RENDERSIZE.x); }\n";
    std::fs::write(&isf, isf_text).expect("write");
    let isf_uri = open(&mut client, &isf, isf_text);
    let shown = hover_text(&mut client, &isf_uri, 1, 36);
    assert!(
        shown.contains("ISF input `level`: float, a slider 0..1"),
        "{shown}"
    );
    let shown = hover_text(&mut client, &isf_uri, 1, 46);
    assert!(shown.contains("uniform vec2 RENDERSIZE;"), "{shown}");
    assert!(client.shutdown().0.success());
}

#[test]
fn bad_input_gets_a_clear_message_and_the_server_keeps_serving() {
    let (_dir, ws) = workspace();
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let outside = tempfile::tempdir().expect("dir");
    let loose = common::write(
        outside.path(),
        "loose.glsl",
        "float helper(float x) { return x; }\n",
    );
    open(&mut client, &loose, &read(&loose));
    let said = client.shown("outside every marchlab checkout or workspace");
    assert!(said.contains("loose.glsl"), "{said}");
    let unused = common::write(
        &ws.join("shaders/lib"),
        "unused.glsl",
        "float unusedHelper(float x) { return x; }\n",
    );
    open(&mut client, &unused, &read(&unused));
    client.shown("no preset includes this file");
    let binary = common::write(&ws.join("shaders"), "blob.glsl", "x");
    open(&mut client, &binary, "\u{0}\u{1}binary\u{0}");
    client.shown("binary");
    let huge = common::write(&ws.join("shaders"), "huge.glsl", "x");
    open(&mut client, &huge, &"// padding\n".repeat(1_600_000));
    client.shown("at most 16 MiB");
    // Still serving: a good file is checked and hover answers.
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let scene_uri = open(&mut client, &scene, &read(&scene));
    client.diagnostics(&scene_uri, |p| p.diagnostics.is_empty());
    let words = hover_text(
        &mut client,
        &scene_uri,
        line_of(&read(&scene), "sdBox("),
        20,
    );
    assert!(words.contains("sdBox"), "{words}");
    assert!(client.shutdown().0.success());
}

#[test]
fn a_client_that_hangs_up_mid_compile_stops_the_server_with_a_message() {
    let (_dir, ws) = workspace();
    // Without the shader cache the compile takes long enough to hang up in the middle of it.
    let mut client = Client::start_with(
        &ws,
        serde_json::Value::Null,
        &[("MESA_SHADER_CACHE_DISABLE", "true")],
    );
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    open(&mut client, &scene, &read(&scene));
    client.logged("checking preset my_scene");
    client.hang_up();
    let (status, err) = client.finish();
    assert!(status.success(), "{status:?}: {err}");
    assert!(err.contains("closed the connection"), "{err}");
}

#[test]
fn the_numerics_check_warns_at_scene_objects_when_the_field_overshoots() {
    let (_dir, ws) = workspace();
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let text = read(&scene).replace(
        "return opUnion(s, b);",
        "Hit u = opUnion(s, b);\n    u.d *= 3.0;\n    return u;",
    );
    std::fs::write(&scene, &text).expect("write");
    let mut client = Client::start(&ws, serde_json::json!({ "numerics": true }));
    let scene_uri = open(&mut client, &scene, &text);
    let shown = client.diagnostics(&scene_uri, |p| {
        p.diagnostics
            .iter()
            .any(|d| d.message.contains("max slope"))
    });
    let d = shown
        .diagnostics
        .iter()
        .find(|d| d.message.contains("max slope"))
        .expect("warning");
    assert_eq!(d.severity, Some(DiagnosticSeverity::WARNING));
    assert_eq!(
        d.range.start.line,
        line_of(&text, "Hit sceneObjects("),
        "{d:?}"
    );
    assert!(client.shutdown().0.success());
}

#[test]
fn an_include_that_fails_is_reported_on_its_line() {
    let (_dir, ws) = workspace();
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let text = read(&scene).replace(
        "#define SCENE_PLANE_Y",
        "#include \"no_such_file.glsl\"\n#define SCENE_PLANE_Y",
    );
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let scene_uri = open(&mut client, &scene, &text);
    let shown = client.diagnostics(&scene_uri, |p| !p.diagnostics.is_empty());
    let d = &shown.diagnostics[0];
    assert_eq!(d.range.start.line, line_of(&text, "no_such_file"), "{d:?}");
    assert!(d.message.contains("not found"), "{}", d.message);
    assert!(client.shutdown().0.success());
}

#[test]
fn presets_named_in_the_options_or_marchlab_lsp_toml_are_the_ones_checked() {
    let (_dir, ws) = workspace();
    let scene = ws.join("shaders/scenes/my_scene.glsl");
    let mut client = Client::start(&ws, serde_json::json!({ "presets": ["some_other"] }));
    open(&mut client, &scene, &read(&scene));
    client.shown("none of the presets named");
    assert!(client.shutdown().0.success());
    std::fs::write(ws.join("marchlab-lsp.toml"), "presets = [\"my_scene\"]\n").expect("write");
    let mut client = Client::start(&ws, serde_json::Value::Null);
    let broken = read(&scene).replace("return opUnion(s, b);", "return opUnion(s, nope);");
    let scene_uri = open(&mut client, &scene, &broken);
    let shown = client.diagnostics(&scene_uri, |p| !p.diagnostics.is_empty());
    assert!(
        shown
            .diagnostics
            .iter()
            .all(|d| d.message.ends_with("[preset my_scene]")),
        "{shown:?}"
    );
    assert!(client.shutdown().0.success());
}
