//! Contact detection: generic routines over the shapes' capabilities, closed forms where
//! they beat them, and a dispatcher.
//!
//! Every routine works on two posed bodies `i`, `j` and returns a [`Contact`] whose normal
//! points from `i` to `j`, or `None` when the bodies are separated. Every pair routine returns
//! [`Error::Degenerate`](crate::Error::Degenerate) for two bodies at the same centre (no
//! contact normal) and [`Error::InvalidParameter`](crate::Error::InvalidParameter) naming a
//! non-finite centre, radius or orientation, never a silent `None`.
//!
//! | pair                       | method                                                          | file |
//! |----------------------------|-----------------------------------------------------------------|------|
//! | sphere–sphere              | closed form                                                     | [`contact_sphere_sphere()`] |
//! | sphere–plane               | closed form                                                     | [`contact_sphere_plane()`] |
//! | capsule–capsule, capsule–sphere | closed form: segment closest points, then two spheres      | [`contact_capsule_capsule()`] |
//! | capsule–plane              | closed form: the end spheres                                    | [`contact_capsule_plane()`] |
//! | any convex shape–plane     | support point with the plane's normal                           | [`contact_convex_plane()`] |
//! | any two convex shapes      | common-normal Newton ([`common_normal`]) on the support maps, warm start | [`contact_convex()`] |
//!
//! [`dispatch::contact`] runs a broad phase ([`broad_phase`]: bounding spheres, then AABBs)
//! on the shapes' bounds, takes a closed form when both bodies are spheres or sphere-swept
//! segments ([`crate::shape::ConvexShape::swept_segment`]), and otherwise the
//! generic routine, monomorphised for the pair of shape kinds
//! ([`crate::shape::ConvexShape`], [`each_shape!`](crate::shape)). Curvatures at the contact
//! (the inputs of the elliptical Hertz–Mindlin stiffness) are computed only on request by
//! [`dispatch::contact_curvatures`]. A DEM step prepares each superellipsoid once
//! ([`PreparedSuperellipsoid`]: validation, rotation matrix, shape constants, broad-phase
//! radius) and solves its pairs with [`contact_prepared`] / [`contact_and_curvatures_prepared`],
//! the dispatcher's results bit for bit.

// `!(x > 0.0)` is deliberate throughout geom: NaN must fail the test and take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::error::Error;
use crate::linalg::{Quat, Vec3};

/// The centre offset `c_j − c_i` of a pair, checked: both centres finite (else an error
/// naming `name_i` or `name_j` and the offending component), distinct (else
/// [`Error::coincident_centres`]) and the squared distance finite.
#[inline]
pub(crate) fn centre_offset(c_i: Vec3, c_j: Vec3, name_i: &'static str, name_j: &'static str) -> Result<Vec3, Error> {
    let d = c_j - c_i;
    let d2 = d.norm2();
    if d2 > 0.0 && d2 <= f64::MAX {
        return Ok(d);
    }
    Err(centre_error(c_i, c_j, d2, name_i, name_j))
}

/// The error for a pair of centres that failed [`centre_offset`] (or the sphere–sphere test).
#[cold]
pub(crate) fn centre_error(c_i: Vec3, c_j: Vec3, d2: f64, name_i: &'static str, name_j: &'static str) -> Error {
    for (c, name) in [(c_i, name_i), (c_j, name_j)] {
        for v in [c.x, c.y, c.z] {
            if !v.is_finite() {
                return Error::invalid(name, v, "finite");
            }
        }
    }
    if d2 == 0.0 {
        Error::coincident_centres()
    } else {
        Error::invalid(name_j, crate::math::sqrt(d2), "|c_j - c_i| < 1e154 (squared distance finite)")
    }
}

/// Checks that an orientation quaternion is finite (unit length is the dispatcher's check).
#[inline]
pub(crate) fn finite_orientation(q: Quat, name: &'static str) -> Result<(), Error> {
    if q.is_finite() { Ok(()) } else { Err(Error::invalid(name, q.norm(), "finite unit quaternion")) }
}

/// How an iterative contact solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub enum ContactStatus {
    /// Closed form, or the iteration met its tolerance.
    #[default]
    Converged,
    /// The primary iteration failed and the fallback produced the result.
    Fallback,
    /// Neither converged: the result must not be used as a contact.
    Failed,
}

/// A contact between bodies `i` and `j`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Contact {
    /// Penetration depth δ ≥ 0 along the normal, m.
    pub delta: f64,
    /// Unit contact normal, from `i` to `j`, world frame.
    pub normal: Vec3,
    /// Contact point (midway between the two surface points), world frame.
    pub point: Vec3,
    /// Deepest point of `i`'s surface inside `j`, world frame.
    pub point_i: Vec3,
    /// Deepest point of `j`'s surface inside `i`, world frame.
    pub point_j: Vec3,
    /// Iterations used (0 for closed forms).
    pub iterations: u32,
    /// Convergence status.
    pub status: ContactStatus,
}

/// A body placed in the world: position of its centre and orientation (body → world).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pose {
    /// Centre, world frame, m.
    pub position: Vec3,
    /// Orientation, body → world.
    pub orientation: Quat,
}

/// An infinite plane `{x : normal·x = offset}`; `normal` is unit and points to the side where
/// particles live (into the specimen for a box wall).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Plane {
    /// Unit normal, pointing to the particles' side.
    pub normal: Vec3,
    /// Signed distance of the plane from the origin along `normal`, m.
    pub offset: f64,
}

/// Per-contact state a caller keeps between steps to warm-start the iterative solvers: the
/// last common normal (or separating direction), stored in body `i`'s frame so that a rigid
/// motion of the pair leaves it valid. `Default` is "no history" (a cold start).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct WarmStart {
    /// Last normal from `i` to `j`, in `i`'s body frame (unit when `valid`).
    pub normal_body_i: Vec3,
    /// True when `normal_body_i` holds a previous solution.
    pub valid: bool,
    /// The solution before `normal_body_i` (same frame), or zero when there is none: after a
    /// cold start, and after a solve that found the bodies apart. When both are held, the next
    /// solve starts from the linear extrapolation `normalize(2 n − n_previous)`.
    #[cfg_attr(feature = "serde", serde(default))]
    pub previous_body_i: Vec3,
    /// Output: when the last solve found the bodies apart, the gap `−g > 0` along
    /// `normal_body_i` (rotated to the world by body `i`'s orientation of that solve) — a
    /// certificate: the bodies stay apart while the points of both together move by less than
    /// this; 0 otherwise, and left unchanged when the broad phase separates the pair. The
    /// solver does not read it.
    #[cfg_attr(feature = "serde", serde(default))]
    pub gap: f64,
}

pub mod broad_phase;
pub mod common_normal;
pub mod contact_capsule_capsule;
pub mod contact_capsule_plane;
pub mod contact_convex;
pub mod contact_sphere_plane;
pub mod contact_sphere_sphere;
pub mod curvature;
pub mod dispatch;

pub use contact_capsule_capsule::{contact_capsule_capsule, segment_closest_parameters};
pub use contact_capsule_plane::contact_capsule_plane;
pub use contact_convex::{contact_convex, contact_convex_plane};
pub use contact_sphere_plane::contact_sphere_plane;
pub use contact_sphere_sphere::contact_sphere_sphere;
pub use curvature::{curvature_frame, curvature_from_tensor, superellipsoid_curvature_frame};
pub use common_normal::SolverSettings;
pub use contact_convex::contact_convex_with;
pub use dispatch::{contact, contact_and_curvatures, contact_and_curvatures_prepared, contact_and_curvatures_with, contact_curvatures, contact_plane, contact_prepared, contact_with, PreparedSuperellipsoid};

/// The shape layer's curvature record, re-exported: [`superellipsoid_curvature_frame`] and
/// [`curvature_frame`] return it.
pub use crate::shape::CurvatureFrame;
