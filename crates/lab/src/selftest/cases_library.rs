//! The library table on the driver: every row's function (`probes/library.glsl` with the
//! row's probe body) at its sample points against its f64 reference. Exact rows must agree
//! within 1e-5 of their size; bounds must also stay at or below the true distance and keep
//! its sign; field rows must agree with the reference whose Lipschitz constant
//! `sdf_table::checks` proves. A mutant of one function checks that row first.

use super::probe::ProbeSpec;
use super::{Case, CaseError, Ctx, Outcome};
use crate::sdf_table::{self, checks, Class, Func};

/// Agreement with the reference, relative to the row's size.
pub const TOLERANCE: f64 = 1e-5;

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "library_exact", description: "every exact row of the library table (primitives, 2D shapes, exact operators and transforms) vs its f64 reference at >= 200 points inside, outside and 1e-3 from the surface; error = max |d_gpu - d_ref| / size", guards: &["library", "primitives"], run: exact },
        Case { name: "library_bounds_and_fields", description: "every bound row never above its true distance (sign kept 1e-3 away from the surface) and every field row (operators, domain operators, combinators) vs its f64 reference, whose Lipschitz factor is proved in f64; error = max excess / size", guards: &["library", "transforms"], run: bounds_and_fields },
    ]
}

/// The rows `want` selects, the mutant's focus first.
fn rows(ctx: &Ctx, want: fn(&Func) -> bool) -> Vec<Func> {
    let mut rows: Vec<Func> = sdf_table::table().into_iter().filter(want).collect();
    if let Some(focus) = &ctx.focus {
        rows.sort_by_key(|f| f.id() != *focus);
    }
    rows
}

/// The row's function on the driver at `pts`: (value, NaN/Inf).
fn probe(ctx: &mut Ctx, f: &Func, pts: &[glam::DVec3]) -> Result<Vec<(f64, bool)>, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|p| [[p.x, p.y, p.z, 0.0], [0.0; 4]])
        .collect();
    let define = format!("LIBRARY_CALL={}", f.probe);
    let spec = ProbeSpec {
        file: "library.glsl",
        effects: &[],
        marcher: &[],
        defines: &[&define],
        values: &[],
    };
    let out = ctx
        .probe(&spec, &inputs, 1)
        .map_err(|e| CaseError(format!("{}: {}", f.id(), e.0)))?;
    Ok(out
        .iter()
        .map(|o| (f64::from(o[0][0]), o[0][1] > 0.5))
        .collect())
}

/// The worst of one row: (error / size, where).
fn row_error(ctx: &mut Ctx, f: &Func) -> Result<(f64, String), CaseError> {
    let pts = checks::points(f);
    let got = probe(ctx, f, &pts)?;
    let mut worst = (0.0f64, String::new());
    for (p, (d, bad)) in pts.iter().zip(got) {
        // The point the GPU saw.
        let p32 = p.as_vec3().as_dvec3();
        let want = (f.reference)(p32);
        let mut err = if bad {
            f64::INFINITY
        } else {
            (d - want).abs() / f.size
        };
        if let Class::Bound(truth) = f.class {
            let t = truth(p32);
            let s = 1e-3 * f.size;
            if t > 0.0 {
                err = err.max((d - t).max(0.0) / f.size);
            }
            if t > s && d <= 0.0 || t < -s && d >= 0.0 {
                err = f64::INFINITY;
            }
        }
        if err > worst.0 {
            worst = (err, format!("{} at {p32:.4}: {d:.7} vs {want:.7}", f.id()));
        }
    }
    Ok(worst)
}

fn run_rows(ctx: &mut Ctx, want: fn(&Func) -> bool) -> Result<Outcome, CaseError> {
    let rows = rows(ctx, want);
    let mut worst = (0.0f64, String::new());
    for f in &rows {
        let e = row_error(ctx, f)?;
        if e.0 > worst.0 {
            worst = e;
        }
        if worst.0 > TOLERANCE {
            break;
        }
    }
    Ok(Outcome::new(
        worst.0,
        TOLERANCE,
        format!("{} functions; worst {}", rows.len(), worst.1),
    ))
}

fn exact(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    run_rows(ctx, |f| matches!(f.class, Class::Exact))
}

fn bounds_and_fields(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    run_rows(ctx, |f| !matches!(f.class, Class::Exact))
}
