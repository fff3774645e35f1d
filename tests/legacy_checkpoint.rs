//! Checkpoints written before the contacts' state moved into the law (`law::ContactState`,
//! `law::WallStates`) read back unchanged: `reference/checkpoints/*.json` were written by the
//! loop at commit d2f0013 (eight mixed spheres and superellipsoids, Hertz–Mindlin with
//! displacement history and normal damping, Hertz–Mindlin walls under the stress servo; with
//! and without rolling resistance, with frictional and smooth walls), at step 150 and 100
//! steps later. Each must load and write back the same text, and equal the world the current
//! loop reaches from the same scene, and resume to the later state, within
//! `tol::LEGACY_STATE_REL`: the loop after d2f0013 evaluates superellipsoid support points with
//! its own exp2/log2 and paired powers, which moves their contacts at round-off, and the HM loop
//! takes superellipsoid pair curvatures from the contact solver's tensors (the format and
//! the state's fields are what these fixtures pin; the loop's own bits are pinned by
//! `kernels/tests/dem_step_golden.rs`).

use curvdem_lab::checkpoint;
use curvdem_kernels::dem::{ParticleSpec, Params, WallControl, World, PAPER_DENSITY};
use curvdem_kernels::law::{ContactLaw, RollingResistance, TangentialHistory, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::tol::LEGACY_STATE_REL;
use curvdem_kernels::{Quat, Vec3};

/// The largest difference between two worlds of the same particles: positions relative to the
/// largest bounding radius, velocities and angular velocities relative to their largest
/// magnitudes in `b`, and orientations; also the step counts, contact counts and wall positions.
fn state_difference(a: &World, b: &World) -> f64 {
    assert_eq!((a.len(), a.steps(), a.contacts().len(), a.wall_contacts().len()), (b.len(), b.steps(), b.contacts().len(), b.wall_contacts().len()), "same particles, steps and contacts");
    let r = b.bounding_radii().iter().fold(0.0f64, |m, &x| m.max(x));
    let vmax = b.velocities().iter().fold(0.0f64, |m, v| m.max(v.norm())).max(f64::MIN_POSITIVE);
    let wmax = b.angular_velocities().iter().fold(0.0f64, |m, v| m.max(v.norm())).max(f64::MIN_POSITIVE);
    let mut d = 0.0f64;
    for i in 0..a.len() {
        d = d.max((a.positions()[i] - b.positions()[i]).norm() / r);
        d = d.max((a.velocities()[i] - b.velocities()[i]).norm() / vmax);
        d = d.max((a.angular_velocities()[i] - b.angular_velocities()[i]).norm() / wmax);
        let (qa, qb) = (a.orientations()[i], b.orientations()[i]);
        d = d.max(((qa.w - qb.w).powi(2) + (qa.x - qb.x).powi(2) + (qa.y - qb.y).powi(2) + (qa.z - qb.z).powi(2)).sqrt());
    }
    for k in 0..6 { d = d.max((a.walls()[k].plane.offset - b.walls()[k].plane.offset).abs() / r); }
    d
}

/// A deterministic low-discrepancy number in [0, 1).
fn weyl(k: usize, a: f64) -> f64 { (k as f64 * a).fract() }

/// The scene of the fixtures (the generator's, unchanged).
fn mixed(rolling: RollingResistance, mu_w: f64) -> World {
    let q = ElasticMaterial::QUARTZ;
    let p = Params { model: ContactLaw::hertz_mindlin(q), wall: WallLaw::HertzMindlin { wall: q, friction: mu_w }, normal_damping: 0.05, history: TangentialHistory::Displacement, rolling, ..Params::default() };
    let r0 = 1e-3;
    let m = 2;
    let pitch = 2.05 * r0;
    let l = pitch * m as f64;
    let mut w = World::new(p, Vec3::ZERO, Vec3::splat(l)).unwrap();
    let mut k = 0;
    for i in 0..m { for j in 0..m { for l in 0..m {
        let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, l as f64 + 0.5) * pitch
            + Vec3::new(weyl(k, 0.618_033_988_7) - 0.5, weyl(k, 0.414_213_562_3) - 0.5, weyl(k, 0.732_050_807_5) - 0.5) * (0.04 * r0);
        let mut spec = if k % 3 == 0 {
            ParticleSpec::sphere(r0 * (0.95 + 0.05 * weyl(k, 0.236_067_977_5)), c, PAPER_DENSITY).unwrap()
        } else {
            let eps = 0.6 + 0.8 * weyl(k, 0.302_775_637_7);
            let s = Superellipsoid::new(r0, 0.96 * r0, 0.93 * r0, eps, 1.0 + 0.3 * (eps - 1.0)).unwrap();
            let q = Quat { w: 1.0, x: 0.2 * (weyl(k, 0.162_277_660_2) - 0.5), y: 0.2 * (weyl(k, 0.605_551_275_5) - 0.5), z: 0.2 * (weyl(k, 0.872_983_346_2) - 0.5) }.try_normalize().unwrap();
            ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()
        };
        spec.angular_velocity = Vec3::new(weyl(k, 0.3) - 0.5, weyl(k, 0.7) - 0.5, weyl(k, 0.9) - 0.5) * 20.0;
        w.add_particle(spec).unwrap();
        k += 1;
    }}}
    w.affine_scale(Vec3::splat(0.97)).unwrap();
    w.set_dt_fraction(0.4).unwrap();
    for k in 0..6 { w.set_wall_control(k, WallControl::Stress(2e5)).unwrap(); }
    w
}

fn fixture(name: &str) -> String {
    std::fs::read_to_string(format!("{}/reference/checkpoints/{name}.json", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn check(name: &str, rolling: RollingResistance, mu_w: f64) {
    let text = fixture(name);
    let mut back = checkpoint::from_json(&text).unwrap();
    assert_eq!(checkpoint::to_json(&back).unwrap(), text, "{name}: written back in another format");
    let mut w = mixed(rolling, mu_w);
    w.step(150).unwrap();
    let d0 = state_difference(&w, &back);
    assert!(d0 <= LEGACY_STATE_REL, "{name}: the current loop reaches another state (difference {d0:e})");
    back.step(100).unwrap();
    let later = checkpoint::from_json(&fixture(&format!("{name}.after100"))).unwrap();
    let d1 = state_difference(&back, &later);
    assert!(d1 <= LEGACY_STATE_REL, "{name}: the resumed run differs from the one of the old loop (difference {d1:e})");
    eprintln!("{name}: state difference from the old loop {d0:e} at step 150, {d1:e} 100 steps after the resume");
    assert!(!back.contacts().is_empty() && !back.wall_contacts().is_empty(), "{name}: contacts active");
}

#[test]
fn legacy_checkpoint_without_rolling_resistance() {
    let text = fixture("mixed_hm_walls");
    assert!(!text.contains("rolling"));
    check("mixed_hm_walls", RollingResistance::None, 0.4);
}

#[test]
fn legacy_checkpoint_with_rolling_resistance_and_frictional_walls() {
    check("mixed_hm_walls_rolling", RollingResistance::Epsd2 { coefficient: 0.1 }, 0.4);
    let w = checkpoint::from_json(&fixture("mixed_hm_walls_rolling")).unwrap();
    assert!(w.pair_states().iter().any(|s| s.law.rolling != Vec3::ZERO), "a pair carries a rolling torque");
    assert!(w.wall_states().rolling_torques().iter().any(|m| *m != Vec3::ZERO));
    assert!(w.wall_states().histories().iter().any(|h| h.h != Vec3::ZERO));
}

#[test]
fn legacy_checkpoint_with_rolling_resistance_and_smooth_walls() {
    check("mixed_smooth_walls_rolling", RollingResistance::Epsd2 { coefficient: 0.1 }, 0.0);
    let w = checkpoint::from_json(&fixture("mixed_smooth_walls_rolling")).unwrap();
    assert!(w.wall_states().histories().is_empty(), "no wall history without wall friction");
    assert_eq!(w.wall_states().rolling_torques().len(), 48);
}
