//! Contact-ellipse semi-axis ratio against the exact root of eq. 18 (mpmath findroot).

mod common;
use common::{read_vectors, rel};
use curvdem_kernels::special::ellipse_ratio::{ellipse_ratio, ellipse_ratio_accurate, ellipse_ratio_paper, BETA_MAX, PAPER_BETA_MAX};
use curvdem_kernels::special::elliptic::elliptic_agm;
use curvdem_kernels::tol::{ACCURATE_RATIO_REL, ACCURATE_SPECIAL_REL, PAPER_ALPHA_ABS};
use curvdem_kernels::{Error, Method};
use proptest::prelude::*;

#[test]
fn accurate_matches_exact_root() {
    let mut worst = 0.0f64;
    let mut worst_1ma = 0.0f64;
    for r in read_vectors("ellipse_ratio.csv") {
        let beta = r["beta"];
        let s = ellipse_ratio(beta, Method::Accurate).unwrap();
        let e = rel(s.alpha, r["alpha"]);
        worst = worst.max(e);
        assert!(e <= ACCURATE_RATIO_REL, "alpha(beta = {beta:e}) = {:e}, ref {:e}, rel {e:e}", s.alpha, r["alpha"]);
        // near-circular: 1 − α itself (through m = 1 − α², kept separately) to 1e-13 relative
        let one_minus_alpha = s.m / (1.0 + s.alpha);
        if r["one_minus_alpha"] > 0.0 {
            let e2 = rel(one_minus_alpha, r["one_minus_alpha"]);
            worst_1ma = worst_1ma.max(e2);
            assert!(e2 <= ACCURATE_RATIO_REL, "1 - alpha at beta = {beta:e}: rel {e2:e}");
        }
        // the K, E returned with the root (a first-order update from the last Newton
        // iterate) are K, E at the root
        let ke = elliptic_agm(s.m, s.m1).ke;
        assert!(rel(s.ke.k, ke.k) <= ACCURATE_SPECIAL_REL && rel(s.ke.e, ke.e) <= ACCURATE_SPECIAL_REL);
    }
    println!("accurate alpha max rel err {worst:.2e}; 1 - alpha max rel err {worst_1ma:.2e}");
}

#[test]
fn paper_fit_bound_and_range() {
    let mut worst = 0.0f64;
    let mut worst_rel = 0.0f64;
    let mut worst_at = 0.0;
    for r in read_vectors("ellipse_ratio.csv") {
        let beta = r["beta"];
        let s = ellipse_ratio(beta, Method::Paper).unwrap();
        let e = (s.alpha - r["alpha"]).abs();
        if e > worst { worst = e; worst_at = beta; }
        worst_rel = worst_rel.max(e / r["alpha"]);
        assert!(e <= PAPER_ALPHA_ABS, "paper alpha(beta = {beta:e}) abs err {e:e}");
    }
    println!("paper alpha max abs err {worst:.3e} at beta = {worst_at:.3e}; max rel err {worst_rel:.2e}");
}

/// Where does the published 5.86e-6 bound really hold? A dense log grid against the accurate
/// solver (itself checked to 1e-13 against mpmath above). Within `1 ≤ β ≤ 1e8` the absolute
/// bound holds; above 1e8 the absolute error keeps shrinking with α, but the relative error
/// grows (printed), which is why both methods stop at 1e8.
#[test]
fn paper_fit_range_dense_grid() {
    let mut worst = 0.0f64;
    let mut worst_rel = 0.0f64;
    let mut worst_rel_beyond = 0.0f64;
    for i in 0..=4000 {
        let beta = 10f64.powf(i as f64 * 12.0 / 4000.0);
        let exact = ellipse_ratio_accurate(beta).unwrap().alpha;
        let e = (ellipse_ratio_paper(beta).alpha - exact).abs();
        if beta <= PAPER_BETA_MAX {
            worst = worst.max(e);
            worst_rel = worst_rel.max(e / exact);
        } else {
            worst_rel_beyond = worst_rel_beyond.max(e / exact);
        }
    }
    println!("paper fit dense grid: on [1, 1e8] max abs err {worst:.3e}, max rel err {worst_rel:.2e}; on (1e8, 1e12] max rel err {worst_rel_beyond:.2e}");
    assert!(worst <= PAPER_ALPHA_ABS);
}

#[test]
fn beta_one_gives_alpha_one_exactly() {
    let s = ellipse_ratio(1.0, Method::Accurate).unwrap();
    assert_eq!((s.alpha, s.m, s.m1), (1.0, 0.0, 1.0));
}

#[test]
fn out_of_range_is_an_error_naming_beta() {
    for &b in &[0.999, 0.0, -1.0, BETA_MAX * 1.0001, f64::INFINITY, f64::NAN] {
        for m in [Method::Accurate, Method::Paper] {
            assert!(matches!(ellipse_ratio(b, m), Err(Error::InvalidParameter { name: "beta", .. })), "beta = {b}");
        }
    }
}

/// Regression: the smallest representable step above β = 1 (2^-52) used to be 0/0 in eq. 18.
#[test]
fn regression_next_after_one() {
    let b = 1.0 + f64::EPSILON;
    let s = ellipse_ratio(b, Method::Accurate).unwrap();
    // α ≈ 1 − (2/3)(β − 1)
    let expect = (2.0 / 3.0) * f64::EPSILON;
    assert!(rel(s.m / (1.0 + s.alpha), expect) < 1e-6, "1 - alpha = {:e}", s.m / (1.0 + s.alpha));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(28), ..ProptestConfig::default() })]

    /// α decreases as β grows.
    #[test]
    fn monotone(lb in 0.0f64..18.0, f in 1.0001f64..1.1) {
        let b1 = lb.exp().min(BETA_MAX / 1.1);
        let a1 = ellipse_ratio(b1, Method::Accurate).unwrap().alpha;
        let a2 = ellipse_ratio(b1 * f, Method::Accurate).unwrap().alpha;
        prop_assert!(a2 < a1);
    }

    /// The root satisfies eq. 18 written with K, E evaluated independently at m = 1 − α².
    #[test]
    fn satisfies_eq18(lb in 1e-3f64..18.4) {
        let beta = lb.exp();
        let s = ellipse_ratio(beta, Method::Accurate).unwrap();
        let ke = elliptic_agm(s.m, s.m1).ke;
        let back = (ke.e / s.m1 - ke.k) / (ke.k - ke.e);
        // eq. 18's difference K − E costs ~1/m digits near β = 1; lb ≥ 1e-3 keeps it ≤ 1e-12.
        prop_assert!(rel(back, beta) < 1e-11, "beta {beta:e} back {back:e}");
    }
}

/// Regression: β = 1e8 exactly (log10 β = 8, the end of the starting-guess table) fell back to
/// the paper fit and needed three Newton steps instead of one; it must match the reference.
#[test]
fn regression_beta_max_end_of_table() {
    let r = read_vectors("ellipse_ratio.csv").into_iter().find(|r| r["beta"] == 1e8).expect("row");
    let s = ellipse_ratio(1e8, Method::Accurate).unwrap();
    assert!(rel(s.alpha, r["alpha"]) <= ACCURATE_RATIO_REL);
}
