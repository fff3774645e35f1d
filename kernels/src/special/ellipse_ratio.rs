//! The contact-ellipse semi-axis ratio `α = a/b ≤ 1` from the ratio of relative curvatures
//! `β = A/B ≥ 1` (paper eq. 18): `β = ((1/α)² E − K)/(K − E)` with `K, E` at `m = e² = 1 − α²`.
//!
//! In terms of the cancellation-free differences of [`super::elliptic`], eq. 18 is
//! `β = −D2 / ((1 − m) D1)`, and `β − 1 = K m [1/2 − (2 − m) V] / ((1 − m) D1)` with `V` the AGM
//! tail: this removes the 0/0 of eq. 18 at `β → 1` (near-circular contacts). As `m → 0`,
//! `β ≈ 1 + 3m/4`, `α ≈ 1 − (2/3)(β − 1)`.
//!
//! * [`Method::Accurate`]: Newton iteration on `g(v) = ln β(v) − ln β_target` in `v = ln α²`
//!   (nearly linear in `v` at both ends: `ln β ≈ −3v/4` for `β → 1`, `≈ −v − ln(ln(4/α) − 1)`
//!   for `β → ∞`), started from the paper fit, with the derivative in closed form from the
//!   same AGM evaluation; both `m` and `m1 = α²` are updated separately so that each keeps full
//!   relative accuracy. Safeguard: the step is limited to `|Δv| ≤ 2`, and failure to converge
//!   in 12 steps returns [`Error::NotConverged`]. `β = 1` gives `α = 1` exactly.
//!   Valid `1 ≤ β ≤ 1e8`. Measured against `reference/vectors/ellipse_ratio.csv` (mpmath
//!   findroot on eq. 18 at 60 digits): max relative error 3.3e-16 (`kernels/tests/special_ellipse_ratio.rs`).
//! * [`Method::Paper`]: the fit of Antoine et al. (2006), paper eq. 28–29 and Table 4,
//!   `α = β^γ(x)`, with `x = (log10 β)²` — not `log10 β` as printed (reference/ERRATA.md
//!   item 4: with the printed `x` the fit is off by up to 3.3e-3 absolute, 59 % relative).
//!   The paper states an absolute error ≤ 5.86e-6 "for 1e-8 ≤ α ≤ 1e8", which cannot be
//!   meant literally (α ≤ 1); measured against the exact root it holds for `1 ≤ β ≤ 1e8`
//!   (max 1.7e-6 absolute, 5.8e-6 relative; see [`PAPER_BETA_MAX`]).

use crate::error::Error;
use crate::math;
use crate::special::elliptic::{elliptic_agm, elliptic_paper, EllipticKE};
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
    let num = 1.0 + x * (g[0] + x * (g[1] + x * (g[2] + x * g[3])));
    let den = 1.0 + x * (g[4] + x * (g[5] + x * (g[6] + x * g[7])));
    -2.0 * num / (3.0 * den)
}

/// Paper method without checks (`1 ≤ β ≤ 1e8`): `α = β^γ`, `K, E` by A&S at `m1 = α²`.
#[inline]
pub fn ellipse_ratio_paper(beta: f64) -> EllipseRatio {
    let lb = math::ln(beta);
    let v = 2.0 * gamma_fit(lb) * lb; // ln α²
    let m1 = math::exp(v);
    let m = neg_expm1(v);
    let alpha = math::sqrt(m1);
    EllipseRatio { alpha, m, m1, ke: elliptic_paper(m1) }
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

/// Newton steps below this `|Δv|` end the iteration: the next step would be `~Δv²` (1e-18),
/// below round-off; the last step is applied by a first-order update of `K, E, D1, D2`.
const NEWTON_DV_STOP: f64 = 1e-9;
/// Iteration budget (2 steps suffice from the paper fit over the whole range).
const NEWTON_MAX_ITER: u32 = 12;
/// Largest Newton step in `v = ln α²` (the safeguard; `v` spans only 0 … −21 over the range).
const NEWTON_DV_MAX: f64 = 2.0;

/// Accurate method without the range check (needs `1 ≤ β ≤ 1e8`).
#[inline]
pub fn ellipse_ratio_accurate(beta: f64) -> Result<EllipseRatio, Error> {
    if !(beta >= 1.0) {
        return Err(Error::invalid("beta", beta, "1 <= beta"));
    }
    if beta == 1.0 {
        let ke = elliptic_agm(0.0, 1.0).ke;
        return Ok(EllipseRatio { alpha: 1.0, m: 0.0, m1: 1.0, ke });
    }
    let lbt = math::log1p(beta - 1.0);
    let v0 = 2.0 * gamma_fit(lbt) * lbt;
    let mut m1 = math::exp(v0);
    let mut m = neg_expm1(v0);
    let mut dv_last = f64::INFINITY;
    for _ in 0..NEWTON_MAX_ITER {
        let agm = elliptic_agm(m, m1);
        let EllipticKE { k, e: _, d1, d2 } = agm.ke;
        let v = agm.v;
        let bm1 = k * m * (0.5 - (2.0 - m) * v) / (m1 * d1); // β − 1
        let g = math::log1p(bm1) - lbt;
        // dg/dv = −m1 d ln β/dm
        let dg = -m1 * k * v / (-d2) + (d1 - 2.0 * k * v) / (2.0 * d1) - 1.0;
        let mut dv = -g / dg;
        if dv > NEWTON_DV_MAX { dv = NEWTON_DV_MAX; }
        if dv < -NEWTON_DV_MAX { dv = -NEWTON_DV_MAX; }
        let dm = -m1 * expm1(dv); // change of m
        if math::abs(dv) < NEWTON_DV_STOP {
            // First-order update of the integrals to the final point:
            // dK/dm = −D2/(2 m1), dE/dm = −D1/2, dD1/dm = (D1 − 2KV)/(2 m1), dD2 = dD1 − dK.
            let dk = -d2 / (2.0 * m1) * dm;
            let dd1 = (d1 - 2.0 * k * v) / (2.0 * m1) * dm;
            let m_new = m + dm;
            let m1_new = m1 + m1 * expm1(dv);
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
        dv_last = dv;
        m += dm;
        m1 *= math::exp(dv);
        if !(m >= 0.0) { m = 0.0; }
    }
    Err(Error::NotConverged { what: "ellipse ratio (eq. 18)", iterations: NEWTON_MAX_ITER, residual: dv_last })
}
