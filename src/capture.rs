//! Writing images: PNGs that carry their render parameters as tEXt chunks, so a
//! screenshot can be re-rendered with `render --from-png`.

use std::path::Path;

/// Write an RGBA8 image (top row first) with `(key, value)` text chunks.
pub fn write_png(
    path: &Path,
    width: u32,
    height: u32,
    rgba: &[u8],
    text: &[(String, String)],
) -> anyhow::Result<()> {
    use anyhow::Context;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    }
    let file = std::fs::File::create(path)
        .with_context(|| format!("{}: cannot create the PNG; check the path", path.display()))?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    for (k, v) in text {
        enc.add_itxt_chunk(k.clone(), v.clone())
            .with_context(|| format!("PNG text chunk {k}"))?;
    }
    let mut w = enc
        .write_header()
        .with_context(|| format!("{}: writing PNG header", path.display()))?;
    w.write_image_data(rgba)
        .with_context(|| format!("{}: writing PNG data", path.display()))?;
    w.finish()
        .with_context(|| format!("{}: finishing PNG", path.display()))?;
    Ok(())
}

/// Read the text chunks of a PNG.
pub fn read_png_text(path: &Path) -> anyhow::Result<Vec<(String, String)>> {
    use anyhow::Context;
    let file = std::fs::File::open(path)
        .with_context(|| format!("{}: cannot open the PNG", path.display()))?;
    let dec = png::Decoder::new(std::io::BufReader::new(file));
    let reader = dec
        .read_info()
        .with_context(|| format!("{}: not a readable PNG", path.display()))?;
    let info = reader.info();
    let mut out: Vec<(String, String)> = info
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect();
    for t in &info.utf8_text {
        out.push((t.keyword.clone(), t.get_text().unwrap_or_default()));
    }
    Ok(out)
}
