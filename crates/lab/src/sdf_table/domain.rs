//! Rows of hg_sdf's domain operators (domain.glsl), each folding space for a shape that fits
//! its cell, ported to f64 as hg_sdf writes them.

use super::glsl::*;
use super::{Class, Func, Kind};

fn row(
    name: &'static str,
    signature: &'static str,
    probe: &'static str,
    reference: fn(V3) -> f64,
) -> Func {
    Func {
        name,
        kind: Kind::Domain,
        file: "lib/domain.glsl",
        signature,
        probe,
        reference,
        class: Class::Field {
            lipschitz: 1.0,
            note: "on a shape that fits its cell",
        },
        size: 1.0,
    }
}

/// hg_sdf's pR.
pub fn p_r(p: V2, a: f64) -> V2 {
    a.cos() * p + a.sin() * V2::new(p.y, -p.x)
}

/// hg_sdf's pR45.
pub fn p_r45(p: V2) -> V2 {
    (p + V2::new(p.y, -p.x)) * 0.5f64.sqrt()
}

/// hg_sdf's pMod1: (the folded coordinate, the cell).
pub fn p_mod1(p: f64, size: f64) -> (f64, f64) {
    let half = size * 0.5;
    ((modf(p + half, size)) - half, ((p + half) / size).floor())
}

fn p_mod_polar(p: V2, n: f64) -> V2 {
    let angle = 2.0 * std::f64::consts::PI / n;
    let a = p.y.atan2(p.x) + angle / 2.0;
    let r = p.length();
    let a = modf(a, angle) - angle / 2.0;
    V2::new(a.cos(), a.sin()) * r
}

fn p_mirror(p: f64, dist: f64) -> f64 {
    p.abs() - dist
}

fn box3(p: V3, b: f64) -> f64 {
    sd_box(p, V3::splat(b))
}

/// The rows.
pub fn rows() -> Vec<Func> {
    vec![
        row("pR", "void pR(inout vec2 p, float a)", "vec3 q = p; pR(q.xy, 0.7); return sdBox(q, vec3(0.8, 0.3, 0.4));", |p| {
            let r = p_r(xy(p), 0.7);
            sd_box(V3::new(r.x, r.y, p.z), V3::new(0.8, 0.3, 0.4))
        }),
        row("pR45", "void pR45(inout vec2 p)", "vec3 q = p; pR45(q.yz); return sdBox(q, vec3(0.8, 0.3, 0.4));", |p| {
            let r = p_r45(V2::new(p.y, p.z));
            sd_box(V3::new(p.x, r.x, r.y), V3::new(0.8, 0.3, 0.4))
        }),
        row("pMod1", "float pMod1(inout float p, float size)", "vec3 q = p; pMod1(q.x, 1.2); return sdSphere(q, 0.4);", |p| sd_sphere(V3::new(p_mod1(p.x, 1.2).0, p.y, p.z), 0.4)),
        row("pModMirror1", "float pModMirror1(inout float p, float size)", "vec3 q = p; pModMirror1(q.x, 1.2); return sdBox(q - vec3(0.2, 0.0, 0.0), vec3(0.3));", |p| {
            let (x, c) = p_mod1(p.x, 1.2);
            let x = x * (modf(c, 2.0) * 2.0 - 1.0);
            box3(V3::new(x - 0.2, p.y, p.z), 0.3)
        }),
        row("pModSingle1", "float pModSingle1(inout float p, float size)", "vec3 q = p; pModSingle1(q.x, 1.2); return sdSphere(q, 0.4);", |p| {
            let x = if p.x >= 0.0 { p_mod1(p.x, 1.2).0 } else { p.x };
            sd_sphere(V3::new(x, p.y, p.z), 0.4)
        }),
        row("pModInterval1", "float pModInterval1(inout float p, float size, float start, float stop)", "vec3 q = p; pModInterval1(q.x, 1.0, -1.0, 1.0); return sdSphere(q, 0.3);", |p| {
            let (mut x, c) = p_mod1(p.x, 1.0);
            if c > 1.0 {
                x += c - 1.0;
            }
            if c < -1.0 {
                x += c + 1.0;
            }
            sd_sphere(V3::new(x, p.y, p.z), 0.3)
        }),
        row("pModPolar", "float pModPolar(inout vec2 p, float repetitions)", "vec3 q = p; pModPolar(q.xz, 6.0); return sdSphere(q - vec3(1.0, 0.0, 0.0), 0.3);", |p| {
            let r = p_mod_polar(xz(p), 6.0);
            sd_sphere(V3::new(r.x - 1.0, p.y, r.y), 0.3)
        }),
        row("pMod2", "vec2 pMod2(inout vec2 p, vec2 size)", "vec3 q = p; pMod2(q.xz, vec2(1.2, 1.0)); return sdSphere(q, 0.35);", |p| sd_sphere(V3::new(p_mod1(p.x, 1.2).0, p.y, p_mod1(p.z, 1.0).0), 0.35)),
        row("pModMirror2", "vec2 pModMirror2(inout vec2 p, vec2 size)", "vec3 q = p; pModMirror2(q.xz, vec2(1.2)); return sdBox(q - vec3(0.15, 0.0, 0.1), vec3(0.25));", |p| {
            let ((x, cx), (z, cz)) = (p_mod1(p.x, 1.2), p_mod1(p.z, 1.2));
            let x = x * (modf(cx, 2.0) * 2.0 - 1.0);
            let z = z * (modf(cz, 2.0) * 2.0 - 1.0);
            sd_box(V3::new(x - 0.15, p.y, z - 0.1), V3::splat(0.25))
        }),
        row("pModGrid2", "vec2 pModGrid2(inout vec2 p, vec2 size)", "vec3 q = p; pModGrid2(q.xz, vec2(1.0)); return sdBox(q, vec3(0.1, 0.3, 0.1));", |p| {
            let ((x, cx), (z, cz)) = (p_mod1(p.x, 1.0), p_mod1(p.z, 1.0));
            let mut x = x * (modf(cx, 2.0) * 2.0 - 1.0) - 0.5;
            let mut z = z * (modf(cz, 2.0) * 2.0 - 1.0) - 0.5;
            if x > z {
                std::mem::swap(&mut x, &mut z);
            }
            sd_box(V3::new(x, p.y, z), V3::new(0.1, 0.3, 0.1))
        }),
        row("pMod3", "vec3 pMod3(inout vec3 p, vec3 size)", "vec3 q = p; pMod3(q, vec3(1.3)); return sdSphere(q, 0.4);", |p| sd_sphere(V3::new(p_mod1(p.x, 1.3).0, p_mod1(p.y, 1.3).0, p_mod1(p.z, 1.3).0), 0.4)),
        row("pMirror", "float pMirror(inout float p, float dist)", "vec3 q = p; pMirror(q.x, 0.5); return sdBox(q, vec3(0.3, 0.4, 0.4));", |p| sd_box(V3::new(p_mirror(p.x, 0.5), p.y, p.z), V3::new(0.3, 0.4, 0.4))),
        row("pMirrorOctant", "vec2 pMirrorOctant(inout vec2 p, vec2 dist)", "vec3 q = p; pMirrorOctant(q.xz, vec2(0.5, 0.5)); return sdBox(q, vec3(0.2));", |p| {
            let (mut x, mut z) = (p_mirror(p.x, 0.5), p_mirror(p.z, 0.5));
            if z > x {
                std::mem::swap(&mut x, &mut z);
            }
            box3(V3::new(x, p.y, z), 0.2)
        }),
        row("pReflect", "float pReflect(inout vec3 p, vec3 planeNormal, float offset)", "vec3 q = p; pReflect(q, normalize(vec3(1.0, 1.0, 0.0)), 0.2); return sdSphere(q - vec3(0.5, 0.5, 0.0), 0.3);", |p| {
            let n = V3::new(1.0, 1.0, 0.0).normalize();
            let t = p.dot(n) + 0.2;
            let q = if t < 0.0 { p - 2.0 * t * n } else { p };
            sd_sphere(q - V3::new(0.5, 0.5, 0.0), 0.3)
        }),
    ]
}
