//! Curvatures at a contact point, from the shape's principal curvatures
//! ([`ConvexShape::world_curvature`]), moved to the world frame.

use crate::error::Error;
use crate::geom::Pose;
use crate::linalg::Vec3;
use crate::shape::support_map::Sym2;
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

/// Principal curvatures ρI ≥ ρII and the ρI direction (world frame) from a curvature tensor
/// `m` (1/m) in the orthonormal world tangent basis `(t1, t2)` and its determinant `det`
/// (computed without cancellation, see [`crate::shape::support_map::SupportPoint`]): ρI from
/// the 2×2, ρII = det/ρI where both are positive (no cancellation when ρII ≪ ρI), else the
/// 2×2's smaller eigenvalue; the eigenvector the better conditioned of `(b, ρI − a)` and
/// `(ρI − c, b)`. The same eigen-solve as the shapes' implicit curvature route. Errors name
/// `contact point` where the result is not finite.
#[inline]
pub fn curvature_from_tensor(t1: Vec3, t2: Vec3, m: Sym2, det: f64) -> Result<CurvatureFrame, Error> {
    let mean = 0.5 * (m.a + m.c);
    let half = 0.5 * (m.a - m.c);
    let dlt = crate::math::sqrt(half * half + m.b * m.b);
    let rho1 = mean + dlt;
    let rho2 = if rho1 > 0.0 && mean > 0.0 && det >= 0.0 { det / rho1 } else { mean - dlt };
    let (v1, v2) = if m.a >= m.c { (dlt + half, m.b) } else { (m.b, dlt - half) };
    let v = t1 * v1 + t2 * v2;
    let vn2 = v.norm2();
    let dir1 = if vn2 > 0.0 && vn2 <= f64::MAX { v * (1.0 / crate::math::sqrt(vn2)) } else { t1 };
    if !(rho1.is_finite() && rho2.is_finite() && dir1.is_finite()) {
        return Err(Error::invalid("contact point", rho1, "a surface point with finite curvature"));
    }
    Ok(CurvatureFrame { rho1, rho2: if rho2 > rho1 { rho1 } else { rho2 }, dir1 })
}
