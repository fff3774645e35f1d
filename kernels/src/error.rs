//! The crate's error type: every invalid input names its field and the valid range.

use core::fmt;

/// An error from a kernel. Never a panic, never a silent NaN.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An input is outside the range in which the kernel is defined or validated.
    InvalidParameter {
        /// The name of the field, as in the kernel's signature or the CLI column.
        name: &'static str,
        /// The value that was given.
        value: f64,
        /// The valid range, in words, e.g. `"0 < eps1 < 2"`.
        range: &'static str,
    },
    /// An iterative method did not converge within its budget.
    NotConverged {
        /// What was being solved.
        what: &'static str,
        /// Iterations used.
        iterations: u32,
        /// The last residual.
        residual: f64,
    },
    /// The requested combination is not supported (e.g. a shape pair with no contact routine).
    Unsupported(&'static str),
    /// The input is valid field by field, but the geometry it describes is degenerate: the
    /// quantity `what` has the value `value`, for which the result is undefined (two bodies at
    /// the same centre have no contact normal).
    Degenerate {
        /// The degenerate quantity, e.g. `"centre distance |c_j - c_i|"`.
        what: &'static str,
        /// Its value.
        value: f64,
        /// What it must be, and why, e.g. `"> 0: coincident centres have no contact normal"`.
        needs: &'static str,
    },
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub const fn invalid(name: &'static str, value: f64, range: &'static str) -> Self {
        Error::InvalidParameter { name, value, range }
    }
    /// The error of two bodies at the same centre (zero centre distance): the contact normal
    /// is undefined. Returned by every pair routine of [`crate::geom`].
    pub const fn coincident_centres() -> Self {
        Error::Degenerate { what: "centre distance |c_j - c_i|", value: 0.0, needs: "> 0: coincident centres have no contact normal" }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { name, value, range } => {
                write!(f, "invalid {name} = {value}: valid range is {range}")
            }
            Error::NotConverged { what, iterations, residual } => {
                write!(f, "{what} did not converge in {iterations} iterations (residual {residual:e})")
            }
            Error::Unsupported(what) => write!(f, "unsupported: {what}"),
            Error::Degenerate { what, value, needs } => write!(f, "degenerate geometry: {what} = {value}, needs {needs}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

/// Checks `lo < value < hi` (open interval); NaN fails.
pub(crate) fn check_open(name: &'static str, value: f64, lo: f64, hi: f64, range: &'static str) -> Result<f64, Error> {
    if value > lo && value < hi { Ok(value) } else { Err(Error::invalid(name, value, range)) }
}

/// Checks `value > 0` and finite; NaN fails.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<f64, Error> {
    if value > 0.0 && value.is_finite() { Ok(value) } else { Err(Error::invalid(name, value, "0 < value < inf")) }
}

/// Checks `lo <= value <= hi` (closed interval); NaN fails.
pub(crate) fn check_closed(name: &'static str, value: f64, lo: f64, hi: f64, range: &'static str) -> Result<f64, Error> {
    if value >= lo && value <= hi { Ok(value) } else { Err(Error::invalid(name, value, range)) }
}
