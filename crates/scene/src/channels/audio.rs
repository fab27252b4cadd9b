//! Music channels, GL-free: Shadertoy's 512x2 audio texture computed on the CPU from a music
//! file (WAV, MP3, OGG Vorbis, FLAC; see `audio_decode`) as it plays — row 0 the spectrum (a Blackman-windowed 1024-point FFT of the samples up
//! to the playback time, each of the 512 bins in dB mapped from [-100, -30] to 0..255, as
//! WebAudio's analyser gives it, without its smoothing over frames), row 1 the waveform (the
//! 512 samples up to the playback time, -1..1 as 0..255).

use std::path::{Path, PathBuf};

use rustfft::num_complex::Complex;

/// Width of the audio texture (spectrum bins and waveform samples).
pub const WIDTH: usize = 512;

/// Samples an FFT reads.
pub const FFT_SIZE: usize = 1024;

/// A sound in memory: mono samples in -1..1 at `rate` Hz.
#[derive(Clone, Debug, PartialEq)]
pub struct Audio {
    /// Samples per second.
    pub rate: u32,
    /// The channels mixed to one.
    pub samples: Vec<f32>,
}

/// Why an audio file cannot be used; each names the file and what to do.
#[derive(Debug, thiserror::Error)]
#[error("{}: error: cannot read the music: {cause}; give a WAV, MP3, OGG Vorbis or FLAC file", file.display())]
pub struct AudioError {
    /// The file.
    pub file: PathBuf,
    /// The decoder's message.
    pub cause: String,
}

impl marchlab_shader::Located for AudioError {
    fn is_located(&self) -> bool {
        true
    }
}

impl Audio {
    /// A WAV, MP3, OGG Vorbis or FLAC file, its channels mixed.
    pub fn read(file: &Path) -> Result<Self, AudioError> {
        let (rate, samples) = super::audio_decode::decode(file).map_err(|cause| AudioError {
            file: file.to_path_buf(),
            cause,
        })?;
        Ok(Self { rate, samples })
    }

    /// The generated signal that stands in for Shadertoy's music with `--noise`: a bass
    /// beat twice a second and a slowly moving chord, `seconds` long at 44 100 Hz.
    pub fn generated(seconds: f64) -> Self {
        let rate = 44_100u32;
        let n = (seconds * f64::from(rate)) as usize;
        let samples = (0..n)
            .map(|i| {
                let t = i as f64 / f64::from(rate);
                let beat =
                    (-(t * 2.0).fract() * 12.0).exp() * (std::f64::consts::TAU * 55.0 * t).sin();
                let chord: f64 = [220.0, 277.18, 329.63]
                    .iter()
                    .map(|f| (std::f64::consts::TAU * f * (1.0 + 0.01 * (0.2 * t).sin()) * t).sin())
                    .sum();
                (0.5 * beat + 0.12 * chord) as f32
            })
            .collect();
        Self { rate, samples }
    }

    /// The sample index playing at `time` (the sound loops, as Shadertoy's does).
    fn index_at(&self, time: f64) -> usize {
        let n = self.samples.len().max(1);
        ((time.max(0.0) * f64::from(self.rate)) as usize) % n
    }

    /// The `len` samples up to the one playing at `time` (zeros before the start).
    fn window(&self, time: f64, len: usize) -> Vec<f32> {
        let end = self.index_at(time) as isize;
        (0..len as isize)
            .map(|k| {
                let i = end - len as isize + 1 + k;
                if i >= 0 {
                    self.samples.get(i as usize).copied().unwrap_or(0.0)
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// The audio texture at `time`: 512 bytes of spectrum, then 512 of waveform.
    pub fn texture(&self, time: f64) -> Vec<u8> {
        texture_of(&self.window(time, FFT_SIZE))
    }
}

/// The Blackman-windowed FFT of the last [`FFT_SIZE`] samples `x` (unnormalised).
pub fn spectrum(x: &[f32]) -> Vec<Complex<f32>> {
    let n = FFT_SIZE as f64;
    let start = x.len().saturating_sub(FFT_SIZE);
    let mut buf: Vec<Complex<f32>> = (0..FFT_SIZE)
        .map(|i| {
            let v = x.get(start + i).copied().unwrap_or(0.0);
            let a = std::f64::consts::TAU * i as f64 / n;
            let w = 0.42 - 0.5 * a.cos() + 0.08 * (2.0 * a).cos();
            Complex::new((f64::from(v) * w) as f32, 0.0)
        })
        .collect();
    fft().process(&mut buf);
    buf
}

/// Shadertoy's audio texture of the last [`FFT_SIZE`] samples `x` (a music file's up to its
/// playback time, or the sound in's latest): 512 bytes of spectrum, then the last 512
/// samples as waveform.
pub fn texture_of(x: &[f32]) -> Vec<u8> {
    texture_from(&spectrum(x), x)
}

/// [`texture_of`] from the [`spectrum`] of `x` already computed (one FFT a frame).
pub fn texture_from(bins: &[Complex<f32>], x: &[f32]) -> Vec<u8> {
    let n = FFT_SIZE as f64;
    let spectrum = bins[..WIDTH].iter().map(|c| {
        let mag = f64::from(c.norm()) / n;
        let db = 20.0 * mag.max(1e-12).log10();
        (255.0 * (db + 100.0) / 70.0).clamp(0.0, 255.0) as u8
    });
    let wave = (0..WIDTH).map(|i| {
        let k = (x.len() + i).checked_sub(WIDTH);
        wave_byte(k.and_then(|k| x.get(k)).copied().unwrap_or(0.0))
    });
    spectrum.chain(wave).collect()
}

/// The 1024-point FFT, planned once (the texture is computed every frame that plays).
fn fft() -> &'static std::sync::Arc<dyn rustfft::Fft<f32>> {
    static FFT: std::sync::OnceLock<std::sync::Arc<dyn rustfft::Fft<f32>>> =
        std::sync::OnceLock::new();
    FFT.get_or_init(|| rustfft::FftPlanner::new().plan_fft_forward(FFT_SIZE))
}

/// A waveform sample as the texture holds it: -1..1 as 0..255.
pub fn wave_byte(v: f32) -> u8 {
    ((f64::from(v) + 1.0) * 127.5).clamp(0.0, 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tone_peaks_in_its_bin_and_the_waveform_is_the_samples_up_to_now() {
        let rate = 44_100;
        let tone = Audio {
            rate,
            samples: (0..rate as usize)
                // Quiet enough that no bin saturates at -30 dB: the peak is one bin.
                .map(|i| {
                    0.02 * (std::f64::consts::TAU * 1000.0 * i as f64 / f64::from(rate)).sin()
                        as f32
                })
                .collect(),
        };
        let tex = tone.texture(0.5);
        let peak = (0..WIDTH).max_by_key(|&k| tex[k]).expect("a bin");
        let want = (1000.0 * FFT_SIZE as f64 / f64::from(rate)).round() as usize;
        assert!(peak.abs_diff(want) <= 1, "peak bin {peak}, 1 kHz is {want}");
        let now = tone.index_at(0.5);
        assert_eq!(tex[WIDTH + WIDTH - 1], wave_byte(tone.samples[now]));
        assert_eq!(tex[WIDTH], wave_byte(tone.samples[now - WIDTH + 1]));
        assert_eq!(
            Audio::generated(1.0),
            Audio::generated(1.0),
            "the stand-in is fixed"
        );
    }
}
