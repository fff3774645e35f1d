//! Sphere–plane contact, closed form.

use crate::geom::{Contact, ContactStatus, Plane};
use crate::linalg::Vec3;

/// Contact of a sphere (centre `c`, radius `r`, body `i`) with a plane (body `j`) whose unit
/// normal points into the half-space where the sphere may be; `None` when separated.
///
/// δ = r − (n·c − offset); the contact normal (from sphere to plane) is −n.
#[inline]
pub fn contact_sphere_plane(c: Vec3, r: f64, plane: &Plane) -> Option<Contact> {
    let dist = plane.normal.dot(c) - plane.offset;
    let delta = r - dist;
    if !(delta > 0.0) {
        return None;
    }
    let normal = -plane.normal;
    let point_i = c + normal * r;
    let point_j = c + normal * dist;
    Some(Contact {
        delta,
        normal,
        point: (point_i + point_j) * 0.5,
        point_i,
        point_j,
        iterations: 0,
        status: ContactStatus::Converged,
    })
}
