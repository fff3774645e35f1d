//! SudoDEM's HM curvature point (`curvdem_lab::curvature_error`) against hand-derived cases.

use curvdem_lab::curvature_error::{centre_line_frame, recheck_contact, sudodem_curvature_normal};
use curvdem_lab::rng::Rng;
use curvdem_lab::snapshot::{ContactState, ParticleState};
use curvdem_kernels::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic, ContactCurvatures};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Method, Quat, Vec3};

/// Round-off of a few rotations and trigonometric functions on unit vectors.
const ROT_TOL: f64 = 1e-12;
/// Agreement of a stiffness recomputed through the surface-point curvature routine with the
/// same stiffness from textbook curvatures: the curvature routine's accuracy (≤ 1e-10
/// relative on ellipsoids, kernels/src/shape/superellipsoid_curvature.rs) through a square root.
const STIFFNESS_REL_TOL: f64 = 1e-8;

const MAT: ElasticMaterial = ElasticMaterial { shear_modulus: 29e9, poisson: 0.31 };

fn particle(shape: Superellipsoid, position: Vec3) -> ParticleState {
    ParticleState { shape: Shape::Superellipsoid(shape), position, orientation: Quat::IDENTITY, velocity: Vec3::ZERO, volume: 1.0 }
}

fn contact(normal: Vec3, point: Vec3, delta: f64) -> ContactState {
    ContactState { i: 0, j: 1, point, normal, delta, fn_: 0.0, ft: Vec3::ZERO, kn: 1.0, ks: 1.0, sliding: false }
}

fn kn(rho1: f64, rho2: f64, delta: f64) -> f64 {
    let c = ContactCurvatures { rho1_i: rho1, rho2_i: rho2, rho1_j: rho1, rho2_j: rho2, omega: 0.0 };
    hertz_mindlin_elliptic(&c, delta, &MAT, &MAT, Method::Accurate).unwrap().kn_secant
}

#[test]
fn frame_takes_x_onto_the_centre_line() {
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let e1 = rng.rotation().rotate(Vec3::X);
        assert!((centre_line_frame(e1).rotate(Vec3::X) - e1).norm() < ROT_TOL);
    }
    assert!((centre_line_frame(-Vec3::X).rotate(Vec3::X) + Vec3::X).norm() < ROT_TOL);
}

#[test]
fn a_central_contact_is_evaluated_a_quarter_turn_away() {
    // n = e1 gives α = β = 0 and n_w = G ẑ ⟂ G x̂ = n, for any centre line.
    let mut rng = Rng::new(6);
    for _ in 0..200 {
        let e1 = rng.rotation().rotate(Vec3::X);
        let nw = sudodem_curvature_normal(e1, e1);
        assert!((nw.norm() - 1.0).abs() < ROT_TOL && nw.dot(e1).abs() < ROT_TOL, "{nw:?} vs {e1:?}");
    }
}

#[test]
fn tip_to_tip_prolate_spheroids_get_the_equator_curvatures() {
    // Two spheroids rx = ry = a, rz = c stacked along z, touching at their tips. The true
    // curvatures there are c/a² (umbilic); e1 = n = ẑ, G = the quarter turn about −ŷ, so
    // n_w = G ẑ = −x̂: SudoDEM takes the equator points, curvatures 1/a (along the equator, ŷ)
    // and a/c² (along the meridian), the same on both bodies, ω = 0 (textbook spheroid
    // curvatures).
    let (a, c, delta) = (0.3e-3, 0.45e-3, 2e-6);
    let s = Superellipsoid::new(a, a, c, 1.0, 1.0).unwrap();
    let pi = particle(s, Vec3::ZERO);
    let pj = particle(s, Vec3::new(0.0, 0.0, 2.0 * c - delta));
    assert!((sudodem_curvature_normal(Vec3::Z, Vec3::Z) + Vec3::X).norm() < ROT_TOL);
    let r = recheck_contact(&pi, &pj, &contact(Vec3::Z, Vec3::new(0.0, 0.0, c - 0.5 * delta), delta), &MAT).unwrap().unwrap();
    let right = kn(c / (a * a), c / (a * a), delta);
    let wrong = kn(1.0 / a, a / (c * c), delta);
    assert!((r.kn_contact / right - 1.0).abs() < STIFFNESS_REL_TOL, "{} vs {right}", r.kn_contact);
    assert!((r.kn_sudodem / wrong - 1.0).abs() < STIFFNESS_REL_TOL, "{} vs {wrong}", r.kn_sudodem);
    // η = 1.5: the flatter equator makes SudoDEM's stiffness 52 % too high here (the upper end
    // of the ±50 % range; side-to-side contacts of the same pair err the other way).
    assert!(r.kn_sudodem > 1.4 * r.kn_contact, "{}", r.kn_sudodem / r.kn_contact);
}

#[test]
fn spheres_written_as_superellipsoids_are_unaffected() {
    let mut rng = Rng::new(8);
    let s = Superellipsoid::new(0.4e-3, 0.4e-3, 0.4e-3, 1.0, 1.0).unwrap();
    for _ in 0..50 {
        let n = rng.rotation().rotate(Vec3::X);
        let delta = 1e-6;
        let pi = particle(s, Vec3::ZERO);
        let pj = particle(s, n * (0.8e-3 - delta));
        let r = recheck_contact(&pi, &pj, &contact(n, n * (0.4e-3 - 0.5 * delta), delta), &MAT).unwrap().unwrap();
        assert!((r.kn_sudodem / r.kn_contact - 1.0).abs() < STIFFNESS_REL_TOL);
    }
}

#[test]
fn sphere_pairs_and_separated_pairs_are_skipped() {
    let sph = Shape::Sphere(curvdem_kernels::shape::Sphere { radius: 1e-3 });
    let p = |x: f64| ParticleState { shape: sph, position: Vec3::new(x, 0.0, 0.0), orientation: Quat::IDENTITY, velocity: Vec3::ZERO, volume: 1.0 };
    assert_eq!(recheck_contact(&p(0.0), &p(1.9e-3), &contact(Vec3::X, Vec3::new(0.95e-3, 0.0, 0.0), 1e-4), &MAT).unwrap(), None);
    let s = Superellipsoid::new(0.3e-3, 0.3e-3, 0.45e-3, 1.0, 1.0).unwrap();
    assert_eq!(recheck_contact(&particle(s, Vec3::ZERO), &particle(s, Vec3::Z), &contact(Vec3::Z, Vec3::Z * 0.5, 0.0), &MAT).unwrap(), None);
}
