//! The sound in, analysed once a frame from its latest samples: Shadertoy's 512x2 audio
//! texture (the `mic` channel's layout, as a music channel fills it), the level, band
//! energies and a beat, and the smoothing `@audio(…, attack=, release=)` asks for.

use marchlab_scene::channels::audio::{spectrum, texture_from, FFT_SIZE, WIDTH};
use marchlab_shader::{AudioFeature, UniformSpec, Widget};

/// One frame's view of the sound.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Shadertoy's audio texture: 512 bytes of spectrum, then 512 of waveform.
    pub texture: Vec<u8>,
    /// Power per bin (0..512), scaled so a band's sum is its mean square.
    pub power: Vec<f64>,
    /// RMS of the window (a full-scale sine: 0.707).
    pub level: f64,
    /// The frequency of the strongest bin, Hz.
    pub peak_hz: f64,
    /// Samples per second.
    pub rate: f64,
}

impl Analysis {
    /// The last [`FFT_SIZE`] samples of `x` at `rate` Hz (fewer: zeros before them).
    pub fn of(x: &[f32], rate: f64) -> Self {
        let start = x.len().saturating_sub(FFT_SIZE);
        let window = &x[start..];
        let bins = spectrum(window);
        // Parseval with the Blackman window: a bin's share of the mean square is
        // 2|X|² / (N Σw²) (the factor 2 folds in the negative frequencies).
        let n = FFT_SIZE as f64;
        let sum_w2 = blackman_sum_of_squares();
        let power: Vec<f64> = bins[..WIDTH]
            .iter()
            .map(|c| 2.0 * f64::from(c.norm_sqr()) / (n * sum_w2))
            .collect();
        let level = (window.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>() / n).sqrt();
        let peak = power
            .iter()
            .enumerate()
            .skip(1)
            .fold(
                (0, 0.0),
                |best, (i, p)| if *p > best.1 { (i, *p) } else { best },
            );
        Self {
            texture: texture_from(&bins, x),
            power,
            level,
            peak_hz: peak.0 as f64 * rate / n,
            rate,
        }
    }

    /// Silence: what the channel reads with no device.
    pub fn silence(rate: f64) -> Self {
        Self::of(&[], rate)
    }

    /// The RMS of the part of the sound between `low` and `high` Hz.
    pub fn band(&self, low: f64, high: f64) -> f64 {
        let hz_per_bin = self.rate / FFT_SIZE as f64;
        let sum: f64 = self
            .power
            .iter()
            .enumerate()
            .filter(|(i, _)| {
                let f = *i as f64 * hz_per_bin;
                f >= low && f <= high
            })
            .map(|(_, p)| p)
            .sum();
        sum.sqrt()
    }
}

/// Σw² of the 1024-point Blackman window, computed once.
fn blackman_sum_of_squares() -> f64 {
    static SUM: std::sync::OnceLock<f64> = std::sync::OnceLock::new();
    *SUM.get_or_init(|| {
        let n = FFT_SIZE as f64;
        (0..FFT_SIZE)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n;
                (0.42 - 0.5 * a.cos() + 0.08 * (2.0 * a).cos()).powi(2)
            })
            .sum()
    })
}

/// A value that rises with `attack` and falls with `release` (time constants, seconds).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Envelope {
    /// The smoothed value.
    pub value: f64,
}

impl Envelope {
    /// Follow `x` for `dt` seconds.
    pub fn step(&mut self, x: f64, dt: f64, attack: f64, release: f64) -> f64 {
        let tau = if x > self.value { attack } else { release };
        let k = if tau <= 0.0 {
            1.0
        } else {
            1.0 - (-dt.max(0.0) / tau).exp()
        };
        self.value += (x - self.value) * k;
        self.value
    }
}

/// Onsets of the low end: the 40–150 Hz energy jumping above its recent mean.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BeatDetector {
    mean: f64,
    /// An onset has been counted and the low end has not yet fallen back under the
    /// threshold: a held note is one beat, not one a frame.
    holding: bool,
}

/// A low end this far above its recent mean is an onset.
const ONSET_RATIO: f64 = 1.6;
/// Below this RMS nothing counts as an onset (silence, hiss).
const ONSET_FLOOR: f64 = 0.01;

impl BeatDetector {
    /// Whether this frame is an onset (its low end `dt` seconds after the last frame).
    pub fn step(&mut self, a: &Analysis, dt: f64) -> bool {
        let low = a.band(40.0, 150.0);
        let above = low > ONSET_FLOOR && low > ONSET_RATIO * self.mean;
        let onset = above && !self.holding;
        self.holding = above;
        // The mean over about half a second.
        let k = 1.0 - (-dt.max(0.0) / 0.5).exp();
        self.mean += (low - self.mean) * k;
        onset
    }
}

/// The `@audio` uniforms' smoothed values, frame by frame.
#[derive(Clone, Debug, Default)]
pub struct Followers {
    envelopes: std::collections::BTreeMap<String, Envelope>,
    /// Running sums of the `integrate` ones.
    sums: std::collections::BTreeMap<String, f64>,
    beat: BeatDetector,
}

impl Followers {
    /// Each `@audio` uniform of `specs` after this frame (`dt` seconds since the last).
    pub fn step(&mut self, specs: &[UniformSpec], a: &Analysis, dt: f64) -> Vec<(String, f64)> {
        let onset = self.beat.step(a, dt);
        let mut out = Vec::new();
        for s in specs {
            let Widget::Audio(b) = s.widget else { continue };
            let raw = match b.feature {
                AudioFeature::Level => a.level,
                AudioFeature::Band { low_hz, high_hz } => a.band(low_hz, high_hz),
                AudioFeature::Beat => f64::from(u8::from(onset)),
            };
            let e = self.envelopes.entry(s.name.clone()).or_default();
            // A beat jumps to 1 and decays with the release.
            let attack = if b.feature == AudioFeature::Beat {
                0.0
            } else {
                b.attack_s
            };
            let value = e.step(raw, dt, attack, b.release_s);
            if b.integrate {
                let sum = self.sums.entry(s.name.clone()).or_default();
                *sum += value * dt.max(0.0);
                out.push((s.name.clone(), *sum));
            } else {
                out.push((s.name.clone(), value));
            }
        }
        let kept = |name: &String| specs.iter().any(|s| &s.name == name);
        self.envelopes.retain(|name, _| kept(name));
        self.sums.retain(|name, _| kept(name));
        out
    }
}

#[cfg(test)]
#[path = "analysis_tests.rs"]
mod tests;
