//! Superellipsoid–superellipsoid contact: the common-normal Newton iteration of
//! [`crate::geom::common_normal`] on the support maps of both bodies, warm-started.

use crate::error::Error;
use crate::geom::common_normal::iterative_contact;
use crate::geom::support::SuperellipsoidSupport;
use crate::geom::{Contact, Pose, WarmStart};
use crate::shape::Superellipsoid;

/// Contact of superellipsoid `a` at `pose_a` (body `i`) with `b` at `pose_b` (body `j`):
/// `Ok(None)` when separated, [`Error::NotConverged`] when the solve and its fallback fail.
///
/// δ = min over unit `n` of `h_a(n) + h_b(−n)` (the minimum translation distance), `n` from
/// `i` to `j`; `point_i`, `point_j` are the support points with normals `n` and `−n`, and
/// `point` their midpoint. No broad phase here (the dispatcher does it). Valid range and
/// measured accuracy: see `reference/charts/contact_convergence.csv` and the crate README
/// (ε ∈ [0.3, 1.9], aspect ratio η ∈ [1, 3], δ/r ∈ [1e-8, 0.1]).
pub fn contact_superellipsoid_superellipsoid(a: &Superellipsoid, pose_a: &Pose, b: &Superellipsoid, pose_b: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let scale = a.rx.min(a.ry).min(a.rz).min(b.rx).min(b.ry).min(b.rz);
    let o = pose_a.position;
    let sa = SuperellipsoidSupport::new(a, crate::linalg::Vec3::ZERO, pose_a.orientation, scale);
    let sb = SuperellipsoidSupport::new(b, pose_b.position - o, pose_b.orientation, scale);
    iterative_contact(&sa, &sb, o, pose_a.orientation, scale, warm)
}
