//! Every shader's home in one place. A fragment file is recognised by one rule
//! ([`marchlab_shader::dialects::recognise`]); its dialect's [`Home`] then says what the file
//! binds before it is assembled (its pictures, its header's inputs), how it is wrapped (its
//! version, a preamble) and what else it draws (buffers, a vertex stage, a project of
//! passes). Import and export, where a home has them, are modules of its folder
//! (`shadertoy::import`, `shadertoy::export`, `isf::export`). Adding a dialect is a module
//! here and a row in [`home_of`]; nothing above this layer names one.

pub mod glslcanvas;
pub mod isf;
mod marchlab;
mod recognise;
mod sandbox;
pub mod shadertoy;
mod slots;
pub mod vscode;

use std::path::{Path, PathBuf};

use marchlab_shader::dialects::Dialect;
use marchlab_shader::{assemble_traced, AssembleError, AssembleOptions, Assembled, Reads};
use marchlab_shader::{parse_uniforms, SourceMap};

use crate::project::Project;
use crate::scene::{declares_sampler, Assembly, Marcher, Named, SceneConfig, SceneError, Source};
pub(crate) use slots::Slots;

/// The file a home reads: where it is and its text (an editor's unsaved one if it has one).
pub(crate) struct HomeFile<'a> {
    /// The entry file.
    pub entry: &'a Path,
    /// Its text.
    pub text: &'a str,
    /// The editor's unsaved texts, for the other files the home reads.
    pub unsaved: &'a marchlab_shader::Unsaved,
}

/// What a home's file binds and how its program is wrapped, gathered before it is assembled.
#[derive(Default)]
pub(crate) struct Inputs {
    /// Sampler → picture or video (a preset's `[textures]`, `--image`, the file's own).
    pub textures: Vec<(String, PathBuf)>,
    /// Declarations put before the file (ISF's inputs and built-ins).
    pub preamble: Option<String>,
    /// Pictures uploaded top row up and clamped, as ISF's reference renderer does.
    pub isf_textures: bool,
    /// Pictures uploaded as glslCanvas does (top row up, repeating at power-of-two sizes).
    pub glslcanvas_textures: bool,
    /// How the home writes the date uniform.
    pub date_style: crate::channels::date::DateStyle,
    /// Sound inputs: name, a spectrum rather than the waveform, columns.
    pub audio: Vec<(String, bool, usize)>,
    /// Render targets drawn in order, the last the output (ISF's `PASSES`).
    pub targets: Vec<marchlab_shader::dialects::isf::Pass>,
    /// The two triangles the home draws with (see [`Assembly::corners`]).
    pub corners: Option<[f32; 12]>,
    /// A vertex stage of the home's own (ISF's `.vs`).
    pub vertex: Option<(String, SourceMap)>,
}

/// A dialect's home: each hook does nothing unless the home has something to add.
pub(crate) trait Home: Sync {
    /// Which dialect this is.
    fn dialect(&self) -> Dialect;

    /// How its files are read, for the one line naming the home (`None`: its files say so
    /// themselves).
    fn reading(&self) -> Option<&'static str> {
        None
    }

    /// Inputs and controls: what `file` binds before it is assembled.
    fn inputs(
        &self,
        _file: &HomeFile,
        _inputs: &mut Inputs,
        _reads: &mut Reads,
    ) -> Result<(), SceneError> {
        Ok(())
    }

    /// Passes: the buffers `file` draws besides its program, assembled with `opts`.
    fn passes(
        &self,
        _file: &HomeFile,
        _opts: &AssembleOptions,
        _reads: &mut Reads,
    ) -> Result<Slots, SceneError> {
        Ok(Slots::default())
    }

    /// What `word` is in a file of this home whose text is `text` (the language server's
    /// hover): what the home declares and sets, or the file's own inputs and buffers.
    fn hover(&self, _text: &str, _word: &str) -> Option<String> {
        None
    }

    /// A file that is a project of passes (VS Code's directives): its whole assembly, in
    /// place of the one-program path.
    fn project(
        &self,
        _config: &SceneConfig,
        _entry: &Path,
        _project: &Project,
        _reads: &mut Reads,
    ) -> Option<Result<Assembly, SceneError>> {
        None
    }
}

/// The home of `dialect`.
pub(crate) fn home_of(dialect: Dialect) -> &'static dyn Home {
    match dialect {
        Dialect::Marchlab => &marchlab::Marchlab,
        Dialect::Shadertoy => &shadertoy::Shadertoy,
        Dialect::GlslCanvas => &glslcanvas::GlslCanvas,
        Dialect::GlslSandbox => &sandbox::Sandbox,
        Dialect::Isf => &isf::Isf,
        Dialect::VsCodeShaderToy => &vscode::VsCode,
    }
}

/// What `word` is in a file of `dialect` whose text is `text`, for a hover.
pub fn hover(dialect: Dialect, text: &str, word: &str) -> Option<String> {
    home_of(dialect).hover(text, word)
}

/// A hover from a home's table of (name, declaration, what it holds).
fn table_hover(dialect: Dialect, table: &[(&str, &str, &str)], word: &str) -> Option<String> {
    let (_, decl, what) = table.iter().find(|(n, _, _)| *n == word)?;
    Some(format!("```glsl\n{decl}\n```\n{}: {what}", dialect.title()))
}

/// A preset's scene or a `--shader` file assembled as its home builds it.
pub(crate) fn assemble_file(
    config: &SceneConfig,
    project: &Project,
    reads: &mut Reads,
) -> Result<Assembly, SceneError> {
    let (entry, textures) = match &config.source {
        Source::Preset { file, preset, .. } => {
            let entry = preset.resolve_files(file, &config.roots(project))?;
            let tex = preset
                .textures
                .iter()
                .map(|(k, v)| (k.clone(), preset.texture_path(file, v)))
                .collect();
            (entry, tex)
        }
        Source::Shader { file } | Source::Project { dir: file } => (file.clone(), Vec::new()),
    };
    // `--image NAME=FILE` binds (or rebinds) a sampler by name.
    let mut inputs = Inputs {
        textures: textures
            .into_iter()
            .filter(|(n, _)| !config.images.iter().any(|(m, _)| m == n))
            .collect(),
        ..Default::default()
    };
    inputs.textures.extend(config.images.iter().cloned());
    // The entry's text, read once for what its home asks (the assembler reads it again,
    // recording what it read for the watcher).
    let text = config
        .unsaved
        .read(&entry)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    // A `--shader` file is read for its home; one marchlab does not run is refused here.
    let dialect = match config.source {
        Source::Preset { .. } => recognise::preset_dialect(&text),
        _ => Some(recognise::shader_dialect(&entry, &text, config.dialect)?),
    };
    let home = home_of(dialect.as_ref().map_or(Dialect::Marchlab, |d| d.dialect));
    let note = dialect
        .as_ref()
        .and_then(|d| recognise::dialect_note(&entry, d));
    if let Some(whole) = home.project(config, &entry, project, reads) {
        let mut assembly = whole?;
        assembly.warnings.extend(note);
        return Ok(assembly);
    }
    let file = HomeFile {
        entry: &entry,
        text: &text,
        unsaved: &config.unsaved,
    };
    home.inputs(&file, &mut inputs, reads)?;
    // A picture given with `--image` or beside the file is watched as the shader is.
    for (_, p) in &inputs.textures {
        let p = p.canonicalize().unwrap_or_else(|_| p.clone());
        reads
            .files
            .insert(p.clone(), marchlab_shader::Seen::now(&p));
    }
    let opts = AssembleOptions {
        roots: config.roots(project),
        effects: config
            .effects
            .iter()
            .map(|e| e.name().to_string())
            .collect(),
        defines: config.program_defines(),
        shared_defines: crate::codes::shared_defines(),
        channel_samplers: Default::default(),
        prelude: None,
        preamble: inputs.preamble.clone(),
        unsaved: config.unsaved.clone(),
        vscode_directives: false,
        version: home.dialect().version().map(str::to_string),
    };
    let (assembled, shader_reads) = assemble_traced(&entry, &opts);
    reads.merge(shader_reads);
    let mut assembled = assembled?;
    let slots = home.passes(&file, &opts, reads)?;
    if let Some(vertex) = inputs.vertex.take() {
        assembled.vertex = Some(vertex);
    }
    let prepass = if config.marcher.contains(&Marcher::ConePrepass) {
        let mut pre = opts.clone();
        pre.defines.push(("CONE_PREPASS_PASS".into(), "1".into()));
        Some(marchlab_shader::assemble(&entry, &pre)?)
    } else {
        None
    };
    check_entry(&entry, &assembled, &opts)?;
    finish(config, entry, assembled, inputs, slots, prepass, note)
}

/// A program without `main` is an error at its file (`mainImag`: asked about the name).
fn check_entry(
    entry: &Path,
    assembled: &Assembled,
    opts: &AssembleOptions,
) -> Result<(), SceneError> {
    if marchlab_shader::glsl_scan::defines_fn(&assembled.source, "main") {
        return Ok(());
    }
    let text = opts
        .unsaved
        .read(entry)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    use shadertoy::entry::{near_miss, EntryKind};
    if let Some(e) = near_miss(entry, &text, EntryKind::Image) {
        return Err(e.into());
    }
    Err(AssembleError::NoEntry {
        file: entry.to_path_buf(),
    }
    .into())
}

/// The assembly of a one-program file: its annotations checked, its warnings gathered.
fn finish(
    config: &SceneConfig,
    entry: PathBuf,
    assembled: Assembled,
    inputs: Inputs,
    mut slots: Slots,
    prepass: Option<Assembled>,
    note: Option<String>,
) -> Result<Assembly, SceneError> {
    let (specs, diags) = parse_uniforms(&assembled.source, &assembled.source_map);
    let compiled_out = marchlab_shader::compiled_out(&assembled.source, &assembled.source_map);
    if !diags.is_empty() {
        return Err(SceneError::Annotations(diags));
    }
    if let Some((file, preset)) = config.preset() {
        preset.check_uniforms(file, &specs, &compiled_out)?;
    }
    let active = marchlab_shader::preprocess::active_lines(&assembled.source);
    let mut warnings: Vec<String> = note.into_iter().collect();
    // A wrapped Shadertoy program's `main` is marchlab's own; a `main` that calls
    // `mainImage` (an exported ISF file's) does not ignore it.
    if !assembled.shadertoy
        && marchlab_shader::glsl_scan::defines_fn(&assembled.source, "mainImage")
        && !calls_main_image(&assembled.source)
    {
        warnings.push(format!(
            "{}: warning: defines both `main` and `mainImage`; marchlab runs `main` and ignores `mainImage` (delete one)",
            marchlab_shader::display_path(&entry)
        ));
    }
    // A sampler the enabled effects compile out (`textures` off) is neither bound nor a
    // mistake; one the shader never declares is.
    let (textures, unbound): (Vec<_>, Vec<_>) = inputs
        .textures
        .into_iter()
        .partition(|(name, _)| declares_sampler(&active, name));
    warnings.extend(config.unused_textures(&unbound, &assembled.source));
    // A video for a glslCanvas or ISF sampler plays through the video channel.
    let textures = if inputs.isf_textures || inputs.glslcanvas_textures {
        slots.bind_videos(&entry, textures)?
    } else {
        textures
    };
    Ok(Assembly {
        assembled,
        entry,
        specs,
        textures,
        compiled_out,
        isf_textures: inputs.isf_textures,
        date_style: inputs.date_style,
        glslcanvas_textures: inputs.glslcanvas_textures,
        isf_audio: inputs.audio,
        isf_passes: inputs.targets,
        warnings,
        passes: slots.passes,
        image_channels: slots.channels,
        channel_names: slots.names,
        late_buffers: slots.late,
        prepass,
        corners: inputs.corners,
    })
}

/// Whether `source` calls `mainImage` (it names it more often than it defines it).
fn calls_main_image(source: &str) -> bool {
    let named = source
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .filter(|l| marchlab_shader::glsl_scan::replace_ident(l, "mainImage", "") != *l)
        .count();
    named > 1
}

#[cfg(test)]
mod tests {
    use super::hover;
    use marchlab_shader::dialects::Dialect;

    #[test]
    fn each_homes_hover_words_and_an_isf_files_own() {
        let isf = "/*{ \"INPUTS\": [ { \"NAME\": \"level\", \"TYPE\": \"float\", \"DEFAULT\": 0.5, \"MIN\": 0, \"MAX\": 1 } ], \"PASSES\": [ { \"TARGET\": \"trail\", \"PERSISTENT\": true }, {} ] }*/\nvoid main() { gl_FragColor = IMG_THIS_PIXEL(trail) * level; }";
        for (dialect, text, word, says) in [
            (
                Dialect::GlslCanvas,
                "",
                "u_mouse",
                "pixels from the bottom-left",
            ),
            (
                Dialect::GlslSandbox,
                "",
                "mouse",
                "0..1 from the bottom-left",
            ),
            (Dialect::Isf, isf, "RENDERSIZE", "the pass's size"),
            (
                Dialect::GlslCanvas,
                "uniform sampler2D u_buffer0;\n#ifdef BUFFER_0\n#endif\n",
                "u_buffer0",
                "`#define BUFFER_0` (line 2), as the last frame left it",
            ),
            (
                Dialect::GlslCanvas,
                "uniform sampler2D u_doubleBuffer1;\n",
                "u_doubleBuffer1",
                "its own pass reads its last frame, the main program this frame's",
            ),
            (Dialect::Isf, isf, "level", "a slider 0..1, default 0.5"),
            (
                Dialect::Isf,
                isf,
                "trail",
                "pass 1's target ($WIDTH x $HEIGHT, persistent)",
            ),
            (
                Dialect::VsCodeShaderToy,
                "",
                "isKeyReleased",
                "went up this frame",
            ),
            (Dialect::VsCodeShaderToy, "", "Key_A", "a key code"),
        ] {
            let h = hover(dialect, text, word).unwrap_or_default();
            assert!(h.contains(says), "{word}: {h}");
        }
        assert_eq!(hover(Dialect::Marchlab, "", "u_time"), None);
        assert_eq!(hover(Dialect::GlslCanvas, "", "time"), None);
    }
}
