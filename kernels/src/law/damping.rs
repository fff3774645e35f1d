//! Damping: Cundall's local non-viscous damping and optional viscous normal damping.

use crate::linalg::Vec3;
use crate::math;

/// Cundall's local non-viscous damping of one degree of freedom (Cundall 1987; PFC, YADE
/// `NewtonIntegrator::damping`): `F ← F − α |F| sign(v)`, with `sign(0) = 0`.
///
/// `alpha` in [0, 1) (the paper uses 0.3). Dissipates energy in proportion to the force, so
/// that quasi-static states are reached without a velocity-dependent drag.
#[inline(always)]
pub fn local_damping(f: f64, v: f64, alpha: f64) -> f64 {
    let s = if v > 0.0 { 1.0 } else if v < 0.0 { -1.0 } else { 0.0 };
    f - alpha * math::abs(f) * s
}

/// [`local_damping`] applied to each world-frame component (translation: force and velocity;
/// rotation: torque and angular velocity).
#[inline(always)]
pub fn local_damping_vec(f: Vec3, v: Vec3, alpha: f64) -> Vec3 {
    Vec3::new(local_damping(f.x, v.x, alpha), local_damping(f.y, v.y, alpha), local_damping(f.z, v.z, alpha))
}

/// Viscous normal damping coefficient `c_n = 2 β sqrt(m* k_n)` (N s/m), with the damping ratio
/// `beta` in [0, 1), the reduced mass `m*` and the normal tangent stiffness `k_n`. The damping
/// force on `j` is `−c_n v_n n`. For a linear spring the coefficient of restitution is then
/// `e = exp(−π β / sqrt(1 − β²))` exactly (the damped oscillator's half period; the total
/// normal force is not clipped at zero, so that this relation holds).
#[inline(always)]
pub fn viscous_normal_coefficient(beta: f64, m_eff: f64, kn: f64) -> f64 { 2.0 * beta * math::sqrt(m_eff * kn) }

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_damping_opposes_velocity() {
        assert_eq!(local_damping(10.0, 1.0, 0.3), 7.0);
        assert_eq!(local_damping(10.0, -1.0, 0.3), 13.0);
        assert_eq!(local_damping(-10.0, 1.0, 0.3), -13.0);
        assert_eq!(local_damping(-10.0, 0.0, 0.3), -10.0);
    }
}
