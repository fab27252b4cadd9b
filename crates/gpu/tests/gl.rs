//! The gpu crate on the real driver: uploads read back texel for texel, a driver error
//! names the user's file and line, sizes the driver cannot take are refused by name.

use marchlab_gpu::texture::{nearest_texture, rgba8_mipmapped, upload_f32};
use marchlab_gpu::{ColorFormat, Target, TargetError};
use marchlab_gpu::{Program, Upscaler};
use marchlab_shader::{assemble, AssembleOptions};

#[test]
fn a_float_upload_reads_back_through_the_copy_pass_texel_for_texel() {
    let ctx = marchlab_testgl::context();
    let gl = &ctx.gl;
    let (w, h) = (7, 5);
    let data: Vec<f32> = (0..w * h * 4)
        .map(|i| {
            if i % 4 == 3 {
                1.0
            } else {
                i as f32 * 0.37 - 20.0
            }
        })
        .collect();
    let tex = upload_f32(gl, w, h, &data).expect("upload");
    let target = Target::with(gl, w, h, ColorFormat::Rgba32F, false).expect("target");
    let copy = Upscaler::new(gl).expect("copy pass");
    copy.draw_onto(gl, tex, Some(target.framebuffer()), [w, h]);
    let back = target.read_color_f32(gl);
    // Read back top row first; the upload is bottom row first.
    let row = (w * 4) as usize;
    let flipped: Vec<f32> = back.chunks_exact(row).rev().flatten().copied().collect();
    assert_eq!(flipped, data);
}

#[test]
fn uploads_of_the_wrong_length_are_refused_before_the_driver_sees_them() {
    let ctx = marchlab_testgl::context();
    let gl = &ctx.gl;
    let cases: [(&str, Result<glow::Texture, marchlab_gpu::GlError>); 4] = [
        (
            "rgba ok",
            nearest_texture(gl, "lut", glow::RGBA, (2, 2), &[0; 16]),
        ),
        (
            "rgba short",
            nearest_texture(gl, "lut", glow::RGBA, (2, 2), &[0; 15]),
        ),
        (
            "red ok",
            nearest_texture(gl, "keys", glow::RED, (4, 1), &[0; 4]),
        ),
        (
            "image short",
            rgba8_mipmapped(gl, "img.png", [4, 4], &[0; 60]),
        ),
    ];
    for (name, got) in cases {
        match (name.ends_with("ok"), got) {
            (true, Ok(_)) => {}
            (false, Err(e)) => assert!(e.to_string().contains("bytes given"), "{name}: {e}"),
            (ok, got) => panic!("{name}: want ok {ok}, got {got:?}"),
        }
    }
    assert!(upload_f32(gl, 2, 2, &[0.0; 3]).is_err());
}

#[test]
fn a_driver_error_names_the_users_file_and_line() {
    let ctx = marchlab_testgl::context();
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("broken.glsl");
    let text = "out vec4 o;\nvoid main() {\n    o = vec4(undefinedName, 1.0);\n}\n";
    std::fs::write(&file, text).expect("write");
    let opts = AssembleOptions {
        roots: vec![dir.path().to_path_buf()],
        ..Default::default()
    };
    let assembled = assemble(&file, &opts).expect("assembles");
    let Err(e) = Program::build(&ctx.gl, &assembled, &file) else {
        panic!("the driver compiled an undefined name");
    };
    let first = e.diagnostics.first().expect("a diagnostic");
    assert!(first.file.ends_with("broken.glsl"), "{first}");
    assert_eq!(first.line, 3, "{first}");
    assert!(e.to_string().contains("broken.glsl:3"), "{e}");
}

#[test]
fn a_target_larger_than_the_driver_takes_is_refused_with_both_sizes() {
    let ctx = marchlab_testgl::context();
    let max = marchlab_gpu::max_size(&ctx.gl);
    match Target::new(&ctx.gl, max + 1, 4) {
        Err(TargetError::TooLarge { width, max: m, .. }) => {
            assert_eq!((width, m), (max + 1, max));
        }
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("a {}x4 target was made", max + 1),
    }
    let ok = Target::new(&ctx.gl, 16, 8).expect("a small target");
    assert_eq!((ok.width, ok.height), (16, 8));
}
