//! Writing images: PNGs that carry their render parameters as tEXt chunks, so a
//! screenshot can be re-rendered with `render --from-png`.

use std::path::Path;

/// The still-image formats `--out` may name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StillFormat {
    /// PNG, carrying the render parameters.
    Png,
    /// JPEG (quality 92; no parameters: `render --from-png` needs a PNG).
    Jpeg,
}

impl StillFormat {
    /// The format `path`'s extension names; the error says which ones there are.
    pub fn of(path: &Path) -> anyhow::Result<Self> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "png" => Ok(Self::Png),
            "jpg" | "jpeg" => Ok(Self::Jpeg),
            "" => anyhow::bail!(
                "{}: has no image extension; name a .png (keeps the render parameters) or .jpg file",
                path.display()
            ),
            _ => anyhow::bail!(
                "{}: `.{ext}` is not an image format marchlab writes; use .png (keeps the render parameters) or .jpg",
                path.display()
            ),
        }
    }
}

/// Write an RGBA8 image (top row first) in the format its extension names: a PNG with
/// `(key, value)` text chunks, or a JPEG. Written whole or not at all.
pub fn write_still(
    path: &Path,
    (width, height): (u32, u32),
    rgba: &[u8],
    text: &[(String, String)],
) -> anyhow::Result<()> {
    match StillFormat::of(path)? {
        StillFormat::Png => write_png(path, width, height, rgba, text),
        StillFormat::Jpeg => write_jpeg(path, width, height, rgba),
    }
}

/// Write an RGBA8 image as a JPEG (alpha dropped), whole or not at all.
pub fn write_jpeg(path: &Path, width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<()> {
    let rgb: Vec<u8> = rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut staged = marchlab_output::Staged::create(path)?;
    staged.write_with(|w| {
        image::codecs::jpeg::JpegEncoder::new_with_quality(w, 92).encode(
            &rgb,
            width,
            height,
            image::ExtendedColorType::Rgb8,
        )
    })?;
    staged.commit()?;
    Ok(())
}

/// Write an RGBA8 image (top row first) with `(key, value)` text chunks, whole or not at
/// all (staged and renamed by [`marchlab_output::Staged`]; its folder is made if missing).
pub fn write_png(
    path: &Path,
    width: u32,
    height: u32,
    rgba: &[u8],
    text: &[(String, String)],
) -> anyhow::Result<()> {
    let mut staged = marchlab_output::Staged::create(path)?;
    staged.write_with(|w| encode_png(w, (width, height), rgba, text))?;
    staged.commit()?;
    Ok(())
}

/// Encode a PNG with text chunks into `w`.
pub fn encode_png(
    w: impl std::io::Write,
    (width, height): (u32, u32),
    rgba: &[u8],
    text: &[(String, String)],
) -> Result<(), png::EncodingError> {
    let mut enc = png::Encoder::new(w, width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    // Fast: the window writes screenshots on its own thread; the default compression took
    // 270-370 ms for a sharp 1024x700 frame.
    enc.set_compression(png::Compression::Fast);
    for (k, v) in text {
        enc.add_itxt_chunk(k.clone(), v.clone())?;
    }
    let mut w = enc.write_header()?;
    w.write_image_data(rgba)?;
    w.finish()
}

/// Read the text chunks of a PNG.
pub fn read_png_text(path: &Path) -> anyhow::Result<Vec<(String, String)>> {
    use anyhow::Context;
    let file = std::fs::File::open(path)
        .with_context(|| format!("{}: cannot open the PNG", path.display()))?;
    let dec = png::Decoder::new(std::io::BufReader::new(file));
    let reader = dec
        .read_info()
        .with_context(|| format!("{}: not a readable PNG (--from-png needs a PNG marchlab wrote; JPEGs carry no parameters)", path.display()))?;
    let info = reader.info();
    let mut out: Vec<(String, String)> = info
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect();
    for t in &info.utf8_text {
        out.push((t.keyword.clone(), t.get_text().unwrap_or_default()));
    }
    Ok(out)
}

/// Everything a render depended on, stored in its PNG (`marchlab:params`, JSON) so
/// `render --from-png` can reproduce it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RenderParams {
    /// What was rendered.
    #[serde(flatten)]
    pub source: ParamsSource,
    /// Camera.
    pub camera: marchlab_scene::preset::CameraSpec,
    /// Scene time.
    pub time: f64,
    /// Every uniform value in force.
    pub uniforms: std::collections::BTreeMap<String, marchlab_shader::UniformValue>,
    /// Effects compiled in.
    pub effects: Vec<marchlab_scene::scene::Effect>,
    /// Marcher features compiled in.
    pub marcher: Vec<marchlab_scene::scene::Marcher>,
    /// Debug view.
    pub view: marchlab_scene::scene::View,
    /// Image size.
    pub size: (u32, u32),
    /// GL vendor / renderer / version it was made with.
    pub renderer: String,
    /// Jittered samples per pixel accumulated (1: pixel centres; older PNGs lack it).
    #[serde(default = "one")]
    pub samples: u32,
    /// Where in a sequence it is.
    #[serde(flatten)]
    pub sequence: SequencePos,
}

/// The file or folder a render came from: one of the three (stored as top-level keys).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ParamsSource {
    /// Preset file, when rendered from one.
    pub preset: Option<std::path::PathBuf>,
    /// Shader file, when rendered from one.
    pub shader: Option<std::path::PathBuf>,
    /// Shadertoy project folder, when rendered from one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub project: Option<std::path::PathBuf>,
}

/// A frame's place in its sequence (stored as top-level keys).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SequencePos {
    /// Frame index within its sequence (`iFrame`; a project's buffers stepped this often).
    #[serde(default)]
    pub frame: u32,
    /// Frames per second of its sequence, when it was one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fps: Option<f64>,
}

fn one() -> u32 {
    1
}

/// Key of the JSON chunk.
pub const PARAMS_KEY: &str = "marchlab:params";

impl RenderParams {
    /// Capture `config` as rendered with `values` on `renderer`.
    pub fn from_config(
        config: &marchlab_scene::scene::SceneConfig,
        values: &[(
            String,
            marchlab_shader::UniformType,
            marchlab_shader::UniformValue,
        )],
        size: (u32, u32),
        renderer: String,
    ) -> Self {
        let real = |f: &std::path::PathBuf| Some(f.canonicalize().unwrap_or(f.clone()));
        let (preset, shader, project) = match &config.source {
            marchlab_scene::scene::Source::Preset { file, .. } => (real(file), None, None),
            marchlab_scene::scene::Source::Shader { file } => (None, real(file), None),
            marchlab_scene::scene::Source::Project { dir } => (None, None, real(dir)),
        };
        Self {
            source: ParamsSource {
                preset,
                shader,
                project,
            },
            camera: config.camera_now().spec(),
            time: config.time,
            uniforms: values
                .iter()
                .map(|(n, _, v)| (n.clone(), v.clone()))
                .collect(),
            effects: config.effects.clone(),
            marcher: config.marcher.clone(),
            view: config.view,
            size,
            renderer,
            samples: 1,
            sequence: SequencePos::default(),
        }
    }

    /// The PNG text chunks: the JSON plus readable per-field entries.
    pub fn text_chunks(&self) -> Vec<(String, String)> {
        let mut out = vec![(
            PARAMS_KEY.to_string(),
            serde_json::to_string(self).unwrap_or_default(),
        )];
        let source = &self.source;
        let src = source
            .preset
            .as_ref()
            .or(source.shader.as_ref())
            .or(source.project.as_ref())
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        out.push(("marchlab:preset".into(), src));
        out.push((
            "marchlab:camera".into(),
            serde_json::to_string(&self.camera).unwrap_or_default(),
        ));
        out.push(("marchlab:time".into(), self.time.to_string()));
        out.push(("marchlab:frame".into(), self.sequence.frame.to_string()));
        out.push((
            "marchlab:uniforms".into(),
            self.uniforms
                .iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
                .join(" "),
        ));
        out.push((
            "marchlab:effects".into(),
            self.effects
                .iter()
                .map(|e| marchlab_scene::scene::Named::name(*e))
                .collect::<Vec<_>>()
                .join(","),
        ));
        out.push(("marchlab:renderer".into(), self.renderer.clone()));
        out
    }

    /// Read back from a PNG written with [`Self::text_chunks`].
    pub fn from_png(path: &Path) -> anyhow::Result<Self> {
        use anyhow::Context;
        let chunks = read_png_text(path)?;
        let json = chunks
            .iter()
            .find(|(k, _)| k == PARAMS_KEY)
            .map(|(_, v)| v.clone())
            .with_context(|| format!("{}: no {PARAMS_KEY} text chunk; only PNGs written by marchlab carry their parameters", path.display()))?;
        let params: Self = serde_json::from_str(&json).with_context(|| {
            format!(
                "{}: {PARAMS_KEY} is not valid (a number that is not finite reads as null)",
                path.display()
            )
        })?;
        params
            .check_finite()
            .with_context(|| format!("{}", path.display()))?;
        Ok(params)
    }

    /// Every number finite: camera, time and uniform values.
    fn check_finite(&self) -> anyhow::Result<()> {
        let c = &self.camera;
        let mut numbers: Vec<f64> = c.position.to_vec();
        numbers.extend([c.yaw, c.pitch, c.fov, self.time]);
        for v in self.uniforms.values() {
            numbers.extend(v.as_f32s().iter().map(|x| f64::from(*x)));
        }
        if numbers.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            anyhow::bail!("the stored camera, time or a uniform is not finite (nan or inf); render it again from its preset")
        }
    }

    /// Rebuild the scene it describes.
    pub fn to_config(&self) -> anyhow::Result<marchlab_scene::scene::SceneConfig> {
        let source = &self.source;
        let mut config = match (&source.preset, &source.shader) {
            (Some(p), _) => marchlab_scene::scene::SceneConfig::from_preset(p)?,
            (None, Some(s)) => marchlab_scene::scene::SceneConfig::from_shader(s),
            (None, None) => match &source.project {
                Some(d) => marchlab_scene::scene::SceneConfig::from_project(d),
                None => anyhow::bail!("the PNG names neither a preset nor a shader"),
            },
        };
        config.camera = marchlab_scene::camera::Camera::from(&self.camera);
        config.time = self.time;
        config.values = self.uniforms.clone();
        config.effects = self.effects.clone();
        config.marcher = self.marcher.clone();
        config.view = self.view;
        Ok(config)
    }
}
