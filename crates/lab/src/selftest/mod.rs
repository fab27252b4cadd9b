//! `marchlab selftest`: a catalogue of numerically hard cases run on the current GL driver.
//! Probe shaders built from the real library files write raw floats into an RGBA32F target;
//! the host checks them against values computed in f64. The same catalogue runs in
//! `cargo test` (tests/selftest.rs): one source of truth.

mod cases_ao;
mod cases_geometry;
mod cases_library;
mod cases_limits;
mod cases_march;
mod cases_normals;
mod cases_planes;
mod cases_relax;
mod cases_render;
mod cases_reuse;
mod cases_reuse_moving;
mod cases_shading;
mod cases_shadow;
mod cases_shapes;
mod cases_surface;
pub mod guards;
pub mod mutants;
mod primitives;
pub mod probe;
pub mod steps;

use marchlab_render::engine::Engine;
use marchlab_scene::scene::Project;

/// Why a case could not run (it then fails with this reason): a probe that did not build, a
/// preset that did not load, an output that was missing.
#[derive(Clone, Debug, thiserror::Error)]
#[error("{0}")]
pub struct CaseError(pub String);

impl From<String> for CaseError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<&str> for CaseError {
    fn from(s: &str) -> Self {
        Self(s.to_string())
    }
}

/// A case's measured result.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The measured error (its unit is in the description).
    pub error: f64,
    /// The largest error that passes.
    pub tolerance: f64,
    /// What was seen, for the report.
    pub detail: String,
}

impl Outcome {
    /// Passes when `error <= tolerance` (NaN fails).
    pub fn new(error: f64, tolerance: f64, detail: impl Into<String>) -> Self {
        Self {
            error,
            tolerance,
            detail: detail.into(),
        }
    }

    /// Whether it passed.
    pub fn pass(&self) -> bool {
        self.error <= self.tolerance
    }
}

/// What a case gets to work with.
pub struct Ctx<'a> {
    /// The engine on the current GL context.
    pub engine: &'a mut Engine,
    /// Shader roots and presets.
    pub project: &'a Project,
    /// The library function a mutant edits (`name(types)`): the library cases check it first.
    pub focus: Option<String>,
}

impl Ctx<'_> {
    /// Run a probe (see [`probe::run`]).
    pub fn probe(
        &mut self,
        spec: &probe::ProbeSpec,
        inputs: &[[[f64; 4]; 2]],
        outputs: usize,
    ) -> Result<probe::Outputs, CaseError> {
        probe::run(self.engine, self.project, spec, inputs, outputs)
    }
}

/// One hard case.
pub struct Case {
    /// Short name (`--case NAME`).
    pub name: &'static str,
    /// What it checks and in what unit the error is.
    pub description: &'static str,
    /// The features whose promises it checks (marcher features, effects, or `marcher`,
    /// `normals`, `primitives`, `transforms`): docs/numerics.md's catalogue table.
    pub guards: &'static [&'static str],
    /// The check.
    pub run: fn(&mut Ctx) -> Result<Outcome, CaseError>,
}

/// A case's line in the report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CaseResult {
    /// Case name.
    pub name: String,
    /// What it checks.
    pub description: String,
    /// `PASS` or `FAIL`.
    pub status: String,
    /// Measured error.
    pub error: f64,
    /// Tolerance.
    pub tolerance: f64,
    /// What was seen.
    pub detail: String,
}

/// The whole catalogue, in order.
pub fn catalogue() -> Vec<Case> {
    let mut all = Vec::new();
    all.extend(cases_geometry::cases());
    all.extend(cases_shapes::cases());
    all.extend(cases_march::cases());
    all.extend(cases_normals::cases());
    all.extend(cases_relax::cases());
    all.extend(cases_surface::cases());
    all.extend(cases_planes::cases());
    all.extend(cases_shading::cases());
    all.extend(cases_shadow::cases());
    all.extend(cases_ao::cases());
    all.extend(cases_limits::cases());
    all.extend(cases_render::cases());
    all.extend(cases_reuse::cases());
    all.extend(cases_reuse_moving::cases());
    all.extend(cases_library::cases());
    all
}

/// Run the cases whose name contains `filter` (all when None).
pub fn run(ctx: &mut Ctx, filter: Option<&str>) -> Vec<CaseResult> {
    catalogue()
        .into_iter()
        .filter(|c| filter.is_none_or(|f| c.name.contains(f)))
        .map(|c| {
            let (status, error, tolerance, detail) = match (c.run)(ctx) {
                Ok(o) => (
                    if o.pass() { "PASS" } else { "FAIL" },
                    o.error,
                    o.tolerance,
                    o.detail,
                ),
                Err(e) => ("FAIL", f64::NAN, f64::NAN, format!("could not run: {e}")),
            };
            CaseResult {
                name: c.name.into(),
                description: c.description.into(),
                status: status.into(),
                error,
                tolerance,
                detail,
            }
        })
        .collect()
}
