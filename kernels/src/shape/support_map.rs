//! Support maps: the farthest point of a posed convex body in a world direction, with the
//! local radius-of-curvature tensor there. These are the only shape-specific inputs of the
//! common-normal solver in [`crate::geom::common_normal`]; each shape's file implements
//! [`SupportMap`] for its posed form ([`crate::shape::ConvexShape::posed`]).

use crate::linalg::{Quat, Vec3};

/// A 2×2 symmetric tensor `[a b; b c]` in a tangent basis `(t1, t2)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Sym2 {
    /// `t1·T·t1`.
    pub a: f64,
    /// `t1·T·t2 = t2·T·t1`.
    pub b: f64,
    /// `t2·T·t2`.
    pub c: f64,
}

impl Sym2 {
    /// The isotropic tensor `s I`.
    #[inline]
    pub const fn iso(s: f64) -> Self { Sym2 { a: s, b: 0.0, c: s } }
    /// Sum.
    #[inline]
    pub fn plus(self, o: Sym2) -> Sym2 { Sym2 { a: self.a + o.a, b: self.b + o.b, c: self.c + o.c } }
    /// Eigenvalues `(λmax, λmin)`.
    #[inline]
    pub fn eigenvalues(self) -> (f64, f64) {
        let m = 0.5 * (self.a + self.c);
        let h = 0.5 * (self.a - self.c);
        // sqrt(h² + b²) rather than hypot (5× slower in glibc): entries are radii or
        // curvatures within [1e-12, 1e12] body sizes, far from overflow.
        let r = crate::math::sqrt(h * h + self.b * self.b);
        (m + r, m - r)
    }
}

/// A support point with normal `n`: `point` is the (world-frame) point of the body surface
/// whose outward unit normal is `n`, i.e. the maximiser of `n·x` over the body; `radii` is
/// the derivative `dp/dn` restricted to the tangent plane (the inverse of the Weingarten map,
/// i.e. the radius-of-curvature tensor), in the tangent basis the caller supplied.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SupportPoint {
    /// Surface point, world frame, relative to the solver's origin.
    pub point: Vec3,
    /// Radius-of-curvature tensor in the caller's tangent basis, m.
    pub radii: Sym2,
    /// The Weingarten map (curvature tensor) in the same basis before any floor, 1/m: the
    /// principal curvatures at `point` are its eigenvalues. Capsules: `1/r` on both axes (a
    /// model, as `radii`; the cylinder's zero curvature is not represented).
    pub curvature: Sym2,
    /// Its determinant, from the cofactors of the body's implicit Hessian where the shape
    /// has them (no cancellation of `ac − b²` along sharp ridges), 1/m².
    pub curvature_det: f64,
}

/// A convex body seen through its support map, for the common-normal solver.
pub trait SupportMap {
    /// Point with outward unit normal `n` (world frame); `None` when it cannot be computed
    /// finitely.
    fn support(&self, n: Vec3) -> Option<Vec3>;
    /// Point with outward unit normal `n` and its radius-of-curvature tensor in the tangent
    /// basis `(t1, t2)` (orthonormal, both ⊥ `n`).
    fn support_radii(&self, n: Vec3, t1: Vec3, t2: Vec3) -> Option<SupportPoint>;
    /// `(self.support_radii(n, t1, t2), other.support_radii(−n, t1, t2))`, both or `None`: the
    /// solver's evaluation of a pair. A map may override it to evaluate the two bodies together
    /// (the superellipsoid pairs the powers of two ε1 = ε2 bodies); the results must be the
    /// same as the two calls'.
    #[inline(always)]
    fn support_radii_pair<B: SupportMap>(&self, other: &B, n: Vec3, t1: Vec3, t2: Vec3) -> Option<(SupportPoint, SupportPoint)>
    where
        Self: Sized,
    {
        Some((self.support_radii(n, t1, t2)?, other.support_radii(-n, t1, t2)?))
    }
    /// The map as a posed ε1 = ε2 superellipsoid (not an ellipsoid), for
    /// [`Self::support_radii_pair`]; `None` (the default) for every other map.
    #[inline(always)]
    fn as_equal_eps_superellipsoid(&self) -> Option<&crate::shape::superellipsoid_posed::SuperellipsoidSupport<'_>> { None }
    /// Radius of a bounding sphere about the body centre, m.
    fn bounding_radius(&self) -> f64;
    /// The body centre, in the solver's frame.
    fn centre(&self) -> Vec3;
    /// Body orientation and semi-axes, for cold-start candidate directions.
    fn frame(&self) -> (Quat, Vec3);
}
