use super::*;

const RATE: f64 = 44_100.0;

fn sines(parts: &[(f64, f64)], n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| {
            let t = i as f64 / RATE;
            parts
                .iter()
                .map(|(hz, amp)| amp * (std::f64::consts::TAU * hz * t).sin())
                .sum::<f64>() as f32
        })
        .collect()
}

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1e-9)
}

#[test]
fn a_sines_band_holds_its_rms_and_other_bands_hold_nothing() {
    // The reference: a sine of amplitude A has RMS A/√2, all of it at its frequency.
    let x = sines(&[(100.0, 0.3), (3000.0, 0.2)], 4096);
    let a = Analysis::of(&x, RATE);
    let (low, high) = (a.band(40.0, 200.0), a.band(2000.0, 4000.0));
    assert!(close(low, 0.3 / 2f64.sqrt(), 0.03), "{low}");
    assert!(close(high, 0.2 / 2f64.sqrt(), 0.03), "{high}");
    assert!(a.band(500.0, 1500.0) < 0.002, "{}", a.band(500.0, 1500.0));
    let total = (0.3f64.powi(2) / 2.0 + 0.2f64.powi(2) / 2.0).sqrt();
    assert!(close(a.level, total, 0.03), "{}", a.level);
    assert!(close(a.band(0.0, RATE / 2.0), total, 0.03));
}

#[test]
fn a_1khz_tone_peaks_in_its_bin_of_the_mic_texture() {
    let a = Analysis::of(&sines(&[(1000.0, 0.5)], 2048), RATE);
    let bin = (1000.0 * FFT_SIZE as f64 / RATE).round() as usize;
    let peak = (0..WIDTH).max_by_key(|i| a.texture[*i]).unwrap();
    assert!(
        peak.abs_diff(bin) <= 1,
        "peak in bin {peak}, 1 kHz is bin {bin}"
    );
    assert!(close(a.peak_hz, 1000.0, 0.03), "{}", a.peak_hz);
    // Row 2 is the waveform: the last 512 samples, -1..1 as 0..255.
    let last = *sines(&[(1000.0, 0.5)], 2048).last().unwrap();
    assert_eq!(
        a.texture[2 * WIDTH - 1],
        marchlab_scene::channels::audio::wave_byte(last)
    );
}

#[test]
fn silence_is_silence() {
    let a = Analysis::silence(RATE);
    assert_eq!(a.level, 0.0);
    assert!(a.texture[..WIDTH].iter().all(|b| *b == 0));
    assert!(a.texture[WIDTH..].iter().all(|b| *b == 127));
    assert_eq!(a.band(40.0, 120.0), 0.0);
}

#[test]
fn an_envelope_rises_with_its_attack_and_falls_with_its_release() {
    let mut e = Envelope::default();
    e.step(1.0, 0.1, 0.1, 1.0);
    assert!(close(e.value, 1.0 - (-1.0f64).exp(), 1e-12));
    e.value = 1.0;
    e.step(0.0, 1.0, 0.1, 1.0);
    assert!(close(e.value, (-1.0f64).exp(), 1e-12));
    // In steps or at once: the same curve.
    let mut a = Envelope::default();
    for _ in 0..10 {
        a.step(1.0, 0.01, 0.1, 1.0);
    }
    let mut b = Envelope::default();
    b.step(1.0, 0.1, 0.1, 1.0);
    assert!(close(a.value, b.value, 1e-12));
    // No attack: at once.
    assert_eq!(Envelope::default().step(0.7, 0.016, 0.0, 1.0), 0.7);
}

#[test]
fn a_kick_after_quiet_is_a_beat_and_a_steady_tone_is_not_one_every_frame() {
    let mut d = BeatDetector::default();
    let quiet = Analysis::of(&sines(&[(60.0, 0.001)], 1024), RATE);
    let kick = Analysis::of(&sines(&[(60.0, 0.6)], 1024), RATE);
    for _ in 0..30 {
        assert!(!d.step(&quiet, 1.0 / 60.0));
    }
    assert!(d.step(&kick, 1.0 / 60.0), "the kick");
    let steady: usize = (0..120).filter(|_| d.step(&kick, 1.0 / 60.0)).count();
    assert!(steady < 5, "a held low note counted {steady} times in 2 s");
    let hiss = Analysis::of(&sines(&[(3000.0, 0.5)], 1024), RATE);
    let mut d = BeatDetector::default();
    assert!(
        !(0..60).any(|_| d.step(&hiss, 1.0 / 60.0)),
        "no low end, no beat"
    );
}

#[test]
fn followers_smooth_each_audio_uniform_with_its_own_times() {
    let src = "uniform float uKick; // @audio(band, 40, 120, attack=0, release=0.5)\n\
               uniform float uLevel; // @audio(level)\n\
               uniform float uBlend = 0.5; // @slider(0, 1)\n";
    let specs = marchlab_shader::parse_uniforms(src, &marchlab_shader::SourceMap::new()).0;
    let mut f = Followers::default();
    let loud = Analysis::of(&sines(&[(80.0, 0.5)], 1024), RATE);
    let v = f.step(&specs, &loud, 1.0 / 60.0);
    assert_eq!(v.len(), 2, "only the @audio uniforms: {v:?}");
    let kick = v[0].1;
    assert!(
        close(kick, loud.band(40.0, 120.0), 1e-12),
        "no attack: at once"
    );
    assert!(
        v[1].1 < loud.level * 0.9,
        "level rises over its 10 ms attack"
    );
    let quiet = Analysis::silence(RATE);
    let after = f.step(&specs, &quiet, 0.5)[0].1;
    assert!(close(after, kick * (-1.0f64).exp(), 1e-9), "{after}");
}

#[test]
fn an_integrated_band_sums_its_value_over_seconds_and_never_falls() {
    let src = "uniform float uSpin; // @audio(band, 40, 120, attack=0, release=0, integrate)\n";
    let specs = marchlab_shader::parse_uniforms(src, &marchlab_shader::SourceMap::new()).0;
    let mut f = Followers::default();
    let loud = Analysis::of(&sines(&[(80.0, 0.5)], 1024), RATE);
    let band = loud.band(40.0, 120.0);
    let mut last = 0.0;
    for _ in 0..30 {
        last = f.step(&specs, &loud, 1.0 / 60.0)[0].1;
    }
    // Half a second of the band's value.
    assert!(close(last, band * 0.5, 1e-9), "{last} vs {}", band * 0.5);
    let quiet = Analysis::silence(RATE);
    let held = f.step(&specs, &quiet, 1.0)[0].1;
    assert!(close(held, last, 1e-12), "silence adds nothing: {held}");
}
