//! Checkpoints and rolling resistance: the per-pair and per-wall rolling torques are saved and
//! the resumed run is bit-identical; without rolling resistance the checkpoint has no rolling
//! field at all (the format of before), and one written before the field existed reads back;
//! a corrupt rolling torque is refused on restore, naming the field.

use curvdem_lab::checkpoint;
use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, RollingResistance, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;

/// Three spheres on a frictional Hertz–Mindlin floor, two of them touching, spinning.
fn world(rolling: RollingResistance) -> World {
    let p = Params {
        model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ),
        wall: WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: 80e9, poisson: 0.29 }, friction: 0.3 },
        local_damping: 0.0,
        gravity: Vec3::new(0.0, 0.0, -9.81),
        rolling,
        ..Params::default()
    };
    let r = 1e-3;
    let mut w = World::new(p, Vec3::new(-0.01, -0.01, 0.0), Vec3::new(0.01, 0.01, 0.01)).unwrap();
    // near the static overlaps (≈ 2e-9 m on the floor), the last two approaching
    for (k, x) in [-3.0 * r, 0.0, 2.0 * r].into_iter().enumerate() {
        let mut s = ParticleSpec::sphere(r, Vec3::new(x, 0.0, r - 2e-9), 2650.0).unwrap();
        s.velocity = Vec3::new(if k == 2 { -0.01 } else { 0.0 }, 0.02 * (k as f64 + 1.0), 0.0);
        s.angular_velocity = Vec3::new(5.0 * (k as f64 - 1.0), 3.0, 1.0);
        w.add_particle(s).unwrap();
    }
    w.set_dt_fraction(0.3).unwrap();
    w
}

/// The world of [`world`] with rolling resistance, stepped until the pair's contact carries a
/// rolling torque.
fn loaded_world() -> World {
    let mut w = world(RollingResistance::Epsd2 { coefficient: 0.05 });
    for _ in 0..5000 {
        w.step(1).unwrap();
        if w.pair_states().iter().any(|s| s.law.rolling.norm() > 0.0) {
            break;
        }
    }
    w
}

#[test]
fn checkpoint_round_trip_keeps_rolling_torques_and_resumes_bit_identically() {
    let mut w = loaded_world();
    assert_eq!(w.wall_states().rolling_torques().len(), 18);
    assert!(w.wall_states().rolling_torques().iter().filter(|m| m.norm() > 0.0).count() == 3, "every floor contact carries a rolling torque");
    assert!(w.pair_states().iter().any(|s| s.law.rolling.norm() > 0.0), "the touching pair carries a rolling torque");
    let text = checkpoint::to_json(&w).unwrap();
    let mut back = checkpoint::from_json(&text).unwrap();
    assert_eq!(back, w);
    w.step(300).unwrap();
    back.step(300).unwrap();
    assert_eq!(back, w, "resumed run differs");
}

#[test]
fn without_rolling_resistance_the_checkpoint_has_no_rolling_field_and_old_ones_read_back() {
    let mut w = world(RollingResistance::None);
    w.step(200).unwrap();
    let text = checkpoint::to_json(&w).unwrap();
    assert!(!text.contains("rolling"), "a run without rolling resistance writes the format of before");
    let back = checkpoint::from_json(&text).unwrap();
    assert_eq!(back, w);
    assert_eq!(back.params().rolling, RollingResistance::None);
}

#[test]
fn corrupt_rolling_torques_are_refused_on_restore() {
    let w = loaded_world();
    let v: serde_json::Value = serde_json::from_str(&checkpoint::to_json(&w).unwrap()).unwrap();
    // (JSON cannot carry a non-finite torque: `null` is refused by the reader itself)
    let k = w.pair_states().iter().position(|s| s.law.rolling.norm() > 0.0).unwrap();
    let mut bad = v.clone();
    bad["hist"][k]["rolling"]["x"] = serde_json::Value::Null;
    assert!(checkpoint::from_json(&bad.to_string()).is_err());
    let mut bad = v.clone();
    bad["wall_rolling"].as_array_mut().unwrap().pop();
    let e = checkpoint::from_json(&bad.to_string()).unwrap_err().to_string();
    assert!(e.contains("wall_rolling"), "{e}");
    let mut bad = v;
    bad["params"]["rolling"]["Epsd2"]["coefficient"] = serde_json::json!(-1.0);
    let e = checkpoint::from_json(&bad.to_string()).unwrap_err().to_string();
    assert!(e.contains("rolling.coefficient"), "{e}");
}
