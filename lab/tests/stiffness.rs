//! The small-strain stiffness of a contact network (`curvdem_lab::stiffness`) against
//! (i) a simple-cubic lattice whose moduli are series springs, and (ii) a DEM run at a tiny
//! strain increment on the same consolidated random packing; each check is shown to catch a
//! wrong variant (secant kn, rotations locked, lateral walls held).

use curvdem_kernels::dem::{ParticleSpec, Params, WallControl, World};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;
use curvdem_lab::protocol;
use curvdem_lab::specimen::{generate, SpecimenConfig};
use curvdem_lab::stiffness::{stiffness, NormalStiffness, StiffnessError, StiffnessOptions};
use curvdem_lab::triaxial::{ModelName, TriaxialScene};
use curvdem_lab::world_rig::DemRig;

/// Lattice moduli against the series-spring closed form: measured 6.2e-15 relative (the
/// solve's rounding on a 64-sphere lattice).
const LATTICE_TOL: f64 = 1e-10;

/// An `n³` simple-cubic lattice of Hertz–Mindlin quartz spheres of radius `r`, neighbours
/// overlapping by `delta`, between linear walls of stiffness `kw` placed so that every wall
/// contact balances its chain's force; one step taken to record the contacts.
fn lattice(n: usize, r: f64, delta: f64, kw: f64) -> (World, f64, f64) {
    let m = ElasticMaterial::QUARTZ;
    // HM sphere pair (eq. 3): kn = 2 E* sqrt(R* δ), E* = G/(1 − ν) for like materials, R* = r/2
    let kn = 2.0 * m.shear_modulus / (1.0 - m.poisson) * (0.5 * r * delta).sqrt();
    let fn_ = 2.0 / 3.0 * kn * delta;
    let dw = fn_ / kw;
    let s = 2.0 * r - delta;
    let lo = -(r - dw);
    let hi = (n - 1) as f64 * s + r - dw;
    let params = Params { model: ContactLaw::hertz_mindlin(m), friction: 0.5, wall: WallLaw::LinearSpring { kn: kw }, ..Params::default() };
    let mut w = World::new(params, Vec3::splat(lo), Vec3::splat(hi)).unwrap();
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                let p = Vec3::new(a as f64 * s, b as f64 * s, c as f64 * s);
                w.add_particle(ParticleSpec::sphere(r, p, 2650.0).unwrap()).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    w.step(1).unwrap();
    (w, kn, hi - lo)
}

#[test]
fn simple_cubic_lattice_matches_series_springs() {
    let (n, r, delta, kw) = (4usize, 3e-4, 1e-6, 1e6);
    let (w, kn, l) = lattice(n, r, delta, kw);
    assert_eq!(w.contacts().len(), 3 * n * n * (n - 1));
    assert_eq!(w.wall_contacts().len(), 6 * n * n);
    // per axis n² chains of (n − 1) pair springs kn and 2 wall springs kw in series
    let chain = 1.0 / ((n - 1) as f64 / kn + 2.0 / kw);
    let e_exact = (n * n) as f64 * chain * l / (l * l);
    let k_exact = e_exact / 3.0;
    // the lattice has 3n gear modes (per layer normal to an axis, a checkerboard of
    // counter-rotations about it; the frictionless walls leave them free): an error by default
    match stiffness(&w, &StiffnessOptions::default()) {
        Err(StiffnessError::Floppy { free_modes, loaded: false, .. }) => assert_eq!(free_modes, 3 * n),
        other => panic!("expected the {} gear modes: {other:?}", 3 * n),
    }
    let allow = StiffnessOptions { allow_free_modes: true, ..StiffnessOptions::default() };
    let st = stiffness(&w, &allow).unwrap();
    assert_eq!(st.free_modes, [3 * n, 3 * n]);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    eprintln!("lattice: E {:.6e} (exact {:.6e}, rel {:.1e}), K {:.6e} (rel {:.1e}), ν {:.1e}, residual {:.1e}, rattlers {}", st.young_modulus, e_exact, rel(st.young_modulus, e_exact), st.bulk_modulus, rel(st.bulk_modulus, k_exact), st.poisson, st.residual, st.rattlers);
    assert!(rel(st.young_modulus, e_exact) < LATTICE_TOL, "E {} vs {}", st.young_modulus, e_exact);
    assert!(rel(st.bulk_modulus, k_exact) < LATTICE_TOL, "K {} vs {}", st.bulk_modulus, k_exact);
    for a in 0..3 {
        assert!(rel(st.iso_axis_moduli[a], e_exact) < LATTICE_TOL);
    }
    assert!(st.poisson.abs() < LATTICE_TOL, "ν {}", st.poisson);
    assert_eq!((st.rattlers, st.decoupled_dofs), (0, 0));
    // the wrong variant: the secant Kn = 2/3 kn instead of the tangent misses by ≈ 1/3 of
    // the pair springs' share
    let secant = stiffness(&w, &StiffnessOptions { normal: NormalStiffness::Secant, ..allow }).unwrap();
    assert!(rel(secant.young_modulus, e_exact) > 1e3 * LATTICE_TOL, "the check must catch the secant kn: {}", secant.young_modulus);
}

#[test]
fn bad_options_and_empty_networks_are_errors() {
    let (w, _, _) = lattice(2, 3e-4, 1e-6, 1e6);
    // min_contacts past every particle's count removes them all
    let e = stiffness(&w, &StiffnessOptions { min_contacts: 100, ..StiffnessOptions::default() }).unwrap_err();
    assert!(matches!(e, StiffnessError::NoNetwork { .. }), "{e}");
    let e = stiffness(&w, &StiffnessOptions { min_contacts: 0, ..StiffnessOptions::default() }).unwrap_err();
    assert!(e.to_string().contains("min_contacts"), "{e}");
}

/// Spheres of the random packing (G1 grading, the laboratory's preparation at 100 kPa).
const PACKING_N: usize = 150;
/// The DEM's imposed strain: small enough that the Hertz contacts stay linear (the relative
/// displacement per contact ≈ ε d ≈ 1e-10 m against overlaps ≈ 5e-8 m) and that no tangential
/// spring reaches μ Fn from the zero force of a frictionless consolidation.
const DEM_STRAIN: f64 = 1e-7;
/// Steps of relaxation after the strain increment (both the strained and the reference run).
const DEM_STEPS: u64 = 40_000;

/// A consolidated G1 packing (HM, frictionless preparation as the laboratory's campaign does,
/// `prep_friction = 0`), then the shear's friction 0.3; walls fixed and the state relaxed.
fn packing() -> World {
    let scene = TriaxialScene { particles: PACKING_N, ..TriaxialScene::default() };
    let cfg = scene.protocol.clone();
    let d50 = scene.gsd.diameter_at(0.5);
    let sp = generate(&SpecimenConfig::paper(scene.group, PACKING_N)).unwrap();
    let mut rig = DemRig::new(&sp, scene.params(ModelName::LS1), scene.material.density, scene.dt_fraction).unwrap();
    let none = &mut |_: &protocol::Progress| {};
    protocol::compress_gas(&mut rig, &cfg, 0.0, d50, none).unwrap();
    protocol::cycle(&mut rig, &cfg, none).unwrap();
    protocol::consolidate(&mut rig, scene.material.model(ModelName::LS1), "iso-LS", &cfg, d50, none).unwrap();
    protocol::consolidate(&mut rig, scene.material.model(ModelName::HM), "iso-HM", &cfg, d50, none).unwrap();
    let mut w = rig.world;
    let mut p = *w.params();
    p.friction = scene.material.friction;
    w.set_params(p).unwrap();
    for k in 0..6 {
        w.set_wall_control(k, WallControl::Fixed).unwrap();
    }
    w.zero_velocities();
    w.step(DEM_STEPS).unwrap();
    w
}

/// The wall-stress increments (Pa, over the reference box's areas) and the axis strain
/// increments (compression positive) of a DEM strain increment `eps` on `w0`: the walls
/// `moved` go inward by `eps L/2`, the others are held, or with `servo` the lateral walls
/// (0–3) follow their reference stresses; against a reference run of the same steps, so that
/// the drift of the not quite relaxed state cancels.
fn dem_increment(w0: &World, eps: f64, moved: [bool; 6], servo: bool) -> ([f64; 6], [f64; 3]) {
    let (lo, hi) = w0.box_extent();
    let len = [hi.x - lo.x, hi.y - lo.y, hi.z - lo.z];
    let area = |k: usize| len[(k / 2 + 1) % 3] * len[(k / 2 + 2) % 3];
    let mut a = w0.clone();
    let mut b = w0.clone();
    for w in [&mut a, &mut b] {
        for k in 0..6 {
            let c = if servo && k < 4 { WallControl::Stress(w0.wall_stress(k)) } else { WallControl::Fixed };
            w.set_wall_control(k, c).unwrap();
        }
    }
    for k in (0..6).filter(|&k| moved[k]) {
        let x = if k % 2 == 0 { lo[k / 2] } else { hi[k / 2] };
        let inward = if k % 2 == 0 { 1.0 } else { -1.0 };
        b.set_wall_coordinate(k, x + inward * 0.5 * eps * len[k / 2]).unwrap();
    }
    a.step(DEM_STEPS).unwrap();
    b.step(DEM_STEPS).unwrap();
    let ds = core::array::from_fn(|k| (b.walls()[k].force - a.walls()[k].force) / area(k));
    let (alo, ahi) = a.box_extent();
    let (blo, bhi) = b.box_extent();
    let de = core::array::from_fn(|ax| -((bhi[ax] - blo[ax]) - (ahi[ax] - alo[ax])) / len[ax]);
    (ds, de)
}

/// Network against DEM, relative, for the isotropic increment (every wall displacement-driven):
/// measured 6.2e-6 (unchanged from 40 000 to 160 000 relaxation steps: the Hertz contacts'
/// curvature over the increment and the DEM's rounding).
const DEM_ISOTROPIC_TOL: f64 = 5e-5;
/// The oedometric increment (z walls moved, lateral walls held): M measured +4.5e-4 and
/// Δσ_lat/Δσ_z −1.2e-3, unchanged with 4× the relaxation — the neglected geometric stiffness
/// (contact forces turning with their branches under a deviatoric strain), whose size is
/// σ0/Δσ: 1e5 Pa/M = 3e-4 and 1e5 Pa/(0.23 M) = 1.3e-3.
const DEM_GEOMETRIC_TOL: f64 = 3e-3;
/// The triaxial start with the lateral walls on the DEM's servo: its noise dominates — E
/// measured +0.76 % (−1.6 %…+1.3 % over ε = 1e-9…1e-6, no trend with ε, so not the network's
/// linearisation) and ν within 0.0065 (≤ 0.011 over the same scan).
const DEM_SERVO_TOL: f64 = 0.03;

#[test]
fn random_packing_matches_a_dem_strain_increment() {
    let t = std::time::Instant::now();
    let w = packing();
    let prep = t.elapsed().as_secs_f64();
    let opt = StiffnessOptions { allow_free_modes: true, ..StiffnessOptions::default() };
    let st = stiffness(&w, &opt).unwrap();
    let z = [false, false, false, false, true, true];
    let (iso, _) = dem_increment(&w, DEM_STRAIN, [true; 6], false);
    let k_dem = iso.iter().sum::<f64>() / 6.0 / (3.0 * DEM_STRAIN);
    let (oed, _) = dem_increment(&w, DEM_STRAIN, z, false);
    let m_dem = 0.5 * (oed[4] + oed[5]) / DEM_STRAIN;
    let k0_dem = (oed[0] + oed[1] + oed[2] + oed[3]) / 4.0 / (m_dem * DEM_STRAIN);
    let (tri, de) = dem_increment(&w, DEM_STRAIN, z, true);
    let e_dem = 0.5 * (tri[4] + tri[5]) / DEM_STRAIN;
    let nu_dem = -0.5 * (de[0] + de[1]) / DEM_STRAIN;
    let rel = |a: f64, b: f64| a / b - 1.0;
    let locked = stiffness(&w, &StiffnessOptions { rotations: false, ..opt }).unwrap();
    let secant = stiffness(&w, &StiffnessOptions { normal: NormalStiffness::Secant, ..opt }).unwrap();
    // the frictionless preparation leaves every tangential spring at zero force: none slides
    assert_eq!(st.sliding, 0);
    eprintln!("oedometric: M network {:.4e} DEM {:.4e} (rel {:+.2e}); Δσ_lat/Δσ_z network {:.5} DEM {:.5} (rel {:+.2e}); locked rotations M {:+.2e}", st.constrained_modulus, m_dem, rel(st.constrained_modulus, m_dem), st.lateral_ratio, k0_dem, rel(st.lateral_ratio, k0_dem), rel(locked.constrained_modulus, m_dem));
    eprintln!(
        "packing {PACKING_N}: prep {prep:.1} s, rattlers {}, springs {}, free modes {:?}, geometric/elastic {:.1e}\n  network K {:.4e} E {:.4e} ν {:.4}\n  DEM     K {:.4e} E {:.4e} ν {:.4}  (rel K {:+.2e}, E {:+.2e}, ν {:+.2e})\n  rotations locked K {:+.2e} E {:+.2e}; secant kn K {:+.2e} E {:+.2e} (relative to DEM)",
        st.rattlers, st.springs, st.free_modes, st.geometric_ratio, st.bulk_modulus, st.young_modulus, st.poisson, k_dem, e_dem, nu_dem,
        rel(st.bulk_modulus, k_dem), rel(st.young_modulus, e_dem), st.poisson - nu_dem,
        rel(locked.bulk_modulus, k_dem), rel(locked.young_modulus, e_dem), rel(secant.bulk_modulus, k_dem), rel(secant.young_modulus, e_dem)
    );
    assert!(rel(st.bulk_modulus, k_dem).abs() < DEM_ISOTROPIC_TOL, "K network {} vs DEM {k_dem}", st.bulk_modulus);
    assert!(rel(st.constrained_modulus, m_dem).abs() < DEM_GEOMETRIC_TOL, "M network {} vs DEM {m_dem}", st.constrained_modulus);
    assert!(rel(st.lateral_ratio, k0_dem).abs() < DEM_GEOMETRIC_TOL, "K0 network {} vs DEM {k0_dem}", st.lateral_ratio);
    assert!(rel(st.young_modulus, e_dem).abs() < DEM_SERVO_TOL, "E network {} vs DEM {e_dem}", st.young_modulus);
    assert!((st.poisson - nu_dem).abs() < DEM_SERVO_TOL, "ν network {} vs DEM {nu_dem}", st.poisson);
    // the wrong variants each check catches: rotations locked, the secant kn
    // (measured: locked K +5.6 %, M +47 %, E +62 %; secant K −27 %, E −20 %)
    assert!(rel(locked.bulk_modulus, k_dem).abs() > 10.0 * DEM_GEOMETRIC_TOL && rel(locked.young_modulus, e_dem).abs() > 3.0 * DEM_SERVO_TOL);
    assert!(rel(locked.constrained_modulus, m_dem).abs() > 10.0 * DEM_GEOMETRIC_TOL);
    assert!(rel(secant.bulk_modulus, k_dem).abs() > 10.0 * DEM_GEOMETRIC_TOL && rel(secant.young_modulus, e_dem).abs() > 3.0 * DEM_SERVO_TOL);
    // and lateral walls held instead of free: E would be the constrained modulus
    assert!(rel(st.constrained_modulus, e_dem).abs() > 3.0 * DEM_SERVO_TOL);
}
