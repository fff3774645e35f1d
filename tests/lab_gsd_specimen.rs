//! Grain size distribution, grain shapes and gas generation.

use curvdem_lab::gsd::{empirical_passing, Gsd};
use curvdem_lab::rng::Rng;
use curvdem_lab::shapes;
use curvdem_lab::specimen::{generate, Group, SpecimenConfig};
use curvdem_kernels::shape::{Shape, Superellipsoid};
use proptest::prelude::*;

const N_SAMPLES: usize = 20_000;
/// Mass-weighted empirical CDF against the curve: with 20 000 grains the standard error of a
/// mass fraction is below 0.004; 0.02 is five of them.
const CDF_TOL: f64 = 0.02;
/// Relative tolerance on the sample mean diameter (spread/mean ≈ 0.1, 20 000 samples: se 7e-4).
const MEAN_TOL: f64 = 5e-3;
/// Relative round-off of sums and interpolations of a few dozen terms.
const ROUNDOFF_REL: f64 = 1e-9;
/// 4000 random surface points come within 1 % of the true maximum radius.
const SAMPLED_MAX_TOL: f64 = 1e-2;

#[test]
fn ottawa_curve_characteristic_sizes() {
    let g = Gsd::ottawa_20_30();
    // Linear passing between 0.60 and 0.85 mm: D10 = 0.625, D50 = 0.725, D60 = 0.75 mm.
    for (p, d) in [(0.1, 0.625e-3), (0.5, 0.725e-3), (0.6, 0.75e-3)] {
        assert!((g.diameter_at(p) / d - 1.0).abs() < ROUNDOFF_REL, "D{}", p * 100.0);
    }
    assert_eq!(g.passing(0.5e-3), 0.0);
    assert_eq!(g.passing(0.9e-3), 1.0);
}

#[test]
fn samples_follow_the_mass_curve() {
    let g = Gsd::new(vec![(0.6e-3, 0.0), (0.7e-3, 0.3), (0.85e-3, 1.0)]).unwrap();
    let mut rng = Rng::new(11);
    let d = g.sample_n(N_SAMPLES, &mut rng);
    let (lo, hi) = g.range();
    assert!(d.iter().all(|&x| (lo..=hi).contains(&x)));
    let emp = empirical_passing(&d);
    for probe in [0.65e-3, 0.7e-3, 0.75e-3, 0.8e-3] {
        let i = emp.partition_point(|&(x, _)| x <= probe);
        let pe = if i == 0 { 0.0 } else { emp[i - 1].1 };
        assert!((pe - g.passing(probe)).abs() < CDF_TOL, "at {probe}: {pe} vs {}", g.passing(probe));
    }
    let mean = d.iter().sum::<f64>() / d.len() as f64;
    assert!((mean / g.number_mean_diameter() - 1.0).abs() < MEAN_TOL, "{mean} {}", g.number_mean_diameter());
}

#[test]
fn bad_curves_name_the_problem() {
    assert!(Gsd::new(vec![(0.6e-3, 0.0)]).unwrap_err().to_string().contains("at least 2"));
    assert!(Gsd::new(vec![(0.6e-3, 0.0), (0.5e-3, 1.0)]).unwrap_err().to_string().contains("increase"));
    assert!(Gsd::new(vec![(0.6e-3, 0.1), (0.8e-3, 1.0)]).unwrap_err().to_string().contains("from 0"));
    assert!(Gsd::new(vec![(-1.0, 0.0), (0.8e-3, 1.0)]).unwrap_err().to_string().contains("0 < d"));
}

/// Γ spot values (exact) to the Lanczos accuracy.
const GAMMA_TOL: f64 = 1e-13;

#[test]
fn gamma_spot_values() {
    assert!((shapes::gamma(5.0) / 24.0 - 1.0).abs() < GAMMA_TOL);
    assert!((shapes::gamma(0.5) / std::f64::consts::PI.sqrt() - 1.0).abs() < GAMMA_TOL);
    assert!((shapes::gamma(1.5) / (0.5 * std::f64::consts::PI.sqrt()) - 1.0).abs() < GAMMA_TOL);
}

/// 2-D midpoint quadrature of the height function over the quarter cross-section; 600² cells
/// leave an edge error below 1e-3 relative.
const VOLUME_QUAD_TOL: f64 = 2e-3;

fn volume_by_quadrature(s: &Superellipsoid) -> f64 {
    const N: usize = 600;
    let (p1, r) = (2.0 / s.eps1, s.eps1 / s.eps2);
    let mut v = 0.0;
    for i in 0..N {
        for j in 0..N {
            let (x, y) = ((i as f64 + 0.5) / N as f64, (j as f64 + 0.5) / N as f64);
            let u = (x.powf(p1) + y.powf(p1)).powf(r);
            if u < 1.0 {
                v += (1.0 - u).powf(s.eps2 / 2.0);
            }
        }
    }
    8.0 * s.rx * s.ry * s.rz * v / (N * N) as f64
}

#[test]
fn superellipsoid_volume_closed_form_against_quadrature() {
    for (eta, e1, e2) in [(1.0, 1.0, 1.0), (1.3, 0.5, 0.5), (1.5, 1.4, 1.4), (1.2, 0.7, 1.2)] {
        let s = Superellipsoid::new(1.0, 1.0, eta, e1, e2).unwrap();
        let (a, b) = (shapes::superellipsoid_volume(&s), volume_by_quadrature(&s));
        assert!((a / b - 1.0).abs() < VOLUME_QUAD_TOL, "eta {eta} eps {e1},{e2}: {a} vs {b}");
    }
    // The kernel's volume agrees with the Γ closed form.
    for (eta, eps) in [(1.0, 0.5), (1.25, 1.0), (1.5, 1.4)] {
        let s = Superellipsoid::paper_family(1.0, eta, eps).unwrap();
        let k = shapes::volume(&Shape::Superellipsoid(s));
        assert!((k / shapes::superellipsoid_volume(&s) - 1.0).abs() < GAMMA_TOL * 100.0, "{eta} {eps}");
        let rb = shapes::bounding_radius(&Shape::Superellipsoid(s));
        assert!((rb / shapes::superellipsoid_bounding_radius(&s) - 1.0).abs() < 2.0 * shapes::BOUNDING_SAFETY, "{eta} {eps}");
    }
    // Ellipsoid limit, exact.
    let s = Superellipsoid::paper_family(2.0, 1.5, 1.0).unwrap();
    assert!((shapes::superellipsoid_volume(&s) / (4.0 / 3.0 * std::f64::consts::PI * 2.0 * 2.0 * 3.0) - 1.0).abs() < GAMMA_TOL * 10.0);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, rng_seed: proptest::test_runner::RngSeed::Fixed(5), ..ProptestConfig::default() })]
    /// The bounding radius bounds every surface point and is attained to SAMPLED_MAX_TOL.
    #[test]
    fn bounding_radius_bounds_the_surface(eta in 1.0f64..1.5, eps in 0.5f64..1.4, seed in 0u64..1000) {
        let s = Superellipsoid::paper_family(1.0, eta, eps).unwrap();
        let rb = shapes::bounding_radius(&Shape::Superellipsoid(s));
        let mut rng = Rng::new(seed);
        let mut best: f64 = 0.0;
        for _ in 0..4000 {
            let (th, ph) = (rng.range(0.0, std::f64::consts::FRAC_PI_2), rng.range(0.0, std::f64::consts::FRAC_PI_2));
            let x = th.cos().powf(eps) * ph.cos().powf(eps);
            let y = th.sin().powf(eps) * ph.cos().powf(eps);
            let z = eta * ph.sin().powf(eps);
            best = best.max((x * x + y * y + z * z).sqrt());
        }
        prop_assert!(best <= rb);
        prop_assert!(best > rb * (1.0 - SAMPLED_MAX_TOL));
    }
}

#[test]
fn generated_gas_has_no_bounding_overlaps_and_the_right_density() {
    for (group, n) in [(Group::G1, 400), (Group::G2, 200), (Group::G3, 200)] {
        let cfg = SpecimenConfig::paper(group, n);
        let sp = generate(&cfg).unwrap();
        assert_eq!(sp.grains.len(), n);
        assert!(sp.max_bounding_overlap() <= 0.0, "{group:?}: overlap {}", sp.max_bounding_overlap());
        let vb: f64 = sp.grains.iter().map(|g| 4.0 / 3.0 * std::f64::consts::PI * g.bounding_radius.powi(3)).sum();
        assert!((vb / sp.box_volume() / cfg.gas_fraction - 1.0).abs() < ROUNDOFF_REL);
        // Volume-equivalent diameters inside the sieve range.
        let (lo, hi) = cfg.gsd.range();
        for g in &sp.grains {
            let d = g.equivalent_diameter();
            assert!(d >= lo * (1.0 - ROUNDOFF_REL) && d <= hi * (1.0 + ROUNDOFF_REL), "{d}");
        }
        // Same seed, same specimen.
        assert_eq!(generate(&cfg).unwrap(), sp);
    }
}

#[test]
fn g3_shapes_cover_table_1_ranges() {
    let sp = generate(&SpecimenConfig::paper(Group::G3, 300)).unwrap();
    let (mut emin, mut emax, mut hmin, mut hmax) = (f64::MAX, 0.0f64, f64::MAX, 0.0f64);
    for g in &sp.grains {
        let Shape::Superellipsoid(s) = g.shape else { panic!("G3 grain is not a superellipsoid") };
        emin = emin.min(s.eps1);
        emax = emax.max(s.eps1);
        hmin = hmin.min(s.rz / s.rx);
        hmax = hmax.max(s.rz / s.rx);
    }
    assert!(emin >= 0.5 && emax <= 1.4 && emin < 0.55 && emax > 1.35, "{emin} {emax}");
    assert!(hmin >= 1.0 && hmax <= 1.5 * (1.0 + ROUNDOFF_REL) && hmin < 1.05 && hmax > 1.45, "{hmin} {hmax}");
}

#[test]
fn bad_specimen_configs_are_errors() {
    let mut cfg = SpecimenConfig::paper(Group::G1, 0);
    assert!(generate(&cfg).unwrap_err().to_string().contains("particles"));
    cfg.particles = 10;
    cfg.gas_fraction = 0.5;
    assert!(generate(&cfg).unwrap_err().to_string().contains("gas_fraction"));
    assert!(Group::parse("G4").is_err());
}
