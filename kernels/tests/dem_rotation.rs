//! The free tumbling body: the DLM rotation scheme conserves angular momentum to round-off
//! and keeps the energy error bounded over 10⁶ steps (release mode: ≈ 0.3 s).

use curvdem_kernels::dem::rotation::{angular_momentum, dlm_step, rotational_energy};
use curvdem_kernels::{Quat, Vec3};

/// Steps of the long run.
const STEPS: usize = 1_000_000;
/// Rotation per step, |ω| h (rad): about 600 steps per turn.
const OMEGA_H: f64 = 0.01;
/// World angular momentum drift after 10⁶ steps, relative: only round-off of the
/// quaternion renormalisation and the frame change (measured 2.2e-15 at the end; up to
/// 3.1e-15 along the run, 2.8e-15 with the platform's `sin_cos`).
const MOMENTUM_REL: f64 = 1e-11;
/// Energy error bound, relative: DLM's error is O((ω h)²) and bounded (no drift); measured
/// max 6.9e-7 for the inertia (1, 2, 3) body below, spun near the unstable intermediate axis
/// (715 flips in 10⁶ steps).
const ENERGY_REL: f64 = 1e-4;

#[test]
fn free_asymmetric_top_conserves_momentum_and_energy_over_a_million_steps() {
    let inertia = Vec3::new(1.0, 2.0, 3.0);
    let q0 = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 0.5).try_normalize().unwrap(), 0.7);
    // spin mostly about the intermediate axis (Dzhanibekov): the hardest case
    let omega0 = q0.rotate(Vec3::new(0.05, 1.0, 0.05));
    let l0 = angular_momentum(q0, omega0, inertia);
    let e0 = rotational_energy(q0, l0, inertia);
    let h = OMEGA_H / omega0.norm();
    let mut q = q0;
    let mut max_de = 0.0f64;
    let mut flips = 0;
    let mut last_sign = 1.0;
    for _ in 0..STEPS {
        let (qn, w) = dlm_step(q, l0, inertia, h);
        q = qn;
        let e = 0.5 * w.dot(l0);
        max_de = max_de.max(((e - e0) / e0).abs());
        let body_y = q.inverse_rotate(l0).y;
        if body_y * last_sign < 0.0 {
            flips += 1;
            last_sign = -last_sign;
        }
    }
    let l1 = angular_momentum(q, q.rotate(q.inverse_rotate(l0).mul_elem(Vec3::new(1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z))), inertia);
    let dl = (l1 - l0).norm() / l0.norm();
    let de_end = ((rotational_energy(q, l0, inertia) - e0) / e0).abs();
    eprintln!("max |dE/E| = {max_de:e}, final {de_end:e}, |dL|/|L| = {dl:e}, {flips} flips");
    assert!(flips > 10, "the intermediate-axis spin must tumble ({flips} flips)");
    assert!(dl < MOMENTUM_REL, "momentum drift {dl:e}");
    assert!(max_de < ENERGY_REL, "energy error {max_de:e}");
}

#[test]
fn symmetric_top_precesses_at_the_analytic_rate() {
    // Torque-free symmetric top (I1 = I2): by Euler's equations the body-frame ω precesses about
    // the symmetry axis, ω1 + iω2 ∝ exp(iΩt), Ω = (I3 − I1)/I1 · ω3 (Goldstein §5.6).
    let inertia = Vec3::new(1.0, 1.0, 2.0);
    let w_body = Vec3::new(0.3, 0.0, 1.0);
    let q0 = Quat::IDENTITY;
    let l0 = angular_momentum(q0, q0.rotate(w_body), inertia);
    let h = 1e-3;
    let big_omega = (inertia.z - inertia.x) / inertia.x * w_body.z;
    let t_end = 2.0;
    let n = (t_end / h) as usize;
    let mut q = q0;
    for _ in 0..n {
        q = dlm_step(q, l0, inertia, h).0;
    }
    let lb = q.inverse_rotate(l0);
    let angle = lb.y.atan2(lb.x);
    let expected = big_omega * (n as f64 * h);
    // second-order scheme: phase error O((Ω h)²) · t/h; measured 6.5e-7 rad
    let phase_tol = 1e-5;
    assert!((angle - expected).abs() < phase_tol, "precession angle {angle} vs {expected}");
}
