//! Curvatures at a contact point, from the shape's principal curvatures
//! ([`Superellipsoid::curvature`]), moved to the world frame.

use crate::error::Error;
use crate::geom::{CurvatureFrame, Pose};
use crate::linalg::Vec3;
use crate::shape::Superellipsoid;

/// Principal curvatures ρI ≥ ρII and the world-frame ρI direction of superellipsoid `s` at
/// `pose`, at the world surface point `p` (e.g. `Contact::point_i`). Accuracy: that of the
/// shape's curvature routine (see its documentation); the rotation adds a few ulps.
pub fn superellipsoid_curvature_frame(s: &Superellipsoid, pose: &Pose, p: Vec3) -> Result<CurvatureFrame, Error> {
    let q = pose.orientation;
    let c = s.curvature(q.inverse_rotate(p - pose.position));
    if !(c.rho1.is_finite() && c.rho2.is_finite() && c.dir1.is_finite()) {
        return Err(Error::invalid("contact point", c.rho1, "a surface point with finite curvature"));
    }
    Ok(CurvatureFrame { rho1: c.rho1, rho2: c.rho2, dir1: q.rotate(c.dir1) })
}
