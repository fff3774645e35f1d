//! Curvatures at a contact point, from the shape's principal curvatures
//! ([`ConvexShape::world_curvature`]), moved to the world frame.

use crate::error::Error;
use crate::geom::Pose;
use crate::linalg::Vec3;
use crate::shape::{each_shape, ConvexShape, CurvatureFrame, Shape, Superellipsoid};

/// Principal curvatures ρI ≥ ρII and the world-frame ρI direction of `shape` at `pose`, at
/// the world surface point `p` (e.g. `Contact::point_i`), for every shape kind. Accuracy: that
/// of the shape's curvature routine (see its documentation); the rotation adds a few ulps.
/// Errors name `contact point` where the curvatures are not finite.
pub fn curvature_frame(shape: &Shape, pose: &Pose, p: Vec3) -> Result<CurvatureFrame, Error> {
    each_shape!(shape, s => s.world_curvature(pose.position, pose.orientation, p))
}

/// [`curvature_frame`] of a superellipsoid.
pub fn superellipsoid_curvature_frame(s: &Superellipsoid, pose: &Pose, p: Vec3) -> Result<CurvatureFrame, Error> {
    s.world_curvature(pose.position, pose.orientation, p)
}
