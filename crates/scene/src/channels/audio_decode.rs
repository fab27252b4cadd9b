//! Decoding a user's music file (WAV, MP3, OGG Vorbis or FLAC) to mono samples with
//! symphonia: the container is probed from its bytes (the extension is only a hint), the
//! first audio track is decoded whole and its channels mixed to one.

use std::path::Path;

use symphonia::core::audio::SampleBuffer;
use symphonia::core::codecs::{DecoderOptions, CODEC_TYPE_NULL};
use symphonia::core::errors::Error;
use symphonia::core::formats::FormatOptions;
use symphonia::core::io::MediaSourceStream;
use symphonia::core::meta::MetadataOptions;
use symphonia::core::probe::Hint;

/// The most samples a music file may decode to (about 100 minutes at 44.1 kHz): past it the
/// file is refused rather than filling memory.
const MAX_SAMPLES: usize = 1 << 28;

/// The file's first audio track: its rate and its samples, channels mixed. The error is
/// the decoder's message, or the header field that makes the file unusable.
pub(super) fn decode(file: &Path) -> Result<(u32, Vec<f32>), String> {
    let bytes_head = read_head(file)?;
    if let Some(why) = wav_header_problem(&bytes_head) {
        return Err(format!("not a usable sound file: {why}"));
    }
    // The decoder trusts header fields it was not written for (a zero rate is a panic in
    // its time base): a panic is this file's error, never the process's end.
    std::panic::catch_unwind(|| decode_checked(file)).unwrap_or_else(|_| {
        Err(
            "not a usable sound file: its header is inconsistent (the decoder gave up on it)"
                .into(),
        )
    })
}

/// The first 4 KiB: enough for a WAV's `fmt ` chunk.
fn read_head(file: &Path) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let mut head = Vec::new();
    std::fs::File::open(file)
        .and_then(|f| f.take(4096).read_to_end(&mut head))
        .map_err(|e| e.to_string())?;
    Ok(head)
}

/// What makes a RIFF WAVE header unusable: a zero rate, zero channels or zero bits.
fn wav_header_problem(head: &[u8]) -> Option<String> {
    if head.len() < 12 || &head[0..4] != b"RIFF" || &head[8..12] != b"WAVE" {
        return None;
    }
    let mut at = 12;
    while at + 8 <= head.len() {
        let id = &head[at..at + 4];
        let size = u32::from_le_bytes([head[at + 4], head[at + 5], head[at + 6], head[at + 7]]);
        if id == b"fmt " {
            let f = &head[at + 8..];
            if f.len() < 16 {
                return Some("its fmt chunk is truncated".into());
            }
            let channels = u16::from_le_bytes([f[2], f[3]]);
            let rate = u32::from_le_bytes([f[4], f[5], f[6], f[7]]);
            let bits = u16::from_le_bytes([f[14], f[15]]);
            return match (channels, rate, bits) {
                (0, _, _) => Some("its channel count is 0".into()),
                (_, 0, _) => Some("its sample rate is 0".into()),
                (_, _, 0) => Some("its bits per sample is 0".into()),
                _ => None,
            };
        }
        at += 8 + size as usize + (size as usize & 1);
    }
    None
}

fn decode_checked(file: &Path) -> Result<(u32, Vec<f32>), String> {
    let src = std::fs::File::open(file).map_err(|e| e.to_string())?;
    let stream = MediaSourceStream::new(Box::new(src), Default::default());
    let mut hint = Hint::new();
    if let Some(ext) = file.extension().and_then(|e| e.to_str()) {
        hint.with_extension(ext);
    }
    let probed = symphonia::default::get_probe()
        .format(
            &hint,
            stream,
            // Gapless: the encoder's delay and padding are trimmed, as browsers and ffmpeg
            // trim them, so an MP3's sample k is the source's sample k.
            &FormatOptions {
                enable_gapless: true,
                ..Default::default()
            },
            &MetadataOptions::default(),
        )
        .map_err(|e| format!("not a sound file marchlab reads ({e})"))?;
    let mut format = probed.format;
    let track = format
        .tracks()
        .iter()
        .find(|t| t.codec_params.codec != CODEC_TYPE_NULL)
        .ok_or("the file has no audio track")?;
    let track_id = track.id;
    let rate = track
        .codec_params
        .sample_rate
        .filter(|r| *r > 0)
        .ok_or("not a usable sound file: its sample rate is missing or 0")?;
    let mut decoder = symphonia::default::get_codecs()
        .make(&track.codec_params, &DecoderOptions::default())
        .map_err(|e| format!("its codec is not one marchlab decodes ({e})"))?;
    let mut samples = Vec::new();
    loop {
        let packet = match format.next_packet() {
            Ok(p) => p,
            Err(Error::IoError(e)) if e.kind() == std::io::ErrorKind::UnexpectedEof => break,
            Err(Error::ResetRequired) => break,
            Err(e) => return Err(e.to_string()),
        };
        if packet.track_id() != track_id {
            continue;
        }
        let decoded = match decoder.decode(&packet) {
            Ok(d) => d,
            // A damaged packet is skipped, as players do; the rest still plays.
            Err(Error::DecodeError(_)) => continue,
            Err(e) => return Err(e.to_string()),
        };
        let spec = *decoded.spec();
        let channels = spec.channels.count().max(1);
        let mut buf = SampleBuffer::<f32>::new(decoded.capacity() as u64, spec);
        buf.copy_interleaved_ref(decoded);
        samples.extend(
            buf.samples()
                .chunks(channels)
                .map(|c| c.iter().sum::<f32>() / c.len() as f32),
        );
        if samples.len() > MAX_SAMPLES {
            return Err(format!("not a usable sound file: it decodes to more than {MAX_SAMPLES} samples; cut it shorter"));
        }
    }
    if samples.is_empty() {
        return Err("the file decodes to no samples".into());
    }
    Ok((rate, samples))
}
