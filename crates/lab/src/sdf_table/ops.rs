//! Rows of the 2D shapes (sdf2d.glsl), iq's operators (ops.glsl) and the transforms
//! (transforms.glsl), each probed on a small fixed scene and its f64 twin.

use super::glsl::*;
use super::{Class, Func, Kind};

fn row(
    name: &'static str,
    kind: Kind,
    file: &'static str,
    signature: &'static str,
    probe: &'static str,
    reference: fn(V3) -> f64,
    class: Class,
) -> Func {
    Func {
        name,
        kind,
        file,
        signature,
        probe,
        reference,
        class,
        size: 1.0,
    }
}

const fn lip(lipschitz: f64, note: &'static str) -> Class {
    Class::Field { lipschitz, note }
}

fn equilateral(p: V2, r: f64) -> f64 {
    let k = 1.7320508f64;
    let mut p = V2::new(p.x.abs() - r, p.y + r / k);
    if p.x + k * p.y > 0.0 {
        p = V2::new(p.x - k * p.y, -k * p.x - p.y) / 2.0;
    }
    p.x -= clamp(p.x, -2.0 * r, 0.0);
    -p.length() * sign(p.y)
}

fn hexagon(p: V2, r: f64) -> f64 {
    let k = V3::new(-0.866025404, 0.5, 0.577350269);
    let kxy = V2::new(k.x, k.y);
    let mut p = p.abs();
    p -= 2.0 * kxy.dot(p).min(0.0) * kxy;
    p -= V2::new(clamp(p.x, -k.z * r, k.z * r), r);
    p.length() * sign(p.y)
}

/// The two shapes every boolean row combines.
fn pair(p: V3) -> (f64, f64) {
    (
        sd_sphere(p - V3::new(0.4, 0.0, 0.0), 0.5),
        sd_box(p + V3::new(0.3, 0.1, 0.0), V3::splat(0.4)),
    )
}

fn smin(a: f64, b: f64, k: f64) -> f64 {
    let h = (k - (a - b).abs()).max(0.0);
    a.min(b) - h * h * 0.25 / k
}

fn torus(p: V3, t: V2) -> f64 {
    V2::new(xz(p).length() - t.x, p.y).length() - t.y
}

fn shear(a: f64) -> f64 {
    0.5 * (a.abs() + (a * a + 4.0).sqrt())
}

fn twist(p: V3, k: f64) -> V3 {
    let (c, s) = ((k * p.y).cos(), (k * p.y).sin());
    V3::new(c * p.x - s * p.z, p.y, s * p.x + c * p.z)
}

fn bend(p: V3, k: f64) -> V3 {
    let (c, s) = ((k * p.x).cos(), (k * p.x).sin());
    // mat2(c, -s, s, c) * v: columns (c, -s) and (s, c).
    V3::new(c * p.x + s * p.y, -s * p.x + c * p.y, p.z)
}

/// The rows.
pub fn rows() -> Vec<Func> {
    use Class::Exact;
    use Kind::{Operator, Shape2d, Transform};
    let s2 = "lib/sdf2d.glsl";
    let op = "lib/ops.glsl";
    let tf = "lib/transforms.glsl";
    vec![
        row("sdCircle", Shape2d, s2, "float sdCircle(vec2 p, float r)", "return sdCircle(p.xy, 0.8);", |p| xy(p).length() - 0.8, Exact),
        row("sdBox", Shape2d, s2, "float sdBox(vec2 p, vec2 b)", "return sdBox(p.xy, vec2(1.0, 0.5));", |p| sd_box2(xy(p), V2::new(1.0, 0.5)), Exact),
        row("sdRoundedBox", Shape2d, s2, "float sdRoundedBox(vec2 p, vec2 b, vec4 r)", "return sdRoundedBox(p.xy, vec2(1.0, 0.6), vec4(0.1, 0.2, 0.3, 0.05));", |p| {
            let q = xy(p);
            let r = if q.x > 0.0 { (0.1, 0.2) } else { (0.3, 0.05) };
            let r = if q.y > 0.0 { r.0 } else { r.1 };
            box_term(q.abs() - V2::new(1.0, 0.6) + V2::splat(r)) - r
        }, Exact),
        row("sdSegment", Shape2d, s2, "float sdSegment(vec2 p, vec2 a, vec2 b)", "return sdSegment(p.xy, vec2(-0.5, -0.3), vec2(0.6, 0.4));", |p| {
            let (a, b) = (V2::new(-0.5, -0.3), V2::new(0.6, 0.4));
            let (pa, ba) = (xy(p) - a, b - a);
            (pa - ba * clamp(pa.dot(ba) / ba.dot(ba), 0.0, 1.0)).length()
        }, Exact),
        row("sdEquilateralTriangle", Shape2d, s2, "float sdEquilateralTriangle(vec2 p, float r)", "return sdEquilateralTriangle(p.xy, 0.8);", |p| equilateral(xy(p), 0.8), Exact),
        row("sdHexagon", Shape2d, s2, "float sdHexagon(vec2 p, float r)", "return sdHexagon(p.xy, 0.7);", |p| hexagon(xy(p), 0.7), Exact),
        row("sdRhombus", Shape2d, s2, "float sdRhombus(vec2 p, vec2 b)", "return sdRhombus(p.xy, vec2(0.8, 0.5));", |p| {
            let b = V2::new(0.8, 0.5);
            let q = xy(p).abs();
            let h = clamp(ndot(b - 2.0 * q, b) / b.dot(b), -1.0, 1.0);
            (q - 0.5 * b * V2::new(1.0 - h, 1.0 + h)).length() * sign(q.x * b.y + q.y * b.x - b.x * b.y)
        }, Exact),
        row("opUnion", Operator, op, "float opUnion(float d1, float d2)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opUnion(a, b);", |p| { let (a, b) = pair(p); a.min(b) }, lip(1.0, "")),
        row("opSubtraction", Operator, op, "float opSubtraction(float d1, float d2)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opSubtraction(a, b);", |p| { let (a, b) = pair(p); (-a).max(b) }, lip(1.0, "d2 minus d1")),
        row("opIntersection", Operator, op, "float opIntersection(float d1, float d2)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opIntersection(a, b);", |p| { let (a, b) = pair(p); a.max(b) }, lip(1.0, "")),
        row("opXor", Operator, op, "float opXor(float d1, float d2)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opXor(a, b);", |p| { let (a, b) = pair(p); a.min(b).max(-a.max(b)) }, lip(1.0, "")),
        row("opSmoothUnion", Operator, op, "float opSmoothUnion(float d1, float d2, float k)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opSmoothUnion(a, b, 0.3);", |p| { let (a, b) = pair(p); smin(a, b, 0.3) }, lip(1.0, "quadratic smin")),
        row("opSmoothSubtraction", Operator, op, "float opSmoothSubtraction(float d1, float d2, float k)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opSmoothSubtraction(a, b, 0.3);", |p| { let (a, b) = pair(p); -smin(a, -b, 0.3) }, lip(1.0, "d2 minus d1")),
        row("opSmoothIntersection", Operator, op, "float opSmoothIntersection(float d1, float d2, float k)", "float a = sdSphere(p - vec3(0.4, 0.0, 0.0), 0.5); float b = sdBox(p + vec3(0.3, 0.1, 0.0), vec3(0.4)); return opSmoothIntersection(a, b, 0.3);", |p| { let (a, b) = pair(p); -smin(-a, -b, 0.3) }, lip(1.0, "")),
        row("opRound", Operator, op, "float opRound(float d, float r)", "return opRound(sdBox(p, vec3(0.6, 0.4, 0.3)), 0.1);", |p| sd_box(p, V3::new(0.6, 0.4, 0.3)) - 0.1, Exact),
        row("opOnion", Operator, op, "float opOnion(float d, float t)", "return opOnion(sdSphere(p, 0.7), 0.1);", |p| (p.length() - 0.7).abs() - 0.1, Exact),
        row("opElongate", Operator, op, "vec4 opElongate(vec3 p, vec3 h)", "vec4 w = opElongate(p, vec3(0.4, 0.2, 0.0)); return sdTorus(w.xyz, vec2(0.5, 0.15)) + w.w;", |p| {
            let q = p.abs() - V3::new(0.4, 0.2, 0.0);
            torus(q.max(V3::ZERO), V2::new(0.5, 0.15)) + q.x.max(q.y.max(q.z)).min(0.0)
        }, lip(1.0, "exact outside; usage: sd(w.xyz) + w.w")),
        row("opRevolution", Operator, op, "vec2 opRevolution(vec3 p, float o)", "return sdHexagon(opRevolution(p, 0.6), 0.2);", |p| hexagon(V2::new(xz(p).length() - 0.6, p.y), 0.2), Exact),
        row("opExtrusion", Operator, op, "float opExtrusion(vec3 p, float d, float h)", "return opExtrusion(p, sdEquilateralTriangle(p.xy, 0.6), 0.3);", |p| box_term(V2::new(equilateral(xy(p), 0.6), p.z.abs() - 0.3)), Exact),
        row("opDisplace", Operator, op, "float opDisplace(float d, float displacement)", "return opDisplace(sdSphere(p, 0.7), 0.05 * sin(5.0 * p.x) * sin(5.0 * p.y) * sin(5.0 * p.z));", |p| p.length() - 0.7 + 0.05 * (5.0 * p.x).sin() * (5.0 * p.y).sin() * (5.0 * p.z).sin(), lip(1.4331, "1 + |grad displacement| = 1 + 0.25 sqrt 3")),
        row("opSymX", Transform, tf, "vec3 opSymX(vec3 p)", "return sdBox(opSymX(p) - vec3(0.5, 0.0, 0.0), vec3(0.3));", |p| sd_box(V3::new(p.x.abs() - 0.5, p.y, p.z), V3::splat(0.3)), lip(1.0, "")),
        row("opSymXZ", Transform, tf, "vec3 opSymXZ(vec3 p)", "return sdBox(opSymXZ(p) - vec3(0.5, 0.0, 0.4), vec3(0.3));", |p| sd_box(V3::new(p.x.abs() - 0.5, p.y, p.z.abs() - 0.4), V3::splat(0.3)), lip(1.0, "")),
        row("symmetry", Transform, tf, "vec3 symmetry(vec3 p, vec3 mask)", "return sdBox(symmetry(p, vec3(0.0, 1.0, 1.0)) - vec3(0.0, 0.5, 0.4), vec3(0.3));", |p| sd_box(V3::new(p.x, p.y.abs() - 0.5, p.z.abs() - 0.4), V3::splat(0.3)), lip(1.0, "")),
        row("opRepetition", Transform, tf, "vec3 opRepetition(vec3 p, vec3 s)", "return sdSphere(opRepetition(p, vec3(1.5)), 0.4);", |p| sd_sphere(p - 1.5 * (p / 1.5).round(), 0.4), lip(1.0, "")),
        row("opLimitedRepetition", Transform, tf, "vec3 opLimitedRepetition(vec3 p, float s, vec3 l)", "return sdBox(opLimitedRepetition(p, 0.8, vec3(1.0, 0.0, 1.0)), vec3(0.25));", |p| {
            let l = V3::new(1.0, 0.0, 1.0);
            sd_box(p - 0.8 * (p / 0.8).round().clamp(-l, l), V3::splat(0.25))
        }, lip(1.0, "")),
        row("translate", Transform, tf, "vec3 translate(vec3 p, vec3 t)", "return sdBox(translate(p, vec3(0.3, -0.2, 0.1)), vec3(0.5, 0.3, 0.4));", |p| sd_box(p - V3::new(0.3, -0.2, 0.1), V3::new(0.5, 0.3, 0.4)), Exact),
        row("rotate", Transform, tf, "vec3 rotate(vec3 p, vec3 axis, float angle)", "return sdBox(rotate(p, normalize(vec3(1.0, 2.0, 2.0)), 0.7), vec3(0.6, 0.3, 0.4));", |p| {
            let axis = V3::new(1.0, 2.0, 2.0) / 3.0;
            let a = 0.7f64;
            let q = axis * axis.dot(p) + (p - axis * axis.dot(p)) * a.cos() + axis.cross(p) * a.sin();
            sd_box(q, V3::new(0.6, 0.3, 0.4))
        }, Exact),
        row("rotateY", Transform, tf, "vec3 rotateY(vec3 p, float angle)", "return sdBox(rotateY(p, 0.5), vec3(0.6, 0.3, 0.4));", |p| {
            let (c, s) = (0.5f64.cos(), 0.5f64.sin());
            sd_box(V3::new(c * p.x + s * p.z, p.y, -s * p.x + c * p.z), V3::new(0.6, 0.3, 0.4))
        }, Exact),
        row("opTx", Transform, tf, "vec3 opTx(vec3 p, mat4 t)", "mat4 t = mat4(cos(0.5), sin(0.5), 0.0, 0.0, -sin(0.5), cos(0.5), 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.2, 0.1, 0.0, 1.0); return sdBox(opTx(p, t), vec3(0.5, 0.3, 0.2));", |p| {
            let (c, s) = (0.5f64.cos(), 0.5f64.sin());
            let q = p - V3::new(0.2, 0.1, 0.0);
            // The inverse rotation about z: R^T q.
            sd_box(V3::new(c * q.x + s * q.y, -s * q.x + c * q.y, q.z), V3::new(0.5, 0.3, 0.2))
        }, Exact),
        row("opScaled", Transform, tf, "float opScaled(float d, float s)", "return opScaled(sdBox(scaleUniform(p, 0.5), vec3(1.0, 0.5, 0.25)), 0.5);", |p| sd_box(p / 0.5, V3::new(1.0, 0.5, 0.25)) * 0.5, Exact),
        row("opScaledNonUniform", Transform, tf, "float opScaledNonUniform(float d, vec3 s)", "return opScaledNonUniform(sdSphere(scaleNonUniform(p, vec3(1.0, 0.5, 0.25)), 1.0), vec3(1.0, 0.5, 0.25));", |p| (p / V3::new(1.0, 0.5, 0.25)).length() * 0.25 - 0.25, Class::Bound(|p| crate::exact::ellipsoid(p, V3::new(1.0, 0.5, 0.25)))),
        row("opTwist", Transform, tf, "vec3 opTwist(vec3 p, float k)", "return sdBox(opTwist(p, 1.0), vec3(0.3, 0.3, 0.8));", |p| {
            let (c, s) = (p.y.cos(), p.y.sin());
            sd_box(V3::new(c * p.x + s * p.z, -s * p.x + c * p.z, p.y), V3::new(0.3, 0.3, 0.8))
        }, lip(3.1463, "shear(k r), r up to 2 sqrt 2 where sampled: divide by twistLipschitz")),
        row("twist", Transform, tf, "vec3 twist(vec3 p, float k)", "return sdBox(twist(p, 1.0), vec3(0.3, 0.8, 0.3));", |p| sd_box(twist(p, 1.0), V3::new(0.3, 0.8, 0.3)), lip(3.1463, "as opTwist, xyz order kept")),
        row("twistLipschitz", Transform, tf, "float twistLipschitz(vec3 p, float k)", "return opLipschitzBounded(sdBox(twist(p, 1.0), vec3(0.3, 0.8, 0.3)), twistLipschitz(p, 1.0), p, 0.92);", |p| {
            (sd_box(twist(p, 1.0), V3::new(0.3, 0.8, 0.3)) / shear(xz(p).length())).max(p.length() - 0.92)
        }, lip(1.06, "d / L(p) with opLipschitzBounded: never above the distance; L varies with p, so slopes reach 1.05")),
        row("opCheapBend", Transform, tf, "vec3 opCheapBend(vec3 p, float k)", "return sdBox(opCheapBend(p, 0.5), vec3(1.0, 0.2, 0.3));", |p| sd_box(bend(p, 0.5), V3::new(1.0, 0.2, 0.3)), lip(2.94, "shear(k |p.xy|) + |k y| where sampled: divide by bendLipschitz")),
        row("bendLipschitz", Transform, tf, "float bendLipschitz(vec3 p, float k)", "return opLipschitzBounded(sdBox(opCheapBend(p, 0.5), vec3(1.0, 0.2, 0.3)), bendLipschitz(p, 0.5), p, 1.09);", |p| {
            let l = shear(0.5 * xy(p).length()) + (0.5 * p.y).abs();
            (sd_box(bend(p, 0.5), V3::new(1.0, 0.2, 0.3)) / l).max(p.length() - 1.09)
        }, lip(1.16, "d / L(p) with opLipschitzBounded: never above the distance; L varies with p, so slopes reach 1.15")),
    ]
}
