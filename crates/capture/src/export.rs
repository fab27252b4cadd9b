//! Animation files from rendered frames: GIF (the image crate's encoder, NeuQuant palettes,
//! looping forever), APNG (the png crate) and MP4 / WebM / MKV through an `ffmpeg` process
//! (raw RGBA frames on its stdin); GIF and APNG encode on a thread while the next frame
//! renders. Every file is staged by [`marchlab_output::Staged`] (a hidden part file beside
//! the asked one, renamed into place only when complete; removed on error, drop or
//! interrupt), so a failed or interrupted render never leaves a half-written file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// Why an animation could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The asked name is a folder.
    #[error("{}: is a folder; give a file in it, e.g. {}/out.gif", path.display(), path.display())]
    Folder {
        /// The asked file.
        path: PathBuf,
    },
    /// An extension no writer takes.
    #[error("{}: unknown animation format; use .gif, .png (APNG), .mp4, .webm, .mkv or a %04d PNG pattern", path.display())]
    Format {
        /// The asked file.
        path: PathBuf,
    },
    /// A video format without ffmpeg.
    #[error("{}: {ext} needs ffmpeg on PATH, which was not found ({cause}); install it (Debian: apt install ffmpeg) or write .gif, .png (APNG) or a %04d PNG sequence, which need nothing", path.display())]
    NoFfmpeg {
        /// The asked file.
        path: PathBuf,
        /// Its extension.
        ext: String,
        /// The OS's reason.
        cause: std::io::Error,
    },
    /// ffmpeg refused or failed.
    #[error("{}: ffmpeg failed: {message}", path.display())]
    Ffmpeg {
        /// The asked file.
        path: PathBuf,
        /// Its status and last words.
        message: String,
    },
    /// The encoder failed.
    #[error("{}: cannot encode: {message}", path.display())]
    Encode {
        /// The asked file.
        path: PathBuf,
        /// The encoder's reason.
        message: String,
    },
    /// Writing or renaming failed.
    #[error("{}: cannot write: {cause}", path.display())]
    Io {
        /// The asked file.
        path: PathBuf,
        /// The OS's reason.
        cause: std::io::Error,
    },
    /// Staging or moving the file into place failed.
    #[error(transparent)]
    Output(#[from] marchlab_output::OutputError),
}

/// The container a path asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Container {
    /// Animated GIF.
    Gif,
    /// Animated PNG.
    Apng,
    /// A video through ffmpeg (the extension picks the muxer).
    Video,
}

impl Container {
    /// The container `path`'s extension names (`.png` only for more than one frame).
    pub fn of(path: &Path, frames: u32) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "gif" => Some(Self::Gif),
            "png" if frames > 1 => Some(Self::Apng),
            "mp4" | "webm" | "mkv" => Some(Self::Video),
            _ => None,
        }
    }
}

/// Frames going into one file.
pub struct AnimationWriter {
    path: PathBuf,
    staged: Option<marchlab_output::Staged>,
    sink: Option<Sink>,
    warnings: Vec<String>,
}

enum Sink {
    /// GIF or APNG, encoded on a thread of its own while the next frame renders.
    Thread(Encoding),
    Video(Ffmpeg),
}

/// Why an encoder or its thread stopped (the image crate's, png's, or a thread's reason).
type Failure = Box<dyn std::error::Error + Send + Sync>;

/// An in-process encoder: one frame at a time, then the end of the file.
trait Encoder: Send {
    fn frame(&mut self, rgba: Vec<u8>) -> Result<(), Failure>;
    fn end(self: Box<Self>) -> Result<(), Failure>;
}

struct Gif {
    enc: image::codecs::gif::GifEncoder<std::fs::File>,
    size: (u32, u32),
    fps: f64,
    next: u32,
}

impl Encoder for Gif {
    fn frame(&mut self, rgba: Vec<u8>) -> Result<(), Failure> {
        let img = image::RgbaImage::from_raw(self.size.0, self.size.1, rgba).ok_or("frame size")?;
        let delay_cs = gif_delay_cs(self.fps, self.next);
        self.next += 1;
        let delay = image::Delay::from_numer_denom_ms(delay_cs * 10, 1);
        self.enc
            .encode_frame(image::Frame::from_parts(img, 0, 0, delay))
            .map_err(Into::into)
    }

    fn end(self: Box<Self>) -> Result<(), Failure> {
        drop(self.enc);
        Ok(())
    }
}

struct Apng(png::Writer<std::io::BufWriter<std::fs::File>>);

impl Encoder for Apng {
    fn frame(&mut self, rgba: Vec<u8>) -> Result<(), Failure> {
        self.0.write_image_data(&rgba).map_err(Into::into)
    }

    fn end(self: Box<Self>) -> Result<(), Failure> {
        self.0.finish().map_err(Into::into)
    }
}

/// The encoding thread: frames in (two queued at most), its verdict when joined.
struct Encoding {
    frames: Option<std::sync::mpsc::SyncSender<Vec<u8>>>,
    done: Option<std::thread::JoinHandle<Result<(), Failure>>>,
}

impl Encoding {
    fn start(mut encoder: Box<dyn Encoder>) -> Result<Self, Failure> {
        let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<u8>>(2);
        let done = std::thread::Builder::new()
            .name("marchlab-encode".into())
            .spawn(move || {
                for frame in rx {
                    encoder.frame(frame)?;
                }
                encoder.end()
            })
            .map_err(|e| format!("cannot start the encoding thread: {e}"))?;
        Ok(Self {
            frames: Some(tx),
            done: Some(done),
        })
    }

    fn push(&mut self, rgba: &[u8]) -> Result<(), Failure> {
        let sent = self.frames.as_ref().map(|tx| tx.send(rgba.to_vec()));
        match sent {
            Some(Ok(())) => Ok(()),
            // The thread stopped: its error says why.
            _ => Err(self
                .join()
                .err()
                .unwrap_or_else(|| "the encoder stopped".into())),
        }
    }

    fn join(&mut self) -> Result<(), Failure> {
        drop(self.frames.take());
        match self.done.take().map(|h| h.join()) {
            Some(Ok(result)) => result,
            Some(Err(_)) => Err("the encoding thread panicked".into()),
            None => Err("the file is finished".into()),
        }
    }
}

/// The ffmpeg process; one dropped unfinished (an error mid-render) is stopped.
struct Ffmpeg(Option<Child>);

impl Drop for Ffmpeg {
    fn drop(&mut self) {
        if let Some(mut child) = self.0.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

impl AnimationWriter {
    /// Start `path` for `frames` frames of `size` at `fps`; an APNG carries `text` as its
    /// text chunks (GIF and video have no place for them: [`Self::warnings`] says so).
    pub fn create(
        path: &Path,
        size: (u32, u32),
        fps: f64,
        frames: u32,
        text: &[(String, String)],
    ) -> Result<Self, ExportError> {
        if path.is_dir() {
            return Err(ExportError::Folder { path: path.into() });
        }
        let container =
            Container::of(path, frames).ok_or_else(|| ExportError::Format { path: path.into() })?;
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_string())
            .unwrap_or_default();
        let staged = marchlab_output::Staged::reserve(path)?;
        let tmp = staged.part().to_path_buf();
        let io = |cause| ExportError::Io {
            path: path.into(),
            cause,
        };
        let encode = |message: String| ExportError::Encode {
            path: path.into(),
            message,
        };
        let mut warnings = delay_warnings(container, fps);
        let sink = match container {
            Container::Gif => {
                let file = std::fs::File::create(&tmp).map_err(io)?;
                let mut enc = image::codecs::gif::GifEncoder::new_with_speed(file, 10);
                enc.set_repeat(image::codecs::gif::Repeat::Infinite)
                    .map_err(|e| encode(e.to_string()))?;
                let gif = Gif {
                    enc,
                    size,
                    fps,
                    next: 0,
                };
                Sink::Thread(Encoding::start(Box::new(gif)).map_err(|e| encode(e.to_string()))?)
            }
            Container::Apng => {
                let file = std::fs::File::create(&tmp).map_err(io)?;
                let mut enc = png::Encoder::new(std::io::BufWriter::new(file), size.0, size.1);
                enc.set_color(png::ColorType::Rgba);
                enc.set_depth(png::BitDepth::Eight);
                let (num, den) = delay_fraction(fps);
                let setup = enc
                    .set_animated(frames, 0)
                    .and_then(|()| enc.set_frame_delay(num, den));
                setup.map_err(|e| encode(e.to_string()))?;
                for (k, v) in text {
                    enc.add_itxt_chunk(k.clone(), v.clone())
                        .map_err(|e| encode(e.to_string()))?;
                }
                let writer = enc.write_header().map_err(|e| encode(e.to_string()))?;
                Sink::Thread(
                    Encoding::start(Box::new(Apng(writer))).map_err(|e| encode(e.to_string()))?,
                )
            }
            Container::Video => {
                Sink::Video(Ffmpeg(Some(spawn_ffmpeg(path, &tmp, &ext, size, fps)?)))
            }
        };
        if container != Container::Apng && !text.is_empty() {
            warnings.push(format!(
                "note: {}: .{ext} has no place for the render parameters; write .png (APNG) to keep them",
                path.display()
            ));
        }
        Ok(Self {
            path: path.into(),
            staged: Some(staged),
            sink: Some(sink),
            warnings,
        })
    }

    /// What the file cannot show as asked (a clamped frame delay, parameters left out).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Add one frame: RGBA8, top row first, `size` as created.
    pub fn push(&mut self, rgba: &[u8]) -> Result<(), ExportError> {
        let encode = |message: String| ExportError::Encode {
            path: self.path.clone(),
            message,
        };
        let Some(sink) = self.sink.as_mut() else {
            return Err(encode("the file is finished".into()));
        };
        match sink {
            Sink::Thread(encoding) => encoding.push(rgba).map_err(|e| encode(e.to_string())),
            Sink::Video(Ffmpeg(child)) => {
                let stdin = child
                    .as_mut()
                    .and_then(|c| c.stdin.as_mut())
                    .ok_or_else(|| encode("ffmpeg's stdin".into()))?;
                stdin.write_all(rgba).map_err(|e| ExportError::Ffmpeg {
                    path: self.path.clone(),
                    message: format!("it stopped reading frames ({e})"),
                })
            }
        }
    }

    /// Close the file and move it to the asked name.
    pub fn finish(mut self) -> Result<PathBuf, ExportError> {
        let path = self.path.clone();
        let encode = |message: String| ExportError::Encode {
            path: path.clone(),
            message,
        };
        let done = match self.sink.take() {
            None => Err(encode("the file is finished".into())),
            Some(Sink::Thread(mut encoding)) => encoding.join().map_err(|e| encode(e.to_string())),
            Some(Sink::Video(mut ffmpeg)) => match ffmpeg.0.take() {
                None => Err(encode("ffmpeg is gone".into())),
                Some(mut child) => {
                    drop(child.stdin.take());
                    match child.wait_with_output() {
                        Ok(out) if out.status.success() => Ok(()),
                        Ok(out) => Err(ExportError::Ffmpeg {
                            path: path.clone(),
                            message: format!(
                                "{}: {}",
                                out.status,
                                String::from_utf8_lossy(&out.stderr).trim()
                            ),
                        }),
                        Err(cause) => Err(ExportError::Io {
                            path: path.clone(),
                            cause,
                        }),
                    }
                }
            },
        };
        done?;
        let staged = self
            .staged
            .take()
            .ok_or_else(|| encode("the file is finished".into()))?;
        Ok(staged.commit()?)
    }
}

/// A writer dropped before [`AnimationWriter::finish`] (or failing in it) leaves no file:
/// the encoder or ffmpeg stops first, then the staged part file goes with `staged`.
impl Drop for AnimationWriter {
    fn drop(&mut self) {
        drop(self.sink.take());
        drop(self.staged.take());
    }
}

/// The shortest GIF delay browsers honour, in hundredths of a second (50 fps).
pub const GIF_MIN_DELAY_CS: u32 = 2;

/// GIF frame `k`'s delay in hundredths of a second: the ends of frames fall at the nearest
/// hundredth to k / fps, so the clip keeps `fps` on average (30 fps: 3, 3, 4, 3, 3, 4, …);
/// at least [`GIF_MIN_DELAY_CS`].
pub fn gif_delay_cs(fps: f64, k: u32) -> u32 {
    let end = |k: u32| (100.0 * f64::from(k) / fps).round();
    ((end(k + 1) - end(k)) as u32).max(GIF_MIN_DELAY_CS)
}

/// 1 / fps as an APNG delay fraction (numerator, denominator of seconds, each at most
/// 65535): exact where such a fraction exists (29.97 fps: 100/2997), else the nearest
/// (continued fractions), clamped to 1/65535 .. 65535 s.
pub fn delay_fraction(fps: f64) -> (u16, u16) {
    let max = f64::from(u16::MAX);
    let delay = 1.0 / fps;
    if delay >= max {
        return (u16::MAX, 1);
    }
    if delay <= 1.0 / max {
        return (1, u16::MAX);
    }
    // Best rational approximation with both terms within u16 (convergents of delay).
    let (mut p0, mut q0, mut p1, mut q1) = (0.0f64, 1.0f64, 1.0f64, 0.0f64);
    let mut x = delay;
    let mut best = ((delay.round()).max(1.0), 1.0);
    for _ in 0..40 {
        let a = x.floor();
        let (p2, q2) = (a * p1 + p0, a * q1 + q0);
        if p2 > max || q2 > max {
            break;
        }
        if p2 > 0.0 {
            best = (p2, q2);
        }
        (p0, q0, p1, q1) = (p1, q1, p2, q2);
        let frac = x - a;
        if frac < 1e-12 || (p2 / q2 - delay).abs() < 1e-15 {
            break;
        }
        x = 1.0 / frac;
    }
    (best.0 as u16, best.1 as u16)
}

/// What `container` cannot show of `fps` exactly: a warning per clamped delay.
fn delay_warnings(container: Container, fps: f64) -> Vec<String> {
    match container {
        Container::Gif if 100.0 / fps < f64::from(GIF_MIN_DELAY_CS) => vec![format!(
            "warning: GIF delays are at least {GIF_MIN_DELAY_CS}/100 s: {fps} fps plays at {} fps (slower than asked); write .png (APNG) or .mp4 for that rate",
            100 / GIF_MIN_DELAY_CS
        )],
        Container::Apng => {
            let (n, d) = delay_fraction(fps);
            let shown = f64::from(d) / f64::from(n);
            if (shown - fps).abs() > 1e-9 * fps.max(1.0) {
                vec![format!(
                    "warning: APNG delays are fractions of at most 65535: {fps} fps is written as {n}/{d} s a frame ({shown:.6} fps)"
                )]
            } else {
                Vec::new()
            }
        }
        _ => Vec::new(),
    }
}

fn spawn_ffmpeg(
    path: &Path,
    tmp: &Path,
    ext: &str,
    (w, h): (u32, u32),
    fps: f64,
) -> Result<Child, ExportError> {
    if w % 2 == 1 || h % 2 == 1 {
        return Err(ExportError::Encode {
            path: path.into(),
            message: format!(
                "{w}x{h}: video needs an even width and height (yuv420p); use --size {}x{}",
                w + w % 2,
                h + h % 2
            ),
        });
    }
    let codec: &[&str] = if ext.eq_ignore_ascii_case("webm") {
        &["-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "32"]
    } else {
        &["-c:v", "libx264", "-preset", "veryfast", "-crf", "18"]
    };
    Command::new("ffmpeg")
        .args([
            "-hide_banner",
            "-loglevel",
            "error",
            "-y",
            "-f",
            "rawvideo",
            "-pix_fmt",
            "rgba",
        ])
        .args(["-s", &format!("{w}x{h}"), "-r", &fps.to_string(), "-i", "-"])
        .args(codec)
        .args(["-pix_fmt", "yuv420p"])
        .arg(tmp)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|cause| ExportError::NoFfmpeg {
            path: path.into(),
            ext: format!(".{ext}"),
            cause,
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn containers_and_delays() {
        assert_eq!(Container::of(Path::new("a.GIF"), 1), Some(Container::Gif));
        assert_eq!(Container::of(Path::new("a.png"), 1), None);
        assert_eq!(Container::of(Path::new("a.png"), 3), Some(Container::Apng));
        assert_eq!(
            Container::of(Path::new("a.webm"), 3),
            Some(Container::Video)
        );
        assert_eq!(Container::of(Path::new("a.avi"), 3), None);
        assert_eq!(gif_delay_cs(25.0, 0), 4);
        assert_eq!(gif_delay_cs(100.0, 5), 2);
    }

    #[test]
    fn apng_delays_are_exact_fractions() {
        for (fps, want) in [
            (24.0, (1, 24)),
            (29.97, (100, 2997)),
            (23.976, (125, 2997)),
            (0.001, (1000, 1)),
            (0.5, (2, 1)),
            (10_000.0, (1, 10_000)),
        ] {
            assert_eq!(delay_fraction(fps), want, "{fps} fps");
        }
        assert!(delay_warnings(Container::Apng, 29.97).is_empty());
        assert_eq!(delay_fraction(1e-6), (u16::MAX, 1));
        assert_eq!(delay_warnings(Container::Apng, 1e-6).len(), 1);
    }

    #[test]
    fn gif_delays_keep_the_rate_on_average_and_warn_when_clamped() {
        for fps in [30.0, 24.0, 29.97, 12.5, 7.0] {
            let total: u32 = (0..300).map(|k| gif_delay_cs(fps, k)).sum();
            let want = 300.0 * 100.0 / fps;
            assert!(
                (f64::from(total) - want).abs() <= 1.0,
                "{fps}: {total} vs {want}"
            );
        }
        assert!(delay_warnings(Container::Gif, 50.0).is_empty());
        let w = delay_warnings(Container::Gif, 67.0);
        assert!(w.len() == 1 && w[0].contains("plays at 50 fps"), "{w:?}");
    }
}
