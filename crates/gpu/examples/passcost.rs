//! What a full-screen pass costs this driver, by kind and format: a constant colour, a
//! texel copy, a bilinear fetch, a scaled (1/8 -> full) linear blit and a same-size blit.
//! `cargo run --release -p marchlab-gpu --example passcost [WxH]`; medians of 15 passes,
//! each waited for, after one that is not counted (the driver compiles a pass's shader at
//! its first use: timing that one made a scaled blit look 3x slower than it is).

use glow::HasContext;
use std::time::Instant;

fn texture(gl: &glow::Context, [w, h]: [i32; 2], internal: u32) -> glow::Texture {
    // SAFETY: a new texture on the current context.
    unsafe {
        let t = gl.create_texture().expect("texture");
        gl.bind_texture(glow::TEXTURE_2D, Some(t));
        gl.tex_storage_2d(glow::TEXTURE_2D, 1, internal, w, h);
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MIN_FILTER,
            glow::LINEAR as i32,
        );
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAG_FILTER,
            glow::LINEAR as i32,
        );
        t
    }
}

fn program(gl: &glow::Context, fragment: &str) -> glow::Program {
    marchlab_gpu::fullscreen_program(gl, fragment, "a measured pass").expect("compiles")
}

/// Median ms of `run` (waited for), after one warm-up.
fn median_ms(gl: &glow::Context, run: &dyn Fn()) -> f64 {
    run();
    // SAFETY: glFinish on the current context.
    unsafe { gl.finish() };
    let mut ms: Vec<f64> = (0..15)
        .map(|_| {
            let t = Instant::now();
            run();
            // SAFETY: as above.
            unsafe { gl.finish() };
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    ms[ms.len() / 2]
}

fn main() {
    let size: Vec<i32> = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "1024x700".into())
        .split('x')
        .filter_map(|v| v.parse().ok())
        .collect();
    let [w, h] = [size[0], size[1]];
    let ctx = marchlab_gpu::HeadlessContext::new().expect("headless GL");
    let gl = &*ctx.gl;
    let shaders = [
        ("constant", "#version 330 core\nout vec4 o; void main() { o = vec4(0.3, 0.2, 0.1, 1.0); }\n"),
        ("texel copy", "#version 330 core\nuniform sampler2D s; out vec4 o; void main() { o = texelFetch(s, ivec2(gl_FragCoord.xy), 0); }\n"),
        ("bilinear", "#version 330 core\nuniform sampler2D s; uniform vec2 r; out vec4 o; void main() { o = texture(s, gl_FragCoord.xy / r * 0.97); }\n"),
    ];
    println!("{w}x{h}, {}", marchlab_gpu::GlInfo::query(gl).renderer);
    println!(
        "| format | {} | scaled blit (1/8 -> full) | same-size blit |",
        shaders.map(|s| s.0).join(" | ")
    );
    println!("|---|---|---|---|---|---|");
    // SAFETY: objects on the current context.
    unsafe {
        let vao = gl.create_vertex_array().expect("vao");
        gl.bind_vertex_array(Some(vao));
        for (name, internal) in [
            ("RGBA8", glow::RGBA8),
            ("RGBA16F", glow::RGBA16F),
            ("RGBA32F", glow::RGBA32F),
        ] {
            let (src, dst) = (texture(gl, [w, h], internal), texture(gl, [w, h], internal));
            let fbo = |t| {
                let f = gl.create_framebuffer().expect("fbo");
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(f));
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::TEXTURE_2D,
                    Some(t),
                    0,
                );
                f
            };
            let (read, draw) = (fbo(src), fbo(dst));
            let mut row = vec![name.to_string()];
            for (_, fragment) in shaders {
                let p = program(gl, fragment);
                let pass = || {
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(draw));
                    gl.viewport(0, 0, w, h);
                    gl.use_program(Some(p));
                    gl.bind_texture(glow::TEXTURE_2D, Some(src));
                    gl.uniform_2_f32(gl.get_uniform_location(p, "r").as_ref(), w as f32, h as f32);
                    gl.draw_arrays(glow::TRIANGLES, 0, 3);
                };
                row.push(format!("{:.2} ms", median_ms(gl, &pass)));
                gl.delete_program(p);
            }
            for (sw, sh) in [(w / 8, h / 8), (w, h)] {
                let blit = || {
                    gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(read));
                    gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(draw));
                    gl.blit_framebuffer(
                        0,
                        0,
                        sw,
                        sh,
                        0,
                        0,
                        w,
                        h,
                        glow::COLOR_BUFFER_BIT,
                        glow::LINEAR,
                    );
                };
                row.push(format!("{:.2} ms", median_ms(gl, &blit)));
            }
            println!("| {} |", row.join(" | "));
        }
    }
}
