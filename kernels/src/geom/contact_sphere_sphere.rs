//! Sphere–sphere contact, closed form.

use crate::geom::{Contact, ContactStatus};
use crate::linalg::Vec3;

/// Contact of spheres of radii `r_i`, `r_j` centred at `c_i`, `c_j`, or `None` if separated
/// (δ = r_i + r_j − |c_j − c_i| ≤ 0) or concentric (no defined normal).
///
/// The normal is `(c_j − c_i)/|c_j − c_i|`; the surface points are `c_i + r_i n` and
/// `c_j − r_j n`; the contact point is their midpoint.
#[inline]
pub fn contact_sphere_sphere(c_i: Vec3, r_i: f64, c_j: Vec3, r_j: f64) -> Option<Contact> {
    let d = c_j - c_i;
    let dist2 = d.norm2();
    let sum = r_i + r_j;
    if !(dist2 < sum * sum) || dist2 == 0.0 {
        return None;
    }
    let dist = crate::math::sqrt(dist2);
    let normal = d / dist;
    let point_i = c_i + normal * r_i;
    let point_j = c_j - normal * r_j;
    Some(Contact {
        delta: sum - dist,
        normal,
        point: (point_i + point_j) * 0.5,
        point_i,
        point_j,
        iterations: 0,
        status: ContactStatus::Converged,
    })
}
