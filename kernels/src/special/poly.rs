//! Polynomial evaluation with a short dependency chain.
//!
//! Horner's rule `c0 + x(c1 + x(c2 + …))` takes `N − 1` dependent multiply–adds; for the
//! 10–14-term series of this crate that latency (≈ 7 cycles each) is most of a kernel's cost,
//! because a contact's stiffness is one long chain (curvatures → β → α → K, E → k). Estrin's
//! scheme pairs the terms, `(c0 + c1 x) + x²(c2 + c3 x) + …`, recursively: `⌈log2 N⌉` levels,
//! with the independent pairs of a level running in parallel. For the series used here (terms
//! of falling size, `|x| < 1`) the rounding error is that of Horner's rule, a few ulps.

/// `Σ c[i] xⁱ` by Estrin's scheme (the loops unroll completely for a constant `N`).
#[inline(always)]
pub fn estrin<const N: usize>(c: &[f64; N], x: f64) -> f64 {
    let mut buf = *c;
    let mut n = N;
    let mut p = x;
    while n > 1 {
        let half = (n + 1) / 2;
        let mut i = 0;
        while i < half {
            buf[i] = if 2 * i + 1 < n { buf[2 * i] + buf[2 * i + 1] * p } else { buf[2 * i] };
            i += 1;
        }
        n = half;
        p = p * p;
    }
    buf[0]
}

#[cfg(test)]
mod tests {
    use super::estrin;

    /// Against Horner's rule on integer coefficients, where both are exact.
    #[test]
    fn estrin_equals_horner_when_exact() {
        let c = [3.0, -1.0, 4.0, 1.0, -5.0, 9.0, 2.0, -6.0, 5.0, 3.0, 5.0];
        for x in [-2.0, -1.0, 0.0, 0.5, 1.0, 3.0] {
            let h = c.iter().rev().fold(0.0, |s, &ci| s * x + ci);
            assert_eq!(estrin(&c, x), h, "x = {x}");
            assert_eq!(estrin(&[c[0], c[1], c[2]], x), c[0] + x * (c[1] + x * c[2]));
        }
    }
}
