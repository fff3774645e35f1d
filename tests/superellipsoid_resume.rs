//! A superellipsoid world saved and restored mid-run continues bit for bit: the pair states
//! (tangential history, the warm start's two normals and gap, the separation certificate)
//! and the particles' motion totals are part of the checkpoint.
//!
//! Catches: a checkpoint that drops `World::motion` (tried: the restored world already differs
//! from the saved one; had the comparison been skipped, the restored run would solve pairs the
//! straight run skipped), or a `PairState`/`WarmStart` field left out of the serialisation.

use curvdem_lab::checkpoint;
use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::{Quat, Vec3};

const R: f64 = 3e-4;

fn tumbling_grains() -> World {
    let p = Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), friction: 0.3, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-6.0 * R), Vec3::splat(6.0 * R)).unwrap();
    let s = Superellipsoid::paper_family(R, 1.5, 0.6).unwrap();
    let (across, along) = (1.9 * s.bounding_radius(), 2.1 * s.bounding_radius());
    let mut k = 0u32;
    for a in -1..=1 {
        for b in -1..=1 {
            for c in 0..=1 {
                k += 1;
                let t = k as f64;
                let centre = Vec3::new(a as f64 * across, b as f64 * across, (c as f64 - 0.5) * along);
                let mut spec = ParticleSpec::superellipsoid(s, centre, Quat::IDENTITY, PAPER_DENSITY).unwrap();
                spec.velocity = Vec3::new((2.3 * t).sin(), (3.1 * t).cos(), (0.7 * t).sin()) * 1e-2;
                spec.angular_velocity = Vec3::new((1.3 * t).cos(), (2.9 * t).sin(), (0.3 * t).cos()) * 30.0;
                w.add_particle(spec).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    w
}

#[test]
fn superellipsoid_world_resumes_bit_for_bit() {
    let dir = std::env::temp_dir().join(format!("curvdem_se_resume_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("w.json");
    let mut straight = tumbling_grains();
    // save at the first step (past 200) whose pair states hold both kinds of new state
    let holds = |w: &World| {
        let certified = w.pair_states().iter().filter(|p| p.clear_until > 0.0).count();
        let extrapolating = w.pair_states().iter().filter(|p| p.warm.previous_body_i != Vec3::ZERO).count();
        (certified, extrapolating)
    };
    straight.step(200).unwrap();
    while straight.steps() < 20_000 && { let (c, e) = holds(&straight); c == 0 || e == 0 } {
        straight.step(1).unwrap();
    }
    checkpoint::save(&straight, &path).unwrap();
    let mut restored = checkpoint::load(&path).unwrap();
    assert_eq!(straight, restored, "the restored world differs from the saved one");
    let (certified, extrapolating) = holds(&straight);
    straight.step(600).unwrap();
    restored.step(600).unwrap();
    assert_eq!(straight, restored, "the runs diverged after the restore");
    eprintln!("at the save (step {}): {certified} certified pairs, {extrapolating} pairs with two normals", straight.steps() - 600);
    assert!(certified > 0 && extrapolating > 0, "the save held no certificate ({certified}) or no extrapolating warm start ({extrapolating})");
    std::fs::remove_dir_all(&dir).ok();
}

/// A checkpoint whose pair states hold separation certificates but which lacks the motion
/// totals they bound (an edited or truncated file) is refused on load, naming the field;
/// read as zeros, the certificates would skip pairs that touch.
#[test]
fn certificates_without_motion_totals_are_refused() {
    let dir = std::env::temp_dir().join(format!("curvdem_se_motion_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("w.json");
    let mut w = tumbling_grains();
    w.step(200).unwrap();
    while w.pair_states().iter().all(|p| p.clear_until == 0.0) {
        w.step(1).unwrap();
    }
    checkpoint::save(&w, &path).unwrap();
    fn clear_motion(v: &mut serde_json::Value) -> bool {
        match v {
            serde_json::Value::Object(m) => {
                if let Some(x) = m.get_mut("motion") {
                    *x = serde_json::Value::Array(vec![]);
                    return true;
                }
                m.values_mut().any(clear_motion)
            }
            _ => false,
        }
    }
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!(clear_motion(&mut v), "no motion field in the checkpoint");
    std::fs::write(&path, serde_json::to_string(&v).unwrap()).unwrap();
    let e = checkpoint::load(&path).unwrap_err().to_string();
    assert!(e.contains("clear_until"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
