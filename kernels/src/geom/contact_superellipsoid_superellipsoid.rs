//! Superellipsoid–superellipsoid contact: the common-normal Newton iteration of
//! [`crate::geom::common_normal`] on the support maps of both bodies, warm-started.

use crate::error::Error;
use crate::geom::common_normal::iterative_contact;
use crate::geom::support::SuperellipsoidSupport;
use crate::geom::{centre_offset, finite_orientation, Contact, Pose, WarmStart};
use crate::shape::Superellipsoid;

/// Contact of superellipsoid `a` at `pose_a` (body `i`) with `b` at `pose_b` (body `j`):
/// `Ok(None)` when separated, [`Error::NotConverged`] when the solve and its fallback fail,
/// [`Error::Degenerate`] for coincident centres (δ is defined there, but no contact normal
/// is: a cold start has no direction), [`Error::InvalidParameter`] naming a non-finite
/// `pose_a.*` / `pose_b.*`.
///
/// δ = min over unit `n` of `h_a(n) + h_b(−n)` (the minimum translation distance), `n` from
/// `i` to `j`; `point_i`, `point_j` are the support points with normals `n` and `−n`, and
/// `point` their midpoint. No broad phase here (the dispatcher does it).
///
/// Measured accuracy (`kernels/tests/geom_reference.rs`, 67 pairs against 40-digit
/// references from `reference/generate/contact_reference.py`): δ within 2.0e-15 of the
/// smaller semi-axis, normal within 9.2e-10 rad, surface points within 1.5e-8 semi-axes
/// (the 1e-9 rad stopping angle times radii of curvature up to ~1e1 semi-axes).
///
/// Valid region (`reference/charts/contact_convergence.csv`, 15 360 constructed cases over
/// ε ∈ [0.3, 1.9], η ∈ [1, 3], δ/r ∈ [1e-8, 0.1], random orientations, cold start, checked
/// against a 2000-direction brute force):
/// - ε ∈ [0.3, 1.2], all η, all δ/r: every case right and global; |δ − δ_ref| ≤ 1.3e-7 δ
///   (round-off of δ at δ/r = 1e-8), mean 4–6 cold iterations, 1.8 warm;
/// - the paper's range (η ∈ [1, 1.5], ε ∈ [0.5, 1.4]): 4480 of 4480 right and global;
/// - ε = 1.4 with η ≥ 2: 3 of 1280 stop at a non-global stationary point (δ overestimated);
/// - ε ≥ 1.6: up to 28 % of a cell non-global (mostly η ≥ 2, δ/r ≥ 1e-3), and for ε ≥ 1.8
///   at δ/r ≤ 1e-6 up to 38 % [`Error::NotConverged`] (reported, never a wrong contact).
///   Sharp tips are outside the validated region. No overlapping pair was ever reported as
///   separated (separation is certified by a direction with negative overlap).
pub fn contact_superellipsoid_superellipsoid(a: &Superellipsoid, pose_a: &Pose, b: &Superellipsoid, pose_b: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    let o = pose_a.position;
    let d = centre_offset(o, pose_b.position, "pose_a.position", "pose_b.position")?;
    finite_orientation(pose_a.orientation, "pose_a.orientation")?;
    finite_orientation(pose_b.orientation, "pose_b.orientation")?;
    let scale = a.rx.min(a.ry).min(a.rz).min(b.rx).min(b.ry).min(b.rz);
    let sa = SuperellipsoidSupport::new(a, crate::linalg::Vec3::ZERO, pose_a.orientation, scale);
    let sb = SuperellipsoidSupport::new(b, d, pose_b.orientation, scale);
    iterative_contact(&sa, &sb, o, pose_a.orientation, scale, warm)
}
