//! The superellipsoid: parameters and validation.
//!
//! Surface (ERRATA items 1–2: one exponent for x and y, no ε prefactors):
//!
//! `f(x) = (|x/rx|^(2/ε1) + |y/ry|^(2/ε1))^(ε1/ε2) + |z/rz|^(2/ε2) = 1`,
//!
//! parametrised by `x = rx s(cos θ, ε1) s(cos φ, ε2)`, `y = ry s(sin θ, ε1) s(cos φ, ε2)`,
//! `z = rz s(sin φ, ε2)` with `s(t, ε) = sign(t)|t|^ε`, θ ∈ [−π, π], φ ∈ [−π/2, π/2].
//!
//! Methods, all in the body frame (the names are a contract for contact detection):
//!
//! | method | file |
//! |---|---|
//! | `implicit` (F = f − 1), `implicit_radial` (f^(ε2/2) − 1), `implicit_gradient`, `implicit_hessian` | `superellipsoid_surface.rs` |
//! | `point(θ, φ)`, `param_derivatives(θ, φ)` → [`ParamDerivatives`](super::ParamDerivatives), `angles_of(p)` | `superellipsoid_surface.rs` |
//! | `outward_normal(p)` | `superellipsoid_surface.rs` |
//! | `support_point(d)`, `point_with_normal(n)`, `support_value(d)`, `bounding_radius()`, `bounding_radius_bound()`, `aabb_half_extents(q)`; the posed support map `SuperellipsoidSupport` | `superellipsoid_support.rs` |
//! | the [`ConvexShape`] implementation (the shape's capabilities, delegating to the above) | this file |
//! | `curvature(p)`, `curvature_at(θ, φ)`, `curvature_implicit(p)`, `curvature_parametric(θ, φ)`, `curvature_limits()`, `curvature_regularized(p)` | `superellipsoid_curvature.rs` |
//! | `volume()`, `second_moments()`, `inertia_per_density()`, `inertia(ρ)`, `mass(ρ)`, `equivalent_diameter()`, `paper_family_with_diameter(d, η, ε)` | `superellipsoid_mass.rs` |

use crate::error::{check_open, check_positive, Error};
use crate::linalg::{Quat, Vec3};
use crate::shape::superellipsoid_support::SuperellipsoidSupport;
use crate::shape::{ConvexShape, CurvatureFrame, CurvatureLimits};

/// A superellipsoid with semi-axes `rx, ry, rz` (m) and exponents `eps1` (x–y, θ direction)
/// and `eps2` (φ direction), in the convex range `0 < ε < 2`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Superellipsoid {
    /// Semi-axis along body x, m.
    pub rx: f64,
    /// Semi-axis along body y, m.
    pub ry: f64,
    /// Semi-axis along body z, m.
    pub rz: f64,
    /// Exponent ε1 (θ, the x–y cross-section).
    pub eps1: f64,
    /// Exponent ε2 (φ, the meridian).
    pub eps2: f64,
}

/// The valid exponent range, in words.
pub const EPS_RANGE: &str = "0 < eps < 2 (convex superellipsoids)";

impl Superellipsoid {
    /// Validated constructor. Errors name `rx`, `ry`, `rz` (in (0, inf)) or `eps1`, `eps2`
    /// (in (0, 2)).
    pub fn new(rx: f64, ry: f64, rz: f64, eps1: f64, eps2: f64) -> Result<Self, Error> {
        check_positive("rx", rx)?;
        check_positive("ry", ry)?;
        check_positive("rz", rz)?;
        check_open("eps1", eps1, 0.0, 2.0, EPS_RANGE)?;
        check_open("eps2", eps2, 0.0, 2.0, EPS_RANGE)?;
        Ok(Superellipsoid { rx, ry, rz, eps1, eps2 })
    }

    /// The paper's family: `rx = ry = r`, `rz = η r`, `ε1 = ε2 = ε`.
    /// Errors name `r` (in (0, inf)), `eta` (in (0, inf)) or `eps` (in (0, 2)).
    pub fn paper_family(r: f64, eta: f64, eps: f64) -> Result<Self, Error> {
        check_positive("r", r)?;
        check_positive("eta", eta)?;
        check_open("eps", eps, 0.0, 2.0, EPS_RANGE)?;
        Ok(Superellipsoid { rx: r, ry: r, rz: eta * r, eps1: eps, eps2: eps })
    }

    /// True for an ellipsoid (ε1 = ε2 = 1), which takes cheaper closed-form paths.
    #[inline]
    pub fn is_ellipsoid(&self) -> bool { self.eps1 == 1.0 && self.eps2 == 1.0 }

    /// True for a sphere in superellipsoid clothing (equal axes, ε1 = ε2 = 1).
    #[inline]
    pub fn is_sphere(&self) -> bool { self.is_ellipsoid() && self.rx == self.ry && self.ry == self.rz }
}

impl ConvexShape for Superellipsoid {
    type Posed<'a> = SuperellipsoidSupport<'a>;
    #[inline]
    fn validate(&self) -> Result<(), Error> {
        // The common case in one pass of comparisons (every contact validates both shapes);
        // the constructor names the failing field.
        // On the bits: `0 < v < ∞` iff `bits − 1 < bits(∞) − 1` (unsigned; −0, negatives and NaN
        // wrap or exceed), `0 < v < 2` iff `bits − 1 < bits(2) − 1`.
        let b = |v: f64| v.to_bits().wrapping_sub(1);
        let axes = b(self.rx).max(b(self.ry)).max(b(self.rz));
        let eps = b(self.eps1).max(b(self.eps2));
        if axes < f64::INFINITY.to_bits() - 1 && eps < 2f64.to_bits() - 1 {
            return Ok(());
        }
        Superellipsoid::new(self.rx, self.ry, self.rz, self.eps1, self.eps2).map(|_| ())
    }
    fn volume(&self) -> f64 { Superellipsoid::volume(self) }
    fn inertia_per_density(&self) -> Vec3 { Superellipsoid::inertia_per_density(self) }
    fn equivalent_diameter(&self) -> f64 { Superellipsoid::equivalent_diameter(self) }
    fn contains(&self, p: Vec3) -> bool { self.implicit(p) <= 0.0 }
    fn bounding_radius(&self) -> f64 { Superellipsoid::bounding_radius(self) }
    fn aabb_half_extents(&self, q: Quat) -> Vec3 { Superellipsoid::aabb_half_extents(self, q) }
    #[inline]
    fn broad_phase_bounds(&self) -> (f64, Vec3) { (self.bounding_radius_bound(), Vec3::new(self.rx, self.ry, self.rz)) }
    #[inline]
    fn length_scale(&self) -> f64 { self.rx.min(self.ry).min(self.rz) }
    #[inline]
    fn support_point(&self, d: Vec3) -> Vec3 { Superellipsoid::support_point(self, d) }
    #[inline]
    fn posed(&self, centre: Vec3, q: Quat, scale: f64) -> Self::Posed<'_> {
        SuperellipsoidSupport::new(self, centre, q, scale)
    }
    fn curvature(&self, p: Vec3) -> CurvatureFrame { Superellipsoid::curvature(self, p) }
    fn curvature_limits(&self) -> CurvatureLimits { Superellipsoid::curvature_limits(self) }
}
