//! Watchdog, time-step guard, determinism and the neighbour list against brute force.

mod common;
use common::SplitMix64;

use curvdem_kernels::dem::{Other, ParticleSpec, Params, StepError, Trip, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::law::TangentialHistory;
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::{Error, Vec3};
use proptest::prelude::*;

const R: f64 = 3e-4;

fn two(v: f64, params: Params) -> World {
    let mut w = World::new(params, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let mut a = ParticleSpec::sphere(R, Vec3::new(-1.01 * R, 0.0, 0.0), PAPER_DENSITY).unwrap();
    a.velocity = Vec3::new(v, 0.0, 0.0);
    let b = ParticleSpec::sphere(R, Vec3::new(1.01 * R, 0.0, 0.0), PAPER_DENSITY).unwrap();
    w.add_particle(a).unwrap();
    w.add_particle(b).unwrap();
    w
}

#[test]
fn overlap_trip_names_both_particles_and_keeps_the_last_good_state() {
    let mut w = two(1.0, Params { model: ContactLaw::LinearSpring(LinearSpring::LS2), ..Params::default() });
    w.set_dt_fraction(0.1).unwrap();
    let mut last = w.clone();
    let err = loop {
        match w.step(1) {
            Ok(_) => last = w.clone(),
            Err(e) => break e,
        }
    };
    match err {
        StepError::Watchdog { trip: Trip::Overlap { fraction, .. }, particle: 0, other: Some(Other::Particle { j: 1, pair: 0 }), step } => {
            assert!(fraction > w.params().max_overlap_fraction);
            assert_eq!(step, last.steps());
        }
        e => panic!("unexpected {e:?}"),
    }
    // the physical state is that of the last good step (a neighbour-list rebuild from those
    // positions may have happened, which changes no physics)
    assert_eq!(w.steps(), last.steps());
    assert_eq!(w.positions(), last.positions());
    assert_eq!(w.velocities(), last.velocities());
    assert_eq!(w.angular_velocities(), last.angular_velocities());
    assert_eq!(w.walls(), last.walls());
    assert_eq!(w.contacts(), last.contacts());
    let msg = err.to_string();
    assert!(msg.contains("particle 0") && msg.contains("particle 1") && msg.contains("overlap"), "{msg}");
    // in one call of many steps the same trip keeps the same state; the records, written on a
    // call's last step only, are empty (the last good step was not the call's last)
    let mut one_call = two(1.0, Params { model: ContactLaw::LinearSpring(LinearSpring::LS2), ..Params::default() });
    one_call.set_dt_fraction(0.1).unwrap();
    assert!(matches!(one_call.step(u64::MAX), Err(StepError::Watchdog { trip: Trip::Overlap { .. }, .. })));
    assert_eq!((one_call.steps(), one_call.positions(), one_call.velocities()), (last.steps(), last.positions(), last.velocities()));
    assert!(one_call.contacts().is_empty() && !last.contacts().is_empty(), "{} records", one_call.contacts().len());
}

/// `set_max_overlap_fraction` changes the check alone: a pair pressed together, its limit
/// raised in the middle of the run, steps bit for bit as a world that had the higher limit from
/// the start, and the lower limit trips where that run passes. Caught: a setter through
/// `set_params` (its neighbour-list rebuild and cleared certificates), one that ignores the
/// value. Out of range: an error naming the field.
#[test]
fn the_overlap_limit_alone_may_change_between_steps() {
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS2), ..Params::default() };
    // 0.05 m/s: the springs stop the pair at ≈ 0.37 of its radius
    let mut raised = two(0.05, p);
    raised.set_dt_fraction(0.1).unwrap();
    let mut high = raised.clone();
    high.set_max_overlap_fraction(0.9).unwrap();
    // the first steps below both limits, then the limit raised in one of them
    raised.step(5).unwrap();
    high.step(5).unwrap();
    raised.set_max_overlap_fraction(0.9).unwrap();
    let mut low = raised.clone();
    low.set_max_overlap_fraction(0.1).unwrap();
    let (a, b) = (raised.step(3000), high.step(3000));
    assert!(a.is_ok() && b.is_ok(), "{a:?} {b:?}");
    assert_eq!(format!("{:?}", raised), format!("{:?}", high), "the raised world differs from the one that had the limit throughout");
    assert!(matches!(low.step(3000), Err(StepError::Watchdog { trip: Trip::Overlap { .. }, .. })), "the 0.1 limit trips where 0.9 passes");
    for bad in [0.0, -1.0, 1.5, f64::NAN] {
        let e = raised.set_max_overlap_fraction(bad).unwrap_err().to_string();
        assert!(e.contains("max_overlap_fraction"), "{e}");
    }
}

#[test]
fn a_forced_unstable_step_is_stopped_as_an_energy_blow_up() {
    // A sphere squeezed off-centre between two walls, dt 3x the critical step: the oscillation
    // grows geometrically.
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS2), local_damping: 0.0, max_overlap_fraction: 1.0, ..Params::default() };
    let mut w = World::new(p, Vec3::new(-0.999 * R, -1.0, -1.0), Vec3::new(0.999 * R, 1.0, 1.0)).unwrap();
    w.add_particle(ParticleSpec::sphere(R, Vec3::new(1e-4 * R, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
    let crit = w.critical_timestep();
    assert!(matches!(w.set_dt(3.0 * crit, false), Err(Error::InvalidParameter { name: "dt", .. })));
    let frac = w.set_dt(3.0 * crit, true).unwrap();
    assert!((frac - 3.0).abs() < 1e-12);
    let e = w.step(10_000).unwrap_err();
    assert!(matches!(e, StepError::Watchdog { trip: Trip::EnergyBlowUp { .. }, .. }), "{e:?}");
}

#[test]
fn non_finite_input_is_refused_with_the_field_named() {
    let mut w = World::new(Params::default(), Vec3::ZERO, Vec3::splat(1.0)).unwrap();
    let mut s = ParticleSpec::sphere(R, Vec3::splat(0.5), PAPER_DENSITY).unwrap();
    s.velocity.x = f64::NAN;
    assert!(matches!(w.add_particle(s), Err(Error::InvalidParameter { name: "velocity", .. })));
    assert!(matches!(ParticleSpec::sphere(-1.0, Vec3::ZERO, 1.0), Err(Error::InvalidParameter { name: "radius", .. })));
    assert!(matches!(World::new(Params { friction: f64::NAN, ..Params::default() }, Vec3::ZERO, Vec3::splat(1.0)), Err(Error::InvalidParameter { name: "friction", .. })));
    assert!(matches!(World::new(Params::default(), Vec3::ZERO, Vec3::new(1.0, -1.0, 1.0)), Err(Error::InvalidParameter { name: "box", .. })));
    assert!(matches!(w.set_wall_control(6, curvdem_kernels::dem::WallControl::Fixed), Err(Error::InvalidParameter { name: "wall", .. })));
}

fn random_gas(n: usize, seed: u64, history: TangentialHistory) -> World {
    let mut s = SplitMix64::new(seed);
    let l = 12.0 * R;
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS2), history, ..Params::default() };
    let mut w = World::new(p, Vec3::ZERO, Vec3::splat(l)).unwrap();
    let mut placed: Vec<(Vec3, f64)> = Vec::new();
    while placed.len() < n {
        let r = R * (0.5 + 0.5 * s.next());
        let c = Vec3::new(s.next(), s.next(), s.next()) * (l - 2.0 * R) + Vec3::splat(R);
        if placed.iter().any(|&(p, rp)| (p - c).norm() < 1.01 * (r + rp)) {
            continue;
        }
        placed.push((c, r));
        let mut sp = ParticleSpec::sphere(r, c, PAPER_DENSITY).unwrap();
        sp.velocity = Vec3::new(s.next() - 0.5, s.next() - 0.5, s.next() - 0.5) * 0.002;
        w.add_particle(sp).unwrap();
    }
    w.set_dt_fraction(0.3).unwrap();
    w
}

#[test]
fn identical_input_gives_bit_identical_output() {
    for h in [TangentialHistory::Force, TangentialHistory::Displacement] {
        let mut a = random_gas(150, 3, h);
        let mut b = random_gas(150, 3, h);
        // the comparison must cover the contact path: some chunk ends with contacts
        let mut touched = false;
        for _ in 0..8 {
            a.step(100).unwrap();
            b.step(100).unwrap();
            touched |= !a.contacts().is_empty();
        }
        assert_eq!(a, b);
        assert!(touched, "no contact at the end of any 100-step chunk");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, rng_seed: proptest::test_runner::RngSeed::Fixed(11), ..ProptestConfig::default() })]
    /// Every overlapping pair found by brute force is an active contact of the loop, after
    /// the particles have moved through several neighbour-list rebuilds.
    #[test]
    fn neighbour_list_misses_no_contact(seed in 0u64..1_000_000, n in 20usize..120) {
        let mut w = random_gas(n, seed, TangentialHistory::Force);
        w.step(300).unwrap();
        // a step records the contacts at the positions it starts from
        let pos = w.positions().to_vec();
        let rad = w.bounding_radii().to_vec();
        w.step(1).unwrap();
        let mut brute = Vec::new();
        for i in 0..pos.len() {
            for j in i + 1..pos.len() {
                if (pos[j] - pos[i]).norm() < rad[i] + rad[j] {
                    brute.push((i as u32, j as u32));
                }
            }
        }
        let found: Vec<(u32, u32)> = w.contacts().iter().map(|c| (c.i, c.j)).collect();
        prop_assert_eq!(found, brute);
    }
}

/// A failed contact solve must be reproducible outside the run: the error carries both shapes,
/// poses and the warm start, and prints them at round-trip precision.
#[test]
fn failed_contact_error_carries_the_pair_at_full_precision() {
    use curvdem_kernels::dem::{FailedPair, StepError};
    use curvdem_kernels::geom::{Pose, WarmStart};
    use curvdem_kernels::shape::{Shape, Superellipsoid};
    use curvdem_kernels::{Error, Quat, Vec3};
    let s = Shape::Superellipsoid(Superellipsoid::new(3.1e-4, 3.1e-4, 4.3e-4, 0.64, 0.64).unwrap());
    let x = 1.234_567_890_123_456_7e-3;
    let pair = FailedPair {
        shape_i: s,
        pose_i: Pose { position: Vec3::new(x, 0.0, 0.0), orientation: Quat::IDENTITY },
        shape_j: s,
        pose_j: Pose { position: Vec3::new(0.0, 5e-4, 0.0), orientation: Quat::IDENTITY },
        warm: WarmStart::default(),
    };
    let e = StepError::Kernel {
        step: 7,
        particle: 1,
        other: None,
        error: Error::NotConverged { what: "contact common normal", iterations: 496, residual: 5e-4 },
        pair: Some(Box::new(pair)),
    };
    let text = e.to_string();
    assert!(text.contains(&format!("{x:?}")), "{text}");
    assert!(text.contains("eps1: 0.64") && text.contains("did not converge"), "{text}");
}

