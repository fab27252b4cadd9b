//! One image as a cubemap, GL-free: an equirectangular panorama (2:1) resampled to six
//! faces, or a cross (4:3 horizontal, 3:4 vertical) cut into its six faces. Faces come out
//! in GL's order and orientation (`cubemap::face_direction`), so a cross of the six face
//! images a user would bind one by one gives the same cube.
//!
//! The panorama's convention: its centre column looks along -Z, +X lies a quarter to the
//! right, and its top row is straight up (+Y). For direction `d`:
//! `u = 0.5 + atan2(d.x, -d.z) / 2π`, `v = acos(d.y) / π` (v from the top row).

use super::cubemap::face_direction;

/// How the image lays out the cube.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A 2:1 panorama.
    Equirect,
    /// Four faces across (-X, +Z, +X, -Z) with +Y above +Z and -Y below it.
    HorizontalCross,
    /// +Y, then -X, +Z, +X across, then -Y, then -Z upside down, in the middle column.
    VerticalCross,
}

/// Largest face a panorama is resampled to (Shadertoy's own faces are 1024 square).
pub const MAX_SIDE: u32 = 1024;

/// The layout an image of `w`x`h` has, or what to do.
pub fn layout(w: u32, h: u32) -> Result<Layout, String> {
    match (w, h) {
        _ if w >= 2 && w == 2 * h => Ok(Layout::Equirect),
        _ if w >= 4 && w.is_multiple_of(4) && w / 4 * 3 == h => Ok(Layout::HorizontalCross),
        _ if h >= 4 && h.is_multiple_of(4) && h / 4 * 3 == w => Ok(Layout::VerticalCross),
        _ => Err(format!(
            "{w}x{h} is neither a 2:1 equirectangular panorama nor a 4:3 or 3:4 cross of square faces"
        )),
    }
}

/// The six faces (RGBA8, top row first, GL's order) of `rgba`, `w`x`h`, and their side.
pub fn faces(rgba: &[u8], w: u32, h: u32) -> Result<(u32, [Vec<u8>; 6]), String> {
    if rgba.len() != (w as usize) * (h as usize) * 4 {
        return Err(format!("{} bytes for {w}x{h} RGBA", rgba.len()));
    }
    let faces = match layout(w, h)? {
        Layout::Equirect => {
            let side = (h / 2).clamp(1, MAX_SIDE);
            (
                side,
                std::array::from_fn(|f| panorama_face(rgba, w, h, f, side)),
            )
        }
        Layout::HorizontalCross => {
            let side = w / 4;
            // Cells (column, row) of +X, -X, +Y, -Y, +Z, -Z.
            let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
            (
                side,
                std::array::from_fn(|f| cut(rgba, w, side, cells[f], false)),
            )
        }
        Layout::VerticalCross => {
            let side = w / 3;
            let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (1, 3)];
            (
                side,
                std::array::from_fn(|f| cut(rgba, w, side, cells[f], f == 5)),
            )
        }
    };
    Ok(faces)
}

/// The `side`-square cell at (`col`, `row`) of an image `w` wide, turned half round when
/// `turned`.
fn cut(rgba: &[u8], w: u32, side: u32, (col, row): (u32, u32), turned: bool) -> Vec<u8> {
    let mut out = Vec::with_capacity((side * side * 4) as usize);
    for j in 0..side {
        for i in 0..side {
            let (x, y) = if turned {
                (side - 1 - i, side - 1 - j)
            } else {
                (i, j)
            };
            let at = (((row * side + y) * w + col * side + x) * 4) as usize;
            out.extend_from_slice(&rgba[at..at + 4]);
        }
    }
    out
}

/// Face `face` of a panorama, bilinearly sampled (wrapping across the seam).
fn panorama_face(rgba: &[u8], w: u32, h: u32, face: usize, side: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((side * side * 4) as usize);
    for j in 0..side {
        for i in 0..side {
            let (u, v) = panorama_uv(face_direction(face, i, j, side));
            out.extend(bilinear(rgba, w, h, u, v));
        }
    }
    out
}

/// Where direction `d` lies in the panorama, u and v in 0..1 (v from the top row).
pub fn panorama_uv(d: glam::DVec3) -> (f64, f64) {
    let d = d.normalize();
    let u = 0.5 + d.x.atan2(-d.z) / std::f64::consts::TAU;
    let v = d.y.clamp(-1.0, 1.0).acos() / std::f64::consts::PI;
    (u, v)
}

fn bilinear(rgba: &[u8], w: u32, h: u32, u: f64, v: f64) -> [u8; 4] {
    let x = u * f64::from(w) - 0.5;
    let y = (v * f64::from(h) - 0.5).clamp(0.0, f64::from(h - 1));
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let at = |xi: f64, yi: f64| -> [f64; 4] {
        let xi = (xi as i64).rem_euclid(i64::from(w)) as usize;
        let yi = (yi as i64).clamp(0, i64::from(h) - 1) as usize;
        let k = (yi * w as usize + xi) * 4;
        std::array::from_fn(|c| f64::from(rgba[k + c]))
    };
    let (a, b, c, d) = (
        at(x0, y0),
        at(x0 + 1.0, y0),
        at(x0, y0 + 1.0),
        at(x0 + 1.0, y0 + 1.0),
    );
    std::array::from_fn(|k| {
        let top = a[k] + (b[k] - a[k]) * fx;
        let bottom = c[k] + (d[k] - c[k]) * fx;
        (top + (bottom - top) * fy).round().clamp(0.0, 255.0) as u8
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_follow_the_aspect_and_other_shapes_say_what_to_give() {
        let cases = [
            ((256, 128), Ok(Layout::Equirect)),
            ((64, 48), Ok(Layout::HorizontalCross)),
            ((48, 64), Ok(Layout::VerticalCross)),
            ((60, 40), Err(())),
            ((65, 48), Err(())),
            ((1, 1), Err(())),
        ];
        for ((w, h), want) in cases {
            assert_eq!(layout(w, h).map_err(|_| ()), want, "{w}x{h}");
        }
        assert!(layout(60, 40).is_err_and(|e| e.contains("60x40 is neither")));
        assert!(faces(&[0; 12], 4, 2).is_err(), "too few bytes");
    }

    #[test]
    fn the_panorama_centre_is_minus_z_a_quarter_right_is_plus_x_and_the_top_is_up() {
        let close = |(u, v): (f64, f64), (eu, ev): (f64, f64)| {
            assert!((u - eu).abs() < 1e-12 && (v - ev).abs() < 1e-12, "{u} {v}");
        };
        close(panorama_uv(-glam::DVec3::Z), (0.5, 0.5));
        close(panorama_uv(glam::DVec3::X), (0.75, 0.5));
        close(panorama_uv(-glam::DVec3::X), (0.25, 0.5));
        assert!(panorama_uv(glam::DVec3::Y).1 < 1e-12);
        assert!((panorama_uv(-glam::DVec3::Y).1 - 1.0).abs() < 1e-12);
    }
}
