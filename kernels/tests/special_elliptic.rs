//! Complete elliptic integrals against the mpmath reference (two independent routes),
//! identities, and the naive-difference failure.

mod common;
use common::{read_vectors, rel};
use curvdem_kernels::special::elliptic::{elliptic_d_naive, elliptic_ke, M_MAX_ACCURATE};
use curvdem_kernels::tol::{ACCURATE_SPECIAL_REL, PAPER_E_ABS, PAPER_K_ABS};
use curvdem_kernels::{Error, Method};
use proptest::prelude::*;

/// Absolute error bound of the paper method's D1, D2: the printed differences, used for
/// m ≥ 0.5, lose at most (3e-5 + 4e-5)/0.5 = 1.4e-4 (measured 4.7e-5); the series below is
/// exact to 1e-9.
const PAPER_D_ABS: f64 = 1.4e-4;

#[test]
fn accurate_matches_reference() {
    let mut worst = [0.0f64; 4];
    for r in read_vectors("elliptic.csv") {
        let m = r["m"];
        if m > M_MAX_ACCURATE {
            assert!(elliptic_ke(m, Method::Accurate).is_err(), "m = {m} is outside the accurate range");
            continue;
        }
        let ke = elliptic_ke(m, Method::Accurate).unwrap();
        for (k, (x, col)) in [(ke.k, "K"), (ke.e, "E"), (ke.d1, "D1"), (ke.d2, "D2")].into_iter().enumerate() {
            let e = rel(x, r[col]);
            worst[k] = worst[k].max(e);
            assert!(e <= ACCURATE_SPECIAL_REL, "{col}(m = {m:e}) = {x:e}, reference {:e}, rel err {e:e}", r[col]);
        }
    }
    println!("accurate max rel err K {:.2e} E {:.2e} D1 {:.2e} D2 {:.2e}", worst[0], worst[1], worst[2], worst[3]);
}

#[test]
fn paper_within_published_bounds() {
    let mut worst = [0.0f64; 4];
    for r in read_vectors("elliptic.csv") {
        let m = r["m"];
        let ke = elliptic_ke(m, Method::Paper).unwrap();
        let errs = [(ke.k - r["K"]).abs(), (ke.e - r["E"]).abs(), (ke.d1 - r["D1"]).abs(), (ke.d2 - r["D2"]).abs()];
        for k in 0..4 { worst[k] = worst[k].max(errs[k]); }
        assert!(errs[0] <= PAPER_K_ABS, "K at m = {m:e}: abs err {:e}", errs[0]);
        assert!(errs[1] <= PAPER_E_ABS, "E at m = {m:e}: abs err {:e}", errs[1]);
        assert!(errs[2] <= PAPER_D_ABS && errs[3] <= PAPER_D_ABS, "D at m = {m:e}: {:e} {:e}", errs[2], errs[3]);
    }
    println!("paper max abs err K {:.2e} E {:.2e} D1 {:.2e} D2 {:.2e}", worst[0], worst[1], worst[2], worst[3]);
}

/// The naive differences lose ~1e-16/m relative: at m = 1e-12 they are off by > 1e-6,
/// at m = 1e-16 they are off by order one, while the AGM ratios stay at round-off.
#[test]
fn naive_difference_fails_as_m_goes_to_zero() {
    let refs = read_vectors("elliptic.csv");
    for &m in &[1e-12, 1e-14, 1e-16] {
        let r = refs.iter().find(|r| r["m"] == m).expect("row in reference");
        let (d1n, _) = elliptic_d_naive(m).unwrap();
        let ke = elliptic_ke(m, Method::Accurate).unwrap();
        assert!(rel(d1n, r["D1"]) > 1e-6, "naive D1 unexpectedly accurate at m = {m:e}");
        assert!(rel(ke.d1, r["D1"]) <= ACCURATE_SPECIAL_REL);
    }
}

#[test]
fn limits_at_zero_are_exact_quarter_pi() {
    let ke = elliptic_ke(0.0, Method::Accurate).unwrap();
    let q = core::f64::consts::FRAC_PI_4;
    assert_eq!((ke.k, ke.e, ke.d1, ke.d2), (2.0 * q, 2.0 * q, q, -q));
}

#[test]
fn out_of_range_is_an_error_naming_m() {
    for &m in &[-1e-300, 1.0, 1.0 - 1e-16, f64::NAN, f64::INFINITY] {
        assert!(matches!(elliptic_ke(m, Method::Accurate), Err(Error::InvalidParameter { name: "m", .. })), "m = {m}");
    }
    for &m in &[-0.1, 1.0, f64::NAN] {
        assert!(matches!(elliptic_ke(m, Method::Paper), Err(Error::InvalidParameter { name: "m", .. })), "m = {m}");
    }
}

/// Regression: `1 − m` rounding to 0 for m within 1e-16 of 1 must not yield inf (it is an
/// error instead), and the smallest allowed m1 must stay finite.
#[test]
fn regression_m1_at_lower_limit_is_finite() {
    let ke = elliptic_ke(1.0 - 1e-15, Method::Accurate).unwrap();
    assert!(ke.k.is_finite() && ke.e.is_finite() && ke.d2.is_finite());
}

/// Legendre's relation `E K' + E' K − K K' = π/2` (primes: parameter 1 − m).
const LEGENDRE_ABS: f64 = 1e-14;

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(17), ..ProptestConfig::default() })]

    #[test]
    fn legendre_relation(m in 1e-6f64..0.999999) {
        let a = elliptic_ke(m, Method::Accurate).unwrap();
        let b = elliptic_ke(1.0 - m, Method::Accurate).unwrap();
        let l = a.e * b.k + b.e * a.k - a.k * b.k;
        prop_assert!((l - core::f64::consts::FRAC_PI_2).abs() <= LEGENDRE_ABS, "Legendre residual {:e}", l - core::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn k_increasing_e_decreasing(m in 0.0f64..0.99, dm in 1e-6f64..0.01) {
        let a = elliptic_ke(m, Method::Accurate).unwrap();
        let b = elliptic_ke(m + dm, Method::Accurate).unwrap();
        prop_assert!(b.k > a.k && b.e < a.e && b.d1 > a.d1 && b.d2 < a.d2);
    }

    /// dK/dm = (E − (1 − m)K)/(2m(1 − m)) = −D2/(2(1 − m)) by central differences.
    #[test]
    fn derivative_of_k_matches_d2(m in 0.01f64..0.99) {
        let h = 1e-5;
        let kp = elliptic_ke(m + h, Method::Accurate).unwrap().k;
        let km = elliptic_ke(m - h, Method::Accurate).unwrap().k;
        let ke = elliptic_ke(m, Method::Accurate).unwrap();
        let fd = (kp - km) / (2.0 * h);
        let an = -ke.d2 / (2.0 * (1.0 - m));
        // central-difference truncation h² K''' / 6 with K''' ≤ 1e4 on this range, plus round-off.
        prop_assert!(rel(fd, an) < 1e-6, "fd {fd:e} analytic {an:e}");
    }
}
