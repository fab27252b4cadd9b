//! The sound in as ISF's `audio` and `audioFFT` inputs see it: one row of RGBA texels,
//! grey (r = g = b): the latest samples as a waveform (0.5 is silence, 0 and 1 full scale) or
//! the spectrum across 0..Nyquist in as many bins as the input has columns (Shadertoy's
//! dB scale: 0 at -100 dB, 1 at -30 dB, from the same FFT).

use super::analysis::Analysis;

/// `width` texels of `samples` (the latest, oldest first) or of `a`'s spectrum.
pub fn texels(samples: &[f32], a: &Analysis, fft: bool, width: usize) -> Vec<u8> {
    let grey = |v: u8| [v, v, v, 255];
    if fft {
        // The 512 spectrum bytes of Shadertoy's texture, averaged into `width` columns.
        let spectrum = &a.texture[..a.texture.len().min(512)];
        let n = spectrum.len().max(1);
        (0..width)
            .flat_map(|i| {
                let (lo, hi) = (i * n / width, ((i + 1) * n / width).max(i * n / width + 1));
                let part = &spectrum[lo.min(n - 1)..hi.min(n)];
                let mean =
                    part.iter().map(|b| u32::from(*b)).sum::<u32>() / part.len().max(1) as u32;
                grey(mean as u8)
            })
            .collect()
    } else {
        let start = samples.len().saturating_sub(width);
        let latest = &samples[start..];
        let pad = width - latest.len();
        std::iter::repeat_n(0.0, pad)
            .chain(latest.iter().copied())
            .flat_map(|s| grey(((s.clamp(-1.0, 1.0) * 0.5 + 0.5) * 255.0).round() as u8))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tone_lights_its_bin_and_draws_its_wave() {
        let rate = 44_100.0;
        let tone: Vec<f32> = (0..4096)
            .map(|i| (0.5 * (std::f64::consts::TAU * 1000.0 * f64::from(i) / rate).sin()) as f32)
            .collect();
        let a = Analysis::of(&tone, rate);
        let fft = texels(&tone, &a, true, 512);
        assert_eq!(fft.len(), 512 * 4);
        // 1 kHz is bin 23 of 512 (43 Hz a bin).
        let peak = (0..512).max_by_key(|i| fft[i * 4]).unwrap();
        assert!((22..=24).contains(&peak), "{peak}");
        assert!(
            fft[peak * 4] > 200 && fft[400 * 4] < 60,
            "{} {}",
            fft[peak * 4],
            fft[400 * 4]
        );
        // Fewer columns average the bins: 1 kHz falls in column 2 of 64.
        let coarse = texels(&tone, &a, true, 64);
        assert_eq!((0..64).max_by_key(|i| coarse[i * 4]), Some(2));
        let wave = texels(&tone, &a, false, 256);
        let (lo, hi) = wave
            .chunks(4)
            .fold((255, 0), |(lo, hi), t| (lo.min(t[0]), hi.max(t[0])));
        assert!(lo <= 65 && hi >= 190, "{lo} {hi}");
        let silent = texels(&[], &Analysis::silence(rate), false, 8);
        assert!(silent.chunks(4).all(|t| t == [128, 128, 128, 255]));
    }
}
