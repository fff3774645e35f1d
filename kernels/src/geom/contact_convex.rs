//! Contacts of any two smooth convex shapes, and of one with a plane, from their
//! capabilities ([`ConvexShape`]): the common-normal Newton iteration of
//! [`crate::geom::common_normal`] on the two posed support maps, warm-started; the support
//! point with the plane's inward normal.

use crate::error::Error;
use crate::geom::common_normal::{iterative_contact, iterative_contact_curvatures, SolverCurvatures, SolverSettings};
use crate::geom::{centre_offset, finite_orientation, Contact, ContactStatus, Plane, Pose, PreparedSuperellipsoid, WarmStart};
use crate::linalg::Vec3;
use crate::shape::superellipsoid_posed::SuperellipsoidSupport;
use crate::shape::ConvexShape;

/// Contact of shape `a` at `pose_a` (body `i`) with `b` at `pose_b` (body `j`):
/// `Ok(None)` when separated, [`Error::NotConverged`] when the solve and its fallback fail,
/// [`Error::Degenerate`] for coincident centres (δ is defined there, but no contact normal
/// is: a cold start has no direction), [`Error::InvalidParameter`] naming a non-finite
/// `pose_a.*` / `pose_b.*`.
///
/// δ = min over unit `n` of `h_a(n) + h_b(−n)` (the minimum translation distance), `n` from
/// `i` to `j`; `point_i`, `point_j` are the support points with normals `n` and `−n`, and
/// `point` their midpoint. The solver works in a frame centred at `pose_a.position`, with the
/// pair's length scale the smaller [`ConvexShape::length_scale`]. No broad phase here (the
/// dispatcher does it).
///
/// Measured accuracy (`kernels/tests/geom_reference.rs`, 67 superellipsoid and sphere pairs
/// against 40-digit references from `reference/generate/contact_reference.py`): δ within
/// 2.0e-15 of the smaller semi-axis, normal within 9.2e-10 rad, surface points within 1.5e-8
/// semi-axes (the 1e-9 rad stopping angle times radii of curvature up to ~1e1 semi-axes).
///
/// Valid region for two superellipsoids (`reference/charts/contact_convergence.csv`, 15 360
/// constructed cases over ε ∈ [0.3, 1.9], η ∈ [1, 3], δ/r ∈ [1e-8, 0.1], random orientations,
/// cold start, checked against a 2000-direction brute force):
/// - ε ∈ [0.3, 1.2], all η, all δ/r: every case right and global; |δ − δ_ref| ≤ 1.3e-7 δ
///   (round-off of δ at δ/r = 1e-8), mean 4–6 cold iterations, 1.8 warm;
/// - the paper's range (η ∈ [1, 1.5], ε ∈ [0.5, 1.4]): 4480 of 4480 right and global;
/// - ε = 1.4 with η ≥ 2: 3 of 1280 stop at a non-global stationary point (δ overestimated);
/// - ε ≥ 1.6: up to 28 % of a cell non-global (mostly η ≥ 2, δ/r ≥ 1e-3), and for ε ≥ 1.8
///   at δ/r ≤ 1e-6 up to 38 % [`Error::NotConverged`] (reported, never a wrong contact).
///   Sharp tips are outside the validated region. No overlapping pair was ever reported as
///   separated (separation is certified by a direction with negative overlap).
pub fn contact_convex<A: ConvexShape, B: ConvexShape>(a: &A, pose_a: &Pose, b: &B, pose_b: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    contact_convex_with(a, pose_a, b, pose_b, warm, &SolverSettings::DEFAULT)
}

/// [`contact_convex`] with the solver's `settings` (the accuracy above is the default's).
pub fn contact_convex_with<A: ConvexShape, B: ConvexShape>(a: &A, pose_a: &Pose, b: &B, pose_b: &Pose, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<Contact>, Error> {
    let (o, d, scale) = pair_frame(a, pose_a, b, pose_b)?;
    iterative_contact(&a.posed(Vec3::ZERO, pose_a.orientation, scale), &b.posed(d, pose_b.orientation, scale), o, pose_a.orientation, scale, warm, settings)
}

/// The pair's frame: origin (body a's centre), b's centre in it, and the solver's length scale;
/// errors name the non-finite pose field.
#[inline(always)]
fn pair_frame<A: ConvexShape, B: ConvexShape>(a: &A, pose_a: &Pose, b: &B, pose_b: &Pose) -> Result<(Vec3, Vec3, f64), Error> {
    let o = pose_a.position;
    let d = centre_offset(o, pose_b.position, "pose_a.position", "pose_b.position")?;
    finite_orientation(pose_a.orientation, "pose_a.orientation")?;
    finite_orientation(pose_b.orientation, "pose_b.orientation")?;
    Ok((o, d, a.length_scale().min(b.length_scale())))
}

/// [`contact_convex`] with both bodies' curvature tensors from the solver's last support
/// evaluation ([`SolverCurvatures`]); the contact is the same, bit for bit (for the same
/// `settings`).
pub fn contact_convex_curvatures<A: ConvexShape, B: ConvexShape>(a: &A, pose_a: &Pose, b: &B, pose_b: &Pose, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<(Contact, SolverCurvatures)>, Error> {
    let (o, d, scale) = pair_frame(a, pose_a, b, pose_b)?;
    iterative_contact_curvatures(&a.posed(Vec3::ZERO, pose_a.orientation, scale), &b.posed(d, pose_b.orientation, scale), o, pose_a.orientation, scale, warm, settings)
}

/// Contact of shape `s` at `pose` (body `i`) with `plane` (body `j`), or `None` when
/// separated. The deepest point is the support point in direction `−plane.normal`,
/// `p = c + R x_s(−Rᵀ n)`; δ = offset − n·p; the contact normal (from `i` to the plane) is
/// `−n`; `point_j = p + δ n` is its projection on the plane. Exact up to the support point's
/// accuracy (superellipsoids: 1e-15 relative, shape tests).
#[inline]
pub fn contact_convex_plane<S: ConvexShape>(s: &S, pose: &Pose, plane: &Plane) -> Option<Contact> {
    let q = pose.orientation;
    let point_i = pose.position + q.rotate(s.support_point(q.inverse_rotate(-plane.normal)));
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

/// The support maps of two prepared superellipsoids (body `a` = `i`) in the pair's frame
/// (origin `a`'s centre, `d` = `b`'s centre in it) with the pair's length scale `scale`: what
/// [`contact_convex_with`] builds for them, bit for bit, from the bodies' own rotation matrices
/// and constants.
#[inline(always)]
fn superellipsoid_supports<'a>(a: &'a PreparedSuperellipsoid, b: &'a PreparedSuperellipsoid, d: Vec3, scale: f64) -> (SuperellipsoidSupport<'a>, SuperellipsoidSupport<'a>) {
    (
        SuperellipsoidSupport::with_rotation_form(&a.shape, Vec3::ZERO, a.pose.orientation, a.rot, a.form, scale),
        SuperellipsoidSupport::with_rotation_form(&b.shape, d, b.pose.orientation, b.rot, b.form, scale),
    )
}

/// `b`'s centre in the pair's frame (origin `a`'s centre) and the pair's length scale; errors
/// name `pose_a.position` / `pose_b.position` (coincident or too distant centres; the poses
/// themselves were validated by [`PreparedSuperellipsoid::new`]).
#[inline(always)]
fn superellipsoid_frame(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid) -> Result<(Vec3, f64), Error> {
    let d = centre_offset(a.pose.position, b.pose.position, "pose_a.position", "pose_b.position")?;
    Ok((d, a.shape.length_scale().min(b.shape.length_scale())))
}

/// [`contact_convex_with`] of two prepared superellipsoids: the same contact and warm start,
/// bit for bit.
pub fn contact_superellipsoids(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<Contact>, Error> {
    let (d, scale) = superellipsoid_frame(a, b)?;
    let (sa, sb) = superellipsoid_supports(a, b, d, scale);
    iterative_contact(&sa, &sb, a.pose.position, a.pose.orientation, scale, warm, settings)
}

/// [`contact_convex_curvatures`] of two prepared superellipsoids: the same result, bit for
/// bit.
pub fn contact_superellipsoids_curvatures(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<(Contact, SolverCurvatures)>, Error> {
    let (d, scale) = superellipsoid_frame(a, b)?;
    let (sa, sb) = superellipsoid_supports(a, b, d, scale);
    iterative_contact_curvatures(&sa, &sb, a.pose.position, a.pose.orientation, scale, warm, settings)
}
