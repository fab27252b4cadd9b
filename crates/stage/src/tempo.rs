//! The tempo clock: beats follow the scene time (so `pause` holds the beat and `play` goes
//! on from it), at a tempo set by `--bpm`, taps, MIDI clock or OSC. Changing the tempo keeps
//! the beat where it is: only its speed from then on changes.

/// Beats per bar for `uBar`.
pub const BEATS_PER_BAR: f64 = 4.0;

/// The slowest and fastest tempo accepted (BPM).
pub const BPM_RANGE: (f64, f64) = (20.0, 400.0);

/// Taps further apart than this start a new count.
const TAP_GAP_S: f64 = 2.0;

/// Taps averaged for the tempo.
const TAPS_KEPT: usize = 8;

/// MIDI clock ticks per quarter note.
pub const CLOCK_PER_BEAT: u32 = 24;

/// Where the tempo came from last (for the console's `tempo` answer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TempoSource {
    /// The default or `--bpm`.
    Set,
    /// Tap tempo.
    Tap,
    /// MIDI clock.
    MidiClock,
    /// An OSC message.
    Osc,
}

impl TempoSource {
    /// The word the console prints.
    pub fn word(self) -> &'static str {
        match self {
            Self::Set => "set",
            Self::Tap => "tap",
            Self::MidiClock => "midi-clock",
            Self::Osc => "osc",
        }
    }
}

/// Why a tempo is refused.
#[derive(Debug, PartialEq, thiserror::Error)]
#[error("tempo {0} BPM is outside {min}..{max}; give a tempo in that range", min = BPM_RANGE.0, max = BPM_RANGE.1)]
pub struct TempoError(pub f64);

/// The beat as a function of scene time: `beats = anchor_beats + (t - anchor_time) * bpm / 60`.
#[derive(Clone, Debug, PartialEq)]
pub struct Tempo {
    bpm: f64,
    anchor_time: f64,
    anchor_beats: f64,
    /// Where the tempo was last set from.
    pub source: TempoSource,
    taps: Vec<f64>,
    clock: MidiClock,
}

/// What the shader reads of the tempo.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Beat {
    /// Beats since start (`uBeat`).
    pub beats: f64,
    /// The fraction of the current beat, 0..1 (`uBeatPhase`).
    pub phase: f64,
    /// Whole bars since start (`uBar`).
    pub bar: f64,
    /// The tempo (`uBpm`).
    pub bpm: f64,
}

impl Tempo {
    /// `bpm` beats per minute, beat 0 at scene time 0.
    pub fn new(bpm: f64) -> Result<Self, TempoError> {
        check(bpm)?;
        Ok(Self {
            bpm,
            anchor_time: 0.0,
            anchor_beats: 0.0,
            source: TempoSource::Set,
            taps: Vec::new(),
            clock: MidiClock::default(),
        })
    }

    /// Beats per minute now.
    pub fn bpm(&self) -> f64 {
        self.bpm
    }

    /// Beats at scene time `t` (negative before the start are clamped to 0).
    pub fn beats_at(&self, t: f64) -> f64 {
        (self.anchor_beats + (t - self.anchor_time) * self.bpm / 60.0).max(0.0)
    }

    /// The shader's view of the beat at `t`.
    pub fn beat_at(&self, t: f64) -> Beat {
        let beats = self.beats_at(t);
        Beat {
            beats,
            phase: beats.fract(),
            bar: (beats / BEATS_PER_BAR).floor(),
            bpm: self.bpm,
        }
    }

    /// A new tempo from scene time `t` on; the beat at `t` stays as it was.
    pub fn set_bpm(&mut self, bpm: f64, t: f64, source: TempoSource) -> Result<(), TempoError> {
        check(bpm)?;
        self.anchor_beats = self.beats_at(t);
        self.anchor_time = t;
        self.bpm = bpm;
        self.source = source;
        Ok(())
    }

    /// The scene time was set to `t` (console `time`, OSC `/marchlab/time`): beats are counted
    /// from scene time 0 again, at the current tempo.
    pub fn time_set(&mut self, t: f64) {
        self.anchor_time = t;
        self.anchor_beats = t.max(0.0) * self.bpm / 60.0;
    }

    /// A tap at wall time `now` (seconds), scene time `t`. Two or more taps within
    /// [`TAP_GAP_S`] of each other set the tempo from their mean interval, and put a beat on
    /// the tap. Returns the tempo when the tap set one.
    pub fn tap(&mut self, now: f64, t: f64) -> Option<f64> {
        if self.taps.last().is_some_and(|last| now - last > TAP_GAP_S) {
            self.taps.clear();
        }
        self.taps.push(now);
        if self.taps.len() > TAPS_KEPT {
            self.taps.remove(0);
        }
        let (first, last) = (*self.taps.first()?, *self.taps.last()?);
        if self.taps.len() < 2 || last <= first {
            return None;
        }
        let interval = (last - first) / (self.taps.len() - 1) as f64;
        let bpm = (60.0 / interval).clamp(BPM_RANGE.0, BPM_RANGE.1);
        self.anchor_beats = self.beats_at(t).round();
        self.anchor_time = t;
        self.bpm = bpm;
        self.source = TempoSource::Tap;
        Some(bpm)
    }

    /// A MIDI clock tick (0xF8) at wall time `now`, scene time `t`; once a beat's worth of
    /// ticks has come, the tempo follows their rate and the beat counts the ticks (24 a
    /// beat) from the first one. Returns the tempo when it changed it.
    pub fn clock_tick(&mut self, now: f64, t: f64) -> Option<f64> {
        let first_beats = self.beats_at(t);
        let (bpm, ticks) = self.clock.tick(now, first_beats)?;
        let bpm = bpm.clamp(BPM_RANGE.0, BPM_RANGE.1);
        let changed = (bpm - self.bpm).abs() >= 0.005 || self.source != TempoSource::MidiClock;
        self.anchor_beats = ticks;
        self.anchor_time = t;
        self.bpm = bpm;
        self.source = TempoSource::MidiClock;
        changed.then_some(bpm)
    }

    /// MIDI continue/stop (0xFB/0xFC): the clock's ticks count afresh from the beat they
    /// find.
    pub fn clock_reset(&mut self) {
        self.clock = MidiClock::default();
    }

    /// MIDI start (0xFA): the song starts over, so the next tick is beat 0.
    pub fn clock_start(&mut self) {
        self.clock = MidiClock {
            counted: Some((0.0, 0)),
            ..MidiClock::default()
        };
    }
}

fn check(bpm: f64) -> Result<(), TempoError> {
    if bpm.is_finite() && (BPM_RANGE.0..=BPM_RANGE.1).contains(&bpm) {
        Ok(())
    } else {
        Err(TempoError(bpm))
    }
}

/// The tempo of MIDI clock ticks: the mean interval of the last beat's ticks, and the beat
/// they have counted to.
#[derive(Clone, Debug, Default, PartialEq)]
struct MidiClock {
    ticks: std::collections::VecDeque<f64>,
    /// The beat when the first tick came, and ticks since.
    counted: Option<(f64, u64)>,
}

impl MidiClock {
    /// A tick at `now` while the beat is `beats`: the tempo and the beat the ticks give, once
    /// a beat's worth has come.
    fn tick(&mut self, now: f64, beats: f64) -> Option<(f64, f64)> {
        if self.ticks.back().is_some_and(|last| now - last > TAP_GAP_S) {
            *self = Self::default();
        }
        let (start, count) = self.counted.get_or_insert((beats, 0));
        let beat = *start + *count as f64 / f64::from(CLOCK_PER_BEAT);
        *count += 1;
        self.ticks.push_back(now);
        if self.ticks.len() > CLOCK_PER_BEAT as usize + 1 {
            self.ticks.pop_front();
        }
        if self.ticks.len() <= CLOCK_PER_BEAT as usize {
            return None;
        }
        let span = self.ticks.back()? - self.ticks.front()?;
        (span > 0.0).then(|| (60.0 / span, beat))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beats_follow_scene_time_at_the_tempo() {
        let t = Tempo::new(120.0).unwrap();
        let b = t.beat_at(10.25);
        assert_eq!(b.beats, 20.5);
        assert_eq!(b.phase, 0.5);
        assert_eq!(b.bar, 5.0);
        assert_eq!(t.beats_at(-1.0), 0.0);
    }

    #[test]
    fn a_new_tempo_keeps_the_beat_and_changes_its_speed() {
        let mut t = Tempo::new(120.0).unwrap();
        t.set_bpm(60.0, 4.0, TempoSource::Osc).unwrap();
        assert_eq!(t.beats_at(4.0), 8.0);
        assert_eq!(t.beats_at(6.0), 10.0);
        assert_eq!(t.source, TempoSource::Osc);
    }

    #[test]
    fn tempos_outside_the_range_are_refused_and_change_nothing() {
        let mut t = Tempo::new(120.0).unwrap();
        for bad in [0.0, 19.9, 400.1, f64::NAN, f64::INFINITY, -120.0] {
            assert!(t.set_bpm(bad, 1.0, TempoSource::Osc).is_err(), "{bad}");
            assert!(Tempo::new(bad).is_err());
        }
        assert_eq!(t.bpm(), 120.0);
        assert_eq!(t.beats_at(1.0), 2.0);
    }

    #[test]
    fn taps_set_the_tempo_from_their_mean_interval_and_put_a_beat_on_the_tap() {
        let mut t = Tempo::new(120.0).unwrap();
        assert_eq!(t.tap(100.0, 3.3), None, "one tap sets nothing");
        assert_eq!(t.tap(100.5, 3.8), Some(120.0));
        let bpm = t.tap(101.25, 4.55).unwrap();
        assert!((bpm - 96.0).abs() < 1e-9, "{bpm}");
        assert_eq!(t.beats_at(4.55).fract(), 0.0, "a beat falls on the tap");
        // A long gap starts a new count.
        assert_eq!(t.tap(110.0, 13.3), None);
        assert_eq!(t.tap(110.25, 13.55), Some(240.0));
        assert_eq!(t.source, TempoSource::Tap);
    }

    #[test]
    fn midi_start_counts_the_beat_from_zero() {
        let mut t = Tempo::new(90.0).unwrap();
        t.clock_start();
        let mut last = None;
        for i in 0..=48 {
            let now = 10.0 + f64::from(i) * 0.5 / 24.0;
            last = t.clock_tick(now, now).or(last);
        }
        assert!((t.bpm() - 120.0).abs() < 1e-6, "{}", t.bpm());
        assert!(
            (t.beats_at(12.0) - 4.0).abs() < 1e-9,
            "{}",
            t.beats_at(12.0)
        );
        assert_eq!(last, Some(t.bpm()));
    }

    #[test]
    fn midi_clock_at_120_bpm_gives_beats_within_a_percent_after_four_seconds() {
        let mut t = Tempo::new(90.0).unwrap();
        let tick = 0.5 / 24.0;
        let mut last = None;
        for i in 0..(4.0 / tick) as usize {
            let now = i as f64 * tick;
            if let Some(b) = t.clock_tick(now, now) {
                last = Some(b);
            }
        }
        assert!((last.unwrap() - 120.0).abs() < 0.01, "{last:?}");
        // Counted from the first tick: 8 beats in 4 s, though the tempo was 90 until a
        // beat's worth of ticks had come.
        let beats = t.beats_at(4.0);
        assert!((beats - 8.0).abs() < 0.08, "{beats}");
        assert_eq!(t.source, TempoSource::MidiClock);
    }

    #[test]
    fn setting_the_time_counts_beats_from_zero_at_the_tempo() {
        let mut t = Tempo::new(120.0).unwrap();
        t.set_bpm(60.0, 10.0, TempoSource::Set).unwrap();
        t.time_set(3.0);
        assert_eq!(t.beats_at(3.0), 3.0);
        assert_eq!(t.beats_at(4.0), 4.0);
    }
}
