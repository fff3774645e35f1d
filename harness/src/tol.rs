//! Named tolerances of the cross-code comparisons, each with its reason.

/// Closed-form quantities (Fn, kn, ks at one overlap) evaluated by two codes from the same
/// formula in double precision: a few ulps times the condition of `sqrt(R* δ)` and of the
/// modulus conversion `E = 2G(1+ν)` (each code converts back), well inside 1e-12. The overlap
/// is taken as the code computes it, so the cancellation in `r1 + r2 − d` does not enter.
pub const CLOSED_FORM_REL: f64 = 1e-12;

/// Incremental tangential paths of up to ~10⁴ steps, compared step by step with the replay of
/// the code's documented rule on the code's own overlaps: the rounding of ~N additions of
/// increments of relative size 1/N stays below N·ε ≈ 2e-12 of the peak force; 1e-10 leaves a
/// margin for the codes' different operation order (e.g. LIGGGHTS recomputes the spin from a
/// rotation period, 1e-15 relative).
pub const PATH_REL: f64 = 1e-10;

/// Unit tests of the replay: sums of 50 equal increments of 1e-12 N, whose rounding is below
/// 50 · ε · 1e-2 N ≈ 1e-16 N.
#[cfg(test)]
pub const REPLAY_SUM_ABS: f64 = 1e-15;

/// RK4 references of the impact module (`impact::restitution_reference`,
/// `impact::force_weighted_overlap`) at their default step: the `x^{1/4}` and `x^{3/2}` terms are
/// not smooth at `x = 0`, which limits RK4 to ~h^{1.5}–h² there; measured error ≤ 3e-8 at
/// h = 2e-5 against the exact values (e = input for the unclamped LIGGGHTS damping; the Beta
/// function for the force-weighted overlap). 1e-7 bounds both.
pub const RK4_REFERENCE_ABS: f64 = 1e-7;

/// Case 3 (packing): the relative round-off perturbation of the initial state of curvdem's
/// reruns (every centre coordinate × (1 ± 1e-12), a few thousand ulps): far above the last
/// bit, so that the rerun is a different trajectory from the first step, and far below any
/// physical scale, so that the rerun is the same specimen.
pub const PACKING_ROUNDOFF_REL: f64 = 1e-12;

/// Case 3: the early range of the cross-code comparison, in 1 % bins of εz: the first bin. The
/// round-off rerun's q/p divergence there (quick case: 7.9e-4 HM, 4.7e-4 LS1) is 7 % / 4 % of its
/// plateau over 0–10 % (1.1e-2), which it reaches by εz ≈ 2–3 %: in the first bin round-off
/// does not yet dominate the cross-code difference (YADE 2.4e-3, 3.6e-3).
pub const PACKING_EARLY_BINS: usize = 1;

/// Case 3: the multiple of curvdem's round-off rerun divergence (mean |Δ| over the range's
/// bins) in the cross-code tolerance. Another code from the same state differs from curvdem at
/// least by what a rerun of curvdem with a 1e-12 perturbation does (it rounds differently from
/// the first step); two reruns (two seeds) estimate it, so 2× covers the scatter of that
/// estimate. Measured (quick): YADE Δ / rerun divergence 1.4–1.7 in q/p, 1.0–2.0 in εv,
/// 1.1–1.6 in Z, 1.4 in ⟨fn⟩, 0.7–0.8 in σlat over 0–10 %.
pub const PACKING_ROUNDOFF_MULTIPLE: f64 = 2.0;

/// Case 3: the physical tolerance per code, range and quantity (`packing::spec::QUANTITIES`:
/// q/p, εv, Z, ⟨fn⟩ in N, σlat/σ0), added to the round-off term: the systematic difference the
/// codes' documented definitions leave (`reference/crosscheck/DEFINITIONS.md`, case 3). `early`:
/// the first [`PACKING_EARLY_BINS`] bins, else 0–10 %.
pub fn packing_physical(code: &str, early: bool, k: usize) -> f64 {
    let k = k.min(4);
    match (code, early) {
        ("yade", true) => PACKING_PHYSICAL_YADE_EARLY[k],
        ("yade", false) => PACKING_PHYSICAL_YADE[k],
        (_, true) => PACKING_PHYSICAL_LIGGGHTS_EARLY[k],
        (_, false) => PACKING_PHYSICAL_LIGGGHTS[k],
    }
}

/// YADE over 0–10 %: the same local damping, force history, servo law and wall laws; what is
/// left is the servo's different update (YADE moves a wall by 0.8 of its previous move plus the
/// new one, and divides by its own wall stiffness) and the strain control's. Set to about the
/// measured Δ less the round-off term, so that tol/Δ is 1.6–2.9 (quick: Δ q/p 0.016/0.018, εv
/// 3.6e-4/3.5e-4, Z 0.028/0.031, ⟨fn⟩ 1.4e-3/1.3e-3 N, σlat/σ0 2.7e-3/5.3e-3, HM/LS1); μ × 1.2
/// moved q/p to 0.043–0.048 in an earlier study.
pub const PACKING_PHYSICAL_YADE: [f64; 5] = [0.01, 3e-4, 0.01, 5e-4, 3e-3];

/// YADE in the first 1 % of εz (quick: Δ q/p 2.4e-3/3.6e-3, εv 2.4e-7/1.1e-6, Z 4.4e-3/5.6e-3,
/// ⟨fn⟩ 8.8e-5/9.8e-5 N, σlat/σ0 8.3e-4/1.9e-3, HM/LS1): tol/Δ 1.4–8.
pub const PACKING_PHYSICAL_YADE_EARLY: [f64; 5] = [4e-3, 1e-6, 2e-3, 5e-5, 1.5e-3];

/// LIGGGHTS over 0–10 %: viscous contact damping instead of local damping (rate-dependent: q/p
/// lower by ≈ 0.14–0.18 at 0.05/s), displacement history, and a P servo whose gain uses an
/// estimated wall stiffness (its lateral walls lag further above σ0: +13–15 % HM, +34–38 % LS1
/// against curvdem's +9 %, +22 %). Quick: Δ q/p 0.18/0.14, εv 2.9e-3/2.7e-3, Z 0.047/0.043,
/// ⟨fn⟩ 4.7e-3/3.8e-3 N, σlat/σ0 0.045/0.136; tol/Δ 1.3–4.6.
pub const PACKING_PHYSICAL_LIGGGHTS: [f64; 5] = [0.2, 4e-3, 0.03, 5e-3, 0.2];

/// LIGGGHTS in the first 1 % (quick: Δ q/p 0.13/0.10, εv 1.1e-4/1.6e-4, Z 0.017/0.032,
/// ⟨fn⟩ 3.0e-3/2.9e-3 N, σlat/σ0 0.037/0.109): tol/Δ 1.5–5.4.
pub const PACKING_PHYSICAL_LIGGGHTS_EARLY: [f64; 5] = [0.2, 3e-4, 0.05, 5e-3, 0.2];

/// Case 3: every wall stress at the end of the isotropic servo phase within this fraction of
/// σ0. Each code's own servo keeps the stress of a quasi-static packing within ~1 % (wall-force
/// fluctuations of a few hundred particles); 2 % leaves room for the coarser quick case.
pub const PACKING_ISO_STRESS_REL: f64 = 0.02;


// Case 6 (curved chain): curvdem's chain as the step runs it (the contact solver's own
// curvature tensors, `geom::contact_and_curvatures`) against the mpmath references, per group
// of pairs in the order of `cases::curved::spec::Group::ALL`: [unit (size 1 m, η 1–3,
// ε 0.3–1.9), ellipsoids, near-circular, superellipsoids (paper range, grain size)]. Each bound
// is 3–5× the largest error measured over the group's pairs (`curvdem crosscheck --case
// curved`, per pair in `curved/chain_errors.csv`). The wrong variants it is set against: the
// paper's approximations move kn by 1.1e-5–1.5e-5 in every group, the as-printed Antoine fit by
// 1.1e-4–4.5e-3 (ellipsoids, superellipsoids, unit; 1.4e-7 in the near-circular group), the curvature at the other body's point by
// 4e-3–0.12 in kn and 9e-3–2.8 in ρ.

/// Case 6: δ against the 40-digit polish, relative to the smaller semi-axis. Measured
/// 1.4e-15, 4.3e-16, 1.0e-15, 6.6e-16: round-off of `δ = n·(p_i − p_j)` at bodies a few sizes
/// from the origin.
pub const CHAIN_DELTA_REL: [f64; 4] = [5e-15, 2e-15, 3e-15, 2e-15];
/// Case 6: the contact normal, rad. Measured 9.2e-10, 4.1e-10, 2.5e-11, 1.6e-10: the solver
/// stops at a predicted correction of 1e-9 rad.
pub const CHAIN_NORMAL_ABS: [f64; 4] = [3e-9, 2e-9, 1e-10, 5e-10];
/// Case 6: surface points, relative to the smaller semi-axis. Measured 1.4e-8, 4.6e-10,
/// 2.4e-11, 2.4e-10: the normal error times the radius of curvature (up to 1e3 sizes on the
/// flat faces of the unit set's ε = 0.3 bodies).
pub const CHAIN_POINT_REL: [f64; 4] = [5e-8, 2e-9, 1e-10, 8e-10];
/// Case 6: principal curvatures of both bodies, relative. Measured 2.1e-5, 1.9e-7, 2.1e-7,
/// 1.3e-6: the solver's tensors are those of its last evaluation, at a normal up to ~1e-9 rad
/// (unit set: more) from the converged one, where ρ moves by `|dρ/dn|` times that; largest near
/// the edges of blocky bodies (the step's documented bound, `SOLVER_CURVATURE_REL`, is 1e-3).
pub const CHAIN_RHO_REL: [f64; 4] = [6e-5, 6e-7, 6e-7, 4e-6];
/// Case 6: ω, rad. Measured 1.8e-6, 3.5e-7, 2.8e-6, 1.5e-6: the principal directions from the
/// same tensors; near-spherical bodies (ρI − ρII ≈ 1e-3 ρI) turn them by Δρ/(ρI − ρII).
pub const CHAIN_OMEGA_ABS: [f64; 4] = [5e-6, 1e-6, 8e-6, 5e-6];
/// Case 6: kn, ks, Fn and the tangential force over its displacement, relative. Measured
/// 1.7e-6, 4.3e-8, 9.0e-8, 2.5e-7 (the four agree to two digits: Fn = 2 kn δ/3 and Ft = ks du
/// add round-off only): the curvature errors, damped by the kernel (∝ (A + B)^(−1/2) and
/// through α); the kernel itself is at round-off.
pub const CHAIN_STIFFNESS_REL: [f64; 4] = [5e-6, 2e-7, 3e-7, 8e-7];
