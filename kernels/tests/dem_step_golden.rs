//! The DEM step is unchanged bit for bit by restructuring: four small scenes (spheres and
//! superellipsoids, HM and LS, linear and frictional Hertz–Mindlin walls, viscous damping,
//! stress servo, strain-rate and velocity walls) are stepped and their whole state folded into
//! a 64-bit FNV-1a digest of the raw bits, compared with the digest recorded from the loop
//! before the contact law was factored out of the step (commit 9041679).
//!
//! Every step's state and contact records enter the digest, so a change of one bit in any
//! force, stiffness or position at any step changes it. A second digest folds what the step
//! carries to the next and that the first does not see: every listed pair's state (laws'
//! state, warm start, separation certificate) and every particle–wall slot's state
//! (`STATE_GOLDEN`, recorded from the loop before the sphere fast path, commit 5dbfcbe).

mod common;

use curvdem_kernels::dem::{ParticleSpec, Params, WallControl, World, PAPER_DENSITY};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::law::{RollingResistance, TangentialHistory};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// FNV-1a over 64-bit words.
struct Digest(u64);
impl Digest {
    fn new() -> Self { Digest(0xcbf2_9ce4_8422_2325) }
    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn f(&mut self, x: f64) { self.word(x.to_bits()) }
    fn v(&mut self, v: Vec3) { self.f(v.x); self.f(v.y); self.f(v.z) }
}

fn digest(w: &World) -> u64 {
    let mut d = Digest::new();
    for i in 0..w.len() {
        d.v(w.positions()[i]);
        d.v(w.velocities()[i]);
        d.v(w.angular_velocities()[i]);
        let q = w.orientations()[i];
        d.f(q.w); d.f(q.x); d.f(q.y); d.f(q.z);
    }
    for wall in w.walls() {
        d.f(wall.plane.offset);
        d.f(wall.force);
        d.f(wall.velocity);
    }
    for c in w.contacts() {
        d.word(((c.i as u64) << 32) | c.j as u64);
        d.f(c.delta); d.f(c.fn_); d.v(c.fs); d.f(c.kn_secant); d.f(c.ks);
    }
    for c in w.wall_contacts() {
        d.word(((c.particle as u64) << 8) | c.wall as u64);
        d.f(c.fn_); d.f(c.fn_elastic); d.v(c.fs); d.f(c.kn_secant); d.f(c.ks);
    }
    d.f(w.elastic_energy());
    d.f(w.kinetic_energy());
    d.word(w.steps());
    d.0
}

/// The digest of what the step carries over: each listed pair and its state, each wall slot's
/// tangential history and rolling torque.
fn state_digest(w: &World) -> u64 {
    let mut d = Digest::new();
    for (p, s) in w.neighbour_list().pairs.iter().zip(w.pair_states()) {
        d.word(((p[0] as u64) << 32) | p[1] as u64);
        d.v(s.law.hist.h);
        d.word(s.law.hist.sliding as u64);
        d.v(s.law.rolling);
        d.v(s.warm.normal_body_i);
        d.word(s.warm.valid as u64);
        d.v(s.warm.previous_body_i);
        d.f(s.warm.gap);
        d.f(s.clear_until);
    }
    for h in w.wall_states().histories() {
        d.v(h.h);
        d.word(h.sliding as u64);
    }
    for m in w.wall_states().rolling_torques() {
        d.v(*m);
    }
    d.0
}

/// A deterministic low-discrepancy number in [0, 1) (no RNG needed).
fn weyl(k: usize, a: f64) -> f64 { (k as f64 * a).fract() }

/// `m³` bodies on a grid of pitch `2.05 r0`, slightly jittered and turned, so that a short
/// compression brings them into contact; `sphere(k)` chooses a sphere for body `k`.
fn scene(params: Params, m: usize, sphere: impl Fn(usize) -> bool) -> World {
    let r0 = 1e-3;
    let pitch = 2.05 * r0;
    let l = pitch * m as f64;
    let mut w = World::new(params, Vec3::ZERO, Vec3::splat(l)).unwrap();
    let mut k = 0;
    for i in 0..m {
        for j in 0..m {
            for l in 0..m {
                let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, l as f64 + 0.5) * pitch
                    + Vec3::new(weyl(k, 0.618_033_988_7) - 0.5, weyl(k, 0.414_213_562_3) - 0.5, weyl(k, 0.732_050_807_5) - 0.5) * (0.04 * r0);
                let spec = if sphere(k) {
                    ParticleSpec::sphere(r0 * (0.95 + 0.05 * weyl(k, 0.236_067_977_5)), c, PAPER_DENSITY).unwrap()
                } else {
                    let eps = 0.6 + 0.8 * weyl(k, 0.302_775_637_7);
                    let s = Superellipsoid::new(r0, 0.96 * r0, 0.93 * r0, eps, 1.0 + 0.3 * (eps - 1.0)).unwrap();
                    let q = Quat { w: 1.0, x: 0.2 * (weyl(k, 0.162_277_660_2) - 0.5), y: 0.2 * (weyl(k, 0.605_551_275_5) - 0.5), z: 0.2 * (weyl(k, 0.872_983_346_2) - 0.5) }.try_normalize().unwrap();
                    ParticleSpec::superellipsoid(s, c, q, PAPER_DENSITY).unwrap()
                };
                w.add_particle(spec).unwrap();
                k += 1;
            }
        }
    }
    w
}

/// Scales the box by `squeeze` per axis, then steps `n` times with the walls' controls; the
/// digest of every step's state and contacts folded into one, and that of every step's
/// carried state ([`state_digest`]).
fn run(name: &str, mut w: World, squeeze: f64, controls: [WallControl; 6], n: u64) -> (u64, u64) {
    w.affine_scale(Vec3::splat(squeeze)).unwrap();
    w.set_dt_fraction(0.4).unwrap();
    for (k, c) in controls.into_iter().enumerate() {
        w.set_wall_control(k, c).unwrap();
    }
    let (mut d, mut ds, mut pc, mut wc) = (Digest::new(), Digest::new(), 0, 0);
    for _ in 0..n {
        w.step(1).unwrap();
        d.word(digest(&w));
        ds.word(state_digest(&w));
        pc += w.contacts().len();
        wc += w.wall_contacts().len();
    }
    // the scene exercises what it names: particle and wall contacts are active
    assert!(pc >= 300 && wc >= 300, "{pc} particle and {wc} wall contact-steps");
    dump(name, &w);
    (d.0, ds.0)
}

/// With `CURVDEM_GOLDEN_DUMP=DIR`, writes the final state of scene `name` to `DIR/name.csv`
/// (`kind,index,values…`: positions, velocities, angular velocities, orientations, contacts with their normal force
/// and secant stiffness), so that two builds' scenes can be compared number by number when a
/// digest is re-recorded.
fn dump(name: &str, w: &World) {
    let Ok(dir) = std::env::var("CURVDEM_GOLDEN_DUMP") else { return };
    let mut s = String::new();
    for i in 0..w.len() {
        let (p, v, o, q) = (w.positions()[i], w.velocities()[i], w.angular_velocities()[i], w.orientations()[i]);
        s += &format!("pos,{i},{:e},{:e},{:e}\nvel,{i},{:e},{:e},{:e}\nomega,{i},{:e},{:e},{:e}\nquat,{i},{:e},{:e},{:e},{:e}\n", p.x, p.y, p.z, v.x, v.y, v.z, o.x, o.y, o.z, q.w, q.x, q.y, q.z);
    }
    for c in w.contacts() {
        s += &format!("contact,{}-{},{:e},{:e},{:e}\n", c.i, c.j, c.delta, c.fn_, c.kn_secant);
    }
    for c in w.wall_contacts() {
        s += &format!("wall,{}-{},{:e},{:e}\n", c.particle, c.wall, c.fn_, c.kn_secant);
    }
    std::fs::write(format!("{dir}/{name}.csv"), s).unwrap();
}

/// The box scale of the superellipsoid scenes (smaller bodies than the spheres').
const SQUEEZE: f64 = 0.965;

const QUARTZ: ElasticMaterial = ElasticMaterial::QUARTZ;

fn hm_wall(friction: f64) -> WallLaw { WallLaw::HertzMindlin { wall: QUARTZ, friction } }

#[test]
fn spheres_hm_frictional_walls_servo() {
    let p = Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.3), normal_damping: 0.1, history: TangentialHistory::Displacement, ..Params::default() };
    let w = scene(p, 3, |_| true);
    let (d, ds) = run("spheres", w, 0.985, [WallControl::Stress(1e5); 6], 300);
    assert_eq!(d, GOLDEN[0], "digest {d:#018x}");
    assert_eq!(ds, STATE_GOLDEN[0], "state digest {ds:#018x}");
}

#[test]
fn superellipsoids_hm_linear_walls_strain_rate() {
    let p = Params { model: ContactLaw::hertz_mindlin(QUARTZ), ..Params::default() };
    let w = scene(p, 3, |_| false);
    let mut c = [WallControl::Stress(1e5); 6];
    c[4] = WallControl::StrainRate(0.5);
    c[5] = WallControl::StrainRate(0.5);
    let (d, ds) = run("super_hm", w, SQUEEZE, c, 200);
    assert_eq!(d, GOLDEN[1], "digest {d:#018x}");
    assert_eq!(ds, STATE_GOLDEN[1], "state digest {ds:#018x}");
}

#[test]
fn superellipsoids_ls_damped_walls_velocity() {
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), normal_damping: 0.2, wall_normal_damping: Some(0.05), ..Params::default() };
    let w = scene(p, 3, |_| false);
    let mut c = [WallControl::Fixed; 6];
    c[5] = WallControl::Velocity(1e-3);
    let (d, ds) = run("super_ls", w, SQUEEZE, c, 200);
    assert_eq!(d, GOLDEN[2], "digest {d:#018x}");
    assert_eq!(ds, STATE_GOLDEN[2], "state digest {ds:#018x}");
}

#[test]
fn mixed_hm_frictional_hm_walls() {
    let p = Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.5), normal_damping: 0.05, ..Params::default() };
    let w = scene(p, 3, |k| k % 3 == 0);
    let (d, ds) = run("mixed_hm", w, SQUEEZE, [WallControl::Stress(2e5); 6], 200);
    assert_eq!(d, GOLDEN[3], "digest {d:#018x}");
    assert_eq!(ds, STATE_GOLDEN[3], "state digest {ds:#018x}");
}

/// Spheres with EPSD2 rolling resistance against frictional Hertz–Mindlin walls (the walls'
/// rolling torques carried from step to step).
#[test]
fn spheres_hm_rolling_frictional_walls() {
    let p = Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.4), rolling: RollingResistance::Epsd2 { coefficient: 0.1 }, ..Params::default() };
    let w = scene(p, 3, |_| true);
    let (_, ds) = run("spheres_rolling", w, 0.985, [WallControl::Stress(1e5); 6], 300);
    assert_eq!(ds, STATE_GOLDEN[4], "state digest {ds:#018x}");
}

/// The digest of the kept contacts of kinematic reuse (`World::reuse_states`), every field the
/// next step reads or a checkpoint holds (all but the `factors` cache).
fn reuse_digest(w: &World) -> u64 {
    let mut d = Digest::new();
    for r in w.reuse_states() {
        d.v(r.point_i);
        d.v(r.point_j);
        d.v(r.centre_j);
        d.f(r.turn_j.w); d.f(r.turn_j.x); d.f(r.turn_j.y); d.f(r.turn_j.z);
        let c = &r.curvatures;
        d.f(c.rho1_i); d.f(c.rho2_i); d.f(c.rho1_j); d.f(c.rho2_j); d.f(c.omega);
        d.f(r.shift);
        d.f(r.turn);
    }
    d.word(w.reuse_states().len() as u64);
    d.0
}

/// Superellipsoids and spheres (HM) with kinematic contact reuse at the largest angle: 4³ bodies
/// pressed into each other by ~1e-4 semi-axes on a grid (as in `dem_contact_reuse.rs`); in the
/// lower two layers every other column of spheres of 0.93 r0 (in contact along z with each
/// other and with the superellipsoids above, apart across the layer), the top wall moving down
/// slowly.
fn pressed_mixed() -> World {
    use curvdem_kernels::geom::SolverSettings;
    let solver = SolverSettings { reuse_angle: SolverSettings::REUSE_ANGLE_MAX, ..SolverSettings::DEFAULT };
    let params = Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.3), solver, ..Params::default() };
    let r0 = 1e-3;
    common::pressed_grid(params, r0, |i, j, l| sphere_at(i, j, l).then_some(0.93 * r0))
}

/// Body `(i, j, l)` of [`pressed_mixed`]'s grid is a sphere.
fn sphere_at(i: usize, j: usize, l: usize) -> bool { l < 2 && (i + j) % 2 == 0 }

/// [`pressed_mixed`] over 600 steps: the step digest, the carried pair states and the kept
/// contacts of every step are folded. The scene reuses contacts (asserted), and its sphere
/// pairs take their paths with reuse on.
#[test]
fn mixed_hm_contact_reuse() {
    let mut w = pressed_mixed();
    let (mut d, mut ds, mut dr, mut reused, mut pc, mut sphere_contacts) = (Digest::new(), Digest::new(), Digest::new(), 0, 0, 0);
    for _ in 0..600 {
        reused += w.step(1).unwrap().reused;
        pc += w.contacts().len();
        let sphere = |b: u32| matches!(w.shapes()[b as usize], Shape::Sphere { .. });
        sphere_contacts += w.contacts().iter().filter(|c| sphere(c.i) && sphere(c.j)).count();
        d.word(digest(&w));
        ds.word(state_digest(&w));
        dr.word(reuse_digest(&w));
    }
    assert!(reused >= 1000 && pc >= 10_000, "{reused} contacts reused, {pc} contact-steps");
    assert!(sphere_contacts >= 1000, "{sphere_contacts} sphere–sphere contact-steps");
    let (d, ds, dr) = (d.0, ds.0, dr.0);
    assert_eq!([d, ds, dr], REUSE_GOLDEN, "digests {d:#018x} {ds:#018x} {dr:#018x}; {reused} reused, {pc} contact-steps");
}

/// After every step, a kept contact (`shift > 0`) is only at a listed pair of two
/// superellipsoids that is in contact at that step: the pair loop writes every pair's entry
/// of the kept contacts (the buffer it writes is two steps old, and after a list rebuild
/// its entries are other pairs'). [`pressed_mixed`] is pressed for 300 steps, then expanded
/// by 10 % at once (every contact opens, the list is rebuilt and shortened) and pressed again.
#[test]
fn kept_contacts_only_at_touching_superellipsoid_pairs() {
    let mut w = pressed_mixed();
    let mut lists = Vec::new();
    let mut kept_total = 0;
    for step in 0..400 {
        if step == 300 {
            w.affine_scale(Vec3::splat(1.1)).unwrap();
        }
        w.step(1).unwrap();
        lists.push(w.neighbour_list().pairs.len());
        let touching: std::collections::HashSet<(u32, u32)> = w.contacts().iter().map(|c| (c.i, c.j)).collect();
        for (p, r) in w.neighbour_list().pairs.iter().zip(w.reuse_states()) {
            if r.shift > 0.0 {
                kept_total += 1;
                let sphere = |b: u32| matches!(w.shapes()[b as usize], Shape::Sphere { .. });
                assert!(!sphere(p[0]) && !sphere(p[1]), "step {step}: a kept contact at pair {p:?}, with a sphere");
                assert!(touching.contains(&(p[0], p[1])), "step {step}: a kept contact at pair {p:?}, which is apart");
            }
        }
    }
    // the scene does what the check needs: contacts kept, a shorter list after the expansion
    assert!(kept_total >= 10_000, "{kept_total} kept contact-steps");
    assert!(lists[301] < lists[299], "list lengths {} then {}", lists[299], lists[301]);
}

/// [`mixed_hm_contact_reuse`]'s digests (step, carried pair states, kept contacts), recorded
/// from the loop at commit acf8fa9, before the per-step fills of the pair-state and
/// kept-contact buffers were dropped (every pair's entry written in the pair loop instead).
const REUSE_GOLDEN: [u64; 3] = [0x411c_cc6e_11d0_571c, 0x4f30_6ab5_8154_e0c7, 0xc97b_53b5_a420_49a9];

/// Scenes 0 and 4 recorded from the loop at commit 5dbfcbe (before the sphere fast path and the
/// wall states written per contact; 4 is the rolling scene); the superellipsoid scenes 1–3
/// re-recorded with the rotation sines and contact angle of [`GOLDEN`]'s note (the same change,
/// measured there), their step digests [`GOLDEN`] matching at the same time.
const STATE_GOLDEN: [u64; 5] = [0x9049_7500_6492_85b8, 0x7ad8_17c6_2b4a_9a30, 0x62c9_a0f9_a76a_4b19, 0xf4ca_de37_a486_7240, 0x3503_dcd0_65cc_426e];

/// Recorded from the loop at commit 9041679; the three scenes with superellipsoids re-recorded
/// when the contact solve's arithmetic was deliberately changed (the crate's own `exp2`/`log2`
/// in the support map, squared step-length tests, one-division normalisations: issue 14).
/// Against the previous loop, after the full runs: positions within 9.2e-17 m (9.2e-14 of the
/// particle radius), normal forces within 1.3e-11 of the largest, the same contact sets.
/// The two Hertz–Mindlin scenes with superellipsoid pairs (1 and 3) re-recorded when the
/// loop took the pair curvatures from the contact solver's tensors
/// (`geom::contact_and_curvatures`, per contact within `tol::SOLVER_CURVATURE_REL`): after
/// the full runs, positions within 4.1e-9 m (4.1e-6 of the radius) and 3.3e-9 m, normal
/// forces within 5.0e-4 and 6.8e-5 of the largest, secant stiffnesses within 8.1e-4 and
/// 2.3e-5 (relative), the same contact sets; the LS scene (2) and the spheres (0) unchanged.
/// The three superellipsoid scenes (1–3) re-recorded when the rotation step took its sines
/// and cosines from the crate's small-angle polynomials (`math::sin_cos_half`, one evaluation
/// per sub-rotation) and the contact angle ω the crate's own `atan2`
/// (`math::atan2_first_quadrant`): against the previous loop, after the full runs
/// (`CURVDEM_GOLDEN_DUMP`), the same contact sets; scene 1 positions within 2.8e-17 m
/// (2.8e-14 r0), normal forces 3.6e-14 of the largest, secant stiffnesses 2.1e-13; scene 3
/// 3.5e-17 m, 5.5e-13, 2.2e-12; scene 2 (LS) bit-identical at the end (its digest, which folds
/// every step, differs); the spheres (0) unchanged.
const GOLDEN: [u64; 4] = [0x7694_9937_87c9_d0cc, 0x1e2c_9929_cda8_a9ea, 0x5d80_5dfb_58ff_a66a, 0x5896_a7b9_305a_5ff3];

/// A call of `n` steps leaves what `n` calls of one step leave (the records are written on a
/// call's last step only, the step they show): state, walls, energies and records by
/// [`digest`], the carried state by [`state_digest`], for the frictional sphere scene and the
/// mixed one, in calls of 37 and 1, 50, 13. Caught: records written on the call's first step
/// (stale by the rest of the call), or on no step.
#[test]
fn a_call_of_many_steps_records_its_last_step() {
    let scenes = [
        (Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.3), history: TangentialHistory::Displacement, ..Params::default() }, (|_| true) as fn(usize) -> bool),
        (Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.5), ..Params::default() }, (|k| k % 3 == 0) as fn(usize) -> bool),
    ];
    for (p, sphere) in scenes {
        let mut single = scene(p, 3, sphere);
        single.affine_scale(Vec3::splat(SQUEEZE)).unwrap();
        single.set_dt_fraction(0.4).unwrap();
        let mut calls = single.clone();
        for n in [37, 1, 50, 13] {
            for _ in 0..n {
                single.step(1).unwrap();
            }
            calls.step(n).unwrap();
            assert!(!calls.contacts().is_empty() && !calls.wall_contacts().is_empty(), "{} particle, {} wall contacts", calls.contacts().len(), calls.wall_contacts().len());
            assert_eq!(digest(&calls), digest(&single), "after a call of {n} steps");
            assert_eq!(state_digest(&calls), state_digest(&single));
        }
    }
}

/// A sphere pair's carried state holds the law's part only: after every step, each listed
/// sphere–sphere pair has no warm start and certificate 0 (the pair loop of a world of spheres
/// only writes only the law's part, on that invariant), in the frictional sphere scene and the
/// mixed one, whose rebuilt lists put sphere pairs at entries that held other pairs' states.
/// Caught: the law's part alone written in a mixed world too (a stale superellipsoid pair's
/// warm start left at a sphere pair's entry).
#[test]
fn sphere_pairs_carry_the_law_only() {
    let scenes = [
        (Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.3), ..Params::default() }, (|_| true) as fn(usize) -> bool),
        (Params { model: ContactLaw::hertz_mindlin(QUARTZ), wall: hm_wall(0.5), ..Params::default() }, (|k| k % 2 == 0) as fn(usize) -> bool),
    ];
    for (p, sphere) in scenes {
        let mut w = scene(p, 4, sphere);
        w.affine_scale(Vec3::splat(SQUEEZE)).unwrap();
        w.set_dt_fraction(0.4).unwrap();
        for k in 0..6 {
            w.set_wall_control(k, WallControl::Stress(2e5)).unwrap();
        }
        // stirred: random velocities that move a particle ~1.5 r0 over the run, so that the
        // list is rebuilt several times
        let speed = 1.5e-3 / (300.0 * w.dt());
        for i in 0..w.len() {
            let v = Vec3::new(weyl(i, 0.318_309_886_2) - 0.5, weyl(i, 0.577_215_664_9) - 0.5, weyl(i, 0.693_147_180_6) - 0.5) * speed;
            w.set_velocity(i, v, Vec3::ZERO).unwrap();
        }
        let (mut sphere_pairs, mut changed) = (0, 0);
        let (builds, mut pairs) = (w.neighbour_list().builds, w.neighbour_list().pairs.clone());
        for _ in 0..300 {
            w.step(1).unwrap();
            let shapes = w.shapes();
            for (pr, s) in w.neighbour_list().pairs.iter().zip(w.pair_states()) {
                if shapes[pr[0] as usize].as_sphere().is_some() && shapes[pr[1] as usize].as_sphere().is_some() {
                    assert_eq!((s.warm, s.clear_until), (Default::default(), 0.0), "sphere pair {pr:?} at step {}", w.steps());
                    sphere_pairs += 1;
                }
            }
            changed += (w.neighbour_list().pairs != pairs) as u32;
            pairs.clone_from(&w.neighbour_list().pairs);
        }
        let rebuilt = w.neighbour_list().builds - builds;
        let mixed = w.shapes().iter().any(|s| s.as_sphere().is_none());
        assert!(sphere_pairs > 1000 && rebuilt >= 3 && (changed >= 2 || !mixed), "{sphere_pairs} sphere pair-steps, {rebuilt} rebuilds, {changed} of them changing the list");
    }
}

/// A restored sphere pair with a warm start or a certificate (an edited file: the step never
/// sets them, and a world of spheres only would carry them in one of its two buffers only) is
/// refused, naming the field and the pair's entry.
#[cfg(feature = "serde")]
#[test]
fn a_restored_sphere_pair_with_a_warm_start_is_refused() {
    let mut w = scene(Params { model: ContactLaw::hertz_mindlin(QUARTZ), ..Params::default() }, 3, |_| true);
    w.affine_scale(Vec3::splat(SQUEEZE)).unwrap();
    w.set_dt_fraction(0.4).unwrap();
    w.step(5).unwrap();
    let saved = serde_json::to_value(&w).unwrap();
    let restore = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v = saved.clone();
        edit(&mut v["hist"][2]);
        serde_json::from_value::<World>(v).unwrap().validate_restored().map_err(|e| (e.field, e.index, e.to_string()))
    };
    assert!(restore(&|_| {}).is_ok());
    let e = restore(&|h| h["warm"]["valid"] = true.into()).unwrap_err();
    assert!(e.0 == "hist" && e.1 == Some(2) && e.2.contains("warm"), "{e:?}");
    let e = restore(&|h| h["clear_until"] = 1e-6.into()).unwrap_err();
    assert!(e.0 == "hist" && e.1 == Some(2) && e.2.contains("clear_until"), "{e:?}");
}
