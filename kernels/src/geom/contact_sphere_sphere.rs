//! Sphere–sphere contact, closed form.

use crate::error::Error;
use crate::geom::{centre_error, Contact, ContactStatus};
use crate::linalg::Vec3;

/// Contact of spheres of radii `r_i`, `r_j` centred at `c_i`, `c_j`: `Ok(None)` if separated
/// (δ = r_i + r_j − |c_j − c_i| ≤ 0), [`Error::Degenerate`] if concentric (no defined
/// normal), [`Error::InvalidParameter`] naming `c_i`, `c_j`, `r_i` or `r_j` if one is not
/// finite.
///
/// The normal is `(c_j − c_i)/|c_j − c_i|`; the surface points are `c_i + r_i n` and
/// `c_j − r_j n`; the contact point is their midpoint. Cost of the checks: two compares on
/// the overlap path (`|c_j − c_i|² = 0`, `r_i + r_j = ∞`, both on values already computed),
/// one finiteness test on the separated path.
#[inline(always)]
pub fn contact_sphere_sphere(c_i: Vec3, r_i: f64, c_j: Vec3, r_j: f64) -> Result<Option<Contact>, Error> {
    let d = c_j - c_i;
    let dist2 = d.norm2();
    let sum = r_i + r_j;
    if !(dist2 < sum * sum) {
        // Separated, unless a centre or a radius is not finite (NaN fails every compare).
        return if (dist2 + sum).is_finite() { Ok(None) } else { Err(sphere_error(c_i, r_i, c_j, r_j, dist2)) };
    }
    if dist2 == 0.0 || sum == f64::INFINITY {
        return Err(if dist2 == 0.0 { Error::coincident_centres() } else { sphere_error(c_i, r_i, c_j, r_j, dist2) });
    }
    let dist = crate::math::sqrt(dist2);
    let normal = d / dist;
    let point_i = c_i + normal * r_i;
    let point_j = c_j - normal * r_j;
    Ok(Some(Contact {
        delta: sum - dist,
        normal,
        point: (point_i + point_j) * 0.5,
        point_i,
        point_j,
        iterations: 0,
        status: ContactStatus::Converged,
    }))
}

#[cold]
fn sphere_error(c_i: Vec3, r_i: f64, c_j: Vec3, r_j: f64, dist2: f64) -> Error {
    for (r, name) in [(r_i, "r_i"), (r_j, "r_j")] {
        if !r.is_finite() {
            return Error::invalid(name, r, "0 < radius < inf");
        }
    }
    centre_error(c_i, c_j, dist2, "c_i", "c_j")
}
