//! Contact stiffness: Hertz–Mindlin (sphere, elliptical) and linear spring.
//!
//! Pure formulas of the contact geometry and the materials: no history, no forces applied.

pub mod hertz_mindlin_sphere;
pub mod linear_spring;
pub mod material;

pub use hertz_mindlin_sphere::{hertz_mindlin_sphere, HmSphere};
pub use linear_spring::LinearSpring;
pub use material::ElasticMaterial;
pub mod hertz_mindlin_elliptic;
pub use hertz_mindlin_elliptic::{hertz_mindlin_elliptic, hertz_mindlin_elliptic_unchecked, relative_curvatures, ContactCurvatures, HmElliptic, HmEllipticFactors};

use crate::error::Error;

/// The checked entry points' output guard: an output that is not finite means the inputs,
/// each in its range, overflowed f64 together (e.g. radii and overlap of 1e300). Reported as an
/// [`Error::InvalidParameter`] naming the output, with `range` saying which inputs to reduce.
#[inline]
pub(crate) fn check_output(name: &'static str, value: f64, range: &'static str) -> Result<f64, Error> {
    if value.is_finite() { Ok(value) } else { Err(Error::invalid(name, value, range)) }
}
