//! Volume channels (`sampler3D`) on the real driver: Shadertoy's two noise volumes, always
//! there (no `--noise` needed), read at known texel centres give the generated texels, the
//! same every run; `iChannelResolution` holds the depth; a user's `.bin` volume reads back;
//! a missing, malformed or wrongly sized volume is refused with its file and the fix.

mod common;

#[path = "common/cli.rs"]
mod cli;

use std::path::Path;

use marchlab_scene::channels::volume::Volume;
use marchlab_scene::scene::SceneConfig;

/// Pixel (x, y) of a 32x32 image shows texel (x, y, z) of the slice that `iTime` picks
/// (z = iTime mod 32); `iTime` ≥ 32 shows the channel resolutions instead.
const PROBE: &str = "void mainImage(out vec4 o, in vec2 f) {
    ivec2 p = ivec2(f);
    int t = int(iTime);
    int z = t % 32;
    if (t >= 64) {
        o = vec4(iChannelResolution[0] / vec3(32.0, 64.0, 128.0), 1.0);
        return;
    }
    vec4 gray = texelFetch(iChannel0, ivec3(p, z), 0);
    // texture() at the texel's centre, through the channel's (nearest) sampler.
    vec4 rgba = texture(iChannel1, (vec3(p, z) + 0.5) / iChannelResolution[1]);
    o = t < 32 ? vec4(gray.r, rgba.a, 0.0, 1.0) : vec4(rgba.rgb, 1.0);
}
";

fn project(dir: &Path, bindings: &str) {
    std::fs::create_dir_all(dir).expect("mkdir");
    std::fs::write(dir.join("image.glsl"), PROBE).expect("write");
    std::fs::write(dir.join("shadertoy.toml"), bindings).expect("write");
}

/// The 32x32 image at `time`, RGBA, bottom row first (as GL counts y).
fn frame(engine: &mut marchlab_render::engine::Engine, dir: &Path, time: f64) -> Vec<u8> {
    let mut config = SceneConfig::from_project(dir);
    config.time = time;
    let rb = common::render(engine, &config, 32, 32);
    rb.color
        .chunks_exact(32 * 4)
        .rev()
        .flatten()
        .copied()
        .collect()
}

const BOTH: &str = "[image]\niChannel0 = { volume = \"noise_gray\", filter = \"nearest\", wrap = \"repeat\" }\niChannel1 = { volume = \"noise_rgba\", filter = \"nearest\", wrap = \"repeat\" }\n";

#[test]
fn the_noise_volumes_read_back_their_generated_texels_at_known_centres() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("vol");
    project(&dir, BOTH);
    let (gray, rgba) = (Volume::noise(1), Volume::noise(4));
    let (_ctx, mut engine) = common::engine();
    for z in [0u32, 7, 31] {
        let first = frame(&mut engine, &dir, f64::from(z));
        let colour = frame(&mut engine, &dir, f64::from(z + 32));
        let mut wrong = 0;
        for y in 0..32u32 {
            for x in 0..32u32 {
                let i = ((y * 32 + x) * 4) as usize;
                let (g, c) = (gray.texel([x, y, z]), rgba.texel([x, y, z]));
                let got = [
                    first[i],
                    first[i + 1],
                    colour[i],
                    colour[i + 1],
                    colour[i + 2],
                ];
                let want = [g[0], c[3], c[0], c[1], c[2]];
                wrong += usize::from(got != want);
            }
        }
        assert_eq!(wrong, 0, "slice {z}: {wrong} of 1024 texels differ");
    }
    assert_eq!(
        frame(&mut engine, &dir, 7.0),
        frame(&mut engine, &dir, 7.0),
        "two runs"
    );
    let res = frame(&mut engine, &dir, 64.0);
    let (r, g, b) = (res[0], res[1], res[2]);
    assert_eq!(r, 255, "width 32");
    assert!(
        g.abs_diff(128) <= 1 && b.abs_diff(64) <= 1,
        "height and depth: {g} {b}"
    );
}

#[test]
fn a_users_bin_volume_reads_back_and_bad_ones_name_the_file_and_the_fix() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = tmp.path().join("own");
    // A 32³ gradient: texel (x, y, z) = 8x ^ 4y ^ z.
    let mut own = Volume::noise(1);
    for z in 0..32u32 {
        for y in 0..32u32 {
            for x in 0..32u32 {
                own.bytes[((z * 32 + y) * 32 + x) as usize] = ((8 * x) ^ (4 * y) ^ z) as u8;
            }
        }
    }
    project(&dir, &BOTH.replace("\"noise_gray\"", "\"own.bin\""));
    std::fs::write(dir.join("own.bin"), own.to_bin()).expect("write");
    let (_ctx, mut engine) = common::engine();
    let img = frame(&mut engine, &dir, 5.0);
    assert_eq!(img[(3 * 32 + 2) * 4], own.texel([2, 3, 5])[0]);

    let mut short = own.to_bin();
    short.truncate(short.len() - 10);
    let cases: [(&str, &[u8], &str); 3] = [
        ("missing.bin", b"", "volume missing.bin: No such file"),
        (
            "short.bin",
            &short,
            "short.bin: error: 32758 bytes of values where 32x32x32x1 needs 32768",
        ),
        (
            "photo.bin",
            b"\x89PNG\r\n\x1a\n",
            "photo.bin: error: not a .bin volume (no BIN header)",
        ),
    ];
    for (name, bytes, want) in cases {
        let bad = tmp.path().join(name.replace('.', "_"));
        project(
            &bad,
            &BOTH.replace("\"noise_gray\"", &format!("\"{name}\"")),
        );
        if !bytes.is_empty() {
            std::fs::write(bad.join(name), bytes).expect("write");
        }
        cli::project_refused(tmp.path(), &bad, want);
    }
}

#[test]
fn a_volume_side_past_the_drivers_3d_limit_is_refused_naming_the_limit() {
    let tmp = tempfile::tempdir().expect("tmp");
    // Each is under the 16 M texel cap; each has a side past llvmpipe's 2048.
    for size in [[2049, 8, 8], [16_777_216, 1, 1], [4096, 4096, 1]] {
        let name = format!("v{}x{}x{}", size[0], size[1], size[2]);
        let dir = tmp.path().join(&name);
        project(&dir, &BOTH.replace("\"noise_gray\"", "\"big.bin\""));
        let v = Volume {
            size,
            channels: 1,
            bytes: vec![7; (size[0] * size[1] * size[2]) as usize],
        };
        std::fs::write(dir.join("big.bin"), v.to_bin()).expect("write");
        let text = cli::project_refused(tmp.path(), &dir, "GL_MAX_3D_TEXTURE_SIZE");
        assert!(
            text.contains(&format!("a side of {}", size[0].max(size[1]))),
            "{name}: {text}"
        );
    }
}
