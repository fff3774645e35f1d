//! `2^y` and `log2 x` by a 128-entry table and a short polynomial, the same arithmetic in `std`
//! and `no_std` builds (integer bit operations, additions and multiplications only: no
//! backend call, no fused multiply-add), inlined into the superellipsoid support map, where
//! the platform's `exp`/`ln` were a third of a warm contact's instructions.
//!
//! Method (the classic table-driven scheme, e.g. Tang, ACM TOMS 15, 1989; Muller, *Elementary
//! Functions*, ch. 6), with the tables of `exp2_log2_table.rs` (correctly rounded, from
//! `reference/generate/exp2_log2_reference.py`):
//! - `exp2`: `y = n/128 + r`, `n = round(128 y)` (by the 1.5·2^45 shift, exact), `|r| ≤ 1/256`;
//!   `2^y = 2^⌊n/128⌋ · T[n mod 128] · (1 + P(r))`, `P` the degree-5 Taylor polynomial of
//!   `2^r − 1` (truncation `(r ln 2)^6/720 ≤ 5.4e-19`).
//! - `log2`: `x = 2^e m`, `m ∈ [1, 2)`, `j = round(128 (m − 1)) ∈ [0, 128]`, `c_j = 1 + j/128`,
//!   `r = (m − c_j)/c_j` (`m − c_j` exact, `|r| ≤ 1/256`); `log2 x = e + log2 c_j + Q(r)`, `Q`
//!   the degree-6 Taylor polynomial of `log2(1 + r)` (truncation `r^7/(7 ln 2) ≤ 2.9e-18`).
//!   `c_0 = 1` and `c_128 = 2` make `log2(2^e) = e` exact and keep the relative accuracy on
//!   both sides of `x = 1` (no cancellation of `e + log2 c_j` there).
//!
//! Measured against 60-digit mpmath values at 5 006 doubles (`reference/vectors/exp2_log2.csv`,
//! `kernels/tests/math_exp2_log2.rs`), bounds in [`crate::tol`]: `exp2` within
//! [`crate::tol::EXP2_ULP`] ulp on the normal range; `log2` within
//! [`crate::tol::LOG2_ABS`]` · max(1, |log2 x|)` absolute (the error that matters for a power
//! `2^(k log2 a)`);
//! the powers `2^(k log2 a)` of the support map within [`crate::tol::POW2_REL_PER_LOG`]`·(1 +
//! |k log2 a|)` relative. Outside the fast range (`exp2`: `y ∉ (−1020, 1020)`; `log2`: zero,
//! subnormal, negative, infinite or NaN `x`) a cold path scales into it or returns the limit:
//! `exp2(−∞) = 0`, `exp2(y ≥ 1024) = ∞`, results below 2^-1022 are subnormal (two roundings),
//! `log2(0) = −∞`, `log2(x < 0) = NaN`, `log2(∞) = ∞`; NaN in, NaN out.

use super::exp2_log2_table::{EXP2, LOG2_C, LOG2_INV};

/// 1.5·2^45: adding it rounds to a multiple of 2^-7 (its ulp) and leaves `round(128 y)` in the
/// low bits of the sum.
const SHIFT: f64 = 52_776_558_133_248.0;
/// `ln(2)^i / i!`, i = 1..5 (correctly rounded).
const E1: f64 = 0.6931471805599453;
const E2: f64 = 0.24022650695910072;
const E3: f64 = 0.05550410866482158;
const E4: f64 = 0.009618129107628477;
const E5: f64 = 0.0013333558146428443;
/// `(−1)^(i+1) / (i ln 2)`, i = 1..6 (correctly rounded).
const L1: f64 = 1.4426950408889634;
const L2: f64 = -0.7213475204444817;
const L3: f64 = 0.4808983469629878;
const L4: f64 = -0.36067376022224085;
const L5: f64 = 0.28853900817779266;
const L6: f64 = -0.2404491734814939;

/// `2^y`. See the module documentation for the method and its measured accuracy.
#[inline(always)]
pub fn exp2(y: f64) -> f64 {
    if !(f64::from_bits(y.to_bits() & !(1u64 << 63)) < 1020.0) {
        return exp2_cold(y);
    }
    exp2_core(y)
}

/// `2^y` for `|y| < 1021` (result normal).
#[inline(always)]
fn exp2_core(y: f64) -> f64 {
    let t = y + SHIFT;
    let n = t.to_bits().wrapping_sub(SHIFT.to_bits()) as i64;
    let r = y - (t - SHIFT);
    let tj = f64::from_bits(EXP2[(n & 127) as usize]);
    // P(r) = r (E1 + r E2 + r² (E3 + r E4) + r⁴ E5), split for a shorter dependency chain.
    let r2 = r * r;
    let p = r * ((E1 + r * E2) + r2 * ((E3 + r * E4) + r2 * E5));
    let v = tj + tj * p;
    f64::from_bits(v.to_bits().wrapping_add(((n >> 7) as u64) << 52))
}

#[cold]
#[inline(never)]
fn exp2_cold(y: f64) -> f64 {
    if y.is_nan() {
        y
    } else if y >= 1024.0 {
        f64::INFINITY
    } else if y < -1075.0 {
        0.0
    } else if y > 0.0 {
        exp2_core(y - 64.0) * 18_446_744_073_709_551_616.0
    } else {
        exp2_core(y + 64.0) * (1.0 / 18_446_744_073_709_551_616.0)
    }
}

/// `log2 x`. See the module documentation for the method and its measured accuracy.
#[inline(always)]
pub fn log2(x: f64) -> f64 {
    let b = x.to_bits();
    // Positive normal finite x only: 0x0010… ≤ b < 0x7ff0….
    if b.wrapping_sub(0x0010_0000_0000_0000) >= 0x7fe0_0000_0000_0000 {
        return log2_cold(x);
    }
    log2_core(b)
}

/// `log2` of the positive normal double with bits `b`.
#[inline(always)]
fn log2_core(b: u64) -> f64 {
    let e = ((b >> 52) as i64 - 1023) as f64;
    // j = round(128 (m − 1)) from the top 8 bits of the fraction.
    let j = ((((b >> 44) & 255) + 1) >> 1) as usize;
    let m = f64::from_bits((b & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    // c_j = 1 + j/128 (its bits: j in the top 7 fraction bits; j = 128 carries into the
    // exponent, 2.0) is exact, and m − c_j (|·| ≤ 1/256, both in [1, 2]) too.
    let cj = f64::from_bits(0x3ff0_0000_0000_0000 + ((j as u64) << 45));
    let r = (m - cj) * f64::from_bits(LOG2_INV[j]);
    let r2 = r * r;
    // Q(r) = r (L1 + r L2 + r² (L3 + r L4) + r⁴ (L5 + r L6)).
    let q = r * ((L1 + r * L2) + r2 * ((L3 + r * L4) + r2 * (L5 + r * L6)));
    (e + f64::from_bits(LOG2_C[j])) + q
}

#[cold]
#[inline(never)]
fn log2_cold(x: f64) -> f64 {
    if x.is_nan() || x < 0.0 {
        f64::NAN
    } else if x == 0.0 {
        f64::NEG_INFINITY
    } else if x == f64::INFINITY {
        x
    } else {
        // Subnormal: scale by 2^64 into the normal range (exact).
        log2_core((x * 18_446_744_073_709_551_616.0).to_bits()) - 64.0
    }
}

/// [`exp2`] of two arguments, the same operations lane by lane (bit-identical results), written
/// so that the compiler can keep both lanes in one SIMD register.
#[inline(always)]
pub fn exp2_pair(y0: f64, y1: f64) -> (f64, f64) {
    let fast = |y: f64| f64::from_bits(y.to_bits() & !(1u64 << 63)) < 1020.0;
    if !(fast(y0) & fast(y1)) {
        return (exp2(y0), exp2(y1));
    }
    let (t0, t1) = (y0 + SHIFT, y1 + SHIFT);
    let (n0, n1) = (t0.to_bits().wrapping_sub(SHIFT.to_bits()), t1.to_bits().wrapping_sub(SHIFT.to_bits()));
    let (r0, r1) = (y0 - (t0 - SHIFT), y1 - (t1 - SHIFT));
    let (j0, j1) = (f64::from_bits(EXP2[(n0 & 127) as usize]), f64::from_bits(EXP2[(n1 & 127) as usize]));
    let (s0, s1) = (r0 * r0, r1 * r1);
    let p0 = r0 * ((E1 + r0 * E2) + s0 * ((E3 + r0 * E4) + s0 * E5));
    let p1 = r1 * ((E1 + r1 * E2) + s1 * ((E3 + r1 * E4) + s1 * E5));
    let (v0, v1) = (j0 + j0 * p0, j1 + j1 * p1);
    // Arithmetic shift of the two's-complement n by 7, then into the exponent field.
    let (e0, e1) = ((((n0 as i64) >> 7) as u64) << 52, (((n1 as i64) >> 7) as u64) << 52);
    (f64::from_bits(v0.to_bits().wrapping_add(e0)), f64::from_bits(v1.to_bits().wrapping_add(e1)))
}

/// [`log2`] of two arguments, the same operations lane by lane (bit-identical results; the
/// exponent converted by the 2^52 bias trick instead of an integer conversion, exact).
#[inline(always)]
pub fn log2_pair(x0: f64, x1: f64) -> (f64, f64) {
    let (b0, b1) = (x0.to_bits(), x1.to_bits());
    let slow = |b: u64| b.wrapping_sub(0x0010_0000_0000_0000) >= 0x7fe0_0000_0000_0000;
    if slow(b0) | slow(b1) {
        return (log2(x0), log2(x1));
    }
    // e + 1023 + 2^52 as a double, minus 2^52 + 1023: exact.
    const BIAS: f64 = 4_503_599_627_371_519.0; // 2^52 + 1023
    let (e0, e1) = (f64::from_bits(0x4330_0000_0000_0000 | (b0 >> 52)) - BIAS, f64::from_bits(0x4330_0000_0000_0000 | (b1 >> 52)) - BIAS);
    let (j0, j1) = ((((b0 >> 44) & 255) + 1) >> 1, (((b1 >> 44) & 255) + 1) >> 1);
    let (m0, m1) = (f64::from_bits((b0 & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000), f64::from_bits((b1 & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000));
    let (c0, c1) = (f64::from_bits(0x3ff0_0000_0000_0000 + (j0 << 45)), f64::from_bits(0x3ff0_0000_0000_0000 + (j1 << 45)));
    let (r0, r1) = ((m0 - c0) * f64::from_bits(LOG2_INV[j0 as usize]), (m1 - c1) * f64::from_bits(LOG2_INV[j1 as usize]));
    let (s0, s1) = (r0 * r0, r1 * r1);
    let q0 = r0 * ((L1 + r0 * L2) + s0 * ((L3 + r0 * L4) + s0 * (L5 + r0 * L6)));
    let q1 = r1 * ((L1 + r1 * L2) + s1 * ((L3 + r1 * L4) + s1 * (L5 + r1 * L6)));
    ((e0 + f64::from_bits(LOG2_C[j0 as usize])) + q0, (e1 + f64::from_bits(LOG2_C[j1 as usize])) + q1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn special_values() {
        assert_eq!(exp2(0.0), 1.0);
        assert_eq!(exp2(-0.0), 1.0);
        assert_eq!(exp2(1.0), 2.0);
        assert_eq!(exp2(-1.0), 0.5);
        assert_eq!(exp2(-1074.0), f64::from_bits(1));
        assert_eq!(exp2(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp2(-2000.0), 0.0);
        assert_eq!(exp2(1024.0), f64::INFINITY);
        assert!(exp2(f64::NAN).is_nan());
        assert_eq!(log2(1.0), 0.0);
        assert_eq!(log2(2.0), 1.0);
        assert_eq!(log2(0.5), -1.0);
        assert_eq!(log2(f64::from_bits(1)), -1074.0);
        assert_eq!(log2(0.0), f64::NEG_INFINITY);
        assert_eq!(log2(f64::INFINITY), f64::INFINITY);
        assert!(log2(-1.0).is_nan() && log2(f64::NAN).is_nan() && log2(-0.0).is_infinite());
    }

    /// Exact powers of two both ways.
    #[test]
    fn powers_of_two_are_exact() {
        let pow2 = |e: i32| if e >= -1022 { f64::from_bits(((e + 1023) as u64) << 52) } else { f64::from_bits(1u64 << (e + 1074)) };
        for e in -1074..1024 {
            assert_eq!(exp2(e as f64), pow2(e), "2^{e}");
            assert_eq!(log2(pow2(e)), e as f64, "log2 2^{e}");
        }
    }
}
