//! Setting a scene's control from numbers that arrived live (OSC arguments, a MIDI knob):
//! the numbers fitted to the uniform's type, clamped to its slider's range with a warning
//! (a performer's fader overshooting must not blow the scene up), never a panic.

use marchlab_scene::scene::SceneConfig;
use marchlab_shader::{UniformSpec, UniformType, UniformValue, Widget};

/// Set `name` to `numbers`; returns the warning when they were clamped. A colour's alpha is
/// dropped for a `vec3`; one number fills every component of a vector.
pub fn set_from_numbers(
    config: &mut SceneConfig,
    specs: &[UniformSpec],
    name: &str,
    numbers: &[f64],
) -> Result<Option<String>, String> {
    let spec = specs.iter().find(|s| s.name == name).ok_or_else(|| {
        let known: Vec<&str> = specs.iter().map(|s| s.name.as_str()).collect();
        format!("unknown uniform `{name}`; known: {}", known.join(", "))
    })?;
    let n = spec.ty.components();
    let numbers = match numbers.len() {
        len if len == n => numbers.to_vec(),
        1 => vec![numbers[0]; n],
        4 if n == 3 => numbers[..3].to_vec(),
        len => {
            return Err(format!(
                "{name} is a {} and takes {n} number{}, not {len}",
                spec.ty.glsl(),
                if n == 1 { "" } else { "s" }
            ))
        }
    };
    let (clamped, warning) = match spec.widget {
        Widget::Slider { min, max, .. } if numbers.iter().any(|v| *v < min || *v > max) => {
            let c: Vec<f64> = numbers.iter().map(|v| v.clamp(min, max)).collect();
            let text = join(&numbers);
            let to = join(&c);
            (
                c,
                Some(format!(
                    "{name}={text} lies outside its slider's range {min}..{max}; clamped to {to}"
                )),
            )
        }
        _ => (numbers, None),
    };
    let value = match spec.ty {
        UniformType::Bool => UniformValue::Bool(clamped[0] >= 0.5),
        UniformType::Int => UniformValue::Int(clamped[0].round() as i64),
        UniformType::Float => UniformValue::Float(clamped[0]),
        _ => UniformValue::Vec(clamped),
    };
    config
        .set_value(specs, name, &value.to_string())
        .map_err(|e| e.to_string())?;
    Ok(warning)
}

/// Set `name` to the point `unit` (0..1) of its range, as a MIDI knob moves it: a slider's
/// `min..max` (geometric on a log slider), a checkbox on from the middle up, a control
/// without a range 0..1.
pub fn set_from_unit(
    config: &mut SceneConfig,
    specs: &[UniformSpec],
    name: &str,
    unit: f64,
) -> Result<(), String> {
    let spec = specs
        .iter()
        .find(|s| s.name == name)
        .ok_or_else(|| format!("unknown uniform `{name}` (bound in the preset's [midi])"))?;
    let unit = unit.clamp(0.0, 1.0);
    let value = match spec.widget {
        Widget::Audio(_) => return Err(format!("{name} follows the sound in (@audio)")),
        // An event fires on a press (note on, a knob past half); its release does nothing:
        // it goes back by itself after the frame that read it.
        Widget::Event if unit < 0.5 => return Ok(()),
        Widget::Slider { min, max, log } if log && min > 0.0 => min * (max / min).powf(unit),
        Widget::Slider { min, max, .. } => min + unit * (max - min),
        _ => unit,
    };
    set_from_numbers(config, specs, name, &[value]).map(|_| ())
}

fn join(v: &[f64]) -> String {
    v.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn specs() -> Vec<UniformSpec> {
        let src = "uniform float uBlend = 0.5; // @slider(0, 1)\n\
                   uniform vec3 uSky = vec3(0.5); // @color\n\
                   uniform int uSteps = 4; // @slider(1, 8)\n\
                   uniform bool uFog = true;\n\
                   uniform bool uFlash = false; // @event\n";
        marchlab_shader::parse_uniforms(src, &marchlab_shader::SourceMap::new()).0
    }

    fn config() -> SceneConfig {
        SceneConfig::from_shader(std::path::Path::new("s.glsl"))
    }

    #[test]
    fn numbers_fit_each_type() {
        let (specs, mut c) = (specs(), config());
        let cases: [(&str, &[f64], UniformValue); 5] = [
            ("uBlend", &[0.25], UniformValue::Float(0.25)),
            (
                "uSky",
                &[1.0, 0.0, 0.2, 1.0],
                UniformValue::Vec(vec![1.0, 0.0, 0.2]),
            ),
            ("uSky", &[0.3], UniformValue::Vec(vec![0.3; 3])),
            ("uSteps", &[3.4], UniformValue::Int(3)),
            ("uFog", &[0.0], UniformValue::Bool(false)),
        ];
        for (name, numbers, want) in cases {
            assert_eq!(set_from_numbers(&mut c, &specs, name, numbers), Ok(None));
            assert_eq!(c.values[name], want, "{name}");
        }
    }

    #[test]
    fn a_knob_maps_onto_each_controls_range() {
        let src = "uniform float uBlend = 0.5; // @slider(-1, 3)\n\
                   uniform float uZoom = 1.0; // @slider(0.1, 10, log)\n\
                   uniform int uSteps = 4; // @slider(1, 8)\n\
                   uniform bool uFog = true;\n\
                   uniform float uFree = 2.0;\n";
        let specs = marchlab_shader::parse_uniforms(src, &marchlab_shader::SourceMap::new()).0;
        let mut c = config();
        let cases = [
            ("uBlend", 0.5, UniformValue::Float(1.0)),
            ("uBlend", 2.0, UniformValue::Float(3.0)),
            ("uZoom", 0.5, UniformValue::Float(1.0)),
            ("uSteps", 1.0, UniformValue::Int(8)),
            ("uFog", 0.4, UniformValue::Bool(false)),
            ("uFog", 1.0, UniformValue::Bool(true)),
            ("uFree", 0.25, UniformValue::Float(0.25)),
        ];
        for (name, unit, want) in cases {
            set_from_unit(&mut c, &specs, name, unit).unwrap();
            assert_eq!(c.values[name], want, "{name} {unit}");
        }
        assert!(set_from_unit(&mut c, &specs, "uNone", 0.5).is_err());
    }

    #[test]
    fn outside_the_range_is_clamped_with_a_warning() {
        let (specs, mut c) = (specs(), config());
        let w = set_from_numbers(&mut c, &specs, "uBlend", &[2.0])
            .unwrap()
            .unwrap();
        assert!(
            w.contains("uBlend=2 lies outside its slider's range 0..1; clamped to 1"),
            "{w}"
        );
        assert_eq!(c.values["uBlend"], UniformValue::Float(1.0));
    }

    #[test]
    fn unknown_names_and_wrong_counts_are_refused_and_change_nothing() {
        let (specs, mut c) = (specs(), config());
        assert!(set_from_numbers(&mut c, &specs, "uWarp", &[1.0])
            .unwrap_err()
            .contains("known: uBlend"));
        assert!(set_from_numbers(&mut c, &specs, "uSky", &[1.0, 2.0])
            .unwrap_err()
            .contains("takes 3 numbers, not 2"));
        assert!(set_from_numbers(&mut c, &specs, "uBlend", &[f64::NAN]).is_err());
        assert!(c.values.is_empty());
    }

    #[test]
    fn an_event_fires_on_a_press_and_its_release_leaves_it() {
        let (specs, mut c) = (specs(), config());
        set_from_unit(&mut c, &specs, "uFlash", 0.0).unwrap();
        assert_eq!(c.values.get("uFlash"), None, "a release does nothing");
        set_from_unit(&mut c, &specs, "uFlash", 1.0).unwrap();
        assert_eq!(c.values["uFlash"], UniformValue::Bool(true));
        set_from_unit(&mut c, &specs, "uFlash", 0.0).unwrap();
        assert_eq!(
            c.values["uFlash"],
            UniformValue::Bool(true),
            "the frame settles it"
        );
    }
}
