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
//! | `support_point(d)`, `point_with_normal(n)`, `support_value(d)`, `bounding_radius()`, `bounding_radius_bound()`, `aabb_half_extents(q)`; the support map of the posed body | `superellipsoid_support.rs` |
//! | the posed body `SuperellipsoidSupport` (data, built once per pair) and the `ConvexShape` implementation (the shape's capabilities, delegating to the above) | `superellipsoid_posed.rs` |
//! | `curvature(p)`, `curvature_at(θ, φ)`, `curvature_implicit(p)`, `curvature_parametric(θ, φ)`, `curvature_limits()`, `curvature_regularized(p)` | `superellipsoid_curvature.rs` |
//! | `volume()`, `second_moments()`, `inertia_per_density()`, `inertia(ρ)`, `mass(ρ)`, `equivalent_diameter()`, `paper_family_with_diameter(d, η, ε)` | `superellipsoid_mass.rs` |

use crate::error::{check_open, check_positive, Error};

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
