//! The DEM step's prepared superellipsoid pairs (`geom::contact_prepared`,
//! `geom::contact_and_curvatures_prepared` on `PreparedSuperellipsoid`s built once per body),
//! which the dispatcher (`geom::contact_with`, `geom::contact_and_curvatures_with`) also takes
//! for two superellipsoids, against the generic support-map route behind the same broad phase
//! (bounding spheres, then the world boxes of the semi-axes; then
//! `geom::contact_convex_with` / `contact_convex_curvatures` of the shapes, which pose each
//! body from its quaternion), on warm-started sequences of superellipsoid pairs moving as in a
//! DEM run: ε1 = ε2 bodies of the paper's range, ε1 ≠ ε2 bodies and ellipsoids (the support
//! map's three branches), overlapping, broad-phase-separated and solver-separated pairs.
//!
//! Checks: the contact (or `None`) and the warm start are bit-identical at every step, and the
//! dispatcher returns the prepared route's result; a shape or pose that fails validation is
//! not prepared (the step then takes the dispatcher, which names the field). The check can
//! fail: a prepared body whose rotation matrix is that of an orientation turned by 1e-12 rad
//! differs in the last bits of the contact (`a_rotation_off_by_1e_12_rad_is_caught`); building
//! the prepared body with no ε1 = ε2 constants (`form: None` in
//! `PreparedSuperellipsoid::of_valid`, the general support map) made
//! `prepared_pairs_match_the_generic_route_bit_for_bit` fail (pair 0, δ in its last bits).

mod common;

use common::SplitMix64;
use curvdem_kernels::geom::broad_phase::{bounding_spheres_overlap, Aabb};
use curvdem_kernels::geom::contact_convex::contact_convex_curvatures;
use curvdem_kernels::geom::{contact_and_curvatures_prepared, contact_and_curvatures_with, contact_convex_with, contact_prepared, contact_with, Contact, Pose, PreparedSuperellipsoid, SolverSettings, WarmStart};
use curvdem_kernels::Error;
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

fn unit(rng: &mut SplitMix64) -> Vec3 {
    loop {
        let v = Vec3::new(2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0);
        if v.norm2() > 1e-3 && v.norm2() <= 1.0 {
            return v.try_normalize().unwrap();
        }
    }
}

fn shape(rng: &mut SplitMix64, kind: u32) -> Superellipsoid {
    let (rx, ry, rz) = (1.0 + 0.5 * rng.next(), 0.8 + 0.5 * rng.next(), 0.7 + 0.5 * rng.next());
    let e = 0.5 + 0.9 * rng.next();
    match kind % 3 {
        0 => Superellipsoid::new(rx, ry, rz, e, e).unwrap(),
        1 => Superellipsoid::new(rx, ry, rz, e, 0.5 + 0.9 * rng.next()).unwrap(),
        _ => Superellipsoid::new(rx, ry, rz, 1.0, 1.0).unwrap(),
    }
}

/// The contact of two superellipsoids by the generic route: the broad phase the dispatcher
/// applies (bounding spheres of `bounding_radius_bound`, then the world boxes of the
/// semi-axes), then the shapes' own support maps posed from the quaternions
/// (`contact_convex_with`, or `contact_convex_curvatures` for its contact).
fn generic_route(a: &Superellipsoid, pi: &Pose, b: &Superellipsoid, pj: &Pose, warm: &mut WarmStart, curved: bool) -> Result<Option<Contact>, Error> {
    let half = |s: &Superellipsoid| Vec3::new(s.rx, s.ry, s.rz);
    if !bounding_spheres_overlap(pi.position, a.bounding_radius_bound(), pj.position, b.bounding_radius_bound())
        || !Aabb::of_oriented_box(half(a), pi).overlaps(&Aabb::of_oriented_box(half(b), pj))
    {
        return Ok(None);
    }
    let settings = SolverSettings::DEFAULT;
    if curved {
        contact_convex_curvatures(a, pi, b, pj, warm, &settings).map(|r| r.map(|(c, _)| c))
    } else {
        contact_convex_with(a, pi, b, pj, warm, &settings)
    }
}

/// Runs `pairs` sequences of `steps` steps; `perturb` turns body i's prepared rotation matrix
/// by that angle (0: none). Returns (steps compared, overlapping steps, separated steps, the
/// first mismatch as text).
fn run(seed: u64, pairs: usize, steps: usize, perturb: f64) -> (usize, usize, usize, Option<String>) {
    let mut rng = SplitMix64::new(seed);
    let settings = SolverSettings::DEFAULT;
    let (mut compared, mut overlaps, mut apart) = (0, 0, 0);
    for p in 0..pairs {
        let (a, b) = (shape(&mut rng, p as u32), shape(&mut rng, p as u32 / 3));
        let (sa, sb) = (Shape::Superellipsoid(a), Shape::Superellipsoid(b));
        let mut qi = Quat::from_axis_angle(unit(&mut rng), 3.0 * rng.next());
        let mut qj = Quat::from_axis_angle(unit(&mut rng), 3.0 * rng.next());
        // centre distance from deep overlap to beyond the bounding spheres
        let dir = unit(&mut rng);
        let mut dist = 0.8 + 2.4 * rng.next();
        let (mut w_general, mut w_prepared) = (WarmStart::default(), WarmStart::default());
        let (turn_i, turn_j) = (unit(&mut rng), unit(&mut rng));
        for _ in 0..steps {
            let pi = Pose { position: Vec3::new(0.1, -0.2, 0.3), orientation: qi };
            let pj = Pose { position: pi.position + dir * dist, orientation: qj };
            let mut prep_i = PreparedSuperellipsoid::new(&sa, &pi).expect("valid body i");
            let prep_j = PreparedSuperellipsoid::new(&sb, &pj).expect("valid body j");
            if perturb != 0.0 {
                prep_i.rot = Quat::from_axis_angle(turn_i, perturb).mul(qi).to_mat3();
            }
            let curved = p % 2 == 0;
            let general = generic_route(&a, &pi, &b, &pj, &mut w_general, curved);
            let (mut w_dispatcher, warm_before) = (w_prepared, w_prepared);
            let (prepared, dispatcher) = if curved {
                let prepared = contact_and_curvatures_prepared(&prep_i, &prep_j, &mut w_prepared, &settings);
                let dispatcher = contact_and_curvatures_with(&sa, &pi, &sb, &pj, &mut w_dispatcher, &settings);
                (format!("{:?}", prepared.as_ref().map(|r| r.map(|(c, _)| c))), format!("{prepared:?} {w_prepared:?}") != format!("{dispatcher:?} {w_dispatcher:?}"))
            } else {
                let prepared = contact_prepared(&prep_i, &prep_j, &mut w_prepared, &settings);
                let dispatcher = contact_with(&sa, &pi, &sb, &pj, &mut w_dispatcher, &settings);
                (format!("{prepared:?}"), format!("{prepared:?} {w_prepared:?}") != format!("{dispatcher:?} {w_dispatcher:?}"))
            };
            if dispatcher {
                return (compared, overlaps, apart, Some(format!("pair {p}: the dispatcher differs from the prepared route (warm start before: {warm_before:?})")));
            }
            compared += 1;
            match &general {
                Ok(Some(_)) => overlaps += 1,
                Ok(None) => apart += 1,
                Err(_) => {}
            }
            // Debug output shows every f64 to its last bit (shortest round-trip form).
            let (g, r) = (format!("{general:?} {w_general:?}"), format!("{prepared} {w_prepared:?}"));
            if g != r {
                return (compared, overlaps, apart, Some(format!("pair {p}: generic {g}\nprepared {r}")));
            }
            qi = Quat::from_axis_angle(turn_i, 3e-4).mul(qi);
            qj = Quat::from_axis_angle(turn_j, 5e-4).mul(qj);
            dist -= 2e-4;
        }
    }
    (compared, overlaps, apart, None)
}

#[test]
fn prepared_pairs_match_the_generic_route_bit_for_bit() {
    let (compared, overlaps, apart, mismatch) = run(0x9e3779b97f4a7c15, 150, 40, 0.0);
    assert!(mismatch.is_none(), "{}", mismatch.unwrap());
    // both outcomes exercised in quantity
    assert_eq!(compared, 6000);
    assert!(overlaps > 1000 && apart > 1000, "overlaps {overlaps}, apart {apart}");
}

#[test]
fn a_rotation_off_by_1e_12_rad_is_caught() {
    let (_, _, _, mismatch) = run(0x9e3779b97f4a7c15, 150, 40, 1e-12);
    assert!(mismatch.is_some(), "a rotation 1e-12 rad off went unnoticed");
}

#[test]
fn invalid_bodies_are_not_prepared() {
    let s = Shape::Superellipsoid(Superellipsoid::new(1.0, 1.0, 1.0, 0.6, 0.6).unwrap());
    let ok = Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY };
    assert!(PreparedSuperellipsoid::new(&s, &ok).is_some());
    let bad_q = Pose { position: Vec3::ZERO, orientation: Quat::new(1.0, 0.1, 0.0, 0.0) };
    assert!(PreparedSuperellipsoid::new(&s, &bad_q).is_none());
    let bad_p = Pose { position: Vec3::new(f64::NAN, 0.0, 0.0), orientation: Quat::IDENTITY };
    assert!(PreparedSuperellipsoid::new(&s, &bad_p).is_none());
    let bad_shape = Shape::Superellipsoid(Superellipsoid { eps1: 2.5, ..Superellipsoid::new(1.0, 1.0, 1.0, 0.6, 0.6).unwrap() });
    assert!(PreparedSuperellipsoid::new(&bad_shape, &ok).is_none());
    assert!(PreparedSuperellipsoid::new(&Shape::Sphere(Sphere::new(1.0).unwrap()), &ok).is_none());
}
