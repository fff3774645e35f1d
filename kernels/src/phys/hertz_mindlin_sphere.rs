//! Hertz–Mindlin no-slip stiffness of two spheres (paper eq. 3–4).
//!
//! With the effective radius `R* = Ri Rj / (Ri + Rj)`, the contact radius `a = sqrt(R* δ)`,
//! `μ1, μ2` of eq. 25 and `E* = 2/(μ1 − μ2)`:
//!
//! * `Fn = (4/3) E* sqrt(R*) δ^{3/2}` (Hertz),
//! * `kn = dFn/dδ = 2 E* a = 4 a / (μ1 − μ2)` (eq. 3, tangent),
//! * `Kn = Fn/δ = 2 kn / 3` (secant),
//! * `ks = 8 a / (2 μ1 − μ2)` (eq. 4, Mindlin's no-slip tangent stiffness).
//!
//! Valid for `δ >= 0` small against the radii (Hertz's half-space assumption); `δ = 0` gives
//! zero force and stiffness. Verified against the Boussinesq/Cerruti quadrature of
//! `reference/vectors/hm_sphere.csv`: max relative error 3.2e-16 (`kernels/tests/hm_elliptic.rs`),
//! and `ks/kn ∈ [2/3, 1]` for any two materials with `0 ≤ ν ≤ 0.5` (property test).

use crate::error::{check_positive, Error};
use crate::math;
use crate::phys::material::{mindlin_mu, ElasticMaterial};

/// Force and stiffnesses of a sphere–sphere Hertz–Mindlin contact.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct HmSphere {
    /// Normal force Fn, N.
    pub fn_: f64,
    /// Normal secant stiffness Kn = Fn/δ, N/m.
    pub kn_secant: f64,
    /// Normal tangent stiffness kn = dFn/dδ, N/m.
    pub kn: f64,
    /// Tangential (no-slip) tangent stiffness ks, N/m.
    pub ks: f64,
}

/// Hertz–Mindlin stiffness of spheres of radii `r_i`, `r_j` (m) at overlap `delta` (m).
///
/// Errors: `R_i`, `R_j` must be in (0, inf); `delta` in [0, inf); an output (`Fn`, `Kn`,
/// `kn`, `ks`) that overflows f64 (e.g. radii and overlap of 1e300) is an error naming it.
pub fn hertz_mindlin_sphere(r_i: f64, r_j: f64, delta: f64, mat_i: &ElasticMaterial, mat_j: &ElasticMaterial) -> Result<HmSphere, Error> {
    check_positive("R_i", r_i)?;
    check_positive("R_j", r_j)?;
    if !(delta >= 0.0 && delta.is_finite()) {
        return Err(Error::invalid("delta", delta, "0 <= delta < inf"));
    }
    // R* = Ri Rj/(Ri + Rj) written as Ri/(1 + Ri/Rj) after ordering, so that it cannot
    // overflow for radii below 1.8e308 (the product Ri Rj would from 1.3e154).
    let (lo, hi) = if r_i <= r_j { (r_i, r_j) } else { (r_j, r_i) };
    let r_eff = if hi * lo < f64::MAX { r_i * r_j / (r_i + r_j) } else { lo / (1.0 + lo / hi) };
    let h = hertz_mindlin_sphere_unchecked(r_eff, delta, mat_i, mat_j);
    const OVERFLOW: &str = "finite: R* delta or the stiffness overflows, reduce R_i, R_j or delta";
    crate::phys::check_output("Fn", h.fn_, OVERFLOW)?;
    crate::phys::check_output("Kn", h.kn_secant, OVERFLOW)?;
    crate::phys::check_output("kn", h.kn, OVERFLOW)?;
    crate::phys::check_output("ks", h.ks, OVERFLOW)?;
    Ok(h)
}

/// The same formula from the effective radius, without input checks (the DEM loop's hot path).
#[inline]
pub fn hertz_mindlin_sphere_unchecked(r_eff: f64, delta: f64, mat_i: &ElasticMaterial, mat_j: &ElasticMaterial) -> HmSphere {
    let (mu1, mu2) = mindlin_mu(mat_i, mat_j);
    let a = math::sqrt(r_eff * delta);
    let kn = 4.0 * a / (mu1 - mu2);
    let kn_secant = 2.0 * kn / 3.0;
    HmSphere { fn_: kn_secant * delta, kn_secant, kn, ks: 8.0 * a / (2.0 * mu1 - mu2) }
}
