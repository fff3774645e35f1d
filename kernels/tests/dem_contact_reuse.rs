//! Kinematic contact reuse (`SolverSettings::reuse_angle`): a superellipsoid pair keeps its last
//! solved contact while the first-order bound of its normal's change (`dem::reuse_rates`) stays
//! within the angle. Checked against a fresh solve of every recorded contact at the poses of
//! its step: the normal within the angle, the overlap within `(R_i + R_j) θ²/2`.
//!
//! The scene: 64 superellipsoids (ε 0.6–1.4, nearly aligned) on a grid pressed into each other
//! by ~1e-4 semi-axes between walls, the upper z wall driven down slowly: after the release
//! has settled the grains turn by ~1e-6 rad per step against each other (as in the laboratory's
//! sheared G3 specimen: 1.5e-6).

mod common;

use curvdem_kernels::dem::{reuse_rates, Params, World};
use curvdem_kernels::geom::{self, Pose, SolverSettings, WarmStart};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{ContactCurvatures, CurvatureRegularisation, Shape, Superellipsoid};
use curvdem_kernels::tol::{REUSE_DELTA_OF_BOUND, REUSE_NORMAL_OF_ANGLE, REUSE_SOLVE_NOISE};
use curvdem_kernels::{Quat, Vec3};

const R0: f64 = 1e-3;
/// Steps before the check: the released overlaps' rattle has decayed (local damping).
const SETTLE: u64 = 400;

/// The pressed grid of superellipsoids ([`common::pressed_grid`]) after `steps` steps with
/// `solver`.
fn pressed(solver: SolverSettings, steps: u64) -> World {
    let params = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), solver, ..Params::default() };
    let mut w = common::pressed_grid(params, R0, |_, _, _| None);
    w.step(steps).unwrap();
    w
}

/// Over `steps` steps of `w`: the largest normal error of a recorded contact against a fresh
/// solve at its step's poses over `angle`, the largest overlap error over
/// `(R_i + R_j) angle²/2` (`R = 1/ρII`, regularised), and the contacts reused and solved.
fn errors_against_solves(w: &mut World, steps: u64, angle: f64) -> (f64, f64, u64, u64) {
    let (mut normal, mut delta, mut reused, mut solved) = (0.0f64, 0.0f64, 0, 0);
    for _ in 0..steps {
        let poses: Vec<Pose> = w.positions().iter().zip(w.orientations()).map(|(&position, &orientation)| Pose { position, orientation }).collect();
        let st = w.step(1).unwrap();
        reused += st.reused;
        solved += st.solves;
        let shapes = w.shapes();
        for c in w.contacts() {
            let (i, j) = (c.i as usize, c.j as usize);
            let (fresh, curv) = geom::contact_and_curvatures_with(&shapes[i], &poses[i], &shapes[j], &poses[j], &mut WarmStart::default(), &SolverSettings::DEFAULT).unwrap().expect("the fresh solve finds the contact");
            let curv: ContactCurvatures = curv.regularised_with(&shapes[i], &shapes[j], CurvatureRegularisation::DEFAULT);
            normal = normal.max((c.normal - fresh.normal).norm() / angle);
            let bound = (1.0 / curv.rho2_i + 1.0 / curv.rho2_j) * angle * angle / 2.0;
            delta = delta.max((c.delta - fresh.delta).abs() / bound);
        }
    }
    (normal, delta, reused, solved)
}

/// With a reuse angle of 1e-5 rad most contacts are reused, every recorded normal is within the
/// angle of a fresh solve's and every overlap within the bound (measured: see the printed
/// ratios and `tol::REUSE_*`). Run with ten times the angle and checked against the smaller one,
/// the same check fails (6.4): it resolves a reuse looser than claimed. Wrong rates run: without
/// the turn term the normals end 6.1 angles off, without the tangential-shift term 1.06.
#[test]
fn reused_contacts_are_within_the_angle_of_a_solve() {
    let angle = 1e-5;
    let mut w = pressed(SolverSettings { reuse_angle: angle, ..SolverSettings::DEFAULT }, SETTLE);
    let (n, d, reused, solved) = errors_against_solves(&mut w, 60, angle);
    eprintln!("angle {angle:e}: normal error / angle {n:.3}, overlap error / bound {d:.3e}, {reused} reused, {solved} solved");
    assert!(reused as f64 >= 0.3 * (reused + solved) as f64, "{reused} reused of {}", reused + solved);
    assert!(n <= REUSE_NORMAL_OF_ANGLE, "normal error {n} of the angle");
    assert!(d <= REUSE_DELTA_OF_BOUND, "overlap error {d} of the bound");
    let mut loose = pressed(SolverSettings { reuse_angle: 10.0 * angle, ..SolverSettings::DEFAULT }, SETTLE);
    let (n10, _, _, _) = errors_against_solves(&mut loose, 60, angle);
    eprintln!("angle {:e} checked against {angle:e}: normal error / angle {n10:.3}", 10.0 * angle);
    assert!(n10 > REUSE_NORMAL_OF_ANGLE, "a ten times looser reuse passes the check: {n10}");
}

/// Off (the default) nothing is reused, and the loop's solves agree with the fresh cold solves
/// far below the reuse angles studied: the check above resolves the reuse, not the solver. (The
/// default loop's bits are `dem_step_golden.rs`'s digests, recorded before the setting existed.)
#[test]
fn reuse_off_reuses_nothing() {
    let mut w = pressed(SolverSettings::DEFAULT, SETTLE);
    let (n, _, reused, solved) = errors_against_solves(&mut w, 10, 1.0);
    eprintln!("reuse off: normal error {n:e} rad, {solved} solved");
    assert_eq!(reused, 0);
    assert!(solved > 0);
    assert!(n <= REUSE_SOLVE_NOISE, "{n:e}");
}

/// Two equal spheres (as superellipsoids with ε = 1): the common normal is the centre line,
/// so a tangential shift `u` of one turns it by `u/|d|` exactly, and `reuse_rates`' shift rate is
/// `1/((2r − δ) θ)`: tight. Catches a rate without the overlap term or with the radii summed
/// the other way.
#[test]
fn reuse_rates_are_exact_for_spheres() {
    let r = 1e-3;
    let delta = 1e-6;
    let c = ContactCurvatures { rho1_i: 1.0 / r, rho2_i: 1.0 / r, rho1_j: 1.0 / r, rho2_j: 1.0 / r, omega: 0.0 };
    let angle = 1e-5;
    let (shift, turn) = reuse_rates(angle, r, &c, &c, delta).unwrap();
    let lambda = 2.0 * r - delta;
    assert!((shift * lambda * 0.999 * angle - 1.0).abs() < 1e-12, "{shift:e}");
    // the turn rate: r/λ from the points' move plus min(R/λ, 1 + R/λ) from the sliding
    assert!((turn * 0.999 * angle - 2.0 * r / lambda).abs() < 1e-12, "{turn:e}");
    // a pair whose curvatures leave no positive λ is not reused
    let sharp = ContactCurvatures { rho1_i: 1e9, rho2_i: 1e9, rho1_j: 1e9, rho2_j: 1e9, omega: 0.0 };
    assert!(reuse_rates(angle, r, &sharp, &sharp, 1e-6).is_none());
    // the fresh normal of the shifted pair turns by u/|d|, within the angle at the bound
    let s = Shape::Superellipsoid(Superellipsoid::new(r, r, r, 1.0, 1.0).unwrap());
    let pa = Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY };
    let d = Vec3::new(lambda, 0.0, 0.0);
    let u = 1.0 / shift;
    let pb = Pose { position: d + Vec3::new(0.0, u, 0.0), orientation: Quat::IDENTITY };
    let c = geom::contact(&s, &pa, &s, &pb, &mut WarmStart::default()).unwrap().unwrap();
    let turned = (c.normal - Vec3::X).norm();
    assert!(turned <= angle && turned >= 0.99 * angle, "{turned:e}");
}

/// A world saved while contacts are kept for reuse continues bit for bit (the kept contacts,
/// `World::reuse_states`, are in its serialised form). Catches a checkpoint that drops them
/// (the restored run would solve the contacts the straight run reuses) and a restored world
/// whose kept contacts are not those saved. (Serialisation is the `serde` feature, which the
/// workspace's test run enables through the laboratory.)
#[cfg(feature = "serde")]
#[test]
fn kept_contacts_resume_bit_for_bit() {
    let mut straight = pressed(SolverSettings { reuse_angle: 1e-5, ..SolverSettings::DEFAULT }, SETTLE);
    let kept = straight.reuse_states().iter().filter(|r| r.shift > 0.0).count();
    let json = serde_json::to_string(&straight).unwrap();
    let mut restored: World = serde_json::from_str(&json).unwrap();
    restored.validate_restored().unwrap();
    assert_eq!(straight, restored, "the restored world differs from the saved one");
    let (a, b) = (straight.step(1).unwrap(), restored.step(1).unwrap());
    assert_eq!(straight, restored, "the runs diverged at the step after the restore");
    let (a2, b2) = (straight.step(100).unwrap(), restored.step(100).unwrap());
    assert_eq!(straight, restored, "the runs diverged after the restore");
    assert_eq!((a, a2), (b, b2));
    eprintln!("{kept} contacts kept at the save; {} reused on the next step", a.reused);
    assert!(kept > 0 && a.reused > 0, "no contact kept ({kept}) or reused ({})", a.reused);
    // without the kept contacts (as a checkpoint that dropped them) the next step differs
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v.as_object_mut().unwrap().remove("reuse");
    let mut dropped: World = serde_json::from_value(v).unwrap();
    let mut again: World = serde_json::from_str(&json).unwrap();
    dropped.step(1).unwrap();
    again.step(1).unwrap();
    assert_ne!(dropped.positions(), again.positions());
    // kept contacts not parallel to the pair list, or not finite, are refused naming the field
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v["reuse"].as_array_mut().unwrap().pop();
    let short: World = serde_json::from_value(v).unwrap();
    assert_eq!(short.validate_restored().unwrap_err().field, "reuse");
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v["reuse"][0]["shift"] = serde_json::json!(-1.0);
    let negative: World = serde_json::from_value(v).unwrap();
    let e = negative.validate_restored().unwrap_err();
    assert_eq!((e.field, e.index), ("reuse", Some(0)));
    // an entry with shift 0 holds nothing: one that keeps a contact's fields with it is
    // refused (the step tells kept contacts by `shift > 0` and would carry the stale fields on)
    let k = straight.reuse_states().iter().position(|r| r.shift > 0.0).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v["reuse"][k]["shift"] = serde_json::json!(0.0);
    let stale: World = serde_json::from_value(v).unwrap();
    let e = stale.validate_restored().unwrap_err();
    assert_eq!((e.field, e.index), ("reuse", Some(k)), "{e}");
}

/// Off, the world's serialised form has no `reuse` field (checkpoints read and write as before
/// the setting existed).
#[cfg(feature = "serde")]
#[test]
fn reuse_off_leaves_checkpoints_as_before() {
    let w = pressed(SolverSettings::DEFAULT, 5);
    let v: serde_json::Value = serde_json::to_value(&w).unwrap();
    assert!(v.get("reuse").is_none());
    assert!(v["params"]["solver"].is_null() || v["params"]["solver"].get("reuse_angle").is_none());
}
