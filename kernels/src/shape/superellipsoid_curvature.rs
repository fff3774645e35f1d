//! Principal curvatures and directions of a superellipsoid, by two independent routes, and
//! their regularisation for the Hertz–Mindlin stiffness.
//!
//! Convention: with the outward normal, a convex body has `ρI ≥ ρII ≥ 0`; `dir1` is the unit
//! tangent of ρI in the body frame (the contact code rotates it). At an umbilic (ρI = ρII,
//! e.g. any point of a sphere, the poles of a spheroid) every tangent is a principal
//! direction and `dir1` is a deterministic unit tangent.
//!
//! * **Implicit route** ([`Superellipsoid::curvature_implicit`], the default behind
//!   [`Superellipsoid::curvature`]): the shape operator of a level set,
//!   `S = P H P / |∇f|` with `P = I − n nᵀ`, `n = ∇f/|∇f|` (e.g. Goldman 2005, "Curvature
//!   formulas for implicit curves and surfaces", eq. 3.1), reduced to the 2×2 matrix on an
//!   orthonormal tangent basis and diagonalised in closed form.
//! * **Parametric route** ([`Superellipsoid::curvature_parametric`]): paper Appendix 4,
//!   eq. 31–41, with the fundamental forms `E, F, G` and `L, M, N`. ERRATA: with the outward
//!   normal of eq. 36 (`R_θ × R_φ`, which is outward), `L` and `N` are negative on a convex body
//!   and eq. 39–41 return `ρ ≤ 0`, with `ρI` of eq. 41 the one of *smaller* magnitude; the
//!   curvatures here are those of `−II` (equivalently, eq. 41 with `Q → −Q`). The paper's
//!   `M1 = 0` holds exactly: `R_θφ = (d ln|cos φ|^ε2/dφ) R_θ ∥ R_θ ⊥ n`. `F1 ≠ 0` in general.
//!
//! Accuracy (measured, `kernels/tests/shape_curvature.rs`, against
//! `reference/vectors/shape_curvature.csv`, 184 points on 23 shapes from 60-digit numerical
//! differentiation): worst relative error of (ρI, ρII) 1.4e-14 for both routes, principal
//! direction `1 − |cos| ≤ 3.3e-16`, normal 5e-16; the routes agree to 1.3e-14 on a 60×30
//! grid of six shapes (spec: ≤ 1e-10).
//!
//! Cost (`cargo test --release -p curvdem-kernels --test shape_timing -- --ignored
//! --nocapture`, min of interleaved runs, in units of one `powf` call ≈ 20 ns on the
//! development machine): implicit route, paper family (ε1 = ε2: separable `f`, diagonal
//! Hessian, no division by `u`) 7.4 with three powers by `ln` and `exp` (ε = 0.7) and 4.2 when
//! `2/ε − 2` is one of the exponents done by products and `sqrt` (ε = 0.8; see
//! `pow_shape_exponent`); general shape (four powers) 9.4; parametric route 21.6; ellipsoid fast path 3.8; sphere 2.2. Before
//! the eigen-solve on the unnormalised tangent basis and the separable path these were 10.6,
//! 12.0 and 6.2 (ellipsoid).
//!
//! Singular points: for ε < 1 the curvature vanishes at face centres (e.g. ρ ∝ |x/rx|^(2/ε1−2)
//! across x = 0) and is large but finite along the rounded edges; for ε > 1 it diverges on
//! the planes x = 0, y = 0 (ε1) and z = 0 (ε2), so at tips and along those meridians. The
//! implicit route evaluates diverging factors with the coordinate floored at
//! [`SINGULAR_FLOOR`](super::superellipsoid_surface::SINGULAR_FLOOR), so it returns a finite
//! (large) value there, never NaN. The parametric route falls back to the implicit route
//! within [`PARAM_FALLBACK_BAND`] of its singular parameter lines.

use crate::linalg::{Mat3, Vec3};
use crate::math::{self, abs};
use crate::shape::superellipsoid::Superellipsoid;
use crate::shape::{CurvatureFrame, Sphere};

/// Distance (in |cos θ|, |sin θ|, |cos φ|, |sin φ|) from a singular parameter line inside
/// which [`Superellipsoid::curvature_parametric`] delegates to the implicit route. Measured
/// (`shape_curvature::route_agreement_measured`, ε ∈ {0.3, 0.5, 1.4, 1.8}): the two routes
/// agree to ≤ 3e-15 relative down to 1e-5 from every line. Closer than ~1e-7 the coordinate
/// floor of the implicit route (|X| = |t|^ε < 1e-12) changes diverging curvatures (ε > 1) by
/// O(1) — values ≳ 1e10/r, far above the regularisation ceiling, so the regularised
/// curvature is unaffected.
pub const PARAM_FALLBACK_BAND: f64 = 1e-6;

/// Curvature floor, in units of 1/(largest semi-axis): the regularised curvature is at least
/// `CURVATURE_FLOOR_FACTOR / r_max`, i.e. no surface is treated as flatter than a sphere of
/// radius `100 r_max`. At a face centre (ε < 1) both principal curvatures vanish and two such
/// faces in contact give `A + B = 0`, an infinite HM stiffness (and `B = 0` alone sends the
/// contact ellipse to an infinite strip). With the floor, a face-to-face contact has
/// `R* = 1/(A + B) ≤ 50 r_max`: its stiffness at equal overlap (∝ sqrt(R*)) is at most 10×
/// that of two spheres of radius `r_max`.
///
/// Measured effect (`shape_curvature::regularisation_*`, 200×200 area-weighted grid, paper
/// family): the floor acts on 2.0 % of the surface for (η, ε) = (1, 0.5), 0.63 % for
/// (1.5, 0.5), nowhere on the grid for ε ≥ 0.8. (A factor 0.1 would act on 35 % of the ε = 0.5
/// surface.) Off the grid it still acts for ε < 1 on a set of zero area: exactly at face
/// centres and along the x = 0, y = 0 meridians, where one principal curvature vanishes (at
/// a face centre of ε = 0.9 the computed ρII is 2.6e-3 / r, round-off in |x|^(2/ε − 2) where the
/// exact value is 0); `reference/charts/stability_flat.csv` maps it.
pub const CURVATURE_FLOOR_FACTOR: f64 = 0.01;

/// Curvature ceiling, in units of 1/(smallest semi-axis): the regularised curvature is at most
/// `CURVATURE_CEILING_FACTOR / r_min` (radius of curvature ≥ 1 % of the smallest semi-axis).
/// At tips and sharp meridians (ε > 1) ρ → ∞ and the HM stiffness would vanish; Hertz theory
/// needs `R ≫ δ` anyway and DEM overlaps are ~1e-3–1e-2 of the size. A tip-to-tip contact then
/// has `R* ≥ r_min/200`, a stiffness at least 1/10 of that of two spheres of radius `r_min`:
/// with the floor, HM stiffnesses stay within a factor 10 of the sphere values either way.
///
/// Measured effect: the ceiling acts on 0.001 % of the surface for (η, ε) = (1.5, 1.4) and
/// nowhere (on the grid) for ε ≤ 1.2.
pub const CURVATURE_CEILING_FACTOR: f64 = 100.0;

/// The curvature regularisation of a run: the floor and ceiling factors of every shape's
/// [`CurvatureLimits`] (`rho_min = floor / L_flat`, `rho_max = ceiling / L_sharp`, with the
/// shape's largest and smallest length: semi-axes, `h + r` and `r` for a capsule, `r` for a
/// sphere). A loop choice (`dem::Params::curvature`); the default is
/// ([`CURVATURE_FLOOR_FACTOR`], [`CURVATURE_CEILING_FACTOR`]). Valid range
/// ([`Self::validate`]): `0 < floor <= 1 <= ceiling < inf`, so that a sphere's `1/r` is never
/// changed and `A + B > 0` at every contact. Effect: where both bodies' curvatures are floored
/// (flat faces pressed together) `R* ∝ 1/floor`, so the HM normal force at a given overlap
/// scales as `floor^(-1/2)` (`kernels/tests/dem_curvature_regularisation.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct CurvatureRegularisation {
    /// Floor factor, in (0, 1].
    pub floor: f64,
    /// Ceiling factor, in [1, inf).
    pub ceiling: f64,
}

impl CurvatureRegularisation {
    /// The project's default factors.
    pub const DEFAULT: CurvatureRegularisation = CurvatureRegularisation { floor: CURVATURE_FLOOR_FACTOR, ceiling: CURVATURE_CEILING_FACTOR };
    /// True for [`Self::DEFAULT`] (records leave it out, so that they read and write as before).
    pub fn is_default(&self) -> bool { *self == Self::DEFAULT }
    /// The limits for a shape whose flattest length is `l_flat` and sharpest `l_sharp`, m.
    #[inline]
    pub fn limits(&self, l_flat: f64, l_sharp: f64) -> CurvatureLimits { CurvatureLimits { rho_min: self.floor / l_flat, rho_max: self.ceiling / l_sharp } }
    /// Checks `0 < floor <= 1` and `1 <= ceiling < inf`; the error names `curvature.floor` or
    /// `curvature.ceiling`.
    pub fn validate(&self) -> Result<(), crate::error::Error> {
        if !(self.floor > 0.0 && self.floor <= 1.0) {
            return Err(crate::error::Error::invalid("curvature.floor", self.floor, "0 < curvature.floor <= 1 (a sphere's 1/r stays inside)"));
        }
        if !(self.ceiling >= 1.0 && self.ceiling < f64::INFINITY) {
            return Err(crate::error::Error::invalid("curvature.ceiling", self.ceiling, "1 <= curvature.ceiling < inf (a sphere's 1/r stays inside)"));
        }
        Ok(())
    }
}

impl Default for CurvatureRegularisation {
    fn default() -> Self { Self::DEFAULT }
}

/// Bounds applied to principal curvatures before they enter the HM stiffness.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct CurvatureLimits {
    /// Smallest curvature used, 1/m.
    pub rho_min: f64,
    /// Largest curvature used, 1/m.
    pub rho_max: f64,
}

impl CurvatureLimits {
    /// Clamps both curvatures of `c` to `[rho_min, rho_max]` (NaN becomes `rho_max`); `dir1`
    /// is kept. With both bodies regularised, `A + B = (ρI + ρII + ρI' + ρII')/2 >= 2 rho_min`.
    pub fn apply(&self, c: CurvatureFrame) -> CurvatureFrame {
        CurvatureFrame { rho1: self.clamp(c.rho1), rho2: self.clamp(c.rho2), dir1: c.dir1 }
    }
    /// One curvature clamped to `[rho_min, rho_max]` (NaN becomes `rho_max`).
    #[inline]
    pub fn clamp(&self, rho: f64) -> f64 { if rho.is_nan() { self.rho_max } else { rho.max(self.rho_min).min(self.rho_max) } }
    /// True when [`Self::apply`] changes `c`.
    pub fn acts_on(&self, c: &CurvatureFrame) -> bool {
        !(c.rho1 >= self.rho_min && c.rho1 <= self.rho_max && c.rho2 >= self.rho_min && c.rho2 <= self.rho_max)
    }
}

/// Principal curvatures from a gradient `g` and Hessian `h` of an implicit function at a point
/// of its level set (curvature positive where the sublevel set is convex).
///
/// The shape operator `P H P / |g|` on the tangent basis `t1 = u/|u|`, `t2 = n × t1`, with
/// `u = ĝ × e_h` (`ĝ = g` scaled by a power of two to max-norm in [1, 2), exactly; `e_h` the
/// coordinate axis least aligned with `g`, so `|u|² = |ĝ|² − ĝ_h² ≥ 2|ĝ|²/3`) and
/// `w = ĝ × u` (`|w| = |ĝ||u|`), is `[[uᵀHu, r uᵀHw], [r uᵀHw, r² wᵀHw]] / (|u|² |g|)`,
/// `r = 1/|ĝ|`. Nothing is normalised before the eigen-solve, which runs on that matrix times
/// `|ĝ|² |u|² |g|` (entries `|ĝ|² uᵀHu`, `|ĝ| uᵀHw`, `wᵀHw`: only `|ĝ|` precedes it); the
/// eigenvalues are scaled back by one factor computed beside it and the eigenvector is
/// normalised once: three square roots and three divisions in all (plus `1/s` only for a
/// subnormal or huge gradient) against four and six in the normalise-first form (same basis,
/// same signs).
#[inline]
pub fn curvature_from_gradient_hessian(g: Vec3, h: &Mat3) -> CurvatureFrame { curvature_from_gradient_hv(g, |v| h.mul_vec(v)) }

/// [`curvature_from_gradient_hessian`] for a diagonal Hessian `diag(d)` (ellipsoids, and
/// superellipsoids with ε1 = ε2, whose `f = Σ |X_i|^(2/ε)` is separable).
#[inline]
pub(crate) fn curvature_from_gradient_diag_hessian(g: Vec3, d: Vec3) -> CurvatureFrame { curvature_from_gradient_hv(g, |v| v.mul_elem(d)) }

/// The body of [`curvature_from_gradient_hessian`], with the Hessian given by its product
/// with a vector.
#[inline(always)]
fn curvature_from_gradient_hv<F: Fn(Vec3) -> Vec3>(g: Vec3, hv: F) -> CurvatureFrame {
    let s = g.abs().max_elem();
    if !(s > 0.0 && s.is_finite() && g.is_finite()) {
        return CurvatureFrame { rho1: 0.0, rho2: 0.0, dir1: Vec3::X };
    }
    // 2^(−⌊log2 s⌋) from the exponent bits (exact scaling); 1/s for subnormal or huge s.
    let eb = (s.to_bits() >> 52) as i64;
    let sc = if (1..=2045).contains(&eb) { f64::from_bits(((2046 - eb) as u64) << 52) } else { 1.0 / s };
    let gs = g * sc;
    let an = gs.abs();
    let g2 = gs.norm2();
    // u = ĝ × e_h (the same tangent as the normalised n × e_h, up to a positive factor).
    let (u, u2) = if an.x <= an.y && an.x <= an.z {
        (Vec3::new(0.0, gs.z, -gs.y), gs.y * gs.y + gs.z * gs.z)
    } else if an.y <= an.z {
        (Vec3::new(-gs.z, 0.0, gs.x), gs.x * gs.x + gs.z * gs.z)
    } else {
        (Vec3::new(gs.y, -gs.x, 0.0), gs.x * gs.x + gs.y * gs.y)
    };
    let w = gs.cross(u);
    let (hu, hw) = (hv(u), hv(w));
    let (pa, pb, pc) = (u.dot(hu), 0.5 * (u.dot(hw) + w.dot(hu)), w.dot(hw));
    // The 2×2 times |ĝ|² = g2, so that only √g2 (no reciprocal) precedes the eigen-solve;
    // f = 1/(|u|² |g| g2) undoes both factors beside it.
    let sq = math::sqrt(g2); // |ĝ|
    let f = sc / (u2 * g2 * sq);
    let (a, b, c) = (pa * g2, pb * sq, pc);
    let mean = 0.5 * (a + c);
    let half = 0.5 * (a - c);
    // sqrt of the sum of squares rather than hypot: |u|, |w|/|ĝ| ≤ 2 and the Hessian entries
    // are at most ~1e24 (floors), far from overflow.
    let dlt = math::sqrt(half * half + b * b);
    let top = mean + dlt;
    let rho1 = f * top;
    // ρII = det/ρI avoids the cancellation of mean − dlt when ρII ≪ ρI.
    let rho2 = if top > 0.0 && mean > 0.0 { f * ((a * c - b * b) / top) } else { f * (mean - dlt) };
    // Eigenvector of ρI: (b, ρI − a) or (ρI − c, b) on (t1, t2), whichever is better
    // conditioned; t1 ∝ u and t2 ∝ w/|ĝ|, so on (u, w) it is (|ĝ| v1, v2) up to a factor.
    let (v1, v2) = if a >= c { (dlt + half, b) } else { (b, dlt - half) };
    let v = u * (sq * v1) + w * v2;
    let vn2 = v.norm2();
    let dir1 = if vn2 > 0.0 && vn2.is_finite() { v * (1.0 / math::sqrt(vn2)) } else { u * (1.0 / math::sqrt(u2)) };
    sanitize(CurvatureFrame { rho1, rho2, dir1 })
}

/// Eigen-decomposition of the symmetric 2×2 shape operator `[[a, b], [b, c]]` on the tangent
/// basis `(t1, t2)`.
#[inline]
fn frame_from_2x2(a: f64, b: f64, c: f64, t1: Vec3, t2: Vec3) -> CurvatureFrame {
    let mean = 0.5 * (a + c);
    let half = 0.5 * (a - c);
    // sqrt of the sum of squares rather than hypot: the entries are at most ~1e24 (floors),
    // far from overflow, and this is the hot path.
    let dlt = math::sqrt(half * half + b * b);
    let rho1 = mean + dlt;
    // ρII = det/ρI avoids the cancellation of mean − dlt when ρII ≪ ρI.
    let rho2 = if rho1 > 0.0 && mean > 0.0 { (a * c - b * b) / rho1 } else { mean - dlt };
    // Eigenvector of ρI: (b, ρI − a) or (ρI − c, b), whichever is better conditioned.
    let (v1, v2) = if a >= c { (dlt + half, b) } else { (b, dlt - half) };
    let v = t1 * v1 + t2 * v2;
    let vn = v.norm();
    let dir1 = if vn > 0.0 && vn.is_finite() { v * (1.0 / vn) } else { t1 };
    let t1 = if t1.is_finite() { t1 } else { Vec3::X };
    sanitize(CurvatureFrame { rho1, rho2, dir1: if dir1.is_finite() { dir1 } else { t1 } })
}

/// Last line of defence against overflow at extreme exponents: never NaN, never infinite
/// (a non-finite direction becomes `+x`).
#[inline(always)]
fn sanitize(c: CurvatureFrame) -> CurvatureFrame {
    let fin = |r: f64| if r.is_nan() { 0.0 } else { r.clamp(-f64::MAX, f64::MAX) };
    let (r1, r2) = (fin(c.rho1), fin(c.rho2));
    let (rho1, rho2) = if r2 > r1 { (r2, r1) } else { (r1, r2) };
    CurvatureFrame { rho1, rho2, dir1: if c.dir1.is_finite() { c.dir1 } else { Vec3::X } }
}

impl Superellipsoid {
    /// Principal curvatures and direction at the surface point `p` (body frame), the default
    /// route: spheres exactly (1/r), ellipsoids by the implicit route with the constant
    /// Hessian, other shapes by [`Self::curvature_implicit`]. `p` off the surface gives the
    /// curvature of the level set of `f` through `p`.
    pub fn curvature(&self, p: Vec3) -> CurvatureFrame {
        if self.is_sphere() {
            return Sphere { radius: self.rx }.curvature(p);
        }
        if self.is_ellipsoid() {
            // f/2 = |p/r|²/2: gradient p/r², Hessian diag(1/r²).
            let d = Vec3::new(1.0 / (self.rx * self.rx), 1.0 / (self.ry * self.ry), 1.0 / (self.rz * self.rz));
            return curvature_from_gradient_diag_hessian(p.mul_elem(d), d);
        }
        self.curvature_implicit(p)
    }

    /// Curvature at `R(θ, φ)` by the default route.
    pub fn curvature_at(&self, theta: f64, phi: f64) -> CurvatureFrame { self.curvature(self.point(theta, phi)) }

    /// The implicit route for any exponents (no fast path): the Hessian of `f` projected on the
    /// tangent plane and divided by `|∇f|`. Finite everywhere on the surface.
    pub fn curvature_implicit(&self, p: Vec3) -> CurvatureFrame {
        let inv = Vec3::new(1.0 / self.rx, 1.0 / self.ry, 1.0 / self.rz);
        let q = p.mul_elem(inv);
        if let Some((gq, dq)) = self.grad_hess_separable(q) {
            return curvature_from_gradient_diag_hessian(gq.mul_elem(inv), dq.mul_elem(inv.mul_elem(inv)));
        }
        let (gq, hq) = self.grad_hess_scaled(q);
        let g = gq.mul_elem(inv);
        let mut h = hq;
        for i in 0..3 { for j in 0..3 { h.m[i][j] *= inv[i] * inv[j]; } }
        curvature_from_gradient_hessian(g, &h)
    }

    /// The parametric route of paper Appendix 4 (eq. 31–41) at `(θ, φ)`, with the sign of the
    /// second fundamental form taken for the outward normal (see the module's ERRATA note):
    /// `K = (L'N' − M'²)/(EG − F²)`, `H = (EN' − 2FM' + GL')/(2(EG − F²))` with
    /// `(L', M', N') = −(L, M, N)`, `ρ = H ± sqrt(H² − K)`, evaluated as the eigen-decomposition
    /// of the shape operator `J⁻ᵀ II' J⁻¹` on the orthonormal tangent basis
    /// `(R_θ/|R_θ|, n × R_θ/|R_θ|)` (same roots, no cancellation at umbilics). Within [`PARAM_FALLBACK_BAND`] of a singular
    /// parameter line (cos θ or sin θ = 0 when ε1 ≠ 1; cos φ = 0; sin φ = 0 when ε2 ≠ 1) it
    /// returns [`Self::curvature_implicit`] at `R(θ, φ)`.
    pub fn curvature_parametric(&self, theta: f64, phi: f64) -> CurvatureFrame {
        let (st, ct) = math::sin_cos(theta);
        let (sp, cp) = math::sin_cos(phi);
        let band = PARAM_FALLBACK_BAND;
        if (self.eps1 != 1.0 && (abs(st) < band || abs(ct) < band)) || abs(cp) < band || (self.eps2 != 1.0 && abs(sp) < band) {
            return self.curvature_implicit(self.point(theta, phi));
        }
        let d = self.param_derivatives(theta, phi);
        let (e, f) = (d.r_t.dot(d.r_t), d.r_t.dot(d.r_p));
        let nv = d.r_t.cross(d.r_p);
        let w2 = nv.norm2(); // = EG − F² (Lagrange's identity), without the cancellation
        let n = nv / math::sqrt(w2);
        let (l, m, nn) = (-d.r_tt.dot(n), -d.r_tp.dot(n), -d.r_pp.dot(n));
        // Orthonormal tangent basis t1 = R_θ/√E, t2 = n × t1, in which R_θ = (j11, 0) and
        // R_φ = (j12, j22); the shape operator there is S = J⁻ᵀ II' J⁻¹ (symmetric), whose
        // eigenvalues are the roots of eq. 41 with H and K as above, computed without the
        // sqrt(H² − K) cancellation at umbilics.
        let j11 = math::sqrt(e);
        let (j12, j22) = (f / j11, math::sqrt(w2) / j11);
        let (p11, p12, p22) = (1.0 / j11, -j12 / (j11 * j22), 1.0 / j22);
        let s11 = p11 * p11 * l;
        let s12 = p11 * (l * p12 + m * p22);
        let s22 = p12 * p12 * l + 2.0 * p12 * p22 * m + p22 * p22 * nn;
        let t1 = d.r_t / j11;
        let t2 = n.cross(t1);
        frame_from_2x2(s11, s12, s22, t1, t2)
    }

    /// The second fundamental form coefficients `(L, M, N)` of paper eq. 38 with the paper's
    /// normal (eq. 36), unmodified: negative `L`, `N` on a convex body; `M` is zero up to
    /// round-off. Exposed to document and test the paper's sign convention.
    pub fn second_fundamental_form_paper(&self, theta: f64, phi: f64) -> (f64, f64, f64) {
        let d = self.param_derivatives(theta, phi);
        let n = d.r_t.cross(d.r_p);
        let n = n / n.norm();
        (d.r_tt.dot(n), d.r_tp.dot(n), d.r_pp.dot(n))
    }

    /// The curvature bounds of the HM stiffness for this shape:
    /// `rho_min = CURVATURE_FLOOR_FACTOR / max(rx, ry, rz)`,
    /// `rho_max = CURVATURE_CEILING_FACTOR / min(rx, ry, rz)`. For a sphere `1/r` is inside.
    pub fn curvature_limits(&self) -> CurvatureLimits { self.curvature_limits_with(CurvatureRegularisation::DEFAULT) }

    /// The curvature bounds with the factors of `r` (`floor / max(rx, ry, rz)`,
    /// `ceiling / min(rx, ry, rz)`).
    pub fn curvature_limits_with(&self, r: CurvatureRegularisation) -> CurvatureLimits {
        let rmax = self.rx.max(self.ry).max(self.rz);
        let rmin = self.rx.min(self.ry).min(self.rz);
        r.limits(rmax, rmin)
    }

    /// [`Self::curvature`] clamped by [`Self::curvature_limits`]: what the HM stiffness uses.
    pub fn curvature_regularized(&self, p: Vec3) -> CurvatureFrame { self.curvature_limits().apply(self.curvature(p)) }
}
