//! Hertz–Mindlin (no-slip) stiffness of a general elliptical contact (paper eq. 13–25).
//!
//! Geometry. Each body's curvature tensor at the contact point has principal values
//! `ρI ≥ ρII ≥ 0` (convex); `ω` is the angle between the two bodies' ρI directions. The gap
//! is `h = A x² + B y²` with `2A ≥ 2B` the eigenvalues of the summed tensor
//! `S = diag(ρI_i, ρII_i) + R(ω) diag(ρI_j, ρII_j) R(ω)ᵀ`; this equals eq. 13–15
//! (`A, B = ρs (1 ± Fρ)/4`). [`relative_curvatures`] takes `A` from the trace and the
//! eigenvalue gap, and `B = det S / (4A)` with `det S = ρI_i ρII_i + ρI_j ρII_j
//! + ρI_i (ρI_j sin²ω + ρII_j cos²ω) + ρII_i (ρI_j cos²ω + ρII_j sin²ω)` (a sum of non-negative
//! terms), so `B` keeps full relative accuracy even for `β = A/B → 1e8`.
//!
//! Normal (Hertz; Johnson 1985 §4.2). The contact ellipse has minor semi-axis `a` along the
//! direction of `A` and major semi-axis `b = a/α`, `α` from eq. 18 ([`crate::special::ellipse_ratio`]),
//! `K, E` at `m = e² = 1 − α²`:
//! * eq. 17: `a² = δ E / ((A + B) K)`,
//! * eq. 19: `Fn = (4π/(3α)) G* sqrt(E/((A+B)K³)) δ^{3/2} = (4π/3) G* b δ / K`,
//! * eq. 21: `Kn = Fn/δ`; eq. 22: `kn = dFn/dδ = 2π G* b / K = 3 Kn / 2`,
//!   with `1/G* = (1−νi)/Gi + (1−νj)/Gj` (eq. 20, `G* = E*/2`).
//!
//! Tangential (Mindlin 1949, no slip). With the traction `q ∝ (1 − x²/a² − y²/b²)^{-1/2}`
//! and the Cerruti kernel, the centre displacement per unit force gives (derived in
//! reference/generate/hm_reference.py and checked there by quadrature)
//! * eq. 23: `kx = 2π b / (μ1 K − μ2 D1)`   — force along the minor axis `a` (direction of A),
//! * eq. 24: `ky = 2π b / (μ1 K + μ2 D2)`   — force along the major axis `b`,
//!   with `D1 = (K − E)/e²`, `D2 = ((1 − e²)K − E)/e²`, `μ1, μ2` of eq. 25. Both use the
//!   *major* semi-axis `b`, as printed; `kx ≥ ky`, `kx/ky ∈ [1, 1/(1 − ν)] ⊂ [1, 2]`.
//! * `ks = (kx + ky)/2` (the paper's isotropic simplification).
//!
//! Sphere limit (`A = B = 1/(2R*)`, `α = 1`, `K = π/2`, `D1 = −D2 = π/4`): eq. 3–4 exactly.
//!
//! Valid: curvatures finite, `ρI ≥ ρII ≥ 0`, `ρs > 0`, `β = A/B ≤ 1e8`, `δ ≥ 0` finite,
//! materials with `G > 0`, `0 ≤ ν ≤ 0.5`. `A + B = 0` (two flat faces) and `B = 0` (a ridge
//! on a flat) are errors; the shape module supplies a curvature floor.
//!
//! Measured against `reference/vectors/hm_elliptic.csv` (Boussinesq and Cerruti quadrature,
//! 34 digits): see `kernels/tests/hm_elliptic.rs` for the measured maxima quoted in
//! [`hertz_mindlin_elliptic`].

use crate::error::Error;
use crate::math;
use crate::phys::material::ElasticMaterial;
use crate::special::poly::estrin;
use crate::special::ellipse_ratio::{ellipse_ratio_accurate, ellipse_ratio_paper, EllipseRatio, BETA_MAX};
use crate::Method;

/// The stiffness's input, produced by the contact geometry (defined in the shape layer, which
/// both use).
pub use crate::shape::ContactCurvatures;

/// Hertz–Mindlin force and stiffnesses of an elliptical contact.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct HmElliptic {
    /// Semi-axis ratio α = a/b ≤ 1.
    pub alpha: f64,
    /// Minor semi-axis a, m.
    pub a: f64,
    /// Major semi-axis b, m.
    pub b: f64,
    /// Normal force Fn, N (eq. 19).
    pub fn_: f64,
    /// Normal secant stiffness Kn = Fn/δ, N/m (eq. 21).
    pub kn_secant: f64,
    /// Normal tangent stiffness kn = dFn/dδ, N/m (eq. 22).
    pub kn: f64,
    /// Tangential stiffness along the minor axis, N/m (eq. 23).
    pub kx: f64,
    /// Tangential stiffness along the major axis, N/m (eq. 24).
    pub ky: f64,
    /// ks = (kx + ky)/2, N/m.
    pub ks: f64,
}

/// Relative curvatures `(A, B)`, `A ≥ B` (eq. 13–15), without checks.
#[inline]
pub fn relative_curvatures_unchecked(c: &ContactCurvatures) -> (f64, f64) {
    let (a, b, _) = relative_curvatures_beta(c);
    (a, b)
}

/// `(A, B, β = A/B)` without checks. `β = 4A²/det S` is formed in parallel with
/// `B = det S/(4A)` rather than after it (one division less on the dependency chain that
/// leads through `ln β` to every output); `β ≥ 1` is enforced as `B ≤ A` is.
#[inline(always)]
fn relative_curvatures_beta(c: &ContactCurvatures) -> (f64, f64, f64) {
    let (s2, c2) = sin2_cos2(c.omega);
    let di = c.rho1_i - c.rho2_i;
    let dj = c.rho1_j - c.rho2_j;
    let rho_s = c.rho1_i + c.rho2_i + c.rho1_j + c.rho2_j;
    // (ρs Fρ)² = di² + dj² + 2 di dj cos 2ω, written as (di + dj cos2ω)² + (dj sin2ω)²,
    // with cos 2ω = c² − s² and sin² 2ω = 4 s² c².
    let gx = di + dj * (c2 - s2);
    let gap = math::sqrt(gx * gx + (dj * dj) * (4.0 * s2 * c2)); // curvatures ≤ 1e150: no overflow
    let a = 0.25 * (rho_s + gap);
    let det = c.rho1_i * c.rho2_i
        + c.rho1_j * c.rho2_j
        + c.rho1_i * (c.rho1_j * s2 + c.rho2_j * c2)
        + c.rho2_i * (c.rho1_j * c2 + c.rho2_j * s2);
    // B ≤ A holds exactly; rounding can put det/(4A) an ulp above A for circular contacts.
    let b = if a > 0.0 { det / (4.0 * a) } else { 0.0 };
    let beta = (4.0 * a) * a / det;
    (a, if b > a { a } else { b }, if beta < 1.0 { 1.0 } else { beta })
}

/// `|ω|` up to which [`sin2_cos2`] reduces by itself; beyond, it calls [`math::sin_cos`].
/// The two-part `π/2` below leaves an absolute error ≤ 637 × (3.5e-27 + 2⁻⁵³ × 6.1e-11)
/// < 1e-23 in the reduced angle, far below the rounding of `ω` itself.
const OMEGA_FAST_MAX: f64 = 1e3;
/// `π/2` to 33 bits (so `k · PIO2_HI` is exact for `|k| < 2²⁰`) and the rest, to 53 bits.
const PIO2_HI: f64 = 1.5707963267341256;
const PIO2_LO: f64 = 6.077100506506192e-11;
/// Taylor coefficients `(−1)ⁿ/(2n+1)!` of `sin r / r`: on `|r| ≤ π/4` the first omitted term
/// is `(π/4)¹⁶/17! < 6e-17`, at most half an ulp of `sin r / r ≥ 0.9` (at `|r| = π/4`); eight
/// terms are three Estrin levels (nine would be four). Measured: `A`, `B` unchanged at 4.2e-16
/// (`kernels/tests/hm_elliptic.rs`), 9 instructions fewer per stiffness.
const SIN_TAYLOR: [f64; 8] = {
    let mut c = [0.0; 8];
    let mut f = 1.0f64; // 1/(2i+1)!
    let mut i = 0;
    while i < 8 {
        c[i] = if i % 2 == 0 { f } else { -f };
        f /= ((2 * i + 2) * (2 * i + 3)) as f64;
        i += 1;
    }
    c
};

/// `(sin²ω, cos²ω)`, all the curvature sum needs (`cos 2ω = c² − s²`, `sin² 2ω = 4s²c²`).
/// The tensor of body j is `π`-periodic in `ω`, so `ω = r + kπ/2`, `|r| ≤ π/4`, and for odd
/// `k` the two swap. `sin² r ≤ 1/2` by its Taylor series in Estrin's
/// form (1 ulp) and `cos² r = 1 − sin² r ≥ 1/2`, so the smaller one is never a difference and
/// both keep full relative accuracy. This replaces the platform `sin_cos`, which alone costs
/// 3.3× the whole sphere formula (`examples/speed_accuracy_special.rs`' timer).
#[inline(always)]
fn sin2_cos2(omega: f64) -> (f64, f64) {
    if !(math::abs(omega) <= OMEGA_FAST_MAX) {
        let (s, c) = math::sin_cos(omega);
        return (s * s, c * c);
    }
    let kf = omega * core::f64::consts::FRAC_2_PI;
    let k = (if kf >= 0.0 { kf + 0.5 } else { kf - 0.5 }) as i32; // nearest integer
    let kf = k as f64;
    let r = (omega - kf * PIO2_HI) - kf * PIO2_LO;
    let sr = r * estrin(&SIN_TAYLOR, r * r);
    let s2r = sr * sr;
    let c2r = 1.0 - s2r;
    if k & 1 == 0 { (s2r, c2r) } else { (c2r, s2r) }
}

fn check_curvatures(c: &ContactCurvatures) -> Result<(), Error> {
    const R: &str = "0 <= rho2 <= rho1 < inf";
    for (name, v) in [("rho1_i", c.rho1_i), ("rho2_i", c.rho2_i), ("rho1_j", c.rho1_j), ("rho2_j", c.rho2_j)] {
        if !(v >= 0.0 && v.is_finite()) {
            return Err(Error::invalid(name, v, R));
        }
    }
    if c.rho2_i > c.rho1_i { return Err(Error::invalid("rho2_i", c.rho2_i, "0 <= rho2_i <= rho1_i")); }
    if c.rho2_j > c.rho1_j { return Err(Error::invalid("rho2_j", c.rho2_j, "0 <= rho2_j <= rho1_j")); }
    if !c.omega.is_finite() { return Err(Error::invalid("omega", c.omega, "finite (rad)")); }
    let rho_s = c.rho1_i + c.rho2_i + c.rho1_j + c.rho2_j;
    if !(rho_s > 0.0) {
        return Err(Error::invalid("rho_sum", rho_s, "0 < rho1_i + rho2_i + rho1_j + rho2_j (two flat faces have no Hertz contact)"));
    }
    Ok(())
}

/// Relative curvatures `(A, B)`, `A ≥ B > 0`, of eq. 13–15, checked.
///
/// Errors: a curvature negative, non-finite or `ρII > ρI` (field named); `rho_sum = 0`;
/// `beta = A/B > 1e8` (including `B = 0`).
pub fn relative_curvatures(c: &ContactCurvatures) -> Result<(f64, f64), Error> {
    check_curvatures(c)?;
    let (a, b) = relative_curvatures_unchecked(c);
    if !(a <= BETA_MAX * b) {
        return Err(Error::invalid("beta", a / b, "1 <= A/B <= 1e8"));
    }
    Ok((a, b))
}

fn check_material(name: &'static str, m: &ElasticMaterial) -> Result<(), Error> {
    let _ = name;
    if !(m.shear_modulus > 0.0 && m.shear_modulus.is_finite()) {
        return Err(Error::invalid(if name == "i" { "G_i" } else { "G_j" }, m.shear_modulus, "0 < G < inf"));
    }
    if !(m.poisson >= 0.0 && m.poisson <= 0.5) {
        return Err(Error::invalid(if name == "i" { "nu_i" } else { "nu_j" }, m.poisson, "0 <= nu <= 0.5"));
    }
    Ok(())
}

/// Hertz–Mindlin no-slip stiffness of an elliptical contact at overlap `delta` (m).
///
/// Accuracy measured against the quadrature reference (`kernels/tests/hm_elliptic.rs`):
/// accurate method ≤ 2.3e-15 relative on every output over 18 cases (β from 1 to 1e8, two
/// materials, ν from 0 to 0.5); sphere limit within 1e-12 (property test); paper method
/// ≤ 1.6e-5 relative on every output.
///
/// Cost (reference/charts/special_speed_accuracy.csv; ratios to the sphere formula
/// [`crate::phys::hertz_mindlin_sphere`] in the same run, and callgrind instruction counts from
/// `examples/icount_special.rs`, which the machine's load does not affect): paper 20× the
/// sphere (414 instructions against 20; 422 with a nine-term sine), accurate 34× (585 instructions), accurate/paper 1.7.
/// The time is latency, not instruction count: every output waits on one chain
/// `ω → sin/cos → √ → A → β → ln β → α → K, E → b → k`, and the library calls on it are the
/// expensive links. Measured alone, as ratios to the sphere: the platform `sin_cos` 3.3×
/// (replaced here by a reduction mod π/2 and an Estrin-form Taylor series: the whole of
/// [`relative_curvatures_unchecked`] is now 4.8×), `ln` then `exp` 2.8×, the paper ellipse
/// ratio 8.8×, the accurate one 21× on these contacts (its AGM 5.7× of that). What is left
/// after the ratio (materials with one division, `b` by one division and one `√`, the three
/// stiffness denominators by one shared reciprocal) is off the chain except its last multiply.
///
/// Errors: see [`relative_curvatures`]; `delta` outside `[0, inf)`; `G_i`, `G_j`, `nu_i`,
/// `nu_j` outside `G > 0`, `0 ≤ ν ≤ 0.5`; an output (`a`, `b`, `Fn`, `Kn`, `kn`, `kx`, `ky`,
/// `ks`) that overflows f64 names that output; [`Error::NotConverged`] never seen in tests.
pub fn hertz_mindlin_elliptic(
    curv: &ContactCurvatures,
    delta: f64,
    mat_i: &ElasticMaterial,
    mat_j: &ElasticMaterial,
    method: Method,
) -> Result<HmElliptic, Error> {
    check_curvatures(curv)?;
    let (a_rel, b_rel, beta) = relative_curvatures_beta(curv);
    if !(a_rel <= BETA_MAX * b_rel) {
        return Err(Error::invalid("beta", a_rel / b_rel, "1 <= A/B <= 1e8"));
    }
    if !(delta >= 0.0 && delta.is_finite()) {
        return Err(Error::invalid("delta", delta, "0 <= delta < inf"));
    }
    check_material("i", mat_i)?;
    check_material("j", mat_j)?;
    let ratio = match method {
        Method::Paper => ellipse_ratio_paper(beta),
        Method::Accurate => ellipse_ratio_accurate(beta)?,
    };
    let h = hm_from_factors(&factors_from_ratio(&ratio, a_rel + b_rel, mat_i, mat_j), delta);
    const OVERFLOW: &str = "finite: delta/(A+B) or the stiffness overflows, reduce delta or raise the curvatures";
    for (name, v) in [("a", h.a), ("b", h.b), ("Fn", h.fn_), ("Kn", h.kn_secant), ("kn", h.kn), ("kx", h.kx), ("ky", h.ky), ("ks", h.ks)] {
        crate::phys::check_output(name, v, OVERFLOW)?;
    }
    Ok(h)
}

/// The DEM hot path: no input checks. Valid inputs as for [`hertz_mindlin_elliptic`]; the
/// accurate method falls back to the paper fit's α if its Newton iteration ever fails.
#[inline]
pub fn hertz_mindlin_elliptic_unchecked(
    curv: &ContactCurvatures,
    delta: f64,
    mat_i: &ElasticMaterial,
    mat_j: &ElasticMaterial,
    method: Method,
) -> HmElliptic {
    hm_from_factors(&hm_elliptic_factors_unchecked(curv, mat_i, mat_j, method), delta)
}

/// The overlap-independent factors of the elliptical stiffness at given curvatures, materials
/// and method: every output of [`hm_from_factors`] is `√δ` (`a`, `b`, the stiffnesses) or
/// `δ^{3/2}` (`Fn`) times a product of them. The
/// factors and [`hm_from_factors`] are the two halves of [`hertz_mindlin_elliptic_unchecked`]
/// (eq. 17–25 by the same operations in the same order), so a contact whose curvatures stay as
/// solved — a kept contact, `dem::ContactReuse` — gets the same bits from its cached factors
/// and skips the ellipse ratio and `K, E` (≈ 400 instructions). Equality with the checked
/// kernel at any overlap from one set of factors: `kernels/tests/hm_elliptic.rs`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HmEllipticFactors {
    /// `α = a/b`.
    pub alpha: f64,
    /// `E(m)`.
    pub e: f64,
    /// `(A + B) K α²`: the major semi-axis is `b = √(δ E / den)` (eq. 17).
    pub den: f64,
    /// `1/μ1 = Gi Gj/(Gi + Gj)`.
    pub inv_mu1: f64,
    /// `kn = 2π b (1/μ1) · kn_per_c` and likewise `kx`, `ky` (eq. 22–24).
    pub kn_per_c: f64,
    /// See `kn_per_c`.
    pub kx_per_c: f64,
    /// See `kn_per_c`.
    pub ky_per_c: f64,
}

/// [`HmEllipticFactors`] without input checks (valid inputs as for [`hertz_mindlin_elliptic`]);
/// the accurate method falls back to the paper fit's α if its Newton iteration ever fails.
#[inline]
pub fn hm_elliptic_factors_unchecked(curv: &ContactCurvatures, mat_i: &ElasticMaterial, mat_j: &ElasticMaterial, method: Method) -> HmEllipticFactors {
    let (a_rel, b_rel, beta) = relative_curvatures_beta(curv);
    let ratio = match method {
        Method::Paper => ellipse_ratio_paper(beta),
        Method::Accurate => ellipse_ratio_accurate(beta).unwrap_or_else(|_| ellipse_ratio_paper(beta)),
    };
    factors_from_ratio(&ratio, a_rel + b_rel, mat_i, mat_j)
}

/// Eq. 17–25 from the ellipse ratio, the overlap-independent half. Written so that one
/// division waits for `K, E` (the semi-axis `b² = δE/((A+B) K m1)`), the material constants
/// cost one division (`1/μ1 = Gi Gj/(Gi+Gj)`, `τ = μ2/μ1 = (νi Gj + νj Gi)/(Gi+Gj)`,
/// `G* = (1/μ1)/(1 − τ)`), and the three stiffness denominators `K(1 − τ)`, `K − τD1`,
/// `K + τD2` share one reciprocal; all are O(1) (`K ≤ 12` for β ≤ 1e8, `τ ≤ 1/2`), so their
/// product cannot overflow.
#[inline(always)]
fn factors_from_ratio(r: &EllipseRatio, sum_ab: f64, mat_i: &ElasticMaterial, mat_j: &ElasticMaterial) -> HmEllipticFactors {
    let (gi, gj) = (mat_i.shear_modulus, mat_j.shear_modulus);
    let rg = 1.0 / (gi + gj);
    let inv_mu1 = gi * (gj * rg); // 1/μ1, no overflow for any finite G
    let tau = (mat_i.poisson * gj + mat_j.poisson * gi) * rg; // μ2/μ1 ∈ [0, 1/2]
    let ke = &r.ke;
    let dn = ke.k * (1.0 - tau); // K/(G* μ1)
    let dx = ke.k - tau * ke.d1;
    let dy = ke.k + tau * ke.d2;
    let pxy = dx * dy;
    let q = 1.0 / (dn * pxy);
    HmEllipticFactors { alpha: r.alpha, e: ke.e, den: sum_ab * ke.k * r.m1, inv_mu1, kn_per_c: pxy * q, kx_per_c: dn * dy * q, ky_per_c: dn * dx * q }
}

/// Eq. 17–25 at overlap `delta` from the factors of [`hm_elliptic_factors_unchecked`]: one
/// division and one `√` (`b`), then products.
#[inline(always)]
pub fn hm_from_factors(f: &HmEllipticFactors, delta: f64) -> HmElliptic {
    let b = math::sqrt(delta * f.e / f.den);
    let a = f.alpha * b;
    let c = 2.0 * core::f64::consts::PI * b * f.inv_mu1;
    let kn = c * f.kn_per_c; // 2π b G*/K
    let kx = c * f.kx_per_c; // 2π b/(μ1 K − μ2 D1)
    let ky = c * f.ky_per_c; // 2π b/(μ1 K + μ2 D2)
    let kn_secant = kn * (2.0 / 3.0);
    HmElliptic { alpha: f.alpha, a, b, fn_: kn_secant * delta, kn_secant, kn, kx, ky, ks: 0.5 * (kx + ky) }
}
