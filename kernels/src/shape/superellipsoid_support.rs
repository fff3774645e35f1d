//! Support mapping, bounding sphere and rotated bounding box of a superellipsoid, and the
//! support map of the posed body for the contact solver (`SupportMap` for
//! [`SuperellipsoidSupport`], whose data is in `superellipsoid_posed.rs`).
//!
//! The normal at `R(θ, φ)` is parallel to
//! `m(θ, φ) = (s(cos θ, 2 − ε1) s(cos φ, 2 − ε2)/rx, s(sin θ, 2 − ε1) s(cos φ, 2 − ε2)/ry,
//! s(sin φ, 2 − ε2)/rz)` (the "dual superellipsoid"; follows from `R_θ × R_φ`). Inverting it in
//! closed form gives the point with a prescribed normal, which for a convex body is the point
//! maximising `d·x` (the support point). No iteration, no trigonometric calls.

use crate::linalg::{Quat, Vec3};
use crate::math::{self, signed_pow};
use crate::shape::superellipsoid::Superellipsoid;
use crate::shape::superellipsoid_surface::SINGULAR_FLOOR;
use crate::shape::superellipsoid_posed::{EqualEpsForm, SuperellipsoidSupport};
use crate::shape::support_map::{SupportMap, SupportPoint, Sym2};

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

/// `SINGULAR_FLOOR^k`, for the rare floored coordinate: out of line and opaque to the
/// optimiser, which otherwise hoists the (pure) `powf` out of the branch and pays it on every
/// contact.
#[cold]
#[inline(never)]
fn floored_power(k: f64) -> f64 { math::powf(core::hint::black_box(SINGULAR_FLOOR), k) }

/// `|m| / max|m|` (stage one of the ε1 = ε2 support point).
#[inline(always)]
fn equal_eps_scaled(m: Vec3) -> Vec3 {
    let a = m.abs();
    let mm = if a.x > a.y { a.x } else { a.y };
    let mm = if a.z > mm { a.z } else { mm };
    let inv = 1.0 / mm;
    Vec3::new(a.x * inv, a.y * inv, a.z * inv)
}

/// `g_i² = |m̂_i| w_i` and `ρ² = Σ g_i²` (max |m̂_i| = 1, so ρ² ∈ [1, 3] up to rounding).
#[inline(always)]
fn equal_eps_rho2(a: Vec3, w: Vec3) -> (Vec3, f64) {
    let g2 = Vec3::new(a.x * w.x, a.y * w.y, a.z * w.z);
    (g2, g2.x + g2.y + g2.z)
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
    /// 800 directions on five shapes with ε ∈ [0.3, 1.9]): `|F(x)| ≤ 2.3e-15` and the normal at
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
        if self.eps1 == self.eps2 {
            // Scale-free (see `support_equal_eps`): `m` before the division by `mm`.
            return self.support_equal_eps(Vec3::new(self.rx * d.x, self.ry * d.y, self.rz * d.z)).0;
        }
        let k1 = 1.0 / (2.0 - self.eps1);
        let k2 = 1.0 / (2.0 - self.eps2);
        let (g, h) = (signed_pow(m.x, k1), signed_pow(m.y, k1));
        // g, h ∈ [0, 1]: no overflow, so sqrt instead of the slower hypot.
        let lam = math::sqrt(g * g + h * h);
        let (ct, st) = if lam > 0.0 { (g / lam, h / lam) } else { (1.0, 0.0) };
        // λ |cos φ|^(2−ε2) = Λ^(2−ε1) and mz = λ s(sin φ, 2−ε2).
        let a = if lam > 0.0 { math::powf(lam, (2.0 - self.eps1) * k2) } else { 0.0 };
        let b = signed_pow(m.z, k2);
        let r = math::sqrt(a * a + b * b);
        let (cp, sp) = (a / r, b / r);
        let cf = signed_pow(cp, self.eps2);
        Vec3::new(self.rx * signed_pow(ct, self.eps1) * cf, self.ry * signed_pow(st, self.eps1) * cf, self.rz * signed_pow(sp, self.eps2))
    }

    /// The support point for ε1 = ε2 = ε (the paper's shapes) from `m = (rx dx, ry dy, rz dz)`
    /// (any non-zero finite scale), with the scaled coordinates `X_i = x_i / r_i` that the
    /// implicit function needs: returns `(x, (|X|^(2/ε))_i, (|X|)_i)`.
    ///
    /// With ε1 = ε2 the general closed form collapses (`Λ^((2−ε1)/(2−ε2)) = Λ`): with
    /// `m̂ = m / max|m|`, `g_i = |m̂_i|^(1/(2−ε))` and `ρ = |g|`, `X_i = s(m_i) (g_i/ρ)^ε`, hence
    /// `|X_i|^(2/ε) = g_i²/ρ²`. Since `2/(2 − ε) = 1 + κ` with `κ = ε/(2 − ε)`, both follow from
    /// one power per coordinate, `w_i = |m̂_i|^κ = g_i^ε`: `g_i² = |m̂_i| w_i` and
    /// `|X_i| = w_i ρ^(−ε)`. In base 2 (the crate's table-driven [`math::log2`], [`math::exp2`],
    /// inlined): `w_i = 2^(κ log2|m̂_i|)`, `ρ^(−ε) = 2^(−(ε/2) log2 ρ²)`: four `log2`, four
    /// `exp2`, no square root; `m_i = 0` gives exact zeros (`log2 0 = −∞`). `f = Σ|X_i|^(2/ε)`
    /// is then separable, so its Hessian is diagonal (used by the contact support map).
    /// Accuracy: each power within `2^-52 (1 + |exponent|)` relative
    /// ([`crate::tol::POW2_REL_PER_LOG`]); the support point's implicit residual and normal are
    /// checked in `shape_surface::support_point_accuracy_measured`.
    #[inline]
    pub(crate) fn support_equal_eps(&self, m: Vec3) -> (Vec3, Vec3, Vec3) {
        self.support_equal_eps_with(self.eps1 / (2.0 - self.eps1), m)
    }

    /// [`Self::support_equal_eps`] with `κ = ε/(2 − ε)` given. For a zero or non-finite `m` the
    /// result is not finite.
    #[inline(always)]
    fn support_equal_eps_with(&self, kappa: f64, m: Vec3) -> (Vec3, Vec3, Vec3) {
        let a = equal_eps_scaled(m);
        let (lx, ly) = math::log2_pair(a.x, a.y);
        let (wx, wy) = math::exp2_pair(kappa * lx, kappa * ly);
        let w = Vec3::new(wx, wy, math::exp2(kappa * math::log2(a.z)));
        let (g2, r2) = equal_eps_rho2(a, w);
        let c = math::exp2(-0.5 * self.eps1 * math::log2(r2));
        self.equal_eps_point(m, w, g2, r2, c)
    }

    /// The last stage of [`Self::support_equal_eps_with`]: `x`, `|X|^(2/ε)`, `|X|` from `w`,
    /// `g²`, `ρ²` and `c = ρ^(−ε)`.
    #[inline(always)]
    fn equal_eps_point(&self, m: Vec3, w: Vec3, g2: Vec3, r2: f64, c: f64) -> (Vec3, Vec3, Vec3) {
        let q = Vec3::new(w.x * c, w.y * c, w.z * c);
        let inv_r2 = 1.0 / r2;
        let sg = |v: f64, m: f64| f64::from_bits(v.to_bits() | (m.to_bits() & (1u64 << 63)));
        let x = Vec3::new(self.rx * sg(q.x, m.x), self.ry * sg(q.y, m.y), self.rz * sg(q.z, m.z));
        (x, Vec3::new(g2.x * inv_r2, g2.y * inv_r2, g2.z * inv_r2), q)
    }

    /// The diagonal of the implicit Hessian from `|X|^(2/ε)` and `|X|` (see
    /// [`Self::support_hessian_with`]).
    #[inline(always)]
    fn equal_eps_hessian(&self, c: &EqualEpsForm, qp: Vec3, q: Vec3) -> Vec3 {
        let f = SINGULAR_FLOOR;
        let (qx, qy, qz) = (q.x.max(f), q.y.max(f), q.z.max(f));
        let inv = 1.0 / (qx * qy * qz);
        let (ix, iy, iz) = (inv * qy * qz, inv * qx * qz, inv * qx * qy);
        let h = |qp: f64, q: f64, i: f64, hess: f64| if q > f { hess * qp * (i * i) } else { hess * floored_power(c.p_minus_2) };
        Vec3::new(h(qp.x, q.x, ix, c.hess.x), h(qp.y, q.y, iy, c.hess.y), h(qp.z, q.z, iz, c.hess.z))
    }

    /// The support point with normal `n` (body frame, unit) and the diagonal of the implicit
    /// Hessian `∇∇f` there (1/m²), for ε1 = ε2 with the shape's constants `c`
    /// ([`EqualEpsForm::new`], ellipsoids: `2/r_i²`): `f_ii = p(p − 1) |X_i|^(p−2) / r_i²`,
    /// `p = 2/ε`, with `|X_i|^(p−2) = |X_i|^p / |X_i|²` (no power; the three reciprocals
    /// `1/X_i²` from one division) and `|X_i|` floored at [`SINGULAR_FLOOR`] as in
    /// [`Self::implicit_hessian`].
    #[inline(always)]
    pub(crate) fn support_hessian_with(&self, c: &EqualEpsForm, n: Vec3) -> Option<(Vec3, Vec3)> {
        let m = Vec3::new(self.rx * n.x, self.ry * n.y, self.rz * n.z);
        if c.ellipsoid {
            // x = D²n/|Dn|, ∇∇f = 2 D⁻²; |Dn| ∈ [min r, max r] for a unit n (no overflow).
            let n2 = m.norm2();
            if !(n2 > 0.0 && n2 <= f64::MAX) { return None; }
            let s = 1.0 / math::sqrt(n2);
            return Some((Vec3::new(self.rx * m.x * s, self.ry * m.y * s, self.rz * m.z * s), c.hess));
        }
        // Non-finite or zero m: non-finite x, rejected by the caller's finiteness check.
        let (x, qp, q) = self.support_equal_eps_with(c.kappa, m);
        Some((x, self.equal_eps_hessian(c, qp, q)))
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

    /// An upper bound of [`Self::bounding_radius`] without `powf`, for the broad phase: the
    /// x–y section reaches at most `max(rx, ry)` for ε1 ≥ 1 and `|(rx, ry)|` otherwise, and
    /// likewise for the meridian with ε2. Exact for ε1, ε2 ≥ 1; at most the box half-diagonal
    /// otherwise.
    #[inline]
    pub fn bounding_radius_bound(&self) -> f64 {
        let xy2 = if self.eps1 >= 1.0 { (self.rx * self.rx).max(self.ry * self.ry) } else { self.rx * self.rx + self.ry * self.ry };
        let r2 = if self.eps2 >= 1.0 { xy2.max(self.rz * self.rz) } else { xy2 + self.rz * self.rz };
        math::sqrt(r2)
    }

    /// Half-extents of the world-axis-aligned box around the body rotated by `q` (body →
    /// world) and centred at the origin: `h_i = h(Rᵀ e_i)`, the support function along the
    /// world axes. Exact (tight), three support evaluations.
    pub fn aabb_half_extents(&self, q: Quat) -> Vec3 {
        let r = q.to_mat3();
        Vec3::new(self.support_value(r.row(0)), self.support_value(r.row(1)), self.support_value(r.row(2)))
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

impl SuperellipsoidSupport<'_> {
    /// The equal-ε form when the shape has ε1 = ε2 and is not an ellipsoid (the maps that the
    /// joint evaluation [`SupportMap::support_radii_pair`] takes together).
    #[inline(always)]
    fn equal_form(&self) -> Option<&EqualEpsForm> {
        match &self.form { Some(f) if !f.ellipsoid => Some(f), _ => None }
    }

    /// The body-frame normal and tangents of a world normal `n` and basis `(t1, t2)`.
    #[inline(always)]
    fn body_frame(&self, n: Vec3, t1: Vec3, t2: Vec3) -> (Vec3, Vec3, Vec3) {
        (self.rot.tr_mul_vec(n), self.rot.tr_mul_vec(t1), self.rot.tr_mul_vec(t2))
    }

    /// `(Tᵀ ∇∇f T, nbᵀ adj(∇∇f) nb)` for the diagonal Hessian `d` (ε1 = ε2).
    #[inline(always)]
    fn diagonal_blocks(nb: Vec3, u: Vec3, v: Vec3, d: Vec3) -> (Sym2, f64) {
        let hu = Vec3::new(d.x * u.x, d.y * u.y, d.z * u.z);
        let adj = nb.x * nb.x * (d.y * d.z) + nb.y * nb.y * (d.x * d.z) + nb.z * nb.z * (d.x * d.y);
        (Sym2 { a: u.dot(hu), b: v.dot(hu), c: v.dot(Vec3::new(d.x * v.x, d.y * v.y, d.z * v.z)) }, adj)
    }

    /// The support point (solver frame) and radius-of-curvature tensor from the body-frame
    /// point `pb` with normal `nb`, the tangent block `tu = Tᵀ ∇∇f T` and `adj = nbᵀ adj(∇∇f) nb`.
    #[inline(always)]
    fn finish_radii(&self, nb: Vec3, pb: Vec3, tu: Sym2, adj: f64) -> Option<SupportPoint> {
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
        // When det ≥ min_curvature · trace (and trace > 0), both curvatures are at least
        // min_curvature (κmin ≥ det/trace), no shift applies and det M = det0: the inverse
        // without the eigenvalues (the common case; the test only sends borderline cases to
        // the general branch, which gives the same R there).
        let det0 = adj * (g_inv * g_inv);
        let tr = m.a + m.c;
        let radii = if tr > 0.0 && det0 >= self.min_curvature * tr && det0 <= f64::MAX {
            let inv_det = 1.0 / det0;
            Sym2 { a: m.c * inv_det, b: -m.b * inv_det, c: m.a * inv_det }
        } else {
            let (kmax, _) = m.eigenvalues();
            let kmin = if kmax > 0.0 { det0 / kmax } else { kmax };
            let shift = if kmin < self.min_curvature { self.min_curvature - kmin } else { 0.0 };
            let (a, b, c) = (m.a + shift, m.b, m.c + shift);
            let inv_det = 1.0 / ((kmax + shift) * (kmin + shift));
            Sym2 { a: c * inv_det, b: -b * inv_det, c: a * inv_det }
        };
        let point = self.c + self.rot.mul_vec(pb);
        if point.is_finite() && radii.a.is_finite() && radii.b.is_finite() && radii.c.is_finite() {
            Some(SupportPoint { point, radii, curvature: m, curvature_det: det0 })
        } else {
            None
        }
    }
}

impl SupportMap for SuperellipsoidSupport<'_> {
    #[inline]
    fn support(&self, n: Vec3) -> Option<Vec3> {
        let p = self.c + self.rot.mul_vec(self.shape.point_with_normal(self.rot.tr_mul_vec(n)));
        if p.is_finite() { Some(p) } else { None }
    }
    #[inline]
    fn support_radii(&self, n: Vec3, t1: Vec3, t2: Vec3) -> Option<SupportPoint> {
        let (nb, u, v) = self.body_frame(n, t1, t2);
        // ε1 = ε2: point and (diagonal) Hessian share their powers; otherwise the general
        // closed-form support point and the implicit Hessian at it. `adj` is `nbᵀ adj(∇∇f) nb`,
        // the determinant of the tangent block `Tᵀ ∇∇f T` (for an orthonormal frame (u, v, nb)
        // the 2×2 block's determinant is the (nb, nb) cofactor), from products of the Hessian's
        // entries without the cancellation of `ac − b²` (see below).
        let equal = match &self.form { Some(f) => self.shape.support_hessian_with(f, nb), None => None };
        let (pb, tu, adj) = if let Some((pb, d)) = equal {
            let (tu, adj) = Self::diagonal_blocks(nb, u, v, d);
            (pb, tu, adj)
        } else {
            let pb = self.shape.point_with_normal(nb);
            let h = self.shape.implicit_hessian(pb);
            let (hu, hv) = (h.mul_vec(u), h.mul_vec(v));
            (pb, Sym2 { a: u.dot(hu), b: 0.5 * (u.dot(hv) + v.dot(hu)), c: v.dot(hv) }, cofactor_form(&h, nb))
        };
        self.finish_radii(nb, pb, tu, adj)
    }
    #[inline(always)]
    fn as_equal_eps_superellipsoid(&self) -> Option<&SuperellipsoidSupport<'_>> {
        if self.equal_form().is_some() { Some(self) } else { None }
    }
    /// Two ε1 = ε2 superellipsoids (neither an ellipsoid) together: the same operations as two
    /// [`Self::support_radii`] calls, bit for bit, with the powers of both bodies paired
    /// ([`math::log2_pair`], [`math::exp2_pair`]: two lanes of one SIMD register).
    #[inline(always)]
    fn support_radii_pair<B: SupportMap>(&self, other: &B, n: Vec3, t1: Vec3, t2: Vec3) -> Option<(SupportPoint, SupportPoint)> {
        let (Some(fa), Some(b)) = (self.equal_form(), other.as_equal_eps_superellipsoid()) else {
            return Some((self.support_radii(n, t1, t2)?, other.support_radii(-n, t1, t2)?));
        };
        let fb = b.equal_form()?;
        let (sa, sb) = (self.shape, b.shape);
        let (na, ua, va) = self.body_frame(n, t1, t2);
        let (nb, ub, vb) = b.body_frame(-n, t1, t2);
        let ma = Vec3::new(sa.rx * na.x, sa.ry * na.y, sa.rz * na.z);
        let mb = Vec3::new(sb.rx * nb.x, sb.ry * nb.y, sb.rz * nb.z);
        let (aa, ab) = (equal_eps_scaled(ma), equal_eps_scaled(mb));
        let (l0, l1) = math::log2_pair(aa.x, aa.y);
        let (l2, l3) = math::log2_pair(aa.z, ab.z);
        let (l4, l5) = math::log2_pair(ab.x, ab.y);
        let (w0, w1) = math::exp2_pair(fa.kappa * l0, fa.kappa * l1);
        let (w2, w3) = math::exp2_pair(fa.kappa * l2, fb.kappa * l3);
        let (w4, w5) = math::exp2_pair(fb.kappa * l4, fb.kappa * l5);
        let (wa, wb) = (Vec3::new(w0, w1, w2), Vec3::new(w4, w5, w3));
        let ((g2a, r2a), (g2b, r2b)) = (equal_eps_rho2(aa, wa), equal_eps_rho2(ab, wb));
        let (lra, lrb) = math::log2_pair(r2a, r2b);
        let (ca, cb) = math::exp2_pair(-0.5 * sa.eps1 * lra, -0.5 * sb.eps1 * lrb);
        let (xa, qpa, qa) = sa.equal_eps_point(ma, wa, g2a, r2a, ca);
        let (xb, qpb, qb) = sb.equal_eps_point(mb, wb, g2b, r2b, cb);
        let (tua, adja) = Self::diagonal_blocks(na, ua, va, sa.equal_eps_hessian(fa, qpa, qa));
        let (tub, adjb) = Self::diagonal_blocks(nb, ub, vb, sb.equal_eps_hessian(fb, qpb, qb));
        Some((self.finish_radii(na, xa, tua, adja)?, b.finish_radii(nb, xb, tub, adjb)?))
    }
    #[inline]
    fn bounding_radius(&self) -> f64 { self.shape.bounding_radius() }
    #[inline]
    fn centre(&self) -> Vec3 { self.c }
    #[inline]
    fn frame(&self) -> (Quat, Vec3) { (self.q, Vec3::new(self.shape.rx, self.shape.ry, self.shape.rz)) }
}
