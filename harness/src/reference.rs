//! The reference side of the two-sphere cases: the closed-form Hertz–Mindlin force and
//! stiffness written out here from the textbook formulas (not taken from the curvdem kernels,
//! whose sphere law is one of the things compared with them), and the tangential history rules
//! each code documents, replayed step by step on the overlaps the code itself reports.
//!
//! The replay needs only the per-step overlap `δ_k` and the spin `ω_k` of the stage; the
//! tangential increment of a step is `ω_k dt · arm`, where the lever arm is the definition of
//! the code (see `reference/crosscheck/DEFINITIONS.md`).

use crate::case::ContactModel;

/// Closed-form normal force and stiffnesses at one overlap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosedForm {
    /// Normal force, N.
    pub fn_: f64,
    /// Normal tangent stiffness dFn/dδ, N/m.
    pub kn: f64,
    /// Tangential stiffness, N/m.
    pub ks: f64,
}

/// Closed-form force and stiffness of `model` for radii `r1`, `r2` at overlap `delta` (m).
/// A non-positive overlap gives zero force and stiffness (no contact).
pub fn closed_form(model: &ContactModel, r1: f64, r2: f64, delta: f64) -> Result<ClosedForm, String> {
    if delta <= 0.0 {
        return Ok(ClosedForm { fn_: 0.0, kn: 0.0, ks: 0.0 });
    }
    match model {
        ContactModel::Hm(mat) => {
            if !(r1 > 0.0 && r2 > 0.0 && mat.shear_modulus > 0.0 && (0.0..=0.5).contains(&mat.poisson)) {
                return Err(format!("closed form: radii {r1}, {r2} and G = {}, ν = {} out of range", mat.shear_modulus, mat.poisson));
            }
            // Hertz (normal) and Mindlin no-slip (tangential) for two bodies of one material:
            // E* = E/(2(1 − ν²)) = G/(1 − ν), G* = G/(2(2 − ν)), R* = r1 r2/(r1 + r2),
            // a = √(R* δ); Fn = (4/3) E* √R* δ^(3/2), kn = dFn/dδ = 2 E* a, ks = 8 G* a.
            let (g, nu) = (mat.shear_modulus, mat.poisson);
            let (e_star, g_star) = (g / (1.0 - nu), g / (2.0 * (2.0 - nu)));
            let r_star = r1 * r2 / (r1 + r2);
            let a = (r_star * delta).sqrt();
            Ok(ClosedForm { fn_: 4.0 / 3.0 * e_star * a * delta, kn: 2.0 * e_star * a, ks: 8.0 * g_star * a })
        }
        ContactModel::Ls(ls) => Ok(ClosedForm { fn_: ls.normal_force(delta), kn: ls.kn, ks: ls.ks }),
    }
}

/// What a contact remembers between steps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum History {
    /// The tangential force is kept and incremented by `ks(δ) · du` (YADE's
    /// `Law2_ScGeom_MindlinPhys_Mindlin` and `Law2_ScGeom_FrictPhys_CundallStrack`).
    Force,
    /// The tangential displacement is kept and the force is `kt(δ) · u` with the current
    /// stiffness (LIGGGHTS `tangential history`).
    Displacement,
}

/// The lever arm from the centre of sphere 2 at which its spin produces sliding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arm {
    /// The full radius `r2` (YADE with `avoidGranularRatcheting=True`, its default).
    Radius,
    /// The distance to the mid-plane of the overlap, `r2 − δ/2` (YADE with
    /// `avoidGranularRatcheting=False`, LIGGGHTS).
    MidPlane,
}

/// A tangential definition: history kind and lever arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TangentialDef {
    /// What is kept.
    pub history: History,
    /// Lever arm of the spin.
    pub arm: Arm,
}

impl TangentialDef {
    /// A short label for tables.
    pub fn label(&self) -> String {
        let h = match self.history { History::Force => "force", History::Displacement => "displacement" };
        let a = match self.arm { Arm::Radius => "r2", Arm::MidPlane => "r2-δ/2" };
        format!("{h} history, arm {a}")
    }

    /// The lever arm at overlap `delta`.
    pub fn arm(&self, r2: f64, delta: f64) -> f64 {
        match self.arm {
            Arm::Radius => r2,
            Arm::MidPlane => r2 - 0.5 * delta,
        }
    }
}

/// Replays the tangential force on sphere 2 (y component) for the per-step overlaps `deltas`
/// and spins `omegas` under `def`, with Coulomb sliding at `mu · Fn`.
///
/// Force history: `T_k = clamp(T_{k−1} + ks(δ_k) ω_k dt arm, ±μ Fn(δ_k))`.
/// Displacement history: `u_k = u_{k−1} + ω_k dt arm`, `T_k = ks(δ_k) u_k`; when `|T_k| > μ Fn`,
/// `u_k` is shortened to `μ Fn/ks`. A step without contact (δ ≤ 0) erases the history.
pub fn replay_tangential(
    model: &ContactModel,
    r1: f64,
    r2: f64,
    mu: f64,
    dt: f64,
    def: TangentialDef,
    deltas: &[f64],
    omegas: &[f64],
) -> Result<Vec<f64>, String> {
    if deltas.len() != omegas.len() {
        return Err(format!("replay: {} overlaps but {} spins", deltas.len(), omegas.len()));
    }
    let mut out = Vec::with_capacity(deltas.len());
    let (mut force, mut disp) = (0.0_f64, 0.0_f64);
    for (&d, &w) in deltas.iter().zip(omegas) {
        let cf = closed_form(model, r1, r2, d)?;
        if d <= 0.0 {
            force = 0.0;
            disp = 0.0;
            out.push(0.0);
            continue;
        }
        let du = w * dt * def.arm(r2, d);
        let cap = mu * cf.fn_;
        let t = match def.history {
            History::Force => {
                force += cf.ks * du;
                if force.abs() > cap {
                    force = cap.copysign(force);
                }
                force
            }
            History::Displacement => {
                disp += du;
                let mut t = cf.ks * disp;
                if t.abs() > cap {
                    disp = (cap / cf.ks).copysign(disp);
                    t = cf.ks * disp;
                }
                t
            }
        };
        out.push(t);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use curvdem_kernels::phys::LinearSpring;

    const LS: ContactModel = ContactModel::Ls(LinearSpring { kn: 3e5, ks: 2e5 });

    #[test]
    fn both_histories_agree_at_constant_overlap_before_sliding() {
        let d = vec![1e-6; 50];
        let w = vec![1.0; 50];
        let f = TangentialDef { history: History::Force, arm: Arm::Radius };
        let u = TangentialDef { history: History::Displacement, arm: Arm::Radius };
        let a = replay_tangential(&LS, 1e-3, 1e-3, 0.5, 1e-6, f, &d, &w).unwrap();
        let b = replay_tangential(&LS, 1e-3, 1e-3, 0.5, 1e-6, u, &d, &w).unwrap();
        // 50 steps of 1e-9 m at ks = 2e5: 1e-2 N, below μ Fn = 0.15 N; exact multiples of one
        // increment, so the two sums differ by rounding only.
        let expected = 2e5 * 50.0 * 1e-9;
        assert!((a[49] - expected).abs() < crate::tol::REPLAY_SUM_ABS && (b[49] - expected).abs() < crate::tol::REPLAY_SUM_ABS, "{} {}", a[49], b[49]);
    }

    #[test]
    fn sliding_caps_at_coulomb_limit_and_histories_differ_on_unloading_of_delta() {
        // ramp to sliding, then halve δ at rest: force history keeps μFn(δ/2) (slides), the
        // displacement history scales with ks — equal for LS — so both give μ Fn(δ/2).
        let mut d = vec![1e-6; 2000];
        let mut w = vec![1.0; 2000];
        d.extend(vec![0.5e-6; 10]);
        w.extend(vec![0.0; 10]);
        for h in [History::Force, History::Displacement] {
            let t = replay_tangential(&LS, 1e-3, 1e-3, 0.5, 1e-6, TangentialDef { history: h, arm: Arm::Radius }, &d, &w).unwrap();
            assert_eq!(t[1999], 0.5 * 3e5 * 1e-6);
            assert_eq!(*t.last().unwrap(), 0.5 * 3e5 * 0.5e-6);
        }
    }

    #[test]
    fn separation_erases_history() {
        let d = [1e-6, 1e-6, -1e-9, 1e-6];
        let w = [1.0, 1.0, 1.0, 0.0];
        let t = replay_tangential(&LS, 1e-3, 1e-3, 0.5, 1e-6, TangentialDef { history: History::Force, arm: Arm::Radius }, &d, &w).unwrap();
        assert_eq!(t[2], 0.0);
        assert_eq!(t[3], 0.0);
    }
}

#[cfg(test)]
mod closed_form_tests {
    use super::*;
    use curvdem_kernels::phys::{hertz_mindlin_sphere, ElasticMaterial};

    /// The textbook closed form and the kernel's sphere law agree to round-off over radii
    /// ratios 1–10 and overlaps 1e-9–1e-2 of the radius (measured 5.3e-16), so that the
    /// harness's curvdem rows measure the kernel instead of comparing it with itself.
    #[test]
    fn textbook_closed_form_matches_the_kernel_to_round_off() {
        let mat = ElasticMaterial::QUARTZ;
        let mut worst = 0.0f64;
        for (r1, r2) in [(1e-3, 1e-3), (1e-3, 2.5e-3), (3e-4, 3e-3)] {
            for k in 0..=28 {
                let delta = r1 * 10f64.powf(-9.0 + k as f64 * 0.25);
                let cf = closed_form(&ContactModel::Hm(mat), r1, r2, delta).unwrap();
                let hm = hertz_mindlin_sphere(r1, r2, delta, &mat, &mat).unwrap();
                for (a, b) in [(cf.fn_, hm.fn_), (cf.kn, hm.kn), (cf.ks, hm.ks)] {
                    worst = worst.max(((a - b) / b).abs());
                }
            }
        }
        eprintln!("closed form vs kernel: {worst:e}");
        assert!(worst <= 1e-14, "{worst:e}");
    }
}
