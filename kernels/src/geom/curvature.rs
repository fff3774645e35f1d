//! Curvatures at a contact point, from the shape's principal curvatures.

use crate::error::Error;
use crate::geom::{CurvatureFrame, Pose};
use crate::linalg::Vec3;
use crate::shape::Superellipsoid;

/// Principal curvatures ρI ≥ ρII and the world-frame ρI direction of superellipsoid `s` at
/// `pose`, at the world surface point `p`.
pub fn superellipsoid_curvature_frame(s: &Superellipsoid, pose: &Pose, p: Vec3) -> Result<CurvatureFrame, Error> {
    let _ = (s, pose, p);
    Err(Error::Unsupported("superellipsoid principal curvatures"))
}
