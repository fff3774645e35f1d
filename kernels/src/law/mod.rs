//! Contact laws: the model value ([`ContactLaw`], [`WallLaw`]), normal force, tangential
//! history, Coulomb slip, rolling resistance ([`RollingResistance`]), damping, and their
//! composition into one [`Interaction`] that the loop hands every contact to.
//!
//! The third layer of a contact, after geometry ([`crate::geom`]: overlap, normal, point) and
//! stiffness ([`crate::phys`]: `Kn`, `kn`, `ks`). A law chooses the stiffness kernel, turns
//! stiffness into forces and moments and updates the contact's state; it knows nothing about
//! particles, neighbour lists or integration.
//!
//! Sign convention: the contact normal `n` points from body `i` to body `j`; the forces
//! returned are those acting on `j` (those on `i` are their negatives). Against a wall the
//! wall is body `i`: `n` points from the wall into the particle.
//!
//! **The seam.** Per contact the loop builds the geometry ([`PairGeometry`], [`WallGeometry`])
//! and the kinematics ([`PairKinematics`], [`WallKinematics`]), and calls
//! [`PairInteraction::evaluate`] or [`WallInteraction::evaluate`] with the contact's
//! [`ContactState`] (what it carries between steps, stored once per listed pair in
//! `dem::PairState` and per particle–wall slot in [`WallStates`]); it gets back a
//! [`ContactForce`] (force, moment, stiffness, elastic energy) and accumulates it. It never
//! names a law or a field of the state.
//!
//! **Adding a law** (say a cohesive or a twisting term): its formula and its choice enum in a
//! file of its own (as [`rolling`]); here its module line, its choice in [`Interaction`] (with
//! its check in [`Interaction::validate`]), its state in [`ContactState`] (with a column in
//! [`WallStates`] if walls keep it), its terms in the two `evaluate` functions (and in the
//! two `max_stiffness` if it stiffens a contact beyond `kn`, `ks`); and the field of
//! `dem::Params` that holds the choice, passed on by `Params::interaction`. Three files
//! outside the tests.

pub mod contact_law;
pub mod damping;
pub mod rolling;
pub mod tangential;
pub mod wall_law;

pub use damping::{local_damping, local_damping_vec, viscous_normal_coefficient};
pub use contact_law::{contact_force, normal_force, ContactLaw, ContactStiffness, NormalDamping, PairLaw, SpringForce, Tangential};
pub use wall_law::{WallLaw, WallPairLaw};
pub use rolling::{rolling_energy, rolling_epsd2_update, rolling_stiffness, RollingResistance};
pub use tangential::{tangential_update, tangential_update_checked, ContactHistory, TangentialHistory};

use alloc::vec::Vec;

use crate::error::Error;
use crate::linalg::Vec3;
use crate::phys::hertz_mindlin_elliptic::ContactCurvatures;

/// What one contact carries from step to step: every law's per-contact state. A contact that
/// opens returns to the default (all zero).
///
/// Serialised as `{"hist": .., "rolling": ..}`, `rolling` left out while it is `+0` (so that
/// records without rolling resistance read and write as before it existed).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactState {
    /// Tangential history and sliding flag ([`tangential`]).
    pub hist: ContactHistory,
    /// Rolling-resistance torque on `j` (on the particle against a wall), N m ([`rolling`];
    /// zero without it).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "is_positive_zero"))]
    pub rolling: Vec3,
}

impl ContactState {
    /// True when every stored component is finite.
    pub fn is_finite(&self) -> bool { self.hist.h.is_finite() && self.rolling.is_finite() }
}

/// True when every component is `+0.0` (the bits of [`Vec3::ZERO`]): such a field is left out
/// of records and reads back as the same bits.
#[cfg(feature = "serde")]
fn is_positive_zero(v: &Vec3) -> bool { [v.x, v.y, v.z].iter().all(|c| c.to_bits() == 0) }

/// The per-slot [`ContactState`]s of the particle–wall contacts, particle `i` against wall `k`
/// at slot `6 i + k`, stored by part: each part only while the wall law keeps it (the
/// tangential history with friction, the rolling torque with rolling resistance at a
/// Hertz–Mindlin wall), and empty otherwise.
///
/// Serialised as the two fields of the world's records before the state was the law's,
/// `wall_hist` (always written) and `wall_rolling` (left out while empty).
#[derive(Clone, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WallStates {
    #[cfg_attr(feature = "serde", serde(rename = "wall_hist", default))]
    hist: Vec<ContactHistory>,
    #[cfg_attr(feature = "serde", serde(rename = "wall_rolling", default, skip_serializing_if = "Vec::is_empty"))]
    rolling: Vec<Vec3>,
}

impl WallStates {
    /// Tangential histories by slot (sliding flag included); empty unless the wall law has
    /// friction > 0.
    pub fn histories(&self) -> &[ContactHistory] { &self.hist }

    /// Rolling-resistance torques on the particles by slot, N m; empty unless rolling
    /// resistance is on with a Hertz–Mindlin wall.
    pub fn rolling_torques(&self) -> &[Vec3] { &self.rolling }

    /// Starts a step of `slots` contacts under `law`: the parts the law keeps are copied from
    /// `previous` (new slots at the default), the others emptied.
    pub fn begin(&mut self, previous: &WallStates, slots: usize, law: &WallInteraction) {
        self.hist.clear();
        if law.friction > 0.0 {
            self.hist.extend_from_slice(&previous.hist);
            self.hist.resize(slots, ContactHistory::default());
        }
        self.rolling.clear();
        if law.rolling.is_some() {
            self.rolling.extend_from_slice(&previous.rolling);
            self.rolling.resize(slots, Vec3::ZERO);
        }
    }

    /// Starts a step of `slots` contacts under `law` whose states are read from the previous
    /// step's with [`WallStates::carried`]: the parts the law keeps sized to `slots` at the
    /// default, the others emptied. Only the slots then [`WallStates::set`] differ from the
    /// default, so a step writes its contacts only (not `slots` entries twice, as
    /// [`WallStates::begin`] and a `set` per slot do), with the same result.
    pub fn begin_fresh(&mut self, slots: usize, law: &WallInteraction) {
        self.hist.clear();
        if law.friction > 0.0 {
            self.hist.resize(slots, ContactHistory::default());
        }
        self.rolling.clear();
        if law.rolling.is_some() {
            self.rolling.resize(slots, Vec3::ZERO);
        }
    }

    /// The state slot `k` of a step begun by [`WallStates::begin_fresh`] carries over from
    /// `previous`: the parts this step keeps from `previous` (the default where `previous`
    /// has no entry), the others at the default; what [`WallStates::begin`] then
    /// [`WallStates::get`] return.
    #[inline]
    pub fn carried(&self, previous: &WallStates, k: usize) -> ContactState {
        let hist = if self.hist.is_empty() { ContactHistory::default() } else { previous.hist.get(k).copied().unwrap_or_default() };
        let rolling = if self.rolling.is_empty() { Vec3::ZERO } else { previous.rolling.get(k).copied().unwrap_or(Vec3::ZERO) };
        ContactState { hist, rolling }
    }

    /// The state of slot `k` (its parts not kept at the default).
    #[inline]
    pub fn get(&self, k: usize) -> ContactState {
        ContactState { hist: self.hist.get(k).copied().unwrap_or_default(), rolling: self.rolling.get(k).copied().unwrap_or(Vec3::ZERO) }
    }

    /// Stores the state of slot `k` (its parts not kept are dropped).
    #[inline]
    pub fn set(&mut self, k: usize, s: ContactState) {
        if let Some(h) = self.hist.get_mut(k) {
            *h = s.hist;
        }
        if let Some(m) = self.rolling.get_mut(k) {
            *m = s.rolling;
        }
    }

    /// Checks restored states against `slots` contacts: each part empty or one entry per
    /// slot, every component finite. The error names the part's field (`wall_hist`,
    /// `wall_rolling`) and the slot.
    pub fn validate(&self, slots: usize) -> Result<(), (&'static str, Option<usize>, Error)> {
        if !(self.hist.is_empty() || self.hist.len() == slots) {
            return Err(("wall_hist", None, Error::invalid("length", self.hist.len() as f64, "0 or 6 entries per particle")));
        }
        if let Some(k) = self.hist.iter().position(|h| !h.h.is_finite()) {
            return Err(("wall_hist", Some(k), Error::invalid("wall_hist", f64::NAN, "finite components")));
        }
        if !(self.rolling.is_empty() || self.rolling.len() == slots) {
            return Err(("wall_rolling", None, Error::invalid("length", self.rolling.len() as f64, "0 or 6 entries per particle")));
        }
        if let Some(k) = self.rolling.iter().position(|m| !m.is_finite()) {
            return Err(("wall_rolling", Some(k), Error::invalid("wall_rolling", f64::NAN, "finite components")));
        }
        Ok(())
    }
}

/// Every law choice of the contacts: the value the loop evaluates its contacts with (built
/// from `dem::Params` by `Params::interaction`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interaction {
    /// The particle–particle stiffness model (and its kernels' method).
    pub model: ContactLaw,
    /// Interparticle friction coefficient μ, in [0, inf).
    pub friction: f64,
    /// Viscous normal damping ratio β of particle pairs, in [0, 1).
    pub normal_damping: f64,
    /// Viscous normal damping ratio of the particle–wall contacts, in [0, 1) (`None`: β).
    pub wall_normal_damping: Option<f64>,
    /// What the tangential histories store.
    pub history: TangentialHistory,
    /// The particle–wall law.
    pub wall: WallLaw,
    /// Rolling resistance of particle pairs and Hertz–Mindlin walls.
    pub rolling: RollingResistance,
}

impl Interaction {
    /// Checks every choice; the error names the field (`kn`, `ks`, `G`, `nu`, `friction`,
    /// `normal_damping`, `wall_normal_damping`, `wall.*`, `rolling.coefficient`) and its range.
    pub fn validate(&self) -> Result<(), Error> {
        self.model.validate()?;
        if !(self.friction >= 0.0 && self.friction.is_finite()) {
            return Err(Error::invalid("friction", self.friction, "0 <= friction < inf"));
        }
        if !(self.normal_damping >= 0.0 && self.normal_damping < 1.0) {
            return Err(Error::invalid("normal_damping", self.normal_damping, "0 <= normal_damping < 1"));
        }
        if let Some(b) = self.wall_normal_damping {
            if !(b >= 0.0 && b < 1.0) {
                return Err(Error::invalid("wall_normal_damping", b, "0 <= wall_normal_damping < 1"));
            }
        }
        self.wall.validate(&self.model)?;
        self.rolling.validate()
    }

    /// The particle–particle law with its constants evaluated (once per step).
    pub fn pairs(&self) -> PairInteraction {
        PairInteraction { law: self.model.prepare(), friction: self.friction, beta: self.normal_damping, history: self.history, rolling: self.rolling.coefficient() }
    }

    /// The particle–wall law with its constants evaluated (once per step).
    pub fn walls(&self) -> WallInteraction {
        let law = self.wall.prepare(&self.model);
        // the linear wall has no tangential stiffness, hence no rolling stiffness
        let rolling = self.rolling.coefficient().filter(|_| matches!(law, WallPairLaw::HertzMindlin { .. }));
        WallInteraction { law, friction: law.friction(), beta: self.wall_normal_damping.unwrap_or(self.normal_damping), history: self.history, rolling }
    }
}

/// The result of one contact for the loop to accumulate.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ContactForce {
    /// Elastic normal force `Fn = Kn δ` (eq. 1a), N.
    pub fn_elastic: f64,
    /// Normal force applied: elastic minus viscous, N.
    pub fn_total: f64,
    /// Tangential force, N (zero without friction against a wall).
    pub fs: Vec3,
    /// The total force on `j` (on the particle against a wall), N.
    pub force: Vec3,
    /// The contact's own moment on `j` (on the particle), besides the moment of `force` about
    /// its centre, N m (zero when no law applies one).
    pub torque: Vec3,
    /// The contact's stiffness at its overlap.
    pub stiffness: ContactStiffness,
    /// Elastic energy stored in the contact's springs, J: the terms in the order the loop
    /// sums them (0 for a spring the law does not have).
    pub energy: [f64; 3],
    /// The contact slides (`|Fs| = μ Fn`).
    pub sliding: bool,
}

/// The geometry of a particle–particle contact that the law reads.
#[derive(Clone, Copy, Debug)]
pub struct PairGeometry {
    /// Overlap δ ≥ 0, m.
    pub delta: f64,
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Effective radius `Ri Rj/(Ri + Rj)` of the (bounding) radii, m.
    pub r_eff: f64,
    /// Principal curvatures at a curved contact (`None`: two spheres, closed form on `r_eff`).
    pub curvatures: Option<ContactCurvatures>,
    /// The law's elliptical factors at these `curvatures` when known
    /// ([`PairInteraction::elliptic_factors`]: a kept contact's, whose curvatures stay as
    /// solved); `None` computes them. Used in place of `curvatures` when given.
    pub factors: Option<crate::phys::HmEllipticFactors>,
}

/// The motion of a particle–particle contact.
#[derive(Clone, Copy, Debug)]
pub struct PairKinematics {
    /// Velocity of `j`'s material point relative to `i`'s at the contact point, m/s.
    pub v_rel: Vec3,
    /// Relative angular velocity `ω_j − ω_i`, rad/s.
    pub omega_rel: Vec3,
    /// Mass of `i`, kg.
    pub mass_i: f64,
    /// Mass of `j`, kg.
    pub mass_j: f64,
    /// The time step, s.
    pub dt: f64,
}

/// [`Interaction`]'s particle–particle law, prepared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairInteraction {
    law: PairLaw,
    friction: f64,
    beta: f64,
    history: TangentialHistory,
    rolling: Option<f64>,
}

impl PairInteraction {
    /// True when a curved contact's stiffness needs its principal curvatures.
    #[inline]
    pub fn needs_curvatures(&self) -> bool { self.law.needs_curvatures() }

    /// The elliptical stiffness's overlap-independent factors at `curv`, for
    /// [`PairGeometry::factors`] (HM; `None` for LS).
    #[inline]
    pub fn elliptic_factors(&self, curv: &ContactCurvatures) -> Option<crate::phys::HmEllipticFactors> { self.law.elliptic_factors(curv) }

    /// The stiffest particle–particle contact the critical time step must resolve, N/m, as
    /// the running maximum from `kmax`: LS `max(kn, ks)`; HM the `kn`, `ks` of a contact
    /// between the largest and the smallest of the particle `sizes` at an overlap of
    /// `DEM_HM_REFERENCE_OVERLAP` times the smaller, and the tangent stiffnesses `1.5 Kn`,
    /// `ks` of the current `contacts` (`(Kn, ks)` pairs).
    pub fn max_stiffness(&self, kmax: f64, sizes: &[f64], contacts: impl Iterator<Item = (f64, f64)>) -> f64 {
        let mut kmax = kmax;
        match self.law {
            PairLaw::LinearSpring { .. } => kmax = kmax.max(self.law.max_tangent_at(0.0)),
            PairLaw::HertzMindlin { .. } => {
                let rmax = sizes.iter().cloned().fold(0.0, f64::max);
                let rmin = sizes.iter().cloned().fold(f64::INFINITY, f64::min);
                if rmin.is_finite() {
                    let a = crate::math::sqrt(0.5 * rmax * crate::tol::DEM_HM_REFERENCE_OVERLAP * rmin);
                    kmax = kmax.max(self.law.max_tangent_at(a));
                }
                for (kn_secant, ks) in contacts {
                    kmax = kmax.max(1.5 * kn_secant).max(ks);
                }
            }
        }
        kmax
    }

    /// One contact over one step: stiffness (eq. 3–4 or 13–25, or LS), normal force with
    /// viscous damping and tangential force with history and Coulomb slip
    /// ([`contact_force`]), EPSD2 rolling torque ([`rolling`]); updates `state`.
    #[inline(always)]
    pub fn evaluate(&self, g: &PairGeometry, k: &PairKinematics, state: &mut ContactState) -> ContactForce {
        let stiffness = match (&g.curvatures, &g.factors) {
            (_, Some(f)) => self.law.curved_from_factors(f, g.delta),
            (None, None) => self.law.spheres(g.r_eff, g.delta),
            (Some(curv), None) => self.law.curved(curv, g.delta),
        };
        let nrm = g.normal;
        let vn = nrm.dot(k.v_rel);
        let vt = k.v_rel - nrm * vn;
        let damping = NormalDamping { beta: self.beta, m_eff: || k.mass_i * k.mass_j / (k.mass_i + k.mass_j) };
        let tangential = Tangential { rule: self.history, friction: self.friction, history: &mut state.hist };
        let sf = contact_force(&stiffness, g.delta, nrm, vn, vt * k.dt, damping, Some(tangential));
        let force = nrm * sf.fn_total + sf.fs;
        let (torque, rolling_energy_j) = match self.rolling {
            Some(mu_r) => {
                let kr = rolling_stiffness(stiffness.ks, g.r_eff);
                let m = rolling_epsd2_update(&mut state.rolling, nrm, k.omega_rel, k.dt, kr, mu_r * g.r_eff * sf.fn_elastic);
                (m, rolling_energy(m, kr))
            }
            None => {
                state.rolling = Vec3::ZERO;
                (Vec3::ZERO, 0.0)
            }
        };
        let normal_energy = self.law.normal_energy(sf.fn_elastic, g.delta);
        let tangential_energy = if stiffness.ks > 0.0 { 0.5 * sf.fs.norm2() / stiffness.ks } else { 0.0 };
        ContactForce { fn_elastic: sf.fn_elastic, fn_total: sf.fn_total, fs: sf.fs, force, torque, stiffness, energy: [rolling_energy_j, normal_energy, tangential_energy], sliding: state.hist.sliding }
    }
}

/// The geometry of a particle–wall contact that the law reads (the wall is body `i`).
#[derive(Clone, Copy, Debug)]
pub struct WallGeometry {
    /// Overlap δ ≥ 0, m.
    pub delta: f64,
    /// The wall's unit normal, into the particle.
    pub normal: Vec3,
    /// The particle's (bounding) radius, m: `R*` of a sphere and of the rolling spring.
    pub radius: f64,
    /// The particle's principal curvatures `ρ1 ≥ ρ2` at its deepest point, 1/m (`None`: a
    /// sphere, closed form on `radius`).
    pub curvatures: Option<[f64; 2]>,
}

/// The motion of a particle–wall contact.
#[derive(Clone, Copy, Debug)]
pub struct WallKinematics {
    /// Velocity of the particle's material point at the point where the force acts
    /// ([`WallInteraction::application_point`]), m/s.
    pub v_point: Vec3,
    /// The particle's angular velocity, rad/s (the wall does not rotate).
    pub omega: Vec3,
    /// The wall's velocity along its normal, m/s.
    pub wall_velocity: f64,
    /// The particle's mass, kg.
    pub mass: f64,
    /// The time step, s.
    pub dt: f64,
}

/// [`Interaction`]'s particle–wall law, prepared.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallInteraction {
    law: WallPairLaw,
    friction: f64,
    beta: f64,
    history: TangentialHistory,
    rolling: Option<f64>,
}

impl WallInteraction {
    /// True when a curved body's stiffness needs its principal curvatures (Hertz–Mindlin).
    #[inline]
    pub fn needs_curvatures(&self) -> bool { matches!(self.law, WallPairLaw::HertzMindlin { .. }) }

    /// Where the force acts, of the point `midway` through the overlap and the contact point
    /// `on_plane`: the linear wall's midway, the Hertz–Mindlin wall's on the plane.
    #[inline]
    pub fn application_point(&self, midway: Vec3, on_plane: Vec3) -> Vec3 {
        match self.law {
            WallPairLaw::LinearSpring { .. } => midway,
            WallPairLaw::HertzMindlin { .. } => on_plane,
        }
    }

    /// True when the force has a moment about the particle's centre: always but for a sphere
    /// against the linear wall (whose normal force passes through the centre).
    #[inline]
    pub fn has_moment(&self, sphere: bool) -> bool { !sphere || matches!(self.law, WallPairLaw::HertzMindlin { .. }) }

    /// The stiffness of a contact that the next critical step must resolve beyond the law's
    /// constants (Hertz–Mindlin: its largest tangent stiffness; linear: none).
    #[inline]
    pub fn critical_stiffness(&self, k: &ContactStiffness) -> Option<f64> {
        match self.law {
            WallPairLaw::LinearSpring { .. } => None,
            WallPairLaw::HertzMindlin { .. } => Some(k.max_tangent()),
        }
    }

    /// The stiffest particle–wall contact the critical time step must resolve, N/m: the
    /// linear wall's `kn`; a Hertz–Mindlin wall's largest of `last` (the last step's wall
    /// contacts) and its `kn`, `ks` against each particle (`(R*, size)`: its bounding radius
    /// and size) at an overlap of `DEM_HM_REFERENCE_OVERLAP` times its size.
    pub fn max_stiffness(&self, last: f64, particles: impl Iterator<Item = (f64, f64)>) -> f64 {
        match self.law {
            WallPairLaw::LinearSpring { kn } => kn,
            WallPairLaw::HertzMindlin { .. } => {
                let mut k = last;
                for (r, size) in particles {
                    let a = crate::math::sqrt(r * crate::tol::DEM_HM_REFERENCE_OVERLAP * size);
                    k = k.max(self.law.max_tangent_at(a));
                }
                k
            }
        }
    }

    /// One contact over one step: stiffness, normal force with viscous damping (normal
    /// velocity relative to the wall, positive away from it), tangential force with history
    /// and Coulomb slip when the wall has friction, EPSD2 rolling torque at a Hertz–Mindlin
    /// wall ([`rolling`]); updates `state`.
    #[inline(always)]
    pub fn evaluate(&self, g: &WallGeometry, k: &WallKinematics, state: &mut ContactState) -> ContactForce {
        let stiffness = match g.curvatures {
            Some([rho1, rho2]) => self.law.curved(rho1, rho2, g.delta),
            None => self.law.sphere(g.radius, g.delta),
        };
        let nrm = g.normal;
        let (vn, vt) = match self.law {
            WallPairLaw::LinearSpring { .. } => (-(k.wall_velocity - k.v_point.dot(nrm)), Vec3::ZERO),
            WallPairLaw::HertzMindlin { .. } => {
                let vrel = k.v_point - nrm * k.wall_velocity;
                let vn = nrm.dot(vrel);
                (vn, vrel - nrm * vn)
            }
        };
        let frictional = self.friction > 0.0;
        let damping = NormalDamping { beta: self.beta, m_eff: || k.mass };
        let tangential = if frictional { Some(Tangential { rule: self.history, friction: self.friction, history: &mut state.hist }) } else { None };
        let sf = contact_force(&stiffness, g.delta, nrm, vn, vt * k.dt, damping, tangential);
        let force = if frictional { nrm * sf.fn_total + sf.fs } else { nrm * sf.fn_total };
        let (torque, rolling_energy_j) = match self.rolling {
            Some(mu_r) => {
                // the wall does not rotate: ω_r is the particle's; R* its (bounding) radius
                let kr = rolling_stiffness(stiffness.ks, g.radius);
                let m = rolling_epsd2_update(&mut state.rolling, nrm, k.omega, k.dt, kr, mu_r * g.radius * sf.fn_elastic);
                (m, rolling_energy(m, kr))
            }
            None => (Vec3::ZERO, 0.0),
        };
        let tangential_energy = if frictional && stiffness.ks > 0.0 { 0.5 * sf.fs.norm2() / stiffness.ks } else { 0.0 };
        let normal_energy = self.law.normal_energy(&stiffness, sf.fn_elastic, g.delta);
        let sliding = frictional && state.hist.sliding;
        ContactForce { fn_elastic: sf.fn_elastic, fn_total: sf.fn_total, fs: sf.fs, force, torque, stiffness, energy: [rolling_energy_j, tangential_energy, normal_energy], sliding }
    }
}
