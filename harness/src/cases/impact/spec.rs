//! Case 2, the description: the impacts of Chung & Ooi (2011, tests 1–4), their Hertz theory
//! and the references the codes are measured against.
//!
//! Hertz theory with `m*`, `R*`, `E*` and the approach speed `v0`:
//! `δmax = (15 m* v0² / (16 E* √R*))^{2/5}`, `Fmax = (4/3) E* √R* δmax^{3/2}`,
//! `tc = 2.9432751843247046… δmax / v0` (the factor is `(4/5) B(2/5, 1/2)`), `e = 1`.
//! `reference/vectors/hertz_impact.csv` has the same quantities by quadrature and root-finding
//! (30 digits); `tests/crosscheck_impact_theory.rs` checks the two routes agree.
//!
//! Each code runs at `dt` and `dt/2`; a quantity passes when its error at `dt/2` is within
//! twice the change from halving (the time-discretisation error, first or second order) plus
//! a rounding floor.

use crate::error::{Error, Result};
use std::f64::consts::PI;

/// Hertz's contact-duration factor `tc v0/δmax = (4/5) B(2/5, 1/2)` (30-digit value from
/// `reference/generate/hertz_impact.py`, two routes agreeing to 1e-17).
pub const HERTZ_DURATION_FACTOR: f64 = 2.943_275_184_324_704_657;

/// Rounding floor of the impact measures: ~1e3 steps of double-precision integration.
pub const IMPACT_FLOOR_REL: f64 = 1e-11;

/// The factor on the halving change that the error at `dt/2` may reach (covers first-order
/// measures such as the zero-crossing duration, where the error equals the change).
pub const HALVING_FACTOR: f64 = 2.0;

/// Sphere–sphere (two identical spheres approaching at ±v0/2) or sphere–wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Two identical spheres.
    SphereSphere,
    /// A sphere against a plane wall of stiffer material.
    SphereWall,
}

/// An elastic normal impact.
#[derive(Clone, Debug, PartialEq)]
pub struct ImpactCase {
    /// Name (matches `reference/vectors/hertz_impact.csv`).
    pub name: &'static str,
    /// Geometry.
    pub kind: Kind,
    /// Young's modulus of the spheres, Pa.
    pub young: f64,
    /// Poisson ratio of the spheres.
    pub poisson: f64,
    /// Density, kg/m³.
    pub density: f64,
    /// Radius, m.
    pub radius: f64,
    /// Relative approach speed, m/s (its normal part `v0 cos(incidence)` enters Hertz theory).
    pub v0: f64,
    /// Young's modulus of the wall (sphere–wall only), Pa.
    pub wall_young: f64,
    /// LIGGGHTS `coefficientRestitution` (1 = elastic); YADE gets the same damping force through
    /// `betan` = [`damping_ratio`] of it.
    pub restitution: f64,
    /// Incidence angle from the wall normal, rad (0 = normal impact).
    pub incidence: f64,
    /// Friction coefficient (oblique impacts).
    pub mu: f64,
}

/// Chung & Ooi (2011) tests 1 (glass, limestone; r = 10 mm, ±10 m/s) and 2 (aluminium and
/// magnesium alloy; r = 0.1 m, 0.2 m/s; the "rigid" wall 1000 times stiffer, same ν).
pub fn chung_ooi_cases() -> Vec<ImpactCase> {
    let ss = |name, young, poisson, density| ImpactCase { name, kind: Kind::SphereSphere, young, poisson, density, radius: 0.010, v0: 20.0, wall_young: 0.0, restitution: 1.0, incidence: 0.0, mu: 0.0 };
    let sw = |name, young: f64, poisson, density| ImpactCase { name, kind: Kind::SphereWall, young, poisson, density, radius: 0.10, v0: 0.2, wall_young: 1000.0 * young, restitution: 1.0, incidence: 0.0, mu: 0.0 };
    vec![ss("T1_glass", 4.8e10, 0.20, 2800.0), ss("T1_limestone", 2.0e10, 0.25, 2500.0), sw("T2_al_alloy", 7.0e10, 0.33, 2699.0), sw("T2_mg_alloy", 4.5e10, 0.35, 1800.0)]
}

/// Chung & Ooi (2011) test 3: aluminium oxide and cast iron spheres, r = 2.5 mm, 3.9 m/s
/// normal impact on a wall (1000 times stiffer), at several restitution coefficients.
pub fn chung_ooi_test3(restitutions: &[f64]) -> Vec<ImpactCase> {
    let mut v = Vec::new();
    for &(name, young, poisson, density) in &[("T3_al_oxide", 3.8e11, 0.23, 4000.0), ("T3_cast_iron", 1.0e11, 0.25, 7000.0)] {
        for &e in restitutions {
            let name: &'static str = Box::leak(format!("{name}_e{e}").into_boxed_str());
            v.push(ImpactCase { name, kind: Kind::SphereWall, young, poisson, density, radius: 2.5e-3, v0: 3.9, wall_young: 1000.0 * young, restitution: e, incidence: 0.0, mu: 0.0 });
        }
    }
    v
}

/// Chung & Ooi (2011) test 4: elastic oblique impacts of an aluminium oxide sphere (r = 2.5 mm,
/// 3.9 m/s, μ = 0.092) on a wall (1000 times stiffer) at incidence angles `angles_deg` from the
/// normal.
pub fn chung_ooi_test4(angles_deg: &[f64]) -> Vec<ImpactCase> {
    angles_deg
        .iter()
        .map(|&a| {
            let name: &'static str = Box::leak(format!("T4_al_oxide_{a}deg").into_boxed_str());
            ImpactCase { name, kind: Kind::SphereWall, young: 3.8e11, poisson: 0.23, density: 4000.0, radius: 2.5e-3, v0: 3.9, wall_young: 3.8e14, restitution: 1.0, incidence: a.to_radians(), mu: 0.092 }
        })
        .collect()
}

/// Gross-sliding limit of an oblique impact of a solid sphere: with the normal restitution
/// `e`, the tangential impulse is `μ (1 + e) m vn`, so `vt_out = vt − μ (1 + e) vn` and the rebound
/// spin is `ω r = (5/2) μ (1 + e) vn`. It holds when the contact slides throughout,
/// `vt/vn ≥ (7/2) μ (1 + e)`.
pub fn gross_sliding(vn: f64, vt: f64, mu: f64, e: f64) -> (f64, f64) {
    (vt - mu * (1.0 + e) * vn, 2.5 * mu * (1.0 + e) * vn)
}

/// The force-weighted mean overlap of an elastic Hertz impact over its maximum,
/// `c = ∫ Fn δ dt / (δmax ∫ Fn dt)` (dimensionless `∫ x^{5/2} dτ / (x_max ∫ x^{3/2} dτ)` of
/// `x'' = −x^{3/2}`, `x(0) = 0`, `x'(0) = 1`), by RK4 with step `h` and rectangle sums
/// (0.81757644 at h = 1e-5). A lever arm `r − k δ` lowers the gross-sliding spin by the factor
/// `1 − k c δmax/r`.
pub fn force_weighted_overlap(h: f64) -> f64 {
    let acc = |x: f64| -x.max(0.0).powf(1.5);
    let (mut x, mut v, mut i1, mut i2, mut xm) = (0.0f64, 1.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..100_000_000usize {
        let (k1x, k1v) = (v, acc(x));
        let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x));
        let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x));
        let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x));
        i1 += h * x.max(0.0).powf(1.5);
        i2 += h * x.max(0.0).powf(2.5);
        xm = xm.max(x);
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if x <= 0.0 && v < 0.0 {
            break;
        }
    }
    i2 / (i1 * xm)
}

/// The lever arm of a wall contact's tangential force, `r − k δ`: YADE's
/// `Ig2_Wall_Sphere_ScGeom(hertzian=True)` puts the contact point on the wall plane (`k = 1`),
/// LIGGGHTS on the mid-plane of the overlap (`k = 1/2`); measured by the oblique impacts.
/// curvdem applies a Hertz–Mindlin wall's force at the contact point on the plane
/// (`Contact::point_j` of `geom::contact_sphere_plane`, `k = 1`; the `WallLaw` documentation).
pub fn wall_arm_k(code: &str) -> f64 {
    match code {
        "liggghts" => 0.5,
        "curvdem" => 1.0,
        _ => 1.0,
    }
}

/// ContactLaw error of the first-order lever-arm correction: terms of order `(δmax/r)²`.
pub fn arm_model_tol(c: &ImpactCase) -> f64 {
    let q = c.theory(false).delta_max / c.radius;
    4.0 * q * q
}

/// LIGGGHTS' Hertz damping, `γn = 2 √(5/6) β √(m* Sn)` with `Sn = 2 E* √(R* δ)` (the tangent
/// stiffness) and `β = −ln e/√(ln² e + π²)`, written as YADE's `cn = 2 betan √(m* kn)`:
/// `betan = √(5/6) β`. Zero for `e = 1`.
pub fn damping_ratio(e: f64) -> f64 {
    if e >= 1.0 {
        return 0.0;
    }
    let l = e.ln();
    (5.0f64 / 6.0).sqrt() * (-l) / (l * l + PI * PI).sqrt()
}

/// Step of the reference integration of the dimensionless damped Hertz impact.
pub const RESTITUTION_REF_STEP: f64 = 2e-5;

/// The restitution coefficient of the damped Hertz impact
/// `x'' = −x^{3/2} − 2 √(3/2) b x^{1/4} x'`, `x(0) = 0`, `x'(0) = 1` (dimensionless: overlap over
/// `(m* v0²/K)^{2/5}`, `K = (4/3) E* √R*`, so `e` does not depend on the impact speed), by
/// classical RK4 with step `h`, until the overlap returns to zero; `clamp` stops the contact
/// when the total force would become attractive (the particle leaves with the velocity it has
/// then). An independent route: no DEM code, a different integrator and a step ~1e3 times
/// smaller than the codes'.
pub fn restitution_reference(b: f64, clamp: bool, h: f64) -> f64 {
    let c = 2.0 * 1.5f64.sqrt() * b;
    let acc = |x: f64, v: f64| {
        let xp = x.max(0.0);
        -xp * xp.sqrt() - c * xp.sqrt().sqrt() * v
    };
    let (mut x, mut v) = (0.0f64, 1.0f64);
    for _ in 0..100_000_000usize {
        let (k1x, k1v) = (v, acc(x, v));
        let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
        let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
        let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x, v + h * k3v));
        let xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if clamp && vn < 0.0 && acc(xn, vn) > 0.0 {
            return -vn;
        }
        if xn <= 0.0 && vn < 0.0 {
            // interpolate the velocity at the zero crossing
            let f = x / (x - xn);
            return -(v + f * (vn - v));
        }
        x = xn;
        v = vn;
    }
    f64::NAN
}

/// Hertz theory of an elastic impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzImpact {
    /// Maximum overlap, m.
    pub delta_max: f64,
    /// Maximum force, N.
    pub f_max: f64,
    /// Contact duration, s.
    pub t_c: f64,
}

impl ImpactCase {
    /// Mass of one sphere, kg.
    pub fn mass(&self) -> f64 {
        4.0 / 3.0 * PI * self.radius.powi(3) * self.density
    }
    /// Effective radius with the wall taken as a plane (`R* = r`) or as YADE's default wall
    /// geometry (`wall_half_radius`: `R* = r/2`).
    pub fn r_eff(&self, wall_half_radius: bool) -> f64 {
        match self.kind {
            Kind::SphereSphere => self.radius / 2.0,
            Kind::SphereWall if wall_half_radius => self.radius / 2.0,
            Kind::SphereWall => self.radius,
        }
    }
    /// Hertz theory; `wall_half_radius` selects YADE's default wall R* = r/2.
    pub fn theory(&self, wall_half_radius: bool) -> HertzImpact {
        let nu2 = 1.0 - self.poisson * self.poisson;
        let (m_eff, e_eff) = match self.kind {
            Kind::SphereSphere => (self.mass() / 2.0, self.young / (2.0 * nu2)),
            Kind::SphereWall => (self.mass(), 1.0 / (nu2 / self.young + nu2 / self.wall_young)),
        };
        let r_eff = self.r_eff(wall_half_radius);
        let vn = self.v0 * self.incidence.cos();
        let delta_max = (15.0 * m_eff * vn * vn / (16.0 * e_eff * r_eff.sqrt())).powf(0.4);
        let f_max = 4.0 / 3.0 * e_eff * r_eff.sqrt() * delta_max.powf(1.5);
        HertzImpact { delta_max, f_max, t_c: HERTZ_DURATION_FACTOR * delta_max / vn }
    }
    /// Initial gap, m: four steps of free flight at the normal approach speed.
    pub(super) fn gap(&self, dt: f64) -> f64 {
        4.0 * self.v0 * self.incidence.cos() * dt
    }
    /// Steps to run: free flight to contact, the contact, and margin.
    pub(super) fn steps(&self, dt: f64) -> usize {
        (1.5 * self.theory(false).t_c.max(self.theory(true).t_c) / dt) as usize + 12
    }
}

/// One step of an impact run: positions (x) of the moving bodies, velocities and the force on
/// sphere 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ImpactSample {
    pub(crate) x0: f64,
    pub(crate) x1: f64,
    pub(crate) v0: f64,
    pub(crate) v1: f64,
    pub(crate) f0: f64,
    pub(crate) vy0: f64,
    pub(crate) wz0: f64,
}

/// Measured impact quantities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Maximum overlap, m.
    pub delta_max: f64,
    /// Maximum normal force, N.
    pub f_max: f64,
    /// Contact duration from the interpolated zero crossings of the overlap, s.
    pub t_c: f64,
    /// Coefficient of restitution (separation over approach speed).
    pub e: f64,
    /// Final tangential velocity of sphere 0 (y), m/s.
    pub vt_out: f64,
    /// Final spin of sphere 0 about z, rad/s.
    pub w_out: f64,
}

pub(crate) fn measure(c: &ImpactCase, dt: f64, s: &[ImpactSample]) -> Result<Measured> {
    let overlap = |p: &ImpactSample| match c.kind {
        Kind::SphereSphere => 2.0 * c.radius - (p.x1 - p.x0),
        Kind::SphereWall => c.radius + p.x0,
    };
    let d: Vec<f64> = s.iter().map(overlap).collect();
    let delta_max = d.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let f_max = s.iter().map(|p| -p.f0).fold(f64::NEG_INFINITY, f64::max);
    let first = d.iter().position(|&x| x > 0.0).ok_or_else(|| Error::measure("no contact"))?;
    let last = d.iter().rposition(|&x| x > 0.0).ok_or_else(|| Error::measure("no contact"))?;
    if first == 0 || last + 1 >= d.len() {
        return Err(Error::measure("contact not bracketed by the run"));
    }
    let cross = |a: usize, b: usize| a as f64 + d[a] / (d[a] - d[b]);
    let t_c = (cross(last, last + 1) - cross(first - 1, first)) * dt;
    let end = s.last().unwrap();
    let e = match c.kind {
        Kind::SphereSphere => (end.v1 - end.v0) / c.v0,
        Kind::SphereWall => -end.v0 / (c.v0 * c.incidence.cos()),
    };
    Ok(Measured { delta_max, f_max, t_c, e, vt_out: end.vy0, w_out: end.wz0 })
}


/// With damping the contact ends inside a step (when the overlap, or with YADE's clamp the
/// force, crosses zero) and the rebound velocity carries an O(dt/tc) error whose sign varies
/// with dt, so halving alone can underestimate it: `0.1 · dt/tc` bounds it (measured ≤ 0.054 ·
/// dt/tc over e = 0.1 … 0.9 at dt = tc/400 and tc/800).
pub const SEPARATION_SAMPLING_K: f64 = 0.1;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_theory_at_half_radius_differs_by_the_radius_scaling() {
        // δmax ∝ R*^{-1/5}, Fmax ∝ R*^{1/5}·… : halving R* raises δmax by 2^{1/5}.
        let c = &chung_ooi_cases()[2];
        let ratio = c.theory(true).delta_max / c.theory(false).delta_max;
        assert!((ratio - 2f64.powf(0.2)).abs() < crate::tol::CLOSED_FORM_REL * 10.0, "{ratio}");
    }
}

#[cfg(test)]
mod reference_tests {
    use super::*;
    use crate::tol::RK4_REFERENCE_ABS;

    /// `c = B(7/5, 1/2)/2` (the phase-plane integral of the elastic Hertz impact in Beta
    /// functions), 30-digit mpmath value.
    const C_BETA: f64 = 0.817_576_440_090_195_738;

    #[test]
    fn force_weighted_overlap_matches_beta_function() {
        let c = force_weighted_overlap(RESTITUTION_REF_STEP);
        assert!((c - C_BETA).abs() < RK4_REFERENCE_ABS, "{c}");
    }

    #[test]
    fn unclamped_liggghts_damping_restores_its_input_restitution() {
        // identity measured by the cross-check and used to read LIGGGHTS' definition: with
        // β = −ln e/√(ln²e + π²) and the √(5/6) factor, the unclamped damped Hertz impact
        // rebounds with exactly e.
        for e in [0.2, 0.5, 0.8, 0.95] {
            let r = restitution_reference(damping_ratio(e), false, RESTITUTION_REF_STEP);
            assert!((r - e).abs() < RK4_REFERENCE_ABS, "e = {e}: {r}");
        }
    }

    #[test]
    fn clamping_raises_restitution_and_vanishes_without_damping() {
        let b = damping_ratio(0.5);
        assert!(restitution_reference(b, true, RESTITUTION_REF_STEP) > restitution_reference(b, false, RESTITUTION_REF_STEP));
        let e = restitution_reference(0.0, true, RESTITUTION_REF_STEP);
        assert!((e - 1.0).abs() < RK4_REFERENCE_ABS, "{e}");
    }

    #[test]
    fn gross_sliding_limit_is_the_coulomb_impulse() {
        // vt loses μ(1+e)vn = 0.4; the spin gains ω r = (5/2)μ(1+e)vn = 1 (I = 2/5 m r²)
        let (vt, wr) = gross_sliding(2.0, 3.0, 0.1, 1.0);
        assert!((3.0 - vt - 0.4).abs() < crate::tol::CLOSED_FORM_REL && (wr - 1.0).abs() < crate::tol::CLOSED_FORM_REL);
    }
}

