//! Mass properties of a superellipsoid in closed form: volume, principal moments of inertia,
//! volume-equivalent diameter, and the paper family sized by that diameter.
//!
//! With `X = x/rx` etc., `p1 = 2/ε1`, `p2 = 2/ε2`, the moments of the unit body
//! `(|X|^p1 + |Y|^p1)^(p2/p1) + |Z|^p2 ≤ 1` factor through the Dirichlet integral
//! `∫∫_{x,y≥0, x^p + y^p ≤ 1} x^(a−1) y^(b−1) = B(a/p, b/p) / (p² (a + b)/p)` twice (x–y
//! section of superellipse radius ρ, then the meridian in (ρ, Z)):
//!
//! `M(i, j, k) = ∫ X^(2i) Y^(2j) Z^(2k) = [4/p1² · Γ((2i+1)/p1) Γ((2j+1)/p1) / Γ(2m/p1 + 1)]
//!              · [4m/p2² · Γ(2m/p2) Γ((2k+1)/p2) / Γ((2m+2k+1)/p2 + 1)]`, `m = i + j + 1`,
//!
//! which for `(0, 0, 0)` is Jaklič, Leonardis & Solina (2000, "Segmentation and recovery of
//! superquadrics", eq. 2.60) `V = 2 rx ry rz ε1 ε2 B(ε1/2, ε1/2) B(ε2/2 + 1, ε2)` (with their
//! ε1 ↔ our ε2). Then `V = rx ry rz M(0,0,0)`, `∫x² = rx³ ry rz M(1,0,0)`, etc.
//!
//! Accuracy: against mpmath nested tanh–sinh quadrature of the Cartesian body
//! (`reference/generate/shape_mass.py`, 25 digits): ≤ 2e-15 relative for volume and moments
//! over ε in [0.3, 1.8] (measured in `kernels/tests/shape_mass.rs`).

use crate::error::{check_positive, Error};
use crate::linalg::Vec3;
use crate::math;
use crate::shape::superellipsoid::{Superellipsoid, EPS_RANGE};

/// `M(i, j, k)` of the module doc.
fn unit_moment(p1: f64, p2: f64, i: u32, j: u32, k: u32) -> f64 {
    let g = math::tgamma;
    let m = (i + j + 1) as f64;
    let (i, j, k) = (i as f64, j as f64, k as f64);
    let xy = 4.0 / (p1 * p1) * g((2.0 * i + 1.0) / p1) * g((2.0 * j + 1.0) / p1) / g(2.0 * m / p1 + 1.0);
    let z = 4.0 * m / (p2 * p2) * g(2.0 * m / p2) * g((2.0 * k + 1.0) / p2) / g((2.0 * m + 2.0 * k + 1.0) / p2 + 1.0);
    xy * z
}

impl Superellipsoid {
    /// Volume, m³ (closed form above; ellipsoids `4/3 π rx ry rz`).
    pub fn volume(&self) -> f64 {
        if self.is_ellipsoid() { return 4.0 / 3.0 * math::PI * self.rx * self.ry * self.rz; }
        self.rx * self.ry * self.rz * unit_moment(2.0 / self.eps1, 2.0 / self.eps2, 0, 0, 0)
    }

    /// Second moments `(∫x², ∫y², ∫z²)` over the body, m⁵ (per unit density).
    pub fn second_moments(&self) -> Vec3 {
        let v = self.rx * self.ry * self.rz;
        if self.is_ellipsoid() {
            let c = 4.0 / 15.0 * math::PI * v;
            return Vec3::new(c * self.rx * self.rx, c * self.ry * self.ry, c * self.rz * self.rz);
        }
        let (p1, p2) = (2.0 / self.eps1, 2.0 / self.eps2);
        Vec3::new(
            v * self.rx * self.rx * unit_moment(p1, p2, 1, 0, 0),
            v * self.ry * self.ry * unit_moment(p1, p2, 0, 1, 0),
            v * self.rz * self.rz * unit_moment(p1, p2, 0, 0, 1),
        )
    }

    /// Principal moments of inertia about the body axes per unit density,
    /// `(∫y² + z², ∫x² + z², ∫x² + y²)`, m⁵. The body axes are principal by symmetry.
    pub fn inertia_per_density(&self) -> Vec3 {
        let s = self.second_moments();
        Vec3::new(s.y + s.z, s.x + s.z, s.x + s.y)
    }

    /// Principal moments of inertia for a density `rho` (kg/m³), kg·m². Errors name `density`
    /// (in (0, inf)).
    pub fn inertia(&self, density: f64) -> Result<Vec3, Error> {
        check_positive("density", density)?;
        Ok(self.inertia_per_density() * density)
    }

    /// Mass for a density (kg/m³), kg. Errors name `density` (in (0, inf)).
    pub fn mass(&self, density: f64) -> Result<f64, Error> {
        check_positive("density", density)?;
        Ok(self.volume() * density)
    }

    /// Diameter of the sphere of equal volume, `(6V/π)^(1/3)`, m (the paper's particle size).
    pub fn equivalent_diameter(&self) -> f64 { math::cbrt(6.0 * self.volume() / math::PI) }

    /// The paper's family (`rx = ry = r`, `rz = η r`, `ε1 = ε2 = ε`) scaled so that the
    /// volume-equivalent diameter is `d_eq`. Errors name `d_eq` (in (0, inf)), `eta` (in
    /// (0, inf)) or `eps` (in (0, 2)). Exact up to the cube root (`d_eq` reproduced to 1 ulp
    /// or two).
    pub fn paper_family_with_diameter(d_eq: f64, eta: f64, eps: f64) -> Result<Self, Error> {
        check_positive("d_eq", d_eq)?;
        check_positive("eta", eta)?;
        if !(eps > 0.0 && eps < 2.0) { return Err(Error::invalid("eps", eps, EPS_RANGE)); }
        let unit = Superellipsoid::paper_family(1.0, eta, eps)?;
        let r = d_eq / unit.equivalent_diameter();
        Superellipsoid::paper_family(r, eta, eps)
    }
}
