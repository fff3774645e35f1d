//! Rolling resistance (EPSD2, `law::rolling`) in the DEM loop against closed forms: a sphere
//! rolling on a frictional Hertz–Mindlin floor decelerates under the plastic torque
//! `μr R Fn`; on a frictionless floor the elastic rolling spring oscillates with the period
//! `2π √(I/kr)`, `kr = ks R²`, conserving energy; a sphere on an incline holds below
//! `tan θ = μr` and rolls above it; between two spheres the same law acts on the relative
//! rotation with `R* = R/2`. Each check names a wrong variant of the law it catches.

use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, RollingResistance, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::tol;
use curvdem_kernels::{Error, Vec3};

use std::f64::consts::PI;

/// Soft glass-like beads (G = 1 GPa, ν = 0.25, ρ = 2500 kg/m³, R = 5 mm) on a floor of the
/// same material: a time step of ~1e-6 s, so that a rolling phase of 0.1 s takes 1e5 steps.
const MATERIAL: ElasticMaterial = ElasticMaterial { shear_modulus: 1e9, poisson: 0.25 };
const RADIUS: f64 = 5e-3;
const DENSITY: f64 = 2500.0;
const G: f64 = 9.81;
/// Particle–wall and particle–particle friction, large enough to hold every case below.
const FRICTION: f64 = 0.5;
/// Coefficient of rolling resistance.
const MU_R: f64 = 0.1;

fn mass() -> f64 { 4.0 / 3.0 * PI * RADIUS.powi(3) * DENSITY }
fn inertia() -> f64 { 0.4 * mass() * RADIUS * RADIUS }

/// `E* = E/(2(1 − ν²))` of two bodies of [`MATERIAL`].
fn e_star() -> f64 {
    let (g, nu) = (MATERIAL.shear_modulus, MATERIAL.poisson);
    2.0 * g * (1.0 + nu) / (2.0 * (1.0 - nu * nu))
}

/// Static Hertz overlap under the load `fn_` at effective radius `r_eff`.
fn hertz_overlap(fn_: f64, r_eff: f64) -> f64 { (fn_ / (4.0 / 3.0 * e_star() * r_eff.sqrt())).powf(2.0 / 3.0) }

fn params(gravity: Vec3, wall_friction: f64, rolling: RollingResistance) -> Params {
    Params {
        model: ContactLaw::hertz_mindlin(MATERIAL),
        wall: WallLaw::HertzMindlin { wall: MATERIAL, friction: wall_friction },
        friction: FRICTION,
        local_damping: 0.0,
        gravity,
        rolling,
        ..Params::default()
    }
}

/// One sphere resting on the floor (wall 4, z = 0) at its static overlap under `gravity`,
/// with velocity `v` and angular velocity `w`.
fn sphere_on_floor(p: Params, v: Vec3, w: Vec3) -> World {
    let delta0 = hertz_overlap(mass() * -p.gravity.z, RADIUS);
    let l = 0.5;
    let mut world = World::new(p, Vec3::new(-l, -l, 0.0), Vec3::new(l, l, l)).unwrap();
    let mut s = ParticleSpec::sphere(RADIUS, Vec3::new(0.0, 0.0, RADIUS - delta0), DENSITY).unwrap();
    s.velocity = v;
    s.angular_velocity = w;
    world.add_particle(s).unwrap();
    world.set_dt_fraction(0.5).unwrap();
    world
}

/// Mechanical energy: kinetic + elastic (normal, tangential, rolling springs) + gravity's
/// potential, J.
fn mechanical_energy(w: &World) -> f64 {
    let g = w.params().gravity;
    w.kinetic_energy() + w.elastic_energy() - (0..w.len()).map(|i| w.masses()[i] * g.dot(w.positions()[i])).sum::<f64>()
}

/// Least-squares slope of `(t, v)` samples: the acceleration with the undamped oscillation of
/// the tangential and rolling springs (periods of ~50 steps) averaged out.
fn slope(samples: &[(f64, f64)]) -> f64 {
    let n = samples.len() as f64;
    let (mt, mv) = samples.iter().fold((0.0, 0.0), |(a, b), &(t, v)| (a + t / n, b + v / n));
    let (num, den) = samples.iter().fold((0.0, 0.0), |(a, b), &(t, v)| (a + (t - mt) * (v - mv), b + (t - mt) * (t - mt)));
    num / den
}

#[test]
fn rolling_coefficient_is_validated_and_defaults_to_none() {
    assert_eq!(Params::default().rolling, RollingResistance::None);
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        match (Params { rolling: RollingResistance::Epsd2 { coefficient: bad }, ..Params::default() }).validate() {
            Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "rolling.coefficient"),
            other => panic!("{bad}: {other:?}"),
        }
    }
}

/// A sphere rolling without slip along +y on a frictional floor: the rolling torque sits at
/// its cap `μr R Fn` opposing the spin, and with the friction force acting at the contact
/// point (arm `Rc = R − δ`) the speed falls at `a = μr R Fn / (Rc (m + I/Rc²))` (5/7 μr g
/// for `δ → 0`) until it stops at `ts = v0/a`; the mechanical energy lost is the plastic
/// work `μr R Fn θ`. After the stop the elastic spring holds it rocking by less than the
/// elastic angle `2 μr R Fn/kr`.
///
/// Wrong variants caught (run): the pair radius `R/2` at the wall (deceleration halved),
/// `ω_i − ω_j` for `ω_j − ω_i` (the torque drives the spin), no cap (the elastic spring
/// stops it within a period).
#[test]
fn sphere_rolling_on_a_floor_decelerates_at_the_plastic_cap() {
    let v0 = 0.05;
    let fn_ = mass() * G;
    let delta0 = hertz_overlap(fn_, RADIUS);
    let rc = RADIUS - delta0;
    let mut w = sphere_on_floor(params(Vec3::new(0.0, 0.0, -G), FRICTION, RollingResistance::Epsd2 { coefficient: MU_R }), Vec3::new(0.0, v0, 0.0), Vec3::new(-v0 / rc, 0.0, 0.0));
    let dt = w.dt();
    let cap = MU_R * RADIUS * fn_;
    let a = cap / (rc * (mass() + inertia() / (rc * rc)));
    let ts = v0 / a;
    let e0 = mechanical_energy(&w);
    // the first quarter of the rolling phase, then the deceleration over the middle half
    let (n1, n2) = ((0.25 * ts / dt) as u64, (0.75 * ts / dt) as u64);
    let (mut theta, mut cap_dev, mut energy_dev, mut samples) = (0.0f64, 0.0f64, 0.0f64, Vec::new());
    for k in 0..n2 {
        w.step(1).unwrap();
        let m = w.wall_states().rolling_torques()[4];
        let om = w.angular_velocities()[0];
        let fn_now = w.walls()[4].force;
        cap_dev = cap_dev.max((m.norm() / (MU_R * RADIUS * fn_now) - 1.0).abs());
        assert!(m.dot(om) < 0.0, "step {k}: the rolling torque opposes the spin");
        theta += om.norm() * dt;
        energy_dev = energy_dev.max((e0 - mechanical_energy(&w) - cap * theta).abs() / e0);
        if k >= n1 {
            samples.push((k as f64 * dt, w.velocities()[0].y));
        }
    }
    let a_meas = -slope(&samples);
    let rel = (a_meas - a) / a;
    eprintln!("a = {a_meas:e} vs {a:e} ({rel:.2e} rel), |M|/(μr R Fn) − 1 ≤ {cap_dev:.1e}, energy vs plastic work {energy_dev:.2e} of E0; ts = {ts:e} s, dt = {dt:e}");
    assert!(rel.abs() <= tol::ROLLING_DECELERATION_REL, "deceleration {a_meas:e} vs the closed form {a:e}");
    assert!(cap_dev <= tol::ROLLING_CAP_ROUNDOFF_REL, "|M| = μr R Fn to round-off: {cap_dev:e}");
    assert!(energy_dev <= tol::ROLLING_ENERGY_REL, "energy lost vs plastic work: {energy_dev:e} of E0");
    // past the stop: held by the elastic spring
    w.step(((0.5 * ts) / dt) as u64).unwrap();
    let y_stop = w.positions()[0].y;
    let ks = w.wall_contacts()[0].ks;
    let kr = ks * RADIUS * RADIUS;
    let bound = 2.0 * cap / kr * rc + 2.0 * FRICTION * fn_ / ks;
    let mut excursion = 0.0f64;
    for _ in 0..((0.25 * ts) / dt) as u64 {
        w.step(1).unwrap();
        excursion = excursion.max((w.positions()[0].y - y_stop).abs());
    }
    eprintln!("stopped: excursion {excursion:e} m, elastic bound {bound:e} m");
    assert!(excursion <= bound, "stopped sphere moves {excursion:e} m > {bound:e} m");
}

/// On a frictionless floor the rolling spring is decoupled from the translation: `I θ'' =
/// −kr θ` with `kr = ks R²` (ks Mindlin's at the static overlap), period `2π √(I/kr)`; below
/// the cap the spring's energy plus the kinetic energy is conserved.
///
/// Wrong variants caught (run): `kr = kn R²` (period 0.9×), the rolling energy left out of
/// the elastic energy (a swing of the full ½ I ω0²).
#[test]
fn elastic_rolling_oscillates_with_the_rolling_stiffness_period() {
    let fn_ = mass() * G;
    let mut w = sphere_on_floor(params(Vec3::new(0.0, 0.0, -G), 0.0, RollingResistance::Epsd2 { coefficient: MU_R }), Vec3::ZERO, Vec3::ZERO);
    w.step(1).unwrap();
    let ks = w.wall_contacts()[0].ks;
    let kr = ks * RADIUS * RADIUS;
    let period = 2.0 * PI * (inertia() / kr).sqrt();
    // an amplitude of a tenth of the cap
    let omega0 = 0.1 * MU_R * RADIUS * fn_ / (kr * inertia()).sqrt();
    let mut w = sphere_on_floor(params(Vec3::new(0.0, 0.0, -G), 0.0, RollingResistance::Epsd2 { coefficient: MU_R }), Vec3::ZERO, Vec3::new(omega0, 0.0, 0.0));
    let dt = w.dt();
    w.step(1).unwrap();
    let e0 = mechanical_energy(&w);
    let (mut crossings, mut prev, mut de) = (Vec::new(), w.angular_velocities()[0].x, 0.0f64);
    let n = (10.2 * period / dt) as u64;
    for k in 0..n {
        w.step(1).unwrap();
        let om = w.angular_velocities()[0].x;
        if prev > 0.0 && om <= 0.0 {
            // linear interpolation of the downward zero crossing
            crossings.push((k as f64 + prev / (prev - om)) * dt);
        }
        prev = om;
        de = de.max((mechanical_energy(&w) - e0).abs());
    }
    let n_periods = crossings.len() - 1;
    let t_meas = (crossings[n_periods] - crossings[0]) / n_periods as f64;
    // leapfrog's period of the oscillator: sin(ω_h h/2) = ω h/2 (5.8e-4 shorter at 53 steps)
    let period_h = PI * dt / (PI * dt / period).asin();
    let rel = (t_meas - period_h) / period_h;
    let e_swing = 0.5 * inertia() * omega0 * omega0;
    eprintln!("period {t_meas:e} vs {period_h:e} ({rel:.2e} rel; 2π√(I/kr) = {period:e}, {n_periods} periods of {:.0} steps); energy drift {:.2e} of the swing", period / dt, de / e_swing);
    assert!(rel.abs() <= tol::ROLLING_PERIOD_REL, "period {t_meas:e} vs leapfrog's 2π√(I/kr) = {period_h:e}");
    assert!(de <= tol::ROLLING_ELASTIC_ENERGY_REL * e_swing, "energy drift {de:e} J vs swing {e_swing:e} J");
}

/// A sphere released at rest on an incline of angle θ (gravity tilted; friction μ > tan θ
/// holds the contact point): the rolling torque can hold `m g sin θ · Rc ≤ μr R m g cos θ`,
/// i.e. `tan θ ≤ μr R/Rc`. Below it the sphere creeps by at most the elastic rolling angle;
/// above it it rolls at `a = g (sin θ − μr cos θ R/Rc)/(1 + I/(m Rc²))`.
///
/// Wrong variants caught (run): the pair radius `R/2` at the wall (rolls at tan θ = 0.8 μr),
/// no cap (holds at tan θ = 1.25 μr), `ω_i − ω_j` for `ω_j − ω_i`.
#[test]
fn sphere_on_an_incline_holds_below_tan_theta_mu_r_and_rolls_above() {
    for (ratio, rolls) in [(0.8, false), (1.25, true)] {
        let theta = (ratio * MU_R).atan();
        let gravity = Vec3::new(0.0, G * theta.sin(), -G * theta.cos());
        let mut w = sphere_on_floor(params(gravity, FRICTION, RollingResistance::Epsd2 { coefficient: MU_R }), Vec3::ZERO, Vec3::ZERO);
        let dt = w.dt();
        let fn_ = mass() * G * theta.cos();
        let rc = RADIUS - hertz_overlap(fn_, RADIUS);
        // the acceleration fitted over (t/2, t] (the start, where the rolling torque builds up
        // from zero, left out)
        let n = (0.025 / dt) as u64;
        w.step(n).unwrap();
        let mut samples = Vec::with_capacity(n as usize);
        for k in 0..n {
            w.step(1).unwrap();
            samples.push((k as f64 * dt, w.velocities()[0].y));
        }
        let (y, a_meas) = (w.positions()[0].y, slope(&samples));
        if rolls {
            let a = G * (theta.sin() - MU_R * theta.cos() * RADIUS / rc) / (1.0 + inertia() / (mass() * rc * rc));
            let rel = (a_meas - a) / a;
            eprintln!("tan θ = {ratio} μr: rolls, a = {a_meas:e} vs {a:e} ({rel:.2e} rel)");
            assert!(rel.abs() <= tol::ROLLING_DECELERATION_REL, "rolling acceleration {a_meas:e} vs {a:e}");
        } else {
            let ks = w.wall_contacts()[0].ks;
            let bound = 2.0 * MU_R * RADIUS * fn_ / (ks * RADIUS * RADIUS) * rc + 2.0 * FRICTION * fn_ / ks;
            eprintln!("tan θ = {ratio} μr: holds, creep {y:e} m, elastic bound {bound:e} m");
            assert!(y.abs() <= bound, "creep {y:e} m > elastic bound {bound:e} m");
        }
    }
}

/// Two spheres stacked on a frictionless linear floor (no wall torque), the pair frictionless
/// too (no tangential force): only the pair's rolling torque couples the spins. With spins
/// `±ω0` about x the relative spin `ω_rel = ω_j − ω_i` obeys `(I/2) ω_rel' = −M`: at the cap
/// `M = μr R* Fn`, `R* = R/2`, `Fn = m g` it falls linearly; a spin about the normal is not
/// resisted (bit for bit); the total angular momentum is conserved.
///
/// Wrong variants caught (run): `R* = min(Ri, Rj)` (twice the deceleration), the twist not
/// removed (the spins about z decay), no cap.
#[test]
fn sphere_pair_rolling_torque_acts_on_the_relative_rotation_with_the_pair_radius() {
    let fn_ = mass() * G;
    let r_eff = 0.5 * RADIUS;
    let kw = 1e6;
    let p = Params {
        wall: WallLaw::LinearSpring { kn: kw },
        friction: 0.0,
        model: ContactLaw::hertz_mindlin(MATERIAL),
        local_damping: 0.0,
        gravity: Vec3::new(0.0, 0.0, -G),
        rolling: RollingResistance::Epsd2 { coefficient: MU_R },
        ..Params::default()
    };
    let (dw, dp) = (2.0 * fn_ / kw, hertz_overlap(fn_, r_eff));
    let l = 0.5;
    let mut w = World::new(p, Vec3::new(-l, -l, 0.0), Vec3::new(l, l, l)).unwrap();
    let (omega0, spin_z) = (2.0, 3.0);
    let za = RADIUS - dw;
    for (z, wx, wz) in [(za, -omega0, spin_z), (za + 2.0 * RADIUS - dp, omega0, -spin_z)] {
        let mut s = ParticleSpec::sphere(RADIUS, Vec3::new(0.0, 0.0, z), DENSITY).unwrap();
        s.angular_velocity = Vec3::new(wx, 0.0, wz);
        w.add_particle(s).unwrap();
    }
    w.set_dt_fraction(0.5).unwrap();
    let dt = w.dt();
    let decel = MU_R * r_eff * fn_ / (0.5 * inertia());
    let t_stop = 2.0 * omega0 / decel;
    let (n1, n2) = ((0.25 * t_stop / dt) as u64, (0.75 * t_stop / dt) as u64);
    w.step(n1).unwrap();
    let mut samples = Vec::new();
    for k in n1..n2 {
        w.step(1).unwrap();
        samples.push((k as f64 * dt, w.angular_velocities()[1].x - w.angular_velocities()[0].x));
    }
    let d_meas = -slope(&samples);
    let rel = (d_meas - decel) / decel;
    let om = w.angular_velocities();
    let lsum = (om[0].x + om[1].x).abs() / (2.0 * omega0);
    eprintln!("relative spin falls at {d_meas:e} vs {decel:e} rad/s² ({rel:.2e} rel); Σ ωx {lsum:e} of ω0; ωz {} {}", om[0].z, om[1].z);
    assert!(rel.abs() <= tol::ROLLING_PAIR_SPIN_REL, "relative spin deceleration {d_meas:e} vs {decel:e}");
    assert!(lsum <= tol::ROLLING_CAP_ROUNDOFF_REL, "angular momentum not conserved: {lsum:e}");
    assert_eq!((om[0].z, om[1].z), (spin_z, -spin_z), "the twist about the normal is not resisted");
}

/// Without rolling resistance nothing changes: the stored torques stay zero and empty.
#[test]
fn without_rolling_resistance_no_rolling_state_is_kept() {
    let mut w = sphere_on_floor(params(Vec3::new(0.0, 0.0, -G), FRICTION, RollingResistance::None), Vec3::new(0.0, 0.05, 0.0), Vec3::new(-10.0, 0.0, 0.0));
    w.step(100).unwrap();
    assert!(w.wall_states().rolling_torques().is_empty());
    let mut w = sphere_on_floor(params(Vec3::new(0.0, 0.0, -G), FRICTION, RollingResistance::Epsd2 { coefficient: MU_R }), Vec3::new(0.0, 0.05, 0.0), Vec3::new(-10.0, 0.0, 0.0));
    w.step(100).unwrap();
    assert_eq!(w.wall_states().rolling_torques().len(), 6);
    assert!(w.wall_states().rolling_torques()[4].norm() > 0.0);
    // the contact opens: the torque is reset
    let mut p = *w.params();
    p.gravity = Vec3::new(0.0, 0.0, 50.0 * G);
    w.set_params(p).unwrap();
    w.step(2000).unwrap();
    assert_eq!(w.walls()[4].contacts, 0, "lifted off the floor");
    assert_eq!(w.wall_states().rolling_torques()[4], Vec3::ZERO);
}
