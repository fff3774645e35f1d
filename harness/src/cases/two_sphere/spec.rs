//! Case 1, the description: two spheres, the contact model, the normal sweep and the tangential
//! path; one description generates the YADE script, the LIGGGHTS deck, the curvdem run and the
//! reference.
//!
//! Geometry convention of the two-sphere cases: sphere 1 (radius `r1`) starts at the origin and
//! can translate along +x (the contact normal); sphere 2 (radius `r2`) sits at
//! `x = r1 + r2 − delta0` and can spin about +z, which slides its surface past sphere 1 along −y
//! at the contact while the contact normal stays exactly along x. The reported tangential force
//! is the y component of the force on sphere 2.

use crate::error::{Error, Result};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;

/// One stage of a kinematic path: `steps` steps with sphere 1 moving at `v1` (m/s, +x increases
/// the overlap) and sphere 2 spinning at `omega2` (rad/s about +z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// Number of time steps.
    pub steps: usize,
    /// Normal velocity of sphere 1, m/s.
    pub v1: f64,
    /// Spin of sphere 2 about z, rad/s.
    pub omega2: f64,
}

/// Two spheres driven along a kinematic path (tangential ramp, hold, load–unload–reload).
#[derive(Clone, Debug, PartialEq)]
pub struct PathCase {
    /// Case name (file stem).
    pub name: String,
    /// Contact model.
    pub model: ContactLaw,
    /// Radius of sphere 1, m.
    pub r1: f64,
    /// Radius of sphere 2, m.
    pub r2: f64,
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Time step, s.
    pub dt: f64,
    /// Initial overlap, m.
    pub delta0: f64,
    /// The path.
    pub stages: Vec<Stage>,
}

/// Independent pairs at fixed overlaps, stepped once with a small spin of sphere 2 so that the
/// tangential force measures the tangential stiffness.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepCase {
    /// Case name (file stem).
    pub name: String,
    /// Contact model.
    pub model: ContactLaw,
    /// Radius of sphere 1, m.
    pub r1: f64,
    /// Radius of sphere 2, m.
    pub r2: f64,
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Time step, s.
    pub dt: f64,
    /// Overlaps, m (one pair each).
    pub deltas: Vec<f64>,
    /// Tangential displacement of the single step as a fraction of the overlap (keeps the
    /// contact far from sliding).
    pub spin_fraction: f64,
}

impl SweepCase {
    /// The spin of sphere 2 in pair `i`: a tangential displacement `spin_fraction · δ` in one step
    /// at the lever arm `r2`.
    pub fn omega(&self, i: usize) -> f64 {
        self.spin_fraction * self.deltas[i] / (self.dt * self.r2)
    }
    /// Pair spacing along y, m (well beyond contact and neighbour skin).
    pub fn spacing(&self) -> f64 {
        4.0 * (self.r1 + self.r2)
    }
}

/// Log-spaced overlaps from `lo` to `hi` (inclusive), `n >= 2` points.
pub fn log_space(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..n).map(|i| (a + (b - a) * i as f64 / (n - 1) as f64).exp()).collect()
}

/// Radii of the cases (unequal, so that R* = r1 r2/(r1 + r2) is exercised): 0.4 and 0.6 mm,
/// inside the paper's 0.60–0.85 mm diameter grading scaled to a unit ratio of 1.5.
pub const R1: f64 = 0.4e-3;
/// See [`R1`].
pub const R2: f64 = 0.6e-3;
/// Friction coefficient of the two-sphere cases (the paper's interparticle μ = 0.5).
pub const MU: f64 = 0.5;

/// The normal sweep δ = 1e-8 … 1e-5 m for a model.
pub fn normal_sweep(model: ContactLaw, n: usize) -> SweepCase {
    SweepCase {
        name: format!("sweep_{}", model.family()),
        model,
        r1: R1,
        r2: R2,
        mu: MU,
        dt: 1e-7,
        deltas: log_space(1e-8, 1e-5, n),
        spin_fraction: 1e-3,
    }
}

/// The tangential path at δ0 = 1e-6 m: ramp up to sliding, hold the tangential state while δ
/// goes up to 2 δ0 and down to δ0/2 and back, then unload (reverse spin) and reload.
pub fn tangential_path(model: ContactLaw, steps_per_stage: usize) -> PathCase {
    let dt = 1e-7;
    let delta0 = 1e-6;
    let n = steps_per_stage;
    // Ramp: the slip displacement of a Mindlin contact is of order μ Fn/ks ≈ 0.4 δ0; spread
    // 0.8 δ0 over one stage so that sliding starts about half way.
    let omega = 0.8 * delta0 / (n as f64 * dt * R2);
    let vn = delta0 / (n as f64 * dt);
    let stages = vec![
        Stage { steps: n, v1: 0.0, omega2: omega },          // ramp to sliding
        Stage { steps: n / 4, v1: 0.0, omega2: -omega },     // partial unload to about μFn/2
        Stage { steps: n, v1: vn, omega2: 0.0 },             // hold, δ up to 2 δ0
        Stage { steps: 3 * n / 2, v1: -vn, omega2: 0.0 },    // hold, δ down to δ0/2
        Stage { steps: n / 2, v1: vn, omega2: 0.0 },         // hold, δ back to δ0
        Stage { steps: 2 * n, v1: 0.0, omega2: -omega },     // unload through zero to reverse sliding
        Stage { steps: 2 * n, v1: 0.0, omega2: omega },      // reload
    ];
    PathCase { name: format!("path_{}", model.family()), model, r1: R1, r2: R2, mu: MU, dt, delta0, stages }
}

// The reference side of the two-sphere cases: the closed-form Hertz–Mindlin force and
// stiffness written out here from the textbook formulas (not taken from the curvdem kernels,
// whose sphere law is one of the things compared with them), and the tangential history rules
// each code documents, replayed step by step on the overlaps the code itself reports.
//
// The replay needs only the per-step overlap `δ_k` and the spin `ω_k` of the stage; the
// tangential increment of a step is `ω_k dt · arm`, where the lever arm is the definition of
// the code (see `reference/crosscheck/DEFINITIONS.md`).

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
pub fn closed_form(model: &ContactLaw, r1: f64, r2: f64, delta: f64) -> Result<ClosedForm> {
    if delta <= 0.0 {
        return Ok(ClosedForm { fn_: 0.0, kn: 0.0, ks: 0.0 });
    }
    match *model {
        ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => {
            let mat = &ElasticMaterial { shear_modulus, poisson };
            if !(r1 > 0.0 && r2 > 0.0 && mat.shear_modulus > 0.0 && (0.0..=0.5).contains(&mat.poisson)) {
                return Err(Error::input("closed form", format!("radii {r1}, {r2} and G = {}, ν = {} out of range", mat.shear_modulus, mat.poisson)));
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
        ContactLaw::LinearSpring(ls) => Ok(ClosedForm { fn_: ls.normal_force(delta), kn: ls.kn, ks: ls.ks }),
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
    model: &ContactLaw,
    r1: f64,
    r2: f64,
    mu: f64,
    dt: f64,
    def: TangentialDef,
    deltas: &[f64],
    omegas: &[f64],
) -> Result<Vec<f64>> {
    if deltas.len() != omegas.len() {
        return Err(Error::input("replay", format!("{} overlaps but {} spins", deltas.len(), omegas.len())));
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

    const LS: ContactLaw = ContactLaw::LinearSpring(LinearSpring { kn: 3e5, ks: 2e5 });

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
                let cf = closed_form(&ContactLaw::hertz_mindlin(mat), r1, r2, delta).unwrap();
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

