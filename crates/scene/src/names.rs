//! The names a scene is configured with, as enums: effects (`#define FX_<NAME>`), marcher
//! features (`#define MARCH_<NAME>`) and debug views (`#define VIEW_MODE <index>`). Each has
//! one list of all its values; text (presets, `--effects`, the console) is parsed once,
//! here, and an unknown name is refused with the known ones.

use std::fmt;

/// A name that is none of the known ones.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("unknown {kind} `{name}`; known: {known}")]
pub struct UnknownValue {
    /// `effect`, `marcher feature`, `view`.
    pub kind: &'static str,
    /// The name given.
    pub name: String,
    /// The names known, joined.
    pub known: String,
}

/// A name marchlab knows: its text, the list of all, and the error for an unknown one.
pub trait Named: Copy + Eq + 'static {
    /// What it is called in messages (`effect`, `marcher feature`, `view`).
    const KIND: &'static str;
    /// Every value, in the order lists and menus show them.
    const ALL: &'static [Self];
    /// Its text in presets, flags and the console.
    fn name(self) -> &'static str;
    /// The value called `text`.
    fn from_name(text: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.name() == text)
    }
    /// Every name, joined by `, ` (for messages).
    fn known() -> String {
        Self::ALL
            .iter()
            .map(|v| v.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
    /// [`Self::from_name`], or what is wrong: `unknown effect `warp`; known: …`.
    fn parse_name(text: &str) -> Result<Self, UnknownValue> {
        Self::from_name(text).ok_or_else(|| UnknownValue {
            kind: Self::KIND,
            name: text.to_string(),
            known: Self::known(),
        })
    }
}

macro_rules! named_enum {
    ($(#[$doc:meta])* $ty:ident, $kind:literal, { $($(#[$vdoc:meta])* $v:ident = $n:literal,)+ }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $ty { $($(#[$vdoc])* $v,)+ }

        impl Named for $ty {
            const KIND: &'static str = $kind;
            const ALL: &'static [Self] = &[$(Self::$v,)+];
            fn name(self) -> &'static str {
                match self { $(Self::$v => $n,)+ }
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $ty {
            type Err = UnknownValue;
            fn from_str(s: &str) -> Result<Self, UnknownValue> {
                Self::parse_name(s)
            }
        }

        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl<'de> serde::Deserialize<'de> for $ty {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let text = String::deserialize(d)?;
                Self::parse_name(&text).map_err(serde::de::Error::custom)
            }
        }
    };
}

named_enum!(
    /// An effect the library compiles in only when a scene lists it.
    Effect, "effect", {
        /// Hard shadows.
        Shadows = "shadows",
        /// Soft shadows (penumbra from the closest approach).
        SoftShadows = "soft_shadows",
        /// Ambient occlusion.
        Ao = "ao",
        /// Mirror reflection.
        Reflection = "reflection",
        /// Refraction through transparent objects.
        Refraction = "refraction",
        /// Fresnel-weighted reflection on transparent objects.
        Fresnel = "fresnel",
        /// Image textures (a scene's samplers; compiled out without it).
        Textures = "textures",
        /// Distance fog.
        Fog = "fog",
    }
);

named_enum!(
    /// A marcher feature; none is the thesis's plain sphere tracer.
    Marcher, "marcher feature", {
        /// Hit epsilon grows with distance.
        RelativeEps = "relative_eps",
        /// Over-relaxed steps with fallback.
        Overrelax = "overrelax",
        /// A bounding sphere skips empty space.
        Bounding = "bounding",
        /// Planes intersected analytically.
        AnalyticPlanes = "analytic_planes",
        /// Over-relaxation that tunes itself.
        AutoRelax = "auto_relax",
        /// Shadow rays stop once they leave the scene's bound.
        ShadowExit = "shadow_exit",
        /// AO samples stop early when the result cannot change.
        AoExit = "ao_exit",
        /// A low-resolution cone pass gives each primary ray its start.
        ConePrepass = "cone_prepass",
        /// Refinement samples after the first start where the first sample proved cones
        /// around the pixel's ray empty (moving frames: where last frame's did).
        DepthReuse = "depth_reuse",
        /// A hit's normal by one-sided differences from the march's last evaluation: 3
        /// evaluations instead of the tetrahedron's 4.
        ForwardNormals = "forward_normals",
    }
);

named_enum!(
    /// What the image shows: the colour (the default), or a debug view at pixel centres.
    View, "view", {
        /// The shaded image.
        Color = "color",
        /// Marching steps per pixel.
        Steps = "steps",
        /// SDF evaluations per pixel.
        Evals = "evals",
        /// Distance to the hit.
        Distance = "distance",
        /// Surface normals.
        Normals = "normals",
        /// NaN / Inf pixels.
        Nan = "nan",
        /// The largest secant slope |Δd| / |Δt| along the pixel's rays (1 = a distance).
        Lipschitz = "lipschitz",
        /// Pixels where a step of at most d landed inside a surface (a proven overshoot).
        Overshoot = "overshoot",
    }
);

impl Effect {
    /// The define it sets: `FX_SOFT_SHADOWS`.
    pub fn define(self) -> String {
        format!("FX_{}", self.name().to_ascii_uppercase())
    }
}

impl Marcher {
    /// The define it sets: `MARCH_CONE_PREPASS`.
    pub fn define(self) -> String {
        format!("MARCH_{}", self.name().to_ascii_uppercase())
    }
}

impl View {
    /// `VIEW_MODE`'s value, or `None` for the colour view (no define).
    pub fn mode(self) -> Option<usize> {
        Self::ALL.iter().position(|v| *v == self).filter(|i| *i > 0)
    }
}

/// The names of `list`, joined by `sep`.
pub fn join<T: Named>(list: &[T], sep: &str) -> String {
    list.iter().map(|v| v.name()).collect::<Vec<_>>().join(sep)
}

// The macro derives the same traits for every enum; only View has a default.
#[allow(clippy::derivable_impls)]
impl Default for View {
    fn default() -> Self {
        Self::Color
    }
}

/// A name in a comma list (`--effects`, `--marcher`) that is not known.
#[derive(Debug, thiserror::Error)]
#[error("{flag} {name}: unknown; use {known}")]
pub struct UnknownName {
    /// The flag.
    pub flag: String,
    /// The name given.
    pub name: String,
    /// The names known, joined.
    pub known: String,
}

/// Parse a comma list of names (`--effects ao,fog`; empty: none).
pub fn parse_list<T: Named>(flag: &str, text: &str) -> Result<Vec<T>, UnknownName> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|n| {
            T::from_name(n).ok_or_else(|| UnknownName {
                flag: flag.to_string(),
                name: n.to_string(),
                known: T::known(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_round_trips_and_sets_its_define() {
        for e in Effect::ALL {
            assert_eq!(Effect::from_name(e.name()), Some(*e));
        }
        for m in Marcher::ALL {
            assert_eq!(m.name().parse::<Marcher>(), Ok(*m));
        }
        assert_eq!(Effect::SoftShadows.define(), "FX_SOFT_SHADOWS");
        assert_eq!(Marcher::ConePrepass.define(), "MARCH_CONE_PREPASS");
        assert_eq!(View::Color.mode(), None);
        assert_eq!(View::Nan.mode(), Some(5));
        assert_eq!(Marcher::ALL.len(), 10);
    }

    #[test]
    fn unknown_names_are_refused_with_the_known_ones() {
        let e = "warp".parse::<Effect>().expect_err("warp").to_string();
        assert!(
            e.starts_with("unknown effect `warp`; known: shadows, soft_shadows"),
            "{e}"
        );
        let e = parse_list::<Marcher>("--marcher", "bounding, fast").expect_err("fast");
        assert_eq!(e.name, "fast");
        assert!(e.known.contains("cone_prepass"));
        assert_eq!(
            parse_list::<Effect>("--effects", " ").expect("empty"),
            vec![]
        );
        let list: Vec<Effect> = serde_json::from_str("[\"ao\", \"fog\"]").expect("json");
        assert_eq!(list, [Effect::Ao, Effect::Fog]);
        assert!(serde_json::from_str::<Vec<View>>("[\"xray\"]").is_err());
    }
}
