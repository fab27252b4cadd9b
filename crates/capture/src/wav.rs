//! WAV files from rendered sound: 16-bit PCM stereo (hound), staged and renamed into place
//! like every other file marchlab writes. Values outside [-1, 1] clip; NaN and Inf are 0.

use std::path::Path;

use anyhow::{Context, Result};

/// Write `samples` (left, right) at `rate` to `path`.
pub fn write_wav(path: &Path, rate: u32, samples: &[[f32; 2]]) -> Result<()> {
    let spec = hound::WavSpec {
        channels: 2,
        sample_rate: rate,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut bytes = std::io::Cursor::new(Vec::new());
    let what = || format!("{}: cannot encode the WAV", path.display());
    {
        let mut w = hound::WavWriter::new(&mut bytes, spec).with_context(what)?;
        for v in samples.iter().flatten() {
            w.write_sample(marchlab_scene::dialects::shadertoy::sound::pcm16(*v))
                .with_context(what)?;
        }
        w.finalize().with_context(what)?;
    }
    marchlab_output::write(path, bytes.get_ref())?;
    Ok(())
}
