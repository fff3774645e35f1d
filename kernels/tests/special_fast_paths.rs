//! The fast branches of the special functions and the elliptical Hertz–Mindlin hot path,
//! each against an independent route: the near-circle series against the AGM, the in-module
//! doubled-angle trigonometry against the platform `sin_cos`.

mod common;
use common::rel;
use curvdem_kernels::phys::hertz_mindlin_elliptic::relative_curvatures_unchecked;
use curvdem_kernels::phys::ContactCurvatures;
use curvdem_kernels::special::ellipse_ratio::{ellipse_ratio_accurate, NEAR_CIRCLE_EPS};
use curvdem_kernels::special::elliptic::{elliptic_agm, elliptic_small_m, SMALL_M_MAX};
use curvdem_kernels::tol::{ACCURATE_RATIO_REL, ACCURATE_SPECIAL_REL};
use proptest::prelude::*;

/// Relative agreement required of `A` from the fast trigonometry against the platform
/// `sin_cos` route: both are a few ulps from exact, and `A` is a sum of non-negative terms.
const TRIG_A_REL: f64 = 1e-14;
/// The same for `B`, which the platform route obtains as `(ρs − gap)/4`, a difference that
/// loses `β` (≈ A/B) in relative accuracy: the allowance is scaled by `β`.
const TRIG_B_REL_PER_BETA: f64 = 1e-13;

/// `(A, B)` from the summed curvature tensor built with the platform `sin_cos` (eq. 13–15 by
/// the eigenvalues of a 2×2 symmetric matrix).
fn relative_curvatures_platform(c: &ContactCurvatures) -> (f64, f64) {
    let (s, co) = c.omega.sin_cos();
    let sxx = c.rho1_i + c.rho1_j * co * co + c.rho2_j * s * s;
    let syy = c.rho2_i + c.rho1_j * s * s + c.rho2_j * co * co;
    let sxy = (c.rho1_j - c.rho2_j) * s * co;
    let tr = sxx + syy;
    let gap = ((sxx - syy).powi(2) + 4.0 * sxy * sxy).sqrt();
    (0.25 * (tr + gap), 0.25 * (tr - gap))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, rng_seed: proptest::test_runner::RngSeed::Fixed(2018), ..ProptestConfig::default() })]

    /// Near-circle series of K, E, D1, D2 against the AGM (an independent route).
    #[test]
    fn small_m_series_equals_agm(m in 0.0f64..=SMALL_M_MAX) {
        let s = elliptic_small_m(m);
        let a = elliptic_agm(m, 1.0 - m).ke;
        for (x, r) in [(s.k, a.k), (s.e, a.e), (s.d1, a.d1), (s.d2, a.d2)] {
            prop_assert!(rel(x, r) <= ACCURATE_SPECIAL_REL, "m {m:e}: {x:e} vs {r:e}");
        }
    }

    /// The near-circle branch's m reproduces β − 1 through the cancellation-free form of
    /// eq. 18 evaluated by the AGM: β − 1 = K m [1/2 − (2 − m) V] / ((1 − m) D1).
    #[test]
    fn near_circle_branch_satisfies_eq18(le in -40.0f64..=0.0) {
        let eps = NEAR_CIRCLE_EPS * 2f64.powf(le);
        let beta = 1.0 + eps;
        let bt1 = beta - 1.0; // the exact β − 1 the kernel sees
        let s = ellipse_ratio_accurate(beta).unwrap();
        let agm = elliptic_agm(s.m, s.m1);
        let back = agm.ke.k * s.m * (0.5 - (2.0 - s.m) * agm.v) / (s.m1 * agm.ke.d1);
        prop_assert!(rel(back, bt1) <= ACCURATE_RATIO_REL, "beta - 1 = {bt1:e}: back {back:e}");
    }

    /// The doubled-angle trigonometry of the hot path against the platform `sin_cos`, over
    /// the fast range |ω| ≤ 1e3 and beyond it (where the kernel calls the platform itself).
    #[test]
    fn relative_curvatures_match_platform_trig(
        r1i in 1e1f64..1e5, fi in 0.0f64..=1.0, r1j in 0.0f64..1e5, fj in 0.0f64..=1.0,
        omega in prop_oneof![-7.0f64..7.0, -1e3f64..1e3, -1e6f64..1e6],
    ) {
        let c = ContactCurvatures { rho1_i: r1i, rho2_i: r1i * fi, rho1_j: r1j, rho2_j: r1j * fj, omega };
        let (a, b) = relative_curvatures_unchecked(&c);
        let (ap, bp) = relative_curvatures_platform(&c);
        prop_assert!(rel(a, ap) <= TRIG_A_REL, "A {a:e} vs {ap:e}");
        prop_assert!((b - bp).abs() <= TRIG_B_REL_PER_BETA * a, "B {b:e} vs {bp:e}");
    }
}

/// Regression: the two sides of the near-circle threshold agree with each other (the series
/// below, one Newton step from the fitted start above).
#[test]
fn regression_near_circle_threshold_continuity() {
    /// Relative step in β − 1 across the threshold; m ∝ β − 1 there, so m moves as much.
    const STEP: f64 = 1e-12;
    let lo = ellipse_ratio_accurate(1.0 + NEAR_CIRCLE_EPS).unwrap();
    let hi = ellipse_ratio_accurate(1.0 + NEAR_CIRCLE_EPS * (1.0 + STEP)).unwrap();
    assert!(rel(lo.m, hi.m) <= 2.0 * STEP + ACCURATE_RATIO_REL, "m {:e} vs {:e}", lo.m, hi.m);
    assert!(hi.m > lo.m);
}
