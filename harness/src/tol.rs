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
