//! Support maps: the farthest point of a posed convex body in a world direction, with the
//! local radius-of-curvature tensor there. These are the only shape-specific inputs of the
//! common-normal solver in [`crate::geom::common_normal`].

use crate::linalg::{Quat, Vec3};
use crate::shape::Superellipsoid;
use crate::shape::superellipsoid_support::EqualEpsForm;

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
}

/// A convex body seen through its support map, for the common-normal solver.
pub trait SupportMap {
    /// Point with outward unit normal `n` (world frame); `None` when it cannot be computed
    /// finitely.
    fn support(&self, n: Vec3) -> Option<Vec3>;
    /// Point with outward unit normal `n` and its radius-of-curvature tensor in the tangent
    /// basis `(t1, t2)` (orthonormal, both ⊥ `n`).
    fn support_radii(&self, n: Vec3, t1: Vec3, t2: Vec3) -> Option<SupportPoint>;
    /// Radius of a bounding sphere about the body centre, m.
    fn bounding_radius(&self) -> f64;
    /// The body centre, in the solver's frame.
    fn centre(&self) -> Vec3;
    /// Body orientation and semi-axes, for cold-start candidate directions.
    fn frame(&self) -> (Quat, Vec3);
}

/// A sphere of radius `r` centred at `c`: support `c + r n`, radii `r I`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereSupport {
    /// Centre.
    pub c: Vec3,
    /// Radius.
    pub r: f64,
}

impl SupportMap for SphereSupport {
    #[inline]
    fn support(&self, n: Vec3) -> Option<Vec3> { Some(self.c + n * self.r) }
    #[inline]
    fn support_radii(&self, n: Vec3, _t1: Vec3, _t2: Vec3) -> Option<SupportPoint> {
        Some(SupportPoint { point: self.c + n * self.r, radii: Sym2::iso(self.r) })
    }
    #[inline]
    fn bounding_radius(&self) -> f64 { self.r }
    #[inline]
    fn centre(&self) -> Vec3 { self.c }
    #[inline]
    fn frame(&self) -> (Quat, Vec3) { (Quat::IDENTITY, Vec3::splat(self.r)) }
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
    /// `q` as a rotation matrix (body → world), built once per pair: a matrix–vector product
    /// is cheaper than a quaternion rotation, and each support evaluation does four.
    pub rot: crate::linalg::Mat3,
    /// Its transpose (world → body).
    pub rot_t: crate::linalg::Mat3,
    /// The shape's ε1 = ε2 constants (`None` for ε1 ≠ ε2), built once per pair.
    pub form: Option<EqualEpsForm>,
}

impl<'a> SuperellipsoidSupport<'a> {
    /// The support map of `shape` centred at `c` with orientation `q`; `scale` is the pair's
    /// length scale.
    #[inline]
    pub fn new(shape: &'a Superellipsoid, c: Vec3, q: Quat, scale: f64) -> Self {
        let rot = q.to_mat3();
        SuperellipsoidSupport { shape, c, q, min_curvature: 1.0 / (crate::tol::CONTACT_MAX_RADIUS_REL * scale), rot, rot_t: rot.transpose(), form: EqualEpsForm::new(shape) }
    }
}

/// `nᵀ adj(H) n` for a symmetric 3×3 `H`: the sum of the cofactors weighted by `n_i n_j`. For
/// the superellipsoid Hessian (no x–z, y–z terms) every cofactor but `h00 h11 − h01²` is a
/// single product, and that one loses at most a factor `p1²(e−1)²/(4(p1−1)(p2−1))` (≤ 1e3 for
/// ε ≤ 1.9) to cancellation, against the 1/ε_machine of `ac − b²` near a sharp ridge.
#[inline]
fn cofactor_form(h: &crate::linalg::Mat3, n: Vec3) -> f64 {
    let m = &h.m;
    let c00 = m[1][1] * m[2][2] - m[1][2] * m[1][2];
    let c11 = m[0][0] * m[2][2] - m[0][2] * m[0][2];
    let c22 = m[0][0] * m[1][1] - m[0][1] * m[0][1];
    let c01 = m[0][2] * m[1][2] - m[0][1] * m[2][2];
    let c02 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    let c12 = m[0][1] * m[0][2] - m[0][0] * m[1][2];
    n.x * n.x * c00 + n.y * n.y * c11 + n.z * n.z * c22 + 2.0 * (n.x * n.y * c01 + n.x * n.z * c02 + n.y * n.z * c12)
}

impl SupportMap for SuperellipsoidSupport<'_> {
    #[inline]
    fn support(&self, n: Vec3) -> Option<Vec3> {
        let p = self.c + self.rot.mul_vec(self.shape.point_with_normal(self.rot_t.mul_vec(n)));
        if p.is_finite() { Some(p) } else { None }
    }
    #[inline]
    fn support_radii(&self, n: Vec3, t1: Vec3, t2: Vec3) -> Option<SupportPoint> {
        let nb = self.rot_t.mul_vec(n);
        let (u, v) = (self.rot_t.mul_vec(t1), self.rot_t.mul_vec(t2));
        // ε1 = ε2: point and (diagonal) Hessian share their powers; otherwise the general
        // closed-form support point and the implicit Hessian at it. `adj` is `nbᵀ adj(∇∇f) nb`,
        // the determinant of the tangent block `Tᵀ ∇∇f T` (for an orthonormal frame (u, v, nb)
        // the 2×2 block's determinant is the (nb, nb) cofactor), from products of the Hessian's
        // entries without the cancellation of `ac − b²` (see below).
        let equal = match &self.form { Some(f) => self.shape.support_hessian_with(f, nb), None => None };
        let (pb, tu, adj) = if let Some((pb, d)) = equal {
            let hu = Vec3::new(d.x * u.x, d.y * u.y, d.z * u.z);
            let adj = nb.x * nb.x * (d.y * d.z) + nb.y * nb.y * (d.x * d.z) + nb.z * nb.z * (d.x * d.y);
            (pb, Sym2 { a: u.dot(hu), b: v.dot(hu), c: v.dot(Vec3::new(d.x * v.x, d.y * v.y, d.z * v.z)) }, adj)
        } else {
            let pb = self.shape.point_with_normal(nb);
            let h = self.shape.implicit_hessian(pb);
            let (hu, hv) = (h.mul_vec(u), h.mul_vec(v));
            (pb, Sym2 { a: u.dot(hu), b: 0.5 * (u.dot(hv) + v.dot(hu)), c: v.dot(hv) }, cofactor_form(&h, nb))
        };
        // |∇f| by Euler's relation: f is homogeneous of degree 2/ε2 (both of its terms are), so
        // x·∇f = 2/ε2 on the surface, and ∇f = |∇f| nb there: |∇f| = 2 / (ε2 nb·x). Saves the
        // six `powf` of the gradient; nb·x > 0 is the support value (the centre is inside).
        let g_inv = 0.5 * self.shape.eps2 * nb.dot(pb);
        let m = Sym2 { a: tu.a * g_inv, b: tu.b * g_inv, c: tu.c * g_inv };
        // The Weingarten eigenvalues: the larger from the 2×2 (no cancellation), the smaller as
        // det/κmax with det = adj/|∇f|². From the 2×2 alone (m − r, or ac − b²) the smaller one
        // is lost below ~1e-16 κmax — on the sharp ridge of an ε = (0.30, 1.75) body κmax is
        // 1.1e10/m and κmin 7e-7/m — and the inverted radius tensor came out with the wrong sign
        // (−1.4e6 m), which stalled Newton restarted at a converged normal (fuzz regression
        // `warm_restart_at_a_sharp_ridge_of_a_boxy_body`). Floor the smaller at the curvature of
        // the largest radius used, then invert: R = adj(M + shift I) / det(M + shift I).
        let (kmax, _) = m.eigenvalues();
        let det0 = adj * (g_inv * g_inv);
        let kmin = if kmax > 0.0 { det0 / kmax } else { kmax };
        let shift = if kmin < self.min_curvature { self.min_curvature - kmin } else { 0.0 };
        let (a, b, c) = (m.a + shift, m.b, m.c + shift);
        let inv_det = 1.0 / ((kmax + shift) * (kmin + shift));
        let radii = Sym2 { a: c * inv_det, b: -b * inv_det, c: a * inv_det };
        let point = self.c + self.rot.mul_vec(pb);
        if point.is_finite() && radii.a.is_finite() && radii.b.is_finite() && radii.c.is_finite() {
            Some(SupportPoint { point, radii })
        } else {
            None
        }
    }
    #[inline]
    fn bounding_radius(&self) -> f64 { self.shape.bounding_radius() }
    #[inline]
    fn centre(&self) -> Vec3 { self.c }
    #[inline]
    fn frame(&self) -> (Quat, Vec3) { (self.q, Vec3::new(self.shape.rx, self.shape.ry, self.shape.rz)) }
}
