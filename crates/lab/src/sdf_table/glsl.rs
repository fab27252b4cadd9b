//! GLSL's built-ins in f64, so the table's references read like the shaders they check.

pub use glam::{DVec2 as V2, DVec3 as V3};

/// GLSL `clamp`.
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// GLSL `sign`: 0 at 0.
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// GLSL `mod` (x - y floor(x / y)).
pub fn modf(x: f64, y: f64) -> f64 {
    x - y * (x / y).floor()
}

/// |v|².
pub fn dot2(v: V2) -> f64 {
    v.dot(v)
}

/// |v|² in 3D.
pub fn dot3(v: V3) -> f64 {
    v.dot(v)
}

/// iq's `ndot`.
pub fn ndot(a: V2, b: V2) -> f64 {
    a.x * b.x - a.y * b.y
}

/// (x, z) of a point.
pub fn xz(p: V3) -> V2 {
    V2::new(p.x, p.z)
}

/// (x, y) of a point.
pub fn xy(p: V3) -> V2 {
    V2::new(p.x, p.y)
}

/// `min(max(d.x, d.y), 0.0) + length(max(d, 0.0))`: the 2D box term iq's shapes end with.
pub fn box_term(d: V2) -> f64 {
    d.x.max(d.y).min(0.0) + d.max(V2::ZERO).length()
}

/// The 3D box distance (the selftest's exact one).
pub use crate::exact::boxd as sd_box;

/// The 2D box distance.
pub fn sd_box2(p: V2, b: V2) -> f64 {
    box_term(p.abs() - b)
}

/// The sphere distance.
pub fn sd_sphere(p: V3, r: f64) -> f64 {
    p.length() - r
}

/// hg_sdf's `sgn`: -1 below 0, else 1.
pub fn sgn(x: f64) -> f64 {
    if x < 0.0 {
        -1.0
    } else {
        1.0
    }
}
