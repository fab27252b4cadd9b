//! Running a probe shader: host inputs (f64 → f32) in two RGBA32F textures, one sample per
//! pixel, raw float outputs read back from the stats target, one vec4 per pass.

use std::collections::BTreeMap;
use std::path::Path;

use super::CaseError;
use marchlab_gpu::{texture, Target};
use marchlab_render::engine::{Engine, FrameClock};
use marchlab_scene::scene::{Project, SceneConfig};
use marchlab_shader::{UniformSpec, UniformValue};

/// Samples per probe row.
const ROW: usize = 64;

/// One probe run's setup.
pub struct ProbeSpec<'a> {
    /// Probe file under `shaders/probes/`.
    pub file: &'a str,
    /// Effects compiled in.
    pub effects: &'a [marchlab_scene::scene::Effect],
    /// Marcher features compiled in.
    pub marcher: &'a [marchlab_scene::scene::Marcher],
    /// Extra defines: `NAME` (defined as 1, e.g. `PROBE_PLANE`) or `NAME=VALUE`.
    pub defines: &'a [&'a str],
    /// Uniform values as text, `(name, value)`.
    pub values: &'a [(&'a str, &'a str)],
}

/// Per sample, one vec4 per requested output.
pub type Outputs = Vec<Vec<[f32; 4]>>;

/// Values of the probe's sliders, parsed as declared; uniforms without an initializer
/// (selectors such as uScene) are plain ints.
#[allow(clippy::type_complexity)]
fn probe_values(
    specs: &[UniformSpec],
    given: &[(&str, &str)],
) -> Result<(BTreeMap<String, UniformValue>, Vec<(String, i32)>), CaseError> {
    let mut values = BTreeMap::new();
    let mut ints = Vec::new();
    for (name, text) in given {
        match specs.iter().find(|s| s.name == *name) {
            Some(s) => {
                let value =
                    UniformValue::parse_as(s.ty, text).map_err(|e| CaseError(e.to_string()))?;
                values.insert(name.to_string(), value);
            }
            None => ints.push((
                name.to_string(),
                text.parse()
                    .map_err(|_| format!("probe uniform {name}={text}: not an int"))?,
            )),
        }
    }
    Ok((values, ints))
}

/// Upload the samples as the float textures `uInput0` and `uInput1`, [`ROW`] samples a row;
/// the size of the grid.
fn upload_inputs(
    engine: &mut Engine,
    inputs: &[[[f64; 4]; 2]],
) -> Result<(usize, usize), CaseError> {
    let n = inputs.len().max(1);
    let (w, h) = (ROW.min(n), n.div_ceil(ROW));
    let mut data = [vec![0f32; w * h * 4], vec![0f32; w * h * 4]];
    for (i, sample) in inputs.iter().enumerate() {
        for (k, v) in sample.iter().enumerate() {
            for c in 0..4 {
                data[k][i * 4 + c] = v[c] as f32;
            }
        }
    }
    for (k, name) in ["uInput0", "uInput1"].iter().enumerate() {
        let tex = texture::upload_f32(&engine.gl, w as u32, h as u32, &data[k])
            .map_err(|e| CaseError(e.to_string()))?;
        engine.add_texture(name, tex);
    }
    Ok((w, h))
}

/// Run `spec` over `inputs` (two vec4 per sample) and read `outputs` vec4s per sample.
pub fn run(
    engine: &mut Engine,
    project: &Project,
    spec: &ProbeSpec,
    inputs: &[[[f64; 4]; 2]],
    outputs: usize,
) -> Result<Outputs, CaseError> {
    let root = project.shader_roots.last().cloned().unwrap_or_default();
    let file = root.join("probes").join(spec.file);
    let mut config = SceneConfig::from_shader(Path::new(&file));
    config.effects = spec.effects.to_vec();
    config.marcher = spec.marcher.to_vec();
    config.defines = spec
        .defines
        .iter()
        .map(|d| match d.split_once('=') {
            Some((name, value)) => (name.to_string(), value.to_string()),
            None => (d.to_string(), "1".to_string()),
        })
        .collect();
    let specs = engine
        .load(project, &config)
        .map_err(|e| CaseError(e.to_string()))?
        .assembly
        .specs
        .clone();
    let (values, ints) = probe_values(&specs, spec.values)?;
    config.values = values;
    let (w, h) = upload_inputs(engine, inputs)?;
    let target =
        Target::new(&engine.gl, w as u32, h as u32).map_err(|e| CaseError(e.to_string()))?;
    let mut out = vec![Vec::with_capacity(outputs); inputs.len()];
    for pass in 0..outputs {
        let mut pass_ints: Vec<(&str, i32)> = ints.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        pass_ints.push(("uProbeOut", pass as i32));
        engine.draw_raw(
            &target,
            &config,
            FrameClock::default(),
            [w as u32, h as u32],
            &pass_ints,
        );
        let rb = target.read(&engine.gl);
        for (i, o) in out.iter_mut().enumerate() {
            // Readback is top row first; sample i sits at GL row i / ROW from the bottom.
            let (x, y) = (i % ROW, i / ROW);
            let idx = ((h - 1 - y) * w + x) * 4;
            o.push([
                rb.stats[idx],
                rb.stats[idx + 1],
                rb.stats[idx + 2],
                rb.stats[idx + 3],
            ]);
        }
    }
    target.delete(&engine.gl);
    Ok(out)
}
