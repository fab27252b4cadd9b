//! MIDI messages from a byte stream: running status (a status byte may be left out while it
//! repeats), real-time bytes (clock, start, stop) anywhere, even inside another message,
//! and system-exclusive messages skipped whole.

/// A MIDI message marchlab reacts to, or one it only counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Message {
    /// A key pressed (a note on with velocity 0 arrives as [`Message::NoteOff`]).
    NoteOn {
        /// 0..15 (channel 1 is 0).
        channel: u8,
        /// 0..127.
        note: u8,
        /// 1..127.
        velocity: u8,
    },
    /// A key released.
    NoteOff {
        /// 0..15.
        channel: u8,
        /// 0..127.
        note: u8,
    },
    /// A knob or fader moved.
    ControlChange {
        /// 0..15.
        channel: u8,
        /// 0..127.
        controller: u8,
        /// 0..127.
        value: u8,
    },
    /// A program (patch) chosen.
    ProgramChange {
        /// 0..15.
        channel: u8,
        /// 0..127.
        program: u8,
    },
    /// Clock: 24 a quarter note.
    Clock,
    /// The song starts from its beginning.
    Start,
    /// The song goes on from where it stopped.
    Continue,
    /// The song stops.
    Stop,
    /// Anything else (aftertouch, pitch bend, system common, active sensing…).
    Other(u8),
}

impl Message {
    /// How the console and the log show it, channels counted from 1.
    pub fn describe(&self) -> String {
        match *self {
            Self::NoteOn {
                channel,
                note,
                velocity,
            } => format!("note-on:{note}:{velocity}@ch{}", channel + 1),
            Self::NoteOff { channel, note } => format!("note-off:{note}@ch{}", channel + 1),
            Self::ControlChange {
                channel,
                controller,
                value,
            } => format!("cc{controller}={value}@ch{}", channel + 1),
            Self::ProgramChange { channel, program } => {
                format!("program:{program}@ch{}", channel + 1)
            }
            Self::Clock => "clock".into(),
            Self::Start => "start".into(),
            Self::Continue => "continue".into(),
            Self::Stop => "stop".into(),
            Self::Other(status) => format!("other:{status:#04x}"),
        }
    }
}

/// Turns bytes into messages, keeping running status between calls.
#[derive(Clone, Debug, Default)]
pub struct Parser {
    /// The channel status in force (running status), if any.
    status: Option<u8>,
    /// Data bytes of the message being read.
    data: Vec<u8>,
    /// Inside a system-exclusive message.
    sysex: bool,
}

/// Data bytes a channel message of this status takes.
fn data_len(status: u8) -> usize {
    match status & 0xF0 {
        0xC0 | 0xD0 => 1,
        _ => 2,
    }
}

impl Parser {
    /// The messages `bytes` complete.
    pub fn feed(&mut self, bytes: &[u8]) -> Vec<Message> {
        let mut out = Vec::new();
        for &b in bytes {
            if let Some(m) = self.byte(b) {
                out.push(m);
            }
        }
        out
    }

    fn byte(&mut self, b: u8) -> Option<Message> {
        if b >= 0xF8 {
            // Real-time: one byte, anywhere, running status untouched.
            return Some(match b {
                0xF8 => Message::Clock,
                0xFA => Message::Start,
                0xFB => Message::Continue,
                0xFC => Message::Stop,
                other => Message::Other(other),
            });
        }
        if b >= 0x80 {
            self.data.clear();
            self.sysex = b == 0xF0;
            if b >= 0xF0 {
                // System common ends running status; its data (if any) is skipped.
                self.status = None;
                return (b != 0xF0 && b != 0xF7).then_some(Message::Other(b));
            }
            self.status = Some(b);
            return None;
        }
        if self.sysex {
            return None;
        }
        let status = self.status?;
        self.data.push(b);
        if self.data.len() < data_len(status) {
            return None;
        }
        let data = std::mem::take(&mut self.data);
        Some(channel_message(status, &data))
    }
}

fn channel_message(status: u8, data: &[u8]) -> Message {
    let channel = status & 0x0F;
    match (status & 0xF0, data) {
        (0x90, &[note, velocity]) if velocity > 0 => Message::NoteOn {
            channel,
            note,
            velocity,
        },
        (0x80 | 0x90, &[note, _]) => Message::NoteOff { channel, note },
        (0xB0, &[controller, value]) => Message::ControlChange {
            channel,
            controller,
            value,
        },
        (0xC0, &[program]) => Message::ProgramChange { channel, program },
        _ => Message::Other(status),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cc(controller: u8, value: u8) -> Message {
        Message::ControlChange {
            channel: 0,
            controller,
            value,
        }
    }

    #[test]
    fn messages_parse_with_and_without_running_status() {
        let cases: [(&[u8], Vec<Message>); 7] = [
            (&[0xB0, 1, 64], vec![cc(1, 64)]),
            // Running status: the second CC leaves its status byte out.
            (&[0xB0, 1, 64, 2, 10], vec![cc(1, 64), cc(2, 10)]),
            (
                &[0x95, 60, 100, 60, 0],
                vec![
                    Message::NoteOn {
                        channel: 5,
                        note: 60,
                        velocity: 100,
                    },
                    Message::NoteOff {
                        channel: 5,
                        note: 60,
                    },
                ],
            ),
            (
                &[0xC9, 3, 4],
                vec![
                    Message::ProgramChange {
                        channel: 9,
                        program: 3,
                    },
                    Message::ProgramChange {
                        channel: 9,
                        program: 4,
                    },
                ],
            ),
            // A clock inside a CC does not break it.
            (&[0xB0, 1, 0xF8, 64], vec![Message::Clock, cc(1, 64)]),
            // A sysex is skipped whole, and ends running status.
            (&[0xB0, 1, 5, 0xF0, 1, 2, 3, 0xF7, 7, 8], vec![cc(1, 5)]),
            // Data with no status yet is dropped.
            (&[5, 6, 0xFA, 0xFC], vec![Message::Start, Message::Stop]),
        ];
        for (bytes, want) in cases {
            assert_eq!(Parser::default().feed(bytes), want, "{bytes:02x?}");
        }
    }

    #[test]
    fn a_message_split_between_packets_completes() {
        let mut p = Parser::default();
        assert!(p.feed(&[0xB0, 7]).is_empty());
        assert_eq!(p.feed(&[99]), vec![cc(7, 99)]);
        // Running status carries over to the next packet.
        assert_eq!(p.feed(&[7, 100]), vec![cc(7, 100)]);
    }

    #[test]
    fn messages_describe_channels_from_one() {
        assert_eq!(cc(1, 64).describe(), "cc1=64@ch1");
        assert_eq!(
            Message::ProgramChange {
                channel: 15,
                program: 2
            }
            .describe(),
            "program:2@ch16"
        );
    }
}
