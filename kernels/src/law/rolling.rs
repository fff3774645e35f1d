//! Rolling resistance: the elastic–plastic spring–dashpot law without dashpot (EPSD2) of
//! LIGGGHTS (`rolling_friction epsd2`; Ai, Chen, Rotter & Ooi, Powder Technol. 206 (2011)
//! 269, model C without its viscous part; Iwashita & Oda 1998).
//!
//! A contact carries one torque vector `M` (on body `j`; `−M` on `i`). Per step, with the
//! unit normal `n` (from `i` to `j`), the relative angular velocity `ω_r = ω_j − ω_i` (a wall
//! does not rotate: `ω_r` is the particle's), the time step `Δt`, the contact's tangential
//! stiffness `ks` (N/m), the effective radius `R*` (`Ri Rj/(Ri + Rj)` between particles, the
//! particle's radius against a wall) and the elastic normal force `Fn ≥ 0`:
//!
//! 1. **Rolling part.** `ω_t = ω_r − n (n·ω_r)` (the twist about `n` is not resisted).
//! 2. **Rotation into the current tangent plane** of the stored torque, as for the tangential
//!    history ([`crate::law::tangential`]): projected onto the plane normal to `n` and
//!    rescaled to its former length.
//! 3. **Elastic increment.** `M ← M − kr ω_t Δt` with the rolling stiffness `kr = ks R*²`
//!    (N m/rad).
//! 4. **Plastic cap.** If `|M| > μr R* Fn`, `M ← μr R* Fn M/|M|` (the contact rolls: the
//!    torque is the constant `μr R* Fn` opposing the rolling).
//!
//! The elastic energy of the spring is `|M|²/(2 kr)`. `kr ≤ ks r²` for either body's radius
//! `r`, so the rotational stiffness is below that of the tangential spring at arm `r`, which
//! the critical time step already resolves: no new time-step constraint.
//!
//! **Against LIGGGHTS 3.8 (`rolling_model_epsd2.h`).** The same `ω_r` (LIGGGHTS' `ω_i − ω_j`
//! with the torque on `i`: the same law with the bodies' roles exchanged), the same `R*`, the
//! same `kr = kt R*²` with `kt` the tangential model's stiffness (Hertz: Mindlin's
//! `8 G* √(R* δ)`, the `ks` of [`crate::phys`]), the same cap and the same reset when the
//! contact opens. Two differences are kept: LIGGGHTS caps with its total normal force
//! (elastic plus viscous), curvdem with the elastic one, as its Coulomb cap (identical without
//! normal damping); LIGGGHTS does not rotate the stored torque when the normal turns (step 2;
//! identical against a flat wall). YADE's nearest equivalent is the bending moment of
//! `Law2_ScGeom_MindlinPhys_Mindlin` with `includeMoment`: the same incremental spring and
//! plastic cap, but with a constant stiffness (`Ip2_FrictMat_FrictMat_MindlinPhys.krot`) and
//! the cap `η R̄ Fn` with the mean radius `R̄` (`maxBendPl = eta · Rmean`), not `R*`.
//!
//! Superellipsoids take `R*` from their bounding radii (the law is defined for spheres).
//!
//! Valid for `μr ≥ 0`, `ks ≥ 0`, `Fn ≥ 0`, `R* > 0`; exact by construction, as the tangential
//! law (no approximation beyond the first-order rotation of step 2). Measured
//! (`kernels/tests/dem_rolling.rs`, soft beads E = 2.5 GPa, R = 5 mm, μr = 0.1): a sphere
//! rolling on a frictional Hertz–Mindlin floor decelerates at the closed form
//! `μr R Fn/(Rc (m + I/Rc²))` (`Rc = R − δ`, the arm of the friction force) within 5.8e-6, and
//! loses the plastic work `μr R Fn θ` within 1.7e-5 of its energy; the elastic rolling
//! oscillation on a frictionless floor has leapfrog's period of `2π √(I/kr)` within 3.6e-7; on
//! an incline the sphere holds at `tan θ = 0.8 μr` and rolls at `1.25 μr` with the closed-form
//! acceleration within 7.1e-6; between two spheres the relative spin falls at
//! `2 μr R* Fn/I` within 1.1e-13. Against LIGGGHTS (cross-check case 5,
//! `reference/crosscheck/DEFINITIONS.md`): the same closed forms within 1e-5 in both codes.

use crate::error::Error;
use crate::linalg::Vec3;
use crate::math;

/// The rolling-resistance law of the contacts (particle pairs and Hertz–Mindlin walls).
///
/// Serialised as `"None"` or `{"Epsd2": {"coefficient": ..}}`; absent in records written
/// before it existed (read as `None`).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RollingResistance {
    /// No rolling resistance (the paper's contacts). The default.
    #[default]
    None,
    /// EPSD2: elastic rolling spring `kr = ks R*²`, capped at `μr R* Fn`.
    Epsd2 {
        /// Coefficient of rolling resistance μr (dimensionless), in [0, inf).
        coefficient: f64,
    },
}

impl RollingResistance {
    /// True for [`RollingResistance::None`] (records leave the field out).
    pub fn is_none(&self) -> bool { matches!(self, RollingResistance::None) }

    /// The coefficient μr of an active law (`None` without rolling resistance).
    #[inline]
    pub fn coefficient(&self) -> Option<f64> {
        match *self {
            RollingResistance::None => None,
            RollingResistance::Epsd2 { coefficient } => Some(coefficient),
        }
    }

    /// Checks the law's constant; the error names `rolling.coefficient` (in [0, inf)).
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            RollingResistance::None => Ok(()),
            RollingResistance::Epsd2 { coefficient } if coefficient >= 0.0 && coefficient.is_finite() => Ok(()),
            RollingResistance::Epsd2 { coefficient } => Err(Error::invalid("rolling.coefficient", coefficient, "0 <= rolling.coefficient < inf")),
        }
    }
}

/// The rolling stiffness `kr = ks R*²` of a contact of tangential stiffness `ks` (N/m) and
/// effective radius `r_eff` (m), N m/rad.
#[inline(always)]
pub fn rolling_stiffness(ks: f64, r_eff: f64) -> f64 { ks * r_eff * r_eff }

/// One step of the EPSD2 law (see the module documentation): updates the stored torque
/// `torque` (on `j`) from the relative angular velocity `omega_rel = ω_j − ω_i` over `dt`,
/// with rolling stiffness `kr` and cap `m_max = μr R* Fn`; returns the new torque on `j`.
///
/// Valid for `kr ≥ 0`, `m_max ≥ 0`, `n` a unit vector; exact by construction.
#[inline]
pub fn rolling_epsd2_update(torque: &mut Vec3, n: Vec3, omega_rel: Vec3, dt: f64, kr: f64, m_max: f64) -> Vec3 {
    let omega_t = omega_rel - n * n.dot(omega_rel);
    let old = *torque;
    let old2 = old.norm2();
    let mut m = old;
    if old2 > 0.0 {
        let p = old - n * n.dot(old);
        let p2 = p.norm2();
        m = if p2 > 0.0 { p * math::sqrt(old2 / p2) } else { Vec3::ZERO };
    }
    m = m - omega_t * (kr * dt);
    let mag2 = m.norm2();
    if mag2 > m_max * m_max {
        m = if mag2 > 0.0 { m * (m_max / math::sqrt(mag2)) } else { Vec3::ZERO };
    }
    *torque = m;
    m
}

/// Elastic energy `|M|²/(2 kr)` of a rolling spring of stiffness `kr` (0 when `kr = 0`), J.
#[inline]
pub fn rolling_energy(torque: Vec3, kr: f64) -> f64 {
    if kr > 0.0 { 0.5 * torque.norm2() / kr } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    // binary-exact inputs: kr dt |ω| = 2^-3 N m
    const KR: f64 = 1024.0;
    const DT: f64 = 1.0 / 4096.0;

    #[test]
    fn elastic_increment_opposes_the_rolling_and_ignores_the_twist() {
        let mut m = Vec3::ZERO;
        let t = rolling_epsd2_update(&mut m, Vec3::Z, Vec3::new(0.5, 0.0, 7.0), DT, KR, 1.0);
        assert_eq!(t, Vec3::new(-0.125, 0.0, 0.0));
        let t = rolling_epsd2_update(&mut m, Vec3::Z, Vec3::new(0.0, 1.0, 0.0), DT, KR, 1.0);
        assert_eq!(t, Vec3::new(-0.125, -0.25, 0.0));
    }

    #[test]
    fn plastic_cap_keeps_the_direction() {
        let mut m = Vec3::ZERO;
        let t = rolling_epsd2_update(&mut m, Vec3::Z, Vec3::new(0.0, 64.0, 0.0), DT, KR, 2.0);
        assert_eq!(t, Vec3::new(0.0, -2.0, 0.0));
        assert_eq!(m, t);
        // reversing the rolling unloads elastically from the cap at once
        let t = rolling_epsd2_update(&mut m, Vec3::Z, Vec3::new(0.0, -1.0, 0.0), DT, KR, 2.0);
        assert_eq!(t, Vec3::new(0.0, -1.75, 0.0));
    }

    #[test]
    fn errors_name_the_coefficient() {
        for bad in [-1e-3, f64::NAN, f64::INFINITY] {
            match (RollingResistance::Epsd2 { coefficient: bad }).validate() {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "rolling.coefficient"),
                other => panic!("{bad}: {other:?}"),
            }
        }
        assert!(RollingResistance::Epsd2 { coefficient: 0.0 }.validate().is_ok());
        assert!(RollingResistance::None.validate().is_ok());
    }
}
