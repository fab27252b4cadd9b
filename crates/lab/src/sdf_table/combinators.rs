//! Rows of hg_sdf's combinators (combinators.glsl) on two overlapping shapes, and of the GDF
//! polyhedra (polyhedra.glsl), ported to f64 as hg_sdf writes them.

use super::domain::{p_mod1, p_r45};
use super::glsl::*;
use super::{truth, Class, Func, Kind};

fn row(
    name: &'static str,
    signature: &'static str,
    probe: &'static str,
    reference: fn(V3) -> f64,
    lipschitz: f64,
    note: &'static str,
) -> Func {
    Func {
        name,
        kind: Kind::Combinator,
        file: "lib/combinators.glsl",
        signature,
        probe,
        reference,
        class: Class::Field { lipschitz, note },
        size: 1.0,
    }
}

/// The two shapes every combinator row combines (the probes' `a` and `b`).
fn ab(p: V3) -> (f64, f64) {
    (
        sd_box(p - V3::new(0.3, 0.0, 0.0), V3::splat(0.5)),
        sd_sphere(p + V3::new(0.3, 0.1, 0.0), 0.55),
    )
}

const SQRT_HALF: f64 = std::f64::consts::FRAC_1_SQRT_2;

fn chamfer_i(a: f64, b: f64, r: f64) -> f64 {
    a.max(b).max((a + r + b) * SQRT_HALF)
}

fn round_i(a: f64, b: f64, r: f64) -> f64 {
    (-r).min(a.max(b)) + V2::new(r + a, r + b).max(V2::ZERO).length()
}

fn columns_u(a: f64, b: f64, r: f64, n: f64) -> f64 {
    if a < r && b < r {
        let cr = r * 2f64.sqrt() / ((n - 1.0) * 2.0 + 2f64.sqrt());
        let mut p = p_r45(V2::new(a, b));
        p.x -= 2f64.sqrt() / 2.0 * r;
        p.x += cr * 2f64.sqrt();
        if modf(n, 2.0) == 1.0 {
            p.y += cr;
        }
        p.y = p_mod1(p.y, cr * 2.0).0;
        (p.length() - cr).min(p.x).min(a).min(b)
    } else {
        a.min(b)
    }
}

fn columns_d(a: f64, b: f64, r: f64, n: f64) -> f64 {
    let a = -a;
    let m = a.min(b);
    if a < r && b < r {
        let cr = r * 2f64.sqrt() / ((n - 1.0) * 2.0 + 2f64.sqrt());
        let mut p = p_r45(V2::new(a, b));
        p.y += cr;
        p.x -= 2f64.sqrt() / 2.0 * r;
        p.x += -cr * 2f64.sqrt() / 2.0;
        if modf(n, 2.0) == 1.0 {
            p.y += cr;
        }
        p.y = p_mod1(p.y, cr * 2.0).0;
        -(-p.length() + cr).max(p.x).min(a).min(b)
    } else {
        -m
    }
}

fn stairs_u(a: f64, b: f64, r: f64, n: f64) -> f64 {
    let s = r / n;
    let u = b - r;
    a.min(b)
        .min(0.5 * (u + a + (modf(u - a + s, 2.0 * s) - s).abs()))
}

macro_rules! probe {
    ($call:literal) => {
        concat!("float a = sdBox(p - vec3(0.3, 0.0, 0.0), vec3(0.5)); float b = sdSphere(p + vec3(0.3, 0.1, 0.0), 0.55); return ", $call, ";")
    };
}

/// The rows.
pub fn rows() -> Vec<Func> {
    let root2 = std::f64::consts::SQRT_2;
    let disc = "discontinuous where it skips its work (hg_sdf's note)";
    vec![
        row(
            "fOpUnionChamfer",
            "float fOpUnionChamfer(float a, float b, float r)",
            probe!("fOpUnionChamfer(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                a.min(b).min((a - 0.2 + b) * SQRT_HALF)
            },
            root2,
            "(a + b) / sqrt 2 near the seam",
        ),
        row(
            "fOpIntersectionChamfer",
            "float fOpIntersectionChamfer(float a, float b, float r)",
            probe!("fOpIntersectionChamfer(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                chamfer_i(a, b, 0.2)
            },
            root2,
            "(a + b) / sqrt 2 near the seam",
        ),
        row(
            "fOpDifferenceChamfer",
            "float fOpDifferenceChamfer(float a, float b, float r)",
            probe!("fOpDifferenceChamfer(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                chamfer_i(a, -b, 0.2)
            },
            root2,
            "(a - b) / sqrt 2 near the seam",
        ),
        row(
            "fOpUnionRound",
            "float fOpUnionRound(float a, float b, float r)",
            probe!("fOpUnionRound(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                0.2f64.max(a.min(b)) - V2::new(0.2 - a, 0.2 - b).max(V2::ZERO).length()
            },
            root2,
            "|max(r - (a, b), 0)| near the seam",
        ),
        row(
            "fOpIntersectionRound",
            "float fOpIntersectionRound(float a, float b, float r)",
            probe!("fOpIntersectionRound(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                round_i(a, b, 0.2)
            },
            root2,
            "|max(r + (a, b), 0)| near the seam",
        ),
        row(
            "fOpDifferenceRound",
            "float fOpDifferenceRound(float a, float b, float r)",
            probe!("fOpDifferenceRound(a, b, 0.2)"),
            |p| {
                let (a, b) = ab(p);
                round_i(a, -b, 0.2)
            },
            root2,
            "as the intersection",
        ),
        row(
            "fOpUnionColumns",
            "float fOpUnionColumns(float a, float b, float r, float n)",
            probe!("fOpUnionColumns(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                columns_u(a, b, 0.3, 3.0)
            },
            f64::INFINITY,
            disc,
        ),
        row(
            "fOpDifferenceColumns",
            "float fOpDifferenceColumns(float a, float b, float r, float n)",
            probe!("fOpDifferenceColumns(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                columns_d(a, b, 0.3, 3.0)
            },
            f64::INFINITY,
            disc,
        ),
        row(
            "fOpIntersectionColumns",
            "float fOpIntersectionColumns(float a, float b, float r, float n)",
            probe!("fOpIntersectionColumns(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                columns_d(a, -b, 0.3, 3.0)
            },
            f64::INFINITY,
            disc,
        ),
        row(
            "fOpUnionStairs",
            "float fOpUnionStairs(float a, float b, float r, float n)",
            probe!("fOpUnionStairs(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                stairs_u(a, b, 0.3, 3.0)
            },
            1.0,
            "",
        ),
        row(
            "fOpIntersectionStairs",
            "float fOpIntersectionStairs(float a, float b, float r, float n)",
            probe!("fOpIntersectionStairs(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                -stairs_u(-a, -b, 0.3, 3.0)
            },
            1.0,
            "",
        ),
        row(
            "fOpDifferenceStairs",
            "float fOpDifferenceStairs(float a, float b, float r, float n)",
            probe!("fOpDifferenceStairs(a, b, 0.3, 3.0)"),
            |p| {
                let (a, b) = ab(p);
                -stairs_u(-a, b, 0.3, 3.0)
            },
            1.0,
            "",
        ),
        row(
            "fOpUnionSoft",
            "float fOpUnionSoft(float a, float b, float r)",
            probe!("fOpUnionSoft(a, b, 0.3)"),
            |p| {
                let (a, b) = ab(p);
                let e = (0.3 - (a - b).abs()).max(0.0);
                a.min(b) - e * e * 0.25 / 0.3
            },
            1.0,
            "",
        ),
        row(
            "fOpPipe",
            "float fOpPipe(float a, float b, float r)",
            probe!("fOpPipe(a, b, 0.1)"),
            |p| {
                let (a, b) = ab(p);
                V2::new(a, b).length() - 0.1
            },
            root2,
            "|(a, b)|",
        ),
        row(
            "fOpEngrave",
            "float fOpEngrave(float a, float b, float r)",
            probe!("fOpEngrave(a, b, 0.1)"),
            |p| {
                let (a, b) = ab(p);
                a.max((a + 0.1 - b.abs()) * SQRT_HALF)
            },
            root2,
            "(a - |b|) / sqrt 2",
        ),
        row(
            "fOpGroove",
            "float fOpGroove(float a, float b, float ra, float rb)",
            probe!("fOpGroove(a, b, 0.1, 0.05)"),
            |p| {
                let (a, b) = ab(p);
                a.max((a + 0.1).min(0.05 - b.abs()))
            },
            1.0,
            "",
        ),
        row(
            "fOpTongue",
            "float fOpTongue(float a, float b, float ra, float rb)",
            probe!("fOpTongue(a, b, 0.1, 0.05)"),
            |p| {
                let (a, b) = ab(p);
                a.min((a - 0.1).max(b.abs() - 0.05))
            },
            1.0,
            "",
        ),
    ]
}

/// The GDF face normals (polyhedra.glsl `gdfVector`), unnormalised.
fn gdf_vectors() -> Vec<V3> {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    vec![
        V3::X,
        V3::Y,
        V3::Z,
        V3::new(1.0, 1.0, 1.0),
        V3::new(-1.0, 1.0, 1.0),
        V3::new(1.0, -1.0, 1.0),
        V3::new(1.0, 1.0, -1.0),
        V3::new(0.0, 1.0, phi + 1.0),
        V3::new(0.0, -1.0, phi + 1.0),
        V3::new(phi + 1.0, 0.0, 1.0),
        V3::new(-phi - 1.0, 0.0, 1.0),
        V3::new(1.0, phi + 1.0, 0.0),
        V3::new(-1.0, phi + 1.0, 0.0),
        V3::new(0.0, phi, 1.0),
        V3::new(0.0, -phi, 1.0),
        V3::new(1.0, 0.0, phi),
        V3::new(-1.0, 0.0, phi),
        V3::new(phi, 1.0, 0.0),
        V3::new(-phi, 1.0, 0.0),
    ]
}

fn gdf_bound(p: V3, begin: usize, end: usize, r: f64) -> f64 {
    gdf_vectors()[begin..=end]
        .iter()
        .map(|n| p.dot(n.normalize()).abs())
        .fold(0.0, f64::max)
        - r
}

fn gdf_truth(p: V3, begin: usize, end: usize, r: f64) -> f64 {
    truth::gdf(p, &gdf_vectors()[begin..=end], r)
}

fn poly(
    name: &'static str,
    signature: &'static str,
    probe: &'static str,
    reference: fn(V3) -> f64,
    truth: fn(V3) -> f64,
) -> Func {
    Func {
        name,
        kind: Kind::Polyhedron,
        file: "lib/polyhedra.glsl",
        signature,
        probe,
        reference,
        class: Class::Bound(truth),
        size: 0.8,
    }
}

/// The polyhedra rows.
pub fn polyhedra() -> Vec<Func> {
    vec![
        poly(
            "fOctahedron",
            "float fOctahedron(vec3 p, float r)",
            "return fOctahedron(p, 0.8);",
            |p| gdf_bound(p, 3, 6, 0.8),
            |p| gdf_truth(p, 3, 6, 0.8),
        ),
        poly(
            "fDodecahedron",
            "float fDodecahedron(vec3 p, float r)",
            "return fDodecahedron(p, 0.8);",
            |p| gdf_bound(p, 13, 18, 0.8),
            |p| gdf_truth(p, 13, 18, 0.8),
        ),
        poly(
            "fIcosahedron",
            "float fIcosahedron(vec3 p, float r)",
            "return fIcosahedron(p, 0.8);",
            |p| gdf_bound(p, 3, 12, 0.8),
            |p| gdf_truth(p, 3, 12, 0.8),
        ),
        poly(
            "fTruncatedOctahedron",
            "float fTruncatedOctahedron(vec3 p, float r)",
            "return fTruncatedOctahedron(p, 0.8);",
            |p| gdf_bound(p, 0, 6, 0.8),
            |p| gdf_truth(p, 0, 6, 0.8),
        ),
        poly(
            "fTruncatedIcosahedron",
            "float fTruncatedIcosahedron(vec3 p, float r)",
            "return fTruncatedIcosahedron(p, 0.8);",
            |p| gdf_bound(p, 3, 18, 0.8),
            |p| gdf_truth(p, 3, 18, 0.8),
        ),
    ]
}
