//! A MIDI source a control can be bound to, as a preset's `[midi]` table writes it:
//! `uBlend = "cc 1"` (any channel), `"cc 1 ch 2"`, `"note 60"`, `"note 60 ch 10"`.

use serde::{Deserialize, Serialize};

/// Where a binding's value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Source {
    /// A control change number, on one channel (0..15) or any.
    Cc {
        /// 0..127.
        controller: u8,
        /// `None`: any channel.
        channel: Option<u8>,
    },
    /// A key: pressed is on (1), released is off (0).
    Note {
        /// 0..127.
        note: u8,
        /// `None`: any channel.
        channel: Option<u8>,
    },
}

/// Why a binding's text is not one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("`{0}` is not a MIDI source; write \"cc 1\", \"cc 1 ch 2\", \"note 60\" or \"note 60 ch 10\" (numbers 0-127, channels 1-16)")]
pub struct SourceError(pub String);

impl std::str::FromStr for Source {
    type Err = SourceError;

    fn from_str(text: &str) -> Result<Self, SourceError> {
        let bad = || SourceError(text.to_string());
        let words: Vec<&str> = text.split_whitespace().collect();
        let number = |w: &str| w.parse::<u8>().ok().filter(|n| *n <= 127);
        let (kind, n, channel) = match words.as_slice() {
            [kind, n] => (*kind, number(n).ok_or_else(bad)?, None),
            [kind, n, "ch", c] => {
                let c = c.parse::<u8>().ok().filter(|c| (1..=16).contains(c));
                (
                    *kind,
                    number(n).ok_or_else(bad)?,
                    Some(c.ok_or_else(bad)? - 1),
                )
            }
            _ => return Err(bad()),
        };
        match kind {
            "cc" => Ok(Self::Cc {
                controller: n,
                channel,
            }),
            "note" => Ok(Self::Note { note: n, channel }),
            _ => Err(bad()),
        }
    }
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (kind, n, channel) = match *self {
            Self::Cc {
                controller,
                channel,
            } => ("cc", controller, channel),
            Self::Note { note, channel } => ("note", note, channel),
        };
        write!(f, "{kind} {n}")?;
        if let Some(c) = channel {
            write!(f, " ch {}", c + 1)?;
        }
        Ok(())
    }
}

impl TryFrom<String> for Source {
    type Error = SourceError;

    fn try_from(text: String) -> Result<Self, SourceError> {
        text.parse()
    }
}

impl From<Source> for String {
    fn from(s: Source) -> Self {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_round_trip_and_bad_ones_are_refused() {
        for text in ["cc 1", "cc 127 ch 16", "note 60", "note 0 ch 1"] {
            assert_eq!(text.parse::<Source>().expect("a source").to_string(), text);
        }
        for bad in [
            "cc",
            "cc 128",
            "cc 1 ch 0",
            "cc 1 ch 17",
            "knob 3",
            "note 60 10",
            "",
        ] {
            assert!(bad.parse::<Source>().is_err(), "{bad}");
        }
    }
}
