//! What MIDI messages move: bindings of a control change or a note to a control (from a
//! preset's `[midi]` table, or learnt: arm a control, move a knob), program changes, the
//! clock. A 14-bit controller (CC 0–31 with its fine part on CC 32–63) moves its control
//! in 16 384 steps instead of 128.

use std::collections::BTreeMap;

use super::message::Message;
pub use marchlab_scene::midi_source::{Source, SourceError};

/// What one message asks of the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Set a control to this point of its range (0..1).
    Set(String, f64),
    /// Program change: open the preset at this index of the project's list.
    Program(u8),
    /// A clock tick.
    Clock,
    /// Start: the beat counts from 0.
    Start,
    /// Continue: the clock goes on counting.
    Continue,
    /// Stop.
    Stop,
    /// Learn bound this control to this source.
    Learned(String, Source),
}

/// The bindings and the state they need between messages.
#[derive(Clone, Debug, Default)]
pub struct Mapper {
    /// Control name → the source that moves it.
    pub bindings: BTreeMap<String, Source>,
    /// The control armed for learning, if any.
    pub learn: Option<String>,
    /// Coarse values of CC 0–31 per channel, for their fine parts on CC 32–63.
    coarse: [[Option<u8>; 32]; 16],
}

impl Mapper {
    /// A mapper with these bindings (a preset's `[midi]`).
    pub fn new(bindings: BTreeMap<String, Source>) -> Self {
        Self {
            bindings,
            ..Self::default()
        }
    }

    /// What `m` asks.
    pub fn handle(&mut self, m: Message) -> Vec<Action> {
        match m {
            Message::ControlChange {
                channel,
                controller,
                value,
            } => self.control_change(channel, controller, value),
            Message::NoteOn { channel, note, .. } => self.note(channel, note, 1.0),
            Message::NoteOff { channel, note } => self.note(channel, note, 0.0),
            Message::ProgramChange { program, .. } => vec![Action::Program(program)],
            Message::Clock => vec![Action::Clock],
            Message::Start => vec![Action::Start],
            Message::Continue => vec![Action::Continue],
            Message::Stop => vec![Action::Stop],
            Message::Other(_) => Vec::new(),
        }
    }

    fn control_change(&mut self, channel: u8, controller: u8, value: u8) -> Vec<Action> {
        let ch = usize::from(channel);
        // The fine part of a 14-bit pair whose coarse part has come.
        if (32..64).contains(&controller) {
            if let Some(coarse) = self.coarse[ch][usize::from(controller - 32)] {
                let unit = f64::from(u16::from(coarse) << 7 | u16::from(value)) / 16383.0;
                return self.fire(channel, controller - 32, unit, true);
            }
        }
        if controller < 32 {
            self.coarse[ch][usize::from(controller)] = Some(value);
        }
        self.fire(channel, controller, f64::from(value) / 127.0, false)
    }

    fn fire(&mut self, channel: u8, controller: u8, unit: f64, fine: bool) -> Vec<Action> {
        let source = Source::Cc {
            controller,
            channel: Some(channel),
        };
        // A 14-bit pair's fine part is no knob of its own to learn.
        self.heard(source, unit, !fine)
    }

    fn note(&mut self, channel: u8, note: u8, unit: f64) -> Vec<Action> {
        let source = Source::Note {
            note,
            channel: Some(channel),
        };
        // A key learns when pressed, not when released.
        self.heard(source, unit, unit > 0.0)
    }

    /// `source` moved to `unit`: what it is bound to follows, after learning it if `learns`.
    fn heard(&mut self, source: Source, unit: f64, learns: bool) -> Vec<Action> {
        let mut out = Vec::new();
        if learns {
            out.extend(self.learnt(source));
        }
        out.extend(
            self.matching(source)
                .into_iter()
                .map(|n| Action::Set(n, unit)),
        );
        out
    }

    /// Bind the armed control to `source` (which then moves only it).
    fn learnt(&mut self, source: Source) -> Option<Action> {
        let name = self.learn.take()?;
        self.bindings.retain(|_, s| *s != source);
        self.bindings.insert(name.clone(), source);
        Some(Action::Learned(name, source))
    }

    /// Controls bound to `heard` (a binding on any channel matches every channel).
    fn matching(&self, heard: Source) -> Vec<String> {
        self.bindings
            .iter()
            .filter(|(_, bound)| matches(**bound, heard))
            .map(|(n, _)| n.clone())
            .collect()
    }
}

fn matches(bound: Source, heard: Source) -> bool {
    let channel_fits = |b: Option<u8>, h: Option<u8>| b.is_none() || b == h;
    match (bound, heard) {
        (
            Source::Cc {
                controller: a,
                channel: ca,
            },
            Source::Cc {
                controller: b,
                channel: cb,
            },
        ) => a == b && channel_fits(ca, cb),
        (
            Source::Note {
                note: a,
                channel: ca,
            },
            Source::Note {
                note: b,
                channel: cb,
            },
        ) => a == b && channel_fits(ca, cb),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cc(channel: u8, controller: u8, value: u8) -> Message {
        Message::ControlChange {
            channel,
            controller,
            value,
        }
    }

    fn mapper(pairs: &[(&str, &str)]) -> Mapper {
        Mapper::new(
            pairs
                .iter()
                .map(|(n, s)| (n.to_string(), s.parse().unwrap()))
                .collect(),
        )
    }

    #[test]
    fn a_control_change_moves_what_is_bound_to_it_on_its_channel() {
        let mut m = mapper(&[
            ("uBlend", "cc 1"),
            ("uGlow", "cc 1 ch 2"),
            ("uOn", "note 60"),
        ]);
        let cases: [(Message, Vec<Action>); 5] = [
            (cc(0, 1, 127), vec![Action::Set("uBlend".into(), 1.0)]),
            (
                cc(1, 1, 0),
                vec![
                    Action::Set("uBlend".into(), 0.0),
                    Action::Set("uGlow".into(), 0.0),
                ],
            ),
            (cc(0, 2, 64), vec![]),
            (
                Message::NoteOn {
                    channel: 9,
                    note: 60,
                    velocity: 1,
                },
                vec![Action::Set("uOn".into(), 1.0)],
            ),
            (
                Message::NoteOff {
                    channel: 9,
                    note: 60,
                },
                vec![Action::Set("uOn".into(), 0.0)],
            ),
        ];
        for (msg, want) in cases {
            assert_eq!(m.handle(msg), want, "{msg:?}");
        }
        assert_eq!(
            m.handle(Message::ProgramChange {
                channel: 0,
                program: 3
            }),
            vec![Action::Program(3)]
        );
    }

    #[test]
    fn a_fourteen_bit_pair_gives_fine_steps() {
        let mut m = mapper(&[("uBlend", "cc 7")]);
        assert_eq!(
            m.handle(cc(0, 7, 64)),
            vec![Action::Set("uBlend".into(), 64.0 / 127.0)]
        );
        // The fine part: (64 << 7 | 32) / 16383.
        assert_eq!(
            m.handle(cc(0, 39, 32)),
            vec![Action::Set("uBlend".into(), 8224.0 / 16383.0)]
        );
        // CC 39 on a channel whose CC 7 never came is a controller of its own.
        assert_eq!(m.handle(cc(3, 39, 32)), vec![]);
    }

    #[test]
    fn learn_binds_the_next_control_change_and_takes_it_from_others() {
        let mut m = mapper(&[("uOld", "cc 5 ch 1")]);
        m.learn = Some("uBlend".into());
        let bound = Source::Cc {
            controller: 5,
            channel: Some(0),
        };
        assert_eq!(
            m.handle(cc(0, 5, 127)),
            vec![
                Action::Learned("uBlend".into(), bound),
                Action::Set("uBlend".into(), 1.0)
            ]
        );
        assert_eq!(m.learn, None);
        assert_eq!(m.bindings, [("uBlend".into(), bound)].into());
        // Learning ends with the binding: the next knob moves only what it is bound to.
        assert_eq!(m.handle(cc(0, 6, 1)), vec![]);
    }
}
