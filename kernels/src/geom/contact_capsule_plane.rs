//! Capsule–plane contact, closed form: the end spheres of the axis against the plane.

use crate::geom::{contact_sphere_plane, Contact, Plane};
use crate::linalg::Vec3;
use crate::shape::SweptSegment;

/// Contact of the sphere-swept segment `s` (body `i`, centre `c`, unit world axis `axis`) with
/// `plane` (body `j`), or `None` when separated.
///
/// The overlaps of the two end spheres are `δ± = r − (n·(c ± h axis) − offset)`. One end
/// overlapping: the contact is that end's sphere–plane contact (exact: the deepest point of a
/// capsule lies on its lower end sphere). Both overlapping (the axis near parallel to the
/// plane, the contact a line): one contact, [`contact_sphere_plane()`] of the sphere of radius
/// `r` at the axis point `x = (δ₊ e₊ + δ₋ e₋)/(δ₊ + δ₋)`, so that δ is the overlap-weighted
/// mean `(δ₊² + δ₋²)/(δ₊ + δ₋)` and the point lies between the ends, at the middle when the
/// axis is parallel to the plane. The contact is continuous in the pose (a resting capsule
/// has a restoring torque), its δ at most the deeper end's; Hertz's point-contact theory does
/// not hold on the line contact, as for the parallel capsule pair.
#[inline]
pub fn contact_capsule_plane(c: Vec3, axis: Vec3, s: SweptSegment, plane: &Plane) -> Option<Contact> {
    let e_plus = c + axis * s.half_length;
    let e_minus = c - axis * s.half_length;
    let overlap = |e: Vec3| s.radius - (plane.normal.dot(e) - plane.offset);
    let (d_plus, d_minus) = (overlap(e_plus), overlap(e_minus));
    let x = if !(d_minus > 0.0) {
        e_plus
    } else if !(d_plus > 0.0) {
        e_minus
    } else {
        (e_plus * d_plus + e_minus * d_minus) / (d_plus + d_minus)
    };
    contact_sphere_plane(x, s.radius, plane)
}
