//! A simple-cubic lattice of equal spheres compressed isotropically by the six servo walls,
//! against the lattice's analytic stress–strain law: with the column force `F` (wall force /
//! n²), the box edge is `L = (n − 1)(2R − δ(F)) + 2R − 2F/Kw`, where `δ(F)` is Hertz's
//! `δ = (3F / (4 E* √R*))^{2/3}` with `1/E* = 2(1 − ν²)/E`, `E = 2G(1 + ν)`, `R* = R/2` (HM;
//! Johnson 1985 eq. 4.22, a route independent of the paper's eq. 3) or `δ = F/kn` (LS).

use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::measure;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::Vec3;

/// Servo equilibrium: wall stress within this relative distance of its target.
const SERVO_REL: f64 = 1e-6;
/// Box edge vs the analytic lattice law, relative to the compression L0 − L: limited by how
/// close to static equilibrium the damped run gets (measured: HM 1.2e-9 at 100 kPa, 8e-13 at
/// 1 MPa; LS2 4.4e-8 at 100 kPa, 3.5e-8 at 400 kPa).
const LATTICE_REL: f64 = 1e-6;
/// Eq. 6 (contacts) vs walls. For a lattice the contact stress is `(n−1) n² F s / L³` against
/// the walls' `n² F / L²`, so their ratio is `(n−1) s / L`; the contact and wall forces agree
/// to the equilibrium tolerance, so this holds to a few `SERVO_REL`.
const EQ6_REL: f64 = 1e-5;

/// The linear wall's stiffness of the parameters (the lattice uses linear walls).
fn wall_kn(p: &Params) -> f64 {
    match p.wall {
        curvdem_kernels::law::WallLaw::LinearSpring { kn } => kn,
        w => panic!("lattice test expects linear walls, got {w:?}"),
    }
}

const R: f64 = 3e-4;
const N: usize = 4;

fn lattice(model: ContactLaw) -> World {
    let p = Params { model, friction: 0.5, local_damping: 0.3, servo: ServoParams { alpha: 0.5, max_velocity: 1e-3, integral: 0.0 }, ..Params::default() };
    let l = 2.0 * R * N as f64;
    let mut w = World::new(p, Vec3::ZERO, Vec3::splat(l)).unwrap();
    for i in 0..N {
        for j in 0..N {
            for k in 0..N {
                let c = Vec3::new((2 * i + 1) as f64, (2 * j + 1) as f64, (2 * k + 1) as f64) * R;
                w.add_particle(ParticleSpec::sphere(R, c, PAPER_DENSITY).unwrap()).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.3).unwrap();
    w
}

fn delta_of(model: &ContactLaw, f: f64) -> f64 {
    match model {
        ContactLaw::LinearSpring(ls) => f / ls.kn,
        &ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => {
            let e = 2.0 * shear_modulus * (1.0 + poisson);
            let e_star = e / (2.0 * (1.0 - poisson * poisson));
            (3.0 * f / (4.0 * e_star * (0.5 * R).sqrt())).powf(2.0 / 3.0)
        }
    }
}

fn check(model: ContactLaw, sigmas: &[f64]) {
    let mut w = lattice(model);
    let l0 = 2.0 * R * N as f64;
    for &sigma in sigmas {
        w.set_isotropic_stress(sigma).unwrap();
        let mut done = false;
        for _ in 0..400 {
            w.step(500).unwrap();
            let ok = (0..6).all(|k| ((w.wall_stress(k) - sigma) / sigma).abs() < SERVO_REL);
            if ok && w.kinetic_energy() < 1e-12 * w.elastic_energy() {
                done = true;
                break;
            }
        }
        assert!(done, "{model:?} at {sigma} Pa: no equilibrium after {} steps", w.steps());
        let dims = measure::box_dimensions(&w);
        for a in 0..3 {
            let f = (w.walls()[2 * a].force + w.walls()[2 * a + 1].force) / 2.0 / (N * N) as f64;
            let pred = (N as f64 - 1.0) * (2.0 * R - delta_of(&model, f)) + 2.0 * R - 2.0 * f / wall_kn(w.params());
            let rel = (dims[a] - pred) / (l0 - pred);
            eprintln!("{model:?} σ={sigma}: axis {a} L={} pred={pred} rel={rel:e} steps={}", dims[a], w.steps());
            assert!(rel.abs() < LATTICE_REL, "axis {a}: L = {} vs {pred} (rel {rel:e})", dims[a]);
            // eq. 6 against the walls, through the lattice identity
            let s6 = measure::stress_from_contacts(&w).m[a][a];
            let sw = measure::stress_from_walls(&w)[a];
            let s = 2.0 * R - delta_of(&model, f);
            let ratio = s6 / sw / ((N as f64 - 1.0) * s / dims[a]);
            assert!((ratio - 1.0).abs() < EQ6_REL, "eq. 6 / walls ratio {ratio}");
        }
        assert_eq!(measure::coordination_number(&w), 2.0 * (3 * N * N * (N - 1)) as f64 / (N * N * N) as f64);
    }
}

#[test]
fn simple_cubic_lattice_follows_hertz_hm() {
    check(ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), &[1e5, 1e6]);
}

#[test]
fn simple_cubic_lattice_follows_linear_law_ls() {
    check(ContactLaw::LinearSpring(LinearSpring::LS2), &[1e5, 4e5]);
}
