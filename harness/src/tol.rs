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

/// Case 3 (packing): the cross-code difference of a loading curve (mean |Δ| over the εz grid,
/// same initial state in both codes) may reach this multiple of the spread between
/// statistically identical specimens (different seeds, measured in curvdem on the same case).
/// Reason: two codes started from the same state decorrelate within a few per cent of strain
/// (the packing is chaotic and the codes round differently, use different servos and, in
/// LIGGGHTS, viscous instead of local damping), so a code that agrees in distribution differs
/// from curvdem by about the specimen spread itself; the spread is estimated from three pairs
/// of specimens, whose mean scatters by tens of per cent, and the factor 2 covers that scatter.
/// A systematic difference (stiffness, friction, wall law or strain definition wrong) larger
/// than twice the natural scatter fails.
pub const PACKING_SPREAD_MULTIPLE: f64 = 2.0;

/// Case 3: every wall stress at the end of the isotropic servo phase within this fraction of
/// σ0. Each code's own servo keeps the stress of a quasi-static packing within ~1 % (wall-force
/// fluctuations of a few hundred particles); 2 % leaves room for the coarser quick case.
pub const PACKING_ISO_STRESS_REL: f64 = 0.02;
