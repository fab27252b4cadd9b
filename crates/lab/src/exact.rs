//! Exact distances and optics in f64, written independently of the GLSL (geometric
//! definitions, brute force where there is no closed form): the expected values.

use glam::{DVec2, DVec3};

/// Distance from p to segment ab.
pub fn segment(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let h = ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
    (p - a - ab * h).length()
}

/// Distance from p to triangle abc (Ericson, closest point on triangle).
pub fn triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let n = (b - a).cross(c - a);
    let inside = [(a, b), (b, c), (c, a)]
        .iter()
        .all(|(u, v)| (*v - *u).cross(p - *u).dot(n) >= 0.0);
    if inside {
        return ((p - a).dot(n) / n.length()).abs();
    }
    segment(p, a, b).min(segment(p, b, c)).min(segment(p, c, a))
}

/// Signed distance to an axis-aligned box with half extents b (closed form).
pub fn boxd(p: DVec3, b: DVec3) -> f64 {
    let q = p.abs() - b;
    q.max(DVec3::ZERO).length() + q.max_element().min(0.0)
}

/// Signed distance to the regular octahedron |x|+|y|+|z| = s: nearest of its 8 faces.
pub fn octahedron(p: DVec3, s: f64) -> f64 {
    let mut d = f64::INFINITY;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let (a, b, c) = (
                    DVec3::new(sx * s, 0.0, 0.0),
                    DVec3::new(0.0, sy * s, 0.0),
                    DVec3::new(0.0, 0.0, sz * s),
                );
                d = d.min(triangle(p, a, b, c));
            }
        }
    }
    if p.x.abs() + p.y.abs() + p.z.abs() < s {
        -d
    } else {
        d
    }
}

/// Cone with apex at the origin opening down to radius r at y = -h. In the (radius, y)
/// half-plane the boundary is the slant edge and the base edge (the axis is interior).
pub fn cone(p: DVec3, r: f64, h: f64) -> f64 {
    let q = DVec2::new(DVec2::new(p.x, p.z).length(), p.y);
    let seg = |a: DVec2, b: DVec2| {
        let ab = b - a;
        let t = ((q - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
        (q - a - ab * t).length()
    };
    let d = seg(DVec2::ZERO, DVec2::new(r, -h)).min(seg(DVec2::new(0.0, -h), DVec2::new(r, -h)));
    let inside = q.y < 0.0 && q.y > -h && q.x < r * (-q.y / h);
    if inside {
        -d
    } else {
        d
    }
}

/// Exact distance from p to the ellipsoid surface with semi-axes s (outside points: the
/// Lagrange parameter by bisection); negative inside (then only the sign is exact).
pub fn ellipsoid(p: DVec3, s: DVec3) -> f64 {
    let k = (p / s).length();
    if k <= 1.0 {
        return -1e-300;
    }
    // Closest point x_i = p_i s_i^2 / (s_i^2 + l), sum (x_i / s_i)^2 = 1, l > 0.
    let g = |l: f64| ((p * s) / (s * s + DVec3::splat(l))).length_squared() - 1.0;
    let (mut lo, mut hi) = (0.0, p.length() * s.max_element() + 1.0);
    while g(hi) > 0.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let l = 0.5 * (lo + hi);
    let x = p * s * s / (s * s + DVec3::splat(l));
    (p - x).length()
}

/// Signed distance to a regular hexagon in the xy plane with inradius `a` (flat sides at
/// y = ±a), from its six edges as segments; negative inside.
pub fn hexagon2(x: f64, y: f64, a: f64) -> f64 {
    let c = a / 3f64.sqrt();
    let v = [
        (c, a),
        (-c, a),
        (-2.0 * c, 0.0),
        (-c, -a),
        (c, -a),
        (2.0 * c, 0.0),
    ];
    let mut d = f64::INFINITY;
    let mut inside = true;
    for i in 0..6 {
        let (ax, ay) = v[i];
        let (bx, by) = v[(i + 1) % 6];
        let (ex, ey, px, py) = (bx - ax, by - ay, x - ax, y - ay);
        let h = ((px * ex + py * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
        d = d.min(((px - ex * h).powi(2) + (py - ey * h).powi(2)).sqrt());
        // Counter-clockwise vertices: inside is left of every edge.
        inside &= ex * py - ey * px >= 0.0;
    }
    if inside {
        -d
    } else {
        d
    }
}

/// Hexagonal prism: the hexagon of inradius h.x extruded to |z| <= h.y.
pub fn hexprism(p: DVec3, hx: f64, hy: f64) -> f64 {
    let d = glam::DVec2::new(hexagon2(p.x, p.y, hx), p.z.abs() - hy);
    d.max_element().min(0.0) + d.max(glam::DVec2::ZERO).length()
}

/// Snell refraction of unit d at unit normal n (facing against d) from n1 to n2; None
/// beyond the critical angle.
pub fn refract(d: DVec3, n: DVec3, n1: f64, n2: f64) -> Option<DVec3> {
    let eta = n1 / n2;
    let cos_i = -n.dot(d);
    let sin_t2 = eta * eta * (1.0 - cos_i * cos_i);
    (sin_t2 <= 1.0).then(|| (eta * d + (eta * cos_i - (1.0 - sin_t2).sqrt()) * n).normalize())
}

/// Mirror reflection.
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - 2.0 * d.dot(n) * n
}

/// Schlick's Fresnel reflectance (1 beyond the critical angle).
pub fn schlick(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let r0 = ((n1 - n2) / (n1 + n2)).powi(2);
    let mut c = cos_i;
    if n1 > n2 {
        let sin_t2 = (n1 / n2).powi(2) * (1.0 - c * c);
        if sin_t2 > 1.0 {
            return 1.0;
        }
        c = (1.0 - sin_t2).sqrt();
    }
    r0 + (1.0 - r0) * (1.0 - c).powi(5)
}

/// Ray-sphere entry distance, if any.
pub fn ray_sphere(ro: DVec3, rd: DVec3, c: DVec3, r: f64) -> Option<f64> {
    let oc = ro - c;
    let b = oc.dot(rd);
    let h = b * b - (oc.dot(oc) - r * r);
    (h >= 0.0).then(|| -b - h.sqrt())
}

/// A ray refracted into a sphere and out again: exit point and direction.
pub fn through_sphere(ro: DVec3, rd: DVec3, c: DVec3, r: f64, ior: f64) -> Option<(DVec3, DVec3)> {
    let t = ray_sphere(ro, rd, c, r)?;
    let p1 = ro + rd * t;
    let d1 = refract(rd, (p1 - c).normalize(), 1.0, ior)?;
    // Second intersection from inside: the far root of the chord.
    let oc = p1 - c;
    let b = oc.dot(d1);
    let t2 = -b + (b * b - (oc.dot(oc) - r * r)).max(0.0).sqrt();
    let p2 = p1 + d1 * t2;
    let n2 = (p2 - c).normalize();
    let d2 = refract(d1, -n2, ior, 1.0).unwrap_or_else(|| reflect(d1, -n2));
    Some((p2, d2))
}

/// Deterministic pseudo-random numbers in [0, 1) (no dependency, repeatable catalogue).
pub struct Lcg(pub u64);

impl Lcg {
    /// Next value.
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A point in [-r, r]^3.
    pub fn point(&mut self, r: f64) -> DVec3 {
        DVec3::new(
            self.next_f64() * 2.0 - 1.0,
            self.next_f64() * 2.0 - 1.0,
            self.next_f64() * 2.0 - 1.0,
        ) * r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_functions_agree_with_known_values() {
        assert!((octahedron(DVec3::new(2.0, 0.0, 0.0), 1.0) - 1.0).abs() < 1e-12);
        assert!((octahedron(DVec3::ZERO, 1.0) + 1.0 / 3f64.sqrt()).abs() < 1e-12);
        assert!((boxd(DVec3::new(2.0, 2.0, 0.0), DVec3::ONE) - 2f64.sqrt()).abs() < 1e-12);
        assert!(
            (ellipsoid(DVec3::new(3.0, 0.0, 0.0), DVec3::new(1.0, 0.5, 0.25)) - 2.0).abs() < 1e-9
        );
        assert!((cone(DVec3::new(0.0, 1.0, 0.0), 0.5, 1.0) - 1.0).abs() < 1e-12);
        assert!((cone(DVec3::new(0.0, -2.0, 0.0), 0.5, 1.0) - 1.0).abs() < 1e-12);
        assert!(cone(DVec3::new(0.0, -0.5, 0.0), 0.5, 1.0) < 0.0);
        assert!((schlick(1.0, 1.0, 1.5) - 0.04).abs() < 1e-12);
        assert!(refract(DVec3::new(0.8, -0.6, 0.0), DVec3::Y, 1.5, 1.0).is_none());
    }
}
