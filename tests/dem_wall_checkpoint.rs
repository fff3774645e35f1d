//! Checkpoint round trip of a world with frictional Hertz–Mindlin walls: the per-particle,
//! per-wall tangential histories are saved, and the resumed run is bit-identical.

use curvdem_lab::checkpoint;
use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;

#[test]
fn checkpoint_round_trip_keeps_wall_histories_and_resumes_bit_identically() {
    let p = Params {
        model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ),
        wall: WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: 80e9, poisson: 0.29 }, friction: 0.3 },
        local_damping: 0.0,
        normal_damping: 0.1,
        gravity: Vec3::new(0.0, 0.0, -9.81),
        ..Params::default()
    };
    let r = 1e-3;
    let mut w = World::new(p, Vec3::new(-0.01, -0.01, 0.0), Vec3::new(0.01, 0.01, 0.01)).unwrap();
    for (k, x) in [-3.0 * r, 0.0, 3.0 * r].into_iter().enumerate() {
        let mut s = ParticleSpec::sphere(r, Vec3::new(x, 0.0, r * 0.999), 2650.0).unwrap();
        s.velocity = Vec3::new(0.0, 0.02 * (k as f64 + 1.0), -0.01);
        s.angular_velocity = Vec3::new(5.0, 0.0, 1.0);
        w.add_particle(s).unwrap();
    }
    w.set_dt_fraction(0.3).unwrap();
    // checkpoint while a wall contact is loaded tangentially
    for _ in 0..1000 {
        w.step(1).unwrap();
        if w.wall_states().histories().iter().filter(|h| h.h.norm() > 0.0).count() == 3 {
            break;
        }
    }
    assert_eq!(w.wall_states().histories().len(), 18);
    assert!(w.wall_states().histories().iter().any(|h| h.h.norm() > 0.0), "some wall history is loaded");
    let text = checkpoint::to_json(&w).unwrap();
    let mut back = checkpoint::from_json(&text).unwrap();
    assert_eq!(back, w);
    assert_eq!(back.wall_states().histories(), w.wall_states().histories());
    w.step(300).unwrap();
    back.step(300).unwrap();
    assert_eq!(back, w, "resumed run differs");
}

/// A world with the paper's linear walls allocates no wall history, and round-trips.
#[test]
fn linear_wall_checkpoint_has_no_wall_history() {
    let mut w = World::new(Params::default(), Vec3::ZERO, Vec3::splat(0.01)).unwrap();
    w.add_particle(ParticleSpec::sphere(1e-3, Vec3::new(0.005, 0.005, 0.00099), 2650e6).unwrap()).unwrap();
    w.set_dt_fraction(0.5).unwrap();
    w.step(10).unwrap();
    assert!(w.wall_states().histories().is_empty());
    let back = checkpoint::from_json(&checkpoint::to_json(&w).unwrap()).unwrap();
    assert_eq!(back, w);
}
