//! The accuracy knobs of the library and the value of each that gives the most accurate
//! image: what `sweep` and `cost` render their reference with.
use marchlab_scene::scene::Marcher;

/// The marcher's own knobs at their most accurate: what `cost` compares the variants with.
pub const MARCHER_REFERENCE: &[(&str, &str)] = &[
    ("uMaxSteps", "4096"),
    ("uHitEps", "1e-6"),
    ("uRelEps", "1e-6"),
];

/// Marcher features of every reference: a ground plane intersected exactly. Without it even
/// 4096 steps at epsilon 1e-6 run out on grazing rays (steps grow like ln(h/eps)/sin(angle))
/// and the far plane would read as sky in the reference itself.
pub const REFERENCE_MARCHER: &[Marcher] = &[Marcher::AnalyticPlanes];

/// `marcher` without depth_reuse, plus [`REFERENCE_MARCHER`], without repeats.
pub fn reference_marcher(marcher: &[Marcher]) -> Vec<Marcher> {
    // Every reference ray marches from the camera: depth_reuse is what is measured.
    let mut out: Vec<Marcher> = marcher
        .iter()
        .copied()
        .filter(|m| *m != Marcher::DepthReuse)
        .collect();
    for m in REFERENCE_MARCHER {
        if !out.contains(m) {
            out.push(*m);
        }
    }
    out
}

/// (uniform, most accurate value) for every knob `sweep` knows. Only those the program
/// declares are applied.
pub const REFERENCE: &[(&str, &str)] = &[
    ("uMaxSteps", "4096"),
    ("uHitEps", "1e-6"),
    ("uRelEps", "1e-6"),
    ("uOmega", "1.0"),
    ("uShadowSteps", "512"),
    ("uAoSamples", "32"),
    ("uBounces", "8"),
    ("uInternalBounces", "8"),
];

/// A swept parameter: `NAME=FROM..TO[:log][:COUNT]`.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepParam {
    /// Uniform name.
    pub name: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Logarithmic spacing.
    pub log: bool,
    /// Number of values.
    pub count: usize,
}

/// Most values one swept parameter may take.
pub const MAX_SWEEP_COUNT: usize = 1000;

/// Why a `--param` does not parse.
#[derive(Debug, thiserror::Error)]
pub enum SweepParamError {
    /// Not `NAME=FROM..TO[:log][:COUNT]`.
    #[error("--param {0}: write NAME=FROM..TO[:log][:COUNT], e.g. uHitEps=1e-5..1e-1:log:9")]
    Usage(String),
    /// A value that parses but cannot be swept.
    #[error("--param {param}: {why}")]
    Invalid {
        /// The argument as given.
        param: String,
        /// What is wrong and what to do.
        why: String,
    },
}

impl std::str::FromStr for SweepParam {
    type Err = SweepParamError;
    fn from_str(s: &str) -> Result<Self, SweepParamError> {
        let usage = || SweepParamError::Usage(s.to_string());
        let invalid = |why: String| SweepParamError::Invalid {
            param: s.to_string(),
            why,
        };
        let (name, range) = s.split_once('=').ok_or_else(usage)?;
        let mut parts = range.split(':');
        let (from, to) = parts
            .next()
            .and_then(|r| r.split_once(".."))
            .ok_or_else(usage)?;
        let from: f64 = from.trim().parse().map_err(|_| usage())?;
        let to: f64 = to.trim().parse().map_err(|_| usage())?;
        let mut log = false;
        let mut count = 8;
        for p in parts {
            match p.trim() {
                "log" => log = true,
                n => {
                    count = n
                        .parse()
                        .map_err(|_| invalid(format!("COUNT `{n}` is not a whole number")))?
                }
            }
        }
        if !(2..=MAX_SWEEP_COUNT).contains(&count) {
            return Err(invalid(format!(
                "COUNT {count}: use 2 to {MAX_SWEEP_COUNT} values"
            )));
        }
        if !from.is_finite() || !to.is_finite() || from.abs().max(to.abs()) > f64::from(f32::MAX) {
            return Err(invalid(
                "the ends must be finite numbers within float range".into(),
            ));
        }
        if log && (from <= 0.0 || to <= 0.0) {
            return Err(invalid("a log sweep needs positive ends".into()));
        }
        Ok(Self {
            name: name.trim().to_string(),
            from,
            to,
            log,
            count,
        })
    }
}

impl SweepParam {
    /// The values, from `from` to `to`; `integer` rounds and drops repeats.
    pub fn values(&self, integer: bool) -> Vec<f64> {
        let mut out: Vec<f64> = (0..self.count)
            .map(|i| {
                let f = i as f64 / (self.count - 1) as f64;
                if self.log {
                    (self.from.ln() + (self.to.ln() - self.from.ln()) * f).exp()
                } else {
                    self.from + (self.to - self.from) * f
                }
            })
            .map(|v| if integer { v.round() } else { v })
            .collect();
        if integer {
            out.dedup();
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn params_parse_and_space() {
        let p: SweepParam = "uHitEps=1e-4..1e-1:log:4".parse().expect("parse");
        let v = p.values(false);
        assert_eq!(v.len(), 4);
        for (a, b) in v.iter().zip([1e-4, 1e-3, 1e-2, 1e-1]) {
            assert!((a / b - 1.0).abs() < 1e-9, "{a} vs {b}");
        }
        let p: SweepParam = "uMaxSteps=8..10:5".parse().expect("parse");
        assert_eq!(p.values(true), vec![8.0, 9.0, 10.0]);
        for bad in ["uX", "uX=1", "uX=a..2", "uX=0..1:log", "uX=1..2:1"] {
            assert!(bad.parse::<SweepParam>().is_err(), "{bad}");
        }
    }
}
