//! Capsules in the loop: a few capsules dropped on the floor of a box under gravity settle to
//! rest, through the closed-form capsule contacts (pairs and walls), with HM and LS, the
//! energy and overlap watchdogs armed.

use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::{Capsule, Shape};
use curvdem_kernels::tol::{DEM_CAPSULE_REST_FLAT as REST_OVERLAP_FRACTION, DEM_CAPSULE_REST_KINETIC as REST_KINETIC_FRACTION};
use curvdem_kernels::{Quat, Vec3};

const R: f64 = 1e-3;
const H: f64 = 1.5e-3;
const G: f64 = 9.81;
/// Quartz, unscaled (kg/m³): the weight of a grain then makes overlaps of ~1e-6 r.
const DENSITY: f64 = 2650.0;

/// Four capsules: three lying on (not quite flat, not quite parallel) near the floor, one
/// across two of them above.
fn settling_world(model: ContactLaw, wall: WallLaw) -> World {
    let p = Params { model, wall, gravity: Vec3::new(0.0, 0.0, -G), ..Params::default() };
    let l = 8.0 * (H + R);
    let mut w = World::new(p, Vec3::new(-l, -l, 0.0), Vec3::new(l, l, l)).unwrap();
    let cap = Shape::Capsule(Capsule::new(H, R).unwrap());
    let lying = |yaw: f64, tilt: f64| Quat::from_axis_angle(Vec3::Z, yaw).mul(Quat::from_axis_angle(Vec3::Y, core::f64::consts::FRAC_PI_2 + tilt));
    for (c, q) in [
        (Vec3::new(0.0, -1.1 * R, 1.2 * R), lying(0.02, 0.05)),
        (Vec3::new(0.0, 1.1 * R, 1.3 * R), lying(-0.03, -0.08)),
        (Vec3::new(0.0, 5.0 * R, 1.6 * R), lying(1.2, 0.2)),
        (Vec3::new(0.3 * R, 0.0, 3.5 * R), lying(1.5, 0.0)),
    ] {
        w.add_particle(ParticleSpec::at_rest(cap, c, q, DENSITY).unwrap()).unwrap();
    }
    w
}

fn settle(model: ContactLaw, wall: WallLaw) {
    let mut w = settling_world(model, wall);
    w.set_dt_fraction(0.3).unwrap();
    let steps = (0.15 / w.dt()) as u64;
    let (mut pair_steps, mut wall_steps) = (0u64, 0u64);
    for _ in 0..steps {
        let s = w.step(1).unwrap_or_else(|e| panic!("{model:?}: {e}"));
        pair_steps += s.contact_steps;
        wall_steps += w.wall_contacts().len() as u64;
    }
    let m = w.masses()[0];
    let ek = w.kinetic_energy() / (w.len() as f64 * m * G * R);
    let top = w.positions()[3].z;
    eprintln!("{model:?}: {steps} steps, dt {:.2e} s, E_k/(n m g r) = {ek:.2e}, pair contact steps {pair_steps}, top capsule at z = {:.3} r", w.dt(), top / R);
    assert!(pair_steps > 0 && wall_steps > 0, "{model:?}: the capsules never touched ({pair_steps} pair, {wall_steps} wall)");
    assert!(ek <= REST_KINETIC_FRACTION, "{model:?}: not at rest, E_k/(n m g r) = {ek:e}");
    for (i, (p, q)) in w.positions().iter().zip(w.orientations()).enumerate().take(3) {
        // lying flat on the floor: centre r above it less the overlap, axis horizontal
        let axis = q.rotate(Vec3::Z);
        eprintln!("  capsule {i}: z/r − 1 = {:.2e}, axis_z = {:.2e}", p.z / R - 1.0, axis.z);
        assert!((p.z - R).abs() <= REST_OVERLAP_FRACTION * R && axis.z.abs() <= REST_OVERLAP_FRACTION, "{model:?} capsule {i}: z = {} r, axis {axis:?}", p.z / R);
    }
    assert!(top > 2.0 * R, "{model:?}: the top capsule rests on the others, z = {} r", top / R);
}

#[test]
fn capsules_settle_on_the_floor_hm() {
    settle(ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.5 });
}

#[test]
fn capsules_settle_on_the_floor_ls() {
    settle(ContactLaw::LinearSpring(LinearSpring::LS1), WallLaw::default());
}
