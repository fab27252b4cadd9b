//! Volume textures for `sampler3D` channels, GL-free: Shadertoy's two noise volumes
//! (32³ "Gray Noise 3D", one channel, and "RGBA Noise 3D", four), generated here from a
//! fixed hash so every run and every machine reads the same texels, and a user's raw volume
//! file in Shadertoy's `.bin` layout.

use std::path::{Path, PathBuf};

/// Side of Shadertoy's noise volumes.
pub const NOISE_SIDE: u32 = 32;

/// Most texels a volume file may hold (256³).
pub const MAX_VOLUME_TEXELS: u64 = 256 * 256 * 256;

/// The header of a `.bin` volume: "BIN\0", x, y, z (u32 LE), channels (u8), layout (u8),
/// format (u16 LE; 0: one byte per value), then the values x fastest, then y, then z.
const HEADER: usize = 20;

/// A volume in memory: `size` texels of `channels` bytes each, x fastest.
#[derive(Clone, Debug, PartialEq)]
pub struct Volume {
    /// Width, height, depth.
    pub size: [u32; 3],
    /// 1 (red) or 4 (RGBA).
    pub channels: u8,
    /// The texels.
    pub bytes: Vec<u8>,
}

/// Which volume a channel reads.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum VolumeSource {
    /// Shadertoy's "Gray Noise 3D" (`volume = "noise_gray"`).
    GrayNoise,
    /// Shadertoy's "RGBA Noise 3D" (`volume = "noise_rgba"`).
    RgbaNoise,
    /// A `.bin` file in the project.
    File(PathBuf),
}

impl std::fmt::Display for VolumeSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::GrayNoise => write!(f, "Gray Noise 3D (marchlab's own 32³ noise)"),
            Self::RgbaNoise => write!(f, "RGBA Noise 3D (marchlab's own 32³ noise)"),
            Self::File(p) => write!(f, "{}", p.display()),
        }
    }
}

/// Why a volume file cannot be used; each names the file and what to do.
#[derive(Debug, thiserror::Error)]
pub enum VolumeError {
    /// Not readable.
    #[error("{}: error: cannot read the volume: {cause}; check the path", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// The system's message.
        cause: String,
    },
    /// Not a volume this build reads.
    #[error("{}: error: {what}; give a .bin volume (\"BIN\\0\", x, y, z as u32, channels 1 or 4, layout 0, format 0: one byte per value)", file.display())]
    Format {
        /// The file.
        file: PathBuf,
        /// What is wrong.
        what: String,
    },
}

impl marchlab_shader::Located for VolumeError {
    fn is_located(&self) -> bool {
        true
    }
}

/// A 32-bit hash of a texel's coordinates and channel (lowbias32 by Chris Wellons).
fn hash(x: u32, y: u32, z: u32, c: u32, seed: u32) -> u32 {
    let mut h = x ^ y.rotate_left(8) ^ z.rotate_left(16) ^ c.rotate_left(24) ^ seed;
    for _ in 0..2 {
        h ^= h >> 16;
        h = h.wrapping_mul(0x7feb_352d);
        h ^= h >> 15;
        h = h.wrapping_mul(0x846c_a68b);
        h ^= h >> 16;
    }
    h
}

impl Volume {
    /// One of Shadertoy's noise volumes, as generated here (the same bytes every time).
    pub fn noise(channels: u8) -> Self {
        let n = NOISE_SIDE;
        let mut bytes = Vec::with_capacity((n * n * n) as usize * usize::from(channels));
        for z in 0..n {
            for y in 0..n {
                for x in 0..n {
                    for c in 0..u32::from(channels) {
                        bytes.push((hash(x, y, z, c, u32::from(channels)) >> 24) as u8);
                    }
                }
            }
        }
        Self {
            size: [n; 3],
            channels,
            bytes,
        }
    }

    /// The volume `source` names (a file relative to nothing: `File` holds its full path).
    pub fn load(source: &VolumeSource) -> Result<Self, VolumeError> {
        match source {
            VolumeSource::GrayNoise => Ok(Self::noise(1)),
            VolumeSource::RgbaNoise => Ok(Self::noise(4)),
            VolumeSource::File(f) => Self::read(f),
        }
    }

    /// A `.bin` volume file.
    pub fn read(file: &Path) -> Result<Self, VolumeError> {
        let bytes = std::fs::read(file).map_err(|e| VolumeError::Read {
            file: file.to_path_buf(),
            cause: e.to_string(),
        })?;
        Self::parse(&bytes).map_err(|what| VolumeError::Format {
            file: file.to_path_buf(),
            what,
        })
    }

    fn parse(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < HEADER || &bytes[..4] != b"BIN\0" {
            return Err("not a .bin volume (no BIN header)".into());
        }
        let u32_at =
            |i: usize| u32::from_le_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        let size = [u32_at(4), u32_at(8), u32_at(12)];
        let (channels, layout) = (bytes[16], bytes[17]);
        let format = u16::from_le_bytes([bytes[18], bytes[19]]);
        if !matches!(channels, 1 | 4) || layout != 0 || format != 0 {
            return Err(format!(
                "{channels} channels, layout {layout}, format {format}: only 1 or 4 channels of one byte (layout 0, format 0) are read"
            ));
        }
        let texels: u64 = size.iter().map(|&s| u64::from(s)).product();
        if size.contains(&0) || texels > MAX_VOLUME_TEXELS {
            return Err(format!(
                "{}x{}x{} texels; use 1 to {MAX_VOLUME_TEXELS} texels",
                size[0], size[1], size[2]
            ));
        }
        let want = texels * u64::from(channels);
        let data = &bytes[HEADER..];
        if data.len() as u64 != want {
            return Err(format!(
                "{} bytes of values where {}x{}x{}x{channels} needs {want}",
                data.len(),
                size[0],
                size[1],
                size[2]
            ));
        }
        Ok(Self {
            size,
            channels,
            bytes: data.to_vec(),
        })
    }

    /// The `.bin` form of this volume (what [`Self::read`] reads).
    pub fn to_bin(&self) -> Vec<u8> {
        let mut out = b"BIN\0".to_vec();
        for s in self.size {
            out.extend(s.to_le_bytes());
        }
        out.extend([self.channels, 0, 0, 0]);
        out.extend(&self.bytes);
        out
    }

    /// Texel (x, y, z)'s bytes.
    pub fn texel(&self, [x, y, z]: [u32; 3]) -> &[u8] {
        let [w, h, _] = self.size;
        let c = usize::from(self.channels);
        let i = ((z * h + y) * w + x) as usize * c;
        &self.bytes[i..i + c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_noise_is_the_same_every_time_and_spread_over_all_values() {
        let (a, b) = (Volume::noise(4), Volume::noise(4));
        assert_eq!(a, b);
        assert_eq!(a.bytes.len(), 32 * 32 * 32 * 4);
        assert_ne!(
            Volume::noise(1).bytes[..64],
            a.bytes[..64],
            "gray is its own noise"
        );
        let mean = a.bytes.iter().map(|&v| f64::from(v)).sum::<f64>() / a.bytes.len() as f64;
        assert!((mean - 127.5).abs() < 2.0, "mean {mean}");
        let mut seen = [false; 256];
        a.bytes.iter().for_each(|&v| seen[usize::from(v)] = true);
        assert!(seen.iter().all(|s| *s), "every byte value occurs");
    }

    #[test]
    fn a_bin_file_round_trips_and_bad_ones_say_what_is_wrong() {
        let v = Volume::noise(1);
        assert_eq!(Volume::parse(&v.to_bin()), Ok(v.clone()));
        let mut short = v.to_bin();
        short.pop();
        let mut two = v.to_bin();
        two[16] = 2;
        let mut huge = v.to_bin();
        huge[4..8].copy_from_slice(&100_000u32.to_le_bytes());
        let cases: [(&[u8], &str); 4] = [
            (b"PNG", "no BIN header"),
            (&short, "bytes of values where 32x32x32x1 needs 32768"),
            (&two, "2 channels"),
            (&huge, "texels; use 1 to"),
        ];
        for (bytes, want) in cases {
            let e = Volume::parse(bytes).expect_err(want);
            assert!(e.contains(want), "{e}");
        }
    }
}
