use super::*;

fn key(time: f64, p: [f64; 3], yaw: f64, pitch: f64) -> CameraKey {
    CameraKey {
        time,
        position: p,
        yaw,
        pitch,
        fov: None,
    }
}

fn three() -> CameraPath {
    CameraPath::new(
        vec![
            key(0.0, [0.0, 1.0, 5.0], 0.0, 0.0),
            key(1.0, [3.0, 1.5, 2.0], 40.0, -10.0),
            key(3.0, [3.5, 0.5, -4.0], 120.0, 5.0),
        ],
        Easing::None,
    )
    .expect("path")
}

#[test]
fn passes_exactly_through_every_key() {
    let path = three();
    for k in path.keys() {
        let p = path.at(k.time);
        assert!(
            (p.position - DVec3::from(k.position)).length() < 1e-12,
            "{k:?}: {p:?}"
        );
        assert!((p.yaw - k.yaw).abs() < 1e-12 && (p.pitch - k.pitch).abs() < 1e-12);
    }
}

#[test]
fn is_c1_in_time_across_the_middle_key() {
    let path = three();
    let h = 1e-6;
    // One-sided derivatives at the key agree; within segments the values vary smoothly.
    let d = |t0: f64, t1: f64| {
        let (a, b) = (path.at(t0), path.at(t1));
        (
            (b.position - a.position) / (t1 - t0),
            (b.yaw - a.yaw) / (t1 - t0),
            (b.pitch - a.pitch) / (t1 - t0),
        )
    };
    let (left, right) = (d(1.0 - h, 1.0), d(1.0, 1.0 + h));
    assert!(
        (left.0 - right.0).length() < 1e-3 * left.0.length().max(1.0),
        "{left:?} {right:?}"
    );
    assert!((left.1 - right.1).abs() < 1e-3 * left.1.abs().max(1.0));
    assert!((left.2 - right.2).abs() < 1e-3 * left.2.abs().max(1.0));
    // No jumps anywhere: steps of 1e-4 s move the camera by at most speed * 1e-4 (bounded).
    let mut prev = path.at(0.0).position;
    for i in 1..=30_000 {
        let p = path.at(f64::from(i) * 1e-4).position;
        assert!(
            (p - prev).length() < 2e-3,
            "jump at {}",
            f64::from(i) * 1e-4
        );
        prev = p;
    }
}

#[test]
fn yaw_takes_the_shortest_arc_and_time_is_held_outside() {
    let path = CameraPath::new(
        vec![
            key(0.0, [0.0; 3], 350.0, 0.0),
            key(2.0, [1.0, 0.0, 0.0], 10.0, 0.0),
        ],
        Easing::None,
    )
    .expect("path");
    let mid = path.at(1.0).yaw.rem_euclid(360.0);
    assert!(!(5.0..=355.0).contains(&mid), "through 0, not 180: {mid}");
    assert_eq!(path.at(-5.0).position, DVec3::ZERO);
    assert_eq!(path.at(9.0).position, DVec3::new(1.0, 0.0, 0.0));
}

#[test]
fn easing_rests_at_the_ends_or_at_every_key() {
    let keys = three().keys().to_vec();
    let speed = |path: &CameraPath, t: f64| {
        (path.at(t + 1e-5).position - path.at(t).position).length() / 1e-5
    };
    let ends = CameraPath::new(keys.clone(), Easing::Ends).expect("path");
    assert!(speed(&ends, 0.0) < 1e-3 && speed(&ends, 3.0 - 1e-5) < 1e-2);
    let rest = CameraPath::new(keys, Easing::Keys).expect("path");
    assert!(speed(&rest, 1.0) < 1e-3, "at rest at the middle key");
    assert!((rest.at(1.0).position - DVec3::new(3.0, 1.5, 2.0)).length() < 1e-12);
}

#[test]
fn every_key_is_exact_for_every_easing_with_uneven_times() {
    let uneven = vec![
        key(0.0, [0.0, 1.0, 5.0], 0.0, 0.0),
        key(0.5, [2.0, 1.5, 4.0], 20.0, -5.0),
        key(3.0, [3.5, 0.5, -4.0], 120.0, 5.0),
    ];
    let many: Vec<CameraKey> = (0..1000)
        .map(|i| {
            let t = f64::from(i) * 0.01 + if i > 500 { 2.0 } else { 0.0 };
            let a = f64::from(i) * 0.1;
            key(
                t,
                [a.cos() * 3.0, 1.0 + a.sin(), f64::from(i) * 0.05],
                f64::from(i),
                0.0,
            )
        })
        .collect();
    for keys in [uneven, many] {
        for easing in [Easing::None, Easing::Ends, Easing::Keys] {
            let path = CameraPath::new(keys.clone(), easing).expect("path");
            for k in &keys {
                let p = path.at(k.time);
                let off = (p.position - DVec3::from(k.position)).length();
                assert!(
                    off < 1e-9,
                    "{easing:?} key at t={}: {p:?} is {off} off",
                    k.time
                );
                assert!(
                    (p.yaw - k.yaw).abs() < 1e-9,
                    "{easing:?} t={}: yaw {}",
                    k.time,
                    p.yaw
                );
                assert!((p.pitch - k.pitch).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn ends_easing_rests_only_at_the_ends() {
    let path = CameraPath::new(three().keys().to_vec(), Easing::Ends).expect("path");
    let speed = |t: f64| (path.at(t + 1e-6).position - path.at(t).position).length() / 1e-6;
    assert!(speed(0.0) < 1e-3 && speed(3.0 - 1e-6) < 1e-2);
    assert!(
        speed(1.0) > 0.5,
        "moving through the middle key: {}",
        speed(1.0)
    );
}

#[test]
fn a_key_without_yaw_or_pitch_is_refused() {
    for (missing, text) in [
        (
            "yaw",
            "time = 0.0\nposition = [0.0, 1.0, 2.0]\npitch = 0.0\n",
        ),
        (
            "pitch",
            "time = 0.0\nposition = [0.0, 1.0, 2.0]\nyaw = 10.0\n",
        ),
    ] {
        let e = toml::from_str::<CameraKey>(text).expect_err(missing);
        assert!(e.to_string().contains(missing), "{missing}: {e}");
    }
}

#[test]
fn bad_keys_are_refused_by_index() {
    assert_eq!(
        CameraPath::new(Vec::new(), Easing::None),
        Err(PathError::NoKeys)
    );
    let one = CameraPath::new(vec![key(0.0, [0.0; 3], 0.0, 0.0)], Easing::None);
    assert_eq!(one, Err(PathError::OneKey));
    let order = CameraPath::new(
        vec![key(1.0, [0.0; 3], 0.0, 0.0), key(1.0, [1.0; 3], 0.0, 0.0)],
        Easing::None,
    );
    assert!(
        matches!(order, Err(PathError::Order { key: 1, .. })),
        "{order:?}"
    );
    let nan = CameraPath::new(
        vec![
            key(0.0, [0.0; 3], 0.0, 0.0),
            key(1.0, [f64::NAN, 0.0, 0.0], 0.0, 0.0),
        ],
        Easing::None,
    );
    assert!(
        matches!(
            nan,
            Err(PathError::NotFinite {
                key: 1,
                what: "position"
            })
        ),
        "{nan:?}"
    );
    let mut with_fov = key(1.0, [1.0; 3], 0.0, 0.0);
    with_fov.fov = Some(40.0);
    let mixed = CameraPath::new(vec![key(0.0, [0.0; 3], 0.0, 0.0), with_fov], Easing::None);
    assert!(
        matches!(mixed, Err(PathError::FovMixed { key: 1, has: true })),
        "{mixed:?}"
    );
}
