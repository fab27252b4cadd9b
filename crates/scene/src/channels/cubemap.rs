//! Cubemap channels (`samplerCube`), GL-free: which faces a channel reads, the direction
//! each face texel looks along (GL's cube face layout, so the host and a cube pass agree),
//! and the generated sky that stands in for Shadertoy's photographed environments.

use std::path::PathBuf;

use glam::DVec3;

/// Side of a face of the generated sky.
pub const SKY_SIDE: u32 = 128;

/// The faces in GL's order: +X, -X, +Y, -Y, +Z, -Z.
pub const FACES: [&str; 6] = ["+x", "-x", "+y", "-y", "+z", "-z"];

/// What a cubemap channel reads.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum CubeSource {
    /// A generated environment: a sky gradient with clouds, a sun and a darker ground
    /// (`cubemap = "sky"`).
    Sky,
    /// The Cube A pass's latest frame (`cubemap = "cube_a"`).
    Pass,
    /// Six square images of one size in the project, in GL's order +X, -X, +Y, -Y, +Z, -Z,
    /// each top row first.
    Faces(Box<[PathBuf; 6]>),
    /// One image in the project: a 2:1 equirectangular panorama or a 4:3 / 3:4 cross
    /// (`cube_image`).
    Image(PathBuf),
}

impl std::fmt::Display for CubeSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Sky => write!(f, "the generated sky"),
            Self::Pass => write!(f, "the Cube A pass"),
            Self::Faces(files) => write!(f, "the faces {}", files[0].display()),
            Self::Image(file) => write!(f, "the cube image {}", file.display()),
        }
    }
}

/// The direction texel (`i`, `j`) of an `n`-texel face looks along (`j`: row from the
/// first row uploaded), as GL maps a direction to a face (not normalised).
pub fn face_direction(face: usize, i: u32, j: u32, n: u32) -> DVec3 {
    let s = 2.0 * (f64::from(i) + 0.5) / f64::from(n) - 1.0;
    let t = 2.0 * (f64::from(j) + 0.5) / f64::from(n) - 1.0;
    match face {
        0 => DVec3::new(1.0, -t, -s),
        1 => DVec3::new(-1.0, -t, s),
        2 => DVec3::new(s, 1.0, t),
        3 => DVec3::new(s, -1.0, -t),
        4 => DVec3::new(s, -t, 1.0),
        _ => DVec3::new(-s, -t, -1.0),
    }
}

fn hash(p: [i32; 3]) -> f64 {
    let mut h = (p[0] as u32).wrapping_mul(0x8da6_b343)
        ^ (p[1] as u32).wrapping_mul(0xd816_3841)
        ^ (p[2] as u32).wrapping_mul(0xcb1a_b31f);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2c1b_3c6d);
    h ^= h >> 12;
    f64::from(h) / f64::from(u32::MAX)
}

/// Smooth value noise in [0, 1].
fn noise(p: DVec3) -> f64 {
    let c = p.floor();
    let f = p - c;
    let w = f * f * (DVec3::splat(3.0) - 2.0 * f);
    let at = |dx: i32, dy: i32, dz: i32| hash([c.x as i32 + dx, c.y as i32 + dy, c.z as i32 + dz]);
    let lerp = |a: f64, b: f64, t: f64| a + (b - a) * t;
    let x00 = lerp(at(0, 0, 0), at(1, 0, 0), w.x);
    let x10 = lerp(at(0, 1, 0), at(1, 1, 0), w.x);
    let x01 = lerp(at(0, 0, 1), at(1, 0, 1), w.x);
    let x11 = lerp(at(0, 1, 1), at(1, 1, 1), w.x);
    lerp(lerp(x00, x10, w.y), lerp(x01, x11, w.y), w.z)
}

/// The sky's colour along `d` (linear RGB in [0, 1]).
pub fn sky(d: DVec3) -> DVec3 {
    let d = d.normalize();
    let sun = DVec3::new(0.6, 0.45, 0.66).normalize();
    let clouds = noise(d * 3.0) * 0.6 + noise(d * 7.0) * 0.3 + noise(d * 15.0) * 0.1;
    let base = if d.y >= 0.0 {
        let zenith = DVec3::new(0.22, 0.42, 0.85);
        let horizon = DVec3::new(0.75, 0.84, 0.95);
        let blue = horizon.lerp(zenith, d.y.sqrt());
        blue.lerp(
            DVec3::splat(0.95),
            ((clouds - 0.45) * 2.5).clamp(0.0, 1.0) * d.y.sqrt(),
        )
    } else {
        let ground = DVec3::new(0.36, 0.33, 0.28).lerp(DVec3::new(0.16, 0.14, 0.12), (-d.y).sqrt());
        ground * (0.8 + 0.4 * clouds)
    };
    let glow = (-(1.0 - d.dot(sun)) * 300.0).exp() + 0.25 * (-(1.0 - d.dot(sun)) * 12.0).exp();
    (base + DVec3::new(1.0, 0.9, 0.7) * glow).clamp(DVec3::ZERO, DVec3::ONE)
}

/// The generated sky's six faces, RGBA8, `side` texels square, top row first.
pub fn sky_faces(side: u32) -> [Vec<u8>; 6] {
    std::array::from_fn(|face| {
        let mut px = Vec::with_capacity((side * side * 4) as usize);
        for j in 0..side {
            for i in 0..side {
                let c = sky(face_direction(face, i, j, side));
                let byte = |v: f64| (v.powf(1.0 / 2.2) * 255.0).round() as u8;
                px.extend([byte(c.x), byte(c.y), byte(c.z), 255]);
            }
        }
        px
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_face_looks_along_its_axis_and_neighbouring_edges_meet() {
        let n = 16;
        let axes = [
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ];
        for (face, axis) in axes.iter().enumerate() {
            let centre = face_direction(face, n / 2, n / 2, n).normalize();
            assert!(centre.dot(*axis) > 0.99, "face {face}: {centre}");
            // Every texel of a face maps back to that face (the major axis is the face's).
            for (i, j) in [(0, 0), (n - 1, 0), (0, n - 1), (n - 1, n - 1)] {
                let d = face_direction(face, i, j, n);
                assert!(
                    d.dot(*axis) >= d.abs().max_element() - 1e-12,
                    "face {face} ({i}, {j})"
                );
            }
        }
        // +Y's first row (t = -1) borders -Z; its last row borders +Z.
        assert!(face_direction(2, n / 2, 0, n).z < -0.9);
        assert!(face_direction(2, n / 2, n - 1, n).z > 0.9);
    }

    #[test]
    fn the_sky_is_the_same_every_time_bright_above_and_dark_below() {
        assert_eq!(sky_faces(8), sky_faces(8));
        let up = sky(DVec3::Y);
        let down = sky(-DVec3::Y);
        assert!(up.element_sum() > 2.0 * down.element_sum(), "{up} {down}");
        let faces = sky_faces(SKY_SIDE);
        assert!(faces
            .iter()
            .all(|f| f.len() == (SKY_SIDE * SKY_SIDE * 4) as usize));
    }
}
