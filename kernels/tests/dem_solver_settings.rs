//! The contact solver's settings are a loop choice (`Params::solver`, [`SolverSettings`]): each
//! one reaches the common-normal solves of the step, with the effect it should have, the
//! default is the loop as before bit for bit, and an out-of-range value is refused naming the
//! field and its range.
//!
//! The scene: 64 superellipsoids (ε from 0.6 to 1.4, aspect ratios to 1.08, turned) on a
//! jittered grid, pressed into contact, HM, stepped on from one common state.

use curvdem_kernels::dem::{ParticleSpec, Params, StepStats, World, PAPER_DENSITY};
use curvdem_kernels::geom::{self, ContactStatus, Pose, SolverSettings, WarmStart};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::tol::{SOLVER_COLD_DELTA_REL, SOLVER_LOOSE_DELTA_REL_MIN};
use curvdem_kernels::{Error, Quat, Vec3};

/// A deterministic low-discrepancy number in [0, 1).
fn weyl(k: usize, a: f64) -> f64 { (k as f64 * a).fract() }

const R0: f64 = 1e-3;

/// 4³ superellipsoids on a grid whose pitch (1.97, 1.90, 1.84 r0 along x, y, z, against
/// semi-axes of 1, 0.96, 0.93 r0) presses neighbours into each other by about 0.02 r0, in a
/// box whose walls are 2 r0 away; five steps give the warm starts a history.
fn packed(solver: SolverSettings) -> World {
    let m = 4;
    let pitch = Vec3::new(1.97, 1.90, 1.84) * R0;
    let params = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), solver, ..Params::default() };
    let hi = Vec3::new(pitch.x, pitch.y, pitch.z) * m as f64 + Vec3::splat(4.0 * R0);
    let mut w = World::new(params, Vec3::ZERO, hi).unwrap();
    let mut k = 0;
    for i in 0..m {
        for j in 0..m {
            for l in 0..m {
                let c = Vec3::new((i as f64 + 0.5) * pitch.x, (j as f64 + 0.5) * pitch.y, (l as f64 + 0.5) * pitch.z) + Vec3::splat(2.0 * R0)
                    + Vec3::new(weyl(k, 0.618_033_988_7) - 0.5, weyl(k, 0.414_213_562_3) - 0.5, weyl(k, 0.732_050_807_5) - 0.5) * (0.01 * R0);
                let eps = 0.6 + 0.8 * weyl(k, 0.302_775_637_7);
                let s = Superellipsoid::new(R0, 0.96 * R0, 0.93 * R0, eps, 1.0 + 0.3 * (eps - 1.0)).unwrap();
                let q = Quat { w: 1.0, x: 0.05 * (weyl(k, 0.162_277_660_2) - 0.5), y: 0.05 * (weyl(k, 0.605_551_275_5) - 0.5), z: 0.05 * (weyl(k, 0.872_983_346_2) - 0.5) }.try_normalize().unwrap();
                w.add_particle(ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()).unwrap();
                k += 1;
            }
        }
    }
    w.set_dt_fraction(0.4).unwrap();
    w.step(5).unwrap();
    assert!(w.contacts().len() >= 100, "{} contacts", w.contacts().len());
    w
}

/// The same packed state stepped `n` more times with `solver`: the world and the counts.
fn continue_with(base: &World, solver: SolverSettings, n: u64) -> (World, StepStats) {
    let mut w = base.clone();
    w.set_params(Params { solver, ..*w.params() }).unwrap();
    let st = w.step(n).unwrap();
    (w, st)
}

fn bits(w: &World) -> Vec<u64> {
    let mut v: Vec<u64> = w.positions().iter().flat_map(|x| [x.x.to_bits(), x.y.to_bits(), x.z.to_bits()]).collect();
    v.extend(w.contacts().iter().flat_map(|c| [c.delta.to_bits(), c.fn_.to_bits()]));
    v
}

/// Largest relative difference of the overlaps of two worlds' contact lists (the same pairs).
fn delta_difference(a: &World, b: &World) -> f64 {
    assert_eq!(a.contacts().len(), b.contacts().len());
    a.contacts().iter().zip(b.contacts()).map(|(x, y)| {
        assert_eq!((x.i, x.j), (y.i, y.j));
        (x.delta - y.delta).abs() / y.delta
    }).fold(0.0, f64::max)
}

/// `SolverSettings::DEFAULT` set explicitly is the loop of `Params::default()` bit for bit, and
/// its numbers are the solver's constants. Fails if the default is changed, or if the loop reads
/// other settings than the params' (the same packed state continued with the default settings
/// set through `set_params` must equal the untouched run).
#[test]
fn default_settings_are_the_loop_as_before() {
    assert_eq!(SolverSettings::default(), SolverSettings { tolerance: curvdem_kernels::tol::CONTACT_NORMAL_ANGLE, max_iterations: geom::common_normal::MAX_ITERATIONS, warm_start: true, reuse_angle: 0.0 });
    assert_eq!(Params::default().solver, SolverSettings::DEFAULT);
    let base = packed(SolverSettings::DEFAULT);
    let mut plain = base.clone();
    plain.step(20).unwrap();
    let (set, _) = continue_with(&base, SolverSettings::DEFAULT, 20);
    assert_eq!(bits(&plain), bits(&set));
}

/// `max_iterations = 1` leaves contacts to the fallback that the default budget solves in the
/// primary run. Catches the budget being parsed but not passed to the solve (no fallbacks),
/// or applied to the fallback's run too (solves would fail and the step would stop).
#[test]
fn iteration_cap_sends_solves_to_the_fallback() {
    let base = packed(SolverSettings::DEFAULT);
    let (_, d) = continue_with(&base, SolverSettings::DEFAULT, 20);
    let (_, one) = continue_with(&base, SolverSettings { max_iterations: 1, ..SolverSettings::DEFAULT }, 20);
    eprintln!("default: {d:?}\nmax_iterations 1: {one:?}");
    assert!(d.solves > 0);
    assert_eq!(d.solver_fallbacks, 0, "the default budget needed the fallback");
    assert!(one.solver_fallbacks > 0, "max_iterations = 1 sent no solve to the fallback");
    assert!(one.solver_iterations > d.solver_iterations);
}

/// Without warm starts every solve starts cold: more iterations (measured 532 against 324 on
/// 143 contacts; at least 1.3× asserted), the same contacts to within the stopping angle's
/// effect on δ. Catches `warm_start` being ignored (the iterations equal
/// the default's) and a cold start that finds other contacts (δ beyond the bound).
#[test]
fn cold_starts_cost_iterations_not_accuracy() {
    let base = packed(SolverSettings::DEFAULT);
    let (w, d) = continue_with(&base, SolverSettings::DEFAULT, 1);
    let (c, cold) = continue_with(&base, SolverSettings { warm_start: false, ..SolverSettings::DEFAULT }, 1);
    let diff = delta_difference(&c, &w);
    eprintln!("warm {d:?}\ncold {cold:?}\nlargest relative δ difference {diff:e}");
    assert_eq!(cold.solves, d.solves);
    assert!(cold.solver_iterations as f64 >= 1.3 * d.solver_iterations as f64, "cold {} against warm {} iterations", cold.solver_iterations, d.solver_iterations);
    assert!(diff <= SOLVER_COLD_DELTA_REL, "{diff:e}");
}

/// A loose stopping angle (1e-4 rad) changes the overlaps by at least the measured amount and
/// takes fewer iterations. Catches the tolerance not reaching the solve (bit-identical δ).
#[test]
fn loose_tolerance_changes_the_overlaps() {
    let base = packed(SolverSettings::DEFAULT);
    let (w, d) = continue_with(&base, SolverSettings { warm_start: false, ..SolverSettings::DEFAULT }, 1);
    let (l, loose) = continue_with(&base, SolverSettings { tolerance: 1e-4, warm_start: false, ..SolverSettings::DEFAULT }, 1);
    let diff = delta_difference(&l, &w);
    eprintln!("tight {d:?}\nloose {loose:?}\nlargest relative δ difference {diff:e}");
    assert!(loose.solver_iterations < d.solver_iterations);
    assert!(diff >= SOLVER_LOOSE_DELTA_REL_MIN, "{diff:e}");
}

/// The pair routine itself: a cold solve with a budget of one iteration ends in the fallback,
/// with the default budget it does not, and both find the same overlap.
#[test]
fn contact_with_reads_the_budget() {
    let a = Shape::Superellipsoid(Superellipsoid::new(1.0, 0.8, 0.6, 0.7, 1.2).unwrap());
    let b = Shape::Superellipsoid(Superellipsoid::new(0.9, 0.9, 0.5, 1.1, 0.8).unwrap());
    let pa = Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY };
    let q = Quat { w: 0.9, x: 0.3, y: -0.2, z: 0.1 }.try_normalize().unwrap();
    let pb = Pose { position: Vec3::new(1.3, 0.4, 0.2), orientation: q };
    let d = geom::contact(&a, &pa, &b, &pb, &mut WarmStart::default()).unwrap().unwrap();
    let one = geom::contact_with(&a, &pa, &b, &pb, &mut WarmStart::default(), &SolverSettings { max_iterations: 1, ..SolverSettings::DEFAULT }).unwrap().unwrap();
    eprintln!("fallback against default: relative δ difference {:e}", (one.delta - d.delta).abs() / d.delta);
    assert_eq!(d.status, ContactStatus::Converged);
    assert_eq!(one.status, ContactStatus::Fallback);
    assert!((one.delta - d.delta).abs() <= SOLVER_COLD_DELTA_REL * d.delta, "{} against {}", one.delta, d.delta);
}

/// Out-of-range settings are refused by `Params::validate` (and so by `World::new` and
/// `set_params`), naming the field and its range. Catches a missing check (a NaN tolerance
/// would make every solve run to its budget; zero iterations would send every solve to the
/// fallback).
#[test]
fn bad_settings_are_refused_naming_the_field() {
    let cases: [(SolverSettings, &str, &str); 9] = [
        (SolverSettings { tolerance: 0.0, ..SolverSettings::DEFAULT }, "solver.tolerance", "1e-14 <= solver.tolerance <= 1e-2"),
        (SolverSettings { tolerance: f64::NAN, ..SolverSettings::DEFAULT }, "solver.tolerance", "1e-14 <= solver.tolerance <= 1e-2"),
        (SolverSettings { tolerance: 1e-15, ..SolverSettings::DEFAULT }, "solver.tolerance", "1e-14 <= solver.tolerance <= 1e-2"),
        (SolverSettings { tolerance: 0.1, ..SolverSettings::DEFAULT }, "solver.tolerance", "1e-14 <= solver.tolerance <= 1e-2"),
        (SolverSettings { max_iterations: 0, ..SolverSettings::DEFAULT }, "solver.max_iterations", "1 <= solver.max_iterations <= 10000"),
        (SolverSettings { max_iterations: 10_001, ..SolverSettings::DEFAULT }, "solver.max_iterations", "1 <= solver.max_iterations <= 10000"),
        (SolverSettings { reuse_angle: -1e-6, ..SolverSettings::DEFAULT }, "solver.reuse_angle", "0 <= solver.reuse_angle <= 1e-4"),
        (SolverSettings { reuse_angle: 2e-4, ..SolverSettings::DEFAULT }, "solver.reuse_angle", "0 <= solver.reuse_angle <= 1e-4"),
        (SolverSettings { reuse_angle: f64::NAN, ..SolverSettings::DEFAULT }, "solver.reuse_angle", "0 <= solver.reuse_angle <= 1e-4"),
    ];
    for (s, field, range) in cases {
        let p = Params { solver: s, ..Params::default() };
        match p.validate() {
            Err(Error::InvalidParameter { name, range: r, .. }) => {
                assert_eq!(name, field);
                assert!(r.starts_with(range), "{r}");
            }
            other => panic!("{s:?}: {other:?}"),
        }
        assert!(World::new(p, Vec3::ZERO, Vec3::splat(1.0)).is_err());
    }
    let ok = SolverSettings { tolerance: 1e-14, max_iterations: 10_000, warm_start: false, reuse_angle: 1e-4 };
    assert!(Params { solver: ok, ..Params::default() }.validate().is_ok());
}
