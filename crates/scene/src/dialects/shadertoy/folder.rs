//! A Shadertoy project made an [`Assembly`]: a folder's passes (checked against what a
//! project cannot take), or a VS Code file's, with a warning per channel that reads a
//! stand-in rather than what Shadertoy would.

use std::path::Path;

use marchlab_shader::{parse_uniforms, Assembled, Reads};

use super::ProjectSpec;
use crate::channels::PassAssembly;
use crate::error::SceneError;
use crate::project::Project;
use crate::scene::{Assembly, SceneConfig};

/// The Shadertoy project folder `dir` as `config` builds it.
pub(crate) fn assemble_folder(
    config: &SceneConfig,
    dir: &Path,
    project: &Project,
    reads: &mut Reads,
) -> Result<Assembly, SceneError> {
    if let Some(e) = config.project_option_error() {
        return Err(e);
    }
    let (spec, assembled, passes) = super::assemble::assemble_project(
        dir,
        &config.roots(project),
        &config.defines,
        &config.unsaved,
        reads,
    )?;
    // The sound pass is drawn apart, but a save of it is a save of the project: the
    // window builds again, and reads the sound pass afresh as it installs.
    let sound = dir.join(super::sound::SOUND);
    match sound.canonicalize() {
        Ok(p) => {
            let seen = marchlab_shader::Seen::now(&p);
            reads.files.insert(p, seen);
        }
        Err(_) => reads.missing(&sound),
    }
    project_assembly(&spec, assembled, passes)
}

/// What a project's passes assemble to (a folder's or a VS Code Shader Toy file's).
pub(crate) fn project_assembly(
    spec: &ProjectSpec,
    assembled: Assembled,
    passes: Vec<PassAssembly>,
) -> Result<Assembly, SceneError> {
    let (specs, diags) = parse_uniforms(&assembled.source, &assembled.source_map);
    if !diags.is_empty() {
        return Err(SceneError::Annotations(diags));
    }
    let compiled_out = marchlab_shader::compiled_out(&assembled.source, &assembled.source_map);
    let image = spec
        .passes
        .last()
        .map(|p| p.file.clone())
        .unwrap_or_default();
    let image_channels = spec
        .passes
        .last()
        .map(|p| p.channels.clone())
        .unwrap_or_default();
    let warnings = stand_in_warnings(spec);
    Ok(Assembly {
        assembled,
        entry: image,
        specs,
        textures: Vec::new(),
        compiled_out,
        isf_textures: false,
        date_style: Default::default(),
        glslcanvas_textures: false,
        isf_audio: Vec::new(),
        isf_passes: Vec::new(),
        warnings,
        passes,
        image_channels,
        channel_names: Default::default(),
        late_buffers: [false; 4],
        prepass: None,
        corners: None,
    })
}

/// A warning per channel that does not read what Shadertoy would: an empty one (`{ missing
/// = … }`, black), a generated stand-in texture, a generated noise volume.
fn stand_in_warnings(spec: &ProjectSpec) -> Vec<String> {
    let settings = spec.dir.join(super::SETTINGS);
    let mut out = Vec::new();
    for pass in &spec.passes {
        let section = pass.buffer.map_or("image", |i| crate::channels::PASSES[i]);
        for (n, c) in pass.channels.iter().enumerate() {
            match c {
                Some(crate::channels::Channel::Empty { was }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} is empty ({was} was not in the imported JSON): it reads black, as on Shadertoy; bind an input to fill it",
                    settings.display()
                )),
                Some(crate::channels::Channel::Texture { file, stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} reads {}, a generated stand-in for Shadertoy's {media}: the picture differs from Shadertoy's there; bind the real image to match it",
                    settings.display(),
                    file.file_name().map_or_else(String::new, |f| f.to_string_lossy().into_owned())
                )),
                Some(crate::channels::Channel::Video { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} shows the generated pattern in place of Shadertoy's {media}: the picture differs from Shadertoy's there; bind a video file (video = \"clip.mp4\") to match it",
                    settings.display()
                )),
                Some(crate::channels::Channel::Music { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} plays a generated signal in place of Shadertoy's {media}: the audio texture differs from Shadertoy's; bind a WAV (music = \"song.wav\") to match it",
                    settings.display()
                )),
                Some(crate::channels::Channel::Cubemap { stand_in_for: Some(media), .. }) => out.push(format!(
                    "{}: warning: [{section}] iChannel{n} reads the generated sky, a stand-in for Shadertoy's cubemap {media}: reflections and lighting differ from Shadertoy's; bind its six faces to match it",
                    settings.display()
                )),
                Some(crate::channels::Channel::Volume { source, .. })
                    if !matches!(source, crate::channels::volume::VolumeSource::File(_)) =>
                {
                    out.push(format!(
                        "{}: warning: [{section}] iChannel{n} reads {source}, generated in place of Shadertoy's file: noise-driven detail differs from Shadertoy's; bind the real .bin (volume = \"file.bin\") to match it",
                        settings.display()
                    ))
                }
                _ => {}
            }
        }
    }
    out
}
