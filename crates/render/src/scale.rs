//! The scale a changing frame's scene passes are drawn at, picked from recent frame times
//! so frames hold the budget: a ceiling, not a target (a performer's event waits for the
//! frame in progress, so a frame over the budget is latency as well as a dropped frame).

/// Smallest scale per axis the controller goes down to.
pub const MIN_SCALE: f64 = 0.125;

/// How many mean deviations above the average a frame's scene cost is planned at: for
/// normally spread frame times, 2 mean deviations (1.6 standard deviations) leave about one
/// frame in 20 over.
const HEADROOM: f64 = 2.0;

/// Picks the scene pass's scale from recent frame times so frames fit `budget_ms`.
/// A frame is the scene pass, whose cost is proportional to its pixels (scale²), plus a
/// fixed overhead (upscale, overlay, present); exponential averages of both smooth noise.
/// The scene is planned at its average cost plus [`HEADROOM`] times its spread (the mean
/// relative deviation of a frame from the average), so most frames, not the average one,
/// fit; the scale changes only when the planned frame leaves the budget or has room to
/// spare (hysteresis), in steps of 1/16.
#[derive(Clone, Debug)]
pub struct ScaleController {
    /// Frame budget; 0 means always full resolution.
    pub budget_ms: f64,
    scale: f64,
    full_ms: Option<f64>,
    /// The scene's full-resolution cost, frame to frame, relative to its average.
    scene_spread: Spread,
    overhead_ms: f64,
    /// The overhead, frame to frame, in ms.
    overhead_spread: Spread,
    pinned: Option<f64>,
}

/// How much a figure moves from one frame to the next: the mean of its steps (over a `per`
/// that makes them comparable, capped at `cap` so one hitch widens the margin for a while
/// without taking the scale to the floor), as mean deviations. Steps, not deviations from an
/// average, so a new level (a change of scene, which the average follows) counts once, not
/// until the average has caught up; two independent frames differ by √2 mean deviations.
#[derive(Clone, Debug, Default)]
struct Spread {
    last: Option<f64>,
    mean: f64,
}

impl Spread {
    fn record(&mut self, value: f64, per: f64, cap: f64) {
        if let Some(last) = self.last {
            let step = ((value - last) / per).abs().min(cap);
            self.mean += 0.1 * (step / std::f64::consts::SQRT_2 - self.mean);
        }
        self.last = Some(value);
    }
}

impl ScaleController {
    /// Starts at a quarter of the resolution per axis (an untimed full-resolution first
    /// frame can take seconds on software GL) and grows once frames are timed.
    pub fn new(budget_ms: f64) -> Self {
        Self {
            budget_ms: if budget_ms.is_finite() {
                budget_ms.max(0.0)
            } else {
                0.0
            },
            scale: 0.25,
            full_ms: None,
            scene_spread: Spread::default(),
            overhead_ms: 0.0,
            overhead_spread: Spread::default(),
            pinned: None,
        }
    }

    /// Hold changing frames at `scale` (clamped to [`MIN_SCALE`], 1) whatever they cost, or
    /// (None) let the budget pick again; frames are still timed meanwhile.
    pub fn pin(&mut self, scale: Option<f64>) {
        self.pinned = scale.map(|s| s.clamp(MIN_SCALE, 1.0));
    }

    /// The scale to render the next changing frame at.
    pub fn scale(&self) -> f64 {
        if let Some(s) = self.pinned {
            s
        } else if self.budget_ms <= 0.0 {
            1.0
        } else {
            self.scale
        }
    }

    /// What the budget leaves a changing frame's scene passes at the scale in use: their
    /// room (the budget less the frame's overhead) less their estimated cost; 0 before
    /// frames were timed, without a budget, or over it.
    pub fn spare_ms(&self) -> f64 {
        let Some(full) = self.planned_ms() else {
            return 0.0;
        };
        if self.budget_ms <= 0.0 {
            return 0.0;
        }
        let room = self.room_ms();
        let s = self.scale();
        (room - full * s * s).max(0.0)
    }

    /// What the scene passes may take: the budget less the frame's overhead and its spread,
    /// at least a quarter of the budget.
    fn room_ms(&self) -> f64 {
        let overhead = self.overhead_ms + HEADROOM * self.overhead_spread.mean;
        (self.budget_ms - overhead).max(self.budget_ms * 0.25)
    }

    /// Estimated cost of one full-resolution scene pass, once frames were timed.
    pub fn full_ms(&self) -> Option<f64> {
        self.full_ms
    }

    /// The full-resolution cost a frame is planned at: the average and the spread above it
    /// that most frames stay within.
    pub fn planned_ms(&self) -> Option<f64> {
        self.full_ms
            .map(|f| f * (1.0 + HEADROOM * self.scene_spread.mean))
    }

    /// The mean relative deviation of a frame's scene cost from the average (0.1: frames
    /// are 10 % off it on average).
    pub fn spread(&self) -> f64 {
        self.scene_spread.mean
    }

    /// How many horizontal bands a full-resolution sample costing `sample_ms` is split
    /// into so that each frame fits the budget (1 with no budget; at most 16).
    pub fn bands(&self, sample_ms: f64) -> u32 {
        if self.budget_ms <= 0.0 || !sample_ms.is_finite() || sample_ms <= 0.0 {
            return 1;
        }
        let room = self.room_ms();
        ((sample_ms / room).ceil() as u32).clamp(1, 16)
    }

    /// A frame rendered at `scale` took `frame_ms`, of which the scene pass `scene_ms`.
    pub fn frame(&mut self, scale: f64, scene_ms: f64, frame_ms: f64) {
        let valid = |v: f64| v.is_finite() && v > 0.0;
        if self.budget_ms <= 0.0 || !valid(scene_ms) || !valid(frame_ms) || scale <= 0.0 {
            return;
        }
        let full = scene_ms / (scale * scale);
        let prev = self.full_ms.unwrap_or(full);
        self.scene_spread.record(full, prev, 1.0);
        let avg = prev + 0.3 * (full - prev);
        self.full_ms = Some(avg);
        // The overhead (upscale, overlay, present) varies on its own.
        let overhead = (frame_ms - scene_ms).max(0.0);
        self.overhead_spread.record(overhead, 1.0, self.budget_ms);
        self.overhead_ms += 0.3 * (overhead - self.overhead_ms);
        let planned = self.planned_ms().unwrap_or(avg);
        let room = self.room_ms();
        let at_current = planned * self.scale * self.scale;
        let ideal = (room / planned).sqrt().clamp(MIN_SCALE, 1.0);
        // Hysteresis: move only when over budget, or well under it.
        let over = at_current > room;
        let roomy = ideal > self.scale * 1.25 || (self.scale < 1.0 && planned <= room * 0.8);
        if over || roomy {
            self.scale = if planned <= room * 0.8 {
                1.0
            } else {
                // Steps of 1/16, with 5 % to spare, so noise cannot nudge it every frame.
                ((ideal * 0.95 * 16.0).floor() / 16.0).clamp(MIN_SCALE, 1.0)
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scene costs `full_ms` at full resolution times scale², with noise; each frame
    /// adds a fixed 5 ms (upscale, overlay, present).
    fn run(c: &mut ScaleController, full_ms: f64, frames: usize) -> Vec<f64> {
        let mut scales = Vec::new();
        for i in 0..frames {
            let s = c.scale();
            let noise = 1.0 + 0.08 * ((i * 7 % 5) as f64 - 2.0) / 2.0;
            let scene = full_ms * s * s * noise;
            c.frame(s, scene, scene + 5.0);
            scales.push(c.scale());
        }
        scales
    }

    /// Frames of a loaded machine: most within ±25 % of their cost, one in eight a hitch
    /// of +40 % (a deterministic sequence).
    fn noisy(i: u64) -> f64 {
        let r = (i
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407)
            >> 33) as f64
            / f64::from(1u32 << 31);
        if i % 8 == 3 {
            1.4
        } else {
            0.75 + 0.5 * r
        }
    }

    /// The share of frames 100..600 of `noisy` over a 33 ms budget at `scale`.
    fn share_over(
        full: f64,
        scale: f64,
        picked: impl Fn(&mut ScaleController) -> f64,
    ) -> (f64, f64) {
        let mut c = ScaleController::new(33.0);
        let mut over = 0u32;
        let mut last = 0.0;
        for i in 0..600u64 {
            let s = picked(&mut c).min(scale);
            let scene = full * s * s * noisy(i);
            c.frame(s, scene, scene + 2.0);
            if i >= 100 {
                over += u32::from(scene + 2.0 > 33.0);
            }
            last = s;
        }
        (f64::from(over) / 500.0, last)
    }

    #[test]
    fn noisy_frames_stay_within_the_budget_not_around_it() {
        // Scene costs from 150 to 600 ms at full resolution: some put a step of the scale
        // right at the budget, where the average frame sat before the headroom.
        for full in (150..=600).step_by(10) {
            let full = f64::from(full);
            let (share, chosen) = share_over(full, 1.0, |c| c.scale());
            assert!(
                share <= 0.15,
                "{full} ms: {share} of the frames over the budget"
            );
            // No lower than one step under the largest scale that would keep 85 % in.
            let best = (2..=16)
                .map(|k| f64::from(k) / 16.0)
                .filter(|s| share_over(full, *s, |_| *s).0 <= 0.15)
                .fold(MIN_SCALE, f64::max);
            assert!(
                chosen >= best - 1.0 / 16.0,
                "{full} ms: {chosen} where {best} holds"
            );
        }
    }

    #[test]
    fn the_scale_holds_the_budget_without_oscillating() {
        let mut c = ScaleController::new(33.0);
        let scales = run(&mut c, 360.0, 60);
        let last = *scales.last().expect("frames");
        assert!((0.2..0.35).contains(&last), "{last}");
        assert!(360.0 * last * last + 5.0 <= 33.0 * 1.1, "fits the budget");
        let changes = scales.windows(2).filter(|w| w[0] != w[1]).count();
        assert!(changes <= 3, "{changes} changes: {scales:?}");
        // Cheaper frames (a simpler view): the scale comes back up, to 1 if it fits.
        let scales = run(&mut c, 20.0, 30);
        assert_eq!(*scales.last().expect("frames"), 1.0, "{scales:?}");
        let mut off = ScaleController::new(0.0);
        run(&mut off, 1000.0, 10);
        assert_eq!(off.scale(), 1.0, "budget 0: always full resolution");
        let mut tiny = ScaleController::new(0.001);
        assert_eq!(
            *run(&mut tiny, 50.0, 10).last().expect("f"),
            MIN_SCALE,
            "floor"
        );
    }

    #[test]
    fn a_pinned_scale_holds_whatever_frames_cost_and_unpinning_restores_the_budget() {
        let mut c = ScaleController::new(33.0);
        for _ in 0..50 {
            c.frame(c.scale(), 200.0, 220.0);
        }
        let chosen = c.scale();
        assert!(chosen < 0.25, "slow frames lower the scale: {chosen}");
        c.pin(Some(0.5));
        for _ in 0..50 {
            c.frame(c.scale(), 200.0, 220.0);
            assert_eq!(c.scale(), 0.5);
        }
        c.pin(Some(0.01));
        assert_eq!(c.scale(), MIN_SCALE);
        c.pin(None);
        assert!(c.scale() < 0.25, "the budget picks again: {}", c.scale());
    }

    #[test]
    fn spare_time_is_the_room_the_scene_passes_leave_at_the_scale_in_use() {
        let mut c = ScaleController::new(33.0);
        assert_eq!(c.spare_ms(), 0.0, "untimed");
        c.pin(Some(0.5));
        // Scene passes 10 ms at 1/2 (40 ms full), 3 ms of overhead: room 30, spare 20.
        for _ in 0..60 {
            c.frame(0.5, 10.0, 13.0);
        }
        assert!((c.spare_ms() - 20.0).abs() < 1e-6, "{}", c.spare_ms());
        // Held at 1 the same scene costs 40 ms: nothing to spare.
        c.pin(Some(1.0));
        assert_eq!(c.spare_ms(), 0.0);
        // No budget, no spare time.
        let mut free = ScaleController::new(0.0);
        free.frame(1.0, 10.0, 13.0);
        assert_eq!(free.spare_ms(), 0.0);
    }
}
