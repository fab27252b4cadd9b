//! The hard-case catalogue of `marchlab selftest`, run on this machine's GL driver
//! (llvmpipe in CI). One test per case so a failure names it.

mod common;

use marchlab_lab::selftest::{catalogue, run, Ctx};

fn check(name: &str) {
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let results = run(
        &mut Ctx {
            engine: &mut engine,
            project: &project,
            focus: None,
        },
        Some(name),
    );
    let r = results
        .iter()
        .find(|r| r.name == name)
        .unwrap_or_else(|| panic!("case {name} not in the catalogue"));
    eprintln!(
        "{}: {} error {} tolerance {} — {}",
        r.name, r.status, r.error, r.tolerance, r.detail
    );
    assert_eq!(
        r.status, "PASS",
        "{}: {} (error {} > tolerance {})",
        r.name, r.detail, r.error, r.tolerance
    );
}

macro_rules! cases {
    ($($name:ident),* $(,)?) => {
        $(#[test] fn $name() { check(stringify!($name)); })*

        #[test]
        fn every_catalogue_case_has_a_test() {
            let tested = [$(stringify!($name)),*];
            for case in catalogue() {
                assert!(tested.contains(&case.name), "case {} has no test in tests/selftest.rs", case.name);
            }
        }
    };
}

cases!(
    primitives,
    nonuniform_scale,
    grazing_plane_analytic,
    grazing_plane_plain,
    tangent_sphere,
    camera_inside,
    far_distance,
    eps_below_resolution,
    forward_normals_f64,
    forward_normals_fallbacks,
    normals,
    bend_twist_lipschitz,
    cone_prepass_skips_nothing,
    overrelax_thin_plate,
    soft_shadow_limits,
    ao_concave,
    refraction,
    fresnel,
    far_repetition,
    menger_deep,
    bounding_encloses,
    presets_no_nan,
    primitive_interiors,
    hex_prism,
    ellipsoid_bound,
    scaled_uniform,
    repetition_cells,
    cusp_normals,
    bounding_tight,
    soft_shadow_leaving,
    bend_thick,
    mirror_reflection,
    overrelax_before_plane,
    relax_thin_features,
    relax_steps_safe,
    relax_hits_on_surface,
    cone_prepass_starts_outside,
    analytic_planes_field,
    shadow_occluders_f64,
    shadow_step_floor,
    shadow_dark_exit_8bit,
    shadow_bound_clip,
    shadow_closest_approach,
    ao_exit_full_sum,
    ao_exit_f64,
    cone_prepass_jittered,
    library_exact,
    library_bounds_and_fields,
    depth_reuse_thin_features,
    depth_reuse_appearing_surface,
    depth_reuse_step_budget,
    depth_reuse_moving_thin_features,
    depth_reuse_moving_appearing_surface,
);

/// Mutation testing: every mutant of the shipped list must make some case fail (the cases
/// guarding a mutant's features run first; the whole set runs in a few minutes here, so it
/// runs in `cargo test`).
#[test]
fn every_mutant_of_the_library_is_killed() {
    let project = common::project();
    let list = marchlab_lab::selftest::mutants::load(
        &marchlab_lab::selftest::mutants::default_list(&project),
    )
    .expect("mutant list");
    assert!(list.len() >= 70, "{} mutants", list.len());
    all_killed(&list);
}

/// The two mutants the library table generates for every primitive, 2D shape and
/// polyhedron (a test of its own, so it runs beside the shipped list).
#[test]
fn every_generated_mutant_of_the_library_table_is_killed() {
    let list = marchlab_lab::selftest::mutants::generated();
    assert!(list.len() >= 80, "{} mutants", list.len());
    all_killed(&list);
}

fn all_killed(list: &[marchlab_lab::selftest::mutants::Mutant]) {
    use marchlab_lab::selftest::mutants::{run_one, Fate};
    let (_ctx, mut engine) = common::engine();
    let project = common::project();
    let scratch = tempfile::tempdir().expect("tmp");
    let mut bad = Vec::new();
    for m in list {
        match run_one(&mut engine, &project, m, scratch.path()) {
            Fate::Killed(case) => eprintln!("{}: killed by {case}", m.name),
            other => bad.push(format!("{}: {other:?}", m.name)),
        }
    }
    assert!(bad.is_empty(), "survived or stale: {bad:?}");
}
