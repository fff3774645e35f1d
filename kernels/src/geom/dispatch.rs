//! The contact dispatcher: validation, broad phase, and the per-pair routine; curvatures on
//! request.

use crate::error::Error;
use crate::geom::broad_phase::{bounding_spheres_overlap, Aabb};
use crate::geom::common_normal::SolverSettings;
use crate::geom::contact_convex::{contact_convex_plane, contact_convex_with, contact_superellipsoids, contact_superellipsoids_curvatures};
use crate::geom::curvature::{curvature_frame, curvature_from_tensor};
use crate::geom::{contact_capsule_capsule, contact_capsule_plane, contact_sphere_plane, contact_sphere_sphere, Contact, Plane, Pose, WarmStart};
use crate::linalg::{Mat3, Quat, Vec3};
use crate::shape::superellipsoid_posed::EqualEpsForm;
use crate::shape::{each_shape, ContactCurvatures, CurvatureFrame, Shape, Superellipsoid};
use crate::tol;

/// Checks a pose: finite position, finite unit quaternion (within [`tol::POSE_QUAT_NORM`]).
pub fn validate_pose(pose: &Pose, position: &'static str, orientation: &'static str) -> Result<(), Error> {
    let p = pose.position;
    for v in [p.x, p.y, p.z] {
        if !v.is_finite() {
            return Err(Error::invalid(position, v, "finite"));
        }
    }
    let n = pose.orientation.norm();
    if !(crate::math::abs(n - 1.0) <= tol::POSE_QUAT_NORM) {
        return Err(Error::invalid(orientation, n, "unit quaternion: | |q| - 1 | <= 1e-9"));
    }
    Ok(())
}

/// Checks a shape's parameters (the fields are public, so a shape may bypass its constructor).
pub fn validate_shape(shape: &Shape) -> Result<(), Error> { shape.validate() }

/// Contact between two posed shapes, normal from `i` to `j`; `Ok(None)` when separated.
///
/// Validation (errors name `pose_i.*`, `pose_j.*` or the shape field), then the broad phase
/// (bounding spheres, then world AABBs), then the pair routine. `warm` is read as the
/// starting normal of the iterative pairs and updated with the new normal or separating
/// direction; closed-form pairs leave it untouched. An iterative solve that fails even
/// after its fallback returns [`Error::NotConverged`], never a contact; two bodies at the same
/// centre return [`Error::Degenerate`] for every shape pair (the broad phase cannot separate
/// them).
pub fn contact(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, warm: &mut WarmStart) -> Result<Option<Contact>, Error> {
    contact_with(shape_i, pose_i, shape_j, pose_j, warm, &SolverSettings::DEFAULT)
}

/// [`contact`] with the common-normal solver's `settings` (stopping angle, iteration budget,
/// warm start); closed-form pairs do not read them. `SolverSettings::DEFAULT` is [`contact`],
/// bit for bit.
pub fn contact_with(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<Contact>, Error> {
    if let Some((a, b)) = superellipsoid_pair(shape_i, pose_i, shape_j, pose_j)? {
        return contact_prepared(&a, &b, warm, settings);
    }
    let Some((hi, hj)) = near_pair(shape_i, pose_i, shape_j, pose_j)? else { return Ok(None) };
    if !Aabb::of_oriented_box(hi, pose_i).overlaps(&Aabb::of_oriented_box(hj, pose_j)) {
        return Ok(None);
    }
    // Closed forms where they beat the generic path; every other pair by its capabilities.
    if let (Some(a), Some(b)) = (shape_i.as_sphere(), shape_j.as_sphere()) {
        return contact_sphere_sphere(pose_i.position, a.radius, pose_j.position, b.radius);
    }
    if let (Some(a), Some(b)) = (shape_i.swept_segment(), shape_j.swept_segment()) {
        let axis = |p: &Pose| p.orientation.rotate(Vec3::Z);
        return contact_capsule_capsule(pose_i.position, axis(pose_i), a, pose_j.position, axis(pose_j), b);
    }
    each_shape!(shape_i, a => each_shape!(shape_j, b => contact_convex_with(a, pose_i, b, pose_j, warm, settings)))
}

/// Contact between a posed shape (body `i`) and a plane (body `j`); the normal is
/// `−plane.normal`. `Ok(None)` when separated. Errors name `plane.normal` (unit within
/// [`tol::POSE_QUAT_NORM`]), `plane.offset`, or the pose/shape fields.
pub fn contact_plane(shape: &Shape, pose: &Pose, plane: &Plane) -> Result<Option<Contact>, Error> {
    validate_shape(shape)?;
    validate_pose(pose, "pose_i.position", "pose_i.orientation")?;
    let nn = plane.normal.norm();
    if !(crate::math::abs(nn - 1.0) <= tol::POSE_QUAT_NORM) {
        return Err(Error::invalid("plane.normal", nn, "unit vector: | |n| - 1 | <= 1e-9"));
    }
    if !plane.offset.is_finite() {
        return Err(Error::invalid("plane.offset", plane.offset, "finite"));
    }
    if let Some(s) = shape.as_sphere() {
        return Ok(contact_sphere_plane(pose.position, s.radius, plane));
    }
    if let Some(s) = shape.swept_segment() {
        return Ok(contact_capsule_plane(pose.position, pose.orientation.rotate(Vec3::Z), s, plane));
    }
    Ok(each_shape!(shape, s => contact_convex_plane(s, pose, plane)))
}

/// The angle ω ∈ [0, π/2] between two tangent directions taken as lines, in the plane ⊥ `n`
/// (both are projected onto it first). Returns 0 if either projection vanishes. The angle is
/// the crate's own [`crate::math::atan2_first_quadrant`] (within [`tol::ATAN2_ULP`] ulp; the
/// platform's `atan2` before, which cost 140 instructions per HM contact-step).
pub fn principal_angle(d_i: Vec3, d_j: Vec3, n: Vec3) -> f64 {
    let a = d_i - n * n.dot(d_i);
    let b = d_j - n * n.dot(d_j);
    let c = crate::math::abs(a.dot(b));
    let s = crate::math::abs(a.cross(b).dot(n));
    if a.norm2() == 0.0 || b.norm2() == 0.0 { 0.0 } else { crate::math::atan2_first_quadrant(s, c) }
}

/// Principal curvatures and directions of both bodies at a contact found by [`contact`], and
/// the angle ω between the ρI directions (see [`ContactCurvatures`]). Separate from
/// [`contact`] so that linear-spring runs do not pay for it.
pub fn contact_curvatures(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, c: &Contact) -> Result<ContactCurvatures, Error> {
    validate_shape(shape_i)?;
    validate_shape(shape_j)?;
    Ok(contact_curvatures_of_frames(c, curvature_frame(shape_i, pose_i, c.point_i)?, curvature_frame(shape_j, pose_j, c.point_j)?))
}

/// Both bodies' validated shapes and poses whose bounding spheres overlap: their broad-phase
/// half extents; `None` when the bounding spheres are apart.
#[inline(always)]
fn near_pair(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose) -> Result<Option<(Vec3, Vec3)>, Error> {
    validate_shape(shape_i)?;
    validate_shape(shape_j)?;
    validate_pose(pose_i, "pose_i.position", "pose_i.orientation")?;
    validate_pose(pose_j, "pose_j.position", "pose_j.orientation")?;
    let (bi, hi) = shape_i.broad_phase_bounds();
    let (bj, hj) = shape_j.broad_phase_bounds();
    Ok(bounding_spheres_overlap(pose_i.position, bi, pose_j.position, bj).then_some((hi, hj)))
}

/// The contact's curvatures from both bodies' frames at their contact points. The ρI
/// directions are projected onto the contact tangent plane: at edges of flat superellipsoids
/// (ρI ~ 1e9/m) the shape's direction can lean out of it by a few 1e-2.
#[inline(always)]
fn contact_curvatures_of_frames(c: &Contact, fi: CurvatureFrame, fj: CurvatureFrame) -> ContactCurvatures {
    let tangent = |mut f: CurvatureFrame| {
        f.dir1 = (f.dir1 - c.normal * c.normal.dot(f.dir1)).try_normalize().unwrap_or_else(|| c.normal.any_orthonormal());
        f
    };
    let (ci, cj) = (tangent(fi), tangent(fj));
    let umbilic = |f: &CurvatureFrame| (f.rho1 - f.rho2) <= tol::CONTACT_UMBILIC_REL * f.rho1;
    let omega = if umbilic(&ci) || umbilic(&cj) { 0.0 } else { principal_angle(ci.dir1, cj.dir1, c.normal) };
    ContactCurvatures::from_frames(&ci, &cj, omega)
}

/// [`contact`] and, for a contact, [`contact_curvatures`] in one call. For two
/// superellipsoids the curvatures come from the contact solver's own curvature tensors at its
/// last support evaluation ([`crate::geom::common_normal::SolverCurvatures`]) instead of a
/// separate evaluation of both shapes' curvature at the contact points (no powers, no
/// rotations to the body frames: 2 400 → about 500 instructions per contact, ω included, on
/// the consolidated G3 specimen). The contact and the warm start are [`contact`]'s, bit for bit; the curvatures
/// are those of [`contact_curvatures`] to rounding when the solve ended on an evaluated step,
/// and otherwise (a predicted last step, see [`crate::geom::common_normal`]) those at a normal
/// within 1e-6 rad of the contact normal: within [`tol::SOLVER_CURVATURE_REL`] of ρI, the
/// stiffness within [`tol::SOLVER_CURVATURE_KN_REL`] (`kernels/tests/geom_contact_curvatures.rs`).
/// Other pairs take [`contact`] then [`contact_curvatures`].
pub fn contact_and_curvatures(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, warm: &mut WarmStart) -> Result<Option<(Contact, ContactCurvatures)>, Error> {
    contact_and_curvatures_with(shape_i, pose_i, shape_j, pose_j, warm, &SolverSettings::DEFAULT)
}

/// [`contact_and_curvatures`] with the common-normal solver's `settings` (see
/// [`contact_with`]).
pub fn contact_and_curvatures_with(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<(Contact, ContactCurvatures)>, Error> {
    if let Some((a, b)) = superellipsoid_pair(shape_i, pose_i, shape_j, pose_j)? {
        return contact_and_curvatures_prepared(&a, &b, warm, settings);
    }
    match contact_with(shape_i, pose_i, shape_j, pose_j, warm, settings)? {
        Some(c) => Ok(Some((c, contact_curvatures(shape_i, pose_i, shape_j, pose_j, &c)?))),
        None => Ok(None),
    }
}

/// Two superellipsoids prepared for one solve, after the checks of the other pairs
/// ([`validate_shape`] of `i` then `j`, then [`validate_pose`] of `i` then `j`, with the
/// fields' names); `None` for any other pair of shapes. Both entry points take the DEM step's
/// route for such a pair (one mechanism: each body's rotation matrix and constants built once
/// per call, not once for the broad phase and again for the solve); the generic support-map
/// route behind the same broad phase gives the same contact and warm start, bit for bit
/// (`kernels/tests/geom_prepared.rs`).
#[inline(always)]
fn superellipsoid_pair(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose) -> Result<Option<(PreparedSuperellipsoid, PreparedSuperellipsoid)>, Error> {
    let (Shape::Superellipsoid(a), Shape::Superellipsoid(b)) = (shape_i, shape_j) else { return Ok(None) };
    validate_shape(shape_i)?;
    validate_shape(shape_j)?;
    validate_pose(pose_i, "pose_i.position", "pose_i.orientation")?;
    validate_pose(pose_j, "pose_j.position", "pose_j.orientation")?;
    Ok(Some((PreparedSuperellipsoid::of_valid(a, pose_i), PreparedSuperellipsoid::of_valid(b, pose_j))))
}

/// A validated superellipsoid at a validated pose with what every contact solve of the body
/// needs of it alone: its rotation matrix (body → world), its ε1 = ε2 constants
/// ([`EqualEpsForm`]) and its broad-phase radius ([`Superellipsoid::bounding_radius_bound`]).
/// A DEM step builds one per body and hands it to every pair the body is in
/// ([`contact_prepared`], [`contact_and_curvatures_prepared`]) instead of rebuilding them per
/// pair: on the consolidated 5000-grain G3 specimen (HM, callgrind over 5 steps of
/// `examples/dem_profile.rs`) 6 244 → 5 778 instructions per contact-step, the state digest
/// unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreparedSuperellipsoid {
    /// The shape (body frame).
    pub shape: Superellipsoid,
    /// Its pose.
    pub pose: Pose,
    /// `pose.orientation.to_mat3()`.
    pub rot: Mat3,
    /// `EqualEpsForm::new(&shape)`.
    pub form: Option<EqualEpsForm>,
    /// `shape.bounding_radius_bound()`.
    pub bound: f64,
}

impl PreparedSuperellipsoid {
    /// `shape` at `pose` prepared, or `None` when `shape` is not a superellipsoid or the shape
    /// or the pose fails [`validate_shape`] / [`validate_pose`] (the unprepared routines, which
    /// name the failing field, are then the caller's path).
    #[inline]
    pub fn new(shape: &Shape, pose: &Pose) -> Option<Self> {
        let Shape::Superellipsoid(s) = shape else { return None };
        if validate_shape(shape).is_err() || validate_pose(pose, "pose.position", "pose.orientation").is_err() {
            return None;
        }
        Some(Self::of_valid(s, pose))
    }

    /// `shape`'s constants at the identity pose (for [`Self::at`]), or `None` when `shape` is
    /// not a superellipsoid or fails [`validate_shape`].
    #[inline]
    pub fn of_shape(shape: &Shape) -> Option<Self> {
        let Shape::Superellipsoid(s) = shape else { return None };
        validate_shape(shape).ok()?;
        Some(Self::of_valid(s, &Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY }))
    }

    /// This body's shape at `pose`: [`Self::new`] of the same shape and `pose`, bit for bit,
    /// without computing the shape's constants again (`None` when `pose` fails
    /// [`validate_pose`]).
    #[inline(always)]
    pub fn at(&self, pose: &Pose) -> Option<Self> {
        validate_pose(pose, "pose.position", "pose.orientation").ok()?;
        Some(PreparedSuperellipsoid { pose: *pose, rot: pose.orientation.to_mat3(), ..*self })
    }

    /// The prepared body of a shape and pose already validated.
    #[inline(always)]
    fn of_valid(s: &Superellipsoid, pose: &Pose) -> Self {
        PreparedSuperellipsoid { shape: *s, pose: *pose, rot: pose.orientation.to_mat3(), form: EqualEpsForm::new(s), bound: s.bounding_radius_bound() }
    }

    /// True when the bounding spheres and then the world boxes of the semi-axes of both
    /// bodies overlap (the broad phase of [`contact_with`], bit for bit).
    #[inline(always)]
    fn near(&self, o: &Self) -> bool {
        let half = |s: &Superellipsoid| Vec3::new(s.rx, s.ry, s.rz);
        bounding_spheres_overlap(self.pose.position, self.bound, o.pose.position, o.bound)
            && Aabb::of_rotated_box(half(&self.shape), self.pose.position, &self.rot).overlaps(&Aabb::of_rotated_box(half(&o.shape), o.pose.position, &o.rot))
    }
}

/// [`contact_with`] of two prepared superellipsoids: the same contact and warm start, bit for
/// bit.
pub fn contact_prepared(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<Contact>, Error> {
    if !a.near(b) {
        return Ok(None);
    }
    contact_superellipsoids(a, b, warm, settings)
}

/// [`contact_and_curvatures_with`] of two prepared superellipsoids: the same result, bit for
/// bit.
pub fn contact_and_curvatures_prepared(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid, warm: &mut WarmStart, settings: &SolverSettings) -> Result<Option<(Contact, ContactCurvatures)>, Error> {
    if !a.near(b) {
        return Ok(None);
    }
    let Some((c, s)) = contact_superellipsoids_curvatures(a, b, warm, settings)? else { return Ok(None) };
    let (fi, fj) = (curvature_from_tensor(s.t1, s.t2, s.a, s.det_a)?, curvature_from_tensor(s.t1, s.t2, s.b, s.det_b)?);
    Ok(Some((c, contact_curvatures_of_frames(&c, fi, fj))))
}
