//! A marchlab scene's annotated uniforms as ISF `INPUTS`: a float slider is a `float` (MIN,
//! MAX, DEFAULT), an int slider a `long` (VALUES), a checkbox a `bool`, an `@event` an
//! `event`, a colour a `color` (ISF's are vec4: a vec3 colour is read as `.rgb`), a vec2
//! slider a `point2D`. The value in force is the DEFAULT, so the export draws the preset's
//! picture; what ISF has no input for is baked as a constant, with a note.

use serde_json::{json, Value};

use marchlab_shader::{UniformSpec, UniformType, UniformValue, Widget};

/// Whether ISF has an input for `spec` (its declaration is then the header's).
pub fn declares(spec: &UniformSpec) -> bool {
    matches!(
        (spec.ty, &spec.widget),
        (UniformType::Float, Widget::Slider { .. } | Widget::Field)
            | (UniformType::Int, Widget::Slider { .. })
            | (
                UniformType::Bool,
                Widget::Checkbox | Widget::Field | Widget::Event
            )
            | (UniformType::Vec3 | UniformType::Vec4, Widget::Color)
            | (UniformType::Vec2, Widget::Slider { .. })
    )
}

/// The ISF input for `spec` at `value`, and a note when the control loses something.
pub fn input(spec: &UniformSpec, value: &UniformValue) -> Option<(Value, Option<String>)> {
    if !declares(spec) {
        return None;
    }
    let name = &spec.name;
    let floats = |v: &UniformValue| -> Vec<f64> {
        match v {
            UniformValue::Float(x) => vec![*x],
            UniformValue::Int(i) => vec![*i as f64],
            UniformValue::Bool(b) => vec![f64::from(u8::from(*b))],
            UniformValue::Vec(v) => v.clone(),
        }
    };
    let value = if value.fits(spec.ty) {
        value
    } else {
        &spec.default
    };
    let x = floats(value);
    let first = x.first().copied().unwrap_or(0.0);
    let mut note = None;
    let input = match (&spec.widget, spec.ty) {
        (Widget::Slider { min, max, log }, UniformType::Float) => {
            if *log {
                note = Some(format!(
                    "`{name}`: ISF's float slider is linear (marchlab's is logarithmic)"
                ));
            }
            json!({"NAME": name, "TYPE": "float", "DEFAULT": first, "MIN": min, "MAX": max})
        }
        (_, UniformType::Float) => json!({"NAME": name, "TYPE": "float", "DEFAULT": first}),
        (Widget::Slider { min, max, .. }, UniformType::Int) => {
            let values = ladder(*min as i64, *max as i64, first as i64);
            if values.len() < (*max - *min) as usize + 1 {
                note = Some(format!(
                    "`{name}`: an ISF long is a list; {} of the slider's values are offered",
                    values.len()
                ));
            }
            let labels: Vec<String> = values.iter().map(i64::to_string).collect();
            json!({"NAME": name, "TYPE": "long", "DEFAULT": first as i64, "VALUES": values, "LABELS": labels})
        }
        (Widget::Event, _) => json!({"NAME": name, "TYPE": "event"}),
        (_, UniformType::Bool) => json!({"NAME": name, "TYPE": "bool", "DEFAULT": first != 0.0}),
        (Widget::Color, _) => {
            let rgba = [x[0], x[1], x[2], x.get(3).copied().unwrap_or(1.0)];
            json!({"NAME": name, "TYPE": "color", "DEFAULT": rgba})
        }
        (Widget::Slider { min, max, .. }, _) => {
            json!({"NAME": name, "TYPE": "point2D", "DEFAULT": [x[0], x[1]], "MIN": [min, min], "MAX": [max, max]})
        }
        _ => return None,
    };
    Some((input, note))
}

/// Whether the scene reads `spec` as a vec3 that ISF hands over as a vec4 (`.rgb` it).
pub fn reads_rgb(spec: &UniformSpec) -> bool {
    spec.ty == UniformType::Vec3 && spec.widget == Widget::Color && declares(spec)
}

/// An int slider's values as a list a host can show: all of them up to 64, else the ends,
/// the powers of two between them and `default`.
fn ladder(min: i64, max: i64, default: i64) -> Vec<i64> {
    if max - min < 64 {
        return (min..=max).collect();
    }
    let mut v = vec![min, max, default.clamp(min, max)];
    let mut p = 1i64;
    while p < max {
        if p > min {
            v.push(p);
        }
        p *= 2;
    }
    v.sort_unstable();
    v.dedup();
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(ty: UniformType, widget: Widget, default: UniformValue) -> UniformSpec {
        UniformSpec {
            name: "u".into(),
            ty,
            default,
            widget,
            file: "s.glsl".into(),
            line: 1,
        }
    }

    #[test]
    fn each_control_becomes_its_isf_input() {
        let slider = |min, max| Widget::Slider {
            min,
            max,
            log: false,
        };
        let cases = [
            (
                spec(
                    UniformType::Float,
                    slider(0.0, 2.0),
                    UniformValue::Float(0.5),
                ),
                json!({"NAME": "u", "TYPE": "float", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 2.0}),
            ),
            (
                spec(UniformType::Int, slider(0.0, 3.0), UniformValue::Int(2)),
                json!({"NAME": "u", "TYPE": "long", "DEFAULT": 2, "VALUES": [0, 1, 2, 3], "LABELS": ["0", "1", "2", "3"]}),
            ),
            (
                spec(
                    UniformType::Bool,
                    Widget::Checkbox,
                    UniformValue::Bool(true),
                ),
                json!({"NAME": "u", "TYPE": "bool", "DEFAULT": true}),
            ),
            (
                spec(UniformType::Bool, Widget::Event, UniformValue::Bool(false)),
                json!({"NAME": "u", "TYPE": "event"}),
            ),
            (
                spec(
                    UniformType::Vec3,
                    Widget::Color,
                    UniformValue::Vec(vec![0.25, 0.5, 1.0]),
                ),
                json!({"NAME": "u", "TYPE": "color", "DEFAULT": [0.25, 0.5, 1.0, 1.0]}),
            ),
            (
                spec(
                    UniformType::Vec2,
                    slider(-1.0, 1.0),
                    UniformValue::Vec(vec![0.0, 0.5]),
                ),
                json!({"NAME": "u", "TYPE": "point2D", "DEFAULT": [0.0, 0.5], "MIN": [-1.0, -1.0], "MAX": [1.0, 1.0]}),
            ),
        ];
        for (s, want) in cases {
            let (got, note) = input(&s, &s.default).expect("an input");
            assert_eq!(got, want, "{s:?}");
            assert!(note.is_none());
        }
        let vec3 = spec(
            UniformType::Vec3,
            slider(0.0, 1.0),
            UniformValue::Vec(vec![0.0; 3]),
        );
        assert!(
            !declares(&vec3) && input(&vec3, &vec3.default).is_none(),
            "ISF has no vec3 slider: baked"
        );
    }

    #[test]
    fn a_wide_int_slider_offers_its_ends_powers_of_two_and_default() {
        assert_eq!(ladder(4, 512, 64), [4, 8, 16, 32, 64, 128, 256, 512]);
        assert_eq!(
            ladder(32, 2048, 100),
            [32, 64, 100, 128, 256, 512, 1024, 2048]
        );
        let s = spec(
            UniformType::Int,
            Widget::Slider {
                min: 4.0,
                max: 512.0,
                log: false,
            },
            UniformValue::Int(64),
        );
        assert!(
            input(&s, &UniformValue::Int(64))
                .and_then(|(_, n)| n)
                .is_some(),
            "the loss is said"
        );
    }
}
