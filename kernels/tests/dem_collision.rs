//! Known answers for binary collisions: energy conservation of an undamped elastic
//! sphere–sphere collision (HM and LS), the restitution of a damped sphere–wall impact, Hertz's
//! head-on collision, and an oblique frictional collision in gross sliding (momenta, impulses,
//! spins and the friction work against rigid-body impact theory).

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::Vec3;

/// Leapfrog's kinetic-energy error after a collision resolved with `dt = 2 %` of the critical
/// step, O((ω dt)²): measured 3.0e-7 (HM, 213 contact steps) and 2.9e-6 (LS, 321), see the
/// asserts' messages; bounds 5× and 3× those.
const COLLISION_ENERGY_REL_HM: f64 = 1.5e-6;
const COLLISION_ENERGY_REL_LS: f64 = 1e-5;
/// Head-on HM collision against Hertz's theory (largest overlap and contact duration from the
/// closed form, computed here from G, ν, r, m, v — not from the kernel): the overlap sampled
/// once per step misses the maximum by at most (π/n)²/8 ≈ 2e-5 of it for n = 245 steps per
/// contact (the leapfrog error is smaller), and the duration is resolved to one step (4.1e-3).
/// Measured: δ_max 1.6e-6, t_c 1.2e-3; bounds 6× and 4× those.
const HERTZ_DELTA_MAX_REL: f64 = 1e-5;
const HERTZ_DURATION_REL: f64 = 5e-3;
/// Restitution of a damped LS impact vs exp(−πβ/√(1−β²)), relative error per unit β: the
/// damping force uses the leapfrog velocity half a step old, an O(β ω Δt) error; with 300 steps
/// per contact measured 5.3e-3 β (β = 0.05), 6.1e-3 β (0.2), 1.7e-2 β (0.5).
const RESTITUTION_REL_PER_BETA: f64 = 2e-2;

fn two_spheres(model: ContactLaw, v: f64) -> World {
    let p = Params { model, local_damping: 0.0, friction: 0.0, ..Params::default() };
    let r = 3e-4;
    let mut w = World::new(p, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let mut a = ParticleSpec::sphere(r, Vec3::new(-1.05 * r, 0.0, 0.0), PAPER_DENSITY).unwrap();
    a.velocity = Vec3::new(v, 0.0, 0.0);
    let mut b = ParticleSpec::sphere(r, Vec3::new(1.05 * r, 0.2 * r, 0.0), PAPER_DENSITY).unwrap();
    b.velocity = Vec3::new(-v, 0.0, 0.0);
    w.add_particle(a).unwrap();
    w.add_particle(b).unwrap();
    w
}

fn collide(model: ContactLaw) -> (f64, f64, u64) {
    let mut w = two_spheres(model, 0.005);
    w.set_dt_fraction(0.02).unwrap();
    let e0 = w.kinetic_energy();
    let mut contact_steps = 0;
    for _ in 0..200_000 {
        let st = w.step(1).unwrap();
        contact_steps += st.contact_steps;
        if contact_steps > 0 && st.contact_steps == 0 {
            break;
        }
    }
    (e0, w.kinetic_energy(), contact_steps)
}

#[test]
fn undamped_elastic_collision_conserves_energy_hm() {
    // Oblique, frictionless: only the (conservative) normal law acts.
    let (e0, e1, n) = collide(ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ));
    assert!(n > 50, "contact resolved in {n} steps");
    let rel = ((e1 - e0) / e0).abs();
    eprintln!("HM energy change {rel:e} over {n} contact steps");
    assert!(rel < COLLISION_ENERGY_REL_HM, "HM energy change {rel:e}");
}

#[test]
fn undamped_elastic_collision_conserves_energy_ls() {
    let (e0, e1, n) = collide(ContactLaw::LinearSpring(LinearSpring { kn: 3e5, ks: 0.0 }));
    assert!(n > 50, "contact resolved in {n} steps");
    let rel = ((e1 - e0) / e0).abs();
    eprintln!("LS energy change {rel:e} over {n} contact steps");
    assert!(rel < COLLISION_ENERGY_REL_LS, "LS energy change {rel:e}");
}

#[test]
fn damped_sphere_wall_impact_restitution_matches_the_damped_oscillator() {
    for beta in [0.05, 0.2, 0.5] {
        let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), local_damping: 0.0, normal_damping: beta, ..Params::default() };
        let r = 3e-4;
        let mut w = World::new(p, Vec3::splat(0.0), Vec3::splat(0.01)).unwrap();
        let mut a = ParticleSpec::sphere(r, Vec3::new(0.005, 0.005, 1.5 * r), PAPER_DENSITY).unwrap();
        let v0 = -0.01;
        a.velocity = Vec3::new(0.0, 0.0, v0);
        w.add_particle(a).unwrap();
        // ~300 steps per contact: the wall spring (1e6 N/m) sets the period
        let m = w.masses()[0];
        let period = core::f64::consts::PI * (m / 1e6f64).sqrt();
        w.set_dt(period / 300.0, false).unwrap();
        let mut touched = false;
        for _ in 0..100_000 {
            w.step(1).unwrap();
            let c = w.walls()[4].contacts;
            if c > 0 {
                touched = true;
            } else if touched {
                break;
            }
        }
        let e = w.velocities()[0].z / -v0;
        eprintln!("beta {beta}: e = {e}, rel err {:e}", (e - (-core::f64::consts::PI * beta / (1.0f64 - beta * beta).sqrt()).exp()) / e);
        let exact = (-core::f64::consts::PI * beta / (1.0f64 - beta * beta).sqrt()).exp();
        assert!(((e - exact) / exact).abs() < RESTITUTION_REL_PER_BETA * beta, "beta {beta}: e = {e}, exact {exact}");
    }
}

/// Hertz's head-on impact of two equal quartz spheres: `δ_max = (15 m* v² / (16 E* √R*))^(2/5)`
/// and `t_c = 2.94328 δ_max / v` (v the approach speed; the constant is
/// `2 ∫₀¹ (1 − x^(5/2))^(−1/2) dx = (4/5) B(2/5, 1/2)`), `E* = G/(1 − ν)` for equal materials,
/// `R* = r/2`, `m* = m/2`. Catches a wrong HM prefactor (the secant 2/3 taken as 1: δ_max
/// 15 % low) that the energy tests, conservative for any elastic law, cannot.
#[test]
fn head_on_hm_collision_matches_hertz_theory() {
    let (r, v) = (3e-4, 0.005);
    let g = ElasticMaterial::QUARTZ.shear_modulus;
    let nu = ElasticMaterial::QUARTZ.poisson;
    let p = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), local_damping: 0.0, friction: 0.0, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let mut a = ParticleSpec::sphere(r, Vec3::new(-1.01 * r, 0.0, 0.0), PAPER_DENSITY).unwrap();
    a.velocity = Vec3::new(0.5 * v, 0.0, 0.0);
    let mut b = ParticleSpec::sphere(r, Vec3::new(1.01 * r, 0.0, 0.0), PAPER_DENSITY).unwrap();
    b.velocity = Vec3::new(-0.5 * v, 0.0, 0.0);
    let m = a.mass;
    w.add_particle(a).unwrap();
    w.add_particle(b).unwrap();
    w.set_dt_fraction(0.02).unwrap();
    let (mut dmax, mut steps, mut started) = (0.0f64, 0u64, false);
    for _ in 0..200_000 {
        let st = w.step(1).unwrap();
        let d = 2.0 * r - (w.positions()[1] - w.positions()[0]).norm();
        dmax = dmax.max(d);
        if st.contact_steps > 0 { started = true; steps += 1; } else if started { break; }
    }
    let e_star = g / (1.0 - nu);
    let (r_star, m_star) = (0.5 * r, 0.5 * m);
    let delta_max = (15.0 * m_star * v * v / (16.0 * e_star * r_star.sqrt())).powf(0.4);
    let t_c = 2.943_28 * delta_max / v;
    let (e_d, e_t) = ((dmax - delta_max).abs() / delta_max, (steps as f64 * w.dt() - t_c).abs() / t_c);
    eprintln!("Hertz impact: δ_max {dmax:e} vs {delta_max:e} ({e_d:.2e}), t_c {:e} vs {t_c:e} ({e_t:.2e}), {steps} steps", steps as f64 * w.dt());
    assert!(steps > 100, "contact resolved in {steps} steps");
    assert!(e_d <= HERTZ_DELTA_MAX_REL, "δ_max {dmax:e} vs Hertz {delta_max:e}");
    assert!(e_t <= HERTZ_DURATION_REL, "t_c {:e} vs Hertz {t_c:e}", steps as f64 * w.dt());
}

/// Oblique frictional HM collision of two equal spheres in gross sliding (μ = 0.1, tangential
/// approach speed twice the normal one, so the slip never stops: that needs v_t > 7 μ v_n for
/// equal solid spheres). The pair forces are equal and opposite and both bodies' moments act
/// at one contact point, so the leapfrog update conserves the total linear momentum and the
/// total angular momentum `Σ m x × v + I ω` exactly in exact arithmetic. Against rigid-body
/// impact theory of a sliding contact (restitution 1 for the undamped normal law): the
/// tangential impulse is μ times the normal one, J_n = m v_n (m* = m/2), each sphere spins up by
/// −μ J_n r / I, and the energy lost is the friction work μ (v_t J_n − 7 μ J_n²/(2m)) (the slip
/// falls linearly in the normal impulse at the rate 7μ/m). Measured (see the message): momentum
/// 0, angular momentum 1.9e-12 of `m v_t r` (rounding, not isolated further), impulse ratio
/// 7.2e-4 and restitution 2.7e-4 (impulses are read on the fixed axes while the line of centres
/// turns by ~3e-4 rad as the spheres slide), energy loss 8.0e-5, spin 2.8e-5; bounds 3–6× those.
/// Wrong variants caught (run by editing the step): friction × 1.2 (impulse ratio 0.20), the
/// moment on one body dropped (angular momentum 5.0e-2, spin 1.0), the moment arm taken from
/// the other body's centre (angular momentum 0.10, spin 2.0).
#[test]
fn oblique_frictional_hm_collision_conserves_momenta_and_slides_as_rigid_body_theory_says() {
    const MU: f64 = 0.1;
    // the real density (not the paper's scaled one): the spheres slide past each other by
    // ~1e-4 of their radius during the contact, so the line of centres stays on x to ~1e-4 rad
    const QUARTZ_DENSITY: f64 = 2650.0;
    const MOMENTUM_REL: f64 = 1e-14;
    const ANGULAR_MOMENTUM_REL: f64 = 1e-11;
    const IMPULSE_RATIO_REL: f64 = 3e-3;
    const RESTITUTION_REL: f64 = 1e-3;
    const ENERGY_LOSS_REL: f64 = 5e-4;
    const SPIN_REL: f64 = 2e-4;
    let p = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), local_damping: 0.0, normal_damping: 0.0, friction: MU, ..Params::default() };
    let r = 3e-4;
    let (vn, vt) = (0.01, 0.02);
    let mut w = World::new(p, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let mut a = ParticleSpec::sphere(r, Vec3::new(-1.01 * r, 0.0, 0.0), QUARTZ_DENSITY).unwrap();
    a.velocity = Vec3::new(0.5 * vn, 0.5 * vt, 0.0);
    // b starts ahead in y by the tangential travel over the 0.02 r gap: the line of centres is
    // on x when the surfaces touch
    let mut b = ParticleSpec::sphere(r, Vec3::new(1.01 * r, 0.02 * r * vt / vn, 0.0), QUARTZ_DENSITY).unwrap();
    b.velocity = Vec3::new(-0.5 * vn, -0.5 * vt, 0.0);
    w.add_particle(a).unwrap();
    w.add_particle(b).unwrap();
    w.set_dt_fraction(0.02).unwrap();
    let m = w.masses()[0];
    let inertia = w.inertias()[0].x;
    let momentum = |w: &World| w.velocities()[0] * w.masses()[0] + w.velocities()[1] * w.masses()[1];
    let angular = |w: &World| {
        (0..2).fold(Vec3::ZERO, |s, i| s + w.positions()[i].cross(w.velocities()[i]) * w.masses()[i] + w.angular_velocities()[i] * inertia)
    };
    let (p0, l0, e0, v0) = (momentum(&w), angular(&w), w.kinetic_energy(), w.velocities()[0]);
    let mut contact_steps = 0;
    for _ in 0..400_000 {
        let st = w.step(1).unwrap();
        contact_steps += st.contact_steps;
        if contact_steps > 0 && st.contact_steps == 0 {
            break;
        }
    }
    assert!(contact_steps > 100, "contact resolved in {contact_steps} steps");
    let dp = (momentum(&w) - p0).norm() / (m * vt);
    let dl = (angular(&w) - l0).norm() / (m * vt * r);
    let jv = (w.velocities()[0] - v0) * m; // impulse on sphere a
    let (jn, jt) = (-jv.x, -jv.y);
    let ratio = (jt / jn / MU - 1.0).abs();
    let restitution = ((w.velocities()[1].x - w.velocities()[0].x) / vn - 1.0).abs();
    let jn_theory = m * vn;
    let work = MU * (vt * jn_theory - 3.5 * MU * jn_theory * jn_theory / m);
    let loss = ((e0 - w.kinetic_energy()) / work - 1.0).abs();
    // the spins the friction moment gave: −μ J_n r / I about z for both spheres
    let spin = (w.angular_velocities()[0].z / (-MU * jn * r / inertia) - 1.0).abs();
    eprintln!("{contact_steps} contact steps: momentum {dp:e}, angular momentum {dl:e}, Jt/(μ Jn) − 1 {ratio:e}, restitution {restitution:e}, energy loss {loss:e}, spin {spin:e}");
    assert!(dp <= MOMENTUM_REL, "linear momentum changed by {dp:e}");
    assert!(dl <= ANGULAR_MOMENTUM_REL, "angular momentum changed by {dl:e}");
    assert!(ratio <= IMPULSE_RATIO_REL, "tangential impulse {jt:e} against μ J_n = {:e}", MU * jn);
    assert!(restitution <= RESTITUTION_REL, "normal restitution off by {restitution:e}");
    assert!(loss <= ENERGY_LOSS_REL, "energy lost {:e} J against the friction work {work:e} J", e0 - w.kinetic_energy());
    assert!(spin <= SPIN_REL, "spin of sphere a off by {spin:e}");
}
