//! The walls as the step drives and records them: the recorded wall contacts are the forces the
//! step applied (bit for bit), the strain-rate control keeps a true strain rate, the servo's
//! integral term removes the lateral-stress bias of a drained compression, the wall-contact
//! damping is its own setting, and the per-contact time-step check stops a run whose contact
//! stiffness outgrew the step.

mod common;

use common::SplitMix64 as Rng;
use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, StepError, Trip, WallControl, World, PAPER_DENSITY};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Quat, Vec3};

/// `m³` spheres with radii uniform in [0.8, 1] r0 on a jittered grid of pitch 2.2 r0.
fn packing(m: usize, r0: f64, seed: u64, params: Params) -> World {
    let mut rng = Rng::new(seed);
    let pitch = 2.2 * r0;
    let mut w = World::new(params, Vec3::ZERO, Vec3::splat(pitch * m as f64)).unwrap();
    for i in 0..m {
        for j in 0..m {
            for k in 0..m {
                let r = r0 * (0.8 + 0.2 * rng.next());
                let slack = 0.5 * pitch - r;
                let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * pitch + Vec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * (2.0 * slack * 0.99);
                w.add_particle(ParticleSpec::sphere(r, c, PAPER_DENSITY).unwrap()).unwrap();
            }
        }
    }
    w
}

fn ls1(servo: ServoParams) -> Params { Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), friction: 0.3, servo, ..Params::default() } }

/// Consolidates isotropically to `sigma` (servo on all walls) for `steps` steps.
fn consolidate(w: &mut World, sigma: f64, steps: u64) {
    w.set_dt_fraction(0.5).unwrap();
    w.set_isotropic_stress(sigma).unwrap();
    w.step(steps).unwrap();
}

/// Per wall, the recorded normal forces summed in record order must reproduce `Wall::force`
/// exactly: the records are what the step applied, not a recomputation. Caught: a record of the
/// elastic part only when damping acts (differs by the viscous force), a recomputed force with
/// another R* (differs at round-off or more), a missing record (the sum falls short).
fn assert_records_are_wall_forces(w: &World) {
    let mut sum = [0.0f64; 6];
    let mut count = [0u32; 6];
    for c in w.wall_contacts() {
        sum[c.wall as usize] += c.fn_;
        count[c.wall as usize] += 1;
        assert!(c.delta > 0.0 && c.kn_secant > 0.0, "{c:?}");
    }
    for k in 0..6 {
        assert_eq!(sum[k].to_bits(), w.walls()[k].force.to_bits(), "wall {k}: records {} vs step {}", sum[k], w.walls()[k].force);
        assert_eq!(count[k], w.walls()[k].contacts, "wall {k}");
    }
    assert!(count.iter().filter(|&&n| n > 0).count() >= 4, "walls in contact: {count:?}");
}

#[test]
fn wall_records_are_the_step_forces_linear_walls_with_damping() {
    let mut p = ls1(ServoParams::default());
    p.normal_damping = 0.2;
    let mut w = packing(5, 3e-4, 7, p);
    consolidate(&mut w, 1e5, 6000);
    assert_records_are_wall_forces(&w);
    // the viscous part is in the record: fn_ ≠ fn_elastic somewhere while the walls move
    assert!(w.wall_contacts().iter().any(|c| c.fn_ != c.fn_elastic));
}

#[test]
fn wall_records_are_the_step_forces_frictional_hm_walls_and_superellipsoids() {
    let quartz = ElasticMaterial::QUARTZ;
    let p = Params { model: ContactLaw::hertz_mindlin(quartz), friction: 0.3, wall: WallLaw::HertzMindlin { wall: quartz, friction: 0.3 }, ..Params::default() };
    let mut w = World::new(p, Vec3::ZERO, Vec3::splat(4.4e-3)).unwrap();
    let mut rng = Rng::new(3);
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * 1.1e-3;
                let q = Quat::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5).try_normalize().unwrap();
                let s = Superellipsoid::new(4.0e-4, 3.5e-4, 3.0e-4, 0.8, 0.8).unwrap();
                w.add_particle(ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()).unwrap();
            }
        }
    }
    consolidate(&mut w, 1e5, 4000);
    assert_records_are_wall_forces(&w);
    // friction acts at some wall contact
    assert!(w.wall_contacts().iter().any(|c| c.fs.norm() > 0.0 && c.ks > 0.0));
}

/// Both z walls at `StrainRate(ε̇)`: `ln(H0/H) = ε̇ t` with the first-order error of the
/// explicit update, `|ln(H0/H) − ε̇ t| ≤ (ε̇ Δt)² n` (each step multiplies H by `1 − ε̇ Δt`
/// where the exact factor is `exp(−ε̇ Δt)`). Caught: a wall speed of `ε̇ H` per wall (twice the
/// strain), a sign error (extension), `H` taken once at the start (engineering strain, off by
/// `(ε̇ t)²/2` = 2e-4 here).
#[test]
fn strain_rate_control_keeps_the_true_strain_rate() {
    let mut w = World::new(Params::default(), Vec3::ZERO, Vec3::splat(1e-2)).unwrap();
    w.set_dt(1e-4, true).unwrap();
    let rate = 0.2;
    w.set_wall_control(4, WallControl::StrainRate(rate)).unwrap();
    w.set_wall_control(5, WallControl::StrainRate(rate)).unwrap();
    let n = 10_000u64;
    w.step(n).unwrap();
    let (lo, hi) = w.box_extent();
    let ez = (1e-2 / (hi.z - lo.z)).ln();
    let exact = rate * w.time();
    let bound = (rate * w.dt()).powi(2) * n as f64;
    eprintln!("εz = {ez:.12}, ε̇ t = {exact:.12}, |Δ| = {:.3e}, bound {bound:.3e}", (ez - exact).abs());
    assert!((ez - exact).abs() <= bound, "{ez} vs {exact}");
    assert!((lo.z - (1e-2 - hi.z)).abs() < 1e-15, "symmetric: {lo:?} {hi:?}");
}

/// Drained axial compression of a consolidated packing: z walls at a true strain rate, the four
/// lateral walls servo-controlled to σ0. The proportional servo (γ = 0) must hold a stress
/// error to move a wall, so the lateral walls sit above σ0 while the specimen expands; the
/// integral term removes that bias. Returns the mean over the shear of the four lateral wall
/// stresses, relative to σ0, minus one.
fn lateral_bias(gamma: f64) -> f64 {
    let sigma0 = 1e5;
    let mut w = packing(6, 3e-4, 42, ls1(ServoParams { alpha: 0.5, max_velocity: 0.01, integral: gamma }));
    consolidate(&mut w, sigma0, 30_000);
    for k in 4..6 {
        w.set_wall_control(k, WallControl::StrainRate(RATE)).unwrap();
    }
    let mut sum = 0.0;
    let mut n = 0.0;
    for chunk in 0..100 {
        w.step(100).unwrap();
        if chunk >= 25 {
            sum += (0..4).map(|k| w.wall_stress(k)).sum::<f64>() / 4.0;
            n += 1.0;
        }
    }
    sum / n / sigma0 - 1.0
}

/// Axial strain rate of the drained compression, 1/s (the paper's 0.01/s): 1e4 steps of
/// Δt ≈ 5e-4 s make 5 % strain.
const RATE: f64 = 0.01;

/// Measured (216 spheres, LS1, α = 0.5, ε̇ = 0.01/s, mean over 1.25–5 % strain): the
/// proportional servo holds the lateral walls 2.2 % above σ0, the integral servo 0.066 %. Caught: γ ignored by the step
/// (both equal), an integral of the wrong sign (grows the bias), no anti-windup (diverges).
#[test]
fn integral_servo_removes_the_lateral_bias_of_a_drained_compression() {
    let p = lateral_bias(0.0);
    let i = lateral_bias(GAMMA);
    eprintln!("lateral bias: proportional {:.3} %, integral {:.3} %", 100.0 * p, 100.0 * i);
    assert!(p > PROPORTIONAL_BIAS_MIN, "proportional bias {p}");
    assert!(i.abs() < INTEGRAL_BIAS_MAX, "integral bias {i}");
}

/// The integral gain of the test (the laboratory's default, `lab::protocol::SERVO_INTEGRAL`).
const GAMMA: f64 = 0.002;
/// The proportional servo's bias in this test is at least this (measured 2.2 %).
const PROPORTIONAL_BIAS_MIN: f64 = 0.01;
/// The integral servo's bias in this test is at most this (measured 0.066 %).
const INTEGRAL_BIAS_MAX: f64 = 0.005;

/// `wall_normal_damping = Some(0)` leaves the wall contact elastic while particle pairs are
/// damped: a linear sphere–wall impact rebounds with e = 1 to the integrator's error; `None`
/// keeps the damping of particle pairs (e = exp(−πβ/√(1−β²)) = 0.37 at β = 0.3). Caught: the
/// setting ignored (e = 0.37 in both), or applied to the particle pairs too.
#[test]
fn wall_damping_is_its_own_setting() {
    let restitution = |wall_beta: Option<f64>| {
        let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), local_damping: 0.0, normal_damping: 0.3, wall_normal_damping: wall_beta, friction: 0.0, ..Params::default() };
        let mut w = World::new(p, Vec3::splat(-1e-2), Vec3::splat(1e-2)).unwrap();
        let r = 3e-4;
        let i = w.add_particle(ParticleSpec::sphere(r, Vec3::new(-1e-2 + r + 1e-6, 0.0, 0.0), 2650.0).unwrap()).unwrap();
        w.set_velocity(i, Vec3::new(-0.1, 0.0, 0.0), Vec3::ZERO).unwrap();
        w.set_dt_fraction(0.02).unwrap();
        for _ in 0..200_000 {
            w.step(1).unwrap();
            if w.positions()[i].x > -1e-2 + r + 2e-6 && w.velocities()[i].x > 0.0 && w.walls()[0].contacts == 0 {
                break;
            }
        }
        w.velocities()[i].x / 0.1
    };
    let elastic = restitution(Some(0.0));
    let damped = restitution(None);
    let beta: f64 = 0.3;
    let e_theory = (-core::f64::consts::PI * beta / (1.0 - beta * beta).sqrt()).exp();
    eprintln!("e (wall undamped) = {elastic:.6}, e (wall damped as pairs) = {damped:.6}, theory {e_theory:.6}");
    assert!((elastic - 1.0).abs() < 1e-4, "{elastic}"); // measured 1.4e-5 (dt = 0.02 dt_crit)
    assert!((damped / e_theory - 1.0).abs() < 0.02, "{damped} vs {e_theory}"); // measured 4.9e-3: the O(β ω Δt) lag of the leapfrog damping
}

/// Two HM spheres pressed deep together with a step chosen for a shallow contact: the contact's
/// stiffness `kn = 2 E* √(R* δ)` needs `Δt ≤ √(m'/k)`, and the step must stop with the
/// time-step trip naming both particles rather than integrate an unstable contact. Caught: no
/// per-contact check (the run goes on, or trips later on energy or overlap).
#[test]
fn a_contact_stiffer_than_the_step_allows_stops_the_run_naming_it() {
    let p = Params { max_overlap_fraction: 1.0, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-1e-2), Vec3::splat(1e-2)).unwrap();
    let r = 3e-4;
    w.add_particle(ParticleSpec::sphere(r, Vec3::new(-0.7 * r, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
    w.add_particle(ParticleSpec::sphere(r, Vec3::new(0.7 * r, 0.0, 0.0), PAPER_DENSITY).unwrap()).unwrap();
    // the estimate assumes δ = 1 % of the size; here δ = 60 %: √(60) ≈ 7.7× stiffer
    let crit = w.critical_timestep();
    w.set_dt(0.5 * crit, false).unwrap();
    match w.step(1) {
        Err(StepError::Watchdog { trip: Trip::TimeStep { stiffness, critical }, particle: 0, other: Some(curvdem_kernels::dem::Other::Particle { j: 1, .. }), .. }) => {
            eprintln!("tripped: k = {stiffness:.4e} N/m, critical {critical:.4e} s, dt {:.4e} s", w.dt());
            assert!(critical < w.dt());
        }
        other => panic!("expected a time-step trip, got {other:?}"),
    }
    // the same pair with a step inside its bound runs
    w.set_dt(0.05 * crit, false).unwrap();
    w.step(1).unwrap();
}

/// The six-wall isotropic servo with viscously damped particle pairs (β = 0.5): returns the
/// mean and the spread (max − min) of the mean wall stress over the last third of the hold,
/// relative to σ0.
fn isotropic_hold(wall_beta: Option<f64>) -> (f64, f64) {
    let sigma0 = 1e5;
    let mut p = ls1(ServoParams::default());
    p.normal_damping = 0.5;
    p.wall_normal_damping = wall_beta;
    let mut w = packing(6, 3e-4, 42, p);
    w.set_dt_fraction(0.5).unwrap();
    w.set_isotropic_stress(sigma0).unwrap();
    let mut s = Vec::new();
    for _ in 0..900 {
        w.step(40).unwrap();
        s.push((0..6).map(|k| w.wall_stress(k)).sum::<f64>() / 6.0 / sigma0);
    }
    let tail = &s[600..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let spread = tail.iter().cloned().fold(f64::MIN, f64::max) - tail.iter().cloned().fold(f64::MAX, f64::min);
    (mean, spread)
}

/// With the particle pairs' viscous damping also on the wall contacts, the wall force the servo
/// reads includes `c_n v` of every wall contact; the walls' own motion then feeds back through
/// it (scaled masses make `c_n` large). Undamped wall contacts (the paper's walls) settle.
/// Measured (216 spheres, LS1, α = 0.5, last 12 000 of 36 000 steps): undamped walls mean
/// 0.9999 σ0, spread 0.0010 σ0; walls damped as the pairs: mean 9.46 σ0, spread 25.9 σ0 (the
/// servo does not hold). Caught: `wall_normal_damping` ignored (both cases fail to hold).
#[test]
fn isotropic_servo_with_damped_particles_settles_with_undamped_walls() {
    let (m0, s0) = isotropic_hold(Some(0.0));
    let (m1, s1) = isotropic_hold(None);
    eprintln!("walls undamped: mean {m0:.4}, spread {s0:.4}; walls damped as pairs (β = 0.5): mean {m1:.4}, spread {s1:.4}");
    assert!((m0 - 1.0).abs() < 1e-3 && s0 < 0.01, "undamped walls: mean {m0}, spread {s0}");
    // the failure mode this setting exists for: with damped wall contacts the servo does not hold
    assert!((m1 - 1.0).abs() > 0.4 || s1 > 0.4, "damped walls held: mean {m1}, spread {s1}");
}
