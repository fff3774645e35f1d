//! `curvdem study stability`: a tiny version of each map classifies a known-good and a
//! known-bad parameter as the committed maps do (`reference/charts/stability_*`), and bad
//! inputs are refused naming the field.
//!
//! Wrong variants run against these tests (each made in the code, the test run, seen to fail,
//! reverted): the servo's gains ignored (`p.servo = servo` left out of `servo_run`: α = 1.5 runs
//! and γ = 0 equals γ = 0.002) fails `servo_map_*`; the servo's bounds swapped in its
//! `Class::of` call fails `servo_map_*`; the overlap watchdog's trip not classified as a failure
//! (class from the largest overlap alone) fails `overlap_map_*`; the precession term of the
//! exact symmetric top with the opposite sign fails `spin_map_*` (no second-order
//! convergence); the flat-face bounds swapped fails `flat_map_*`; the rotation map's bounds
//! swapped fails `spin_map_*`.

use curvdem_lab::specimen::Group;
use curvdem_lab::study::dt::prepare_specimens;
use curvdem_lab::study::stability::{self, Class, StabilityStudy};
use curvdem_lab::triaxial::ModelName;

fn work(name: &str) -> std::path::PathBuf { std::env::temp_dir().join(format!("curvdem-stability-{name}-{}", std::process::id())) }

/// 40 G1 spheres (preparation < 1 s): the proportional servo (γ = 0) at α = 0.5 keeps a bias
/// the integral term removes, at α = 0.1 one of several per cent (degraded), the laboratory's
/// integral servo (γ = 0.002, α = 0.5) holds the lateral walls within the accurate bound, and α = 1.5 is refused by the kernel with its `servo.alpha` error.
#[test]
fn servo_map_classifies_the_integral_servo_accurate_and_alpha_above_one_failed() {
    let dir = work("servo");
    let (mut scene, worlds) = prepare_specimens(&dir, Group::G1, 40, 1, true, false).unwrap();
    let w = &worlds[0].1;
    scene.dt_fraction = w.dt() / w.critical_timestep();
    let good = stability::servo_run(w, &scene, 0.5, 0.002, 0.002);
    let prop = stability::servo_run(w, &scene, 0.5, 0.0, 0.002);
    let slow = stability::servo_run(w, &scene, 0.1, 0.0, 0.002);
    let bad = stability::servo_run(w, &scene, 1.5, 0.002, 0.002);
    std::fs::remove_dir_all(&dir).ok();
    // The proportional servo at a tenth of the relaxation: a bias of several per cent.
    assert_eq!(slow.class, Class::Degraded, "{slow:?}");
    assert_eq!(good.class, Class::Accurate, "{good:?}");
    assert!(good.diagnostic.is_empty(), "{good:?}");
    // The integral term removes most of the proportional servo's bias.
    assert!(prop.bias > 3.0 * good.bias, "{prop:?} against {good:?}");
    assert_eq!(bad.class, Class::Failed, "{bad:?}");
    assert!(bad.diagnostic.contains("servo.alpha") && bad.diagnostic.contains("0 < alpha <= 1"), "{}", bad.diagnostic);
}

/// 40 G1 spheres with LS2: at σ0 = 100 kPa the overlaps stay small; at 1 GPa the servo
/// drives the walls in until the overlap watchdog stops the run, and its message is the
/// diagnostic.
#[test]
fn overlap_map_classifies_ls2_at_sigma0_not_failed_and_at_1_gpa_failed_by_the_watchdog() {
    let dir = work("overlap");
    let (mut scene, worlds) = prepare_specimens(&dir, Group::G1, 40, 1, true, true).unwrap();
    let ls2 = &worlds.iter().find(|(m, _)| *m == ModelName::LS2).unwrap().1;
    scene.dt_fraction = ls2.dt() / ls2.critical_timestep();
    let good = stability::overlap_run(ls2, &scene, "LS2", 1e5, 2000);
    let bad = stability::overlap_run(ls2, &scene, "LS2", 1e9, 20_000);
    std::fs::remove_dir_all(&dir).ok();
    assert_ne!(good.class, Class::Failed, "{good:?}");
    assert!(good.max_overlap < stability::OVERLAP_DEGRADED && good.diagnostic.is_empty(), "{good:?}");
    assert!((good.p_over_target - 1.0).abs() < 0.05, "{good:?}");
    assert_eq!(bad.class, Class::Failed, "{bad:?}");
    assert!(bad.diagnostic.contains("watchdog") && bad.diagnostic.contains("of the particle size"), "{}", bad.diagnostic);
}

/// A sphere (ε = 1) is untouched by the floor; a block at its face centre (ε = 0.1: ρ = 0 in
/// f64) has curvatures the kernel refuses, and (ε = 0.3) 0.1 r off it a raw force far above the floored one (0.3 r off it, within 10×), each
/// with a finite floored force at most 10× two spheres' (the floor's bound); near its corner
/// (0.9 r) the block is curved and untouched.
#[test]
fn flat_map_classifies_a_sphere_accurate_and_a_block_face_failed_without_the_floor() {
    let good = stability::flat_contact(1.0, 0.3, 1e-3).unwrap();
    assert_eq!(good.class, Class::Accurate, "{good:?}");
    assert!(!good.floor_acts && good.raw_over_floor == 0.0 && good.raw_status == "ok", "{good:?}");
    let corner = stability::flat_contact(0.3, 0.9, 1e-3).unwrap();
    assert_eq!(corner.class, Class::Accurate, "{corner:?}");
    let centre = stability::flat_contact(0.1, 0.0, 1e-3).unwrap();
    assert_eq!(centre.class, Class::Failed, "{centre:?}");
    assert!(centre.raw_status.starts_with("invalid"), "{}", centre.raw_status);
    let face = stability::flat_contact(0.3, 0.1, 1e-3).unwrap();
    assert_eq!(face.class, Class::Failed, "{face:?}");
    assert!(face.raw_over_floor > 2.0 * stability::FLAT_DEGRADED, "{face:?}");
    let mid = stability::flat_contact(0.3, 0.3, 1e-3).unwrap();
    assert_eq!(mid.class, Class::Degraded, "{mid:?}");
    for r in [centre, face] {
        assert!(r.floor_acts && r.floor_over_sphere.is_finite() && r.floor_over_sphere <= 10.0 + 1e-9, "{r:?}");
    }
}

/// A prolate body (η = 3): 1 mrad per step over 10 rad is accurate, 0.03 rad per step over
/// 100 rad degraded, 1 rad per step over 100 rad has lost its orientation; between 4e-3 and 2e-3 rad per step the error falls by 4 ± 0.1
/// (second order: the integrator converges to the exact top, so the reference is right).
#[test]
fn spin_map_classifies_small_steps_accurate_and_a_radian_per_step_failed() {
    let good = stability::spin_run(3.0, 1e-3, 10.0).unwrap();
    assert_eq!(good.class, Class::Accurate, "{good:?}");
    let bad = stability::spin_run(3.0, 1.0, 100.0).unwrap();
    assert_eq!(bad.class, Class::Failed, "{bad:?}");
    let mid = stability::spin_run(3.0, 0.03, 100.0).unwrap();
    assert_eq!(mid.class, Class::Degraded, "{mid:?}");
    let a = stability::spin_run(3.0, 4e-3, 20.0).unwrap().orientation_error;
    let b = stability::spin_run(3.0, 2e-3, 20.0).unwrap().orientation_error;
    assert!((a / b - 4.0).abs() < 0.1, "ratio {} ({a:e} / {b:e})", a / b);
}

/// The committed D1/D2 and convergence CSVs, read back: naive D1/D2 accurate at m = 1e-2 and
/// failed at m = 1e-16; the contact solver accurate on (ε, η) = (0.5, 1) and failed at
/// (1.9, 1). Fails for a classifier with its bounds swapped (m = 1e-2 would be failed).
#[test]
fn committed_maps_are_classified() {
    let charts = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/charts");
    let d = stability::naive_d_points(&charts).unwrap();
    assert_eq!(d.iter().find(|p| p.label == "m=1e-2").unwrap().class, Class::Accurate);
    assert_eq!(d.iter().find(|p| p.label == "m=1e-16").unwrap().class, Class::Failed);
    let n = stability::newton_points(&charts).unwrap();
    assert_eq!(n.iter().find(|p| p.label.starts_with("eps=0.5 eta=1 ")).unwrap().class, Class::Accurate);
    assert_eq!(n.iter().find(|p| p.label.starts_with("eps=1.9 eta=1 ")).unwrap().class, Class::Failed);
    assert_eq!(Class::of(0.5 * stability::SERVO_ACCURATE, stability::SERVO_ACCURATE, stability::SERVO_DEGRADED), Class::Accurate);
    assert_eq!(Class::of(2.0 * stability::SERVO_DEGRADED, stability::SERVO_ACCURATE, stability::SERVO_DEGRADED), Class::Failed);
    assert_eq!(Class::of(f64::NAN, 1.0, 2.0), Class::Failed);
}

#[test]
fn bad_study_inputs_are_refused_naming_the_field() {
    let d = StabilityStudy::default();
    assert!(d.validate().is_ok());
    let err = |s: StabilityStudy| s.validate().unwrap_err().to_string();
    let e = err(StabilityStudy { servo_integrals: vec![0.0, 2.0], ..d.clone() });
    assert!(e.contains("servo_integrals") && e.contains("0 <= integral <= 1"), "{e}");
    let e = err(StabilityStudy { overlap_steps: 10, ..d.clone() });
    assert!(e.contains("overlap_steps"), "{e}");
    let e = err(StabilityStudy { flat_eps: vec![1.5], ..d.clone() });
    assert!(e.contains("flat_eps") && e.contains("0 < eps <= 1"), "{e}");
    let e = err(StabilityStudy { spin_steps: vec![], ..d.clone() });
    assert!(e.contains("spin_steps"), "{e}");
    let e = err(StabilityStudy { threads: 0, ..d });
    assert!(e.contains("threads"), "{e}");
}
