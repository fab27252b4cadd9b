//! The window's sound: a project's `sound.glsl` drawn on the GPU a block at a time, a few
//! seconds ahead of playback, and played on the audio device by a feeder thread that follows
//! the window's clock (`iTime`; pausing, seeking and restarting move the sound with it) by
//! [`Playhead`]'s rules. Without a device there is one log line and no sound, never an error.

use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::{Duration, Instant};

use marchlab_render::engine::sound::{SoundPass, BLOCK_SAMPLES};
use marchlab_scene::channels::playhead::{Feed, Playhead};
use marchlab_scene::dialects::shadertoy::sound::{assemble_sound, pcm16, SAMPLE_RATE, SOUND};
use marchlab_scene::scene::Source;

use super::session::Session;
use marchlab_stage::alsa::Pcm;

/// As long as Shadertoy's sound runs.
pub(super) const SECONDS: usize = 180;
/// Rendered ahead of the clock before the next block is drawn.
const AHEAD: usize = 3 * SAMPLE_RATE as usize;
/// Written to the device ahead of the clock, and the drift that starts playback again.
const LEAD: usize = SAMPLE_RATE as usize / 10;
const SLACK: usize = SAMPLE_RATE as usize / 5;
/// The feeder's step.
const STEP: Duration = Duration::from_millis(10);

/// The sound drawn so far, a block at a time: any block may be drawn first (a seek draws
/// the block that holds the new time before the ones before it).
#[derive(Default)]
struct Blocks {
    blocks: Vec<Option<Vec<[f32; 2]>>>,
}

impl Blocks {
    fn clear(&mut self) {
        self.blocks.clear();
    }

    fn has(&self, block: usize) -> bool {
        self.blocks.get(block).is_some_and(Option::is_some)
    }

    fn put(&mut self, block: usize, samples: Vec<[f32; 2]>) {
        if self.blocks.len() <= block {
            self.blocks.resize(block + 1, None);
        }
        self.blocks[block] = Some(samples);
    }

    /// One past the last sample drawn without a gap from the block holding `from`.
    fn drawn_until(&self, from: usize) -> usize {
        let mut b = from / BLOCK_SAMPLES;
        let mut end = b * BLOCK_SAMPLES;
        while let Some(Some(block)) = self.blocks.get(b) {
            end = b * BLOCK_SAMPLES + block.len();
            if block.len() < BLOCK_SAMPLES {
                break;
            }
            b += 1;
        }
        end
    }

    /// Samples `from..to` (all drawn: see [`Self::drawn_until`]).
    fn copy(&self, from: usize, to: usize, out: &mut Vec<[i16; 2]>) {
        let mut i = from;
        while i < to {
            let (b, at) = (i / BLOCK_SAMPLES, i % BLOCK_SAMPLES);
            let Some(Some(block)) = self.blocks.get(b) else {
                return;
            };
            let n = (block.len().saturating_sub(at)).min(to - i);
            if n == 0 {
                return;
            }
            out.extend(block[at..at + n].iter().map(|s| s.map(pcm16)));
            i += n;
        }
    }

    /// Samples drawn in all.
    fn len(&self) -> usize {
        self.blocks.iter().flatten().map(Vec::len).sum()
    }
}

/// What the feeder and the window share.
#[derive(Default)]
struct Feeding {
    /// The sound drawn so far.
    samples: Blocks,
    /// Playing since (when, at what scene time); `None` while paused.
    clock: Option<(Instant, f64)>,
    /// Bumped when the sound changes.
    generation: u64,
    /// Samples written to the device since the sound last changed.
    written: usize,
    /// The window is closing.
    quit: bool,
}

type Shared = Arc<(Mutex<Feeding>, Condvar)>;

/// The sound of the project in the window, if it has one.
#[derive(Default)]
pub struct Sound {
    /// The built pass and the source it was built from (to see a change).
    pass: Option<(SoundPass, String)>,
    /// Why the sound pass does not build.
    pub error: Option<String>,
    /// The feeder thread, once a device opened.
    feeder: Option<(Shared, std::sync::mpsc::Receiver<()>)>,
    /// The device could not be opened (said once).
    no_device: Option<String>,
}

impl Sound {
    fn shared(&self) -> Option<&Shared> {
        self.feeder.as_ref().map(|(s, _)| s)
    }

    fn with<R>(&self, f: impl FnOnce(&mut Feeding) -> R) -> Option<R> {
        let shared = self.shared()?;
        let mut st = shared.0.lock().unwrap_or_else(PoisonError::into_inner);
        Some(f(&mut st))
    }

    /// Open the device and start the feeder (once); logs why not when there is none.
    fn open_device(&mut self) {
        if self.feeder.is_some() || self.no_device.is_some() {
            return;
        }
        match Pcm::open("default", SAMPLE_RATE, 100_000) {
            Ok(pcm) => {
                let shared: Shared = Arc::default();
                let theirs = shared.clone();
                let (done, ended) = std::sync::mpsc::channel();
                std::thread::spawn(move || {
                    feed(pcm, &theirs);
                    // Sent once the device is closed (the Pcm dropped in `feed`).
                    let _ = done.send(());
                });
                self.feeder = Some((shared, ended));
                super::log::line(format_args!(
                    "sound: playing {SOUND} on ALSA default ({SAMPLE_RATE} Hz stereo)"
                ));
            }
            Err(why) => {
                super::log::line(format_args!(
                    "sound: no audio device ({why}); {SOUND} is not played"
                ));
                self.no_device = Some(why);
            }
        }
    }

    /// What plays, as the `sound` console command answers it after `ok `:
    /// `sound=playing|silent|broken|none` and the figures or the reason.
    pub fn state(&self) -> String {
        if let Some(e) = &self.error {
            return format!("sound=broken | {}", e.replace('\n', " "));
        }
        if self.pass.is_none() {
            return format!("sound=none (the scene has no {SOUND})");
        }
        if let Some(why) = &self.no_device {
            return format!("sound=silent (no audio device: {why})");
        }
        let (rendered, written) = self
            .with(|st| (st.samples.len(), st.written))
            .unwrap_or_default();
        let s = |n: usize| n as f64 / f64::from(SAMPLE_RATE);
        format!(
            "sound=playing device=default rendered={:.2} written={:.2}",
            s(rendered),
            s(written)
        )
    }

    /// Seconds of sound written to the device since it last changed.
    pub fn written_s(&self) -> f64 {
        let n = self.with(|st| st.written).unwrap_or(0);
        n as f64 / f64::from(SAMPLE_RATE)
    }

    /// Whether a sound is playing (the window keeps drawing for it).
    pub fn playing(&self) -> bool {
        self.pass.is_some() && self.feeder.is_some()
    }
}

impl Drop for Sound {
    fn drop(&mut self) {
        if let Some((shared, ended)) = self.feeder.take() {
            shared.0.lock().unwrap_or_else(PoisonError::into_inner).quit = true;
            shared.1.notify_all();
            // The feeder closes the device (flushing it) as it ends; a device that hangs in a
            // write does not keep the window from closing.
            let _ = ended.recv_timeout(Duration::from_secs(1));
        }
    }
}

impl Session {
    /// The scene or its files changed: build the sound pass again if its source did.
    pub(super) fn sound_refresh(&mut self) {
        let Source::Project { dir } = &self.config.source else {
            self.sound.error = None;
            return self.sound_replace(None);
        };
        let assembled = match assemble_sound(dir, &self.project.shader_roots) {
            Ok(Some(a)) => a,
            Ok(None) => {
                self.sound.error = None;
                return self.sound_replace(None);
            }
            Err(e) => return self.sound_broken(e.diagnostics().join("\n")),
        };
        if self.sound.pass.as_ref().map(|(_, s)| s) == Some(&assembled.source) {
            return;
        }
        match SoundPass::new(&self.engine.gl, &assembled, &dir.join(SOUND)) {
            Ok(pass) => {
                self.sound.error = None;
                self.sound_replace(Some((pass, assembled.source)));
            }
            Err(e) => self.sound_broken(e.diagnostics().join("\n")),
        }
    }

    /// The sound pass does not build: say why (once per new reason) and play nothing.
    fn sound_broken(&mut self, why: String) {
        if self.sound.error.as_ref() != Some(&why) {
            super::log::line(format_args!("sound: {why}"));
        }
        self.sound.error = Some(why);
        self.sound_replace(None);
    }

    fn sound_replace(&mut self, pass: Option<(SoundPass, String)>) {
        if pass.is_none() && self.sound.pass.is_none() {
            return;
        }
        let had = pass.is_some();
        if let Some((old, _)) = std::mem::replace(&mut self.sound.pass, pass) {
            old.delete(&self.engine.gl);
        }
        if had {
            self.sound.open_device();
        }
        self.sound.with(|st| {
            st.samples.clear();
            st.generation += 1;
            st.written = 0;
        });
        self.sound_step();
    }

    /// Each frame: tell the feeder the clock, and draw the first block missing from the
    /// one that holds the clock's time to a few seconds past it (after a seek, the block
    /// of the new time comes first).
    pub(super) fn sound_step(&mut self) {
        let clock = (!self.clock.paused).then(|| (Instant::now(), self.clock.time));
        let total = SECONDS * SAMPLE_RATE as usize;
        let now = ((self.clock.time.max(0.0) * f64::from(SAMPLE_RATE)) as usize).min(total);
        let want = (now..(now + AHEAD).min(total))
            .step_by(BLOCK_SAMPLES)
            .chain(std::iter::once((now + AHEAD).min(total).saturating_sub(1)))
            .map(|s| s / BLOCK_SAMPLES);
        let Some(missing) = self.sound.with(|st| {
            st.clock = clock;
            want.clone().find(|b| !st.samples.has(*b))
        }) else {
            return;
        };
        let (Some(block), Some((pass, _))) = (missing, self.sound.pass.as_mut()) else {
            return;
        };
        let start = block * BLOCK_SAMPLES;
        if start >= total {
            return;
        }
        let mut samples = pass.block(&self.engine.gl, start);
        samples.truncate(BLOCK_SAMPLES.min(total - start));
        self.sound.with(|st| st.samples.put(block, samples));
    }
}

/// The feeder: every step, write to the device what [`Playhead`] says, until the window
/// closes.
fn feed(mut pcm: Pcm, shared: &Shared) {
    let mut head = Playhead::new(LEAD, SLACK);
    let mut generation = 0;
    let mut frames: Vec<[i16; 2]> = Vec::new();
    loop {
        let feed = {
            let mut st = shared.0.lock().unwrap_or_else(PoisonError::into_inner);
            if st.quit {
                break;
            }
            if st.generation != generation {
                generation = st.generation;
                head.reset();
            }
            let now = st.clock.map(|(at, time)| {
                ((time + at.elapsed().as_secs_f64()).max(0.0) * f64::from(SAMPLE_RATE)) as usize
            });
            let drawn = now.map_or(0, |n| st.samples.drawn_until(n));
            let feed = head.step(now, drawn);
            frames.clear();
            if let Feed::Write { from, to, .. } = feed {
                // Past what is drawn the write is empty (`from` may lie beyond it).
                st.samples.copy(from, to.min(drawn), &mut frames);
                st.written += frames.len();
            }
            feed
        };
        match feed {
            Feed::Stop => pcm.restart(),
            Feed::Write { restart, .. } => {
                if restart {
                    pcm.restart();
                }
                if let Err(e) = pcm.write(&frames) {
                    super::log::line(format_args!("sound: the device failed ({e}); sound stops"));
                    break;
                }
            }
            Feed::Idle => {}
        }
        let st = shared.0.lock().unwrap_or_else(PoisonError::into_inner);
        if !st.quit {
            let _ = shared.1.wait_timeout(st, STEP);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_drawn_out_of_order_play_from_the_one_that_holds_the_time() {
        let mut b = Blocks::default();
        let block = |v: f32| vec![[v, -v]; BLOCK_SAMPLES];
        // A seek to block 3 draws it first: the time there plays, block 0 is not needed.
        b.put(3, block(0.5));
        assert_eq!(b.drawn_until(3 * BLOCK_SAMPLES + 10), 4 * BLOCK_SAMPLES);
        assert_eq!(
            b.drawn_until(10),
            0,
            "block 0 is not drawn: nothing to play"
        );
        b.put(4, vec![[0.25, 0.0]; 100]);
        assert_eq!(b.drawn_until(3 * BLOCK_SAMPLES), 4 * BLOCK_SAMPLES + 100);
        let mut out = Vec::new();
        b.copy(4 * BLOCK_SAMPLES - 2, 4 * BLOCK_SAMPLES + 2, &mut out);
        assert_eq!(
            out,
            [[16384, -16384], [16384, -16384], [8192, 0], [8192, 0]]
        );
        assert_eq!(b.len(), BLOCK_SAMPLES + 100);
        b.clear();
        assert!(!b.has(3));
    }
}
