//! The numerics check as a diagnostic (opt-in): after a preset builds and nothing newer
//! waits, its field is measured as `marchlab check --numerics` measures it, and a slope above
//! 1 or an overshoot is a warning at the scene's `sceneObjects`.

use marchlab_render::engine::Engine;
use marchlab_render::inspect::numerics::{measure, numerics_config, SLOPE_TOLERANCE};
use marchlab_scene::scene::Project;
use marchlab_shader::Severity;

use super::checker::Snapshot;
use super::messages::Found;
use super::symbols::{definitions, DefKind};
use super::targets::Target;

/// The image the field is measured on (rays per side); small, as it runs while the user types.
pub const SIZE: (u32, u32) = (160, 120);

/// The warning for `target`'s field (empty when it is safe); `None` when it cannot be
/// measured (no marcher, a build error the build check already shows).
pub fn check(
    engine: &mut Engine,
    target: &Target,
    project: &Project,
    snapshot: &Snapshot,
) -> Option<Vec<Found>> {
    let config = target.config(&snapshot.unsaved).ok()?;
    let config = numerics_config(&config).ok()?;
    engine.load(project, &config).ok()?;
    let figures = measure(engine, &config, SIZE).ok()?;
    if figures.max_slope.is_finite()
        && figures.max_slope <= 1.0 + SLOPE_TOLERANCE
        && !figures.unsafe_field()
    {
        return Some(Vec::new());
    }
    let deps = engine.loaded()?.assembly.assembled.deps.clone();
    let (file, line) = deps
        .iter()
        .find_map(|f| {
            let text = snapshot.unsaved.read(f).ok()?;
            definitions(&String::from_utf8_lossy(&text))
                .into_iter()
                .find(|d| d.name == "sceneObjects" && d.kind == DefKind::Function)
                .map(|d| (f.clone(), d.line))
        })
        .unwrap_or_else(|| (target.file(), 0));
    Some(vec![Found {
        file,
        line,
        column: None,
        severity: Severity::Warning,
        message: format!(
            "{} at {}x{}: this field is not a distance bound; multiply it by the safe factor or fix the slope (`marchlab check --numerics` gives the same figures)",
            figures.summary(),
            SIZE.0,
            SIZE.1
        ),
    }])
}
