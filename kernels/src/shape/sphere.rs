//! The sphere.

use crate::error::{check_positive, Error};

/// A sphere of radius `radius` (m), centred at the body origin.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Sphere {
    /// Radius, m.
    pub radius: f64,
}

impl Sphere {
    /// Validated constructor: `radius` in (0, inf).
    pub fn new(radius: f64) -> Result<Self, Error> {
        Ok(Sphere { radius: check_positive("radius", radius)? })
    }
    /// Volume `4/3 π r³`.
    pub fn volume(&self) -> f64 { 4.0 / 3.0 * crate::math::PI * self.radius * self.radius * self.radius }
}
