//! Generates the textures the presets use (`presets/textures/*.png`), so nothing shipped is
//! downloaded: `cargo run --release --example make_textures`.

use image::{Rgba, RgbaImage};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/textures");
    std::fs::create_dir_all(&dir)?;
    phone_screen().save(dir.join("phone_screen.png"))?;
    println!("wrote {}", dir.join("phone_screen.png").display());
    Ok(())
}

/// A phone home screen: gradient wallpaper, status bar, a 4x6 grid of rounded app icons.
fn phone_screen() -> RgbaImage {
    let (w, h) = (256u32, 512u32);
    let mut img = RgbaImage::new(w, h);
    for (x, y, px) in img.enumerate_pixels_mut() {
        let t = y as f32 / h as f32;
        let s = x as f32 / w as f32;
        let r = 40.0 + 120.0 * t + 30.0 * s;
        let g = 60.0 + 40.0 * (1.0 - t);
        let b = 160.0 + 80.0 * (1.0 - t);
        *px = Rgba([r as u8, g as u8, b.min(255.0) as u8, 255]);
    }
    // Status bar.
    for y in 0..22 {
        for x in 0..w {
            img.put_pixel(x, y, Rgba([20, 20, 30, 255]));
        }
    }
    for x in 200..236 {
        for y in 7..15 {
            img.put_pixel(x, y, Rgba([230, 230, 230, 255]));
        }
    }
    // Icons.
    let (cols, rows, size, gap) = (4u32, 6u32, 44u32, 16u32);
    let x0 = (w - cols * size - (cols - 1) * gap) / 2;
    for row in 0..rows {
        for col in 0..cols {
            let hue = (row * cols + col) as f32 / (rows * cols) as f32;
            let color = hsv(hue, 0.7, 0.95);
            let (ox, oy) = (x0 + col * (size + gap), 50 + row * (size + 26));
            for y in 0..size {
                for x in 0..size {
                    let (dx, dy) = (corner_dist(x, size), corner_dist(y, size));
                    if dx * dx + dy * dy <= 100.0 {
                        img.put_pixel(ox + x, oy + y, color);
                    }
                }
            }
        }
    }
    img
}

/// Distance into the rounded corner region (radius 10), 0 outside it.
fn corner_dist(v: u32, size: u32) -> f32 {
    let v = v as f32;
    let r = 10.0;
    if v < r {
        r - v
    } else if v > size as f32 - 1.0 - r {
        v - (size as f32 - 1.0 - r)
    } else {
        0.0
    }
}

fn hsv(h: f32, s: f32, v: f32) -> Rgba<u8> {
    let i = (h * 6.0).floor();
    let f = h * 6.0 - i;
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - f * s), v * (1.0 - (1.0 - f) * s));
    let (r, g, b) = match i as i32 % 6 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    Rgba([(r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8, 255])
}
