//! What every draw shares: the programs a scene compiles to, one frame's inputs, the cone
//! pre-pass before the main pass, and tiles pasted into the full image.

use super::BuildError;
use marchlab_gpu::Readback;
use marchlab_gpu::{FrameInputs, Program, Renderer};
use marchlab_scene::scene::{Assembly, SceneConfig};
use marchlab_shader::{UniformType, UniformValue};

use super::{FrameClock, Loaded};

/// Run the cone pre-pass of `loaded` (if it has one) for `base`'s full image; returns the
/// texture of start distances the main pass reads, or why it could not run.
pub(super) fn cone_prepass(
    gl: &glow::Context,
    renderer: &Renderer,
    loaded: &mut Loaded,
    base: &FrameInputs,
    kept: bool,
) -> Result<Option<glow::Texture>, super::RenderWarning> {
    if loaded.assembly.prepass.is_none() {
        return Ok(None);
    }
    if kept {
        if let Some(cone) = &loaded.cone {
            return Ok(Some(cone.front_texture()));
        }
    }
    let size = [
        base.resolution[0].div_ceil(marchlab_scene::scene::CONE_TILE),
        base.resolution[1].div_ceil(marchlab_scene::scene::CONE_TILE),
    ];
    if loaded.cone.as_ref().is_some_and(|c| c.size() != size) {
        if let Some(c) = loaded.cone.take() {
            c.delete(gl);
        }
    }
    let warn = |cause: String| super::RenderWarning::ConePrepass {
        file: loaded.assembly.entry.clone(),
        cause,
    };
    if loaded.cone.is_none() {
        let target = marchlab_gpu::pingpong::PingPong::new(gl, size[0], size[1])
            .map_err(|e| warn(e.to_string()))?;
        loaded.cone = Some(target);
    }
    let Some(program) = loaded.program.passes.first_mut() else {
        return Err(warn("its program is missing".into()));
    };
    let Some(cone) = loaded.cone.as_mut() else {
        return Ok(None);
    };
    let f = FrameInputs {
        tile_offset: [0, 0],
        jitter: [0.0, 0.0],
        accumulate: None,
        band: None,
        quads: &[],
        ..*base
    };
    renderer.draw(gl, program, &cone.back(), &f);
    cone.swap();
    loaded.cone_draws += 1;
    Ok(Some(cone.front_texture()))
}

/// The image program and, for a Shadertoy project, one program per buffer pass. Every
/// pass is compiled, so a failure reports the errors of all passes at once.
pub fn build_programs(gl: &glow::Context, assembly: &Assembly) -> Result<Program, BuildError> {
    let mut built = Vec::new();
    let mut diagnostics = Vec::new();
    let mut driver_log = String::new();
    let sources = std::iter::once((&assembly.assembled, &assembly.entry))
        .chain(assembly.prepass.iter().map(|p| (p, &assembly.entry)))
        .chain(assembly.passes.iter().map(|p| (&p.assembled, &p.file)));
    for (assembled, file) in sources {
        match Program::build(gl, assembled, file) {
            Ok(p) => built.push(p),
            Err(e) => {
                diagnostics.extend(e.diagnostics);
                driver_log.push_str(&e.driver_log);
            }
        }
    }
    if !diagnostics.is_empty() {
        for p in built {
            p.delete(gl);
        }
        return Err(marchlab_gpu::CompileError {
            diagnostics,
            driver_log,
        }
        .into());
    }
    let mut built = built.into_iter();
    let mut program = built
        .next()
        .ok_or_else(|| marchlab_gpu::GlError::new("the programs", "none was built"))?;
    program.passes.extend(built);
    if let Some(corners) = &assembly.corners {
        if let Err(e) = program.set_corners(gl, corners) {
            program.delete(gl);
            return Err(e.into());
        }
    }
    Ok(program)
}

/// The uniforms of one frame: the single place a frame's inputs are put together.
pub(super) fn frame_inputs<'a>(
    config: &SceneConfig,
    clock: FrameClock,
    resolution: [u32; 2],
    tile_offset: [u32; 2],
    camera: &'a marchlab_scene::camera::Camera,
    uniforms: &'a [(String, UniformType, UniformValue)],
    date_style: marchlab_scene::channels::date::DateStyle,
) -> FrameInputs<'a> {
    FrameInputs {
        resolution,
        tile_offset,
        jitter: clock.jitter,
        accumulate: clock.accumulate,
        band: clock.band,
        quads: &[],
        time: config.time as f32,
        time_delta: clock.delta,
        frame: clock.frame,
        mouse: clock.mouse,
        camera: camera_uniforms(camera),
        uniforms,
        textures: &[],
        samplers: &[],
        channel_resolution: [[0.0; 3]; 4],
        date: marchlab_scene::channels::date::date_at(
            clock
                .date
                .unwrap_or_else(marchlab_scene::channels::date::now_s),
            date_style,
        ),
        stage: clock
            .stage
            .unwrap_or_else(|| marchlab_gpu::stage::StageUniforms::at_time(config.time)),
    }
}

/// The camera as the shader's uniforms.
pub fn camera_uniforms(camera: &marchlab_scene::camera::Camera) -> marchlab_gpu::CameraUniforms {
    marchlab_gpu::CameraUniforms {
        position: camera.position.as_vec3().to_array(),
        world_from_view: camera.world_from_view().as_mat3().to_cols_array(),
        tan_half_fov: (camera.fov.to_radians() * 0.5).tan() as f32,
    }
}

/// Copy a tile (top row first) into the full image at a bottom-left based offset.
pub(super) fn paste(out: &mut Readback, tile: &Readback, offset: [u32; 2]) {
    let (w, h) = (out.width as usize, out.height as usize);
    for ty in 0..tile.height as usize {
        // Tile row ty (from its top) sits at image row counted from the bottom:
        let from_bottom = offset[1] as usize + (tile.height as usize - 1 - ty);
        if from_bottom >= h {
            continue;
        }
        let y = h - 1 - from_bottom;
        let x0 = offset[0] as usize;
        let n = (tile.width as usize).min(w - x0);
        let src = ty * tile.width as usize * 4;
        let dst = (y * w + x0) * 4;
        out.color[dst..dst + n * 4].copy_from_slice(&tile.color[src..src + n * 4]);
        out.stats[dst..dst + n * 4].copy_from_slice(&tile.stats[src..src + n * 4]);
    }
}
