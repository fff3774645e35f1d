//! What a step records (its particle and wall contacts) and what a listed pair carries to
//! the next step (the laws' state, warm start, separation certificate).

use crate::geom::WarmStart;
use crate::law::ContactState;
use crate::linalg::{Quat, Vec3};
use crate::shape::ContactCurvatures;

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

/// A superellipsoid pair's last solved contact, kept by the loop for kinematic reuse
/// ([`crate::geom::SolverSettings::reuse_angle`]): the support points fixed in the bodies,
/// the curvatures the law used, the relative pose of the solve and the rates of
/// [`reuse_rates`]. The normal is the warm start's (`WarmStart::normal_body_i`, body `i`'s
/// frame), which the solve left at the contact normal. `Default` is "nothing to reuse".
#[derive(Clone, Copy, Debug, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactReuse {
    /// `point_i − x_i` of the solve in body `i`'s frame, m.
    pub point_i: Vec3,
    /// `point_j − x_j` of the solve in body `j`'s frame, m.
    pub point_j: Vec3,
    /// `x_j − x_i` of the solve in body `i`'s frame, m.
    pub centre_j: Vec3,
    /// `q_i⁻¹ q_j` of the solve (body `j`'s orientation in `i`'s frame).
    pub turn_j: Quat,
    /// The curvatures of the solve, regularised as the law used them.
    pub curvatures: ContactCurvatures,
    /// The rates of [`reuse_rates`] over the reuse angle: the contact may be reused while
    /// `shift · |u| + turn · Φ ≤ 1` (1/m and 1/rad; `shift` 0: nothing to reuse).
    pub shift: f64,
    /// See `shift`.
    pub turn: f64,
    /// The law's elliptical factors at `curvatures` (`law::PairInteraction::elliptic_factors`;
    /// `None`: LS, or not yet computed). Not serialised: a pure function of `curvatures` and
    /// the law, computed again on the first reuse after a restore, with the same bits.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub factors: Option<crate::phys::HmEllipticFactors>,
}

/// Two kept contacts are equal when their solves are: `factors` is a cache of `curvatures`
/// (a restored world has none until its first reuse, and steps the same bits).
impl PartialEq for ContactReuse {
    fn eq(&self, o: &Self) -> bool {
        let ContactReuse { point_i, point_j, centre_j, turn_j, curvatures, shift, turn, factors: _ } = *self;
        (point_i, point_j, centre_j, turn_j, curvatures, shift, turn) == (o.point_i, o.point_j, o.centre_j, o.turn_j, o.curvatures, o.shift, o.turn)
    }
}

impl ContactReuse {
    /// True when every field holds the bits of the default, "nothing to reuse" (`factors`, a
    /// cache, aside). The step keeps every entry with `shift` 0 so (a restore checks it), and
    /// so tells an entry that holds a contact by `shift > 0` alone.
    pub fn holds_nothing(&self) -> bool { self.bits() == ContactReuse::default().bits() }

    /// The bits of every field but `factors`.
    fn bits(&self) -> [u64; 20] {
        let (c, q) = (&self.curvatures, self.turn_j);
        [self.point_i.x, self.point_i.y, self.point_i.z, self.point_j.x, self.point_j.y, self.point_j.z, self.centre_j.x, self.centre_j.y, self.centre_j.z, q.w, q.x, q.y, q.z, c.rho1_i, c.rho2_i, c.rho1_j, c.rho2_j, c.omega, self.shift, self.turn].map(f64::to_bits)
    }

    /// True when the relative pose `(centre_j, turn_j)` (body `j`'s centre and orientation in
    /// body `i`'s frame now) is within the reuse bound of this solve's: with `u` the translation's
    /// part ⊥ the solve's normal `normal_body_i` (the part along it changes the overlap, not the
    /// normal) and the rotation angle `Φ ≤ 2.001 |Δq|` (`|Δq| = 2 sin(Φ/4)` for the sign with
    /// `q·q' ≥ 0`, `|Δq| ≤ 0.1`), `shift · |u| + turn · Φ ≤ 1`.
    #[inline(always)]
    pub fn holds(&self, centre_j: Vec3, turn_j: Quat, normal_body_i: Vec3) -> bool {
        let (a, b) = (self.turn_j, turn_j);
        let d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
        let s = if d < 0.0 { -1.0 } else { 1.0 };
        let (w, x, y, z) = (b.w * s - a.w, b.x * s - a.x, b.y * s - a.y, b.z * s - a.z);
        let dq2 = w * w + x * x + y * y + z * z;
        let du = centre_j - self.centre_j;
        let u = (du - normal_body_i * normal_body_i.dot(du)).norm();
        self.shift > 0.0 && dq2 <= 0.01 && self.shift * u + self.turn * 2.001 * crate::math::sqrt(dq2) <= 1.0
    }
}

/// The reuse rates of a contact: `(shift, turn)` such that its normal, fixed in body `i`'s
/// frame, stays within `angle` (rad) of the true contact normal to first order while body
/// `j`, seen from body `i`, moves by `u` tangentially (⊥ the normal) and turns by `Φ` with
/// `shift·|u| + turn·Φ ≤ 1`; `None`
/// when no reuse is allowed. `r_j` is body `j`'s bounding radius, `raw` the solve's principal
/// curvatures before regularisation (`ρI ≥ ρII`), `reg` after, `delta` the overlap.
///
/// Why it holds (to first order; everything in body `i`'s frame, where `i` is at rest): the
/// common-normal condition's residual at the old normal is the tangential part of the support
/// points' displacement, and Newton's correction `K⁻¹·residual`, `K = R_i + R_j − δ I`
/// (radius-of-curvature tensors; smallest eigenvalue at least `λ = 1/ρI_i + 1/ρI_j − δ`),
/// bounds the normal's change. The material points of `j` near the contact move tangentially
/// by at most `|u| + r_j Φ` (a move along the normal changes the overlap only), which
/// contributes at most `(|u| + r_j Φ)/λ`; the turn slides `j`'s support
/// point by `R_j Φ`, which contributes at most `‖K⁻¹ R_j‖ Φ ≤ min(R_j/λ, 1 + R_i/λ) Φ`
/// (`K⁻¹ R_j = I − K⁻¹ (R_i − δ I)`), with `R = 1/ρII` the largest radius (of the
/// regularised curvatures: flat points are bounded by the curvature floor). Hence
/// `shift = 1/(λ θ)` and `turn = (r_j/λ + min(R_j/λ, 1 + R_i/λ))/θ`, with θ = 0.999 `angle`
/// for rounding. The reused overlap `n·(p_i − p_j)` from the carried points is then within
/// `(R_i + R_j) angle²/2` of the solved one: δ is stationary in `n`, body `i`'s support value
/// is exact along the carried normal and body `j`'s is second order in `Φ`. Measured against a
/// solve at every step in `kernels/tests/dem_contact_reuse.rs`.
#[inline]
pub fn reuse_rates(angle: f64, r_j: f64, raw: &ContactCurvatures, reg: &ContactCurvatures, delta: f64) -> Option<(f64, f64)> {
    let lambda = 1.0 / raw.rho1_i + 1.0 / raw.rho1_j - delta;
    let (big_i, big_j) = (1.0 / reg.rho2_i, 1.0 / reg.rho2_j);
    let theta = 0.999 * angle;
    let shift = 1.0 / (lambda * theta);
    let turn = (r_j / lambda + (big_j / lambda).min(1.0 + big_i / lambda)) / theta;
    (lambda > 0.0 && shift.is_finite() && shift > 0.0 && turn.is_finite() && turn >= 0.0).then_some((shift, turn))
}
