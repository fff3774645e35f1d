//! Superellipsoid surface in the body frame: implicit function with gradient and Hessian, the
//! parametric map `R(θ, φ)` with its derivatives, its inverse, and the outward unit normal.
//!
//! Notation: `X = x/rx`, `Y = y/ry`, `Z = z/rz`, `p1 = 2/ε1`, `p2 = 2/ε2`, `e = ε1/ε2`,
//! `u = |X|^p1 + |Y|^p1`. The inside–outside function (paper eq. 5 with ERRATA item 2) is
//!
//! `f(p) = u^e + |Z|^p2`,  and [`Superellipsoid::implicit`] returns `F(p) = f(p) − 1`
//!
//! (negative inside, zero on the surface, positive outside). `f` is homogeneous of degree `p2`
//! (`f(λp) = λ^p2 f(p)`), so `f^(ε2/2)` is the ratio of `|p|` to the distance of the surface
//! along the same ray; [`Superellipsoid::implicit_radial`] returns `f^(ε2/2) − 1`.
//!
//! Parametrisation (paper eq. 30 with ERRATA item 1): with `s(t, ε) = sign(t)|t|^ε`,
//! `R(θ, φ) = (rx s(cos θ, ε1) s(cos φ, ε2), ry s(sin θ, ε1) s(cos φ, ε2), rz s(sin φ, ε2))`,
//! θ ∈ (−π, π], φ ∈ [−π/2, π/2]. Its derivatives are the paper's eq. 31–35 (checked term by
//! term, consistent with the form without the ε prefactors), written here in the equivalent
//! form `d²/dθ² s(cos θ, ε) = ε[(ε − 1) sin²θ s(cos θ, ε − 2) − s(cos θ, ε)]`, which is exact
//! for ε = 1 (no `0·∞` at cos θ = 0).
//!
//! Singular sets and how they are made finite: where a factor `|t|^k` with `k < 0` appears
//! (`t` = cos θ, sin θ, cos φ, sin φ in the parametric derivatives; `X`, `Y`, `Z`, `u` in the
//! Hessian), `|t|` is floored at [`SINGULAR_FLOOR`]. The value returned there is a finite
//! stand-in for a derivative that is genuinely infinite (ε < 1 in the parametric derivatives,
//! ε > 1 in the Hessian); elsewhere the floor changes nothing.

use crate::linalg::{Mat3, Vec3};
use crate::math::{self, abs, signed_pow};
use crate::shape::superellipsoid::Superellipsoid;

/// Floor on `|t|` in factors `|t|^k` (parametric derivatives: where `k < 0`; Hessian: all
/// coordinates): keeps every output finite at singular points while leaving the values at
/// `|t| > 1e-12` unchanged. With `k >= −2` the largest factor is `1e24`, whose square still
/// fits in f64.
pub const SINGULAR_FLOOR: f64 = 1e-12;

/// `|t|^k`, with `|t|` floored at [`SINGULAR_FLOOR`] when `k < 0`.
#[inline(always)]
fn pabs(t: f64, k: f64) -> f64 {
    let a = abs(t);
    if k < 0.0 { math::powf(if a > SINGULAR_FLOOR { a } else { SINGULAR_FLOOR }, k) } else if k == 0.0 { 1.0 } else { math::powf(a, k) }
}

/// `a^k` for `a > 0`: by products and `sqrt` for the exponents `k ∈ {0, ±1/2, 1, 3/2, 2, 3}`
/// (`ε = 2/(k + 2)`: 1, 4/5 and 4/3, 2/3, 4/7, 1/2, 2/5), each within 1.5 ulp (at most two
/// roundings); otherwise `e^(k ln a)`, whose error is at most `2|k ln a| + 2` ulp (the
/// rounding of `ln a` and of the product, amplified by the exponential: 3 ulp at `a = 0.5`,
/// `k = 0.86`; 2e-14 relative at `a = 1e-4`, `k = 4.7`; ≈ 6e-14 next to [`SINGULAR_FLOOR`], where
/// the value is a stand-in for a diverging or vanishing factor anyway; tested in this
/// module against `powf`). Measured
/// (`kernels/tests/shape_timing.rs`, same run length): the ε = 0.7 curvature takes 148 ns with
/// it against 160 ns with the platform `powf` (0.92×), the general shape 188 against 192 ns,
/// and the curvature reference errors are unchanged (1.40e-14). The exponent is fixed per
/// shape, so the branch is predicted.
#[inline(always)]
pub(crate) fn pow_shape_exponent(a: f64, k: f64) -> f64 {
    if k == 2.0 {
        a * a
    } else if k == 1.0 {
        a
    } else if k == 0.5 {
        math::sqrt(a)
    } else if k == -0.5 {
        1.0 / math::sqrt(a)
    } else if k == 0.0 {
        1.0
    } else if k == 3.0 {
        a * (a * a)
    } else if k == 1.5 {
        a * math::sqrt(a)
    } else {
        math::exp(k * math::ln(a))
    }
}

/// `sign(t)|t|^k` with the same floor (zero at `t = 0`).
#[inline(always)]
fn spow_floor(t: f64, k: f64) -> f64 {
    if t == 0.0 { 0.0 } else if t < 0.0 { -pabs(t, k) } else { pabs(t, k) }
}

/// `(s(t, ε), d/dα s(t, ε), d²/dα² s(t, ε))` for `t = cos α` (`is_cos`) or `t = sin α`, with
/// `(c, s) = (cos α, sin α)`.
#[inline(always)]
fn angle_power(c: f64, s: f64, eps: f64, is_cos: bool) -> (f64, f64, f64) {
    let (t, other, sgn) = if is_cos { (c, s, -1.0) } else { (s, c, 1.0) };
    let d0 = signed_pow(t, eps);
    // d/dα s(t, ε) = ε |t|^(ε−1) · dt/dα, with dt/dα = −sin α (cos) or cos α (sin).
    let d1 = eps * pabs(t, eps - 1.0) * sgn * other;
    // d²/dα² s(t, ε) = ε[(ε − 1) other² s(t, ε − 2) − s(t, ε)].
    let d2 = if eps == 1.0 { -d0 } else { eps * ((eps - 1.0) * other * other * spow_floor(t, eps - 2.0) - d0) };
    (d0, d1, d2)
}

/// The parametric point and its first and second derivatives at `(θ, φ)`, body frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct ParamDerivatives {
    /// `R(θ, φ)`.
    pub r: Vec3,
    /// `∂R/∂θ` (paper eq. 31).
    pub r_t: Vec3,
    /// `∂R/∂φ` (eq. 32).
    pub r_p: Vec3,
    /// `∂²R/∂θ²` (eq. 34).
    pub r_tt: Vec3,
    /// `∂²R/∂θ∂φ` (eq. 33).
    pub r_tp: Vec3,
    /// `∂²R/∂φ²` (eq. 35).
    pub r_pp: Vec3,
}

/// Gradient pieces shared by [`Superellipsoid::implicit_gradient`] and the Hessian.
#[derive(Clone, Copy)]
pub(crate) struct ImplicitParts {
    /// `(X, Y, Z)`.
    pub q: Vec3,
    /// `u = |X|^p1 + |Y|^p1`.
    pub u: f64,
}

impl Superellipsoid {
    #[inline(always)]
    pub(crate) fn parts(&self, p: Vec3) -> ImplicitParts {
        let q = Vec3::new(p.x / self.rx, p.y / self.ry, p.z / self.rz);
        let p1 = 2.0 / self.eps1;
        let u = math::powf(abs(q.x), p1) + math::powf(abs(q.y), p1);
        ImplicitParts { q, u }
    }

    /// Barr's inside–outside function minus one, `F(p) = f(p) − 1` with
    /// `f = (|x/rx|^(2/ε1) + |y/ry|^(2/ε1))^(ε1/ε2) + |z/rz|^(2/ε2)` (paper eq. 5, ERRATA 2):
    /// negative inside, zero on the surface, positive outside. Exact (a few ulps) for finite `p`.
    pub fn implicit(&self, p: Vec3) -> f64 {
        if self.is_ellipsoid() {
            let q = Vec3::new(p.x / self.rx, p.y / self.ry, p.z / self.rz);
            return q.norm2() - 1.0;
        }
        let ip = self.parts(p);
        math::powf(ip.u, self.eps1 / self.eps2) + math::powf(abs(ip.q.z), 2.0 / self.eps2) - 1.0
    }

    /// `F(p) ≤ 0` ([`Self::implicit`]), the same answer for every `p`, without the powers
    /// where two regions decide it (ε1, ε2 ≤ 2, not an ellipsoid; `X = x/rx`, ...):
    /// `max(|X|, |Y|, |Z|) > 1 + m` is outside (one term of `f` is then `≥ (1 + m)^(2/ε2)`),
    /// and `X² + Y² + Z² ≤ 1 − m` (ε1, ε2 ≤ 1: `f` is at most `(X² + Y² + Z²)^(1/ε2)`, by
    /// `a^q + b^q ≤ (a + b)^q` for `q ≥ 1`) or else `|X| + |Y| + |Z| ≤ 1 − m` (the hull of
    /// the six vertices, inside the convex body; `f` homogeneous of degree `2/ε2 ≥ 1`) is
    /// inside. The margin `m` = [`crate::tol::CONTAINS_MARGIN`] (1e-6) keeps both tests
    /// clear of `F`'s rounding (a few 1e-16), so that the floating-point `F` agrees; points
    /// between go to `F`. Checked against `implicit(p) <= 0.0` on random shapes and points
    /// near the surface, the regions' edges and the axes (`shape::superellipsoid` tests).
    #[inline]
    pub fn contains_point(&self, p: Vec3) -> bool {
        if !self.is_ellipsoid() && self.eps1 <= 2.0 && self.eps2 <= 2.0 {
            let m = crate::tol::CONTAINS_MARGIN;
            let (x, y, z) = (abs(p.x / self.rx), abs(p.y / self.ry), abs(p.z / self.rz));
            if x > 1.0 + m || y > 1.0 + m || z > 1.0 + m {
                return false;
            }
            let inner = if self.eps1 <= 1.0 && self.eps2 <= 1.0 { x * x + y * y + z * z } else { x + y + z };
            if inner <= 1.0 - m {
                return true;
            }
        }
        self.implicit(p) <= 0.0
    }

    /// The better-scaled inside–outside function `G(p) = f(p)^(ε2/2) − 1`, homogeneous of
    /// degree one plus a constant: `G(p) = |p| / |p_s| − 1` with `p_s` the surface point on the
    /// ray through `p`. Same zero set and normal direction as [`Self::implicit`].
    pub fn implicit_radial(&self, p: Vec3) -> f64 { math::powf(self.implicit(p) + 1.0, 0.5 * self.eps2) - 1.0 }

    /// `∇F(p)` (= `∇f`), body frame, 1/m. Exact limits on the coordinate planes and axes
    /// (every exponent of the gradient is positive for 0 < ε < 2), never NaN for finite `p`.
    pub fn implicit_gradient(&self, p: Vec3) -> Vec3 {
        if self.is_ellipsoid() {
            return Vec3::new(2.0 * p.x / (self.rx * self.rx), 2.0 * p.y / (self.ry * self.ry), 2.0 * p.z / (self.rz * self.rz));
        }
        let ip = self.parts(p);
        self.gradient_from(&ip)
    }

    #[inline(always)]
    pub(crate) fn gradient_from(&self, ip: &ImplicitParts) -> Vec3 {
        let (p1, p2, e) = (2.0 / self.eps1, 2.0 / self.eps2, self.eps1 / self.eps2);
        let q = ip.q;
        // ∂f/∂X = e u^(e−1) p1 s(X, p1 − 1); the product tends to 0 on the z axis.
        let (gx, gy) = if ip.u > 0.0 && ip.u.is_finite() {
            let k = e * math::powf(ip.u, e - 1.0) * p1;
            (k * signed_pow(q.x, p1 - 1.0), k * signed_pow(q.y, p1 - 1.0))
        } else {
            (0.0, 0.0)
        };
        let gz = p2 * signed_pow(q.z, p2 - 1.0);
        Vec3::new(gx / self.rx, gy / self.ry, gz / self.rz)
    }

    /// The Hessian `∇∇F(p)`, body frame, 1/m². Symmetric. Where a term diverges (ε1 > 1 on
    /// x = 0 or y = 0, ε2 > 1 on z = 0, and on the z axis when ε2 ≠ ε1) the coordinates are
    /// floored at [`SINGULAR_FLOOR`] (relative), so the result is finite and large.
    pub fn implicit_hessian(&self, p: Vec3) -> Mat3 {
        if self.is_ellipsoid() {
            return Mat3::diag(Vec3::new(2.0 / (self.rx * self.rx), 2.0 / (self.ry * self.ry), 2.0 / (self.rz * self.rz)));
        }
        let q = Vec3::new(p.x / self.rx, p.y / self.ry, p.z / self.rz);
        let h = self.hessian_scaled(q);
        let inv = Vec3::new(1.0 / self.rx, 1.0 / self.ry, 1.0 / self.rz);
        let mut m = h;
        for i in 0..3 { for j in 0..3 { m.m[i][j] *= inv[i] * inv[j]; } }
        m
    }

    /// Hessian of `f` with respect to `(X, Y, Z)`.
    #[inline(always)]
    fn hessian_scaled(&self, q: Vec3) -> Mat3 { self.grad_hess_scaled(q).1 }

    /// Gradient and Hessian of `f` with respect to `(X, Y, Z)` from four powers
    /// ([`pow_shape_exponent`]), with the
    /// floors of [`SINGULAR_FLOOR`] (the gradient differs from the exact
    /// [`Self::implicit_gradient`] only inside the floor band, by O(1e-12) relative).
    #[inline(always)]
    pub(crate) fn grad_hess_scaled(&self, q: Vec3) -> (Vec3, Mat3) {
        let (p1, p2, e) = (2.0 / self.eps1, 2.0 / self.eps2, self.eps1 / self.eps2);
        let fl = |t: f64| { let a = abs(t); if a > SINGULAR_FLOOR { a } else { SINGULAR_FLOOR } };
        let sx = if q.x < 0.0 { -1.0 } else { 1.0 };
        let sy = if q.y < 0.0 { -1.0 } else { 1.0 };
        let sz = if q.z < 0.0 { -1.0 } else { 1.0 };
        // Every coordinate is floored (not only where p − 2 < 0): this keeps the result
        // continuous in ε at face centres (|X|^(p−2) with p − 2 → 0⁺ is 0 at X = 0 but ≈ 1 at
        // X = 1e-12) and keeps u > 0 on the z axis.
        let (a, b) = (fl(q.x), fl(q.y));
        // One powf per coordinate: a^(p1−2), then a^(p1−1) and a^p1 by multiplication.
        let (a2, b2) = (pow_shape_exponent(a, p1 - 2.0), pow_shape_exponent(b, p1 - 2.0));
        let (a1, b1) = (a2 * a, b2 * b);
        let r = (a2, b2, a1, b1, a1 * a + b1 * b);
        let (a2, b2, a1, b1, u) = r;
        let w = pow_shape_exponent(u, e); // u^e (the paper's ε1 = ε2: no call)
        // Divided by u: a1 = a^(p1−1)/u ≤ 1/a, a2 = a^(p1−2)/u ≤ 1/a². If u underflows
        // (ε1 ≲ 0.05 near the z axis) the x–y terms are dropped rather than made NaN.
        let iu = if u > f64::MIN_POSITIVE { 1.0 / u } else { 0.0 };
        let (a1, b1, a2, b2) = (a1 * iu, b1 * iu, a2 * iu, b2 * iu);
        let gau = p1 * a1;
        let gbu = p1 * b1;
        // f_X  = e u^(e−1) p1 a^(p1−1) sx = e w (ga/u) sx,
        // f_XX = e(e−1) u^(e−2) ga² + e u^(e−1) p1(p1−1) a^(p1−2)
        //      = e w [(e−1)(ga/u)² + p1(p1−1) a^(p1−2)/u].
        let ew = e * w;
        let hxx = ew * ((e - 1.0) * gau * gau + p1 * (p1 - 1.0) * a2);
        let hyy = ew * ((e - 1.0) * gbu * gbu + p1 * (p1 - 1.0) * b2);
        let hxy = ew * (e - 1.0) * gau * gbu * sx * sy;
        let c = fl(q.z);
        let c2 = pow_shape_exponent(c, p2 - 2.0);
        let hzz = p2 * (p2 - 1.0) * c2;
        let g = Vec3::new(ew * gau * sx * if q.x == 0.0 { 0.0 } else { 1.0 }, ew * gbu * sy * if q.y == 0.0 { 0.0 } else { 1.0 }, p2 * c2 * abs(q.z) * sz);
        (g, Mat3 { m: [[hxx, hxy, 0.0], [hxy, hyy, 0.0], [0.0, 0.0, hzz]] })
    }

    /// For ε1 = ε2 = ε (`None` otherwise): the gradient and the diagonal of the Hessian of the
    /// separable `f = Σ |X_i|^p`, `p = 2/ε`, with respect to `(X, Y, Z)`:
    /// `f_i = p |X_i|^(p−1) sgn X_i`, `f_ii = p(p − 1) |X_i|^(p−2)`, one `powf` per
    /// coordinate and no division (the same floors as [`Self::grad_hess_scaled`], which
    /// gives the same values through `u = |X|^p + |Y|^p` and `1/u`).
    #[inline(always)]
    pub(crate) fn grad_hess_separable(&self, q: Vec3) -> Option<(Vec3, Vec3)> {
        if self.eps1 != self.eps2 {
            return None;
        }
        let p = 2.0 / self.eps1;
        let c = p * (p - 1.0);
        let one = |t: f64| {
            let a = abs(t);
            let a2 = pow_shape_exponent(if a > SINGULAR_FLOOR { a } else { SINGULAR_FLOOR }, p - 2.0);
            // |t|^(p−1) = |t| a2 is exact zero at t = 0 (the floor only guards a2).
            let g = p * (a2 * a);
            (if t < 0.0 { -g } else { g }, c * a2)
        };
        let ((gx, hx), (gy, hy), (gz, hz)) = (one(q.x), one(q.y), one(q.z));
        Some((Vec3::new(gx, gy, gz), Vec3::new(hx, hy, hz)))
    }

    /// The outward unit normal at `p` (body frame): `∇f/|∇f|`, continuous on the whole surface
    /// (edges and tips included, the gradient has positive exponents). Off the surface it is the
    /// normal of the level set through `p`. At `p = 0` (no direction) it returns `+z`.
    pub fn outward_normal(&self, p: Vec3) -> Vec3 {
        let g = self.implicit_gradient(p);
        // Rescale before normalising so tiny gradients do not underflow.
        let m = g.abs().max_elem();
        if m > 0.0 && m.is_finite() { let g = g / m; g / g.norm() } else { Vec3::Z }
    }

    /// The parametric point `R(θ, φ)` (paper eq. 30 without the ε prefactors, ERRATA 1).
    pub fn point(&self, theta: f64, phi: f64) -> Vec3 {
        let (st, ct) = math::sin_cos(theta);
        let (sp, cp) = math::sin_cos(phi);
        let cf = signed_pow(cp, self.eps2);
        Vec3::new(self.rx * signed_pow(ct, self.eps1) * cf, self.ry * signed_pow(st, self.eps1) * cf, self.rz * signed_pow(sp, self.eps2))
    }

    /// `R` and its first and second derivatives (paper eq. 31–35). Finite everywhere: at
    /// cos θ, sin θ, cos φ or sin φ = 0 the singular factors use [`SINGULAR_FLOOR`].
    pub fn param_derivatives(&self, theta: f64, phi: f64) -> ParamDerivatives {
        let (st, ct) = math::sin_cos(theta);
        let (sp, cp) = math::sin_cos(phi);
        let (c0, c1, c2) = angle_power(ct, st, self.eps1, true);
        let (s0, s1, s2) = angle_power(ct, st, self.eps1, false);
        let (k0, k1, k2) = angle_power(cp, sp, self.eps2, true);
        let (z0, z1, z2) = angle_power(cp, sp, self.eps2, false);
        let (rx, ry, rz) = (self.rx, self.ry, self.rz);
        ParamDerivatives {
            r: Vec3::new(rx * c0 * k0, ry * s0 * k0, rz * z0),
            r_t: Vec3::new(rx * c1 * k0, ry * s1 * k0, 0.0),
            r_p: Vec3::new(rx * c0 * k1, ry * s0 * k1, rz * z1),
            r_tt: Vec3::new(rx * c2 * k0, ry * s2 * k0, 0.0),
            r_tp: Vec3::new(rx * c1 * k1, ry * s1 * k1, 0.0),
            r_pp: Vec3::new(rx * c0 * k2, ry * s0 * k2, rz * z2),
        }
    }

    /// The inverse of [`Self::point`]: `(θ, φ)` with θ ∈ (−π, π], φ ∈ [−π/2, π/2]. A point off
    /// the surface is first projected along its ray (`p / f(p)^(ε2/2)`). On the z axis θ = 0;
    /// at `p = 0`, `(0, 0)`.
    pub fn angles_of(&self, p: Vec3) -> (f64, f64) {
        let f = self.implicit(p) + 1.0;
        let p = if f > 0.0 && f.is_finite() { p / math::powf(f, 0.5 * self.eps2) } else { return (0.0, 0.0) };
        let q = Vec3::new(p.x / self.rx, p.y / self.ry, p.z / self.rz);
        let (i1, i2) = (1.0 / self.eps1, 1.0 / self.eps2);
        // X = s(cos θ, ε1) |cos φ|^ε2 ⇒ s(X, 1/ε1) ∝ cos θ.
        let theta = math::atan2(signed_pow(q.y, i1), signed_pow(q.x, i1));
        // (|X|^(2/ε1) + |Y|^(2/ε1))^(ε1/2) = |cos φ|^ε2 and Z = s(sin φ, ε2).
        let w = math::powf(math::powf(abs(q.x), 2.0 * i1) + math::powf(abs(q.y), 2.0 * i1), 0.5 * self.eps1);
        let phi = math::atan2(signed_pow(q.z, i2), math::powf(w, i2));
        (theta, phi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `contains_point` gives `implicit(p) <= 0.0` for every point: random shapes over
    /// 0.1 ≤ ε ≤ 2 (both sides of ε = 1, where the inner region changes) and points on random
    /// rays at the surface (±1e-12 to ±0.1 in `f`), at the inner regions' edges (±1e-9 about
    /// `1 − m`) and on the axes about `1 + m`; each region decides some of them and the rest
    /// reach `f`. Catches the inner sphere used for ε > 1 (it leaves the body there) and an
    /// outer test without its margin's sign.
    #[test]
    fn contains_point_is_the_implicit_test() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let m = crate::tol::CONTAINS_MARGIN;
        let mut decided = [0usize; 3]; // outside by the box, inside by the inner region, by f
        for _ in 0..400 {
            // each exponent: uniform on [0.1, 1] or [1, 2], or at 1 ± 1e-3, 1 or 2
            let mut eps = || {
                let (pick, u) = (uniform(), uniform());
                [0.1 + 0.9 * u, 0.999, 1.0, 1.001, 1.0 + u, 2.0][(pick * 6.0) as usize % 6]
            };
            let (e1, e2) = (eps(), eps());
            let s = Superellipsoid { rx: 0.5 + uniform(), ry: 0.5 + uniform(), rz: 0.5 + uniform(), eps1: e1, eps2: e2 };
            for _ in 0..50 {
                let d = Vec3::new(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
                let d = d * (1.0 / d.norm());
                let q = Vec3::new(d.x / s.rx, d.y / s.ry, d.z / s.rz);
                let f = s.implicit(d) + 1.0;
                let (sphere, octahedron) = (q.norm(), abs(q.x) + abs(q.y) + abs(q.z));
                let mut radii = std::vec::Vec::new();
                // about the surface: f(t d) = t^(2/ε2) f(d)
                let surface = f.powf(-0.5 * e2);
                for k in [0.0, 1e-12, -1e-12, 1e-7, -1e-7, 1e-6, -1e-6, 2e-6, -2e-6, 1e-3, -1e-3, 0.1, -0.1] {
                    radii.push(surface * (1.0 + k));
                }
                // about the inner regions' edges (both regions, whichever the shape uses)
                for edge in [(1.0 - m).sqrt() / sphere, (1.0 - m) / octahedron] {
                    for k in [0.0, 1e-9, -1e-9] {
                        radii.push(edge * (1.0 + k));
                    }
                }
                for t in radii {
                    let p = d * t;
                    let (got, want) = (s.contains_point(p), s.implicit(p) <= 0.0);
                    assert_eq!(got, want, "eps {e1} {e2}, point {p:?}: contains_point {got}, implicit {}", s.implicit(p));
                }
            }
            // on the axes, about the outer test's 1 + m
            for axis in 0..3 {
                for k in [0.0, 1e-9, -1e-9, 2e-6, -2e-6] {
                    let r = [s.rx, s.ry, s.rz][axis] * (1.0 + m) * (1.0 + k);
                    let p = [Vec3::new(r, 0.0, 0.0), Vec3::new(0.0, r, 0.0), Vec3::new(0.0, 0.0, r)][axis];
                    assert_eq!(s.contains_point(p), s.implicit(p) <= 0.0, "eps {e1} {e2}, axis point {p:?}");
                }
            }
            // which test decides, over points spread through the bounding box
            for _ in 0..50 {
                let p = Vec3::new((2.0 * uniform() - 1.0) * s.rx, (2.0 * uniform() - 1.0) * s.ry, (2.0 * uniform() - 1.0) * s.rz) * 1.2;
                let q = Vec3::new(abs(p.x / s.rx), abs(p.y / s.ry), abs(p.z / s.rz));
                let inner = if e1 <= 1.0 && e2 <= 1.0 { q.norm2() } else { q.x + q.y + q.z };
                decided[if q.x.max(q.y).max(q.z) > 1.0 + m { 0 } else if inner <= 1.0 - m { 1 } else { 2 }] += 1;
                assert_eq!(s.contains_point(p), s.implicit(p) <= 0.0);
            }
        }
        assert!(decided.iter().all(|&n| n > 1000), "each test decides some points: {decided:?}");
        // non-finite points: outside, as `implicit`'s NaN or infinity says
        let s = Superellipsoid { rx: 1.0, ry: 1.0, rz: 1.0, eps1: 0.5, eps2: 0.5 };
        for p in [Vec3::new(f64::NAN, 0.0, 0.0), Vec3::new(f64::NAN, 2.0, 0.0), Vec3::new(f64::INFINITY, 0.0, 0.0)] {
            assert_eq!(s.contains_point(p), s.implicit(p) <= 0.0, "{p:?}");
        }
    }

    /// Distance in ulps of two positive finite doubles.
    fn ulps(a: f64, b: f64) -> f64 { (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs() as f64 }

    /// Each closed-form exponent of `pow_shape_exponent` against the platform `powf` (both
    /// within about one ulp of exact); the `e^(k ln a)` branch within `2|k ln a| + 3` ulp (its
    /// bound plus the platform's ulp).
    #[test]
    fn pow_shape_exponent_matches_powf() {
        /// Two roundings in the closed forms plus the platform's own ≤ 1 ulp.
        const CLOSED_FORM_ULP: f64 = 3.0;
        let mut state = 0x1234_5678_9abc_def0u64;
        for _ in 0..20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let a = SINGULAR_FLOOR.powf((state >> 11) as f64 / (1u64 << 53) as f64); // log-uniform on [1e-12, 1]
            for k in [0.0, 0.5, -0.5, 1.0, 1.5, 2.0, 3.0] {
                let (got, want) = (pow_shape_exponent(a, k), a.powf(k));
                assert!(ulps(got, want) <= CLOSED_FORM_ULP, "a = {a}, k = {k}: {got} vs {want}");
            }
            for k in [0.857142857142857, -0.6, 4.666666666666667, 0.25] {
                let (got, want) = (pow_shape_exponent(a, k), a.powf(k));
                let bound = 2.0 * (k * a.ln()).abs() + 3.0;
                assert!(ulps(got, want) <= bound, "a = {a}, k = {k}: {got} vs {want} ({} ulp)", ulps(got, want));
            }
        }
    }

    /// The separable gradient and diagonal Hessian (ε1 = ε2) against the general route through
    /// `u` and `1/u`, on points of the surface and off it.
    #[test]
    fn separable_gradient_and_hessian_match_the_general_route() {
        /// Both routes are a few ulps from exact; the general one divides by `u` and multiplies
        /// back, and its x–y cross term is `(e − 1)(…) = 0` exactly.
        const ROUTES_REL: f64 = 1e-14;
        for eps in [0.3, 0.5, 0.7, 0.8, 1.4, 1.9] {
            let s = Superellipsoid::paper_family(1.0, 1.3, eps).unwrap();
            // Not inside the floor band |X| < 1e-12, where the general route returns the floored
            // gradient and the separable one the exact (vanishing) value.
            for (t, p) in [(0.3, 0.2), (1.2, -0.7), (-2.5, 1.1), (0.0, 0.0), (1.5707, 0.4)] {
                let q = s.point(t, p).mul_elem(Vec3::new(1.0 / s.rx, 1.0 / s.ry, 1.0 / s.rz)) * 1.01;
                let (gs, hs) = s.grad_hess_separable(q).unwrap();
                let (g, h) = s.grad_hess_scaled(q);
                let scale = |v: f64| v.abs().max(1e-300);
                for i in 0..3 {
                    assert!((gs[i] - g[i]).abs() <= ROUTES_REL * scale(g[i]).max(g.abs().max_elem()), "eps {eps} ({t}, {p}): g[{i}] {} vs {}", gs[i], g[i]);
                    assert!((hs[i] - h.m[i][i]).abs() <= ROUTES_REL * scale(h.m[i][i]), "eps {eps} ({t}, {p}): h[{i}] {} vs {}", hs[i], h.m[i][i]);
                }
                assert_eq!(h.m[0][1], 0.0);
            }
        }
        assert!(Superellipsoid::new(1.0, 1.0, 1.0, 0.5, 0.7).unwrap().grad_hess_separable(Vec3::X).is_none());
    }
}
