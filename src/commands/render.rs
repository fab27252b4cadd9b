//! `marchlab render`: images, tiled images and frame sequences through the shared engine,
//! written as PNGs that carry their parameters.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Result};
use marchlab::capture::{write_png, RenderParams};
use marchlab::preset::{parse_list, KNOWN_EFFECTS, KNOWN_MARCHER};
use marchlab::scene::{Project, SceneConfig};

use crate::cli::RenderArgs;

pub fn run(project: &Project, args: &RenderArgs) -> Result<ExitCode> {
    let (mut config, stored_size, stored_samples) = match &args.from_png {
        Some(png) => {
            let params = RenderParams::from_png(png)?;
            (params.to_config()?, Some(params.size), Some(params.samples))
        }
        None => (super::scene_config(project, &args.scene)?, None, None),
    };
    apply_overrides(&mut config, args)?;
    let (_ctx, mut engine) = super::headless_engine(project, &mut config, &args.scene.set)?;
    let (w, h) = args.size.or(stored_size).unwrap_or((600, 400));
    let tiles = args.tiles.unwrap_or((1, 1));
    let mut samples = args.samples.or(stored_samples).unwrap_or(1);
    if samples > 1 && config.view != "color" {
        eprintln!("note: --samples {samples} ignored for the {} view: debug views show one sample at pixel centres", config.view);
        samples = 1;
    }
    let frames = args.frames.unwrap_or(1);
    if frames > 1 && !args.out.to_string_lossy().contains('%') {
        bail!("--frames {frames}: --out must be a pattern such as out/frame_%04d.png");
    }
    let start_time = config.time;
    for i in 0..frames {
        config.time = start_time + f64::from(i) / args.fps;
        let clock = marchlab::engine::FrameClock {
            frame: i as i32,
            delta: (1.0 / args.fps) as f32,
            ..Default::default()
        };
        let image = engine.render_clocked(&config, w, h, tiles, samples, clock)?;
        let mut params = RenderParams::from_config(
            &config,
            &engine.values(&config),
            (w, h),
            engine.info.to_string(),
        );
        params.samples = samples;
        let out = if args.frames.is_some() {
            frame_path(&args.out, i)
        } else {
            args.out.clone()
        };
        write_png(&out, w, h, &image.color, &params.text_chunks())?;
        if image.nan_pixels() > 0 {
            eprintln!(
                "warning: {} pixels are NaN/Inf (see --view nan)",
                image.nan_pixels()
            );
        }
        eprintln!(
            "wrote {} ({w}x{h}; {:.1} SDF evaluations, {:.1} steps per pixel)",
            out.display(),
            image.stat_mean(0),
            image.stat_mean(1)
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn apply_overrides(config: &mut SceneConfig, args: &RenderArgs) -> Result<()> {
    if let Some(v) = &args.view {
        if !marchlab::scene::VIEWS.contains(&v.as_str()) {
            bail!(
                "--view {v}: unknown view; use one of {}",
                marchlab::scene::VIEWS.join(", ")
            );
        }
        config.view = v.clone();
    }
    if let Some(m) = &args.marcher {
        config.marcher = parse_list("--marcher", m, KNOWN_MARCHER)?;
    }
    if let Some(e) = &args.effects {
        config.effects = parse_list("--effects", e, KNOWN_EFFECTS)?;
    }
    if let Some(t) = args.scene.time {
        config.time = t;
    }
    Ok(())
}

/// `out/frame_%04d.png` with frame 7 → `out/frame_0007.png` (also `%d`, `%05d`, ...).
pub fn frame_path(pattern: &Path, frame: u32) -> PathBuf {
    let s = pattern.to_string_lossy();
    let Some(start) = s.find('%') else {
        return pattern.to_path_buf();
    };
    let rest = &s[start + 1..];
    let Some(end) = rest.find('d') else {
        return pattern.to_path_buf();
    };
    let width: usize = rest[..end].trim_start_matches('0').parse().unwrap_or(0);
    PathBuf::from(format!(
        "{}{:0width$}{}",
        &s[..start],
        frame,
        &rest[end + 1..]
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_patterns() {
        for (pat, n, want) in [
            ("out/frame_%04d.png", 7, "out/frame_0007.png"),
            ("f%d.png", 12, "f12.png"),
            ("a_%03d_b.png", 5, "a_005_b.png"),
        ] {
            assert_eq!(frame_path(Path::new(pat), n), PathBuf::from(want));
        }
    }
}
