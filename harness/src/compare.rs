//! Comparison records: every checked quantity with its value, tolerance and reason.

/// One checked quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// Case name.
    pub case: String,
    /// Code (`yade`, `liggghts`, `curvdem`).
    pub code: String,
    /// Quantity, e.g. `Fn(δ) max rel err`.
    pub quantity: String,
    /// Measured value (an error measure, ≥ 0; NaN when it could not be measured).
    pub value: f64,
    /// Tolerance; the check passes when `value <= tol`.
    pub tol: f64,
    /// Why this tolerance.
    pub reason: &'static str,
}

impl Check {
    /// Whether the check passes (NaN fails).
    pub fn pass(&self) -> bool {
        self.value <= self.tol
    }
    /// A failure line naming the quantity.
    pub fn failure_line(&self) -> String {
        format!("{} / {} / {}: {:.3e} > {:.1e}", self.case, self.code, self.quantity, self.value, self.tol)
    }
}

/// An informational comparison: a code's output against a definition it does not claim.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// Case name.
    pub case: String,
    /// Code.
    pub code: String,
    /// The definition compared with.
    pub definition: String,
    /// Max |difference| / max |reference|.
    pub max_rel: f64,
}

/// Largest per-sample relative error `|a − b|/|b|` over samples with `b ≠ 0`; NaN if any
/// value is not finite or the lengths differ.
pub fn max_rel_each(a: &[f64], b: &[f64]) -> f64 {
    if a.len() != b.len() || a.is_empty() {
        return f64::NAN;
    }
    let mut m = 0.0_f64;
    for (&x, &y) in a.iter().zip(b) {
        if !x.is_finite() || !y.is_finite() {
            return f64::NAN;
        }
        if y != 0.0 {
            m = m.max((x - y).abs() / y.abs());
        } else if x != 0.0 {
            return f64::INFINITY;
        }
    }
    m
}

/// `max |a − b| / max |b|`; NaN if any value is not finite, the lengths differ or `b` is zero.
pub fn max_rel_peak(a: &[f64], b: &[f64]) -> f64 {
    if a.len() != b.len() || a.is_empty() {
        return f64::NAN;
    }
    let peak = b.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
    let mut m = 0.0_f64;
    for (&x, &y) in a.iter().zip(b) {
        if !x.is_finite() || !y.is_finite() {
            return f64::NAN;
        }
        m = m.max((x - y).abs());
    }
    if peak > 0.0 { m / peak } else { f64::NAN }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_fails() {
        let c = Check { case: "c".into(), code: "x".into(), quantity: "q".into(), value: f64::NAN, tol: 1.0, reason: "" };
        assert!(!c.pass());
    }

    #[test]
    fn relative_errors() {
        assert_eq!(max_rel_each(&[1.0, 2.2], &[1.0, 2.0]), (2.2 - 2.0) / 2.0);
        assert_eq!(max_rel_each(&[1.0, 1.0], &[1.0, 0.0]), f64::INFINITY);
        assert!(max_rel_each(&[1.0], &[1.0, 2.0]).is_nan());
        assert_eq!(max_rel_peak(&[0.0, 1.5], &[0.0, 2.0]), 0.25);
    }
}
