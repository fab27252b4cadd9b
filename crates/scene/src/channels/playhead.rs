//! Where sound playback is, device-free: the window's clock says which sample plays now;
//! the feeder writes a little ahead of it, starts again where the clock is when the clock
//! jumps (a seek, a pause, a restart, a new sound) or the device fell behind, and never
//! writes past what has been rendered. Driven step by step in the tests below.

/// What the feeder does this step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feed {
    /// Nothing to write.
    Idle,
    /// Playback stopped: drop what the device still holds.
    Stop,
    /// Write samples `from..to`; `restart`: drop what the device holds first.
    Write {
        /// First sample.
        from: usize,
        /// One past the last.
        to: usize,
        /// The device's queue is stale.
        restart: bool,
    },
}

/// The feeder's position against the clock.
#[derive(Clone, Debug)]
pub struct Playhead {
    /// Samples written ahead of the one playing now.
    lead: usize,
    /// How far the written position may drift from the clock before it starts again.
    slack: usize,
    /// The next sample to write, while playing.
    cursor: Option<usize>,
}

impl Playhead {
    /// Writing `lead` samples ahead, starting again past `slack` samples of drift.
    pub fn new(lead: usize, slack: usize) -> Self {
        Self {
            lead,
            slack,
            cursor: None,
        }
    }

    /// The sound changed: the next step starts again at the clock.
    pub fn reset(&mut self) {
        self.cursor = None;
    }

    /// One step: `now` is the sample the clock is at (`None` while paused); `rendered`
    /// samples exist.
    pub fn step(&mut self, now: Option<usize>, rendered: usize) -> Feed {
        let Some(now) = now else {
            return match self.cursor.take() {
                Some(_) => Feed::Stop,
                None => Feed::Idle,
            };
        };
        let target = now + self.lead;
        let (from, restart) = match self.cursor {
            Some(c) if c + self.slack >= now && c <= target + self.slack => (c, false),
            _ => (now, true),
        };
        let to = target.min(rendered).max(from);
        // Past what was rendered the clock runs on in silence: follow it, without restarts.
        self.cursor = Some(to.max(now));
        if to == from && !restart {
            return Feed::Idle;
        }
        Feed::Write { from, to, restart }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(from: usize, to: usize, restart: bool) -> Feed {
        Feed::Write { from, to, restart }
    }

    #[test]
    fn playback_runs_ahead_follows_the_clock_and_starts_again_when_it_jumps() {
        let mut p = Playhead::new(100, 50);
        // (the clock's sample or paused, samples rendered, what the feeder does)
        let steps: [(Option<usize>, usize, Feed); 11] = [
            (None, 1000, Feed::Idle),
            // Starts where the clock is, a lead ahead.
            (Some(10), 1000, write(10, 110, true)),
            (Some(40), 1000, write(110, 140, false)),
            // The clock stood still: nothing more to write.
            (Some(40), 1000, Feed::Idle),
            // Rendering lags: write what exists, then the rest once it does.
            (Some(100), 150, write(140, 150, false)),
            (Some(120), 1000, write(150, 220, false)),
            // A seek forward past the slack: start again there.
            (Some(500), 1000, write(500, 600, true)),
            // A seek back past the slack: start again there too.
            (Some(300), 1000, write(300, 400, true)),
            // Paused: the device drops its queue, once.
            (None, 1000, Feed::Stop),
            (None, 1000, Feed::Idle),
            // Playing again: starts at the clock.
            (Some(300), 1000, write(300, 400, true)),
        ];
        for (i, (now, rendered, want)) in steps.into_iter().enumerate() {
            assert_eq!(p.step(now, rendered), want, "step {i}");
        }
    }

    #[test]
    fn a_new_sound_starts_again_and_the_end_of_the_sound_writes_nothing() {
        let mut p = Playhead::new(100, 50);
        assert_eq!(p.step(Some(0), 1000), write(0, 100, true));
        p.reset();
        assert_eq!(p.step(Some(20), 1000), write(20, 120, true));
        // Past the end of what was rendered: silence, and no restart each step.
        assert_eq!(p.step(Some(2000), 1000), write(2000, 2000, true));
        assert_eq!(p.step(Some(2010), 1000), Feed::Idle);
        assert_eq!(p.step(Some(2040), 1000), Feed::Idle);
        // 2 080 is past 2 000 + slack: it is the cursor that follows the clock that keeps it idle.
        assert_eq!(p.step(Some(2080), 1000), Feed::Idle);
    }
}
