//! What every row promises, proved on its f64 reference: sampled points (random within 2
//! size, and pairs straddling the surface found by projecting along the gradient), the
//! largest secant slope (Lipschitz constant), the closest-point test that makes an exact
//! row exact (with a slope of at most 1, a point q = p - f(p) grad f(p) on the surface proves
//! f(p) is the distance), and for bounds the true distance never undercut.

use super::glsl::V3;
use super::{Class, Func};
use crate::exact::Lcg;

/// Slopes above the stated factor by more than this fail.
pub const LIPSCHITZ_TOLERANCE: f64 = 1e-4;

/// Where a row is sampled: 160 random points within 2 size, and 40 surface points found by
/// projection, each 1e-3 size outside and inside (fewer where the projection fails).
pub fn points(f: &Func) -> Vec<V3> {
    let mut rng = Lcg(0x5eed ^ f.signature.len() as u64 ^ (f.name.len() as u64) << 8);
    let s = f.size;
    let mut pts: Vec<V3> = (0..160).map(|_| rng.point(2.0 * s)).collect();
    let mut surface = Vec::new();
    for _ in 0..400 {
        if surface.len() >= 40 {
            break;
        }
        // Newton steps along the gradient (not always of unit length: a field row's).
        let mut q = rng.point(1.5 * s);
        let mut n = V3::ZERO;
        for _ in 0..6 {
            let g = gradient(f.reference, q, s);
            if g.length() < 1e-3 {
                break;
            }
            n = g.normalize();
            q -= g * ((f.reference)(q) / g.length_squared());
        }
        if (f.reference)(q).abs() < 1e-9 * s && n != V3::ZERO {
            surface.push((q, n));
        }
    }
    // Where the gradient is no use (a bound's interior), the surface along rays from the
    // origin, by bisection of a sign change.
    for _ in 0..400 {
        if surface.len() >= 40 {
            break;
        }
        let u = rng.point(1.0).normalize_or_zero();
        let (mut lo, mut hi) = (0.0, 3.0 * s);
        let f0 = (f.reference)(V3::ZERO);
        if u == V3::ZERO || (f.reference)(u * hi).signum() == f0.signum() {
            continue;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (f.reference)(u * mid).signum() == f0.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        surface.push((u * 0.5 * (lo + hi), u));
    }
    for (q, n) in surface {
        pts.push(q + n * 1e-3 * s);
        pts.push(q - n * 1e-3 * s);
    }
    pts
}

/// The gradient by central differences.
pub fn gradient(f: fn(V3) -> f64, p: V3, size: f64) -> V3 {
    let h = 1e-6 * size;
    V3::new(
        f(p + V3::X * h) - f(p - V3::X * h),
        f(p + V3::Y * h) - f(p - V3::Y * h),
        f(p + V3::Z * h) - f(p - V3::Z * h),
    ) / (2.0 * h)
}

/// The gradient by central differences, normalised (zero where it is not about unit length:
/// a kink or a flat region).
pub fn unit_gradient(f: fn(V3) -> f64, p: V3, size: f64) -> V3 {
    let g = gradient(f, p, size);
    if (g.length() - 1.0).abs() < 1e-3 {
        g.normalize()
    } else {
        V3::ZERO
    }
}

/// The largest secant slope |f(a) - f(b)| / |a - b| over 4000 random pairs 1e-3 size apart
/// (and as many 0.05 size apart) within 2 size.
pub fn lipschitz(f: &Func) -> (f64, V3) {
    let mut rng = Lcg(0x11b ^ f.signature.len() as u64);
    let s = f.size;
    let mut worst = (0.0f64, V3::ZERO);
    for delta in [1e-3 * s, 0.05 * s] {
        for _ in 0..4000 {
            let a = rng.point(2.0 * s);
            let u = rng.point(1.0).normalize_or_zero();
            if u == V3::ZERO {
                continue;
            }
            let b = a + u * delta;
            let slope = ((f.reference)(a) - (f.reference)(b)).abs() / delta;
            if slope > worst.0 {
                worst = (slope, a);
            }
        }
    }
    worst
}

/// A row's promise, checked on its reference: `Err` says which point breaks it.
pub fn prove(f: &Func) -> Result<String, String> {
    let (slope, at) = lipschitz(f);
    let stated = match f.class {
        Class::Field { lipschitz, .. } => lipschitz,
        Class::Exact => 1.0,
        // A bound promises never to exceed the distance; its slope may be anything inside.
        Class::Bound(_) => f64::INFINITY,
    };
    if slope > stated + LIPSCHITZ_TOLERANCE {
        return Err(format!(
            "{}: sampled Lipschitz constant {slope:.6} above the stated {stated} (at {at:.4})",
            f.id()
        ));
    }
    match f.class {
        Class::Exact => {
            exact(f).map(|n| format!("slope {slope:.6}; {n} closest points on the surface"))
        }
        Class::Bound(truth) => bound(f, truth)
            .map(|n| format!("slope {slope:.6}; {n} points never above the true distance")),
        Class::Field { .. } => Ok(format!("slope {slope:.6}")),
    }
}

/// Exact rows: at each point off the surface with a unit gradient, q = p - f(p) n lies on the
/// surface (|f(q)| <= 1e-6 size). At least half of the points must be tested.
fn exact(f: &Func) -> Result<usize, String> {
    let pts = points(f);
    let mut tested = 0;
    for p in &pts {
        let d = (f.reference)(*p);
        let n = unit_gradient(f.reference, *p, f.size);
        if d.abs() < 1e-6 * f.size || n == V3::ZERO {
            continue;
        }
        let q = *p - n * d;
        let at = (f.reference)(q);
        if at.abs() > 1e-6 * f.size {
            return Err(format!("{}: at {p:.4} the field says {d:.6}, but the point that far along the gradient reads {at:.3e}: not the distance", f.id()));
        }
        tested += 1;
    }
    if tested * 2 < pts.len() {
        return Err(format!(
            "{}: only {tested} of {} points had a usable gradient",
            f.id(),
            pts.len()
        ));
    }
    Ok(tested)
}

/// Bound rows: never above the true distance, the same sign wherever the truth is 1e-3 size
/// away from 0 (a true distance known only by its sign inside reads -1e-300).
fn bound(f: &Func, truth: fn(V3) -> f64) -> Result<usize, String> {
    let pts = points(f);
    for p in &pts {
        let (d, t) = ((f.reference)(*p), truth(*p));
        if t > 0.0 && d > t + 1e-6 * f.size {
            return Err(format!(
                "{}: at {p:.4} the bound {d:.6} is above the true distance {t:.6}",
                f.id()
            ));
        }
        if t > 1e-3 * f.size && d <= 0.0 || t < -1e-3 * f.size && d >= 0.0 {
            return Err(format!(
                "{}: at {p:.4} the bound {d:.6} has the wrong sign (true {t:.6})",
                f.id()
            ));
        }
    }
    Ok(pts.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_keeps_its_promise_in_f64() {
        let rows = super::super::table();
        let failures: Vec<String> = rows.iter().filter_map(|f| prove(f).err()).collect();
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    #[test]
    fn the_table_is_broad_unique_and_names_what_the_files_declare() {
        let rows = super::super::table();
        assert!(rows.len() >= 90, "{} functions", rows.len());
        let mut ids: Vec<String> = rows.iter().map(Func::id).collect();
        ids.sort();
        let n = ids.len();
        ids.dedup();
        assert_eq!(ids.len(), n, "one row per function");
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders");
        for f in &rows {
            let text = std::fs::read_to_string(root.join(f.file)).expect("library file");
            assert!(
                text.contains(&format!("{} {{", f.signature))
                    || text.contains(&format!("{} {{ ", f.signature)),
                "{}: `{}` is not declared in {}",
                f.id(),
                f.signature,
                f.file
            );
            assert!(
                f.probe.contains(&format!("{}(", f.name)),
                "{}: its probe does not call it",
                f.id()
            );
            assert!(
                points(f).len() >= 200,
                "{}: {} points",
                f.id(),
                points(f).len()
            );
        }
    }

    #[test]
    fn a_wrong_reference_is_caught() {
        // The proof is not a formality: a sphere's distance halved is still a bound, but not
        // exact; doubled it overestimates.
        let mut rows = super::super::table();
        let mut f = rows.remove(0);
        f.reference = |p| (p.length() - 0.8) * 0.5;
        assert!(prove(&f).is_err());
        f.reference = |p| (p.length() - 0.8) * 2.0;
        assert!(prove(&f).is_err());
    }
}
