//! ISF's passes on the GL side: one ping-pong pair per `TARGET` (RGBA8, or RGBA32F with
//! `FLOAT`; clamped and linear, as the reference renderer makes them), sized every frame by
//! its pass's expressions and cleared when that size changes or time runs back. Once per
//! frame the passes before the last draw the same program into their targets in order, with
//! `PASSINDEX` and `RENDERSIZE` of the pass; each pair swaps at once, so a later pass reads
//! this frame's target and a pass reading its own (`PERSISTENT` feedback) the last frame's.
//! The output draw (the last pass) then binds every target. A last pass with a `TARGET`
//! draws it too, and the output reads that target as the pass itself did (its last frame),
//! so both compute the same picture.

use marchlab_gpu::pingpong::{PingPong, Texels};
use marchlab_gpu::{FrameInputs, Renderer};
use marchlab_shader::dialects::isf::Pass;
use marchlab_shader::{UniformType, UniformValue};

use super::{Loaded, RenderWarning};

/// A file's targets and what the output draw binds.
pub struct IsfTargets {
    targets: Vec<Target>,
    /// The frame, time and output size the passes last ran for.
    last: Option<(i32, u32, [u32; 2])>,
    /// Target → the texture the output draw reads and its size.
    bound: Vec<(String, glow::Texture, [u32; 2])>,
}

struct Target {
    pass: usize,
    name: String,
    texels: Texels,
    buffer: Option<PingPong>,
}

impl IsfTargets {
    /// The targets of `passes`; None when no pass has one.
    pub fn new(passes: &[Pass]) -> Option<Self> {
        let targets: Vec<Target> = passes
            .iter()
            .enumerate()
            .filter_map(|(i, p)| {
                p.target.as_ref().map(|name| Target {
                    pass: i,
                    name: name.clone(),
                    texels: match (p.float, p.nearest) {
                        (true, _) => Texels::Rgba32FClamped,
                        (false, true) => Texels::Rgba8Nearest,
                        (false, false) => Texels::Rgba8,
                    },
                    buffer: None,
                })
            })
            .collect();
        (!targets.is_empty()).then_some(Self {
            targets,
            last: None,
            bound: Vec::new(),
        })
    }

    /// What the output draw binds: each target's texture.
    pub fn textures(&self) -> impl Iterator<Item = (String, glow::Texture, u32)> + '_ {
        self.bound
            .iter()
            .map(|(n, t, _)| (n.clone(), *t, glow::TEXTURE_2D))
    }

    /// `_NAME_imgSize` of each target.
    pub fn sizes(&self) -> impl Iterator<Item = (String, [u32; 2])> + '_ {
        self.bound.iter().map(|(n, _, s)| (n.clone(), *s))
    }

    /// Free the targets.
    pub fn delete(self, gl: &glow::Context) {
        for t in self.targets {
            if let Some(b) = t.buffer {
                b.delete(gl);
            }
        }
    }
}

/// An image-size uniform, `_NAME_imgSize`.
pub fn size_uniform(name: &str, [w, h]: [u32; 2]) -> (String, UniformType, UniformValue) {
    (
        format!("_{name}_imgSize"),
        UniformType::Vec2,
        UniformValue::Vec(vec![f64::from(w), f64::from(h)]),
    )
}

/// `PASSINDEX` set to `i`.
pub fn pass_index(i: usize) -> (String, UniformType, UniformValue) {
    (
        "PASSINDEX".into(),
        UniformType::Int,
        UniformValue::Int(i as i64),
    )
}

/// An input's value as a number, for a size expression.
fn number(values: &[(String, UniformType, UniformValue)], name: &str) -> Option<f64> {
    values
        .iter()
        .find(|(n, _, _)| n == name)
        .and_then(|(_, _, v)| match v {
            UniformValue::Float(x) => Some(*x),
            UniformValue::Int(i) => Some(*i as f64),
            UniformValue::Bool(b) => Some(f64::from(u8::from(*b))),
            UniformValue::Vec(_) => None,
        })
}

/// Draw the passes before the output's for `base`'s frame (once per frame: another tile or
/// sample of it reuses them). `values` are the frame's uniforms, image sizes included.
pub fn run(
    gl: &glow::Context,
    renderer: &Renderer,
    loaded: &mut Loaded,
    base: &FrameInputs,
) -> Result<(), RenderWarning> {
    let Some(isf) = loaded.isf.as_mut() else {
        return Ok(());
    };
    let key = (base.frame, base.time.to_bits(), base.resolution);
    if isf.last == Some(key) {
        return Ok(());
    }
    let warn = |cause: String| RenderWarning::IsfPasses {
        file: loaded.assembly.entry.clone(),
        cause,
    };
    let restart = isf.last.is_some_and(|(f, _, _)| base.frame < f);
    isf.last = Some(key);
    let passes = &loaded.assembly.isf_passes;
    let value = |n: &str| number(base.uniforms, n);
    for t in isf.targets.iter_mut() {
        let size = passes[t.pass]
            .size(base.resolution, &value)
            .map_err(|e| warn(format!("pass {}: {e}", t.pass + 1)))?;
        if restart || t.buffer.as_ref().is_some_and(|b| b.size() != size) {
            if let Some(b) = t.buffer.take() {
                b.delete(gl);
            }
        }
        if t.buffer.is_none() {
            let b = PingPong::with_texels(gl, size[0], size[1], t.texels)
                .map_err(|e| warn(e.to_string()))?;
            t.buffer = Some(b);
        }
    }
    let last = passes.len().saturating_sub(1);
    // A video an image input reads (the video channel, at this frame's time).
    let channels = loaded
        .multipass
        .as_mut()
        .map(|mp| mp.inputs(gl, &loaded.assembly.image_channels));
    let mut bound = Vec::new();
    for (i, _) in passes.iter().enumerate() {
        let Some(k) = isf.targets.iter().position(|t| t.pass == i) else {
            continue;
        };
        let mut textures: Vec<(String, glow::Texture, u32)> = loaded
            .textures
            .iter()
            .map(|(n, t)| (n.clone(), *t, glow::TEXTURE_2D))
            .collect();
        let mut samplers = Vec::new();
        if let Some(c) = &channels {
            textures.extend(c.textures.iter().cloned());
            samplers.clone_from(&c.samplers);
        }
        let mut uniforms = base.uniforms.to_vec();
        for t in &isf.targets {
            if let Some(b) = &t.buffer {
                textures.push((t.name.clone(), b.front_texture(), glow::TEXTURE_2D));
                uniforms.push(size_uniform(&t.name, b.size()));
            }
        }
        uniforms.push(pass_index(i));
        let name = isf.targets[k].name.clone();
        let Some(buffer) = isf.targets[k].buffer.as_mut() else {
            continue;
        };
        let f = FrameInputs {
            resolution: buffer.size(),
            tile_offset: [0, 0],
            jitter: [0.0, 0.0],
            accumulate: None,
            band: None,
            quads: &[],
            textures: &textures,
            samplers: &samplers,
            uniforms: &uniforms,
            ..*base
        };
        renderer.draw(gl, &mut loaded.program, &buffer.back(), &f);
        if i == last {
            // The output draw reads what this pass read.
            bound.push((name, buffer.front_texture(), buffer.size()));
        }
        buffer.swap();
    }
    for t in &isf.targets {
        if let Some(b) = &t.buffer {
            if !bound.iter().any(|(n, _, _)| *n == t.name) {
                bound.push((t.name.clone(), b.front_texture(), b.size()));
            }
        }
    }
    isf.bound = bound;
    Ok(())
}
