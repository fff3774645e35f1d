//! A capsule world saved and restored mid-run (its checkpoint validated by
//! `World::validate_restored`, through the shapes' capabilities) continues bit for bit; a
//! checkpoint whose capsule was edited to a negative radius is refused naming `shape`.

use curvdem_lab::checkpoint;
use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{Capsule, Shape};
use curvdem_kernels::{Quat, Vec3};

const R: f64 = 3e-4;

fn tumbling_capsules() -> World {
    let p = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), friction: 0.3, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-8.0 * R), Vec3::splat(8.0 * R)).unwrap();
    let cap = Shape::Capsule(Capsule::new(R, R).unwrap());
    for k in 0..6u32 {
        let t = k as f64;
        let centre = Vec3::new((k % 3) as f64 - 1.0, (k / 3) as f64 - 0.5, 0.0) * (4.1 * R);
        let q = Quat::from_axis_angle(Vec3::new(t.sin(), t.cos(), 0.5).try_normalize().unwrap(), 0.7 * t);
        let mut spec = ParticleSpec::at_rest(cap, centre, q, 2650e6).unwrap();
        spec.velocity = Vec3::new((2.3 * t).sin(), (3.1 * t).cos(), (0.7 * t).sin()) * 2e-2;
        spec.angular_velocity = Vec3::new((1.3 * t).cos(), (2.9 * t).sin(), (0.3 * t).cos()) * 30.0;
        w.add_particle(spec).unwrap();
    }
    w.set_dt_fraction(0.2).unwrap();
    w
}

#[test]
fn capsule_world_resumes_bit_for_bit() {
    let dir = std::env::temp_dir().join(format!("curvdem_capsule_resume_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("w.json");
    let mut straight = tumbling_capsules();
    let mut touched = 0;
    while straight.steps() < 4000 {
        touched += straight.step(100).unwrap().contact_steps;
    }
    assert!(touched > 0, "the capsules never touched");
    checkpoint::save(&straight, &path).unwrap();
    let mut restored = checkpoint::load(&path).unwrap();
    assert_eq!(straight, restored, "the restored world differs from the saved one");
    straight.step(2000).unwrap();
    restored.step(2000).unwrap();
    assert_eq!(straight, restored, "the runs diverged after the restore");

    let text = std::fs::read_to_string(&path).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    fn negate_radius(v: &mut serde_json::Value) -> bool {
        match v {
            serde_json::Value::Object(m) => {
                if let Some(c) = m.get_mut("Capsule") {
                    c["radius"] = serde_json::json!(-1.0);
                    return true;
                }
                m.values_mut().any(negate_radius)
            }
            serde_json::Value::Array(a) => a.iter_mut().any(negate_radius),
            _ => false,
        }
    }
    assert!(negate_radius(&mut v), "no capsule in the checkpoint");
    std::fs::write(&path, serde_json::to_string(&v).unwrap()).unwrap();
    let e = checkpoint::load(&path).unwrap_err().to_string();
    assert!(e.contains("shape") && e.contains("radius"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
