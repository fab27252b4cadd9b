//! OSC 1.0 packets (and 1.1's `T F N I` tags): decoding with an error for every malformed
//! packet (never a panic), and encoding for tests and tools. Strings are NUL-terminated and
//! padded to 4 bytes; numbers are big-endian.

/// One argument.
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// `i`
    Int(i32),
    /// `h`
    Long(i64),
    /// `f`
    Float(f32),
    /// `d`
    Double(f64),
    /// `s`
    Str(String),
    /// `S`
    Symbol(String),
    /// `b`
    Blob(Vec<u8>),
    /// `t`
    Time(u64),
    /// `c`
    Char(char),
    /// `r`: red, green, blue, alpha
    Color([u8; 4]),
    /// `m`: port, status, data1, data2
    Midi([u8; 4]),
    /// `T` / `F`
    Bool(bool),
    /// `N`
    Nil,
    /// `I`
    Impulse,
    /// `[ … ]`
    Array(Vec<Arg>),
}

/// A message: an address and its arguments.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// `/marchlab/set`, `/uBlend`, …
    pub address: String,
    /// The arguments in order.
    pub args: Vec<Arg>,
}

/// A packet: a message or a bundle of packets with a time tag.
#[derive(Clone, Debug, PartialEq)]
pub enum Packet {
    /// One message.
    Message(Message),
    /// `#bundle`: NTP time tag (1: immediately) and its elements.
    Bundle(u64, Vec<Packet>),
}

/// Why a packet is malformed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DecodeError {
    /// The data ends inside something.
    #[error("truncated: {0} needs more bytes than the packet has")]
    Truncated(&'static str),
    /// A packet's size is not a multiple of 4.
    #[error("size {0} is not a multiple of 4")]
    Unaligned(usize),
    /// The address does not start with `/` (or `#bundle`).
    #[error("address `{0}` does not start with /")]
    Address(String),
    /// The type tags do not start with `,`.
    #[error("type tags do not start with ,")]
    NoTags,
    /// An unknown type tag.
    #[error("unknown type tag `{0}`")]
    Tag(char),
    /// A string is not UTF-8.
    #[error("a string is not UTF-8")]
    Utf8,
    /// `[` without `]`, or `]` without `[`.
    #[error("unbalanced [ ] in the type tags")]
    Array,
    /// Bundles inside bundles deeper than [`MAX_DEPTH`].
    #[error("bundles nested deeper than {MAX_DEPTH}")]
    Depth,
}

/// Deepest nesting of bundles (and arrays) accepted.
pub const MAX_DEPTH: usize = 8;

/// Decode one UDP datagram.
pub fn decode(data: &[u8]) -> Result<Packet, DecodeError> {
    decode_at(data, 0)
}

fn decode_at(data: &[u8], depth: usize) -> Result<Packet, DecodeError> {
    if depth > MAX_DEPTH {
        return Err(DecodeError::Depth);
    }
    if !data.len().is_multiple_of(4) {
        return Err(DecodeError::Unaligned(data.len()));
    }
    let mut r = Reader { data, at: 0 };
    let address = r.string("the address")?;
    if address == "#bundle" {
        let tag = r.u64("the time tag")?;
        let mut elements = Vec::new();
        while !r.done() {
            let size = r.i32("an element's size")?;
            let size = usize::try_from(size).map_err(|_| DecodeError::Truncated("an element"))?;
            let body = r.take(size, "an element")?;
            elements.push(decode_at(body, depth + 1)?);
        }
        return Ok(Packet::Bundle(tag, elements));
    }
    if !address.starts_with('/') {
        return Err(DecodeError::Address(address));
    }
    // A message without type tags (OSC 1.0's old senders) has no arguments.
    if r.done() {
        return Ok(Packet::Message(Message {
            address,
            args: Vec::new(),
        }));
    }
    let tags = r.string("the type tags")?;
    let tags = tags.strip_prefix(',').ok_or(DecodeError::NoTags)?;
    let mut chars = tags.chars();
    let args = args_of(&mut chars, &mut r, 0)?;
    Ok(Packet::Message(Message { address, args }))
}

fn args_of(
    tags: &mut std::str::Chars<'_>,
    r: &mut Reader<'_>,
    depth: usize,
) -> Result<Vec<Arg>, DecodeError> {
    let mut args = Vec::new();
    while let Some(tag) = tags.next() {
        args.push(match tag {
            'i' => Arg::Int(r.i32("an int")?),
            'h' => Arg::Long(r.u64("an int64")? as i64),
            'f' => Arg::Float(f32::from_bits(r.i32("a float")? as u32)),
            'd' => Arg::Double(f64::from_bits(r.u64("a double")?)),
            's' => Arg::Str(r.string("a string")?),
            'S' => Arg::Symbol(r.string("a symbol")?),
            'b' => {
                let n = r.i32("a blob's size")?;
                let n = usize::try_from(n).map_err(|_| DecodeError::Truncated("a blob"))?;
                let bytes = r.take(n, "a blob")?.to_vec();
                r.skip(pad(n) - n, "a blob's padding")?;
                Arg::Blob(bytes)
            }
            't' => Arg::Time(r.u64("a time tag")?),
            'c' => Arg::Char(char::from_u32(r.i32("a char")? as u32).ok_or(DecodeError::Utf8)?),
            'r' => Arg::Color(r.i32("a colour")?.to_be_bytes()),
            'm' => Arg::Midi(r.i32("a MIDI message")?.to_be_bytes()),
            'T' => Arg::Bool(true),
            'F' => Arg::Bool(false),
            'N' => Arg::Nil,
            'I' => Arg::Impulse,
            '[' if depth < MAX_DEPTH => Arg::Array(args_of(tags, r, depth + 1)?),
            '[' => return Err(DecodeError::Depth),
            ']' if depth > 0 => return Ok(args),
            ']' => return Err(DecodeError::Array),
            other => return Err(DecodeError::Tag(other)),
        });
    }
    if depth > 0 {
        return Err(DecodeError::Array);
    }
    Ok(args)
}

/// Bytes of `n` padded to 4.
fn pad(n: usize) -> usize {
    n.div_ceil(4) * 4
}

struct Reader<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], DecodeError> {
        let end = self.at.checked_add(n).ok_or(DecodeError::Truncated(what))?;
        let bytes = self
            .data
            .get(self.at..end)
            .ok_or(DecodeError::Truncated(what))?;
        self.at = end;
        Ok(bytes)
    }

    fn skip(&mut self, n: usize, what: &'static str) -> Result<(), DecodeError> {
        self.take(n, what).map(|_| ())
    }

    fn i32(&mut self, what: &'static str) -> Result<i32, DecodeError> {
        let b = self.take(4, what)?;
        Ok(i32::from_be_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn u64(&mut self, what: &'static str) -> Result<u64, DecodeError> {
        let b = self.take(8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_be_bytes(a))
    }

    fn string(&mut self, what: &'static str) -> Result<String, DecodeError> {
        let rest = &self.data[self.at.min(self.data.len())..];
        let len = rest
            .iter()
            .position(|b| *b == 0)
            .ok_or(DecodeError::Truncated(what))?;
        let text = std::str::from_utf8(&rest[..len]).map_err(|_| DecodeError::Utf8)?;
        self.skip(pad(len + 1), what)?;
        Ok(text.to_string())
    }
}

/// Encode a packet (what a sender writes).
pub fn encode(packet: &Packet) -> Vec<u8> {
    let mut out = Vec::new();
    match packet {
        Packet::Message(m) => {
            put_string(&mut out, &m.address);
            let mut tags = String::from(",");
            let mut body = Vec::new();
            for a in &m.args {
                put_arg(&mut tags, &mut body, a);
            }
            put_string(&mut out, &tags);
            out.extend(body);
        }
        Packet::Bundle(tag, elements) => {
            put_string(&mut out, "#bundle");
            out.extend(tag.to_be_bytes());
            for e in elements {
                let bytes = encode(e);
                out.extend((bytes.len() as i32).to_be_bytes());
                out.extend(bytes);
            }
        }
    }
    out
}

fn put_string(out: &mut Vec<u8>, s: &str) {
    out.extend(s.as_bytes());
    out.resize(out.len() + pad(s.len() + 1) - s.len(), 0);
}

fn put_arg(tags: &mut String, body: &mut Vec<u8>, a: &Arg) {
    match a {
        Arg::Int(v) => (tags.push('i'), body.extend(v.to_be_bytes())).1,
        Arg::Long(v) => (tags.push('h'), body.extend(v.to_be_bytes())).1,
        Arg::Float(v) => (tags.push('f'), body.extend(v.to_be_bytes())).1,
        Arg::Double(v) => (tags.push('d'), body.extend(v.to_be_bytes())).1,
        Arg::Str(s) => (tags.push('s'), put_string(body, s)).1,
        Arg::Symbol(s) => (tags.push('S'), put_string(body, s)).1,
        Arg::Blob(b) => {
            tags.push('b');
            body.extend((b.len() as i32).to_be_bytes());
            body.extend(b);
            body.resize(body.len() + pad(b.len()) - b.len(), 0);
        }
        Arg::Time(v) => (tags.push('t'), body.extend(v.to_be_bytes())).1,
        Arg::Char(c) => (tags.push('c'), body.extend((*c as u32).to_be_bytes())).1,
        Arg::Color(c) => (tags.push('r'), body.extend(c)).1,
        Arg::Midi(m) => (tags.push('m'), body.extend(m)).1,
        Arg::Bool(b) => tags.push(if *b { 'T' } else { 'F' }),
        Arg::Nil => tags.push('N'),
        Arg::Impulse => tags.push('I'),
        Arg::Array(items) => {
            tags.push('[');
            for i in items {
                put_arg(tags, body, i);
            }
            tags.push(']');
        }
    }
}

#[cfg(test)]
#[path = "codec_tests.rs"]
mod tests;
