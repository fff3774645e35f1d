//! The sequential DEM loop: state, neighbour search, integration, walls and servo.
//!
//! [`World`] holds the particles (struct of arrays), six box walls, the contact model and
//! the contact list, and advances them with [`World::step`]. One step, at time `t`:
//!
//! 1. rebuild the Verlet list if a particle moved more than half the skin ([`neighbour`]);
//! 2. for each listed pair in `(i, j)` order: geometry ([`crate::geom`]) → stiffness
//!    ([`crate::phys`]) → law ([`crate::law`]): `Fn = Kn δ` (+ optional viscous normal
//!    damping), tangential force with history and Coulomb slip, forces applied at the contact
//!    point (torques); then each particle against the six walls ([`WallLaw`]: the paper's
//!    linear frictionless spring `Kn_wall`, or Hertz–Mindlin with Coulomb friction, the wall
//!    an elastic half-space);
//! 3. the watchdog (overlap limit, non-finite force);
//! 4. Cundall local damping per degree of freedom, then leapfrog (second order):
//!    `v(t+h/2) = v(t−h/2) + h F/m`, `x(t+h) = x(t) + h v(t+h/2)`; spheres: `ω += h T/I`;
//!    non-spherical bodies: kick of the world angular momentum `L += h T`, then the free
//!    rotation by the DLM splitting ([`rotation`]);
//! 5. walls move (velocity or servo, [`wall`]); the watchdog checks non-finite states and
//!    energy blow-up; only then is the new state committed, so a tripped step leaves the last
//!    good state in place.
//!
//! Deterministic: no hashing, fixed summation order, no dependence on the rebuild schedule
//! (pairs not in contact contribute nothing, and the history is carried by pair).
//!
//! Contact forces use the velocities of the last half step (leapfrog), so `Δu = v_t Δt` and
//! the viscous damping lag by half a step: an O(β ω Δt) error in the restitution (below).
//! Spheres skip all orientation work (their orientation stays the identity); superellipsoids
//! go through [`crate::geom::contact`] (per-pair warm start kept with the history) and, for
//! HM, [`crate::geom::contact_curvatures`] → the shape's curvature bounds →
//! [`crate::phys::hertz_mindlin_elliptic`].
//!
//! Verified (kernels/tests/dem_*.rs), measured:
//!
//! | check | known answer | measured |
//! |---|---|---|
//! | undamped sphere collision, HM / LS | energy conserved | 3.0e-7 / 2.9e-6 relative |
//! | damped LS sphere–wall impact | `e = exp(−πβ/√(1−β²))` | ≤ 1.7e-2·β relative (β ≤ 0.5) |
//! | simple-cubic lattice, servo 0.1–1 MPa | analytic Hertz / linear lattice law | ≤ 1.2e-9 (HM), 4.4e-8 (LS) of the compression |
//! | free asymmetric top, 10⁶ steps | `L`, `E` conserved | 2.3e-16, 6.9e-7 |
//! | servo on 216 random spheres, 100 kPa | holds target | overshoot 0.17 %, ±2 % after 3 760 steps |
//! | superellipsoid with equal axes, ε = 1 | sphere path | positions within 1e-7 R |
//! | tumbling superellipsoids, LS / HM | LS conserves energy; HM is not conservative | 4.3e-6 / +5.06e-3 (step-independent) |
//! | neighbour list | brute force | identical contact sets (proptest) |
//! | checkpoint, killed process | uninterrupted run | bit-identical output |
//! | HM sphere–wall impact, tc/200 → tc/400 (`dem_wall.rs`) | Hertz theory, R* = r | Fmax 4.4e-6, δmax 2.9e-6, tc 3.2e-6, e 2.3e-9 (second order) |
//! | damped HM sphere–wall impact, β = 0.05 / 0.2 / 0.5 | RK4 of the damped Hertz impact | e within 2.7e-5 / 3.9e-5 / 4.0e-4 at tc/400 |
//! | oblique impact on a frictional HM wall, 70°, μ = 0.092 | gross-sliding impulse solution | et 1.3e-16, ω r 7.1e-11 relative |
//! | sphere sliding on a frictional HM wall | `|Fs| = μ Fn`; `m (r−δ) v − I ω` conserved; stick time | 1e-14; 1.5e-13; within 0.6 step |
//! | unit superellipsoid on a frictional HM wall | sphere path | 3.6e-14 (elliptical kernel, curvatures) |
//! | ellipsoid tip (ρ = 4000, 1000 /m) on an HM wall, δ = 1 µm | `hm_elliptic.csv` (quadrature) | Fn 1.1e-12, kn 3.7e-13, ks 3.7e-13 |

pub mod neighbour;
pub mod rotation;
pub mod restore;
mod step;
pub mod wall;

use alloc::vec::Vec;
use core::fmt;

use crate::error::{check_closed, check_positive, Error};
use crate::geom::{contact_sphere_plane, contact_sphere_sphere, Pose, WarmStart};
use crate::law::{local_damping_vec, tangential_update, viscous_normal_coefficient, ContactHistory, TangentialHistory};
use crate::linalg::{Quat, Vec3};
use crate::math;
use crate::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use crate::phys::{ElasticMaterial, LinearSpring};
use crate::shape::{Shape, Sphere};

pub use neighbour::NeighbourList;
pub use wall::{box_extent, wall_area, wall_coordinate, ServoParams, Wall, WallControl};

/// The paper's scaled density of quartz: ρ = 2650 · 10⁶ kg/m³ (density scaling, §"DEM
/// simulations").
pub const PAPER_DENSITY: f64 = 2650e6;

/// The contact stiffness model of particle–particle contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ContactModel {
    /// Linear spring (LS): constant `kn`, `ks`.
    LinearSpring(LinearSpring),
    /// Hertz–Mindlin (HM) no-slip, from the (single) particle material.
    HertzMindlin(ElasticMaterial),
}

/// The particle–wall contact law of the six box walls.
///
/// * [`WallLaw::LinearSpring`]: `Fn = kn δ`, frictionless (the paper's walls).
/// * [`WallLaw::HertzMindlin`]: the wall is an elastic half-space (a plane, curvature 0) of
///   material `wall`; with the particle material of [`ContactModel::HertzMindlin`],
///   `E* = 2/(μ1 − μ2)` (eq. 25, `1/E* = (1−ν_p²)/E_p + (1−ν_w²)/E_w`) and, for a sphere of
///   radius `R`, `R* = R`: `Fn = 4/3 E* √R* δ^{3/2}`, tangent `kn = 2 E* √(R* δ)` (the servo's
///   `k_w` sum), Mindlin's `ks = 8 √(R* δ)/(2μ1 − μ2)`, elastic energy
///   `8/15 E* √R* δ^{5/2} = ⅖ Fn δ`, viscous damping `normal_damping` as for particle pairs
///   (reduced mass = the particle's mass). A superellipsoid uses its principal curvatures at
///   the deepest point (with the shape's curvature bounds) in the elliptical HM kernel, the
///   wall's curvatures being 0. The tangential force follows the same
///   [`crate::law::tangential_update`] as particle pairs (history per particle and wall,
///   kept only when `friction > 0`), with Coulomb friction `friction` and the force applied at
///   the contact point on the plane (arm `R − δ` for a sphere).
///
/// A Hertz–Mindlin wall needs a particle material, so it is refused (error naming `wall`)
/// with a [`ContactModel::LinearSpring`] particle model.
///
/// Measured (`kernels/tests/dem_wall.rs`): a sphere–wall impact against Hertz theory with
/// `R* = r` converges at second order (Fmax 4.4e-6, δmax 2.9e-6, tc 3.2e-6 relative at
/// tc/400); restitution with `normal_damping` against the RK4 damped-Hertz reference within
/// 4e-4 (β ≤ 0.5, tc/400); a gross-sliding oblique impact against the rigid-body impulse
/// solution within 1e-10; `|Fs| = μ Fn` to 1e-14 while sliding; an ellipsoid's tip on the wall
/// against the elliptical Hertz–Mindlin quadrature reference: Fn 1.1e-12, kn and ks 3.7e-13. The critical-step estimate
/// uses `R*` = the bounding radius for non-spheres (a superellipsoid's flat face can be
/// stiffer; the current wall contacts' stiffness is included).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WallLaw {
    /// The paper's linear frictionless wall (default, kn = `LinearSpring::WALL.kn` = 1e6 N/m).
    LinearSpring {
        /// Normal stiffness, N/m, in (0, inf).
        kn: f64,
    },
    /// Hertz normal + Mindlin no-slip tangential with Coulomb friction, the wall an elastic
    /// half-space (plane, curvature 0): E* from both materials, R* = the sphere's radius.
    HertzMindlin {
        /// The wall's material.
        wall: ElasticMaterial,
        /// Particle–wall friction coefficient, in [0, inf) (0: frictionless).
        friction: f64,
    },
}

impl Default for WallLaw {
    fn default() -> Self { WallLaw::LinearSpring { kn: LinearSpring::WALL.kn } }
}

impl WallLaw {
    /// Checks the law against the particle model; errors name `wall.kn`, `wall.friction`,
    /// `wall.G`, `wall.nu` or `wall` (a Hertz–Mindlin wall with linear-spring particles).
    pub fn validate(&self, model: &ContactModel) -> Result<(), Error> {
        match *self {
            WallLaw::LinearSpring { kn } => check_positive("wall.kn", kn).map(|_| ()),
            WallLaw::HertzMindlin { wall, friction } => {
                if !(friction >= 0.0 && friction.is_finite()) {
                    return Err(Error::invalid("wall.friction", friction, "0 <= wall.friction < inf"));
                }
                check_positive("wall.G", wall.shear_modulus)?;
                check_closed("wall.nu", wall.poisson, 0.0, 0.5, "0 <= wall.nu <= 0.5")?;
                if let ContactModel::LinearSpring(_) = model {
                    return Err(Error::invalid("wall", f64::NAN, "a HertzMindlin wall needs the HertzMindlin particle model (particle material)"));
                }
                Ok(())
            }
        }
    }

    /// The wall's Coulomb friction coefficient (0 for the linear wall).
    pub fn friction(&self) -> f64 {
        match *self {
            WallLaw::LinearSpring { .. } => 0.0,
            WallLaw::HertzMindlin { friction, .. } => friction,
        }
    }
}

/// Parameters of the loop. Defaults are the paper's (§"DEM simulations", Table 2) where it
/// gives them.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Params {
    /// Particle–particle stiffness model.
    pub model: ContactModel,
    /// Interparticle friction coefficient μ, in [0, inf).
    pub friction: f64,
    /// Cundall local damping coefficient α, in [0, 1) (paper: 0.3).
    pub local_damping: f64,
    /// Viscous normal damping ratio β, in [0, 1) (0: none; used for impact cases).
    pub normal_damping: f64,
    /// Viscous normal damping ratio of the particle–wall contacts, in [0, 1); `None` (the
    /// default): the same as `normal_damping`. The paper's walls are undamped; with scaled
    /// masses a damped wall contact can dominate the servo's force balance (a limit cycle of the
    /// six-wall isotropic servo at 1.4–2.8× its target was measured with β = 0.5 on the walls).
    #[cfg_attr(feature = "serde", serde(default))]
    pub wall_normal_damping: Option<f64>,
    /// What the tangential history stores.
    pub history: TangentialHistory,
    /// The particle–wall contact law (paper: linear, frictionless, `kn = 1e6` N/m).
    pub wall: WallLaw,
    /// Body acceleration (gravity), m/s².
    pub gravity: Vec3,
    /// Verlet skin, as a fraction of the largest bounding radius, in (0, inf).
    pub skin_fraction: f64,
    /// Watchdog: largest allowed overlap as a fraction of the smaller particle size (radius,
    /// or smallest semi-axis), in (0, 1].
    pub max_overlap_fraction: f64,
    /// Watchdog: the mechanical energy (kinetic + elastic) may not exceed this factor times
    /// the energy budget (initial energy + work of walls and gravity), in (1, inf).
    pub energy_blowup_factor: f64,
    /// Servo constants.
    pub servo: ServoParams,
    /// Record the list of active contacts every step (needed by the measures).
    pub record_contacts: bool,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            model: ContactModel::HertzMindlin(ElasticMaterial::QUARTZ),
            friction: 0.5,
            local_damping: 0.3,
            normal_damping: 0.0,
            wall_normal_damping: None,
            history: TangentialHistory::Force,
            wall: WallLaw::default(),
            gravity: Vec3::ZERO,
            skin_fraction: 0.2,
            max_overlap_fraction: crate::tol::DEM_MAX_OVERLAP_FRACTION,
            energy_blowup_factor: crate::tol::DEM_ENERGY_BLOWUP_FACTOR,
            servo: ServoParams::default(),
            record_contacts: true,
        }
    }
}

impl Params {
    /// Checks every field; the error names it and its range.
    pub fn validate(&self) -> Result<(), Error> {
        match self.model {
            ContactModel::LinearSpring(ls) => {
                LinearSpring::new(ls.kn, ls.ks)?;
            }
            ContactModel::HertzMindlin(m) => {
                ElasticMaterial::new(m.shear_modulus, m.poisson)?;
            }
        }
        if !(self.friction >= 0.0 && self.friction.is_finite()) {
            return Err(Error::invalid("friction", self.friction, "0 <= friction < inf"));
        }
        if !(self.local_damping >= 0.0 && self.local_damping < 1.0) {
            return Err(Error::invalid("local_damping", self.local_damping, "0 <= local_damping < 1"));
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
        if !self.gravity.is_finite() {
            return Err(Error::invalid("gravity", f64::NAN, "finite components"));
        }
        check_positive("skin_fraction", self.skin_fraction)?;
        if !(self.max_overlap_fraction > 0.0 && self.max_overlap_fraction <= 1.0) {
            return Err(Error::invalid("max_overlap_fraction", self.max_overlap_fraction, "0 < max_overlap_fraction <= 1"));
        }
        if !(self.energy_blowup_factor > 1.0) {
            return Err(Error::invalid("energy_blowup_factor", self.energy_blowup_factor, "1 < energy_blowup_factor < inf"));
        }
        if !(self.servo.alpha > 0.0 && self.servo.alpha <= 1.0) {
            return Err(Error::invalid("servo.alpha", self.servo.alpha, "0 < alpha <= 1"));
        }
        check_positive("servo.max_velocity", self.servo.max_velocity)?;
        check_closed("servo.integral", self.servo.integral, 0.0, 1.0, "0 <= integral <= 1")?;
        Ok(())
    }
}

/// A particle to add to a [`World`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleSpec {
    /// Shape (body frame).
    pub shape: Shape,
    /// Centre, m.
    pub position: Vec3,
    /// Orientation, body → world (ignored for spheres).
    pub orientation: Quat,
    /// Velocity, m/s.
    pub velocity: Vec3,
    /// Angular velocity, world frame, rad/s.
    pub angular_velocity: Vec3,
    /// Mass, kg.
    pub mass: f64,
    /// Principal moments of inertia (body axes), kg m².
    pub inertia: Vec3,
}

impl ParticleSpec {
    /// A superellipsoid at rest at `position` with orientation `orientation` and density
    /// `density` (kg/m³); mass and principal inertia from the shape module's closed forms.
    pub fn superellipsoid(s: crate::shape::Superellipsoid, position: Vec3, orientation: Quat, density: f64) -> Result<Self, Error> {
        let s = crate::shape::Superellipsoid::new(s.rx, s.ry, s.rz, s.eps1, s.eps2)?;
        Ok(ParticleSpec {
            shape: Shape::Superellipsoid(s),
            position,
            orientation,
            velocity: Vec3::ZERO,
            angular_velocity: Vec3::ZERO,
            mass: s.mass(density)?,
            inertia: s.inertia(density)?,
        })
    }

    /// A sphere of radius `r` at rest at `position` with density `density` (kg/m³):
    /// `m = ρ 4/3 π r³`, `I = 2/5 m r²`; an error names `mass` or `inertia` when the product
    /// overflows or underflows (e.g. r = 1e110 m).
    pub fn sphere(r: f64, position: Vec3, density: f64) -> Result<Self, Error> {
        let s = Sphere::new(r)?;
        check_positive("density", density)?;
        let m = density * s.volume();
        check_positive("mass", m)?;
        check_positive("inertia", 0.4 * m * r * r)?;
        Ok(ParticleSpec {
            shape: Shape::Sphere(s),
            position,
            orientation: Quat::IDENTITY,
            velocity: Vec3::ZERO,
            angular_velocity: Vec3::ZERO,
            mass: m,
            inertia: Vec3::splat(0.4 * m * r * r),
        })
    }
}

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

/// The other party of a watchdog diagnostic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Other {
    /// Another particle, and the index of the pair in the neighbour list.
    Particle {
        /// Particle index.
        j: u32,
        /// Pair index in the neighbour list.
        pair: u32,
    },
    /// Box wall `k` (0 x-min … 5 z-max).
    Wall(u8),
}

/// Why the watchdog stopped a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Trip {
    /// A non-finite force, position, velocity or orientation.
    NonFinite(&'static str),
    /// Mechanical energy above `energy_blowup_factor ×` the energy budget.
    EnergyBlowUp {
        /// Kinetic + elastic energy, J.
        energy: f64,
        /// Initial energy plus external work, J.
        budget: f64,
    },
    /// A contact stiffer than the time step allows: `k Δt² > m'`, `m' = min(m, I_min/r²)` of
    /// the lighter body (the critical-step estimate's own bound, checked at every contact and
    /// every step: HM stiffens with δ after the step was chosen).
    TimeStep {
        /// The contact's largest tangent stiffness (normal or tangential), N/m.
        stiffness: f64,
        /// The critical step of that contact, `sqrt(m'/k)`, s.
        critical: f64,
    },
    /// An overlap above `max_overlap_fraction` of the particle size.
    Overlap {
        /// Overlap, m.
        delta: f64,
        /// Overlap / size.
        fraction: f64,
    },
}

/// A step that could not be completed; the world keeps the state before it.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The watchdog tripped at step `step` on particle `particle` (and `other`).
    Watchdog {
        /// Index of the failing step (0-based count of completed steps).
        step: u64,
        /// The reason.
        trip: Trip,
        /// The particle.
        particle: u32,
        /// The contact partner, if any.
        other: Option<Other>,
    },
    /// A kernel refused an input (e.g. a contact solve that did not converge).
    Kernel {
        /// Index of the failing step.
        step: u64,
        /// The particle.
        particle: u32,
        /// The contact partner, if any.
        other: Option<Other>,
        /// The kernel's error.
        error: Error,
        /// For a failed particle–particle contact solve: both shapes and poses and the warm
        /// start, so that the pair can be replayed outside the run (printed at full precision).
        pair: Option<alloc::boxed::Box<FailedPair>>,
    },
}

/// The inputs of a contact solve that failed inside a step (see [`StepError::Kernel`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FailedPair {
    /// Shape of particle `i`.
    pub shape_i: crate::shape::Shape,
    /// Pose of particle `i` at the failing step.
    pub pose_i: crate::geom::Pose,
    /// Shape of particle `j`.
    pub shape_j: crate::shape::Shape,
    /// Pose of particle `j` at the failing step.
    pub pose_j: crate::geom::Pose,
    /// The warm start the solve began from.
    pub warm: crate::geom::WarmStart,
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Watchdog { step, trip, particle, other } => {
                write!(f, "watchdog at step {step}, particle {particle}")?;
                match other {
                    Some(Other::Particle { j, pair }) => write!(f, ", contact with particle {j} (pair {pair})")?,
                    Some(Other::Wall(k)) => write!(f, ", contact with wall {k}")?,
                    None => {}
                }
                match trip {
                    Trip::NonFinite(what) => write!(f, ": non-finite {what}"),
                    Trip::EnergyBlowUp { energy, budget } => write!(f, ": energy {energy:e} J exceeds the budget {budget:e} J (blow-up)"),
                    Trip::Overlap { delta, fraction } => write!(f, ": overlap {delta:e} m = {fraction:.4} of the particle size"),
                    Trip::TimeStep { stiffness, critical } => write!(f, ": contact stiffness {stiffness:e} N/m needs dt <= {critical:e} s (the step is larger; lower dt_fraction)"),
                }
            }
            StepError::Kernel { step, particle, other, error, pair } => {
                write!(f, "step {step}, particle {particle}")?;
                match other {
                    Some(Other::Particle { j, pair }) => write!(f, ", contact with particle {j} (pair {pair})")?,
                    Some(Other::Wall(k)) => write!(f, ", contact with wall {k}")?,
                    None => {}
                }
                write!(f, ": {error}")?;
                if let Some(p) = pair {
                    write!(f, "; replay with geom::contact on {p:?}")?;
                }
                Ok(())
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for StepError {}

/// What a listed pair carries from step to step: the force-law history, the contact
/// solver's warm start and its separation certificate.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PairState {
    /// Tangential history and sliding flag.
    pub hist: ContactHistory,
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

/// The mass of the critical-step estimate, `min(m, I_min/r²)`, kg (`r` the bounding radius):
/// the translational or the rotational degree of freedom, whichever is lighter.
#[inline]
fn timestep_mass(m: f64, inertia: Vec3, r: f64) -> f64 {
    let imin = inertia.x.min(inertia.y).min(inertia.z);
    m.min(imin / (r * r))
}

/// Per-pair stiffness constants precomputed from the model.
#[derive(Clone, Copy, Debug)]
enum Stiff {
    Ls { kn: f64, ks: f64 },
    /// `kn = cn a`, `ks = cs a` with `a = sqrt(R* δ)` (HM sphere, eq. 3–4).
    Hm { cn: f64, cs: f64 },
}

impl Stiff {
    fn from_model(m: &ContactModel) -> Self {
        match m {
            ContactModel::LinearSpring(ls) => Stiff::Ls { kn: ls.kn, ks: ls.ks },
            ContactModel::HertzMindlin(mat) => {
                // The HM-sphere kernel is linear in a = sqrt(R* δ): evaluate it at a = 1.
                let h = hertz_mindlin_sphere_unchecked(1.0, 1.0, mat, mat);
                Stiff::Hm { cn: h.kn, cs: h.ks }
            }
        }
    }
}

/// Wall stiffness constants precomputed from the wall law.
#[derive(Clone, Copy, Debug)]
enum WallStiff {
    Ls { kn: f64 },
    /// Sphere: `kn = cn a`, `ks = cs a`, `a = sqrt(R δ)` (the HM-sphere kernel with `R* = R`,
    /// particle and wall materials); `mats` for the elliptical kernel (non-spheres).
    Hm { cn: f64, cs: f64, particle: ElasticMaterial, wall: ElasticMaterial },
}

impl WallStiff {
    /// From validated parameters (a Hertz–Mindlin wall implies Hertz–Mindlin particles).
    fn from_params(p: &Params) -> Self {
        match (p.wall, p.model) {
            (WallLaw::HertzMindlin { wall, .. }, ContactModel::HertzMindlin(particle)) => {
                // linear in a = sqrt(R* δ): evaluate at a = 1
                let h = hertz_mindlin_sphere_unchecked(1.0, 1.0, &particle, &wall);
                WallStiff::Hm { cn: h.kn, cs: h.ks, particle, wall }
            }
            (WallLaw::LinearSpring { kn }, _) => WallStiff::Ls { kn },
            // refused by `WallLaw::validate`; fall back to the default linear wall
            (WallLaw::HertzMindlin { .. }, ContactModel::LinearSpring(_)) => WallStiff::Ls { kn: LinearSpring::WALL.kn },
        }
    }
}

/// The simulated system.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct World {
    params: Params,
    dt: f64,
    /// The step was set above the critical-step estimate on purpose (`set_dt(.., force)`): the
    /// per-contact time-step check is off, the energy watchdog stays.
    #[cfg_attr(feature = "serde", serde(default))]
    dt_forced: bool,
    time: f64,
    steps: u64,
    // particles (struct of arrays)
    shape: Vec<Shape>,
    is_sphere: Vec<bool>,
    radius: Vec<f64>,
    size: Vec<f64>,
    mass: Vec<f64>,
    inertia: Vec<Vec3>,
    pos: Vec<Vec3>,
    vel: Vec<Vec3>,
    omega: Vec<Vec3>,
    orient: Vec<Quat>,
    angmom: Vec<Vec3>,
    walls: [Wall; 6],
    /// Per particle, the sum over steps of a bound on the displacement of its points,
    /// `|Δx| + 2 r |Δq|` (m; spheres: `|Δx|`), for the separation certificates of
    /// [`PairState::clear_until`]. Empty in checkpoints written before it existed (read as 0).
    #[cfg_attr(feature = "serde", serde(default))]
    motion: Vec<f64>,
    nl: NeighbourList,
    hist: Vec<PairState>,
    /// Tangential history of particle `i` against wall `k` at `6 i + k` (frictional
    /// Hertz–Mindlin walls only; empty otherwise).
    #[cfg_attr(feature = "serde", serde(default))]
    wall_hist: Vec<ContactHistory>,
    /// Largest tangent stiffness (normal or tangential) of the last step's Hertz–Mindlin
    /// wall contacts, N/m (0 for linear walls), for the critical step.
    #[cfg_attr(feature = "serde", serde(default))]
    wall_kmax: f64,
    contacts: Vec<ContactRecord>,
    /// Active particle–wall contacts of the last step, in (particle, wall) order.
    #[cfg_attr(feature = "serde", serde(default))]
    wall_contacts: Vec<WallContactRecord>,
    energy_budget: f64,
    budget_stale: bool,
    elastic_energy: f64,
    active: usize,
    #[cfg_attr(feature = "serde", serde(skip))]
    scratch: Scratch,
}

#[derive(Clone, Debug, Default)]
struct Scratch {
    force: Vec<Vec3>,
    torque: Vec<Vec3>,
    hist: Vec<PairState>,
    hist_swap: Vec<PairState>,
    wall_hist: Vec<ContactHistory>,
    contacts: Vec<ContactRecord>,
    wall_contacts: Vec<WallContactRecord>,
    /// `min(m, I_min/r²)` per particle, for the per-contact time-step check (masses and
    /// inertias never change after a particle is added: rebuilt when the count changes).
    dt_mass: Vec<f64>,
    pos: Vec<Vec3>,
    vel: Vec<Vec3>,
    omega: Vec<Vec3>,
    orient: Vec<Quat>,
    angmom: Vec<Vec3>,
    motion: Vec<f64>,
}

/// Scratch buffers carry no state between steps: they never make two worlds differ.
impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool { true }
}

/// Cost counters of [`World::step`] calls, for the ns per particle-step / contact-step report.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Particle-steps done.
    pub particle_steps: u64,
    /// Contact-steps done (active particle–particle contacts summed over steps).
    pub contact_steps: u64,
}

impl World {
    /// An empty world in the box `[lo, hi]` with parameters `params` and time step `dt`
    /// (checked against the critical step when particles are present, see [`World::set_dt`]).
    pub fn new(params: Params, lo: Vec3, hi: Vec3) -> Result<Self, Error> {
        params.validate()?;
        for a in 0..3 {
            if !(hi[a] > lo[a]) || !lo[a].is_finite() || !hi[a].is_finite() {
                return Err(Error::invalid("box", hi[a] - lo[a], "finite lo < hi on every axis"));
            }
        }
        Ok(World {
            params,
            dt: 0.0,
            dt_forced: false,
            time: 0.0,
            steps: 0,
            shape: Vec::new(),
            is_sphere: Vec::new(),
            radius: Vec::new(),
            size: Vec::new(),
            mass: Vec::new(),
            inertia: Vec::new(),
            pos: Vec::new(),
            vel: Vec::new(),
            omega: Vec::new(),
            orient: Vec::new(),
            angmom: Vec::new(),
            walls: wall::box_walls(lo, hi),
            motion: Vec::new(),
            nl: NeighbourList::new(0.0),
            hist: Vec::new(),
            wall_hist: Vec::new(),
            wall_kmax: 0.0,
            contacts: Vec::new(),
            wall_contacts: Vec::new(),
            energy_budget: 0.0,
            budget_stale: true,
            elastic_energy: 0.0,
            active: 0,
            scratch: Scratch::default(),
        })
    }

    /// Adds a particle; returns its index. Errors name `mass`, `inertia`, `position`,
    /// `velocity`, `angular_velocity` or `orientation`.
    pub fn add_particle(&mut self, p: ParticleSpec) -> Result<usize, Error> {
        check_positive("mass", p.mass)?;
        for k in 0..3 {
            check_positive("inertia", p.inertia[k])?;
        }
        if !p.position.is_finite() {
            return Err(Error::invalid("position", f64::NAN, "finite components"));
        }
        if !p.velocity.is_finite() {
            return Err(Error::invalid("velocity", f64::NAN, "finite components"));
        }
        if !p.angular_velocity.is_finite() {
            return Err(Error::invalid("angular_velocity", f64::NAN, "finite components"));
        }
        let (sphere, radius, size) = match p.shape {
            Shape::Sphere(s) => {
                check_positive("radius", s.radius)?;
                (true, s.radius, s.radius)
            }
            Shape::Superellipsoid(se) => {
                let se = crate::shape::Superellipsoid::new(se.rx, se.ry, se.rz, se.eps1, se.eps2)?;
                (false, se.bounding_radius(), se.rx.min(se.ry).min(se.rz))
            }
        };
        let q = if sphere {
            Quat::IDENTITY
        } else {
            let n = p.orientation.norm();
            if !(n > 0.0 && n.is_finite()) {
                return Err(Error::invalid("orientation", n, "non-zero finite quaternion"));
            }
            p.orientation.try_normalize().unwrap_or(Quat::IDENTITY)
        };
        self.shape.push(p.shape);
        self.is_sphere.push(sphere);
        self.radius.push(radius);
        self.size.push(size);
        self.mass.push(p.mass);
        self.inertia.push(p.inertia);
        self.pos.push(p.position);
        self.vel.push(p.velocity);
        self.omega.push(p.angular_velocity);
        self.orient.push(q);
        self.angmom.push(if sphere { Vec3::ZERO } else { rotation::angular_momentum(q, p.angular_velocity, p.inertia) });
        self.invalidate();
        Ok(self.pos.len() - 1)
    }

    fn invalidate(&mut self) {
        self.nl.ref_pos.clear();
        self.budget_stale = true;
        // particles may have moved or appeared outside the step: no certificate survives
        self.hist.iter_mut().for_each(|h| h.clear_until = 0.0);
    }

    // ---------------------------------------------------------------- parameters

    /// The parameters.
    pub fn params(&self) -> &Params { &self.params }

    /// Replaces the parameters (e.g. to switch LS → HM between stages). The contact histories
    /// are kept.
    pub fn set_params(&mut self, p: Params) -> Result<(), Error> {
        p.validate()?;
        self.params = p;
        self.invalidate();
        Ok(())
    }

    /// The critical time step estimate `min_i sqrt(min(m_i, I_min,i / r_i²) / k_max)`, with
    /// `k_max` the largest tangent stiffness: LS `max(kn, ks, Kn_wall)`; HM the largest `kn`,
    /// `ks` of the current contacts and of a contact between the largest and smallest particle
    /// at an overlap of `DEM_HM_REFERENCE_OVERLAP` times the smaller size, and `Kn_wall`.
    /// A Hertz–Mindlin wall adds its `kn`, `ks` against each particle (`R*` = its bounding
    /// radius) at an overlap of `DEM_HM_REFERENCE_OVERLAP` times its size, and the largest
    /// stiffness of the current wall contacts. `inf` for an empty world.
    pub fn critical_timestep(&self) -> f64 {
        let mut kmax = match WallStiff::from_params(&self.params) {
            WallStiff::Ls { kn } => kn,
            WallStiff::Hm { cn, cs, .. } => {
                let mut k = self.wall_kmax;
                for i in 0..self.len() {
                    let a = math::sqrt(self.radius[i] * crate::tol::DEM_HM_REFERENCE_OVERLAP * self.size[i]);
                    k = k.max(cn.max(cs) * a);
                }
                k
            }
        };
        match Stiff::from_model(&self.params.model) {
            Stiff::Ls { kn, ks } => kmax = kmax.max(kn).max(ks),
            Stiff::Hm { cn, cs } => {
                let rmax = self.size.iter().cloned().fold(0.0, f64::max);
                let rmin = self.size.iter().cloned().fold(f64::INFINITY, f64::min);
                if rmin.is_finite() {
                    let a = math::sqrt(0.5 * rmax * crate::tol::DEM_HM_REFERENCE_OVERLAP * rmin);
                    kmax = kmax.max(cn.max(cs) * a);
                }
                for c in &self.contacts {
                    kmax = kmax.max(1.5 * c.kn_secant).max(c.ks);
                }
            }
        }
        let mut dt = f64::INFINITY;
        for i in 0..self.pos.len() {
            dt = dt.min(math::sqrt(timestep_mass(self.mass[i], self.inertia[i], self.radius[i]) / kmax));
        }
        dt
    }

    /// Sets the time step. A step above [`World::critical_timestep`] is refused (error naming
    /// `dt`) unless `force`, which also turns off the per-contact time-step check
    /// ([`Trip::TimeStep`]) until the next `set_dt`/`set_dt_fraction`. Returns `dt / dt_crit`.
    pub fn set_dt(&mut self, dt: f64, force: bool) -> Result<f64, Error> {
        check_positive("dt", dt)?;
        let crit = self.critical_timestep();
        if dt > crit && !force {
            return Err(Error::invalid("dt", dt, "0 < dt <= critical time step (pass force to override)"));
        }
        self.dt = dt;
        self.dt_forced = force && dt > crit;
        Ok(dt / crit)
    }

    /// Sets the time step to `fraction` of the critical step; returns it.
    pub fn set_dt_fraction(&mut self, fraction: f64) -> Result<f64, Error> {
        check_closed("dt_fraction", fraction, f64::MIN_POSITIVE, 1.0, "0 < dt_fraction <= 1")?;
        let dt = fraction * self.critical_timestep();
        if !dt.is_finite() {
            return Err(Error::invalid("dt_fraction", fraction, "needs particles (critical step is infinite)"));
        }
        self.dt = dt;
        self.dt_forced = false;
        Ok(dt)
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 { self.dt }
    /// Simulated time, s.
    pub fn time(&self) -> f64 { self.time }
    /// Steps completed.
    pub fn steps(&self) -> u64 { self.steps }

    // ---------------------------------------------------------------- walls

    /// The six box walls (0 x-min, 1 x-max, 2 y-min, 3 y-max, 4 z-min, 5 z-max).
    pub fn walls(&self) -> &[Wall; 6] { &self.walls }

    /// Sets how wall `k` is driven. Errors name `wall` (0..=5) or `control` (finite).
    pub fn set_wall_control(&mut self, k: usize, control: WallControl) -> Result<(), Error> {
        if k >= 6 {
            return Err(Error::invalid("wall", k as f64, "0 <= wall <= 5"));
        }
        match control {
            WallControl::Velocity(v) | WallControl::StrainRate(v) if !v.is_finite() => {
                return Err(Error::invalid("control", v, "finite"));
            }
            WallControl::Stress(v) if !(v >= 0.0 && v.is_finite()) => {
                return Err(Error::invalid("control", v, "stress target 0 <= sigma < inf (compression positive)"));
            }
            _ => {}
        }
        self.walls[k].control = control;
        if let WallControl::Fixed = control {
            self.walls[k].velocity = 0.0;
        }
        Ok(())
    }

    /// Sets all six walls to the stress servo with target `sigma` (Pa).
    pub fn set_isotropic_stress(&mut self, sigma: f64) -> Result<(), Error> {
        for k in 0..6 {
            self.set_wall_control(k, WallControl::Stress(sigma))?;
        }
        Ok(())
    }

    /// Moves box wall `k` to coordinate `x` along its axis.
    pub fn set_wall_coordinate(&mut self, k: usize, x: f64) -> Result<(), Error> {
        if k >= 6 {
            return Err(Error::invalid("wall", k as f64, "0 <= wall <= 5"));
        }
        if !x.is_finite() {
            return Err(Error::invalid("coordinate", x, "finite"));
        }
        self.walls[k].plane.offset = if k % 2 == 0 { x } else { -x };
        self.budget_stale = true;
        Ok(())
    }

    /// The normal stress on wall `k` at the last step, Pa (compression positive).
    pub fn wall_stress(&self, k: usize) -> f64 { self.walls[k].force / wall_area(&self.walls, k) }

    /// The box's corners.
    pub fn box_extent(&self) -> (Vec3, Vec3) { box_extent(&self.walls) }

    /// The box volume, m³.
    pub fn box_volume(&self) -> f64 {
        let (lo, hi) = self.box_extent();
        let d = hi - lo;
        d.x * d.y * d.z
    }

    // ---------------------------------------------------------------- state access

    /// Number of particles.
    pub fn len(&self) -> usize { self.pos.len() }
    /// True when there are no particles.
    pub fn is_empty(&self) -> bool { self.pos.is_empty() }
    /// Positions, m.
    pub fn positions(&self) -> &[Vec3] { &self.pos }
    /// Velocities (at the last half step), m/s.
    pub fn velocities(&self) -> &[Vec3] { &self.vel }
    /// Angular velocities, world frame, rad/s.
    pub fn angular_velocities(&self) -> &[Vec3] { &self.omega }
    /// Orientations (body → world).
    pub fn orientations(&self) -> &[Quat] { &self.orient }
    /// Shapes.
    pub fn shapes(&self) -> &[Shape] { &self.shape }
    /// Masses, kg.
    pub fn masses(&self) -> &[f64] { &self.mass }
    /// Principal moments of inertia, kg m².
    pub fn inertias(&self) -> &[Vec3] { &self.inertia }
    /// Bounding radii, m.
    pub fn bounding_radii(&self) -> &[f64] { &self.radius }
    /// Particle sizes used by the overlap watchdog (radius, or smallest semi-axis), m.
    pub fn sizes(&self) -> &[f64] { &self.size }
    /// Active particle–particle contacts of the last step, in `(i, j)` order (empty unless
    /// `record_contacts`).
    pub fn contacts(&self) -> &[ContactRecord] { &self.contacts }
    /// Active particle–wall contacts of the last step, in (particle, wall) order (empty unless
    /// `record_contacts`): the forces the step applied.
    pub fn wall_contacts(&self) -> &[WallContactRecord] { &self.wall_contacts }
    /// Tangential histories of the particle–wall contacts, particle `i` against wall `k` at
    /// `6 i + k` (sliding flag included); empty unless the wall law has friction > 0.
    pub fn wall_histories(&self) -> &[ContactHistory] { &self.wall_hist }
    /// Elastic energy stored in the contacts at the last step, J.
    pub fn elastic_energy(&self) -> f64 { self.elastic_energy }
    /// The neighbour list.
    pub fn neighbour_list(&self) -> &NeighbourList { &self.nl }
    /// The state of each listed pair, in the order of `neighbour_list().pairs`.
    pub fn pair_states(&self) -> &[PairState] { &self.hist }
    /// Per particle, the accumulated displacement bound of its points, m (see
    /// [`separation_certificate`]; empty before the first step).
    pub fn motion(&self) -> &[f64] { &self.motion }

    /// Sets every particle's velocity and angular velocity to zero (the paper's energy
    /// dissipation during specimen generation).
    pub fn zero_velocities(&mut self) {
        self.vel.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.omega.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.angmom.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.budget_stale = true;
    }

    /// Scales the particle positions and the box homogeneously about the box centre by
    /// `factor` per axis (all in (0, inf)), e.g. to compress a loose specimen quickly; the
    /// velocities are kept.
    pub fn affine_scale(&mut self, factor: Vec3) -> Result<(), Error> {
        for a in 0..3 {
            check_positive("factor", factor[a])?;
        }
        let (lo, hi) = self.box_extent();
        let c = (lo + hi) * 0.5;
        for p in self.pos.iter_mut() {
            *p = c + (*p - c).mul_elem(factor);
        }
        let (lo, hi) = (c + (lo - c).mul_elem(factor), c + (hi - c).mul_elem(factor));
        for k in 0..6 {
            let a = wall::wall_axis(k);
            self.walls[k].plane.offset = if k % 2 == 0 { lo[a] } else { -hi[a] };
        }
        self.invalidate();
        Ok(())
    }

    /// Sets particle `i`'s velocity and angular velocity.
    pub fn set_velocity(&mut self, i: usize, v: Vec3, omega: Vec3) -> Result<(), Error> {
        if i >= self.len() {
            return Err(Error::invalid("particle", i as f64, "0 <= particle < len"));
        }
        if !v.is_finite() || !omega.is_finite() {
            return Err(Error::invalid("velocity", f64::NAN, "finite components"));
        }
        self.vel[i] = v;
        self.omega[i] = omega;
        if !self.is_sphere[i] {
            self.angmom[i] = rotation::angular_momentum(self.orient[i], omega, self.inertia[i]);
        }
        self.budget_stale = true;
        Ok(())
    }

    /// Translational + rotational kinetic energy, J.
    pub fn kinetic_energy(&self) -> f64 {
        let mut e = 0.0;
        for i in 0..self.len() {
            e += 0.5 * self.mass[i] * self.vel[i].norm2();
            e += if self.is_sphere[i] {
                0.5 * self.inertia[i].x * self.omega[i].norm2()
            } else {
                rotation::rotational_energy(self.orient[i], self.angmom[i], self.inertia[i])
            };
        }
        e
    }

    // ---------------------------------------------------------------- stepping

    /// Advances `n` steps, stopping at the first failure (the state before the failing step
    /// is kept). Returns the cost counters.
    pub fn step(&mut self, n: u64) -> Result<StepStats, StepError> {
        if !(self.dt > 0.0) {
            return Err(StepError::Kernel { step: self.steps, particle: 0, other: None, error: Error::invalid("dt", self.dt, "set a time step first: 0 < dt"), pair: None });
        }
        let mut st = StepStats::default();
        for _ in 0..n {
            self.step_once()?;
            st.particle_steps += self.len() as u64;
            st.contact_steps += self.active as u64;
        }
        Ok(st)
    }
}
