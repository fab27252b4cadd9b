//! How much topping up of filled pixels (`fill.rs`) the window affords each moving frame:
//! the time the frame budget leaves at the scale the controller holds, spent at the cost
//! top-ups were last measured at. At the smallest scale a costly scene leaves none (Demo 1
//! at 1024x700: topping up from the fill's own budget cost 3 ms a frame for 0.1 dB), while
//! a cheap one held below the next scale step has time to spare. GL-free.

/// The most topping up a frame may draw, in the frame's own low-resolution pixels.
pub const TOP_UP_MAX: f64 = 2.0;

/// Of the spare time, what top-ups may take (the rest absorbs noise).
const SPEND: f64 = 0.8;

/// The window's top-up allowance, updated after each moving frame.
#[derive(Clone, Debug, Default)]
pub struct TopUpBudget {
    ms_per_unit: Option<f64>,
    units: f64,
}

impl TopUpBudget {
    /// What the next moving frame may top up, in its low-resolution pixels (0: none).
    pub fn units(&self) -> f64 {
        self.units
    }

    /// After a moving frame that left `spare_ms` of the budget (not counting its top-ups)
    /// and spent `spent` (ms, units) topping up: the next frame's allowance. Until top-ups
    /// were timed, a unit is taken to cost `frame_ms`, the whole frame's passes (which shade
    /// one unit and more), so the first guess is on the safe side.
    pub fn frame(&mut self, spare_ms: f64, spent: Option<(f64, f64)>, frame_ms: f64) {
        if let Some((ms, units)) = spent {
            if units > 0.02 && ms.is_finite() && ms >= 0.0 {
                let cost = ms / units;
                self.ms_per_unit = Some(match self.ms_per_unit {
                    Some(prev) => prev + 0.3 * (cost - prev),
                    None => cost,
                });
            }
        }
        let per_unit = self.ms_per_unit.unwrap_or(frame_ms);
        self.units = if spare_ms.is_finite() && spare_ms > 0.0 && per_unit > 0.0 {
            (SPEND * spare_ms / per_unit).clamp(0.0, TOP_UP_MAX)
        } else {
            0.0
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spare_time_buys_top_ups_at_their_measured_cost() {
        let mut b = TopUpBudget::default();
        assert_eq!(b.units(), 0.0);
        // Untimed: a unit costs the whole frame, 20 ms; 10 ms spare buys 0.4.
        b.frame(10.0, None, 20.0);
        assert!((b.units() - 0.4).abs() < 1e-9, "{}", b.units());
        // Timed: 0.4 units took 2 ms, 5 ms a unit; 10 ms spare buys 1.6.
        b.frame(10.0, Some((2.0, 0.4)), 20.0);
        assert!((b.units() - 1.6).abs() < 1e-9, "{}", b.units());
        // Never more than the cap.
        b.frame(1000.0, None, 20.0);
        assert_eq!(b.units(), TOP_UP_MAX);
    }

    #[test]
    fn no_spare_time_no_top_ups_and_bad_figures_are_ignored() {
        let mut b = TopUpBudget::default();
        b.frame(10.0, Some((2.0, 0.4)), 20.0);
        for spare in [0.0, -5.0, f64::NAN] {
            b.frame(spare, None, 20.0);
            assert_eq!(b.units(), 0.0, "spare {spare}");
        }
        // A tiny or broken measurement leaves the cost as it was (5 ms a unit).
        b.frame(10.0, Some((3.0, 0.001)), 20.0);
        b.frame(10.0, Some((f64::NAN, 0.5)), 20.0);
        assert!((b.units() - 1.6).abs() < 1e-9, "{}", b.units());
    }
}
