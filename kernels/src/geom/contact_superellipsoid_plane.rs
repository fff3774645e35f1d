//! Superellipsoid–plane contact: the support point with the plane's inward normal.

use crate::geom::{Contact, ContactStatus, Plane, Pose};
use crate::shape::Superellipsoid;

/// Contact of superellipsoid `s` at `pose` (body `i`) with `plane` (body `j`), or `None` when
/// separated. The deepest point is the support point in direction `−plane.normal`,
/// `p = c + R x_s(−Rᵀ n)`; δ = offset − n·p; the contact normal (from `i` to the plane) is
/// `−n`; `point_j = p + δ n` is its projection on the plane. Exact up to the support point's
/// accuracy (1e-15 relative, shape tests).
#[inline]
pub fn contact_superellipsoid_plane(s: &Superellipsoid, pose: &Pose, plane: &Plane) -> Option<Contact> {
    let q = pose.orientation;
    let point_i = pose.position + q.rotate(s.point_with_normal(q.inverse_rotate(-plane.normal)));
    let delta = plane.offset - plane.normal.dot(point_i);
    if !(delta > 0.0) {
        return None;
    }
    let point_j = point_i + plane.normal * delta;
    Some(Contact {
        delta,
        normal: -plane.normal,
        point: (point_i + point_j) * 0.5,
        point_i,
        point_j,
        iterations: 0,
        status: ContactStatus::Converged,
    })
}
