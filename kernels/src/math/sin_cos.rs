//! Sine and cosine of small angles by their Taylor polynomials, and the rotation pair of the
//! DLM step ([`sin_cos_half`]): `sin`, `cos` of `θ/2` and of `θ` from one evaluation. The
//! same arithmetic in `std` and `no_std` builds (additions and multiplications only, no fused
//! multiply-add), so the results do not depend on the platform's libm or on the CPU's
//! features; beyond [`SIN_COS_POLY_MAX`] the backend's `sin_cos` is taken.
//!
//! Method: for `|x| ≤ 1/16`, `sin x = x + x³ P(x²)` with `P` the Taylor terms up to `x⁹/9!`
//! (first omitted term relative `x¹⁰/11! ≤ 2.2e-20`) and `cos x = 1 + x² Q(x²)` with `Q` up to
//! `x⁸/8!` (omitted `x¹⁰/10! ≤ 2.5e-19`); the correction terms are at most `x²/6 ≤ 6.5e-4`
//! (resp. `x²/2 ≤ 2e-3`) of the result, so their rounding is a small fraction of an ulp and
//! the last addition's half ulp dominates. The double angle follows as `sin θ = 2 sin(θ/2)
//! cos(θ/2)`, `cos θ = 1 − 2 sin²(θ/2)`.
//!
//! Measured against 60-digit mpmath values at 3 911 angles (`reference/vectors/sin_cos_half.csv`,
//! `kernels/tests/math_sin_cos.rs`), bounds in [`crate::tol::SIN_COS_HALF_ULP`] and
//! [`crate::tol::SIN_COS_DOUBLE_ULP`].

/// `|x|` up to which [`sin_cos_small`] evaluates its polynomials (the DEM rotation sub-steps
/// turn by `|ω| h/2`, far below; larger angles take the backend's `sin_cos`).
pub const SIN_COS_POLY_MAX: f64 = 0.0625;

/// `(−1)^i/(2i+1)!`, i = 1..4, and `(−1)^i/(2i)!`, i = 1..4 (each correctly rounded: one
/// division of exact integers).
const S1: f64 = -1.0 / 6.0;
const S2: f64 = 1.0 / 120.0;
const S3: f64 = -1.0 / 5040.0;
const S4: f64 = 1.0 / 362_880.0;
const C1: f64 = -0.5;
const C2: f64 = 1.0 / 24.0;
const C3: f64 = -1.0 / 720.0;
const C4: f64 = 1.0 / 40_320.0;

/// `(sin x, cos x)`: Taylor polynomials for `|x| ≤` [`SIN_COS_POLY_MAX`], the backend's
/// `sin_cos` otherwise (and for NaN).
#[inline(always)]
pub fn sin_cos_small(x: f64) -> (f64, f64) {
    if !(super::abs(x) <= SIN_COS_POLY_MAX) {
        return sin_cos_cold(x);
    }
    let z = x * x;
    let s = x + (x * z) * (S1 + z * (S2 + z * (S3 + z * S4)));
    let c = 1.0 + z * (C1 + z * (C2 + z * (C3 + z * C4)));
    // sin(±0) = ±0 as the backend gives it (the sum above turns −0 into +0).
    (if x == 0.0 { x } else { s }, c)
}

#[cold]
#[inline(never)]
fn sin_cos_cold(x: f64) -> (f64, f64) { super::sin_cos(x) }

/// `((sin θ/2, cos θ/2), (sin θ, cos θ))`: a rotation by `θ` as a quaternion half angle and as
/// a matrix angle from one [`sin_cos_small`] of `θ/2` (`sin θ = 2 s c`, `cos θ = 1 − 2 s²`;
/// `c² + s² = 1` to rounding for both pairs).
#[inline(always)]
pub fn sin_cos_half(theta: f64) -> ((f64, f64), (f64, f64)) {
    let (s, c) = sin_cos_small(0.5 * theta);
    ((s, c), (2.0 * (s * c), 1.0 - 2.0 * (s * s)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_values() {
        assert_eq!(sin_cos_small(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_small(-0.0).0.to_bits(), (-0.0f64).to_bits());
        assert_eq!(sin_cos_small(5e-324), (5e-324, 1.0));
        assert_eq!(sin_cos_half(0.0), ((0.0, 1.0), (0.0, 1.0)));
        let ((sh, _), (s, _)) = sin_cos_half(-0.0);
        assert!(sh.to_bits() == (-0.0f64).to_bits() && s.to_bits() == (-0.0f64).to_bits());
        let (s, c) = sin_cos_small(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }
}
