//! Golden images: every preset rendered at a small size and compared with a committed
//! reference. `marchlab golden --update` regenerates them; the test suite compares.

use std::path::{Path, PathBuf};

use crate::image_diff::{compare_rgba, ImageError};
use marchlab_render::engine::BuildError;
use marchlab_render::engine::Engine;
use marchlab_scene::scene::{Project, SceneConfig};

/// Size of the golden renders.
pub const SIZE: (u32, u32) = (160, 120);

/// A render passes when its PSNR against the reference is at least this. Chosen to absorb
/// rounding differences between Mesa versions and CPUs (a visible change is < 30 dB).
pub const MIN_PSNR_DB: f64 = 35.0;

/// Folder of the references.
pub fn dir(root: &Path) -> PathBuf {
    root.join("tests").join("golden")
}

/// Render one preset at [`SIZE`]; returns RGBA8.
pub fn render(
    engine: &mut Engine,
    project: &Project,
    preset_file: &Path,
) -> Result<Vec<u8>, BuildError> {
    let config = SceneConfig::from_preset(preset_file)?;
    engine.load(project, &config)?;
    Ok(engine
        .render(
            &config,
            &marchlab_render::engine::RenderRequest::new(SIZE.0, SIZE.1),
        )?
        .color)
}

/// Why a golden reference cannot be compared with.
#[derive(Debug, thiserror::Error)]
pub enum GoldenError {
    /// Missing or not an image.
    #[error("{}: cannot read the reference ({cause}); run `marchlab golden --update`", file.display())]
    Read {
        /// The reference PNG.
        file: std::path::PathBuf,
        /// The decoder's reason.
        cause: image::ImageError,
    },
    /// Not the size references are rendered at.
    #[error("{}: reference is {size:?}, expected {SIZE:?}; run `marchlab golden --update`", file.display())]
    Size {
        /// The reference PNG.
        file: std::path::PathBuf,
        /// Its size.
        size: (u32, u32),
    },
}

/// Compare a render with the stored reference for `name`.
pub fn compare_with_reference(
    root: &Path,
    name: &str,
    rgba: &[u8],
) -> Result<ImageError, GoldenError> {
    let path = dir(root).join(format!("{name}.png"));
    let reference = image::open(&path)
        .map_err(|cause| GoldenError::Read {
            file: path.clone(),
            cause,
        })?
        .to_rgba8();
    if reference.dimensions() != SIZE {
        return Err(GoldenError::Size {
            file: path,
            size: reference.dimensions(),
        });
    }
    Ok(compare_rgba(rgba, reference.as_raw()))
}
