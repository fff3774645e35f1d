//! Complete elliptic integrals of the first and second kind, `K(m)` and `E(m)`, `m = e²`,
//! and the cancellation-free differences `D1 = (K − E)/m`, `D2 = ((1 − m)K − E)/m`.
//!
//! Definitions (paper eq. 26): `K = ∫₀^{π/2} (1 − m sin²θ)^{-1/2} dθ`,
//! `E = ∫₀^{π/2} (1 − m sin²θ)^{1/2} dθ`; equivalently `D1 = ∫ sin²θ (1 − m sin²θ)^{-1/2}`,
//! `D2 = −∫ cos²θ (1 − m sin²θ)^{-1/2}`, so `D1 → π/4`, `D2 → −π/4` as `m → 0`.
//!
//! * [`Method::Accurate`]: the arithmetic–geometric mean (AGM) of Gauss, `K = π / (2 M(1, √m1))`,
//!   `K − E = K Σ 2^{n−1} c_n²` (Abramowitz & Stegun 17.6). The sum is carried as ratios
//!   `c_n²/m²` (each obtained from `c_{n+1} = c_n²/(4 a_{n+1})`), so that `D1`, `D2` and the
//!   derivatives used by the ellipse-ratio solver are formed without any difference of nearly
//!   equal numbers. Valid `0 ≤ m ≤ 1 − 1e-15` (`m1 = 1 − m ≥ 1e-15`). Measured against the
//!   mpmath reference (`reference/vectors/elliptic.csv`, 60 digits, two independent routes):
//!   max relative error 3.9e-16 (K), 7.1e-15 (E), 8.3e-16 (D1), 6.2e-15 (D2); the E and D2
//!   maxima are at m → 1, where `E = K − m D1` cancels by a factor ~K ≈ 18
//!   (`kernels/tests/special_elliptic.rs`). Cost 6.2× the sphere Hertz–Mindlin formula
//!   (123 callgrind instructions; one dependent `√` per AGM step: 4 steps at `m = 0.5`, 7 at
//!   `m1 = 1e-9`, 8 at `m1 = 1e-15`).
//!   For `m ≤ 1.5e-3`, [`elliptic_small_m`] (Maclaurin series) does the same without an AGM.
//! * [`Method::Paper`]: Abramowitz & Stegun 17.3.34 and 17.3.36 (the paper's Appendix 2, Table 4,
//!   with the complementary parameter `m1 = 1 − m`, see reference/ERRATA.md item 3); published
//!   absolute bounds 3e-5 (K) and 4e-5 (E), measured 2.98e-5 and 3.90e-5 (D1 1.8e-5,
//!   D2 4.7e-5 absolute). `D1` from the printed difference for `m ≥ 0.5`, from its Maclaurin
//!   series (14 terms, Estrin's form) below, because the difference is 0/0 at `m = 0`;
//!   `D2 = D1 − K`. Cost 2.4× the sphere formula (109 instructions, 40 of them the `ln`).
//!   Valid `0 ≤ m < 1`.

use crate::error::Error;
use crate::math;
use crate::special::poly::estrin;
use crate::Method;

/// `K`, `E` and the two differences `D1 = (K − E)/m`, `D2 = ((1 − m)K − E)/m` at one `m`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct EllipticKE {
    /// `K(m)`, complete elliptic integral of the first kind.
    pub k: f64,
    /// `E(m)`, complete elliptic integral of the second kind.
    pub e: f64,
    /// `D1 = (K − E)/m` (limit π/4 at m = 0).
    pub d1: f64,
    /// `D2 = ((1 − m)K − E)/m = D1 − K` (limit −π/4 at m = 0).
    pub d2: f64,
}

/// Largest `m` the accurate method accepts: the double nearest `1 − 1e-15`
/// (`m1 = 1 − m ≈ 1.0e-15`).
pub const M_MAX_ACCURATE: f64 = 1.0 - 1e-15;

/// `K, E, D1, D2` at parameter `m` (`m = e²`, not the modulus).
///
/// Errors: `m` outside `0 ≤ m ≤ 1 − 1e-15` (accurate) or `0 ≤ m < 1` (paper).
pub fn elliptic_ke(m: f64, method: Method) -> Result<EllipticKE, Error> {
    match method {
        Method::Accurate => {
            if !(m >= 0.0 && m <= M_MAX_ACCURATE) {
                return Err(Error::invalid("m", m, "0 <= m <= 1 - 1e-15"));
            }
            Ok(elliptic_agm(m, 1.0 - m).ke)
        }
        Method::Paper => {
            if !(m >= 0.0 && m < 1.0) {
                return Err(Error::invalid("m", m, "0 <= m < 1"));
            }
            Ok(elliptic_paper(1.0 - m))
        }
    }
}

/// Result of the AGM evaluation: the integrals and the series ratio `V = Σ 2^{n−1} c_n²/m²`
/// (`n ≥ 1`), which gives the derivatives `dD1/dm = (D1 − 2KV)/(2 m1)` and
/// `d(−D2)/dm = K V` without cancellation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipticAgm {
    /// The integrals.
    pub ke: EllipticKE,
    /// `V = (K − E − mK/2)/(m² K)`, the tail of the AGM sum (→ 1/16 as m → 0).
    pub v: f64,
}

/// Relative size of `c_n` below which the AGM has converged (`c_{n+1} ≈ c_n²/4`, so the next
/// term is below round-off once `c_n² < 2^-53`; 1e-9 gives `c_{n+1} < 3e-19`).
const AGM_C_STOP: f64 = 1e-9;

/// Accurate `K, E, D1, D2` (and `V`) from both `m` and `m1 = 1 − m`, each carried to full
/// relative accuracy by the caller (no input checks: needs `0 ≤ m`, `1e-300 < m1 ≤ 1`).
#[inline]
pub fn elliptic_agm(m: f64, m1: f64) -> EllipticAgm {
    let mut a = 1.0;
    let mut b = math::sqrt(m1);
    // c_0² = m. c_1 = (1 − √m1)/2 = m / (4 a_1) without cancellation.
    let mut c_sq = m; // c_n² for the current n (n = 0)
    let mut w = 0.0; // c_n² / m² for n ≥ 1
    let mut v = 0.0; // Σ_{n≥1} 2^{n−1} c_n² / m²
    let mut pow2 = 0.5; // 2^{n−1}
    for n in 0..12 {
        let a_next = 0.5 * (a + b);
        let b_next = math::sqrt(a * b);
        // c_{n+1}² = c_n⁴ / (16 a_{n+1}²); as a ratio to m²: one division per step.
        let r = 1.0 / (16.0 * a_next * a_next);
        w = if n == 0 { r } else { w * c_sq * r };
        c_sq = if n == 0 { m * m * r } else { c_sq * c_sq * r };
        pow2 *= 2.0;
        v += pow2 * w;
        a = a_next;
        b = b_next;
        if c_sq <= AGM_C_STOP * AGM_C_STOP * a * a {
            break;
        }
    }
    let _ = b;
    let k = core::f64::consts::FRAC_PI_2 / a;
    let u = m * v; // Σ_{n≥1} 2^{n−1} c_n² / m
    let d1 = k * (0.5 + u);
    let d2 = k * (u - 0.5);
    let e = k - m * d1;
    EllipticAgm { ke: EllipticKE { k, e, d1, d2 }, v }
}

/// A&S 17.3.34 coefficients (paper Table 4, α1…α6).
const AS_K: [f64; 6] = [1.3862944, 0.1119723, 0.0725296, 0.5, 0.1213478, 0.0288729];
/// A&S 17.3.36 coefficients (paper Table 4, β1…β5).
const AS_E: [f64; 5] = [1.0, 0.4630151, 0.1077812, 0.2452727, 0.0412496];

/// Below this `m` the paper method takes `D1`, `D2` from their Maclaurin series: the printed
/// differences `(K − E)/m` lose `(3e-5 + 4e-5)/m` absolute, which exceeds 1.4e-4 below 0.5,
/// while 14 series terms are within 2e-6 there (the terms fall as `0.5ⁿ/(πn)`), finer than
/// the A&S polynomials themselves.
pub const PAPER_SERIES_BELOW: f64 = 0.5;
const SERIES_TERMS: usize = 14;

/// Maclaurin coefficients of `D1`, `(π/2) c_n² (2n+1)/(2n+2)` with `c_n = (2n−1)!!/(2n)!!`;
/// computed at compile time from the recurrence `c_{n+1} = c_n (2n+1)/(2n+2)`.
const SERIES_D1: [f64; SERIES_TERMS] = {
    let mut d1 = [0.0; SERIES_TERMS];
    let mut c = 1.0f64;
    let mut n = 0;
    while n < SERIES_TERMS {
        let nn = n as f64;
        d1[n] = core::f64::consts::FRAC_PI_2 * c * c * (2.0 * nn + 1.0) / (2.0 * nn + 2.0);
        c = c * (2.0 * nn + 1.0) / (2.0 * nn + 2.0);
        n += 1;
    }
    d1
};

/// The paper's `K, E` (A&S 17.3.34/36) from `m1 = 1 − m` (no checks: `0 < m1 ≤ 1`), and
/// `D1`, `D2` as described in the module documentation.
#[inline]
pub fn elliptic_paper(m1: f64) -> EllipticKE {
    elliptic_paper_log(m1, -math::ln(m1))
}

/// [`elliptic_paper`] with `ln(1/m1)` supplied by the caller (the ellipse-ratio fit has it).
///
/// `D2 = D1 − K` in both branches (algebraically the printed `((1 − m)K − E)/m`; no
/// cancellation, `D1 ≈ π/4` against `K ≥ π/2`), so only one series, or one division by `m`,
/// is needed; the reciprocal `1/m` does not wait for `K` and `E`.
#[inline]
pub fn elliptic_paper_log(m1: f64, l: f64) -> EllipticKE {
    let k = AS_K[0] + m1 * (AS_K[1] + m1 * AS_K[2]) + (AS_K[3] + m1 * (AS_K[4] + m1 * AS_K[5])) * l;
    let e = AS_E[0] + m1 * (AS_E[1] + m1 * AS_E[2]) + m1 * (AS_E[3] + m1 * AS_E[4]) * l;
    let m = 1.0 - m1;
    let d1 = if m < PAPER_SERIES_BELOW { estrin(&SERIES_D1, m) } else { (k - e) * (1.0 / m) };
    EllipticKE { k, e, d1, d2: d1 - k }
}

/// Terms of the near-circle series of [`elliptic_small_m`]: for `m ≤` [`SMALL_M_MAX`] the first
/// omitted terms are `(π/2) c_7² m⁷ < 5e-22`, i.e. below 1e-21 relative.
const SMALL_M_TERMS: usize = 7;
/// Largest `m` for which [`elliptic_small_m`] is used (the ellipse ratio at `β − 1 ≤ 1e-3`
/// gives `m ≤ 1.34e-3`).
pub const SMALL_M_MAX: f64 = 1.5e-3;
/// Maclaurin coefficients of `K`, `(π/2) c_n²`.
const SMALL_K: [f64; SMALL_M_TERMS] = {
    let mut k = [0.0; SMALL_M_TERMS];
    let mut c = 1.0f64;
    let mut n = 0;
    while n < SMALL_M_TERMS {
        let nn = n as f64;
        k[n] = core::f64::consts::FRAC_PI_2 * c * c;
        c = c * (2.0 * nn + 1.0) / (2.0 * nn + 2.0);
        n += 1;
    }
    k
};
const SMALL_D1: [f64; SMALL_M_TERMS] = {
    let mut d = [0.0; SMALL_M_TERMS];
    let mut n = 0;
    while n < SMALL_M_TERMS { d[n] = SERIES_D1[n]; n += 1; }
    d
};

/// Accurate `K, E, D1, D2` for `0 ≤ m ≤` [`SMALL_M_MAX`] by their Maclaurin series (7 terms,
/// Estrin's form; `D2 = D1 − K`, `E = K − m D1`, neither cancels): the near-circular contacts
/// without an AGM. Agrees with [`elliptic_agm`] to 2 ulps (`kernels/tests/special_elliptic.rs`).
#[inline]
pub fn elliptic_small_m(m: f64) -> EllipticKE {
    let k = estrin(&SMALL_K, m);
    let d1 = estrin(&SMALL_D1, m);
    EllipticKE { k, e: k - m * d1, d1, d2: d1 - k }
}

/// `D1`, `D2` by the naive differences of `K` and `E` (accurate values): kept only to show,
/// in tests and the speed–accuracy table, how they fail as `m → 0` (relative error ≈ 1e-16/m).
pub fn elliptic_d_naive(m: f64) -> Result<(f64, f64), Error> {
    let ke = elliptic_ke(m, Method::Accurate)?;
    Ok(((ke.k - ke.e) / m, ((1.0 - m) * ke.k - ke.e) / m))
}
