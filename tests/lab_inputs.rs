//! `curvdem triaxial` inputs: the smallest specimen, the projected shear length and its step
//! limit. Each refusal below was accepted before: `--particles 1` ran and reported q/p = 0 and
//! an inertial number of inf; `--strain-rate 1e-9` started a shear of ≈ 8e12 steps.

use curvdem::cli::lab::{scene_from_args, TriaxialArgs};
use curvdem_lab::specimen::{generate, Group, SpecimenConfig};
use curvdem_lab::triaxial::{ModelName, TriaxialScene, DT_ESTIMATE_RATIO, MIN_PARTICLES};
use curvdem_lab::world_rig::DemRig;

#[test]
fn too_few_particles_are_refused_with_the_reason() {
    for n in [1, 8, MIN_PARTICLES - 1] {
        let e = scene_from_args(&TriaxialArgs { particles: Some(n), ..TriaxialArgs::default() }).unwrap_err().to_string();
        assert!(e.contains(&format!("particles = {n}")) && e.contains("valid range is 27 <= particles") && e.contains("no interior grains"), "{e}");
    }
    // The minimum itself is valid (catches `<=` for `<`).
    scene_from_args(&TriaxialArgs { particles: Some(MIN_PARTICLES), ..TriaxialArgs::default() }).unwrap();
    // A scene file is held to the same minimum.
    assert!(TriaxialScene::from_toml("particles = 2").unwrap_err().to_string().contains("particles = 2"));
}

#[test]
fn a_shear_beyond_the_step_limit_is_refused_unless_the_limit_is_raised() {
    let slow = TriaxialArgs { strain_rate: Some(1e-9), ..TriaxialArgs::default() };
    let e = scene_from_args(&slow).unwrap_err().to_string();
    for want in ["protocol.strain_rate = 1e-9", "protocol.max_shear_steps = 100000000", "--max-steps", "steps per specimen"] {
        assert!(e.contains(want), "`{e}` lacks `{want}`");
    }
    // Raising the limit above the projection accepts it (catches a limit that cannot be raised).
    let pr = TriaxialScene { protocol: curvdem_lab::protocol::ProtocolConfig { strain_rate: 1e-9, ..Default::default() }, ..TriaxialScene::default() }.shear_projection();
    let raised = TriaxialArgs { max_steps: Some(pr.steps.ceil() as u64), ..slow };
    let s = scene_from_args(&raised).unwrap();
    assert_eq!(s.protocol.max_shear_steps, pr.steps.ceil() as u64);
    // ... and just below it refuses again (the comparison is with the projection, not a constant).
    let e = scene_from_args(&TriaxialArgs { max_steps: Some((0.99 * pr.steps) as u64), strain_rate: Some(1e-9), ..TriaxialArgs::default() }).unwrap_err().to_string();
    assert!(e.contains("protocol.max_shear_steps"), "{e}");
    // The paper's scene is well inside the default limit: ≈ 8.4e5 steps (G1, 0.01/s, 40 %).
    let paper = TriaxialScene::default().shear_projection();
    assert!((paper.steps / 8.4e5 - 1.0).abs() < 0.05, "paper projection {paper:?}");
}

/// The projection's time step against the loop's on generated specimens (60 grains): every
/// group and model within [`DT_ESTIMATE_RATIO`] (a wrong mass, stiffness or radius in the
/// estimate is off by far more, e.g. diameter for radius: 2.8×, density ×1e6: 1000×).
#[test]
fn projected_time_step_matches_the_generated_specimens() {
    let mut worst: f64 = 1.0;
    for group in [Group::G1, Group::G2, Group::G3] {
        for model in [ModelName::HM, ModelName::LS1, ModelName::LS2] {
            let scene = TriaxialScene { group, models: vec![model], particles: 60, ..TriaxialScene::default() };
            let sp = generate(&SpecimenConfig::paper(group, 60)).unwrap();
            let rig = DemRig::new(&sp, scene.params(model), scene.material.density, scene.dt_fraction).unwrap();
            let ratio = scene.shear_projection().dt / rig.world.dt();
            eprintln!("{} {}: estimate/actual dt = {ratio:.3}", group.name(), model.name());
            worst = worst.max(ratio).max(1.0 / ratio);
        }
    }
    eprintln!("worst estimate/actual (either way) {worst:.3}");
    assert!(worst <= DT_ESTIMATE_RATIO, "{worst}");
}
