//! Named tolerances. Every comparison threshold in the crate lives here with its reason;
//! modules may add their own constants here (one place to review the accuracy budget).

/// Relative accuracy target of `Method::Accurate` special functions (elliptic integrals,
/// ellipse ratio): a few ulps of f64 (2.2e-16) times the condition number of the formulas.
pub const ACCURATE_SPECIAL_REL: f64 = 1e-14;

/// DEM watchdog: default largest overlap as a fraction of the smaller particle size. The
/// paper's specimens at 100 kPa have δ/r ≈ 1e-3 (HM) to 1e-2 (LS2); 5 % is far beyond any
/// quasi-static state and well below where the contact laws lose meaning.
pub const DEM_MAX_OVERLAP_FRACTION: f64 = 0.05;

/// DEM watchdog: default factor by which the mechanical energy may exceed the energy budget
/// (initial energy + work of walls and gravity) before the run is called a blow-up. Leapfrog's
/// energy error at a stable step is a few percent at most; an instability grows geometrically.
pub const DEM_ENERGY_BLOWUP_FACTOR: f64 = 10.0;

/// HM critical-step estimate: the reference overlap (fraction of the smaller size) at which the
/// HM tangent stiffness is evaluated before contacts exist. 1 % exceeds the overlaps of the
/// paper's packings (≈ 0.1 % at 100 kPa).
pub const DEM_HM_REFERENCE_OVERLAP: f64 = 0.01;
