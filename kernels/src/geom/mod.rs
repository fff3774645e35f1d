//! Contact detection, one file per shape pair, and a dispatcher.
//!
//! Every routine works on two posed bodies `i`, `j` and returns a [`Contact`] whose normal
//! points from `i` to `j`, or `None` when the bodies are separated.

use crate::linalg::{Quat, Vec3};

/// Principal curvatures and the world-frame direction of the larger one at a surface point.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct CurvatureFrame {
    /// Larger principal curvature ρI, 1/m (positive for convex).
    pub rho1: f64,
    /// Smaller principal curvature ρII ≤ ρI, 1/m.
    pub rho2: f64,
    /// Unit direction of ρI in the world frame (tangent to the surface).
    pub dir1: Vec3,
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

pub mod contact_sphere_plane;
pub mod contact_sphere_sphere;

pub use contact_sphere_plane::contact_sphere_plane;
pub use contact_sphere_sphere::contact_sphere_sphere;
