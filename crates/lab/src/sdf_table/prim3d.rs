//! Rows of the 3D primitives (sdf.glsl): iq's formulas in f64, or a geometric definition
//! (octahedron, triangles, quads, convex prisms) where one is at hand.

use super::glsl::*;
use super::truth;
use super::{Class, Func, Kind};

fn row(
    name: &'static str,
    signature: &'static str,
    probe: &'static str,
    reference: fn(V3) -> f64,
    class: Class,
    size: f64,
) -> Func {
    Func {
        name,
        kind: Kind::Primitive,
        file: "lib/sdf.glsl",
        signature,
        probe,
        reference,
        class,
        size,
    }
}

/// The pyramid over [-0.5, 0.5]^2 at y = 0 with apex (0, h, 0) by its definition: the
/// nearest of its six triangles (four sides, the base as two), negative inside.
fn pyramid(p: V3, h: f64) -> f64 {
    let t = crate::exact::triangle;
    let apex = V3::new(0.0, h, 0.0);
    let c = [
        V3::new(-0.5, 0.0, -0.5),
        V3::new(0.5, 0.0, -0.5),
        V3::new(0.5, 0.0, 0.5),
        V3::new(-0.5, 0.0, 0.5),
    ];
    let sides = (0..4).map(|i| t(p, c[i], c[(i + 1) % 4], apex));
    let d = sides
        .chain([t(p, c[0], c[1], c[2]), t(p, c[0], c[2], c[3])])
        .fold(f64::INFINITY, f64::min);
    let half = 0.5 * (1.0 - p.y / h);
    let inside = p.y > 0.0 && p.y < h && p.x.abs() < half && p.z.abs() < half;
    if inside {
        -d
    } else {
        d
    }
}

fn cone_q(p: V3, q: V2) -> f64 {
    let w = V2::new(xz(p).length(), p.y);
    let a = w - q * clamp(w.dot(q) / q.dot(q), 0.0, 1.0);
    let b = w - q * V2::new(clamp(w.x / q.x, 0.0, 1.0), 1.0);
    let k = sign(q.y);
    let d = a.dot(a).min(b.dot(b));
    let s = (k * (w.x * q.y - w.y * q.x)).max(k * (w.y - q.y));
    d.sqrt() * sign(s)
}

fn capped_cylinder_ab(p: V3, a: V3, b: V3, r: f64) -> f64 {
    let (ba, pa) = (b - a, p - a);
    let baba = ba.dot(ba);
    let paba = pa.dot(ba);
    let x = (pa * baba - ba * paba).length() - r * baba;
    let y = (paba - baba * 0.5).abs() - baba * 0.5;
    let (x2, y2) = (x * x, y * y * baba);
    let d = if x.max(y) < 0.0 {
        -x2.min(y2)
    } else {
        (if x > 0.0 { x2 } else { 0.0 }) + (if y > 0.0 { y2 } else { 0.0 })
    };
    sign(d) * d.abs().sqrt() / baba
}

fn capped_cone(p: V3, h: f64, r1: f64, r2: f64) -> f64 {
    let q = V2::new(xz(p).length(), p.y);
    let k1 = V2::new(r2, h);
    let k2 = V2::new(r2 - r1, 2.0 * h);
    let ca = V2::new(
        q.x - q.x.min(if q.y < 0.0 { r1 } else { r2 }),
        q.y.abs() - h,
    );
    let cb = q - k1 + k2 * clamp((k1 - q).dot(k2) / dot2(k2), 0.0, 1.0);
    let s = if cb.x < 0.0 && ca.y < 0.0 { -1.0 } else { 1.0 };
    s * dot2(ca).min(dot2(cb)).sqrt()
}

fn capped_cone_ab(p: V3, a: V3, b: V3, ra: f64, rb: f64) -> f64 {
    let rba = rb - ra;
    let baba = (b - a).dot(b - a);
    let papa = (p - a).dot(p - a);
    let paba = (p - a).dot(b - a) / baba;
    let x = (papa - paba * paba * baba).max(0.0).sqrt();
    let cax = (x - if paba < 0.5 { ra } else { rb }).max(0.0);
    let cay = (paba - 0.5).abs() - 0.5;
    let k = rba * rba + baba;
    let f = clamp((rba * (x - ra) + paba * baba) / k, 0.0, 1.0);
    let cbx = x - ra - f * rba;
    let cby = paba - f;
    let s = if cbx < 0.0 && cay < 0.0 { -1.0 } else { 1.0 };
    s * (cax * cax + cay * cay * baba)
        .min(cbx * cbx + cby * cby * baba)
        .sqrt()
}

fn round_cone(p: V3, r1: f64, r2: f64, h: f64) -> f64 {
    let b = (r1 - r2) / h;
    let a = (1.0 - b * b).sqrt();
    let q = V2::new(xz(p).length(), p.y);
    let k = q.dot(V2::new(-b, a));
    if k < 0.0 {
        return q.length() - r1;
    }
    if k > a * h {
        return (q - V2::new(0.0, h)).length() - r2;
    }
    q.dot(V2::new(a, b)) - r1
}

fn round_cone_ab(p: V3, a: V3, b: V3, r1: f64, r2: f64) -> f64 {
    let ba = b - a;
    let l2 = ba.dot(ba);
    let rr = r1 - r2;
    let a2 = l2 - rr * rr;
    let il2 = 1.0 / l2;
    let pa = p - a;
    let y = pa.dot(ba);
    let z = y - l2;
    let x2 = dot3(pa * l2 - ba * y);
    let y2 = y * y * l2;
    let z2 = z * z * l2;
    let k = sign(rr) * rr * rr * x2;
    if sign(z) * a2 * z2 > k {
        return (x2 + z2).sqrt() * il2 - r2;
    }
    if sign(y) * a2 * y2 < k {
        return (x2 + y2).sqrt() * il2 - r1;
    }
    ((x2 * a2 * il2).sqrt() + y * rr) * il2 - r1
}

fn vesica(p: V3, a: V3, b: V3, w: f64) -> f64 {
    let c = (a + b) * 0.5;
    let l = (b - a).length();
    let v = (b - a) / l;
    let y = (p - c).dot(v);
    let q = V2::new((p - c - v * y).length(), y.abs());
    let r = 0.5 * l;
    let d = 0.5 * (r * r - w * w) / w;
    let h = if r * q.x < d * (q.y - r) {
        V3::new(0.0, r, 0.0)
    } else {
        V3::new(-d, 0.0, d + w)
    };
    (q - V2::new(h.x, h.y)).length() - h.z
}

fn rhombus(p: V3, la: f64, lb: f64, h: f64, ra: f64) -> f64 {
    let p = p.abs();
    let b = V2::new(la, lb);
    let f = clamp(ndot(b, b - 2.0 * xz(p)) / b.dot(b), -1.0, 1.0);
    let q = V2::new(
        (xz(p) - 0.5 * b * V2::new(1.0 - f, 1.0 + f)).length()
            * sign(p.x * b.y + p.z * b.x - b.x * b.y)
            - ra,
        p.y - h,
    );
    box_term(q)
}

fn box_frame(p: V3, b: V3, e: f64) -> f64 {
    let p = p.abs() - b;
    let q = (p + V3::splat(e)).abs() - V3::splat(e);
    let t = |v: V3, m: f64| v.max(V3::ZERO).length() + m.min(0.0);
    t(V3::new(p.x, q.y, q.z), p.x.max(q.y.max(q.z)))
        .min(t(V3::new(q.x, p.y, q.z), q.x.max(p.y.max(q.z))))
        .min(t(V3::new(q.x, q.y, p.z), q.x.max(q.y.max(p.z))))
}

const QUAD: [V3; 4] = [
    V3::new(-0.6, -0.3, -0.15),
    V3::new(0.5, -0.4, 0.06),
    V3::new(0.6, 0.5, 0.17),
    V3::new(-0.5, 0.6, -0.04),
];

/// The rows.
pub fn rows() -> Vec<Func> {
    use Class::{Bound, Exact};
    vec![
        row("sdSphere", "float sdSphere(vec3 p, float s)", "return sdSphere(p, 0.8);", |p| p.length() - 0.8, Exact, 0.8),
        row("sdBox", "float sdBox(vec3 p, vec3 b)", "return sdBox(p, vec3(1.0, 0.5, 0.25));", |p| sd_box(p, V3::new(1.0, 0.5, 0.25)), Exact, 1.0),
        row("sdRoundBox", "float sdRoundBox(vec3 p, vec3 b, float r)", "return sdRoundBox(p, vec3(1.0, 0.5, 0.5), 0.2);", |p| sd_box(p, V3::new(0.8, 0.3, 0.3)) - 0.2, Exact, 1.0),
        row("sdBoxFrame", "float sdBoxFrame(vec3 p, vec3 b, float e)", "return sdBoxFrame(p, vec3(1.0, 0.6, 0.5), 0.1);", |p| box_frame(p, V3::new(1.0, 0.6, 0.5), 0.1), Exact, 1.0),
        row("sdTorus", "float sdTorus(vec3 p, vec2 t)", "return sdTorus(p, vec2(1.0, 0.25));", |p| V2::new(xz(p).length() - 1.0, p.y).length() - 0.25, Exact, 1.0),
        row("sdCappedTorus", "float sdCappedTorus(vec3 p, vec2 sc, float ra, float rb)", "return sdCappedTorus(p, vec2(sin(2.0), cos(2.0)), 0.8, 0.2);", |p| {
            let (sc, ra, rb) = (V2::new(2.0f64.sin(), 2.0f64.cos()), 0.8, 0.2);
            let p = V3::new(p.x.abs(), p.y, p.z);
            let k = if sc.y * p.x > sc.x * p.y { xy(p).dot(sc) } else { xy(p).length() };
            (p.dot(p) + ra * ra - 2.0 * ra * k).sqrt() - rb
        }, Exact, 1.0),
        row("sdLink", "float sdLink(vec3 p, float le, float r1, float r2)", "return sdLink(p, 0.4, 0.5, 0.15);", |p| {
            let q = V3::new(p.x, (p.y.abs() - 0.4).max(0.0), p.z);
            V2::new(xy(q).length() - 0.5, q.z).length() - 0.15
        }, Exact, 1.0),
        row("sdCylinder", "float sdCylinder(vec3 p, vec3 c)", "return sdCylinder(p, vec3(0.2, 0.1, 0.5));", |p| (xz(p) - V2::new(0.2, 0.1)).length() - 0.5, Exact, 1.0),
        row("sdCone", "float sdCone(vec3 p, vec2 c, float h)", "return sdCone(p, vec2(sin(0.4), cos(0.4)), 1.2);", |p| {
            let c = V2::new(0.4f64.sin(), 0.4f64.cos());
            cone_q(p, 1.2 * V2::new(c.x / c.y, -1.0))
        }, Exact, 1.0),
        row("sdCone", "float sdCone(vec3 p, vec2 c)", "return sdCone(p, vec2(sin(0.4), cos(0.4)));", |p| {
            let c = V2::new(0.4f64.sin(), 0.4f64.cos());
            let q = V2::new(xz(p).length(), -p.y);
            let d = (q - c * q.dot(c).max(0.0)).length();
            d * if q.x * c.y - q.y * c.x < 0.0 { -1.0 } else { 1.0 }
        }, Exact, 1.0),
        row("sdPlane", "float sdPlane(vec3 p, vec3 n, float h)", "return sdPlane(p, normalize(vec3(1.0, 2.0, 2.0)), 0.5);", |p| p.dot(V3::new(1.0, 2.0, 2.0) / 3.0) + 0.5, Exact, 1.0),
        row("sdHexPrism", "float sdHexPrism(vec3 p, vec2 h)", "return sdHexPrism(p, vec2(0.6, 0.4));", |p| truth::hex_prism(p, 0.6, 0.4), Exact, 0.8),
        row("sdTriPrism", "float sdTriPrism(vec3 p, vec2 h)", "return sdTriPrism(p, vec2(0.8, 0.5));", |p| {
            let q = p.abs();
            (q.z - 0.5).max((q.x * 0.866025 + p.y * 0.5).max(-p.y) - 0.4)
        }, Bound(|p| truth::tri_prism(p, 0.8, 0.5)), 0.8),
        row("sdCapsule", "float sdCapsule(vec3 p, vec3 a, vec3 b, float r)", "return sdCapsule(p, vec3(-0.5, 0.0, 0.0), vec3(0.5, 0.2, 0.0), 0.3);", |p| crate::exact::segment(p, V3::new(-0.5, 0.0, 0.0), V3::new(0.5, 0.2, 0.0)) - 0.3, Exact, 0.8),
        row("sdVerticalCapsule", "float sdVerticalCapsule(vec3 p, float h, float r)", "return sdVerticalCapsule(p, 1.0, 0.3);", |p| V3::new(p.x, p.y - clamp(p.y, 0.0, 1.0), p.z).length() - 0.3, Exact, 1.0),
        row("sdCappedCylinder", "float sdCappedCylinder(vec3 p, float h, float r)", "return sdCappedCylinder(p, 1.0, 0.5);", |p| box_term(V2::new(xz(p).length(), p.y).abs() - V2::new(0.5, 1.0)), Exact, 1.0),
        row("sdCappedCylinder", "float sdCappedCylinder(vec3 p, vec3 a, vec3 b, float r)", "return sdCappedCylinder(p, vec3(-0.3, -0.5, 0.1), vec3(0.4, 0.6, -0.2), 0.35);", |p| capped_cylinder_ab(p, V3::new(-0.3, -0.5, 0.1), V3::new(0.4, 0.6, -0.2), 0.35), Exact, 1.0),
        row("sdRoundedCylinder", "float sdRoundedCylinder(vec3 p, float ra, float rb, float h)", "return sdRoundedCylinder(p, 0.5, 0.1, 0.6);", |p| box_term(V2::new(xz(p).length() - 1.0 + 0.1, p.y.abs() - 0.6)) - 0.1, Exact, 1.0),
        row("sdCappedCone", "float sdCappedCone(vec3 p, float h, float r1, float r2)", "return sdCappedCone(p, 0.7, 0.6, 0.25);", |p| capped_cone(p, 0.7, 0.6, 0.25), Exact, 0.8),
        row("sdCappedCone", "float sdCappedCone(vec3 p, vec3 a, vec3 b, float ra, float rb)", "return sdCappedCone(p, vec3(0.0, -0.6, 0.1), vec3(0.3, 0.5, -0.2), 0.5, 0.2);", |p| capped_cone_ab(p, V3::new(0.0, -0.6, 0.1), V3::new(0.3, 0.5, -0.2), 0.5, 0.2), Exact, 0.8),
        row("sdSolidAngle", "float sdSolidAngle(vec3 p, vec2 c, float ra)", "return sdSolidAngle(p, vec2(sin(0.6), cos(0.6)), 1.0);", |p| {
            let c = V2::new(0.6f64.sin(), 0.6f64.cos());
            let q = V2::new(xz(p).length(), p.y);
            let l = q.length() - 1.0;
            let m = (q - c * clamp(q.dot(c), 0.0, 1.0)).length();
            l.max(m * sign(c.y * q.x - c.x * q.y))
        }, Exact, 1.0),
        row("sdCutSphere", "float sdCutSphere(vec3 p, float r, float h)", "return sdCutSphere(p, 0.8, 0.3);", |p| {
            let (r, h) = (0.8f64, 0.3f64);
            let w = (r * r - h * h).sqrt();
            let q = V2::new(xz(p).length(), p.y);
            let s = ((h - r) * q.x * q.x + w * w * (h + r - 2.0 * q.y)).max(h * q.x - w * q.y);
            if s < 0.0 { q.length() - r } else if q.x < w { h - q.y } else { (q - V2::new(w, h)).length() }
        }, Exact, 0.8),
        row("sdCutHollowSphere", "float sdCutHollowSphere(vec3 p, float r, float h, float t)", "return sdCutHollowSphere(p, 0.8, 0.3, 0.08);", |p| {
            let (r, h, t) = (0.8f64, 0.3f64, 0.08);
            let w = (r * r - h * h).sqrt();
            let q = V2::new(xz(p).length(), p.y);
            (if h * q.x < w * q.y { (q - V2::new(w, h)).length() } else { (q.length() - r).abs() }) - t
        }, Exact, 0.8),
        row("sdDeathStar", "float sdDeathStar(vec3 p2, float ra, float rb, float d)", "return sdDeathStar(p, 0.9, 0.6, 0.8);", |p2| {
            let (ra, rb, d) = (0.9f64, 0.6f64, 0.8f64);
            let a = (ra * ra - rb * rb + d * d) / (2.0 * d);
            let b = (ra * ra - a * a).max(0.0).sqrt();
            let p = V2::new(p2.x, V2::new(p2.y, p2.z).length());
            if p.x * b - p.y * a > d * (b - p.y).max(0.0) {
                (p - V2::new(a, b)).length()
            } else {
                (p.length() - ra).max(-((p - V2::new(d, 0.0)).length() - rb))
            }
        }, Exact, 0.9),
        row("sdRoundCone", "float sdRoundCone(vec3 p, float r1, float r2, float h)", "return sdRoundCone(p, 0.5, 0.2, 0.9);", |p| round_cone(p, 0.5, 0.2, 0.9), Exact, 0.9),
        row("sdRoundCone", "float sdRoundCone(vec3 p, vec3 a, vec3 b, float r1, float r2)", "return sdRoundCone(p, vec3(-0.3, -0.4, 0.0), vec3(0.4, 0.5, 0.1), 0.45, 0.15);", |p| round_cone_ab(p, V3::new(-0.3, -0.4, 0.0), V3::new(0.4, 0.5, 0.1), 0.45, 0.15), Exact, 0.9),
        row("sdEllipsoid", "float sdEllipsoid(vec3 p, vec3 r)", "return sdEllipsoid(p, vec3(1.0, 0.5, 0.25));", |p| {
            let r = V3::new(1.0, 0.5, 0.25);
            let (k0, k1) = ((p / r).length(), (p / (r * r)).length());
            if k1 > 0.0 { k0 * (k0 - 1.0) / k1 } else { -0.25 }
        }, Bound(|p| crate::exact::ellipsoid(p, V3::new(1.0, 0.5, 0.25))), 1.0),
        row("sdVesicaSegment", "float sdVesicaSegment(vec3 p, vec3 a, vec3 b, float w)", "return sdVesicaSegment(p, vec3(-0.6, -0.3, 0.0), vec3(0.6, 0.4, 0.1), 0.3);", |p| vesica(p, V3::new(-0.6, -0.3, 0.0), V3::new(0.6, 0.4, 0.1), 0.3), Exact, 0.8),
        row("sdRhombus", "float sdRhombus(vec3 p, float la, float lb, float h, float ra)", "return sdRhombus(p, 0.8, 0.5, 0.15, 0.05);", |p| rhombus(p, 0.8, 0.5, 0.15, 0.05), Exact, 0.8),
        row("sdOctahedron", "float sdOctahedron(vec3 p, float s)", "return sdOctahedron(p, 1.0);", |p| crate::exact::octahedron(p, 1.0), Exact, 1.0),
        row("sdPyramid", "float sdPyramid(vec3 p, float h)", "return sdPyramid(p, 0.9);", |p| pyramid(p, 0.9), Exact, 0.9),
        row("sdOctahedronBound", "float sdOctahedronBound(vec3 p, float s)", "return sdOctahedronBound(p, 1.0);", |p| (p.x.abs() + p.y.abs() + p.z.abs() - 1.0) * 0.57735027, Bound(|p| crate::exact::octahedron(p, 1.0)), 1.0),
        row("udTriangle", "float udTriangle(vec3 p, vec3 a, vec3 b, vec3 c)", "return udTriangle(p, vec3(-0.6, -0.3, 0.1), vec3(0.7, -0.2, -0.2), vec3(0.0, 0.6, 0.3));", |p| crate::exact::triangle(p, V3::new(-0.6, -0.3, 0.1), V3::new(0.7, -0.2, -0.2), V3::new(0.0, 0.6, 0.3)), Exact, 0.8),
        row("udQuad", "float udQuad(vec3 p, vec3 a, vec3 b, vec3 c, vec3 d)", "return udQuad(p, vec3(-0.6, -0.3, -0.15), vec3(0.5, -0.4, 0.06), vec3(0.6, 0.5, 0.17), vec3(-0.5, 0.6, -0.04));", |p| {
            let t = crate::exact::triangle;
            t(p, QUAD[0], QUAD[1], QUAD[2]).min(t(p, QUAD[0], QUAD[2], QUAD[3]))
        }, Exact, 0.8),
        row("sdCross", "float sdCross(vec3 p, float w)", "return sdCross(p, 0.3);", |p| {
            let inf = 1e30;
            sd_box(p, V3::new(inf, 0.3, 0.3)).min(sd_box(V3::new(p.y, p.z, p.x), V3::new(0.3, inf, 0.3))).min(sd_box(V3::new(p.z, p.x, p.y), V3::new(0.3, 0.3, inf)))
        }, Class::Field { lipschitz: 1.0, note: "union of three infinite boxes: exact outside, a bound inside" }, 1.0),
    ]
}
