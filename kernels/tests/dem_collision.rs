//! Known answers for binary collisions: energy conservation of an undamped elastic
//! sphere–sphere collision (HM and LS) and the restitution of a damped sphere–wall impact.

use curvdem_kernels::dem::{ContactModel, ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::Vec3;

/// Leapfrog's kinetic-energy error after a collision resolved with `dt = 2 %` of the critical
/// step: O((ω dt)²) ≈ 4e-4 at most; measured ≈ 1e-6 (HM) / 1e-7 (LS), see the asserts' messages.
const COLLISION_ENERGY_REL: f64 = 1e-4;
/// Restitution of a damped LS impact vs exp(−πβ/√(1−β²)), relative error per unit β: the
/// damping force uses the leapfrog velocity half a step old, an O(β ω Δt) error; with 300 steps
/// per contact measured 5.3e-3 β (β = 0.05), 6.1e-3 β (0.2), 1.7e-2 β (0.5).
const RESTITUTION_REL_PER_BETA: f64 = 2e-2;

fn two_spheres(model: ContactModel, v: f64) -> World {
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

fn collide(model: ContactModel) -> (f64, f64, u64) {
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
    let (e0, e1, n) = collide(ContactModel::HertzMindlin(ElasticMaterial::QUARTZ));
    assert!(n > 50, "contact resolved in {n} steps");
    let rel = ((e1 - e0) / e0).abs();
    eprintln!("HM energy change {rel:e} over {n} contact steps");
    assert!(rel < COLLISION_ENERGY_REL, "HM energy change {rel:e}");
}

#[test]
fn undamped_elastic_collision_conserves_energy_ls() {
    let (e0, e1, n) = collide(ContactModel::LinearSpring(LinearSpring { kn: 3e5, ks: 0.0 }));
    assert!(n > 50, "contact resolved in {n} steps");
    let rel = ((e1 - e0) / e0).abs();
    eprintln!("LS energy change {rel:e} over {n} contact steps");
    assert!(rel < COLLISION_ENERGY_REL, "LS energy change {rel:e}");
}

#[test]
fn damped_sphere_wall_impact_restitution_matches_the_damped_oscillator() {
    for beta in [0.05, 0.2, 0.5] {
        let p = Params { model: ContactModel::LinearSpring(LinearSpring::LS1), local_damping: 0.0, normal_damping: beta, ..Params::default() };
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
