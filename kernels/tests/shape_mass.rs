//! Mass properties of the superellipsoid against mpmath quadrature and closed-form limits.

use curvdem_kernels::shape::{Sphere, Superellipsoid};
use curvdem_kernels::Error;
use proptest::prelude::*;

/// Closed form vs 30-digit quadrature: a handful of `tgamma` calls (each ≲ 1e-15 relative);
/// measured worst case ~1e-15, budget 1e-13 (ten times `ACCURATE_SPECIAL_REL`).
const MASS_REL: f64 = 1e-13;
/// Round-off of comparisons between closed forms.
const ROUNDOFF: f64 = 1e-13;

fn rel(a: f64, b: f64) -> f64 { (a - b).abs() / b.abs() }

#[test]
fn against_quadrature_reference() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../reference/vectors/shape_mass.csv");
    let text = std::fs::read_to_string(path).expect("reference/vectors/shape_mass.csv");
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let s = Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).unwrap();
        assert!(v[9] < 1e-20, "quadrature error estimate {}", v[9]);
        let i = s.inertia_per_density();
        for (got, want) in [(s.volume(), v[5]), (i.x, v[6]), (i.y, v[7]), (i.z, v[8])] {
            let e = rel(got, want);
            assert!(e < MASS_REL, "{s:?}: {got} vs {want} ({e:e})");
            worst = worst.max(e);
        }
        n += 1;
    }
    assert!(n >= 8);
    eprintln!("mass properties: worst rel err vs quadrature {worst:.2e} over {n} shapes");
}

#[test]
fn sphere_and_ellipsoid_limits() {
    let s = Superellipsoid::new(0.7, 0.7, 0.7, 1.0, 1.0).unwrap();
    assert!(rel(s.volume(), Sphere::new(0.7).unwrap().volume()) < ROUNDOFF);
    assert!(rel(s.equivalent_diameter(), 1.4) < ROUNDOFF);
    // Solid ellipsoid: I_xx = V (b² + c²)/5.
    let e = Superellipsoid::new(1.0, 2.0, 3.0, 1.0, 1.0).unwrap();
    let near = Superellipsoid::new(1.0, 2.0, 3.0, 1.0 + 1e-12, 1.0 - 1e-12).unwrap();
    let v = 4.0 / 3.0 * std::f64::consts::PI * 6.0;
    let want = [v * 13.0 / 5.0, v * 10.0 / 5.0, v * 5.0 / 5.0];
    for sh in [e, near] {
        let i = sh.inertia_per_density();
        for (g, w) in [i.x, i.y, i.z].into_iter().zip(want) { assert!(rel(g, w) < 1e-10, "{sh:?}: {g} vs {w}"); }
    }
    // Cube limit ε → 0: volume → 8 rx ry rz (checked at ε = 0.01 to O(ε)).
    let c = Superellipsoid::new(1.0, 1.0, 1.0, 0.01, 0.01).unwrap();
    assert!(rel(c.volume(), 8.0) < 0.05, "{}", c.volume());
    // Octahedron limit ε = 2 (outside the valid range; approached at 1.999): volume 4/3.
    let o = Superellipsoid::new(1.0, 1.0, 1.0, 1.999, 1.999).unwrap();
    assert!(rel(o.volume(), 4.0 / 3.0) < 0.01, "{}", o.volume());
}

#[test]
fn paper_family_sized_by_equivalent_diameter() {
    for (eta, eps) in [(1.0, 1.0), (1.5, 0.5), (1.2, 1.4), (1.0, 0.8)] {
        let s = Superellipsoid::paper_family_with_diameter(0.7e-3, eta, eps).unwrap();
        assert!(rel(s.equivalent_diameter(), 0.7e-3) < ROUNDOFF);
        assert!(rel(s.rz, eta * s.rx) < ROUNDOFF && s.rx == s.ry && s.eps1 == eps && s.eps2 == eps);
    }
    assert!(matches!(Superellipsoid::paper_family_with_diameter(0.0, 1.0, 1.0), Err(Error::InvalidParameter { name: "d_eq", .. })));
    assert!(matches!(Superellipsoid::paper_family_with_diameter(1.0, 1.0, 2.5), Err(Error::InvalidParameter { name: "eps", .. })));
    let s = Superellipsoid::paper_family(1.0, 1.0, 1.0).unwrap();
    assert!(matches!(s.inertia(-1.0), Err(Error::InvalidParameter { name: "density", .. })));
    assert!(rel(s.mass(2650.0).unwrap(), 2650.0 * s.volume()) < ROUNDOFF);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_0005), ..ProptestConfig::default() })]

    /// Scaling: V ∝ rx ry rz, I_xx ∝ rx ry rz (ry², rz² terms); swapping x and y swaps I_xx, I_yy.
    #[test]
    fn scaling_and_symmetry(a in 0.5f64..2.0, b in 0.5f64..2.0, c in 0.5f64..2.0, e1 in 0.2f64..1.9, e2 in 0.2f64..1.9, k in 0.1f64..10.0) {
        let s = Superellipsoid::new(a, b, c, e1, e2).unwrap();
        let t = Superellipsoid::new(k * a, k * b, k * c, e1, e2).unwrap();
        prop_assert!(rel(t.volume(), k.powi(3) * s.volume()) < ROUNDOFF);
        let (is, it) = (s.inertia_per_density(), t.inertia_per_density());
        prop_assert!(rel(it.z, k.powi(5) * is.z) < ROUNDOFF);
        let sw = Superellipsoid::new(b, a, c, e1, e2).unwrap();
        let isw = sw.inertia_per_density();
        prop_assert!(rel(isw.x, is.y) < ROUNDOFF && rel(isw.y, is.x) < ROUNDOFF && rel(isw.z, is.z) < ROUNDOFF);
        // Triangle inequality of principal moments, and the body lies in its bounding box.
        prop_assert!(is.x <= is.y + is.z && is.y <= is.x + is.z && is.z <= is.x + is.y);
        prop_assert!(s.volume() <= 8.0 * a * b * c && s.volume() > 0.0);
    }

    /// Monte-Carlo-free midpoint check of the volume: the fraction of a 40³ grid of cell
    /// centres inside the body approximates V/(8 rx ry rz) to O(1/40).
    #[test]
    fn volume_matches_grid_count(e1 in 0.3f64..1.8, e2 in 0.3f64..1.8) {
        let s = Superellipsoid::new(1.0, 1.3, 0.8, e1, e2).unwrap();
        let n = 40;
        let mut inside = 0usize;
        for i in 0..n { for j in 0..n { for k in 0..n {
            let f = |m: usize, r: f64| (-1.0 + 2.0 * (m as f64 + 0.5) / n as f64) * r;
            if s.implicit(curvdem_kernels::Vec3::new(f(i, 1.0), f(j, 1.3), f(k, 0.8))) < 0.0 { inside += 1; }
        } } }
        let v = inside as f64 / (n * n * n) as f64 * 8.0 * 1.3 * 0.8;
        prop_assert!(rel(v, s.volume()) < 0.03, "{v} vs {}", s.volume());
    }
}
