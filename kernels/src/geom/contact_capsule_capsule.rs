//! Capsule–capsule and capsule–sphere contact, closed form: the closest points of the two
//! axis segments, then the sphere–sphere contact of the spheres centred there.

use crate::error::Error;
use crate::geom::{contact_sphere_sphere, Contact};
use crate::linalg::Vec3;
use crate::shape::SweptSegment;
use crate::tol;

/// Contact of the sphere-swept segments `a` (body `i`, centre `c_i`, unit world axis `axis_i`)
/// and `b` (body `j`): `Ok(None)` when separated. A sphere is the segment of half-length 0
/// (any axis), so this is also the capsule–sphere contact (segment–point).
///
/// The axis points `x_i = c_i + s axis_i`, `x_j = c_j + t axis_j` minimise `|x_j − x_i|` over
/// `|s| ≤ h_i`, `|t| ≤ h_j` ([`segment_closest_parameters`]); the contact is then
/// [`contact_sphere_sphere()`] of the spheres `(x_i, r_i)`, `(x_j, r_j)`: exact (the closest
/// points of two capsules are those of their axes moved by the radii along the normal).
/// With both half-lengths 0 it is [`contact_sphere_sphere()`] of the centres, bit for bit.
///
/// Parallel axes (within [`tol::CAPSULE_PARALLEL_SIN2`]) touch along a line, where Hertz's
/// point-contact theory does not hold; the contact is reported at the middle of the axes'
/// overlap (the closest-point midpoint), with the overlap of the two flanks, as DEM codes
/// with spherocylinders do. Nearly parallel axes outside the tolerance take the exact closest
/// points, which lie at an end of an axis.
///
/// Errors: [`Error::Degenerate`] when the two axes meet (`x_i = x_j`: no contact normal, an
/// overlap of at least the smaller radius); [`Error::InvalidParameter`] naming `c_i`, `c_j`,
/// `r_i` or `r_j` when not finite.
pub fn contact_capsule_capsule(c_i: Vec3, axis_i: Vec3, a: SweptSegment, c_j: Vec3, axis_j: Vec3, b: SweptSegment) -> Result<Option<Contact>, Error> {
    let (s, t) = segment_closest_parameters(c_j - c_i, axis_i, a.half_length, axis_j, b.half_length);
    contact_sphere_sphere(c_i + axis_i * s, a.radius, c_j + axis_j * t, b.radius)
}

/// The parameters `(s, t)`, `|s| ≤ h_i`, `|t| ≤ h_j`, minimising `|d + t a_j − s a_i|`: the
/// closest points of the segments `s a_i` and `d + t a_j` (unit `a_i`, `a_j`).
///
/// With `b = a_i·a_j`, `e = a_i·d`, `f = a_j·d`: `s = clamp((e − b f)/(1 − b²))`, then
/// `t = clamp(b s − f)` and `s = clamp(e + b t)` (the minimiser over a rectangle of a convex
/// quadratic whose level sets are ellipses: the clamped line minimum, then the best point on
/// the edge it leaves for; Ericson, *Real-Time Collision Detection*, §5.1.9). Parallel
/// (`1 − b² ≤` [`tol::CAPSULE_PARALLEL_SIN2`]): `s` the middle of the interval where both
/// segments overlap along the axis (or the end nearest the other segment when they do not),
/// then `t` and `s` as above. Exact up to rounding for non-parallel segments.
pub fn segment_closest_parameters(d: Vec3, a_i: Vec3, h_i: f64, a_j: Vec3, h_j: f64) -> (f64, f64) {
    let clamp = |x: f64, h: f64| x.max(-h).min(h);
    let b = a_i.dot(a_j);
    let e = a_i.dot(d);
    let f = a_j.dot(d);
    let sin2 = 1.0 - b * b;
    let s0 = if sin2 > tol::CAPSULE_PARALLEL_SIN2 {
        clamp((e - b * f) / sin2, h_i)
    } else {
        // segment j occupies s ∈ [e − h_j, e + h_j] along a_i (b = ±1)
        let (lo, hi) = ((e - h_j).max(-h_i), (e + h_j).min(h_i));
        clamp(0.5 * (lo + hi), h_i)
    };
    let t = clamp(b * s0 - f, h_j);
    (clamp(e + b * t, h_i), t)
}
