//! The math backend, chosen in one place: the platform's libm through `std` when the `std`
//! feature is on, the pure-Rust `libm` crate otherwise. Every kernel calls these functions,
//! never `f64::sqrt` and friends directly, so that `no_std` builds stay identical in meaning.
//! [`exp2`] and [`log2`] are the crate's own (table and polynomial, `math/exp2_log2.rs`),
//! bit-identical in both builds, and so are [`sin_cos_small`] and [`sin_cos_half`] (Taylor
//! polynomials for small angles, `math/sin_cos.rs`; the DEM rotation step's) and
//! [`atan2_first_quadrant`] (table and polynomial, `math/atan.rs`; the contact's angle ω).

#![allow(missing_docs)]

mod exp2_log2;
mod exp2_log2_table;
mod sin_cos;
mod atan;
pub use atan::atan2_first_quadrant;
pub use exp2_log2::{exp2, exp2_pair, log2, log2_pair};
pub use sin_cos::{sin_cos_half, sin_cos_small, SIN_COS_POLY_MAX};

#[cfg(feature = "std")]
mod backend {
    #[inline(always)] pub fn sqrt(x: f64) -> f64 { x.sqrt() }
    #[inline(always)] pub fn cbrt(x: f64) -> f64 { x.cbrt() }
    #[inline(always)] pub fn powf(x: f64, y: f64) -> f64 { x.powf(y) }
    #[inline(always)] pub fn powi(x: f64, n: i32) -> f64 { x.powi(n) }
    #[inline(always)] pub fn exp(x: f64) -> f64 { x.exp() }
    #[inline(always)] pub fn ln(x: f64) -> f64 { x.ln() }
    #[inline(always)] pub fn log10(x: f64) -> f64 { x.log10() }
    #[inline(always)] pub fn log1p(x: f64) -> f64 { x.ln_1p() }
    #[inline(always)] pub fn sin(x: f64) -> f64 { x.sin() }
    #[inline(always)] pub fn cos(x: f64) -> f64 { x.cos() }
    #[inline(always)] pub fn sin_cos(x: f64) -> (f64, f64) { x.sin_cos() }
    #[inline(always)] pub fn tan(x: f64) -> f64 { x.tan() }
    #[inline(always)] pub fn atan2(y: f64, x: f64) -> f64 { y.atan2(x) }
    #[inline(always)] pub fn asin(x: f64) -> f64 { x.asin() }
    #[inline(always)] pub fn acos(x: f64) -> f64 { x.acos() }
    #[inline(always)] pub fn atan(x: f64) -> f64 { x.atan() }
    #[inline(always)] pub fn hypot(x: f64, y: f64) -> f64 { x.hypot(y) }
    #[inline(always)] pub fn lgamma(x: f64) -> f64 { libm::lgamma(x) }
    #[inline(always)] pub fn tgamma(x: f64) -> f64 { libm::tgamma(x) }
}

#[cfg(not(feature = "std"))]
mod backend {
    #[inline(always)] pub fn sqrt(x: f64) -> f64 { libm::sqrt(x) }
    #[inline(always)] pub fn cbrt(x: f64) -> f64 { libm::cbrt(x) }
    #[inline(always)] pub fn powf(x: f64, y: f64) -> f64 { libm::pow(x, y) }
    #[inline(always)] pub fn powi(x: f64, n: i32) -> f64 { libm::pow(x, n as f64) }
    #[inline(always)] pub fn exp(x: f64) -> f64 { libm::exp(x) }
    #[inline(always)] pub fn ln(x: f64) -> f64 { libm::log(x) }
    #[inline(always)] pub fn log10(x: f64) -> f64 { libm::log10(x) }
    #[inline(always)] pub fn log1p(x: f64) -> f64 { libm::log1p(x) }
    #[inline(always)] pub fn sin(x: f64) -> f64 { libm::sin(x) }
    #[inline(always)] pub fn cos(x: f64) -> f64 { libm::cos(x) }
    #[inline(always)] pub fn sin_cos(x: f64) -> (f64, f64) { libm::sincos(x) }
    #[inline(always)] pub fn tan(x: f64) -> f64 { libm::tan(x) }
    #[inline(always)] pub fn atan2(y: f64, x: f64) -> f64 { libm::atan2(y, x) }
    #[inline(always)] pub fn asin(x: f64) -> f64 { libm::asin(x) }
    #[inline(always)] pub fn acos(x: f64) -> f64 { libm::acos(x) }
    #[inline(always)] pub fn atan(x: f64) -> f64 { libm::atan(x) }
    #[inline(always)] pub fn hypot(x: f64, y: f64) -> f64 { libm::hypot(x, y) }
    #[inline(always)] pub fn lgamma(x: f64) -> f64 { libm::lgamma(x) }
    #[inline(always)] pub fn tgamma(x: f64) -> f64 { libm::tgamma(x) }
}

pub use backend::*;

/// `|x|` without a backend call.
#[inline(always)]
pub fn abs(x: f64) -> f64 { f64::from_bits(x.to_bits() & !(1u64 << 63)) }

/// `f64::signum` without std: ±1 with the sign bit of `x` (so −1 for −0.0), NaN for NaN.
#[inline(always)]
pub fn signum(x: f64) -> f64 { if x.is_nan() { f64::NAN } else { f64::from_bits((x.to_bits() & (1u64 << 63)) | 1f64.to_bits()) } }

/// `sign(t)·|t|^e`, the signed power of the superellipsoid parametrisation.
#[inline]
pub fn signed_pow(t: f64, e: f64) -> f64 {
    if t == 0.0 { 0.0 } else { let p = powf(abs(t), e); if t < 0.0 { -p } else { p } }
}

/// π, re-exported for convenience.
pub const PI: f64 = core::f64::consts::PI;

#[cfg(test)]
mod tests {
    #[test]
    fn signum_is_the_std_one() {
        for x in [0.0, -0.0, 1e-310, -1e-310, 2.5, -2.5, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MIN_POSITIVE] {
            assert_eq!(super::signum(x).to_bits(), f64::signum(x).to_bits(), "{x}");
        }
        assert!(super::signum(f64::NAN).is_nan());
    }
}
