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
