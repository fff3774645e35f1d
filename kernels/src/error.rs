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
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub const fn invalid(name: &'static str, value: f64, range: &'static str) -> Self {
        Error::InvalidParameter { name, value, range }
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
