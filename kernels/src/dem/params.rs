//! The loop's parameters: the contact laws (handed to the loop as one [`Interaction`]) and
//! every other choice of a run.

use crate::error::{check_closed, check_positive, Error};
use crate::geom::SolverSettings;
use crate::law::{ContactLaw, Interaction, RollingResistance, TangentialHistory, WallLaw};
use crate::linalg::Vec3;
use crate::shape::CurvatureRegularisation;

use super::wall::ServoParams;

/// Parameters of the loop. Defaults are the paper's (§"DEM simulations", Table 2) where it
/// gives them.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Params {
    /// The particle–particle contact law (and its kernels' method).
    pub model: ContactLaw,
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
    /// Rolling resistance of particle pairs and Hertz–Mindlin walls (default: none, the
    /// paper's; left out of records when none, so that they read and write as before).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "RollingResistance::is_none"))]
    pub rolling: RollingResistance,
    /// Curvature regularisation: the floor and ceiling factors of every shape's curvature
    /// bounds, applied before the HM stiffness (default: the project's 0.01 and 100; left out
    /// of records when default, so that they read and write as before).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "CurvatureRegularisation::is_default"))]
    pub curvature: CurvatureRegularisation,
    /// The common-normal solver of the non-spherical pairs: stopping angle, iteration budget,
    /// warm start (default: the validated 1e-9 rad, 40, on; left out of records when default,
    /// so that they read and write as before).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "SolverSettings::is_default"))]
    pub solver: SolverSettings,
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
    /// Record the list of active contacts (needed by the measures): on the last step of each
    /// [`World::step`] call, the step the records show.
    pub record_contacts: bool,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            model: ContactLaw::HM_QUARTZ,
            friction: 0.5,
            local_damping: 0.3,
            normal_damping: 0.0,
            wall_normal_damping: None,
            history: TangentialHistory::Force,
            wall: WallLaw::default(),
            rolling: RollingResistance::None,
            curvature: CurvatureRegularisation::DEFAULT,
            solver: SolverSettings::DEFAULT,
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
    /// The law choices of the contacts, as one value for the loop (the fields of the same
    /// names).
    pub fn interaction(&self) -> Interaction {
        Interaction {
            model: self.model,
            friction: self.friction,
            normal_damping: self.normal_damping,
            wall_normal_damping: self.wall_normal_damping,
            history: self.history,
            wall: self.wall,
            rolling: self.rolling,
        }
    }

    /// Checks every field; the error names it and its range.
    pub fn validate(&self) -> Result<(), Error> {
        self.interaction().validate()?;
        self.curvature.validate()?;
        self.solver.validate()?;
        if !(self.local_damping >= 0.0 && self.local_damping < 1.0) {
            return Err(Error::invalid("local_damping", self.local_damping, "0 <= local_damping < 1"));
        }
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
