//! The DEM loop's curvatures from the contact solver (`geom::contact_and_curvatures`) against
//! the separate evaluation at the contact points (`geom::contact` then
//! `geom::contact_curvatures`), on warm-started sequences of superellipsoid pairs over the
//! paper's shape range (η ∈ [1, 1.5], ε ∈ [0.5, 1.4]) moving as in a DEM run (each step turns
//! both bodies by 1e-4–1e-3 rad and moves one by 1e-5 of the initial overlap).
//!
//! Checks: the contact and the warm start are bit-identical; each principal curvature (after
//! the shapes' bounds, `regularised`, relative to the body's ρI) within
//! `tol::SOLVER_CURVATURE_REL`, the elliptical Hertz–Mindlin normal stiffness within
//! `tol::SOLVER_CURVATURE_KN_REL`, and ω within `tol::SOLVER_CURVATURE_OMEGA` where the
//! curvatures are not nearly umbilic. The check
//! can fail: taking the solver's radius tensor as if it were the curvature tensor, swapping the
//! two bodies' tensors, or the tensor of the first Newton evaluation instead of the last (a
//! cold start's first evaluation is off by up to the whole step) each give relative
//! differences of order 1 and fail the assertion (`wrong_variant_fails` runs the swap).

mod common;

use common::SplitMix64;
use curvdem_kernels::geom::{contact, contact_and_curvatures, contact_curvatures, Pose, WarmStart};
use curvdem_kernels::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{ContactCurvatures, Shape, Superellipsoid};
use curvdem_kernels::tol::{CONTACT_UMBILIC_REL, SOLVER_CURVATURE_KN_REL, SOLVER_CURVATURE_OMEGA, SOLVER_CURVATURE_REL};
use curvdem_kernels::{Method, Quat, Vec3};

fn unit(rng: &mut SplitMix64) -> Vec3 {
    loop {
        let v = Vec3::new(2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0, 2.0 * rng.next() - 1.0);
        if v.norm2() > 1e-3 && v.norm2() <= 1.0 {
            return v.try_normalize().unwrap();
        }
    }
}

fn rel(x: f64, r: f64) -> f64 { (x - r).abs() / x.abs().max(r.abs()) }

/// Largest relative differences over the run: (ρ, kn, ω in rad where not umbilic), the
/// number of contacts compared, and of those that ended on an evaluated step.
struct Worst {
    rho: f64,
    kn: f64,
    omega: f64,
    contacts: usize,
    /// Each ρ against itself (large where ρII ≪ ρI).
    rho_rel: f64,
    /// Curvatures off by more than 1e-6 ρI.
    over: usize,
}

fn stiffness(c: &ContactCurvatures, delta: f64) -> f64 {
    hertz_mindlin_elliptic_unchecked(c, delta, &ElasticMaterial::QUARTZ, &ElasticMaterial::QUARTZ, Method::Accurate).kn
}

fn run(seed: u64, swap: bool, general: bool) -> Worst {
    let mut rng = SplitMix64::new(seed);
    let mut w = Worst { rho: 0.0, kn: 0.0, omega: 0.0, contacts: 0, rho_rel: 0.0, over: 0 };
    for _ in 0..300 {
        let eta = 1.0 + 0.5 * rng.next();
        let (ea, eb) = (0.5 + 0.9 * rng.next(), 0.5 + 0.9 * rng.next());
        let sa = Shape::Superellipsoid(Superellipsoid::paper_family(1.0, eta, ea).unwrap());
        let sb = if general { let r = 0.8 + 0.4 * rng.next(); Shape::Superellipsoid(Superellipsoid::new(r, 0.96 * r, 0.93 * r * (1.0 + 0.5 * rng.next()), eb, 1.0 + 0.3 * (eb - 1.0)).unwrap()) } else { Shape::Superellipsoid(Superellipsoid::paper_family(0.8 + 0.4 * rng.next(), 1.0 + 0.5 * rng.next(), eb).unwrap()) };
        let mut qa = Quat::from_axis_angle(unit(&mut rng), 3.0 * rng.next());
        let mut qb = Quat::from_axis_angle(unit(&mut rng), 3.0 * rng.next());
        let d = unit(&mut rng);
        // place j along d so that the support gap along d is an overlap of 1e-4 … 1e-2
        let pa = Pose { position: Vec3::ZERO, orientation: qa };
        let ha = |s: &Shape, q: Quat, n: Vec3| match s {
            Shape::Superellipsoid(e) => n.dot(q.rotate(e.support_point(q.inverse_rotate(n)))),
            _ => unreachable!(),
        };
        // deepen along d until the pair overlaps by at least the drawn δ0 ∈ [1e-4, 1e-2]
        let delta0 = 10f64.powf(-4.0 + 2.0 * rng.next());
        let reach = ha(&sa, qa, d) + ha(&sb, qb, -d);
        let mut t = delta0;
        let mut xb = d * (reach - t);
        for _ in 0..60 {
            let pj = Pose { position: xb, orientation: qb };
            match contact(&sa, &pa, &sb, &pj, &mut WarmStart::default()).unwrap() {
                Some(c) if c.delta >= delta0 => break,
                _ => {
                    t *= 1.2;
                    xb = d * (reach - t);
                }
            }
        }
        let (spin_a, spin_b) = (unit(&mut rng) * (1e-4 + 9e-4 * rng.next()), unit(&mut rng) * (1e-4 + 9e-4 * rng.next()));
        let drift = unit(&mut rng) * (1e-5 * delta0);
        let (mut warm_a, mut warm_b) = (WarmStart::default(), WarmStart::default());
        for _ in 0..12 {
            let (pi, pj) = (Pose { position: Vec3::ZERO, orientation: qa }, Pose { position: xb, orientation: qb });
            let got = contact_and_curvatures(&sa, &pi, &sb, &pj, &mut warm_a).unwrap();
            let want = contact(&sa, &pi, &sb, &pj, &mut warm_b).unwrap();
            assert_eq!(warm_a, warm_b, "warm starts differ");
            match (got, want) {
                (None, None) => {}
                (Some((c, cs)), Some(cw)) => {
                    assert_eq!(c, cw, "contact differs");
                    let cw = contact_curvatures(&sa, &pi, &sb, &pj, &cw).unwrap().regularised(&sa, &sb);
                    let mut cs = cs.regularised(&sa, &sb);
                    if swap {
                        cs = ContactCurvatures { rho1_i: cs.rho1_j, rho2_i: cs.rho2_j, rho1_j: cs.rho1_i, rho2_j: cs.rho2_i, omega: cs.omega };
                    }
                    // each body's ρ against its ρI (the scale the stiffness sees)
                    for (x, r, top) in [(cs.rho1_i, cw.rho1_i, cw.rho1_i), (cs.rho2_i, cw.rho2_i, cw.rho1_i), (cs.rho1_j, cw.rho1_j, cw.rho1_j), (cs.rho2_j, cw.rho2_j, cw.rho1_j)] {
                        let e = (x - r).abs() / top;
                        w.rho = w.rho.max(e);
                        w.rho_rel = w.rho_rel.max(rel(x, r));
                        if e > 1e-6 { w.over += 1; }
                    }
                    w.kn = w.kn.max(rel(stiffness(&cs, c.delta), stiffness(&cw, c.delta)));
                    let umb = |a: f64, b: f64| a - b <= 1e3 * CONTACT_UMBILIC_REL * a;
                    if !(umb(cw.rho1_i, cw.rho2_i) || umb(cw.rho1_j, cw.rho2_j)) {
                        w.omega = w.omega.max((cs.omega - cw.omega).abs());
                    }
                    w.contacts += 1;
                }
                (a, b) => panic!("routes disagree on contact: {a:?} / {b:?}"),
            }
            qa = Quat::from_rotation_vector(spin_a).mul(qa).try_normalize().unwrap();
            qb = Quat::from_rotation_vector(spin_b).mul(qb).try_normalize().unwrap();
            xb += drift;
        }
    }
    w
}

/// The two routes over 300 pairs × 12 warm steps.
#[test]
fn solver_curvatures_match_the_separate_evaluation() {
    let w = run(14, false, false);
    println!("contacts {}, worst rho/rhoI {:.2e} (rho/rho {:.2e}, {} of {} curvatures above 1e-6 rhoI), kn {:.2e}, omega {:.2e} rad", w.contacts, w.rho, w.rho_rel, w.over, 4 * w.contacts, w.kn, w.omega);
    assert!(w.contacts > 2000, "too few contacts compared: {}", w.contacts);
    assert!(w.rho <= SOLVER_CURVATURE_REL, "rho: {:.3e}", w.rho);
    assert!(w.kn <= SOLVER_CURVATURE_KN_REL, "kn: {:.3e}", w.kn);
    assert!(w.omega <= SOLVER_CURVATURE_OMEGA, "omega: {:.3e}", w.omega);
}


/// The swapped-body variant is caught.
#[test]
fn wrong_variant_fails() {
    let w = run(14, true, false);
    assert!(w.rho > SOLVER_CURVATURE_REL, "swapped tensors not caught: {:.3e}", w.rho);
}

/// Bodies `j` with ε1 ≠ ε2 (ε2 = 1 + 0.3 (ε1 − 1), three different semi-axes: the general
/// support route with the full implicit Hessian), as in the step's golden scenes.
#[test]
fn solver_curvatures_match_for_unequal_exponents() {
    let w = run(15, false, true);
    println!("contacts {}, worst rho/rhoI {:.2e} (rho/rho {:.2e}, {} of {} curvatures above 1e-6 rhoI), kn {:.2e}, omega {:.2e} rad", w.contacts, w.rho, w.rho_rel, w.over, 4 * w.contacts, w.kn, w.omega);
    assert!(w.contacts > 2000, "too few contacts compared: {}", w.contacts);
    assert!(w.rho <= SOLVER_CURVATURE_REL, "rho: {:.3e}", w.rho);
    assert!(w.kn <= SOLVER_CURVATURE_KN_REL, "kn: {:.3e}", w.kn);
    assert!(w.omega <= SOLVER_CURVATURE_OMEGA, "omega: {:.3e}", w.omega);
}
