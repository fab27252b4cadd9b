//! A preset, a marchlab shader or a Shadertoy project made into what Shadertoy runs: one
//! Image pass (GLSL ES 3.00, as WebGL2 compiles it) with its includes flattened in order,
//! only the functions it reaches, conditionals resolved, marchlab's uniforms mapped to
//! Shadertoy's or baked, the camera as constants; or a project's passes and bindings.
//! GL-free: the exported text is checked by the tests on glslang and in a browser.

mod check;
mod out;
mod prune;
mod rewrite;
mod webgl;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

pub use out::{export_project, origins_of, Exported, Input, InputKind, Origin, Pass, PassRole};
use rewrite::{float, Bake, Line};
pub use webgl::{webgl_lint, webgl_source, WebglSource};

use crate::scene::{Assembly, Marcher, SceneConfig, Source};
use marchlab_shader::preprocess::resolve_conditionals_with;

/// How to export.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExportOptions {
    /// Drive the camera by `iMouse` (an orbit about the point it looks at) instead of fixing it.
    pub mouse_orbit: bool,
    /// Annotated uniforms as `#define`s with their ranges in a comment, not constants.
    pub keep_uniforms: bool,
}

/// Why a scene cannot be exported; each names the file and line, or the setting.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The scene does not build.
    #[error(transparent)]
    Scene(#[from] crate::error::SceneError),
    /// A construct Shadertoy's GLSL ES 3.00 lacks, or that cannot be carried over.
    #[error("{}:{line}: error: {what}", file.display())]
    Construct {
        /// The file.
        file: PathBuf,
        /// 1-based line (0: the file as a whole).
        line: u32,
        /// What it is and what to do.
        what: String,
    },
}

/// The Image pass of what `config` renders (a preset or a marchlab / Shadertoy shader
/// file), from its `assembly` as [`for_export`] set it up; `notes` are that step's.
pub fn export_assembly(
    config: &SceneConfig,
    assembly: &Assembly,
    notes: Vec<String>,
    opts: ExportOptions,
) -> Result<Exported, ExportError> {
    Ok(image_pass(config, assembly, notes, opts, Host::Shadertoy)?.exported)
}

/// `config` as an export builds it: the marcher features that need more than one pass left
/// out, each with a note saying so.
pub fn for_export(config: &SceneConfig, host: Host) -> (SceneConfig, Vec<String>) {
    let mut notes = Vec::new();
    let mut config = config.clone();
    if config.marcher.contains(&Marcher::ConePrepass) {
        config.marcher.retain(|m| *m != Marcher::ConePrepass);
        notes.push("marcher feature cone_prepass left out: it needs a second pass; every ray starts at the camera".to_string());
    }
    if config.marcher.contains(&Marcher::DepthReuse) {
        config.marcher.retain(|m| *m != Marcher::DepthReuse);
        notes.push(format!("marcher feature depth_reuse left out: {} does not refine; every ray starts at the camera", if host == Host::Isf { "an ISF host" } else { "Shadertoy" }));
    }
    (config, notes)
}

/// Whose uniforms the pass is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Host {
    /// Shadertoy's: annotated uniforms baked, samplers made channels.
    Shadertoy,
    /// An ISF host's: the annotated uniforms ISF can declare and every sampler are left to
    /// its header (their declarations go), the rest baked.
    Isf,
}

/// One Image pass and what the scene's assembly said about its inputs.
pub(crate) struct ImagePass {
    /// The pass.
    pub exported: Exported,
    /// The annotated uniforms.
    pub specs: Vec<marchlab_shader::UniformSpec>,
    /// Sampler name → the file bound to it.
    pub textures: Vec<(String, PathBuf)>,
    /// Values in force.
    pub values: BTreeMap<String, marchlab_shader::UniformValue>,
    /// The entry file.
    pub entry: PathBuf,
    /// Whether the entry was a Shadertoy pass already (its own uniforms, `mainImage`).
    pub shadertoy: bool,
}

/// A preset or shader file's `assembly` made one Image pass for `host`.
pub(crate) fn image_pass(
    config: &SceneConfig,
    assembly: &Assembly,
    mut notes: Vec<String>,
    opts: ExportOptions,
    host: Host,
) -> Result<ImagePass, ExportError> {
    let assembled = &assembly.assembled;
    let lines: Vec<Line> = assembled
        .source
        .lines()
        .enumerate()
        .map(|(i, text)| Line {
            text: text.to_string(),
            at: assembled
                .source_map
                .output_line(i as u32 + 1)
                .filter(|(f, _)| f.is_file())
                .map(|(f, l)| (f.to_path_buf(), l)),
        })
        .collect();
    // Shadertoy's compiler defines GL_ES (as does ISF's WebGL): scan the branches it
    // compiles, not the desktop's.
    let lines = resolved(&lines);
    check::desktop(&lines)?;
    let pass = |exported| ImagePass {
        exported,
        specs: assembly.specs.clone(),
        textures: assembly.textures.clone(),
        values: config.values.clone(),
        entry: assembly.entry.clone(),
        shadertoy: assembled.shadertoy,
    };
    if assembled.shadertoy {
        // A Shadertoy pass already: its own lines, includes flattened.
        let own: Vec<Line> = lines.into_iter().filter(|l| l.at.is_some()).collect();
        check::struct_choice(&own)?;
        return Ok(pass(Exported::single(
            title(config),
            collapse(&own),
            Vec::new(),
            notes,
        )));
    }
    let mut lines = lines;
    check::struct_choice(&lines)?;
    let mut channels = BTreeMap::new();
    let mut inputs = Vec::new();
    let mut declared = BTreeSet::new();
    for (i, (sampler, file)) in assembly.textures.iter().enumerate() {
        if host == Host::Isf {
            declared.insert(sampler.clone());
            continue;
        }
        if i > 3 {
            return Err(ExportError::Construct { file: assembly.entry.clone(), line: 0, what: format!("sampler `{sampler}`: Shadertoy has four channels and this scene binds {} textures", assembly.textures.len()) });
        }
        channels.insert(sampler.clone(), i);
        notes.push(format!("iChannel{i}: fill with a texture from Shadertoy's media (marchlab bound {} to `{sampler}`; filter mipmap, wrap repeat, no vflip)", file.display()));
        inputs.push(Input {
            channel: i,
            kind: InputKind::Texture {
                file: file.clone(),
                filter: "mipmap".into(),
                wrap: "repeat".into(),
                vflip: false,
            },
        });
    }
    if host == Host::Isf {
        declared.extend(
            assembly
                .specs
                .iter()
                .filter(|s| crate::dialects::isf::export::declares(s))
                .map(|s| s.name.clone()),
        );
    }
    let camera = camera_block(config, opts.mouse_orbit);
    let bake = Bake {
        specs: &assembly.specs,
        values: &config.values,
        channels: &channels,
        keep_uniforms: opts.keep_uniforms,
        camera: &camera,
        declared: &declared,
    };
    let colour = rewrite::rewrite(&mut lines, &bake)?;
    let coord =
        "vec4 mlFragCoord; // Shadertoy's fragCoord: what marchlab's main reads for its pixel";
    lines.insert(
        0,
        Line {
            text: coord.into(),
            at: None,
        },
    );
    lines.push(Line {
        text: String::new(),
        at: None,
    });
    lines.extend(entry(opts.mouse_orbit, &colour).lines().map(|t| Line {
        text: t.to_string(),
        at: None,
    }));
    prune::prune(&mut lines, &["mainImage"]);
    prune::drop_unused_shared_defines(&mut lines);
    Ok(pass(Exported::single(
        title(config),
        collapse(&lines),
        inputs,
        notes,
    )))
}

/// The lines with conditionals resolved as Shadertoy's compiler sees them (`GL_ES`
/// defined; active defines kept) and `#line`s gone.
fn resolved(lines: &[Line]) -> Vec<Line> {
    let text: String = lines.iter().map(|l| format!("{}\n", l.text)).collect();
    resolve_conditionals_with(&text, &[("GL_ES", "1")])
        .lines()
        .zip(lines)
        .map(|(t, l)| Line {
            text: t.to_string(),
            at: l.at.clone(),
        })
        .collect()
}

fn title(config: &SceneConfig) -> String {
    match &config.source {
        Source::Preset { preset, file, .. } => {
            format!("{} (marchlab preset {})", preset.title, stem(file))
        }
        Source::Shader { file } | Source::Project { dir: file } => {
            format!("{} (marchlab)", stem(file))
        }
    }
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The code with runs of blank lines made one and the trailing ones gone, and where each
/// line came from.
fn collapse(lines: &[Line]) -> (String, Vec<out::Origin>) {
    let mut kept: Vec<&Line> = Vec::new();
    let mut blank = true;
    for l in lines {
        let empty = l.text.trim().is_empty();
        if empty && blank {
            continue;
        }
        kept.push(l);
        blank = empty;
    }
    while kept.last().is_some_and(|l| l.text.trim().is_empty()) {
        kept.pop();
    }
    // A line the rewrite made several (the camera block) gives each its origin.
    let mut code = String::new();
    let mut origins = Vec::with_capacity(kept.len());
    for l in &kept {
        for part in l.text.trim_end().split('\n') {
            code.push_str(part.trim_end());
            code.push('\n');
            origins.push(l.at.clone());
        }
    }
    (code, origins)
}

/// The camera uniforms as the engine sends them (f32), as constants or an `iMouse` orbit.
fn camera_block(config: &SceneConfig, orbit: bool) -> String {
    let cam = config.render_camera();
    let p = cam.position.as_vec3();
    let m = cam.world_from_view().as_mat3().to_cols_array();
    let tan = (cam.fov.to_radians() * 0.5).tan() as f32;
    let pos = format!("vec3({}, {}, {})", float(p.x), float(p.y), float(p.z));
    let rot = format!(
        "mat3({})",
        m.iter().map(|x| float(*x)).collect::<Vec<_>>().join(", ")
    );
    if !orbit {
        return format!("// The preset's camera (position, world_from_view, tan(fov / 2)).\nconst vec3 uCamPos = {pos};\nconst mat3 uCamRot = {rot};\nconst float uCamTanHalfFov = {};", float(tan));
    }
    let reach = (-cam.position.dot(cam.forward())).max(1.0) as f32;
    format!(
        "// The preset's camera; drag the mouse to orbit the point it looks at.
const vec3 mlCamPos0 = {pos};
const mat3 mlCamRot0 = {rot};
const float mlOrbitDistance = {};
const float uCamTanHalfFov = {};
vec3 uCamPos = mlCamPos0;
mat3 uCamRot = mlCamRot0;
void mlOrbit() {{
    if (iMouse.x <= 0.0 && iMouse.y <= 0.0) return;
    vec2 a = (iMouse.xy / iResolution.xy - 0.5) * vec2(6.2831853, 2.5);
    vec3 target = mlCamPos0 - mlCamRot0[2] * mlOrbitDistance;
    mat3 yaw = mat3(cos(a.x), 0.0, sin(a.x), 0.0, 1.0, 0.0, -sin(a.x), 0.0, cos(a.x));
    vec3 back = yaw * mlCamRot0[2];
    float pitch = clamp(asin(clamp(back.y, -1.0, 1.0)) - a.y, -1.5, 1.5);
    vec3 flat_ = normalize(vec3(back.x, 0.0, back.z) + 1e-6);
    back = vec3(flat_.x * cos(pitch), sin(pitch), flat_.z * cos(pitch));
    vec3 right = normalize(cross(vec3(0.0, 1.0, 0.0), back));
    uCamRot = mat3(right, cross(back, right), back);
    uCamPos = target + back * mlOrbitDistance;
}}",
        float(reach),
        float(tan)
    )
}

/// `mainImage`: marchlab's `main`, renamed `marchlabMain`, on Shadertoy's pixel.
fn entry(orbit: bool, colour: &str) -> String {
    format!(
        "// Shadertoy's entry: marchlab's main for this pixel.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {{
    mlFragCoord = vec4(fragCoord, 0.0, 1.0);{}
    marchlabMain();
    fragColor = {colour};
}}",
        if orbit { "\n    mlOrbit();" } else { "" }
    )
}
