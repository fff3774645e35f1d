//! The posed superellipsoid the contact solver works on ([`SuperellipsoidSupport`]: the shape,
//! its pose and the constants built once per pair, [`EqualEpsForm`]) and the shape's
//! capabilities ([`ConvexShape`]). The support map's routines are in
//! `superellipsoid_support.rs`; this file holds the data, so that the support-map trait can
//! name the posed body (for the paired evaluation of two bodies) without a circle of files.

use crate::error::Error;
use crate::linalg::{Quat, Vec3};
use crate::shape::superellipsoid::Superellipsoid;
use crate::shape::{ConvexShape, CurvatureFrame, CurvatureLimits, CurvatureRegularisation};

/// The constants of the ε1 = ε2 support map and Hessian of one shape, computed once per pair
/// by [`SuperellipsoidSupport::new`]: `κ = ε/(2 − ε)`, the Hessian
/// factors `p(p − 1)/r_i²` (`p = 2/ε`; ellipsoids: the Hessian `2/r_i²` itself).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EqualEpsForm {
    pub(crate) kappa: f64,
    pub(crate) ellipsoid: bool,
    pub(crate) hess: Vec3,
    /// `p − 2`, for the floored value `SINGULAR_FLOOR^(p−2)` (computed only where needed).
    pub(crate) p_minus_2: f64,
}

impl EqualEpsForm {
    /// The constants of `s`, or `None` when ε1 ≠ ε2.
    pub fn new(s: &Superellipsoid) -> Option<Self> {
        if s.eps1 != s.eps2 {
            return None;
        }
        let r2 = Vec3::new(s.rx * s.rx, s.ry * s.ry, s.rz * s.rz);
        if s.is_ellipsoid() {
            return Some(EqualEpsForm { kappa: 1.0, ellipsoid: true, hess: Vec3::new(2.0 / r2.x, 2.0 / r2.y, 2.0 / r2.z), p_minus_2: 0.0 });
        }
        let p = 2.0 / s.eps1;
        let c = p * (p - 1.0);
        Some(EqualEpsForm { kappa: s.eps1 / (2.0 - s.eps1), ellipsoid: false, hess: Vec3::new(c / r2.x, c / r2.y, c / r2.z), p_minus_2: p - 2.0 })
    }
}

/// A posed superellipsoid seen through the shape's support point
/// ([`Superellipsoid::point_with_normal`]) and its implicit gradient and Hessian.
///
/// The radius-of-curvature tensor is the inverse of the Weingarten map `M = Tᵀ ∇∇f T / |∇f|`
/// (|∇f| from Euler's relation for the homogeneous `f`, see `support_radii`)
/// (T the tangent basis in the body frame). Its smaller eigenvalue is taken as `det M / κmax`
/// with `det M = nᵀ adj(∇∇f) n / |∇f|²` (no cancellation; the 2×2's own `ac − b²` loses it
/// along sharp ridges, where κmax/κmin reaches 1e16), and both are floored at
/// `1/(CONTACT_MAX_RADIUS_REL · scale)` before inversion, so flat face centres (ε < 1) give a
/// large finite radius instead of a division by zero. Measured against central differences of
/// the support point along a sharp ridge (radii to 1.4e7 m): 3.3e-5 relative, the differencing
/// error (`kernels/tests/geom_contact.rs`, `radius_tensor_at_a_sharp_ridge_matches_finite_differences`).
#[derive(Clone, Copy, Debug)]
pub struct SuperellipsoidSupport<'a> {
    /// The shape (body frame).
    pub shape: &'a Superellipsoid,
    /// Centre, in the solver's frame.
    pub c: Vec3,
    /// Orientation, body → world.
    pub q: Quat,
    /// Smallest curvature the Newton model uses, 1/m.
    pub min_curvature: f64,
    /// `q` as a rotation matrix (body → world), built once per body and step
    /// ([`crate::geom::PreparedSuperellipsoid`]) or once per pair: a matrix–vector product is
    /// cheaper than a quaternion rotation, and each support evaluation does four — three
    /// world → body by the transpose's product ([`crate::linalg::Mat3::tr_mul_vec`], the
    /// arithmetic of `rot.transpose().mul_vec`, so no transpose is stored or copied per pair),
    /// one body → world.
    pub rot: crate::linalg::Mat3,
    /// The shape's ε1 = ε2 constants (`None` for ε1 ≠ ε2), built once per pair.
    pub form: Option<EqualEpsForm>,
}

impl<'a> SuperellipsoidSupport<'a> {
    /// The support map of `shape` centred at `c` with orientation `q`; `scale` is the pair's
    /// length scale.
    #[inline]
    pub fn new(shape: &'a Superellipsoid, c: Vec3, q: Quat, scale: f64) -> Self { Self::with_rotation(shape, c, q, q.to_mat3(), scale) }

    /// [`Self::new`] with `rot = q.to_mat3()` already built (the same map, bit for bit).
    #[inline]
    pub fn with_rotation(shape: &'a Superellipsoid, c: Vec3, q: Quat, rot: crate::linalg::Mat3, scale: f64) -> Self {
        Self::with_rotation_form(shape, c, q, rot, EqualEpsForm::new(shape), scale)
    }

    /// [`Self::with_rotation`] with `form = EqualEpsForm::new(shape)` already built (the same
    /// map, bit for bit): a body in many pairs builds both once
    /// ([`crate::geom::PreparedSuperellipsoid`]).
    #[inline]
    pub fn with_rotation_form(shape: &'a Superellipsoid, c: Vec3, q: Quat, rot: crate::linalg::Mat3, form: Option<EqualEpsForm>, scale: f64) -> Self {
        SuperellipsoidSupport { shape, c, q, min_curvature: 1.0 / (crate::tol::CONTACT_MAX_RADIUS_REL * scale), rot, form }
    }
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
    fn contains(&self, p: Vec3) -> bool { self.contains_point(p) }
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
    fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits { Superellipsoid::curvature_limits_with(self, r) }
}
