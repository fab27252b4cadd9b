//! `ao_exit`: ambient occlusion that stops once fully occluded must give what the full sum
//! gives, clamped, at every point: checked against the same probe without the exit, and
//! against the thesis's AO formula (Výpis 16, as lighting.glsl normalises it) in f64.

use glam::DVec3;

use super::probe::ProbeSpec;
use super::{Case, CaseError, Ctx, Outcome};
use marchlab_scene::scene::{Effect, Marcher};

pub fn cases() -> Vec<Case> {
    vec![
        Case { name: "ao_exit_full_sum", description: "AO in and around a concave corner (three planes) at 1, 5 and 16 samples, intensities 0.5 to 6, with ao_exit vs without: error = points where they differ by over 1e-6", guards: &["ao_exit", "ao"], run: full_sum },
        Case { name: "ao_exit_f64", description: "the same points with ao_exit (and plain) vs the AO sum in f64 over the exact corner distance min(x, y, z): error = max |difference|", guards: &["ao_exit", "ao"], run: against_f64 },
    ]
}

/// (samples, intensity, radius) combinations: some fully occluded before the last sample.
const SETTINGS: &[(u32, f64, f64)] = &[
    (1, 1.0, 0.4),
    (5, 1.0, 0.4),
    (5, 3.0, 0.4),
    (16, 6.0, 0.8),
    (5, 0.5, 2.0),
];

/// Points in the corner x, y, z >= 0 of probe scene 5, with the normal they sample along.
fn points() -> Vec<(DVec3, DVec3)> {
    let mut out = Vec::new();
    let diag = DVec3::ONE.normalize();
    for i in 0..10 {
        let d = 0.002 + 0.06 * f64::from(i);
        out.push((diag * d, diag));
        out.push((DVec3::new(d, 0.001, d * 0.5), DVec3::Y));
        out.push((DVec3::new(0.001, 0.3 * d, 1.0), DVec3::X));
        out.push((
            DVec3::new(d + 0.5, d * 0.2 + 0.001, 0.01),
            DVec3::new(0.0, 1.0, 1.0).normalize(),
        ));
    }
    out
}

fn ao(
    ctx: &mut Ctx,
    marcher: &'static [Marcher],
    (samples, intensity, radius): (u32, f64, f64),
    pts: &[(DVec3, DVec3)],
) -> Result<Vec<f64>, CaseError> {
    let inputs: Vec<[[f64; 4]; 2]> = pts
        .iter()
        .map(|(p, n)| [[p.x, p.y, p.z, 0.0], [n.x, n.y, n.z, 1.0]])
        .collect();
    let (s, i, r) = (
        samples.to_string(),
        intensity.to_string(),
        radius.to_string(),
    );
    let spec = ProbeSpec {
        file: "shading.glsl",
        effects: &[Effect::SoftShadows, Effect::Ao],
        marcher,
        defines: &[],
        values: &[
            ("uScene", "5"),
            ("uAoSamples", &s),
            ("uAoIntensity", &i),
            ("uAoRadius", &r),
        ],
    };
    Ok(ctx
        .probe(&spec, &inputs, 1)?
        .iter()
        .map(|o| f64::from(o[0][2]))
        .collect())
}

fn full_sum(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let pts = points();
    let (mut differ, mut occluded) = (Vec::new(), 0);
    for setting in SETTINGS {
        let full = ao(ctx, &[], *setting, &pts)?;
        let exit = ao(ctx, &[Marcher::AoExit], *setting, &pts)?;
        for (k, (a, b)) in full.iter().zip(&exit).enumerate() {
            occluded += usize::from(*a == 0.0);
            if (a - b).abs() > 1e-6 {
                differ.push(format!("{setting:?} point {k}: {a:.6} vs {b:.6}"));
            }
        }
    }
    let detail = format!(
        "{} points x {} settings ({occluded} fully occluded); {}",
        pts.len(),
        SETTINGS.len(),
        if differ.is_empty() {
            "all equal".to_string()
        } else {
            differ.join("; ")
        }
    );
    Ok(Outcome::new(differ.len() as f64, 0.0, detail))
}

/// lighting.glsl's ambientOcclusion in f64 over the corner's exact distance.
fn exact_ao(p: DVec3, n: DVec3, (samples, intensity, radius): (u32, f64, f64)) -> f64 {
    let corner = |q: DVec3| q.x.min(q.y).min(q.z);
    let sum: f64 = (1..=samples)
        .map(|i| {
            let dist = radius * f64::from(i) / f64::from(samples);
            ((dist - corner(p + n * dist)) / dist).max(0.0)
        })
        .sum();
    (1.0 - sum * intensity / f64::from(samples)).clamp(0.0, 1.0)
}

fn against_f64(ctx: &mut Ctx) -> Result<Outcome, CaseError> {
    let pts = points();
    let mut worst = 0.0f64;
    for marcher in [&[][..], &[Marcher::AoExit]] {
        for setting in SETTINGS {
            for ((p, n), got) in pts.iter().zip(ao(ctx, marcher, *setting, &pts)?) {
                worst = worst.max((got - exact_ao(*p, *n, *setting)).abs());
            }
        }
    }
    Ok(Outcome::new(
        worst,
        2e-5,
        format!(
            "{} points x {} settings, plain and ao_exit: max |AO - f64| {worst:.2e}",
            pts.len(),
            SETTINGS.len()
        ),
    ))
}
