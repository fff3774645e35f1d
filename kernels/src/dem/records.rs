//! What a step records (its particle and wall contacts) and what a listed pair carries to
//! the next step (the laws' state, warm start, separation certificate).

use crate::geom::WarmStart;
use crate::law::ContactState;
use crate::linalg::Vec3;

/// One active particle–particle contact, as recorded by the last step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactRecord {
    /// Body `i` (`i < j`).
    pub i: u32,
    /// Body `j`.
    pub j: u32,
    /// Overlap δ, m.
    pub delta: f64,
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Contact point, world frame.
    pub point: Vec3,
    /// Branch vector `x_j − x_i` at the positions the contact was detected at, m.
    #[cfg_attr(feature = "serde", serde(default))]
    pub branch: Vec3,
    /// Normal force magnitude (elastic part `Kn δ`), N.
    pub fn_: f64,
    /// Tangential force on `j`, N.
    pub fs: Vec3,
    /// Normal secant stiffness `Kn`, N/m.
    pub kn_secant: f64,
    /// Tangential stiffness `ks`, N/m.
    pub ks: f64,
    /// Sliding (`|Fs| = μ Fn`).
    pub sliding: bool,
}

impl ContactRecord {
    /// Total contact force on `j` (elastic normal plus tangential), N.
    #[inline]
    pub fn force(&self) -> Vec3 { self.normal * self.fn_ + self.fs }
}

/// One particle–wall contact, as recorded by the last step: the force the step applied, so that
/// the snapshots, stresses and criteria of the laboratory read the step's own wall forces.
/// Per wall, the `fn_` of its records summed in particle order is the wall's `force`, bit for
/// bit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WallContactRecord {
    /// The particle.
    pub particle: u32,
    /// The wall (0 x-min … 5 z-max); the force's normal is the wall's inward normal.
    pub wall: u8,
    /// Overlap δ, m.
    pub delta: f64,
    /// Where the force acts, world frame: the contact point on the plane (Hertz–Mindlin wall),
    /// midway through the overlap (linear wall).
    pub point: Vec3,
    /// Normal force the step applied (elastic plus any viscous part), N, along the wall's
    /// inward normal.
    pub fn_: f64,
    /// Its elastic part `Kn δ`, N.
    pub fn_elastic: f64,
    /// Tangential force on the particle, N (zero for a frictionless wall).
    pub fs: Vec3,
    /// Normal secant stiffness `Kn`, N/m.
    pub kn_secant: f64,
    /// Tangential stiffness `ks`, N/m (0 for the linear wall).
    pub ks: f64,
    /// Sliding (`|Fs| = μ Fn`).
    pub sliding: bool,
}

/// What a listed pair carries from step to step: the contact laws' state, the contact
/// solver's warm start and its separation certificate.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PairState {
    /// The laws' state ([`ContactState`]: tangential history, ...), owned by [`crate::law`];
    /// its fields are this record's in the serialised form.
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub law: ContactState,
    /// Warm start of the iterative contact detection (superellipsoids).
    pub warm: WarmStart,
    /// The pair is apart while `motion[i] + motion[j]` stays below this (m; 0: no
    /// certificate). See [`separation_certificate`].
    #[cfg_attr(feature = "serde", serde(default))]
    pub clear_until: f64,
}

/// The separation certificate of a non-spherical pair that a solve found apart by `gap` when
/// the two particles' motion totals summed to `moved` (see `World::motion`): the pair stays
/// apart while the sum stays below the returned value, so its contact solve can be skipped.
///
/// Why it holds: `g(n) = h_i(n) + h_j(−n)` along the separating direction changes under rigid
/// motions by at most the largest displacement of a point of either body, and a body's points
/// move by at most `|Δx| + 2 r |Δq|` per step (`r` the bounding radius; a rotation by θ moves
/// a point at distance ≤ r by the chord `2r sin(θ/2) ≤ 4r sin(θ/4) = 2r |Δq|` for the sign
/// of `Δq` with `q·q' ≥ 0`), which is what `motion` accumulates. A thousandth of the gap and
/// 1e-9 of `moved` are kept back for the rounding of the accumulated sums. Returns 0 (no
/// certificate) for a gap too small to outlast that margin.
///
/// Measured on the 1000-grain superellipsoid bench packing (HM, 20 steps under callgrind,
/// `examples/dem_profile.rs`): contact solves 58 460 → 35 971 for the same 32 853 contacts
/// (solves of separated pairs 25 607 → 3 118), and 300 steps 20 % faster (HM) and 30 % (LS).
/// Tested on spinning grains in `kernels/tests/dem_separation_certificate.rs`.
#[inline]
pub fn separation_certificate(gap: f64, moved: f64) -> f64 {
    let until = moved + 0.999 * gap - 1e-9 * moved;
    if gap > 0.0 && until > moved { until } else { 0.0 }
}
