//! What an OSC message asks of the scene: `/marchlab/set NAME VALUE…`, `/marchlab/preset
//! NAME`, `/marchlab/time T`, `/marchlab/tempo BPM`, `/marchlab/tap`, `/marchlab/play`,
//! `/marchlab/pause`, and an address per control (`/uBlend 0.5`), which a preset's `[osc]`
//! table can rename (`"/fader/1" = "uBlend"`). Bundles are flattened with their time tags.

use std::collections::BTreeMap;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use super::codec::{Arg, Message, Packet};

/// What a message asks.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Set a uniform to these numbers (a colour arrives as four 0..1 numbers).
    Set(String, Vec<f64>),
    /// Open a preset by name.
    Preset(String),
    /// Set the scene time (seconds).
    Time(f64),
    /// Set the tempo (BPM).
    Tempo(f64),
    /// A tap of tap tempo.
    Tap,
    /// Time runs.
    Play,
    /// Time stands still.
    Pause,
}

/// Why a message asks nothing the scene can do.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RouteError {
    /// An address under /marchlab that is not one of ours.
    #[error("unknown address {0}; known: /marchlab/set, /marchlab/preset, /marchlab/time, /marchlab/tempo, /marchlab/tap, /marchlab/play, /marchlab/pause, or /NAME for a control")]
    Unknown(String),
    /// Arguments that do not fit the address.
    #[error("{address} takes {wants}")]
    Args {
        /// The address.
        address: String,
        /// What it takes.
        wants: &'static str,
    },
}

/// Renamed addresses from a preset's `[osc]` table: address → uniform name.
pub type Renames = BTreeMap<String, String>;

/// The action of one message.
pub fn route(m: &Message, renames: &Renames) -> Result<Action, RouteError> {
    let bad = |wants| RouteError::Args {
        address: m.address.clone(),
        wants,
    };
    if let Some(name) = renames.get(&m.address) {
        return numbers(&m.args)
            .map(|v| Action::Set(name.clone(), v))
            .ok_or_else(|| bad("numbers"));
    }
    match m.address.as_str() {
        "/marchlab/set" => match m.args.split_first() {
            Some((Arg::Str(name) | Arg::Symbol(name), rest)) if !rest.is_empty() => numbers(rest)
                .map(|v| Action::Set(name.clone(), v))
                .ok_or_else(|| bad("a name (string) and numbers")),
            _ => Err(bad("a name (string) and numbers")),
        },
        "/marchlab/preset" => match m.args.as_slice() {
            [Arg::Str(name) | Arg::Symbol(name)] => Ok(Action::Preset(name.clone())),
            _ => Err(bad("one string, the preset's name")),
        },
        "/marchlab/time" => one_number(&m.args)
            .filter(|t| *t >= 0.0)
            .map(Action::Time)
            .ok_or_else(|| bad("one number of seconds, 0 or more")),
        "/marchlab/tempo" => one_number(&m.args)
            .map(Action::Tempo)
            .ok_or_else(|| bad("one number, the tempo in BPM")),
        "/marchlab/tap" => Ok(Action::Tap),
        "/marchlab/play" => Ok(Action::Play),
        "/marchlab/pause" => Ok(Action::Pause),
        a if a.starts_with("/marchlab/") => Err(RouteError::Unknown(a.to_string())),
        a => {
            let name = a.trim_start_matches('/');
            if name.is_empty() || name.contains('/') {
                return Err(RouteError::Unknown(a.to_string()));
            }
            numbers(&m.args)
                .map(|v| Action::Set(name.to_string(), v))
                .ok_or_else(|| bad("numbers"))
        }
    }
}

/// The arguments as numbers (ints, floats, doubles, bools, colours as 0..1), when all are.
fn numbers(args: &[Arg]) -> Option<Vec<f64>> {
    let mut out = Vec::new();
    for a in args {
        match a {
            Arg::Int(v) => out.push(f64::from(*v)),
            Arg::Long(v) => out.push(*v as f64),
            Arg::Float(v) => out.push(f64::from(*v)),
            Arg::Double(v) => out.push(*v),
            Arg::Bool(b) => out.push(f64::from(u8::from(*b))),
            Arg::Color(c) => out.extend(c.iter().map(|v| f64::from(*v) / 255.0)),
            Arg::Array(items) => out.extend(numbers(items)?),
            _ => return None,
        }
    }
    (!out.is_empty() && out.iter().all(|v| v.is_finite())).then_some(out)
}

fn one_number(args: &[Arg]) -> Option<f64> {
    match numbers(args)?.as_slice() {
        [v] => Some(*v),
        _ => None,
    }
}

/// The messages of a packet, each with when it is due (`None`: now). A bundle's time tag
/// applies to its messages; 1 (and any time already past) means immediately.
pub fn flatten(packet: Packet) -> Vec<(Option<SystemTime>, Vec<Message>)> {
    let mut out = Vec::new();
    flatten_into(packet, None, &mut out);
    out
}

fn flatten_into(
    packet: Packet,
    due: Option<SystemTime>,
    out: &mut Vec<(Option<SystemTime>, Vec<Message>)>,
) {
    match packet {
        Packet::Message(m) => out.push((due, vec![m])),
        Packet::Bundle(tag, elements) => {
            let due = time_of_tag(tag).or(due);
            let mut messages = Vec::new();
            for e in elements {
                match e {
                    Packet::Message(m) => messages.push(m),
                    bundle => flatten_into(bundle, due, out),
                }
            }
            if !messages.is_empty() {
                out.push((due, messages));
            }
        }
    }
}

/// Seconds from 1900 (NTP) to 1970 (Unix).
const NTP_TO_UNIX_S: u64 = 2_208_988_800;

/// An NTP time tag as a system time (`None` for 0 and 1: immediately).
pub fn time_of_tag(tag: u64) -> Option<SystemTime> {
    if tag <= 1 {
        return None;
    }
    let secs = (tag >> 32).checked_sub(NTP_TO_UNIX_S)?;
    let nanos = ((tag & 0xFFFF_FFFF) * 1_000_000_000) >> 32;
    UNIX_EPOCH.checked_add(Duration::from_secs(secs) + Duration::from_nanos(nanos))
}

/// A system time as an NTP time tag (for senders and tests).
pub fn tag_of_time(t: SystemTime) -> u64 {
    let d = t.duration_since(UNIX_EPOCH).unwrap_or_default();
    let frac = (u64::from(d.subsec_nanos()) << 32) / 1_000_000_000;
    ((d.as_secs() + NTP_TO_UNIX_S) << 32) | frac
}

#[cfg(test)]
mod tests {
    use super::*;

    fn msg(address: &str, args: Vec<Arg>) -> Message {
        Message {
            address: address.into(),
            args,
        }
    }

    #[test]
    fn every_address_routes_to_its_action() {
        let none = Renames::new();
        let cases = [
            (
                msg(
                    "/marchlab/set",
                    vec![
                        Arg::Str("uColor".into()),
                        Arg::Float(1.0),
                        Arg::Int(0),
                        Arg::Double(0.5),
                    ],
                ),
                Action::Set("uColor".into(), vec![1.0, 0.0, 0.5]),
            ),
            (
                msg(
                    "/marchlab/set",
                    vec![Arg::Str("uSky".into()), Arg::Color([255, 0, 51, 255])],
                ),
                Action::Set("uSky".into(), vec![1.0, 0.0, 0.2, 1.0]),
            ),
            (
                msg(
                    "/marchlab/set",
                    vec![Arg::Str("uFog".into()), Arg::Bool(true)],
                ),
                Action::Set("uFog".into(), vec![1.0]),
            ),
            (
                msg("/marchlab/preset", vec![Arg::Str("fractal".into())]),
                Action::Preset("fractal".into()),
            ),
            (
                msg("/marchlab/time", vec![Arg::Float(12.5)]),
                Action::Time(12.5),
            ),
            (
                msg("/marchlab/tempo", vec![Arg::Int(128)]),
                Action::Tempo(128.0),
            ),
            (msg("/marchlab/tap", vec![]), Action::Tap),
            (msg("/marchlab/play", vec![]), Action::Play),
            (msg("/marchlab/pause", vec![]), Action::Pause),
            (
                msg("/uBlend", vec![Arg::Float(0.5)]),
                Action::Set("uBlend".into(), vec![0.5]),
            ),
        ];
        for (m, want) in cases {
            assert_eq!(route(&m, &none), Ok(want), "{}", m.address);
        }
    }

    #[test]
    fn a_preset_can_rename_an_address() {
        let renames = Renames::from([("/fader/1".to_string(), "uBlend".to_string())]);
        let m = msg("/fader/1", vec![Arg::Float(0.25)]);
        assert_eq!(
            route(&m, &renames),
            Ok(Action::Set("uBlend".into(), vec![0.25]))
        );
        assert!(
            route(&m, &Renames::new()).is_err(),
            "unrenamed, a nested address names nothing"
        );
    }

    #[test]
    fn wrong_arguments_say_what_the_address_takes() {
        let none = Renames::new();
        for m in [
            msg("/marchlab/set", vec![Arg::Float(1.0)]),
            msg("/marchlab/set", vec![Arg::Str("uBlend".into())]),
            msg(
                "/marchlab/set",
                vec![Arg::Str("uBlend".into()), Arg::Str("x".into())],
            ),
            msg("/marchlab/preset", vec![Arg::Int(1)]),
            msg("/marchlab/time", vec![Arg::Float(-1.0)]),
            msg("/marchlab/time", vec![Arg::Float(f32::NAN)]),
            msg("/marchlab/tempo", vec![Arg::Float(1.0), Arg::Float(2.0)]),
            msg("/uBlend", vec![]),
            msg("/uBlend", vec![Arg::Blob(vec![1])]),
            msg("/marchlab/warp", vec![]),
            msg("/", vec![Arg::Float(1.0)]),
        ] {
            assert!(route(&m, &none).is_err(), "{m:?}");
        }
    }

    #[test]
    fn bundles_flatten_with_their_time_tags_and_nested_ones_keep_their_own() {
        let later = SystemTime::now() + Duration::from_secs(60);
        let tag = tag_of_time(later);
        let p = Packet::Bundle(
            1,
            vec![
                Packet::Message(msg("/a", vec![])),
                Packet::Message(msg("/b", vec![])),
                Packet::Bundle(tag, vec![Packet::Message(msg("/c", vec![]))]),
            ],
        );
        let flat = flatten(p);
        assert_eq!(flat.len(), 2);
        let (due, late) = &flat[0];
        assert_eq!(late[0].address, "/c");
        let err = due.unwrap().duration_since(later).unwrap_or_default();
        assert!(err < Duration::from_micros(1), "{err:?}");
        assert_eq!(flat[1].0, None);
        assert_eq!(flat[1].1.len(), 2, "a bundle's messages stay together");
    }

    #[test]
    fn time_tags_round_trip_to_a_nanosecond() {
        let t = UNIX_EPOCH + Duration::new(1_800_000_000, 123_456_789);
        let back = time_of_tag(tag_of_time(t)).unwrap();
        let d = back.duration_since(t).unwrap_or_else(|e| e.duration());
        assert!(d <= Duration::from_nanos(1), "{d:?}");
        assert_eq!(time_of_tag(1), None);
        assert_eq!(time_of_tag(0), None);
    }
}
