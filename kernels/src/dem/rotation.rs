//! Rotation of a rigid body with anisotropic principal inertia: the symmetric splitting of
//! Dullweber, Leimkuhler & McLachlan (1997, J. Chem. Phys. 107, 5840), "DLM".
//!
//! The free rotor `H = ½ Σ_k L_k² / I_k` (body-frame angular momentum `L`, principal moments
//! `I_k`) is split into three exactly solvable rotations about the body axes. One step of
//! length `h` is the palindrome
//!
//! `R_x(h/2) R_y(h/2) R_z(h) R_y(h/2) R_x(h/2)`,
//!
//! where `R_k(τ)` turns the body about its axis `k` by `θ = τ L_k / I_k`: the orientation
//! becomes `q ⊗ exp(θ e_k / 2)` and the body-frame momentum rotates by `−θ` about `e_k`.
//! The scheme is symplectic, time-reversible and second order. Each sub-step is an exact
//! rotation, so `|L|` and the world-frame momentum `q L q*` are conserved to round-off, and
//! the energy error stays bounded (no drift). Measured by `tests/dem_rotation.rs` over 10⁶
//! steps with `|ω| h = 0.01` for an asymmetric top (1, 2, 3) tumbling about its intermediate
//! axis: max |ΔE/E| = 6.9e-7, |ΔL|/|L| = 2.2e-15 at the end (round-off of the frame change:
//! at most 3.1e-15 over 1000 samples along the run, 2.8e-15 with the platform's `sin_cos`; no
//! drift); symmetric-top precession phase error 6.5e-7 rad after 2000 steps. Each sub-rotation
//! takes its half-angle and angle pairs from one [`math::sin_cos_half`] (Taylor polynomials,
//! within 1.3 ulp against mpmath; the platform's `sin_cos` twice before, 10 calls per body and
//! step).
//!
//! The DEM loop applies torques as a kick of the world-frame angular momentum before the free
//! rotation (leapfrog), so the scheme reduces to DLM when the torque vanishes.

use crate::linalg::{Quat, Vec3};
use crate::math;

/// Rotates `v` about coordinate axis `k` (0, 1, 2) by the angle whose cosine and sine are
/// `c`, `s`.
#[inline(always)]
fn rot_axis(v: Vec3, k: usize, c: f64, s: f64) -> Vec3 {
    match k {
        0 => Vec3::new(v.x, c * v.y - s * v.z, s * v.y + c * v.z),
        1 => Vec3::new(c * v.x + s * v.z, v.y, -s * v.x + c * v.z),
        _ => Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z),
    }
}

#[inline(always)]
fn sub_rotation(q: &mut Quat, l: &mut Vec3, inv_i: Vec3, k: usize, tau: f64) {
    let theta = tau * l[k] * inv_i[k];
    // One small-angle evaluation for the quaternion's half angle and the momentum's angle −θ.
    let ((s2, c2), (s, c)) = math::sin_cos_half(theta);
    let dq = match k {
        0 => Quat::new(c2, s2, 0.0, 0.0),
        1 => Quat::new(c2, 0.0, s2, 0.0),
        _ => Quat::new(c2, 0.0, 0.0, s2),
    };
    *q = q.mul(dq);
    *l = rot_axis(*l, k, c, -s);
}

/// One DLM step of length `h` for a torque-free body: orientation `q` (body → world, unit)
/// and world-frame angular momentum `l_world` (kept fixed), principal moments `inertia`
/// (all > 0). Returns the new orientation (renormalised) and the world-frame angular velocity
/// `ω = q I⁻¹ q* L` at the end of the step.
#[inline]
pub fn dlm_step(q: Quat, l_world: Vec3, inertia: Vec3, h: f64) -> (Quat, Vec3) {
    let inv_i = Vec3::new(1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z);
    let mut q = q;
    let mut l = q.inverse_rotate(l_world);
    sub_rotation(&mut q, &mut l, inv_i, 0, 0.5 * h);
    sub_rotation(&mut q, &mut l, inv_i, 1, 0.5 * h);
    sub_rotation(&mut q, &mut l, inv_i, 2, h);
    sub_rotation(&mut q, &mut l, inv_i, 1, 0.5 * h);
    sub_rotation(&mut q, &mut l, inv_i, 0, 0.5 * h);
    let q = q.try_normalize().unwrap_or(q);
    let omega = q.rotate(l.mul_elem(inv_i));
    (q, omega)
}

/// Rotational kinetic energy `½ L·I⁻¹L` of a body with world-frame momentum `l_world`.
#[inline]
pub fn rotational_energy(q: Quat, l_world: Vec3, inertia: Vec3) -> f64 {
    let l = q.inverse_rotate(l_world);
    0.5 * (l.x * l.x / inertia.x + l.y * l.y / inertia.y + l.z * l.z / inertia.z)
}

/// World-frame angular momentum `q I q* ω` from the world-frame angular velocity.
#[inline]
pub fn angular_momentum(q: Quat, omega_world: Vec3, inertia: Vec3) -> Vec3 {
    q.rotate(q.inverse_rotate(omega_world).mul_elem(inertia))
}
