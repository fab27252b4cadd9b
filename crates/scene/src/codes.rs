//! The numbers the shaders and the host share, written once: debug views (`VIEW_MODE`),
//! why a recorded ray stopped (`traceEnd`'s first argument) and what a recorded ray is
//! (`traceBegin`'s). Every program built from a scene gets them as `#define`s
//! ([`shared_defines`]); the GLSL compares against the names, the host reads the numbers
//! back through the same tables, and a test fails on a bare number in their place.

use serde::Serialize;

use crate::names::{Named, View};

/// Cells of a recorded ray's header before its steps (`TRACE_HEADER`).
pub const TRACE_HEADER: u32 = 3;

/// What a recorded ray is (`TRACE_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    /// The pixel's camera ray.
    Primary,
    /// A reflected ray, or the ray leaving a refractive object.
    Bounce,
    /// The Fresnel reflection off a refractive surface.
    Fresnel,
    /// The march inside a refractive object (inverted field).
    Inside,
    /// A shadow ray towards a light.
    Shadow,
    /// The ambient-occlusion samples along the normal.
    Ao,
    /// The normal's taps at a hit.
    Normal,
}

impl RayKind {
    /// Every kind in code order: a kind's code is its position.
    pub const ALL: [Self; 7] = [
        Self::Primary,
        Self::Bounce,
        Self::Fresnel,
        Self::Inside,
        Self::Shadow,
        Self::Ao,
        Self::Normal,
    ];

    /// The kind a recorded code names (an unknown code: the normal's taps, the last).
    pub fn from_code(c: f32) -> Self {
        let i = (c as i32).clamp(0, Self::ALL.len() as i32 - 1);
        Self::ALL[i as usize]
    }

    /// Its name in tables and files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Primary => "primary",
            Self::Bounce => "bounce",
            Self::Fresnel => "fresnel",
            Self::Inside => "inside",
            Self::Shadow => "shadow",
            Self::Ao => "ao",
            Self::Normal => "normal",
        }
    }

    /// Whether the marcher traced it (a segment of the image's own ray).
    pub fn is_marched(self) -> bool {
        matches!(
            self,
            Self::Primary | Self::Bounce | Self::Fresnel | Self::Inside
        )
    }
}

/// Why a ray ended (`STOP_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// It hit a surface.
    Hit,
    /// It left through the far plane or the scene's bound.
    FarPlaneOrBound,
    /// It ran out of steps.
    StepLimit,
    /// Its distance fell below float resolution at t.
    Stall,
    /// It hit the analytic ground plane.
    AnalyticPlane,
    /// A shadow ray met an occluder.
    Occluded,
    /// A shadow ray reached the light (or the end of the shadow range).
    ReachedLight,
    /// No shadow ray was needed (the bound test or no caster).
    NotNeeded,
    /// The light is behind the surface.
    LightBehind,
    /// AO samples or normal taps, all taken.
    Done,
    /// No stop recorded.
    Unknown,
}

impl Stop {
    /// Every recorded stop with its define's suffix, in code order from 1 (0: none recorded).
    pub const RECORDED: [(Self, &'static str); 10] = [
        (Self::Hit, "HIT"),
        (Self::FarPlaneOrBound, "FAR"),
        (Self::StepLimit, "STEP_LIMIT"),
        (Self::Stall, "STALL"),
        (Self::AnalyticPlane, "PLANE"),
        (Self::Occluded, "OCCLUDED"),
        (Self::ReachedLight, "REACHED_LIGHT"),
        (Self::NotNeeded, "NOT_NEEDED"),
        (Self::LightBehind, "LIGHT_BEHIND"),
        (Self::Done, "DONE"),
    ];

    /// The stop a recorded code names.
    pub fn from_code(c: f32) -> Self {
        let i = c as i32;
        usize::try_from(i - 1)
            .ok()
            .and_then(|i| Self::RECORDED.get(i))
            .map_or(Self::Unknown, |(s, _)| *s)
    }

    /// Whether the ray ended on a surface.
    pub fn is_hit(self) -> bool {
        matches!(self, Self::Hit | Self::Stall | Self::AnalyticPlane)
    }

    /// In words, as `steps.json` and the window say it.
    pub fn words(self) -> &'static str {
        match self {
            Self::Hit => "hit",
            Self::FarPlaneOrBound => "far plane or bound",
            Self::StepLimit => "step limit",
            Self::Stall => "stall (d below float resolution)",
            Self::AnalyticPlane => "analytic plane",
            Self::Occluded => "occluded",
            Self::ReachedLight => "reached the light",
            Self::NotNeeded => "no ray needed (outside the bound)",
            Self::LightBehind => "light behind the surface",
            Self::Done => "done",
            Self::Unknown => "not recorded",
        }
    }
}

/// The `#define`s every scene program gets: `VIEW_COLOR 0` … (a view's `VIEW_MODE`),
/// `STOP_HIT 1` …, `TRACE_PRIMARY 0` … and `TRACE_HEADER`.
pub fn shared_defines() -> Vec<(String, String)> {
    let views = View::ALL.iter().enumerate().map(|(i, v)| {
        let name = v.name().to_ascii_uppercase();
        (format!("VIEW_{name}"), i.to_string())
    });
    let stops = Stop::RECORDED
        .iter()
        .enumerate()
        .map(|(i, (_, name))| (format!("STOP_{name}"), (i + 1).to_string()));
    let kinds = RayKind::ALL.iter().enumerate().map(|(i, k)| {
        let name = k.name().to_ascii_uppercase();
        (format!("TRACE_{name}"), i.to_string())
    });
    views
        .chain(stops)
        .chain(kinds)
        .chain([("TRACE_HEADER".to_string(), TRACE_HEADER.to_string())])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_reads_back_as_what_its_define_says() {
        let defines = shared_defines();
        let value = |name: &str| -> f32 {
            let (_, v) = defines
                .iter()
                .find(|(n, _)| n == name)
                .unwrap_or_else(|| panic!("{name} is not defined"));
            v.parse().expect("a number")
        };
        for (stop, suffix) in Stop::RECORDED {
            assert_eq!(Stop::from_code(value(&format!("STOP_{suffix}"))), stop);
        }
        for kind in RayKind::ALL {
            let name = format!("TRACE_{}", kind.name().to_ascii_uppercase());
            assert_eq!(RayKind::from_code(value(&name)), kind);
        }
        for view in View::ALL {
            let name = format!("VIEW_{}", view.name().to_ascii_uppercase());
            assert_eq!(value(&name) as usize, view.mode().unwrap_or(0));
        }
        assert_eq!(Stop::from_code(0.0), Stop::Unknown);
        assert_eq!(Stop::from_code(11.0), Stop::Unknown);
        assert_eq!(value("VIEW_LIPSCHITZ"), 6.0);
        let mut names: Vec<&String> = defines.iter().map(|(n, _)| n).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), defines.len(), "a name defined twice");
    }
}
