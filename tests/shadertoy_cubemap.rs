//! Cubemap channels (`samplerCube`) on the real driver: six face images read back along the
//! directions GL's face layout gives each texel (the host's `face_direction`, ported to the
//! pass), the generated sky is deterministic and bright above, and faces that do not make a
//! cube are refused with the file and the fix.

mod common;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use marchlab_scene::channels::cubemap::{sky_faces, SKY_SIDE};
use marchlab_scene::scene::SceneConfig;

/// N texels a face: pixel (x, y) of a (6N)xN image samples face x / N at texel
/// (x mod N, y) along the direction GL maps to it.
const N: u32 = 8;

const PROBE: &str = "void mainImage(out vec4 o, in vec2 f) {
    float n = iResolution.y;
    int face = int(f.x / n);
    vec2 st = vec2(mod(f.x, n), f.y) / n;
    o = vec4(texture(iChannel0, faceDirection(face, st)).rgb, 1.0);
}
";

/// Face `face`'s texel (i, j): a colour no other texel of the cube has.
fn texel(face: u32, i: u32, j: u32) -> [u8; 4] {
    [
        (face * 40) as u8,
        (i * 30 + 5) as u8,
        (j * 30 + 5) as u8,
        255,
    ]
}

fn write_face(file: &Path, face: u32, side: u32) {
    let mut img = image::RgbaImage::new(side, side);
    for j in 0..side {
        for i in 0..side {
            img.put_pixel(i, j, image::Rgba(texel(face, i.min(N - 1), j.min(N - 1))));
        }
    }
    img.save(file).expect("png");
}

const FACES: &str = "[\"px.png\", \"nx.png\", \"py.png\", \"ny.png\", \"pz.png\", \"nz.png\"]";

fn project(dir: &Path, cubemap: &str) {
    std::fs::create_dir_all(dir).expect("mkdir");
    let face_direction = include_str!("common/face_direction.glsl");
    std::fs::write(dir.join("image.glsl"), format!("{face_direction}{PROBE}")).expect("write");
    let toml = format!("[image]\niChannel0 = {{ cubemap = {cubemap}, filter = \"nearest\" }}\n");
    std::fs::write(dir.join("shadertoy.toml"), toml).expect("write");
}

/// The (6N)xN image, RGBA, rows bottom first (as GL counts y).
fn probe(engine: &mut marchlab_render::engine::Engine, dir: &Path) -> Vec<u8> {
    let config = SceneConfig::from_project(dir);
    let rb = common::render(engine, &config, 6 * N, N);
    rb.color
        .chunks_exact((6 * N * 4) as usize)
        .rev()
        .flatten()
        .copied()
        .collect()
}

#[test]
fn six_faces_read_back_along_the_directions_gl_gives_their_texels() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("cube");
    project(&dir, FACES);
    for (face, name) in ["px", "nx", "py", "ny", "pz", "nz"].iter().enumerate() {
        write_face(&dir.join(format!("{name}.png")), face as u32, N);
    }
    let (_ctx, mut engine) = common::engine();
    let img = probe(&mut engine, &dir);
    let mut wrong = Vec::new();
    for face in 0..6 {
        for j in 0..N {
            for i in 0..N {
                let at = (((j * 6 * N) + face * N + i) * 4) as usize;
                let got = &img[at..at + 4];
                if got != texel(face, i, j) {
                    wrong.push(format!("face {face} ({i}, {j}): {got:?}"));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of 384 texels: {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(6)]
    );
}

/// The six faces' images, `side` square, top row first, in GL's order.
fn face_images(side: u32) -> Vec<image::RgbaImage> {
    (0..6)
        .map(|face| {
            image::RgbaImage::from_fn(side, side, |i, j| {
                image::Rgba(texel(face, i.min(N - 1), j.min(N - 1)))
            })
        })
        .collect()
}

/// The faces laid out as a cross: `cells` gives each face's (column, row); the last face
/// turned half round when `turn_last` (a vertical cross's -Z).
fn cross(
    faces: &[image::RgbaImage],
    cols: u32,
    rows: u32,
    cells: [(u32, u32); 6],
    turn_last: bool,
) -> image::RgbaImage {
    let mut img = image::RgbaImage::new(cols * N, rows * N);
    for (face, (col, row)) in cells.iter().enumerate() {
        let mut f = faces[face].clone();
        if turn_last && face == 5 {
            image::imageops::rotate180_in_place(&mut f);
        }
        image::imageops::replace(&mut img, &f, i64::from(col * N), i64::from(row * N));
    }
    img
}

#[test]
fn a_cross_reads_back_as_its_six_faces_would() {
    let tmp = tempfile::tempdir().expect("tmp");
    let faces = face_images(N);
    let (_ctx, mut engine) = common::engine();
    let six = tmp.path().join("six");
    project(&six, FACES);
    for (face, name) in ["px", "nx", "py", "ny", "pz", "nz"].iter().enumerate() {
        faces[face]
            .save(six.join(format!("{name}.png")))
            .expect("png");
    }
    let want = probe(&mut engine, &six);
    // Written here from the layout's picture, not from the host's table:
    //         +Y                 +Y
    //     -X  +Z  +X  -Z     -X  +Z  +X
    //         -Y                 -Y
    //                            -Z (turned)
    let horizontal = cross(
        &faces,
        4,
        3,
        [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)],
        false,
    );
    let vertical = cross(
        &faces,
        3,
        4,
        [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (1, 3)],
        true,
    );
    for (name, img) in [("horizontal", horizontal), ("vertical", vertical)] {
        let dir = tmp.path().join(name);
        project(&dir, "\"cross.png\"");
        img.save(dir.join("cross.png")).expect("png");
        assert!(
            probe(&mut engine, &dir) == want,
            "the {name} cross differs from its faces"
        );
    }
}

#[test]
fn a_panorama_gives_each_direction_the_pixel_at_its_longitude_and_latitude() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("pano");
    // Each pixel holds its own place: red eight times its column, green sixteen times its
    // row. Faces are h / 2 = N square, so every probe looks through a face texel's centre.
    let (w, h) = (4 * N, 2 * N);
    let pano = image::RgbaImage::from_fn(w, h, |x, y| {
        image::Rgba([(8 * x) as u8, (16 * y) as u8, 0, 255])
    });
    project(&dir, "\"pano.png\"");
    pano.save(dir.join("pano.png")).expect("png");
    let (_ctx, mut engine) = common::engine();
    let img = probe(&mut engine, &dir);
    let mut worst = (0.0f64, String::new());
    let mut checked = 0;
    for face in 0..6u32 {
        for j in 0..N {
            for i in 0..N {
                let d = marchlab_scene::channels::cubemap::face_direction(face as usize, i, j, N)
                    .normalize();
                // The documented convention, written out: the centre column looks along -Z,
                // a quarter to the right is +X, the top row is straight up.
                let u = 0.5 + d.x.atan2(-d.z) / std::f64::consts::TAU;
                let v = d.y.acos() / std::f64::consts::PI;
                let (x, y) = (u * f64::from(w) - 0.5, v * f64::from(h) - 0.5);
                // Away from the seam (where red wraps from 255 to 0) and the poles.
                if !(0.0..f64::from(w) - 1.0).contains(&x)
                    || !(0.0..f64::from(h) - 1.0).contains(&y)
                {
                    continue;
                }
                checked += 1;
                let at = (((j * 6 * N) + face * N + i) * 4) as usize;
                let (r, g) = (f64::from(img[at]) / 8.0, f64::from(img[at + 1]) / 16.0);
                let off = (r - x).abs().max((g - y).abs());
                if off > worst.0 {
                    worst = (
                        off,
                        format!("face {face} ({i}, {j}): ({r}, {g}) for ({x:.1}, {y:.1})"),
                    );
                }
            }
        }
    }
    // A face texel is the panorama sampled bilinearly there, rounded to a byte: 1/16 of a
    // pixel at most.
    assert!(worst.0 <= 1.0 / 16.0 + 1e-9, "{}", worst.1);
    assert!(
        checked > 200,
        "{checked} of 384 probes away from the seam and poles"
    );
}

#[test]
fn the_generated_sky_is_the_same_every_run_and_its_faces_are_what_the_host_made() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("sky");
    project(&dir, "\"sky\"");
    let (_ctx, mut engine) = common::engine();
    let (a, b) = (probe(&mut engine, &dir), probe(&mut engine, &dir));
    assert_eq!(a, b, "two runs");
    // Each probe texel's direction is the centre of a block of SKY_SIDE / N sky texels; the
    // nearest filter picks one of the four around it: the probe's value is one of them.
    let faces = sky_faces(SKY_SIDE);
    let k = SKY_SIDE / N;
    for face in 0..6u32 {
        for (i, j) in [(0, 0), (3, 5), (7, 7)] {
            let at = (((j * 6 * N) + face * N + i) * 4) as usize;
            let got = &a[at..at + 3];
            let near: Vec<&[u8]> = [(0, 0), (1, 0), (0, 1), (1, 1)]
                .iter()
                .map(|(di, dj)| {
                    let (si, sj) = (i * k + k / 2 - 1 + di, j * k + k / 2 - 1 + dj);
                    let t = ((sj * SKY_SIDE + si) * 4) as usize;
                    &faces[face as usize][t..t + 3]
                })
                .collect();
            assert!(
                near.contains(&got),
                "face {face} ({i}, {j}): {got:?} not in {near:?}"
            );
        }
    }
    let lum = |face: usize| -> u32 {
        let at = ((4 * 6 * N + face as u32 * N + 4) * 4) as usize;
        a[at..at + 3].iter().map(|&v| u32::from(v)).sum()
    };
    // sRGB bytes: the sky straight up is half as bright again as the ground straight down.
    assert!(2 * lum(2) > 3 * lum(3), "up {} down {}", lum(2), lum(3));
}

#[test]
fn faces_that_do_not_make_a_cube_are_refused_with_the_file_and_the_fix() {
    let tmp = tempfile::tempdir().expect("tmp");
    // (case, the cubemap value, faces written at another side (0: not written), the message)
    type Case<'a> = (&'a str, &'a str, &'a [(&'a str, u32)], &'a str);
    let cases: [Case; 6] = [
        (
            "five",
            "[\"px.png\", \"nx.png\", \"py.png\", \"ny.png\", \"pz.png\"]",
            &[],
            "cubemap: 5 faces given; use cubemap = \"sky\", \"cube_a\" (the Cube A pass), one image \"env.png\" (a 2:1 panorama or a 4:3 / 3:4 cross) or six face images",
        ),
        (
            "missing",
            FACES,
            &[("nz", 0)],
            "cubemap face nz.png: No such file",
        ),
        (
            "sizes",
            FACES,
            &[("nx", 16)],
            "nx.png: error: cubemap face -x (16x16, where",
        ),
        (
            "shape",
            "\"px.png\"",
            &[("px", 12)],
            "px.png: error: cubemap image 12x12 is neither a 2:1 equirectangular panorama nor a 4:3 or 3:4 cross",
        ),
        (
            "gone",
            "\"env.png\"",
            &[],
            "cubemap image env.png: No such file",
        ),
        (
            "word",
            "\"photo\"",
            &[],
            "cubemap \"photo\": use cubemap = \"sky\"",
        ),
    ];
    for (name, cubemap, faces, want) in cases {
        let dir = tmp.path().join(name);
        project(&dir, cubemap);
        for (face, file) in ["px", "nx", "py", "ny", "pz", "nz"].iter().enumerate() {
            let side = faces.iter().find(|(f, _)| f == file).map_or(N, |(_, s)| *s);
            if side > 0 {
                write_face(&dir.join(format!("{file}.png")), face as u32, side);
            }
        }
        let text = cli::project_refused(tmp.path(), &dir, want);
        assert!(
            text.contains("shadertoy.toml:2") || text.contains(".png: error"),
            "{name}: where:\n{text}"
        );
    }
}
