use super::*;

fn every_tag() -> Message {
    Message {
        address: "/marchlab/set".into(),
        args: vec![
            Arg::Int(-7),
            Arg::Long(1 << 40),
            Arg::Float(0.5),
            Arg::Double(-2.25),
            Arg::Str("uBlend".into()),
            Arg::Symbol("abc".into()),
            Arg::Blob(vec![1, 2, 3, 4, 5]),
            Arg::Time(1),
            Arg::Char('x'),
            Arg::Color([255, 128, 0, 255]),
            Arg::Midi([0, 0xB0, 1, 64]),
            Arg::Bool(true),
            Arg::Bool(false),
            Arg::Nil,
            Arg::Impulse,
            Arg::Array(vec![Arg::Float(1.0), Arg::Array(vec![Arg::Int(2)])]),
        ],
    }
}

#[test]
fn the_specs_example_message_decodes_byte_for_byte() {
    // OSC 1.0 spec: "/oscillator/4/frequency" ",f" 440.0
    let mut bytes = b"/oscillator/4/frequency\0".to_vec();
    bytes.extend(b",f\0\0");
    bytes.extend([0x43, 0xdc, 0x00, 0x00]);
    let expected = Packet::Message(Message {
        address: "/oscillator/4/frequency".into(),
        args: vec![Arg::Float(440.0)],
    });
    assert_eq!(decode(&bytes), Ok(expected.clone()));
    assert_eq!(encode(&expected), bytes);
}

#[test]
fn every_type_tag_round_trips() {
    let p = Packet::Message(every_tag());
    let bytes = encode(&p);
    assert_eq!(bytes.len() % 4, 0);
    assert_eq!(decode(&bytes), Ok(p));
}

#[test]
fn nested_bundles_round_trip_with_their_time_tags() {
    let inner = Packet::Bundle(42 << 32, vec![Packet::Message(every_tag())]);
    let p = Packet::Bundle(
        1,
        vec![
            Packet::Message(Message {
                address: "/uBlend".into(),
                args: vec![Arg::Float(0.25)],
            }),
            inner,
        ],
    );
    assert_eq!(decode(&encode(&p)), Ok(p));
}

#[test]
fn every_truncation_is_an_error_never_a_panic() {
    let bytes = encode(&Packet::Bundle(1, vec![Packet::Message(every_tag())]));
    // The one prefix that is a packet: the header alone, an empty bundle.
    let header = 16;
    assert_eq!(decode(&bytes[..header]), Ok(Packet::Bundle(1, vec![])));
    for n in (0..bytes.len()).filter(|n| *n != header) {
        assert!(decode(&bytes[..n]).is_err(), "prefix of {n} bytes decoded");
    }
}

#[test]
fn malformed_packets_say_what_is_wrong() {
    let cases: Vec<(Vec<u8>, DecodeError)> = vec![
        (b"abc\0".to_vec(), DecodeError::Address("abc".into())),
        (b"/a\0\0i\0\0\0".to_vec(), DecodeError::NoTags),
        (b"/a\0\0,q\0\0".to_vec(), DecodeError::Tag('q')),
        (b"/a\0\0,i\0\0".to_vec(), DecodeError::Truncated("an int")),
        (b"/a\0\0,[i\0\0\0\0\0".to_vec(), DecodeError::Array),
        (b"/a\0\0,]\0\0".to_vec(), DecodeError::Array),
        (b"/ab".to_vec(), DecodeError::Unaligned(3)),
        (b"/a\xff\0".to_vec(), DecodeError::Utf8),
    ];
    for (bytes, want) in cases {
        assert_eq!(decode(&bytes), Err(want), "{bytes:?}");
    }
}

#[test]
fn a_message_without_type_tags_has_no_arguments() {
    assert_eq!(
        decode(b"/marchlab/tap\0\0\0"),
        Ok(Packet::Message(Message {
            address: "/marchlab/tap".into(),
            args: vec![]
        }))
    );
}

#[test]
fn deep_nesting_is_refused() {
    let mut p = Packet::Message(Message {
        address: "/a".into(),
        args: vec![],
    });
    for _ in 0..=MAX_DEPTH {
        p = Packet::Bundle(1, vec![p]);
    }
    assert_eq!(decode(&encode(&p)), Err(DecodeError::Depth));
}

#[test]
fn random_bytes_never_panic() {
    // A fixed xorshift sequence: reproducible, and it reaches the bundle and tag paths
    // because every tenth packet starts from a valid one and is then damaged.
    let valid = encode(&Packet::Bundle(1, vec![Packet::Message(every_tag())]));
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    };
    for i in 0..5000 {
        let mut bytes = if i % 10 == 0 {
            valid.clone()
        } else {
            let n = (next() % 64) as usize * 4;
            (0..n).map(|_| next() as u8).collect()
        };
        if !bytes.is_empty() {
            let at = (next() as usize) % bytes.len();
            bytes[at] = next() as u8;
        }
        let _ = decode(&bytes);
    }
}
