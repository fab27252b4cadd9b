//! GL-free decisions of the render passes: the subpixel jitter of each sample and when
//! progressive refinement restarts, continues or is done (then the window idles); the
//! scale that holds the frame budget while the image changes is [`crate::scale`].

use std::time::{Duration, Instant};

/// Subpixel offset of sample `index` in pixels, in [-0.5, 0.5)²: sample 0 is the pixel
/// centre (so one sample is today's image), then the R2 low-discrepancy sequence
/// (Roberts 2018), deterministic for a given index.
pub fn jitter(index: u32) -> [f32; 2] {
    if index == 0 {
        return [0.0, 0.0];
    }
    // The plastic number's R2 constants, in f64 so the sequence is exact enough far out.
    const A1: f64 = 0.754_877_666_246_692_8;
    const A2: f64 = 0.569_840_290_998_053_2;
    let n = f64::from(index);
    let x = (0.5 + A1 * n).fract();
    let y = (0.5 + A2 * n).fract();
    [(x - 0.5) as f32, (y - 0.5) as f32]
}

pub use crate::scale::{ScaleController, MIN_SCALE};

/// What the next frame should be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FramePlan {
    /// The image is changing: one sample at the scale controller's scale.
    Changing,
    /// Still: add sample number `index` (0-based) at full resolution.
    Refine {
        /// Sample index (0 restarts the accumulation).
        index: u32,
    },
    /// Converged: nothing to draw; the window may idle.
    Done,
}

/// Progressive refinement's bookkeeping.
#[derive(Clone, Debug)]
pub struct Refinement {
    /// Samples to stop at.
    pub max_samples: u32,
    key: Option<u64>,
    changed_at: Option<Instant>,
    samples: u32,
    started: Option<Instant>,
    converged_after: Option<Duration>,
}

/// How long an image must stay unchanged before refinement starts (camera keys repeat,
/// sliders drag in small steps: a frame or two without change is not "stopped").
pub const SETTLE: Duration = Duration::from_millis(120);

impl Refinement {
    /// Stop at `max_samples` (at least 1).
    pub fn new(max_samples: u32) -> Self {
        Self {
            max_samples: max_samples.max(1),
            key: None,
            changed_at: None,
            samples: 0,
            started: None,
            converged_after: None,
        }
    }

    /// Plan the frame for an image described by `key` (everything that changes the image:
    /// camera, values, program, view, size, and time when the program reads it).
    pub fn plan(&mut self, key: u64, now: Instant) -> FramePlan {
        if self.key != Some(key) {
            self.key = Some(key);
            self.changed_at = Some(now);
            self.samples = 0;
            self.started = None;
            self.converged_after = None;
        }
        if self
            .changed_at
            .is_some_and(|t| now.duration_since(t) < SETTLE)
        {
            return FramePlan::Changing;
        }
        if self.samples >= self.max_samples {
            return FramePlan::Done;
        }
        if self.samples == 0 && self.started.is_none() {
            // Refinement time counts from the start of the first sample's frame.
            self.started = Some(now);
        }
        FramePlan::Refine {
            index: self.samples,
        }
    }

    /// The planned refine frame was drawn.
    pub fn drew_sample(&mut self, now: Instant) {
        self.samples += 1;
        if self.samples >= self.max_samples {
            self.converged_after = self.started.map(|s| now.duration_since(s));
        }
    }

    /// Samples in the image now (0 while changing).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Converged: how long refinement took from its first sample.
    pub fn converged(&self) -> Option<Duration> {
        self.converged_after
    }

    /// Forget the image (a reload, a resize): the next plan restarts.
    pub fn restart(&mut self) {
        self.key = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jitter_is_deterministic_centred_first_and_spread() {
        assert_eq!(jitter(0), [0.0, 0.0]);
        // R2 from its definition: steps of 1/g and 1/g² for the plastic number g.
        let g = 1.324_717_957_244_746_f64;
        let r2 = |n: f64| {
            [
                ((0.5 + n / g).fract() - 0.5) as f32,
                ((0.5 + n / (g * g)).fract() - 0.5) as f32,
            ]
        };
        for n in [1u32, 7, 1000] {
            let (got, want) = (jitter(n), r2(f64::from(n)));
            assert!(
                (got[0] - want[0]).abs() < 1e-6 && (got[1] - want[1]).abs() < 1e-6,
                "{n}: {got:?} vs {want:?}"
            );
        }
        let pts: Vec<[f32; 2]> = (0..16).map(jitter).collect();
        for p in &pts {
            assert!(p.iter().all(|v| (-0.5..0.5).contains(v)), "{p:?}");
        }
        // Low discrepancy: every quadrant of the pixel gets some of 16 samples.
        for (qx, qy) in [(false, false), (false, true), (true, false), (true, true)] {
            let n = pts
                .iter()
                .filter(|p| (p[0] >= 0.0) == qx && (p[1] >= 0.0) == qy)
                .count();
            assert!((2..=6).contains(&n), "quadrant {qx} {qy}: {n}");
        }
    }

    #[test]
    fn refinement_restarts_on_change_and_stops_at_n() {
        let t0 = Instant::now();
        let at = |ms: u64| t0 + Duration::from_millis(ms);
        let mut r = Refinement::new(3);
        assert_eq!(r.plan(1, at(0)), FramePlan::Changing);
        assert_eq!(r.plan(1, at(200)), FramePlan::Refine { index: 0 });
        r.drew_sample(at(200));
        assert_eq!(r.plan(1, at(250)), FramePlan::Refine { index: 1 });
        r.drew_sample(at(250));
        assert_eq!(r.plan(2, at(300)), FramePlan::Changing, "changed");
        assert_eq!(r.samples(), 0);
        for (i, ms) in [(0, 500), (1, 520), (2, 540)] {
            assert_eq!(r.plan(2, at(ms)), FramePlan::Refine { index: i });
            r.drew_sample(at(ms));
        }
        assert_eq!(r.plan(2, at(600)), FramePlan::Done);
        assert_eq!(r.converged(), Some(Duration::from_millis(40)));
        r.restart();
        assert_eq!(r.plan(2, at(700)), FramePlan::Changing);
    }
}
