//! Superellipsoids in the loop: the sphere limit through the general path, and energy
//! conservation of undamped impacts of tumbling non-spherical bodies (HM and LS, walls).

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Quat, Vec3};

/// A superellipsoid with equal axes and ε = 1 is a sphere: the general path (Newton contact,
/// curvatures, elliptical HM at α = 1) must reproduce the closed-form sphere path. The contact
/// solve converges to ~1e-9 rad in the normal (CONTACT_NORMAL_ANGLE), so positions agree to
/// far better than this after a full collision.
const SPHERE_LIMIT_REL: f64 = 1e-7;
/// Undamped, frictionless LS impact: leapfrog + DLM energy error at 2 % of the critical step.
const IMPACT_ENERGY_REL: f64 = 1e-4;
/// Elliptical HM: the energy change of one impact may differ between 4 % and 1 % of the
/// critical step by no more than this (integrator error, cf. the LS case).
const HM_STEP_INDEPENDENCE: f64 = 1e-4;
/// Elliptical HM: bound on the (model) energy change of the tumbling impact below.
const HM_NONCONSERVATIVE_BOUND: f64 = 1e-2;

const R: f64 = 3e-4;

fn pair_world(model: ContactLaw, as_superellipsoid: bool) -> World {
    let p = Params { model, local_damping: 0.0, friction: 0.0, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let v = 0.005;
    for (x, y, vx) in [(-1.05 * R, 0.0, v), (1.05 * R, 0.3 * R, -v)] {
        let c = Vec3::new(x, y, 0.0);
        let mut s = if as_superellipsoid {
            let se = Superellipsoid::new(R, R, R, 1.0, 1.0).unwrap();
            ParticleSpec::superellipsoid(se, c, Quat::from_axis_angle(Vec3::new(1.0, 1.0, 0.0).try_normalize().unwrap(), 0.3), PAPER_DENSITY).unwrap()
        } else {
            ParticleSpec::sphere(R, c, PAPER_DENSITY).unwrap()
        };
        s.velocity = Vec3::new(vx, 0.0, 0.0);
        w.add_particle(s).unwrap();
    }
    w
}

#[test]
fn sphere_limit_through_the_general_path() {
    for model in [ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), ContactLaw::LinearSpring(LinearSpring::LS1)] {
        let mut a = pair_world(model, false);
        let mut b = pair_world(model, true);
        a.set_dt_fraction(0.05).unwrap();
        b.set_dt(a.dt(), false).unwrap();
        let mut touched = 0;
        for _ in 0..3000 {
            let sa = a.step(1).unwrap();
            b.step(1).unwrap();
            touched += sa.contact_steps;
        }
        assert!(touched > 20, "{model:?}: {touched} contact steps");
        for i in 0..2 {
            let d = (a.positions()[i] - b.positions()[i]).norm() / R;
            let dv = (a.velocities()[i] - b.velocities()[i]).norm() / a.velocities()[i].norm();
            assert!(d < SPHERE_LIMIT_REL && dv < SPHERE_LIMIT_REL, "{model:?} particle {i}: dx/R = {d:e}, dv/v = {dv:e}");
        }
    }
}

/// One undamped, frictionless impact of two tumbling superellipsoids (η = 1.5, ε = 0.7);
/// returns the relative kinetic-energy change and the number of contact steps.
fn tumbling_impact(model: ContactLaw, dt_fraction: f64) -> (f64, u64) {
    let p = Params { model, local_damping: 0.0, friction: 0.0, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-1.0), Vec3::splat(1.0)).unwrap();
    let se = Superellipsoid::paper_family(R, 1.5, 0.7).unwrap();
    let mut a = ParticleSpec::superellipsoid(se, Vec3::new(-1.6 * R, 0.0, 0.0), Quat::from_axis_angle(Vec3::Y, 0.4), PAPER_DENSITY).unwrap();
    a.velocity = Vec3::new(0.004, 0.0, 0.0);
    a.angular_velocity = Vec3::new(0.0, 2.0, 1.0);
    let mut b = ParticleSpec::superellipsoid(se, Vec3::new(1.6 * R, 0.2 * R, 0.0), Quat::from_axis_angle(Vec3::new(1.0, 0.0, 1.0).try_normalize().unwrap(), 1.0), PAPER_DENSITY).unwrap();
    b.velocity = Vec3::new(-0.004, 0.0, 0.0);
    w.add_particle(a).unwrap();
    w.add_particle(b).unwrap();
    w.set_dt_fraction(dt_fraction).unwrap();
    let e0 = w.kinetic_energy();
    let mut touched = 0;
    for _ in 0..100_000 {
        let st = w.step(1).unwrap();
        touched += st.contact_steps;
        if touched > 0 && st.contact_steps == 0 {
            break;
        }
    }
    ((w.kinetic_energy() - e0) / e0, touched)
}

/// LS with the normal along the common normal and the force at the contact point derives
/// from the potential ½ kn δ²: energy is conserved up to the integrator's error, which shrinks
/// with the step (measured −6.8e-6, 4.3e-6, 1.6e-7 at 4 %, 2 %, 0.5 % of the critical step).
#[test]
fn tumbling_superellipsoids_collide_elastically_ls() {
    let (de, n) = tumbling_impact(ContactLaw::LinearSpring(LinearSpring::LS1), 0.02);
    assert!(n > 100, "{n} contact steps");
    assert!(de.abs() < IMPACT_ENERGY_REL, "LS energy change {de:e}");
}

/// Elliptical HM with curvatures taken at the current contact point is *not* derived from a
/// potential: `Kn` changes as the bodies roll over each other, so a frictionless impact of
/// tumbling bodies changes the energy by a step-independent amount (measured +5.06e-3 at 4 %,
/// 2 % and 0.5 % of the critical step). The test pins that this is the model, not the
/// integrator: the change converges as the step shrinks.
#[test]
fn elliptical_hm_impact_energy_change_is_a_model_property() {
    let model = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    let (de_coarse, _) = tumbling_impact(model, 0.04);
    let (de_fine, n) = tumbling_impact(model, 0.01);
    eprintln!("HM tumbling impact: dE/E = {de_coarse:e} (4 %), {de_fine:e} (1 %), {n} contact steps");
    assert!(n > 100, "{n} contact steps");
    assert!((de_coarse - de_fine).abs() < HM_STEP_INDEPENDENCE, "energy change depends on the step: {de_coarse:e} vs {de_fine:e}");
    assert!(de_fine.abs() < HM_NONCONSERVATIVE_BOUND, "HM energy change {de_fine:e}");
}
