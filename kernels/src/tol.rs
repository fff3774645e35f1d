//! Named tolerances. Every comparison threshold in the crate lives here with its reason;
//! modules may add their own constants here (one place to review the accuracy budget).

/// Relative accuracy target of `Method::Accurate` special functions (elliptic integrals,
/// ellipse ratio): a few ulps of f64 (2.2e-16) times the condition number of the formulas.
pub const ACCURATE_SPECIAL_REL: f64 = 1e-14;
