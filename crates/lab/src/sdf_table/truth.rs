//! True distances where the table's function is a bound (or has no closed form to port):
//! a convex polytope's by its closest point (every face, edge and vertex candidate), the
//! hexagonal prism's iq formula in f64.

use super::glsl::*;

/// Signed distance to the convex polytope {x : n_i . x <= d_i} (unit n_i): inside, the
/// nearest face plane; outside, the closest point, which lies on the affine hull of at most
/// three of the planes, so the nearest feasible projection onto 1, 2 or 3 of them is it.
pub fn convex_distance(p: V3, planes: &[(V3, f64)]) -> f64 {
    let outside = planes
        .iter()
        .map(|(n, d)| n.dot(p) - d)
        .fold(f64::MIN, f64::max);
    if outside <= 0.0 {
        return outside;
    }
    let feasible = |x: V3| planes.iter().all(|(n, d)| n.dot(x) - d <= 1e-9);
    let mut best = f64::INFINITY;
    let mut consider = |x: Option<V3>| {
        if let Some(x) = x.filter(|x| feasible(*x)) {
            best = best.min((x - p).length());
        }
    };
    let k = planes.len();
    for i in 0..k {
        consider(project(p, &[planes[i]]));
        for j in i + 1..k {
            consider(project(p, &[planes[i], planes[j]]));
            for l in j + 1..k {
                consider(project(p, &[planes[i], planes[j], planes[l]]));
            }
        }
    }
    best
}

/// p projected onto the intersection of the planes n . x = d (None when they are parallel).
fn project(p: V3, planes: &[(V3, f64)]) -> Option<V3> {
    let m = planes.len();
    let mut g = [[0.0; 3]; 3];
    let mut r = [0.0; 3];
    for a in 0..m {
        for b in 0..m {
            g[a][b] = planes[a].0.dot(planes[b].0);
        }
        r[a] = planes[a].0.dot(p) - planes[a].1;
    }
    let lambda = solve(g, r, m)?;
    let mut x = p;
    for a in 0..m {
        x -= planes[a].0 * lambda[a];
    }
    Some(x)
}

/// Solve the m x m system g l = r (Gaussian elimination with pivoting).
fn solve(mut g: [[f64; 3]; 3], mut r: [f64; 3], m: usize) -> Option<[f64; 3]> {
    for c in 0..m {
        let pivot = (c..m).max_by(|a, b| g[*a][c].abs().total_cmp(&g[*b][c].abs()))?;
        if g[pivot][c].abs() < 1e-10 {
            return None;
        }
        g.swap(c, pivot);
        r.swap(c, pivot);
        let (pivot_row, pivot_r) = (g[c], r[c]);
        for (row, (g_row, r_row)) in g.iter_mut().zip(r.iter_mut()).enumerate().take(m) {
            if row != c {
                let f = g_row[c] / pivot_row[c];
                for (x, p) in g_row.iter_mut().zip(pivot_row).take(m).skip(c) {
                    *x -= f * p;
                }
                *r_row -= f * pivot_r;
            }
        }
    }
    let mut l = [0.0; 3];
    for c in 0..m {
        l[c] = r[c] / g[c][c];
    }
    Some(l)
}

/// sdTriPrism's solid: |z| <= hz, and the triangle with normals (±sqrt3/2, 1/2) at h/2 and
/// (0, -1) at h/2 (the constant 0.866025 the shader uses, normalised).
pub fn tri_prism(p: V3, h: f64, hz: f64) -> f64 {
    let n = V3::new(0.866025, 0.5, 0.0);
    let len = n.length();
    let planes = [
        (V3::Z, hz),
        (-V3::Z, hz),
        (n / len, 0.5 * h / len),
        (V3::new(-n.x, n.y, 0.0) / len, 0.5 * h / len),
        (-V3::Y, 0.5 * h),
    ];
    convex_distance(p, &planes)
}

/// The GDF polyhedron of `normals` with inradius r: |n . x| <= r for each.
pub fn gdf(p: V3, normals: &[V3], r: f64) -> f64 {
    let planes: Vec<(V3, f64)> = normals
        .iter()
        .flat_map(|n| [(n.normalize(), r), (-n.normalize(), r)])
        .collect();
    convex_distance(p, &planes)
}

/// iq's hexagonal prism in f64.
pub fn hex_prism(p: V3, hx: f64, hy: f64) -> f64 {
    let k = V3::new(-0.8660254, 0.5, 0.57735);
    let mut p = p.abs();
    let kxy = V2::new(k.x, k.y);
    let m = 2.0 * kxy.dot(xy(p)).min(0.0);
    p.x -= m * k.x;
    p.y -= m * k.y;
    let d = V2::new(
        (xy(p) - V2::new(clamp(p.x, -k.z * hx, k.z * hx), hx)).length() * sign(p.y - hx),
        p.z - hy,
    );
    box_term(d)
}
