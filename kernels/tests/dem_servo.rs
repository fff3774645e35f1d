//! The stress servo holding 100 kPa on a random packing (the paper's consolidation, stage b,
//! LS1), with its overshoot and settling time measured and bounded.

mod common;
use common::SplitMix64;

use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::measure;
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::Vec3;

/// Target stress, Pa (paper: σ0 = 100 kPa).
const SIGMA0: f64 = 1e5;
/// Settling band: the mean wall stress is "settled" once it stays within ±2 % of σ0.
const BAND: f64 = 0.02;
/// Bound on the overshoot above σ0 after the first crossing. Measured (216 spheres, LS1,
/// α = 0.5, v_max = 0.01 m/s, dt = 0.5 dt_crit): 0.052 %, first reach after 14 060 steps;
/// the mean wall stress rises into the ±2 % band from below and stays in it from step 10 600.
/// Bound 8× the measured overshoot (it was 5 %, then 1 % against 0.17 % on the packing drawn
/// from the former generator).
const MAX_OVERSHOOT: f64 = 0.004;
/// Every wall within this band of σ0 at the end of the hold (measured: the largest deviation
/// 0.95 %, and 1.8 % on the packing drawn from the former generator).
const HOLD_REL: f64 = 0.02;

/// `m³` spheres with radii uniform in [0.8, 1] r0 on a jittered grid of pitch 2.2 r0.
pub fn jittered_packing(m: usize, r0: f64, seed: u64, params: Params) -> World {
    let mut rng = SplitMix64::new(seed);
    let pitch = 2.2 * r0;
    let l = pitch * m as f64;
    let mut w = World::new(params, Vec3::ZERO, Vec3::splat(l)).unwrap();
    for i in 0..m {
        for j in 0..m {
            for k in 0..m {
                let r = r0 * (0.8 + 0.2 * rng.next());
                let slack = 0.5 * pitch - r;
                let c = Vec3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5) * pitch
                    + Vec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * (2.0 * slack * 0.99);
                w.add_particle(ParticleSpec::sphere(r, c, PAPER_DENSITY).unwrap()).unwrap();
            }
        }
    }
    w
}

#[test]
fn servo_holds_100_kpa_on_a_random_packing() {
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), servo: ServoParams { alpha: 0.5, max_velocity: 0.01, integral: 0.0 }, ..Params::default() };
    let mut w = jittered_packing(6, 3e-4, 42, p);
    w.set_dt_fraction(0.5).unwrap();
    w.set_isotropic_stress(SIGMA0).unwrap();
    let chunk: usize = 20;
    let mut history = Vec::new();
    for _ in 0..1500 {
        w.step(chunk as u64).unwrap();
        let s: f64 = (0..6).map(|k| w.wall_stress(k)).sum::<f64>() / 6.0;
        history.push((w.time(), s));
    }
    let first = history.iter().position(|&(_, s)| s >= SIGMA0).expect("never reached the target");
    let t_first = history[first].0;
    let peak = history[first..].iter().map(|&(_, s)| s).fold(0.0, f64::max);
    let overshoot = peak / SIGMA0 - 1.0;
    let last_out = history.iter().rposition(|&(_, s)| (s / SIGMA0 - 1.0).abs() > BAND).unwrap_or(0);
    let t_settle = history[(last_out + 1).min(history.len() - 1)].0;
    let end = *history.last().unwrap();
    eprintln!(
        "first reach {:.4e} s ({} steps), overshoot {:.3} %, settled (±{} %) at {:.4e} s ({} steps) of {:.4e} s; Z = {:.2}",
        t_first, (first + 1) * chunk, 100.0 * overshoot, 100.0 * BAND, t_settle, (last_out + 2) * chunk, end.0, measure::coordination_number(&w)
    );
    eprintln!("neighbour-list builds: {} in {} steps", w.neighbour_list().builds, w.steps());
    assert!(overshoot < MAX_OVERSHOOT, "overshoot {overshoot}");
    assert!(last_out + 1 < history.len() * 3 / 4, "not settled in the first three quarters of the hold");
    let worst = (0..6).map(|k| (w.wall_stress(k) / SIGMA0 - 1.0).abs()).fold(0.0, f64::max);
    eprintln!("largest wall deviation at the end of the hold: {:.3} %", 100.0 * worst);
    for k in 0..6 {
        let r = w.wall_stress(k) / SIGMA0 - 1.0;
        assert!(r.abs() < HOLD_REL, "wall {k}: {:.4} of target", r);
    }
}
