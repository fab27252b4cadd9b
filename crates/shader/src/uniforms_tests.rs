use super::*;

fn parse(src: &str) -> (Vec<UniformSpec>, Vec<Diagnostic>) {
    parse_uniforms(src, &SourceMap::new())
}

#[test]
fn each_form_parses() {
    let src = "uniform float uHitEps = 0.001; // @slider(1e-6, 1e-1, log)
uniform int uMaxSteps = 256; // @slider(8, 2048)
uniform vec3 uSky = vec3(0.5, 0.7, 1.0); // @color
uniform vec4 uTint = vec4(1.0); // @color
uniform bool uFog = true;
uniform vec2 uOffset = vec2(0.0, 1.0); // @slider(-2, 2)
uniform float uPlain = 2.5;
uniform vec3 iResolution;
uniform sampler2D uTex;
";
    let (specs, diags) = parse(src);
    assert!(diags.is_empty(), "{diags:?}");
    let table: Vec<(&str, UniformType, Widget)> = specs
        .iter()
        .map(|s| (s.name.as_str(), s.ty, s.widget.clone()))
        .collect();
    assert_eq!(
        table,
        vec![
            (
                "uHitEps",
                UniformType::Float,
                Widget::Slider {
                    min: 1e-6,
                    max: 0.1,
                    log: true
                }
            ),
            (
                "uMaxSteps",
                UniformType::Int,
                Widget::Slider {
                    min: 8.0,
                    max: 2048.0,
                    log: false
                }
            ),
            ("uSky", UniformType::Vec3, Widget::Color),
            ("uTint", UniformType::Vec4, Widget::Color),
            ("uFog", UniformType::Bool, Widget::Checkbox),
            (
                "uOffset",
                UniformType::Vec2,
                Widget::Slider {
                    min: -2.0,
                    max: 2.0,
                    log: false
                }
            ),
            ("uPlain", UniformType::Float, Widget::Field),
        ]
    );
    assert_eq!(specs[0].default, UniformValue::Float(0.001));
    assert_eq!(specs[1].default, UniformValue::Int(256));
    assert_eq!(specs[2].default, UniformValue::Vec(vec![0.5, 0.7, 1.0]));
    assert_eq!(specs[3].default, UniformValue::Vec(vec![1.0; 4]));
    assert_eq!(specs[4].default, UniformValue::Bool(true));
}

#[test]
fn each_malformed_form_is_a_diagnostic() {
    let cases = [
        (
            "uniform float a = 1.0; // @event",
            "@event needs a bool, not float",
        ),
        (
            "uniform float a = 1.0; // @slider",
            "write @slider(min, max)",
        ),
        ("uniform float a = 1.0; // @slider(1)", "takes (min, max)"),
        (
            "uniform float a = 1.0; // @slider(x, 2)",
            "min `x` is not a number",
        ),
        (
            "uniform float a = 1.0; // @slider(0, y)",
            "max `y` is not a number",
        ),
        (
            "uniform float a = 1.0; // @slider(5, 1)",
            "must be below max",
        ),
        (
            "uniform float a = 1.0; // @slider(0, 2, cubic)",
            "scale `cubic` is unknown",
        ),
        (
            "uniform float a = 1.0; // @slider(0, 2, log)",
            "needs min > 0",
        ),
        ("uniform float a = 9.0; // @slider(0, 2)", "outside @slider"),
        ("uniform float a = 1.0; // @colour", "unknown annotation"),
        (
            "uniform float a = 1.0; // @color",
            "@color needs vec3 or vec4",
        ),
        (
            "uniform bool a = true; // @slider(0, 1)",
            "a bool is a checkbox",
        ),
        ("uniform float a; // @slider(0, 1)", "needs an initializer"),
        (
            "uniform float a = vec3(1); // @slider(0, 1)",
            "is not a finite float",
        ),
        ("uniform int a = 1.5; // @slider(0, 2)", "is not an int"),
        (
            "uniform mat3 a = mat3(1); // @slider(0, 1)",
            "cannot carry an annotation",
        ),
    ];
    for (line, want) in cases {
        let src = format!("// header\n{line}\n");
        let (specs, diags) = parse(&src);
        assert!(specs.is_empty(), "{line}: {specs:?}");
        assert_eq!(diags.len(), 1, "{line}");
        assert!(
            diags[0].message.contains(want),
            "{line}: {}",
            diags[0].message
        );
        assert_eq!(diags[0].line, 2, "{line}");
    }
}

#[test]
fn values_parse_from_text() {
    assert_eq!(
        UniformValue::parse_as(UniformType::Vec3, "1,2,3"),
        Ok(UniformValue::Vec(vec![1.0, 2.0, 3.0]))
    );
    assert_eq!(
        UniformValue::parse_as(UniformType::Vec3, "vec3(0.5)"),
        Ok(UniformValue::Vec(vec![0.5; 3]))
    );
    assert_eq!(
        UniformValue::parse_as(UniformType::Bool, "off"),
        Ok(UniformValue::Bool(false))
    );
    assert!(UniformValue::parse_as(UniformType::Int, "abc").is_err());
    assert!(UniformValue::parse_as(UniformType::Vec2, "1,2,3").is_err());
}

#[test]
fn comments_are_stripped_keeping_lines() {
    let s = strip_comments("a // x\nb /* y\nz */ c\n");
    assert_eq!(s, "a \nb \n c\n");
}

#[test]
fn audio_annotations_parse_with_their_times_and_need_no_initializer() {
    let src = "uniform float uKick; // @audio(band, 40, 120)
uniform float uLevel = 0.0; // @audio(level, attack=0.05, release=1)
uniform float uBeat2; // @audio(beat, release=0.3)
uniform float uSpin; // @audio(band, 40, 120, integrate, release=0.2)
";
    let (specs, diags) = parse(src);
    assert!(diags.is_empty(), "{diags:?}");
    let w: Vec<Widget> = specs.iter().map(|s| s.widget.clone()).collect();
    assert_eq!(
        w,
        vec![
            Widget::Audio(AudioBinding {
                feature: AudioFeature::Band {
                    low_hz: 40.0,
                    high_hz: 120.0
                },
                attack_s: AUDIO_ATTACK_S,
                release_s: AUDIO_RELEASE_S,
                integrate: false,
            }),
            Widget::Audio(AudioBinding {
                feature: AudioFeature::Level,
                attack_s: 0.05,
                release_s: 1.0,
                integrate: false,
            }),
            Widget::Audio(AudioBinding {
                feature: AudioFeature::Beat,
                attack_s: AUDIO_ATTACK_S,
                release_s: 0.3,
                integrate: false,
            }),
            Widget::Audio(AudioBinding {
                feature: AudioFeature::Band {
                    low_hz: 40.0,
                    high_hz: 120.0
                },
                attack_s: AUDIO_ATTACK_S,
                release_s: 0.2,
                integrate: true,
            }),
        ]
    );
    assert_eq!(specs[0].default, UniformValue::Float(0.0));
}

#[test]
fn malformed_audio_annotations_say_what_to_write() {
    let cases = [
        ("uniform vec3 uK; // @audio(level)", "@audio needs a float"),
        ("uniform float uK; // @audio", "write @audio(level)"),
        (
            "uniform float uK; // @audio(band, 120, 40)",
            "low edge must be below",
        ),
        (
            "uniform float uK; // @audio(band, 40)",
            "write @audio(level)",
        ),
        (
            "uniform float uK; // @audio(band, lo, 40)",
            "not a frequency",
        ),
        (
            "uniform float uK; // @audio(level, decay=1)",
            "use attack= or release=",
        ),
        (
            "uniform float uK; // @audio(level, attack=-1)",
            "seconds from 0 to 60",
        ),
        ("uniform float uK; // @audio(pitch)", "write @audio(level)"),
    ];
    for (src, want) in cases {
        let (_, diags) = parse(src);
        assert!(
            diags.first().is_some_and(|d| d.message.contains(want)),
            "{src}: {diags:?}"
        );
    }
}

#[test]
fn an_event_is_true_for_the_frame_that_reads_it() {
    let (specs, diags) =
        parse("uniform bool uFlash = false; // @event\nuniform bool uFog = true;\n");
    assert!(diags.is_empty(), "{diags:?}");
    assert_eq!(specs[0].widget, Widget::Event);
    let mut values = std::collections::BTreeMap::new();
    values.insert("uFog".to_string(), UniformValue::Bool(true));
    assert!(
        settle_events(&specs, &mut values).is_empty(),
        "nothing fired"
    );
    values.insert("uFlash".to_string(), UniformValue::Bool(true));
    assert_eq!(
        settle_events(&specs, &mut values),
        vec!["uFlash".to_string()]
    );
    assert_eq!(values["uFlash"], UniformValue::Bool(false));
    assert_eq!(values["uFog"], UniformValue::Bool(true), "a checkbox stays");
    assert!(
        settle_events(&specs, &mut values).is_empty(),
        "settled once"
    );
}
