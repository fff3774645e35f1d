//! Curvature records shared by the shapes, the contact geometry and the stiffness: the
//! principal curvatures of one surface at a point, and those of two surfaces at a contact.

use crate::linalg::Vec3;
use crate::shape::{CurvatureRegularisation, Shape};

/// Principal curvatures and the direction of the larger one at a surface point.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct CurvatureFrame {
    /// Larger principal curvature ρI, 1/m (positive for convex).
    pub rho1: f64,
    /// Smaller principal curvature ρII ≤ ρI, 1/m.
    pub rho2: f64,
    /// Unit direction of ρI (tangent to the surface), in the frame of the point.
    pub dir1: Vec3,
}

/// Principal curvatures of both bodies at a contact (1/m) and the angle between their
/// larger-curvature directions (rad): what the contact geometry
/// ([`crate::geom::contact_curvatures`]) produces and the elliptical Hertz–Mindlin stiffness
/// ([`crate::phys::hertz_mindlin_elliptic()`]) consumes.
///
/// `omega` (ω, eq. 14 of Zhao, Evans & Zhou 2018) is the angle in the tangent plane between
/// the ρI directions of `i` and `j`, taken as lines (sign-free): `ω = atan2(|d_i × d_j|·n,
/// |d_i·d_j|)` after projecting both onto the plane ⊥ `n`, so ω ∈ [0, π/2] as produced by the
/// geometry (the stiffness accepts any angle). Eq. 14 uses only cos 2ω, which is the same for
/// the ρII directions. When a body is umbilic at the contact (ρI = ρII, e.g. a sphere) its ρI
/// direction is undefined, the term it multiplies in eq. 14 vanishes, and ω is reported as 0.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct ContactCurvatures {
    /// ρI of body i (larger), 1/m.
    pub rho1_i: f64,
    /// ρII of body i (smaller, ≥ 0), 1/m.
    pub rho2_i: f64,
    /// ρI of body j, 1/m.
    pub rho1_j: f64,
    /// ρII of body j, 1/m.
    pub rho2_j: f64,
    /// Angle between the ρI directions of i and j, rad.
    pub omega: f64,
}

impl ContactCurvatures {
    /// The curvatures of body `i` from `frame_i`, of body `j` from `frame_j`, and the angle ω
    /// between their ρI directions (the directions themselves are dropped).
    #[inline]
    pub fn from_frames(frame_i: &CurvatureFrame, frame_j: &CurvatureFrame, omega: f64) -> Self {
        ContactCurvatures { rho1_i: frame_i.rho1, rho2_i: frame_i.rho2, rho1_j: frame_j.rho1, rho2_j: frame_j.rho2, omega }
    }

    /// Each body's curvatures clamped by its shape's bounds ([`Shape::curvature_limits`]), ω
    /// kept: what the HM stiffness uses. A sphere's `1/r` lies inside its bounds, so spheres
    /// pass unchanged.
    #[inline]
    pub fn regularised(self, shape_i: &Shape, shape_j: &Shape) -> Self { self.regularised_with(shape_i, shape_j, CurvatureRegularisation::DEFAULT) }

    /// [`Self::regularised`] with the factors of `r` ([`Shape::curvature_limits_with`]).
    #[inline]
    pub fn regularised_with(self, shape_i: &Shape, shape_j: &Shape, r: CurvatureRegularisation) -> Self {
        let (li, lj) = (shape_i.curvature_limits_with(r), shape_j.curvature_limits_with(r));
        ContactCurvatures { rho1_i: li.clamp(self.rho1_i), rho2_i: li.clamp(self.rho2_i), rho1_j: lj.clamp(self.rho1_j), rho2_j: lj.clamp(self.rho2_j), omega: self.omega }
    }
}
