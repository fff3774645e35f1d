//! Support mapping, bounding sphere and rotated bounding box of a superellipsoid.
//!
//! The normal at `R(θ, φ)` is parallel to
//! `m(θ, φ) = (s(cos θ, 2 − ε1) s(cos φ, 2 − ε2)/rx, s(sin θ, 2 − ε1) s(cos φ, 2 − ε2)/ry,
//! s(sin φ, 2 − ε2)/rz)` (the "dual superellipsoid"; follows from `R_θ × R_φ`). Inverting it in
//! closed form gives the point with a prescribed normal, which for a convex body is the point
//! maximising `d·x` (the support point). No iteration, no trigonometric calls.

use crate::linalg::{Quat, Vec3};
use crate::math::{self, signed_pow};
use crate::shape::superellipsoid::Superellipsoid;

/// `max_{t ∈ [0,1]} A t^ε + B (1 − t)^ε` for `A, B >= 0`: `max(A, B)` for ε >= 1 (convex in
/// t), `(A^k + B^k)^(1/k)` with `k = 1/(1 − ε)` for ε < 1 (stationary point; Hölder).
fn max_blend(a: f64, b: f64, eps: f64) -> f64 {
    if eps >= 1.0 {
        a.max(b)
    } else {
        let m = a.max(b);
        if m == 0.0 { return 0.0; }
        let k = 1.0 / (1.0 - eps);
        m * math::powf(math::powf(a / m, k) + math::powf(b / m, k), 1.0 / k)
    }
}

impl Superellipsoid {
    /// The surface point whose outward normal is the unit vector `n` (body frame); the same as
    /// [`Self::support_point`]`(n)`.
    pub fn point_with_normal(&self, n: Vec3) -> Vec3 { self.support_point(n) }

    /// The surface point maximising `d·x` (body frame), for any non-zero `d` (need not be unit).
    ///
    /// Closed form: with `m = (rx dx, ry dy, rz dz)` scaled to max-norm one,
    /// `cos θ ∝ s(mx, 1/(2 − ε1))`, `sin θ ∝ s(my, 1/(2 − ε1))`, `Λ = |(cos θ, sin θ)|` before
    /// normalisation, `cos φ ∝ Λ^((2 − ε1)/(2 − ε2))`, `sin φ ∝ s(mz, 1/(2 − ε2))`, then
    /// `R(θ, φ)`. Ellipsoids: `x = D²d/|Dd|` with `D = diag(r)`. Zero or non-finite `d`
    /// returns the pole `(0, 0, rz)`. Accuracy (measured, `shape_surface::support_point_accuracy_measured`,
    /// 800 directions on five shapes with ε ∈ [0.3, 1.9]): `|F(x)| ≤ 1.8e-15` and the normal at
    /// `x` is within 1.2e-15 rad of `d`.
    pub fn support_point(&self, d: Vec3) -> Vec3 {
        let m = Vec3::new(self.rx * d.x, self.ry * d.y, self.rz * d.z);
        let mm = m.abs().max_elem();
        if !(mm > 0.0 && mm.is_finite()) { return Vec3::new(0.0, 0.0, self.rz); }
        let m = m / mm;
        if self.is_ellipsoid() {
            let s = m.norm();
            return Vec3::new(self.rx * m.x / s, self.ry * m.y / s, self.rz * m.z / s);
        }
        let k1 = 1.0 / (2.0 - self.eps1);
        let k2 = 1.0 / (2.0 - self.eps2);
        let (g, h) = (signed_pow(m.x, k1), signed_pow(m.y, k1));
        let lam = math::hypot(g, h);
        let (ct, st) = if lam > 0.0 { (g / lam, h / lam) } else { (1.0, 0.0) };
        // λ |cos φ|^(2−ε2) = Λ^(2−ε1) and mz = λ s(sin φ, 2−ε2).
        let a = if lam > 0.0 { math::powf(lam, (2.0 - self.eps1) * k2) } else { 0.0 };
        let b = signed_pow(m.z, k2);
        let r = math::hypot(a, b);
        let (cp, sp) = (a / r, b / r);
        let cf = signed_pow(cp, self.eps2);
        Vec3::new(self.rx * signed_pow(ct, self.eps1) * cf, self.ry * signed_pow(st, self.eps1) * cf, self.rz * signed_pow(sp, self.eps2))
    }

    /// The support function `h(d) = max_x d·x` over the body.
    pub fn support_value(&self, d: Vec3) -> f64 { d.dot(self.support_point(d)) }

    /// Radius of the smallest centred sphere containing the body, `max |R(θ, φ)|`, in closed
    /// form: the maximum of `A t^ε + B (1 − t)^ε` over t is `max(A, B)` for ε ≥ 1 and
    /// `(A^k + B^k)^(1/k)`, `k = 1/(1 − ε)` for ε < 1; applied to the x–y section (ε1) and
    /// then to the meridian (ε2). Exact (tests compare with a dense scan and the corner of
    /// the cube-like limit).
    pub fn bounding_radius(&self) -> f64 {
        if self.is_ellipsoid() { return self.rx.max(self.ry).max(self.rz); }
        let xy = max_blend(self.rx * self.rx, self.ry * self.ry, self.eps1);
        math::sqrt(max_blend(xy, self.rz * self.rz, self.eps2))
    }

    /// Half-extents of the world-axis-aligned box around the body rotated by `q` (body →
    /// world) and centred at the origin: `h_i = h(Rᵀ e_i)`, the support function along the
    /// world axes. Exact (tight), three support evaluations.
    pub fn aabb_half_extents(&self, q: Quat) -> Vec3 {
        let r = q.to_mat3();
        Vec3::new(self.support_value(r.row(0)), self.support_value(r.row(1)), self.support_value(r.row(2)))
    }
}
