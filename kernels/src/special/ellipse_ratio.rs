//! The contact-ellipse semi-axis ratio `α = a/b ≤ 1` from the ratio of relative curvatures
//! `β = A/B ≥ 1` (paper eq. 18): `β = ((1/α)² E − K)/(K − E)` with `K, E` at `m = e² = 1 − α²`.
//!
//! In terms of the cancellation-free differences of [`super::elliptic`], eq. 18 is
//! `β = −D2 / ((1 − m) D1)`, and `β − 1 = K m [1/2 − (2 − m) V] / ((1 − m) D1)` with `V` the AGM
//! tail: this removes the 0/0 of eq. 18 at `β → 1` (near-circular contacts). As `m → 0`,
//! `β ≈ 1 + 3m/4`, `α ≈ 1 − (2/3)(β − 1)`.
//!
//! * [`Method::Accurate`]: for `β − 1 ≤ 1e-3` ([`NEAR_CIRCLE_EPS`]) the series reversion of
//!   eq. 18 about the circle, `m = (4/3)ε − (14/9)ε² + …` (six terms, `ε = β − 1`), and `K, E`
//!   by their Maclaurin series; `β = 1` gives `α = 1` exactly. Above, Newton iteration on
//!   `g(v) = ln β(v) − ln β_target` in `v = ln α²`
//!   (nearly linear in `v` at both ends: `ln β ≈ −3v/4` for `β → 1`, `≈ −v − ln(ln(4/α) − 1)`
//!   for `β → ∞`), started from a piecewise polynomial fit of the exact root in `log10 β`
//!   (error 3.2e-10 in `v`), with the derivative in closed form from the same AGM evaluation,
//!   so that one AGM evaluation and one Newton step suffice over `1 ≤ β ≤ 1e8`, and the
//!   returned `K, E` are that AGM's, moved to the root to first order (the error left is
//!   `Δv² ~ 1e-19`). Both `m` and `m1 = α²` are updated separately so that each keeps full
//!   relative accuracy. Safeguard: the step is limited to `|Δv| ≤ 2`, and failure to converge
//!   in 12 steps returns [`Error::NotConverged`].
//!
//!   Cost, as ratios to the sphere Hertz–Mindlin formula in the same run
//!   (reference/charts/special_speed_accuracy.csv; callgrind instructions in brackets, from
//!   `examples/icount_special.rs`): 24× (422 instructions) over the 58 reference values of β,
//!   2.7× the paper fit (8.8×, 189). Where it goes, one chain: `ln β` (1.2×), the start
//!   polynomial (Estrin's form, 4 levels), `exp` (1.3×), the AGM (≈ 6×: 4–7 dependent square
//!   roots), one Newton step (one shared reciprocal for `1/(m1 D1)`, `1/D1`, `1/D2`, one
//!   division for the step), a final `√`. The near-circle branch skips all but the `√`.
//!   Valid `1 ≤ β ≤ 1e8`. Measured against `reference/vectors/ellipse_ratio.csv` (mpmath
//!   findroot on eq. 18 at 60 digits, 58 values of β from 1 + 2⁻⁵² to 1e8): max relative error
//!   1.8e-15 in α and 2.2e-16 in 1 − α (`kernels/tests/special_ellipse_ratio.rs`).
//! * [`Method::Paper`]: the fit of Antoine et al. (2006), paper eq. 28–29 and Table 4,
//!   `α = β^γ(x)`, with `x = (log10 β)²` — not `log10 β` as printed (reference/ERRATA.md
//!   item 4: with the printed `x` the fit is off by up to 3.3e-3 absolute, 59 % relative).
//!   The paper states an absolute error ≤ 5.86e-6 "for 1e-8 ≤ α ≤ 1e8", which cannot be
//!   meant literally (α ≤ 1); measured against the exact root it holds for `1 ≤ β ≤ 1e8`
//!   (max 1.7e-6 absolute, 5.8e-6 relative; see [`PAPER_BETA_MAX`]). One `ln`, one `exp`
//!   (`α = e^{γ ln β}`, `m1 = α²`), the A&S polynomials at the same `ln m1`.

use crate::error::Error;
use crate::math;
use crate::special::poly::estrin;
use crate::special::elliptic::{elliptic_agm, elliptic_paper_log, elliptic_small_m, EllipticKE};
use crate::Method;

/// Largest `β` accepted by both methods (the paper fit's validated range, and the range over
/// which the accurate solver is tested: `α ≈ 3.3e-5`, `m1 ≈ 1.1e-9` at `β = 1e8`).
pub const BETA_MAX: f64 = 1e8;

/// Upper end of the `β` range over which the paper fit meets its published 5.86e-6 bound
/// (measured, see the module documentation).
pub const PAPER_BETA_MAX: f64 = BETA_MAX;

/// Antoine et al. (2006) fit coefficients γ1…γ8 (paper Table 4).
const GAMMA: [f64; 8] = [
    0.40227436, 3.7491752e-2, 7.4855761e-4, 2.1667028e-6, 0.42678878, 4.2605401e-2, 9.0786922e-4,
    2.7868927e-6,
];

/// The semi-axis ratio and the elliptic integrals at the solution.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct EllipseRatio {
    /// `α = a/b ∈ (0, 1]`.
    pub alpha: f64,
    /// `m = e² = 1 − α²`.
    pub m: f64,
    /// `m1 = α²`.
    pub m1: f64,
    /// `K, E, D1, D2` at `m`, by the same method.
    pub ke: EllipticKE,
}

/// Semi-axis ratio `α` from `β = A/B`. Errors: `beta` outside `1 ≤ beta ≤ 1e8` (or NaN).
pub fn ellipse_ratio(beta: f64, method: Method) -> Result<EllipseRatio, Error> {
    if !(beta >= 1.0 && beta <= BETA_MAX) {
        return Err(Error::invalid("beta", beta, "1 <= beta <= 1e8"));
    }
    match method {
        Method::Paper => Ok(ellipse_ratio_paper(beta)),
        Method::Accurate => ellipse_ratio_accurate(beta),
    }
}

/// The paper fit's exponent `γ(β)` (eq. 29) with `x = (log10 β)²` (reference/ERRATA.md item 4:
/// the paper prints `x = log10 β`, which is off by up to 3.3e-3 in α).
#[inline(always)]
fn gamma_fit(ln_beta: f64) -> f64 {
    let l10 = ln_beta * core::f64::consts::LOG10_E;
    let x = l10 * l10;
    let g = &GAMMA;
    let num = estrin(&[1.0, g[0], g[1], g[2], g[3]], x);
    let den = estrin(&[1.0, g[4], g[5], g[6], g[7]], x);
    -2.0 * num / (3.0 * den)
}

/// Paper method without checks (`1 ≤ β ≤ 1e8`): `α = β^γ`, `K, E` by A&S at `m1 = α²`.
#[inline]
pub fn ellipse_ratio_paper(beta: f64) -> EllipseRatio {
    let lb = math::ln(beta);
    let ln_alpha = gamma_fit(lb) * lb;
    let v = 2.0 * ln_alpha; // ln α²
    let alpha = math::exp(ln_alpha); // α = β^γ: one exp, and m1 = α² without a sqrt
    let m1 = alpha * alpha;
    let m = if v > -1e-3 { neg_expm1(v) } else { 1.0 - m1 };
    EllipseRatio { alpha, m, m1, ke: elliptic_paper_log(m1, -v) }
}

/// `1 − e^v` for `v ≤ 0`, accurate also for small `|v|` (series below 1e-3: 5 terms leave
/// `|v|⁶/720 < 1.4e-21` relative).
#[inline(always)]
fn neg_expm1(v: f64) -> f64 {
    if v > -1e-3 {
        -v * (1.0 + v * (0.5 + v * (1.0 / 6.0 + v * (1.0 / 24.0 + v * (1.0 / 120.0)))))
    } else {
        1.0 - math::exp(v)
    }
}

/// `e^x − 1`, accurate for small `|x|`.
#[inline(always)]
fn expm1(x: f64) -> f64 {
    -neg_expm1_any(x)
}

#[inline(always)]
fn neg_expm1_any(v: f64) -> f64 {
    if math::abs(v) < 1e-3 {
        -v * (1.0 + v * (0.5 + v * (1.0 / 6.0 + v * (1.0 / 24.0 + v * (1.0 / 120.0)))))
    } else {
        1.0 - math::exp(v)
    }
}

/// Starting guess of the Newton iteration: `v = ln α² ≈ t P_k(u)`, `t = log10 β ∈ [0, 8]`,
/// `k = ⌊t⌋`, `u = 2(t − k) − 1`, with degree-9 polynomials fitted to the exact root
/// (reference/generate/special_fit_correction.py; max error of v 3.2e-10). One Newton step
/// then lands below round-off.
const START_POLY: [[f64; 10]; 8] = [
    [-3.0522484217095474, 0.03390349383013697, 0.013526730008178518, -0.0030003721500358087, -0.00027790614824484594, 0.0002101731182047626, -1.3933093665506122e-05, -1.1518068835027673e-05, 2.2349878247030984e-06, 3.8421489820156547e-07],
    [-2.9537446790497786, 0.054767944371788814, -0.0008570684005407614, -0.0011369355577827557, 0.00029275532766605413, -3.45294225377648e-05, -1.5512777593122936e-06, 1.6964499007927116e-06, -3.8270257541078824e-07, 3.3495809889605935e-08],
    [-2.8531151951648916, 0.044455664739192706, -0.0031657690468783863, 3.521039505442147e-05, 4.6032707679827264e-05, -1.1199633724664427e-05, 1.710136834104312e-06, -1.7743069331259652e-07, 5.139229461930161e-09, 2.4566960364752297e-09],
    [-2.7761180863476564, 0.03305043294427147, -0.002437751400780719, 0.00014677125985824085, -2.266332493290384e-06, -1.2648525362890122e-06, 2.8155628674446797e-07, -4.0963693248940945e-08, 4.778520188694051e-09, -4.3117690689278784e-10],
    [-2.718657000706212, 0.024926653695334037, -0.0016658909208071898, 0.00010668263460980205, -5.610632880744091e-06, 1.1446647836833827e-07, 2.6775743767418767e-08, -5.638501435765305e-09, 7.69489910270495e-10, -8.322494890197565e-11],
    [-2.6746987533508344, 0.019376129542577357, -0.0011476109367726797, 6.850630989741797e-05, -3.844775834188755e-06, 1.809529494746514e-07, -4.336141712294805e-09, -4.538271392063827e-10, 9.914183970650542e-11, -1.2084373617505542e-11],
    [-2.6400449293188695, 0.015498245828058916, -0.0008155874370091735, 4.416213811600851e-05, -2.3498161489664947e-06, 1.1727942200518823e-07, -5.02056342436914e-09, 1.3070156167690148e-10, 6.445543561388637e-12, -1.5198495000058942e-12],
    [-2.6119916380453434, 0.012699128185384921, -0.0005987391648026822, 2.9329815776755958e-05, -1.4389791981395705e-06, 6.880191993735576e-08, -3.093924723911911e-09, 1.2183446451648496e-10, -3.2614745598008738e-12, -8.352891880197683e-14],
];

#[inline(always)]
fn start_guess(ln_beta: f64) -> f64 {
    let t = ln_beta * core::f64::consts::LOG10_E;
    if !(t <= 8.0) {
        return 2.0 * gamma_fit(ln_beta) * ln_beta;
    }
    let k = if t < 7.0 { t as i32 as usize } else { 7 }; // t ≥ 0: floor, t = 8 in the last piece
    let u = 2.0 * (t - k as f64) - 1.0;
    t * estrin(&START_POLY[k], u)
}

/// Newton steps below this `|Δv|` end the iteration: the error left after the step is
/// `~ |g''/2g'| Δv² < 1e-15`, and the first-order update of `K, E, D1, D2` to the final point
/// leaves `~Δv²/2 < 5e-15` relative. From the Chebyshev start (`|Δv| ≤ 1.2e-8`) this takes one
/// AGM evaluation.
const NEWTON_DV_STOP: f64 = 1e-7;
/// Iteration budget (one step suffices from the starting guess over the whole range; more are
/// taken only beyond it, from the paper fit).
const NEWTON_MAX_ITER: u32 = 12;
/// Largest Newton step in `v = ln α²` (the safeguard; `v` spans only 0 … −21 over the range).
const NEWTON_DV_MAX: f64 = 2.0;

/// Below this `β − 1` the accurate method takes `m` from the series reversion of eq. 18 about
/// the circle, `m = Σ aₖ (β − 1)ᵏ` (six terms, [`NEAR_CIRCLE_M`]): the first omitted term leaves
/// 1.6e-18 relative at `β − 1 = 1e-3` (reference/generate/near_circular_series.py, checked there
/// against mpmath findroot at 40 digits). About a quarter of the cost of the Newton route.
pub const NEAR_CIRCLE_EPS: f64 = 1e-3;
/// `a₁ … a₆` of `m(β − 1)`: 4/3, −14/9, 31/18, −601/324, 7639/3888, −48013/23328 (exact
/// rationals from reference/generate/near_circular_series.py).
const NEAR_CIRCLE_M: [f64; 6] = [
    4.0 / 3.0, -14.0 / 9.0, 31.0 / 18.0, -601.0 / 324.0, 7639.0 / 3888.0, -48013.0 / 23328.0,
];

/// Accurate method without the range check (needs `1 ≤ β ≤ 1e8`).
#[inline]
pub fn ellipse_ratio_accurate(beta: f64) -> Result<EllipseRatio, Error> {
    if !(beta >= 1.0) {
        return Err(Error::invalid("beta", beta, "1 <= beta"));
    }
    let bt1 = beta - 1.0; // exact (Sterbenz) for β ≤ 2, and then relative to β anyway
    if bt1 <= NEAR_CIRCLE_EPS {
        // Near-circular (β = 1 gives m = 0, α = 1, K = E = π/2 exactly): m(β − 1) by the reverted series of eq. 18, K, E by Maclaurin series.
        let m = bt1 * estrin(&NEAR_CIRCLE_M, bt1);
        let m1 = 1.0 - m;
        return Ok(EllipseRatio { alpha: math::sqrt(m1), m, m1, ke: elliptic_small_m(m) });
    }
    let inv_beta = 1.0 / beta; // off the dependency chain: β is known before everything else
    // ln β (not log1p(β − 1)): β is the exact input, so ln is as accurate, and cheaper.
    let lbt = math::ln(beta);
    let v0 = start_guess(lbt);
    let mut m1 = math::exp(v0);
    let mut m = if v0 > -1e-3 { neg_expm1(v0) } else { 1.0 - m1 };
    let mut dv_last = f64::INFINITY;
    for _ in 0..NEWTON_MAX_ITER {
        let agm = elliptic_agm(m, m1);
        let EllipticKE { k, e: _, d1, d2 } = agm.ke;
        let v = agm.v;
        // One reciprocal for 1/(m1 D1), 1/D1 and 1/D2 (all O(1) but m1 ≥ 1e-9: no overflow).
        let q = 1.0 / (m1 * d1 * d2);
        let inv_m1d1 = d2 * q;
        let kv = k * v;
        let bm1 = k * m * (0.5 - (2.0 - m) * v) * inv_m1d1; // β − 1
        // g = ln(β(m)/β_t) = ln(1 + x), x = (β(m) − β_t)/β_t; near the root |x| ≤ 1e-7 and
        // three series terms are exact to 1e-28.
        let x = (bm1 - bt1) * inv_beta;
        let g = if math::abs(x) < 1e-4 { x * (1.0 - x * (0.5 - x * (1.0 / 3.0 - 0.25 * x))) } else { math::log1p(x) };
        // dg/dv = −m1 d ln β/dm = m1 K V/D2 + (D1 − 2KV)/(2 D1) − 1
        let dg = kv * (m1 * m1 * d1 * q) - kv * (m1 * inv_m1d1) - 0.5;
        let mut dv = -g / dg;
        if dv > NEWTON_DV_MAX { dv = NEWTON_DV_MAX; }
        if dv < -NEWTON_DV_MAX { dv = -NEWTON_DV_MAX; }
        let em1 = expm1(dv); // m1_new/m1 − 1
        if math::abs(dv) < NEWTON_DV_STOP {
            // First-order update of the integrals to the final point, dm = −m1 (e^{Δv} − 1):
            // dK = −D2/(2 m1) dm = (D2/2)(e^{Δv} − 1), dD1 = (D1 − 2KV)/(2 m1) dm, dD2 = dD1 − dK.
            let dk = 0.5 * d2 * em1;
            let dd1 = -(0.5 * d1 - kv) * em1;
            let m_new = m - m1 * em1;
            let m1_new = m1 + m1 * em1;
            let k_new = k + dk;
            let d1_new = d1 + dd1;
            let d2_new = d2 + dd1 - dk;
            let e_new = k_new - m_new * d1_new;
            return Ok(EllipseRatio {
                alpha: math::sqrt(m1_new),
                m: m_new,
                m1: m1_new,
                ke: EllipticKE { k: k_new, e: e_new, d1: d1_new, d2: d2_new },
            });
        }
        let dm = -m1 * em1; // change of m
        dv_last = dv;
        m += dm;
        m1 *= math::exp(dv);
        if !(m >= 0.0) { m = 0.0; }
    }
    Err(Error::NotConverged { what: "ellipse ratio (eq. 18)", iterations: NEWTON_MAX_ITER, residual: dv_last })
}
