//! Bad input on the Shadertoy-parity, export and sound surfaces (issue 43): the files and
//! the table, run by the same runner as the other bad-input cases.

use std::path::Path;

use super::Case;

const IMAGE: &str = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n";
const CUBE: &str =
    "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) { c = vec4(d, 1.0); }\n";

/// Write every file the cases name into `d`.
pub fn setup(d: &Path) {
    let w = |name: &str, bytes: &[u8]| {
        let p = d.join(name);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).expect("mkdir");
        }
        std::fs::write(p, bytes).expect("write");
    };
    for (dir, sound) in [
        ("snd_main", "void main() {}\n"),
        (
            "snd_typo",
            "vec2 mainSond(int s, float t) { return vec2(0.0); }\n",
        ),
        (
            "snd_float",
            "\nfloat mainSound(int s, float t) { return 0.0; }\n",
        ),
        (
            "snd_vec3",
            "vec3 mainSound(float t) { return vec3(0.0); }\n",
        ),
        ("snd_none", "float tone(float t) { return sin(t); }\n"),
        (
            "snd_ok",
            "vec2 mainSound(int s, float t) { return vec2(sin(6.28 * 440.0 * t)); }\n",
        ),
    ] {
        w(&format!("{dir}/image.glsl"), IMAGE.as_bytes());
        w(&format!("{dir}/sound.glsl"), sound.as_bytes());
    }
    w("cube_sig/image.glsl", IMAGE.as_bytes());
    w(
        "cube_sig/cube_a.glsl",
        b"void mainCubemap(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
    );
    w("cube_none/image.glsl", IMAGE.as_bytes());
    w(
        "cube_none/cube_a.glsl",
        b"float f(vec3 d) { return d.x; }\n",
    );
    w("cube_buf/image.glsl", IMAGE.as_bytes());
    w("cube_buf/cube_a.glsl", CUBE.as_bytes());
    w(
        "cube_buf/shadertoy.toml",
        b"[image]\niChannel0 = { buffer = \"cube_a\" }\n",
    );
    w(
        "img_typo/image.glsl",
        b"// a typo\nvoid mainImag(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
    );
    w("vid_bad/image.glsl", IMAGE.as_bytes());
    w(
        "vid_bad/shadertoy.toml",
        b"[image]\niChannel0 = { video = \"clip.mp4\" }\n",
    );
    w(
        "vid_bad/clip.mp4",
        b"\x00\x00\x00\x18ftypmp42 this is not a whole video file",
    );
    w("outdir.glsl/keep.txt", b"a folder named like a file");
    w("shader.glsl", IMAGE.as_bytes());
    w(
        "typo.glsl",
        b"void mainImag(out vec4 c, in vec2 p) { c = vec4(1.0); }\n",
    );
    w("golfed.glsl", b"#define mainImage(O, u) void mainImage(out vec4 O, vec2 u)\nmainImage(O, u) { O = vec4(u.x / iResolution.x); }\n");
    w(
        "define_main.glsl",
        format!("#define main mainImage\n{IMAGE}").as_bytes(),
    );
    w(
        "both_mains.glsl",
        format!("out vec4 c;\nvoid main() {{ c = vec4(1.0); }}\n{IMAGE}").as_bytes(),
    );
    w("snd_macro/image.glsl", IMAGE.as_bytes());
    w("snd_macro/sound.glsl", b"// golfed\n#define mainSound(s, t) vec2 mainSound(int s, float t)\nmainSound(a, b) { return vec2(0.0); }\n");
    let json = |passes: serde_json::Value| {
        serde_json::json!({"Shader": {"renderpass": passes}}).to_string()
    };
    w(
        "snd_inputs.json",
        json(serde_json::json!([
            {"type": "image", "name": "Image", "code": IMAGE, "inputs": [], "outputs": []},
            {"type": "sound", "name": "Sound", "code": "vec2 mainSound(int s, float t) { return vec2(texture(iChannel0, vec2(0.5)).r); }", "inputs": [{"id": "4dXGR8", "ctype": "buffer", "channel": 0}], "outputs": []}
        ]))
        .as_bytes(),
    );
    w(
        "cube_media.json",
        json(serde_json::json!([
            {"type": "image", "name": "Image", "code": IMAGE, "inputs": [{"id": "XsX3zn", "src": "/media/a/forest.png", "ctype": "cubemap", "channel": 0}], "outputs": []}
        ]))
        .as_bytes(),
    );
    w(
        "music_media.json",
        json(serde_json::json!([
            {"type": "image", "name": "Image", "code": IMAGE, "inputs": [{"id": "7", "src": "/media/a/song.mp3", "ctype": "music", "channel": 0}], "outputs": []}
        ]))
        .as_bytes(),
    );
    w(
        "no_src.json",
        json(serde_json::json!([
            {"type": "image", "name": "Image", "code": IMAGE, "inputs": [{"id": "1", "src": null, "ctype": "texture", "channel": 0}], "outputs": []}
        ]))
        .as_bytes(),
    );
    w(
        "cube_lost_outputs.json",
        json(serde_json::json!([
            {"type": "image", "name": "Image", "code": "void mainImage(out vec4 c, in vec2 p) { c = texture(iChannel0, vec3(p, 1.0)); }", "inputs": [{"id": "", "src": "", "ctype": "cubemap", "channel": 0}], "outputs": []},
            {"type": "cubemap", "name": "Cube A", "code": CUBE, "inputs": [], "outputs": []}
        ]))
        .as_bytes(),
    );
}

macro_rules! case {
    ($name:expr, [$($a:expr),*], $rc:expr, [$($w:expr),*]) => {
        Case { name: $name, args: &[$($a),*], rc: $rc, want: &[$($w),*] }
    };
}

/// Every case: 1 is marchlab's own error exit.
pub const CASES: &[Case] = &[
    case!("sound pass with main()", ["check", "--project", "snd_main"], 1, ["sound.glsl:1: error: a project pass defines `void main()`", "vec2 mainSound(int samp, float time)"]),
    case!("sound pass with main() renders no WAV", ["render", "--project", "snd_main", "--sound", "s.wav"], 1, ["sound.glsl:1: error: a project pass defines `void main()`"]),
    case!("mainSound misspelt", ["check", "--project", "snd_typo"], 1, ["sound.glsl:1: error: `mainSond` is not `mainSound`: did you mean `vec2 mainSound(int samp, float time)`?"]),
    case!("mainSound returning float", ["check", "--project", "snd_float"], 1, ["sound.glsl:2: error: `float mainSound(int, float)` is not the entry Shadertoy calls"]),
    case!("mainSound returning vec3", ["check", "--project", "snd_vec3"], 1, ["sound.glsl:1: error: `vec3 mainSound(float)`"]),
    case!("sound pass without mainSound", ["check", "--project", "snd_none"], 1, ["sound.glsl:1: error: defines no `vec2 mainSound(int samp, float time)`"]),
    case!("sound to an mp3 name", ["render", "--project", "snd_ok", "--sound", "out.mp3"], 1, ["out.mp3: error: --sound writes a WAV", "give FILE.wav"]),
    case!("mainCubemap with two parameters", ["check", "--project", "cube_sig"], 1, ["cube_a.glsl:1: error: `void mainCubemap(out vec4, vec2)` is not the entry", "in vec3 rayOri, in vec3 rayDir"]),
    case!("cube pass without mainCubemap", ["check", "--project", "cube_none"], 1, ["cube_a.glsl:1: error: defines no `void mainCubemap("]),
    case!("cube_a bound as a buffer", ["check", "--project", "cube_buf"], 1, ["write cubemap = \"cube_a\""]),
    case!("mainImage misspelt in a project", ["check", "--project", "img_typo"], 1, ["image.glsl:2: error: `mainImag` is not `mainImage`"]),
    case!("corrupt mp4", ["check", "--project", "vid_bad"], 1, ["clip.mp4", "ffprobe cannot read it ("]),
    case!("export into a folder", ["export-shadertoy", "--shader", "shader.glsl", "--out", "outdir.glsl"], 1, ["outdir.glsl: error: is a folder; give FILE.glsl or FILE.json"]),
    case!("export to a .txt", ["export-shadertoy", "--shader", "shader.glsl", "--out", "x.txt"], 1, ["x.txt: error: give FILE.json"]),
    case!("export of a sound project as .glsl", ["export-shadertoy", "--project", "snd_ok", "--out", "snd.glsl"], 1, ["exports as .json"]),
    case!("import of a sound pass with inputs", ["import-shadertoy", "snd_inputs.json", "--out", "snd_imported"], 1, ["the sound pass reads 1 channel(s); marchlab's sound pass reads none"]),
    case!("import of cubemap media", ["import-shadertoy", "cube_media.json", "--out", "cube_imported"], 1, ["put forest.png (a 2:1 panorama or a 4:3 / 3:4 cross) next to the JSON, or import with --noise"]),
    case!("import of music media", ["import-shadertoy", "music_media.json", "--out", "music_imported"], 1, ["put song.mp3 next to the JSON, or import with --noise"]),
    case!("mainImage misspelt in a shader", ["check", "typo.glsl"], 1, ["typo.glsl:1: error: `mainImag` is not `mainImage`: did you mean `void mainImage(out vec4 fragColor, in vec2 fragCoord)`?"]),
    case!("golfed mainImage macro exported", ["export-shadertoy", "--shader", "golfed.glsl", "--out", "golfed.json"], 1, ["golfed.glsl:1: error: a function-like macro named `mainImage`"]),
    case!("#define main exported", ["export-shadertoy", "--shader", "define_main.glsl", "--out", "define_main.json"], 1, ["define_main.glsl:1: error: `#define main …`"]),
    case!("main() beside mainImage exported", ["export-shadertoy", "--shader", "both_mains.glsl", "--out", "both.json"], 1, ["both_mains.glsl:3: error: `mainImage` is a name the Shadertoy export writes itself"]),
    case!("golfed mainSound macro", ["check", "--project", "snd_macro"], 1, ["sound.glsl:2: error: a macro named `mainSound`"]),
    case!("texture input without src", ["import-shadertoy", "no_src.json", "--out", "no_src"], 1, ["a texture input with no media path (`src`)"]),
    case!("import of a cube pass that lost its outputs", ["import-shadertoy", "cube_lost_outputs.json", "--out", "cube_lost"], 0, ["wrote cube_lost"]),
];
