//! Order statistics for timings (GL-free).

/// Summary of frame times in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    /// Fastest frame.
    pub min_ms: f64,
    /// Median frame.
    pub median_ms: f64,
    /// Mean frame.
    pub mean_ms: f64,
    /// 95th-percentile frame time: the thesis's "lowest FPS excluding anomalies" is
    /// 1000 / this (the slowest 5 % count as anomalies).
    pub p95_ms: f64,
    /// Slowest frame.
    pub max_ms: f64,
}

/// Percentile `q` in 0..=1 by linear interpolation; NaN for no samples.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let pos = q.clamp(0.0, 1.0) * (n - 1) as f64;
            let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
            sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
        }
    }
}

impl Summary {
    /// Summarise samples (order does not matter).
    pub fn of(samples: &[f64]) -> Self {
        let mut s = samples.to_vec();
        s.sort_by(f64::total_cmp);
        Self {
            min_ms: s.first().copied().unwrap_or(f64::NAN),
            median_ms: percentile(&s, 0.5),
            mean_ms: s.iter().sum::<f64>() / s.len().max(1) as f64,
            p95_ms: percentile(&s, 0.95),
            max_ms: s.last().copied().unwrap_or(f64::NAN),
        }
    }

    /// FPS at the median frame.
    pub fn fps_median(&self) -> f64 {
        1000.0 / self.median_ms
    }

    /// The thesis's lowest FPS excluding anomalies: FPS at the 95th-percentile frame time.
    pub fn fps_low(&self) -> f64 {
        1000.0 / self.p95_ms
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_table() {
        let cases: &[(&[f64], f64, f64, f64)] = &[
            (&[5.0], 5.0, 5.0, 5.0),
            (&[3.0, 1.0, 2.0], 1.0, 2.0, 2.0),
            (&[1.0, 2.0, 3.0, 4.0], 1.0, 2.5, 2.5),
        ];
        for (samples, min, median, mean) in cases {
            let s = Summary::of(samples);
            assert_eq!(
                (s.min_ms, s.median_ms, s.mean_ms),
                (*min, *median, *mean),
                "{samples:?}"
            );
        }
        let many: Vec<f64> = (1..=101).map(f64::from).collect();
        let s = Summary::of(&many);
        assert!((s.p95_ms - 96.0).abs() < 1e-9);
        assert!((s.fps_low() - 1000.0 / 96.0).abs() < 1e-9);
    }
}
