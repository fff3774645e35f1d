//! The paper's protocols as state machines over a [`Rig`]: preparation steps (a)–(d) and the
//! three loading paths (axisymmetric compression, axisymmetric extension, constant-b true
//! triaxial compression).
//!
//! The protocols only move walls and read forces; the DEM system (particles, contacts, time
//! integration, damping) is behind the [`Rig`] trait.
//!
//! Walls are driven only through the kernel's wall controls
//! (`curvdem_kernels::dem::WallControl`), evaluated by the step itself at every step — the same
//! servo and strain control that the cross-code suite compares with YADE and LIGGGHTS:
//!
//! * **stress servo** (`WallControl::Stress`, after Zhao et al. 2015): each of the six walls
//!   individually, `v = α (σ₀ − σ_wall) A / (k_wall Δt) + v_I` with the integral term `v_I`
//!   (gain `servo_integral`) that removes the steady error a proportional servo keeps while a
//!   lateral wall follows the specimen; `|v|` capped at `max_wall_step · d50 / Δt`
//!   (`curvdem_kernels::dem::wall` documents and derives it);
//! * **strain control** (`WallControl::StrainRate`): constant true strain rate,
//!   `dH/dt = −ε̇ H` (compression), both walls of the axis moving symmetrically;
//! * **velocity** (`WallControl::Velocity`): the gas compression of step (a).
//!
//! The protocols choose the controls (and, for constant b, update the x walls' target every
//! `control_interval` steps) and read the walls and the step's recorded contacts.

use crate::error::{Error, Result};
use crate::measures;
use crate::record::{make_record, Record, StrainRef};
use crate::snapshot::Snapshot;
use curvdem_kernels::dem::{ServoParams, WallControl};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::Vec3;

/// The DEM system as the protocols see it. Wall index `w`: 0 = x_lo, 1 = x_hi, 2 = y_lo,
/// 3 = y_hi, 4 = z_lo, 5 = z_hi.
pub trait Rig: Clone {
    /// Time step, s.
    fn dt(&self) -> f64;
    /// Advances `n` time steps with the current wall controls.
    fn step(&mut self, n: u64) -> Result<()>;
    /// Sets how each wall is driven (the kernel's controls; speeds inward positive).
    fn set_wall_controls(&mut self, c: [WallControl; 6]);
    /// Sets the stress servo's constants.
    fn set_servo(&mut self, servo: ServoParams);
    /// Inner faces of the walls: (smallest, largest) coordinates, m.
    fn walls(&self) -> (Vec3, Vec3);
    /// Normal force of each wall on the particles, compressive positive, N.
    fn wall_forces(&self) -> [f64; 6];
    /// Translational kinetic energy of the particles, J.
    fn kinetic_energy(&self) -> f64;
    /// Sets every particle velocity (and angular velocity) to zero.
    fn zero_velocities(&mut self);
    /// Replaces the particle–particle contact law (histories are kept).
    fn set_contact_model(&mut self, m: ContactLaw);
    /// Sets the interparticle friction coefficient.
    fn set_friction(&mut self, mu: f64);
    /// The current picture of the system.
    fn snapshot(&self) -> Snapshot;
    /// Sets the overlap watchdog limit (fraction of the particle size); rigs without a
    /// watchdog ignore it.
    fn set_overlap_limit(&mut self, _fraction: f64) {}
}

/// Parameters of the protocols. Defaults: the paper's values where it gives them, otherwise
/// ours (stated in each field's doc).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProtocolConfig {
    /// Confining stress σ0, Pa (paper: 100 kPa).
    pub confining: f64,
    /// Box void ratio the gas is compressed to before cycling (paper: 0.6).
    pub initial_void_ratio: f64,
    /// Wall displacement per step while compressing the gas, in units of d50 (ours).
    pub gas_wall_step: f64,
    /// Interparticle friction while the gas is compressed (ours: 0, so that the packing can
    /// reach the target void ratio; the paper's friction applies from the cycling on).
    pub gas_friction: f64,
    /// The gas compression also stops when a wall stress exceeds this, Pa (ours: 10 σ0): a
    /// packing that jams above the target void ratio is left there for the servo.
    pub gas_stress_cap: f64,
    /// Cycling with periodic velocity zeroing: total steps (ours).
    pub cycle_steps: u64,
    /// Steps between velocity zeroings (ours).
    pub zero_interval: u64,
    /// Interparticle friction from the cycling of step (a) through the consolidations (b)–(d);
    /// absent (the default) = the material friction, as the paper states no other. Shear
    /// always uses the material friction. A study switch: `prep_friction = 0.0` gives the
    /// densest (frictionless) consolidation the protocol can reach.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prep_friction: Option<f64>,
    /// Overlap watchdog limit (fraction of the particle size) from the gas compression through
    /// step (b); absent (the default) = the DEM default throughout. A study switch: with
    /// `gas_stress_cap` out of reach it lets step (a) end at `initial_void_ratio` whatever the
    /// overlaps, the paper's "induced particle overlap is not considered".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub prep_overlap_limit: Option<f64>,
    /// Overlap watchdog limit (fraction of the particle size) during shear; absent (the
    /// default) = the DEM default, 0.1. A soft spring carries a strong force chain at a large
    /// overlap: G3-LS2 (3e4 N/m) at 5000 grains reaches 10 % of a grain's size near the peak
    /// (fn ≈ 0.9 N, 13 ⟨fn⟩). A check, not physics: it changes no bit of a shear that does not
    /// trip, so a run may be resumed with another value (the manifest does not compare it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shear_overlap_limit: Option<f64>,
    /// Servo relaxation factor α in (0, 1] (ours).
    pub servo_alpha: f64,
    /// Servo integral gain γ per step in [0, 1] (ours: 0.002, see
    /// `curvdem_kernels::dem::wall`; 0 = the proportional servo).
    pub servo_integral: f64,
    /// Largest wall displacement per step under the servo, units of d50 (ours).
    pub max_wall_step: f64,
    /// Steps between servo updates.
    pub control_interval: u64,
    /// Consolidation ends when every wall stress is within this fraction of σ0 ...
    pub iso_tolerance: f64,
    /// ... and the contact-stress p (with wall contacts) agrees with the wall p within this
    /// fraction (a measure of static equilibrium) ...
    pub iso_stress_agreement: f64,
    /// ... at `iso_checks` consecutive checks, `iso_check_interval` steps apart.
    pub iso_checks: u32,
    /// Steps between consolidation checks.
    pub iso_check_interval: u64,
    /// Step budget of one consolidation phase; exceeding it is an error.
    pub iso_max_steps: u64,
    /// Axial strain rate ε̇, 1/s (paper: 0.01/s).
    pub strain_rate: f64,
    /// Step budget of one shear run (one specimen, one loading path), ours: 1e8, ≈ 120 times
    /// the paper's ≈ 8.4e5 steps (G1, 0.01/s to 40 %). A scene whose projected shear steps
    /// `final_strain/(strain_rate·dt)` exceed it is refused before the first step; raise it
    /// (or `curvdem triaxial --max-steps N`) to run longer.
    pub max_shear_steps: u64,
    /// Final axial strain |εz| (paper: 0.40).
    pub final_strain: f64,
    /// Intermediate principal stress ratio of the true-triaxial path (paper: 0.5).
    pub b: f64,
    /// Record interval in axial strain (ours: 0.002) ...
    pub record_strain: f64,
    /// ... and the finer interval used below `fine_until` for the small-strain figure.
    pub record_strain_fine: f64,
    /// Axial strain below which the fine interval is used.
    pub fine_until: f64,
}

impl Default for ProtocolConfig {
    fn default() -> Self {
        ProtocolConfig {
            confining: 100e3,
            initial_void_ratio: 0.6,
            gas_wall_step: 5e-5,
            gas_friction: 0.0,
            gas_stress_cap: 1e6,
            cycle_steps: 4000,
            zero_interval: 200,
            prep_friction: None,
            prep_overlap_limit: None,
            shear_overlap_limit: None,
            servo_alpha: 0.5,
            servo_integral: SERVO_INTEGRAL,
            max_wall_step: 1e-4,
            control_interval: 1,
            iso_tolerance: 0.01,
            iso_stress_agreement: 0.03,
            iso_checks: 5,
            iso_check_interval: 500,
            iso_max_steps: 2_000_000,
            strain_rate: 0.01,
            max_shear_steps: 100_000_000,
            final_strain: 0.40,
            b: 0.5,
            record_strain: 0.002,
            record_strain_fine: 0.0002,
            fine_until: 0.01,
        }
    }
}

impl ProtocolConfig {
    /// Checks every field; errors name the field and its valid range.
    pub fn validate(&self) -> Result<()> {
        let pos = |name: &str, v: f64| if v > 0.0 && v.is_finite() { Ok(()) } else { Err(Error::range(name, v, format!("0 < {name} < inf"))) };
        pos("confining", self.confining)?;
        pos("initial_void_ratio", self.initial_void_ratio)?;
        pos("gas_wall_step", self.gas_wall_step)?;
        pos("gas_stress_cap", self.gas_stress_cap)?;
        if !(self.gas_friction >= 0.0 && self.gas_friction.is_finite()) {
            return Err(Error::range("gas_friction", self.gas_friction, "0 <= gas_friction < inf"));
        }
        if let Some(f) = self.prep_friction {
            if !(f >= 0.0 && f.is_finite()) {
                return Err(Error::range("prep_friction", f, "0 <= prep_friction < inf"));
            }
        }
        if let Some(f) = self.prep_overlap_limit {
            if !(f > 0.0 && f <= 1.0) {
                return Err(Error::range("prep_overlap_limit", f, "0 < prep_overlap_limit <= 1"));
            }
        }
        if let Some(f) = self.shear_overlap_limit {
            if !(f > 0.0 && f <= 1.0) {
                return Err(Error::range("shear_overlap_limit", f, "0 < shear_overlap_limit <= 1"));
            }
        }
        pos("max_wall_step", self.max_wall_step)?;
        pos("strain_rate", self.strain_rate)?;
        pos("record_strain", self.record_strain)?;
        pos("record_strain_fine", self.record_strain_fine)?;
        pos("iso_tolerance", self.iso_tolerance)?;
        pos("iso_stress_agreement", self.iso_stress_agreement)?;
        if !(self.servo_alpha > 0.0 && self.servo_alpha <= 1.0) {
            return Err(Error::range("servo_alpha", self.servo_alpha, "0 < servo_alpha <= 1"));
        }
        if !(self.servo_integral >= 0.0 && self.servo_integral <= 1.0) {
            return Err(Error::range("servo_integral", self.servo_integral, "0 <= servo_integral <= 1"));
        }
        if !(self.final_strain > 0.0 && self.final_strain < 1.0) {
            return Err(Error::range("final_strain", self.final_strain, "0 < final_strain < 1"));
        }
        if !(0.0..=1.0).contains(&self.b) {
            return Err(Error::range("b", self.b, "0 <= b <= 1"));
        }
        if !(self.fine_until >= 0.0) {
            return Err(Error::range("fine_until", self.fine_until, "0 <= fine_until"));
        }
        for (n, v) in [("zero_interval", self.zero_interval), ("control_interval", self.control_interval), ("iso_check_interval", self.iso_check_interval), ("iso_max_steps", self.iso_max_steps), ("max_shear_steps", self.max_shear_steps)] {
            if v == 0 { return Err(Error::range(n, 0, format!("1 <= {n}"))); }
        }
        if self.iso_checks == 0 { return Err(Error::range("iso_checks", 0, "1 <= iso_checks")); }
        Ok(())
    }
}

/// How one axis is driven.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisControl {
    /// Walls at rest.
    Fixed,
    /// Constant true strain rate `−d ln H/dt = rate` (positive compresses).
    Strain(f64),
    /// Both walls servo-controlled to this stress, Pa.
    Stress(f64),
    /// Both walls move inward at this speed, m/s.
    Close(f64),
}

/// The loading paths of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Loading {
    /// Axisymmetric compression: z strain-controlled (compression), x and y at σ0.
    Compression,
    /// Axisymmetric extension: z strain-controlled (extension), x and y at σ0.
    Extension,
    /// True triaxial compression at constant b: z compressed, y at σ0 = σ3,
    /// x servo-controlled to σ2 = σ3 + b (σz − σ3).
    ConstantB,
}

impl Loading {
    /// Parses `compression`, `extension`, `b` / `constant-b`.
    pub fn parse(s: &str) -> Result<Loading> {
        match s.to_ascii_lowercase().as_str() {
            "compression" | "tc" => Ok(Loading::Compression),
            "extension" | "te" => Ok(Loading::Extension),
            "b" | "constant-b" | "true-triaxial" => Ok(Loading::ConstantB),
            _ => Err(Error::input("loading", format!("must be compression, extension or constant-b, got `{s}`"))),
        }
    }
    /// A short name used in file names.
    pub fn name(self) -> &'static str {
        match self {
            Loading::Compression => "compression",
            Loading::Extension => "extension",
            Loading::ConstantB => "constant-b",
        }
    }
}

/// The kernel's wall controls for the given axis controls (wall `2a` the lower, `2a + 1` the
/// upper wall of axis `a`).
pub fn wall_controls(ctl: [AxisControl; 3]) -> [WallControl; 6] {
    core::array::from_fn(|w| match ctl[w / 2] {
        AxisControl::Fixed => WallControl::Fixed,
        AxisControl::Strain(rate) => WallControl::StrainRate(rate),
        AxisControl::Stress(target) => WallControl::Stress(target),
        AxisControl::Close(speed) => WallControl::Velocity(speed),
    })
}

/// The kernel servo's constants for the rig's current time step: α, `v_max = max_wall_step ·
/// d50 / Δt`, γ.
pub fn servo_params<R: Rig>(rig: &R, cfg: &ProtocolConfig, d50: f64) -> ServoParams {
    ServoParams { alpha: cfg.servo_alpha, max_velocity: cfg.max_wall_step * d50 / rig.dt(), integral: cfg.servo_integral }
}

/// Default integral gain of the servo per step. Chosen from the measured lateral-stress bias of
/// drained compressions (`reference/lab/servo/`): on 1000 G1 spheres at 0.02/s the
/// proportional servo (γ = 0) holds the lateral walls 6.5 % (HM) and 9.1 % (LS1) above σ0,
/// γ = 0.002 0.34 % and 0.72 %; on 5000 spheres at 0.01/s +0.1 % (std 0.44 %). Its time
/// constant, ≈ 1000 steps, is short against the ~10⁵–10⁶ steps of a shear and long against a
/// contact's period (~20 steps), so it adds no oscillation.
pub const SERVO_INTEGRAL: f64 = 0.002;

/// A record falls due when |εz| is within this of the scheduled strain: the strain is a log of
/// wall positions accumulated in steps of ~1e-7, so 1e-12 only absorbs round-off.
pub const RECORD_STRAIN_SLACK: f64 = 1e-12;

/// Progress of a phase, for the progress bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress<'a> {
    /// Phase name.
    pub phase: &'a str,
    /// Steps done in this phase.
    pub steps: u64,
    /// Fraction done in [0, 1] when known.
    pub fraction: Option<f64>,
    /// A short status text (e.g. `p = 99.8 kPa`).
    pub status: String,
}

/// What a phase reports back.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseResult {
    /// Steps used.
    pub steps: u64,
    /// The last record.
    pub last: Record,
}

fn advance<R: Rig>(rig: &mut R, ctl: [AxisControl; 3], n: u64) -> Result<()> {
    rig.set_wall_controls(wall_controls(ctl));
    rig.step(n)
}

/// Where a preparation phase stands: what an interrupted phase needs to continue bit for bit
/// from a checkpoint of the rig (the rig itself carries the friction, contact law, servo and
/// wall state a phase sets up).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PhaseCursor {
    /// The phase's set-up (friction, contact law, servo) is done.
    pub started: bool,
    /// Steps done in the phase.
    pub steps: u64,
    /// Consolidation: consecutive checks within tolerance.
    pub checks_ok: u32,
    /// Gas compression: the box volume at the start, m³ (for the progress fraction).
    pub v_start: f64,
}

/// Step (a), first half: with friction `gas_friction`, all six walls close at
/// `gas_wall_step · d50` per step until the box void ratio reaches `initial_void_ratio` (or a
/// wall stress exceeds `gas_stress_cap`); then the walls stop and `friction` is restored.
pub fn compress_gas<R: Rig>(rig: &mut R, cfg: &ProtocolConfig, friction: f64, d50: f64, progress: &mut dyn FnMut(&Progress)) -> Result<PhaseResult> {
    let r = compress_gas_until(rig, cfg, friction, d50, &mut PhaseCursor::default(), u64::MAX, progress)?;
    Ok(r.expect("a phase without a pause ends with its result"))
}

/// [`compress_gas`] from `cursor`, pausing (`Ok(None)`) at the first chunk boundary at or after
/// `pause_at` steps of the phase; resumed with the same cursor and the rig as it was, it takes
/// the same steps as an uninterrupted phase.
pub fn compress_gas_until<R: Rig>(
    rig: &mut R,
    cfg: &ProtocolConfig,
    friction: f64,
    d50: f64,
    cursor: &mut PhaseCursor,
    pause_at: u64,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Option<PhaseResult>> {
    if !cursor.started {
        rig.set_friction(cfg.gas_friction);
        let (lo, hi) = rig.walls();
        let e = hi - lo;
        *cursor = PhaseCursor { started: true, v_start: e.x * e.y * e.z, ..PhaseCursor::default() };
    }
    let vs = rig.snapshot().solid_volume();
    let target_v = vs * (1.0 + cfg.initial_void_ratio);
    let speed = cfg.gas_wall_step * d50 / rig.dt();
    const CHUNK: u64 = 100;
    loop {
        let (lo, hi) = rig.walls();
        let e = hi - lo;
        let v = e.x * e.y * e.z;
        if v <= target_v || rig.snapshot_wall_stress().iter().any(|&x| x > cfg.gas_stress_cap) { break; }
        if cursor.steps >= pause_at { return Ok(None); }
        // Final chunk: shorten so the walls stop at the target volume (cube: L³ = target).
        let l_target = target_v.cbrt();
        let gap = 0.5 * (e.x.min(e.y).min(e.z) - l_target).max(0.0);
        let n = ((gap / (speed * rig.dt())).ceil() as u64).clamp(1, CHUNK);
        advance(rig, [AxisControl::Close(speed); 3], n)?;
        cursor.steps += n;
        let frac = ((cursor.v_start - v) / (cursor.v_start - target_v)).clamp(0.0, 1.0);
        progress(&Progress { phase: "gas", steps: cursor.steps, fraction: Some(frac), status: format!("e = {:.3}", v / vs - 1.0) });
        if cursor.steps > cfg.iso_max_steps { return Err(Error::not_reached("gas compression", format!("exceeded iso_max_steps = {}", cfg.iso_max_steps))); }
    }
    rig.set_wall_controls([WallControl::Fixed; 6]);
    rig.set_friction(friction);
    let s = rig.snapshot();
    Ok(Some(PhaseResult { steps: cursor.steps, last: make_record("gas", cursor.steps, &s, None, 0.0, rig.kinetic_energy()) }))
}

/// Step (a), second half: fixed walls, velocities zeroed every `zero_interval` steps.
pub fn cycle<R: Rig>(rig: &mut R, cfg: &ProtocolConfig, progress: &mut dyn FnMut(&Progress)) -> Result<PhaseResult> {
    let r = cycle_until(rig, cfg, &mut PhaseCursor::default(), u64::MAX, progress)?;
    Ok(r.expect("a phase without a pause ends with its result"))
}

/// [`cycle`] from `cursor`, pausing (`Ok(None)`) at the first zeroing at or after `pause_at`
/// steps of the phase (see [`compress_gas_until`]).
pub fn cycle_until<R: Rig>(rig: &mut R, cfg: &ProtocolConfig, cursor: &mut PhaseCursor, pause_at: u64, progress: &mut dyn FnMut(&Progress)) -> Result<Option<PhaseResult>> {
    if !cursor.started {
        rig.set_wall_controls([WallControl::Fixed; 6]);
        *cursor = PhaseCursor { started: true, ..PhaseCursor::default() };
    }
    while cursor.steps < cfg.cycle_steps {
        if cursor.steps >= pause_at { return Ok(None); }
        let n = cfg.zero_interval.min(cfg.cycle_steps - cursor.steps);
        rig.step(n)?;
        rig.zero_velocities();
        cursor.steps += n;
        progress(&Progress { phase: "cycle", steps: cursor.steps, fraction: Some(cursor.steps as f64 / cfg.cycle_steps as f64), status: String::new() });
    }
    let s = rig.snapshot();
    Ok(Some(PhaseResult { steps: cursor.steps, last: make_record("cycle", cursor.steps, &s, None, 0.0, rig.kinetic_energy()) }))
}

/// Steps (b)–(d): isotropic consolidation to σ0 by the servo with the given contact model.
/// Ends when all wall stresses are within `iso_tolerance` of σ0 and the contact-stress p agrees
/// with the wall p within `iso_stress_agreement`, at `iso_checks` consecutive checks.
pub fn consolidate<R: Rig>(rig: &mut R, model: ContactLaw, name: &str, cfg: &ProtocolConfig, d50: f64, progress: &mut dyn FnMut(&Progress)) -> Result<PhaseResult> {
    consolidate_to(rig, model, name, cfg, d50, [cfg.confining; 3], progress)
}

/// [`consolidate`] with a servo target per axis (x, y, z), Pa: the same servo, checks and
/// criteria, each wall's stress judged against its own axis's target (`iso_tolerance`), the
/// contact-stress p against the wall p. [`consolidate`] is `targets = [σ0; 3]`; another
/// target serves the cross-code suite's perturbation study (a lateral target off by 5 %).
pub fn consolidate_to<R: Rig>(rig: &mut R, model: ContactLaw, name: &str, cfg: &ProtocolConfig, d50: f64, targets: [f64; 3], progress: &mut dyn FnMut(&Progress)) -> Result<PhaseResult> {
    let r = consolidate_until(rig, model, name, cfg, d50, targets, &mut PhaseCursor::default(), u64::MAX, progress)?;
    Ok(r.expect("a phase without a pause ends with its result"))
}

/// [`consolidate_to`] from `cursor`, pausing (`Ok(None)`) at the first check at or after
/// `pause_at` steps of the phase (see [`compress_gas_until`]).
#[allow(clippy::too_many_arguments)]
pub fn consolidate_until<R: Rig>(
    rig: &mut R,
    model: ContactLaw,
    name: &str,
    cfg: &ProtocolConfig,
    d50: f64,
    targets: [f64; 3],
    cursor: &mut PhaseCursor,
    pause_at: u64,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Option<PhaseResult>> {
    for (a, t) in targets.iter().enumerate() {
        if !(*t > 0.0 && t.is_finite()) {
            return Err(Error::range(["targets[0]", "targets[1]", "targets[2]"][a], *t, "0 < target < inf"));
        }
    }
    if !cursor.started {
        rig.set_contact_model(model);
        rig.set_servo(servo_params(rig, cfg, d50));
        *cursor = PhaseCursor { started: true, ..PhaseCursor::default() };
    }
    let ctl = targets.map(AxisControl::Stress);
    loop {
        if cursor.steps >= pause_at { return Ok(None); }
        advance(rig, ctl, cfg.iso_check_interval)?;
        cursor.steps += cfg.iso_check_interval;
        let s = rig.snapshot();
        let w = s.wall_stress();
        let worst = w.iter().zip(&targets).map(|(x, t)| (x / t - 1.0).abs()).fold(0.0, f64::max);
        let (p, _) = measures::p_q(&measures::full_stress(&s));
        let pw = (w[0] + w[1] + w[2]) / 3.0;
        let agree = if pw > 0.0 { (p / pw - 1.0).abs() } else { f64::INFINITY };
        cursor.checks_ok = if worst < cfg.iso_tolerance && agree < cfg.iso_stress_agreement { cursor.checks_ok + 1 } else { 0 };
        progress(&Progress {
            phase: name,
            steps: cursor.steps,
            fraction: None,
            status: format!("p_wall = {:.1} kPa, p = {:.1} kPa, e = {:.4}", pw / 1e3, p / 1e3, s.box_volume() / s.solid_volume() - 1.0),
        });
        if cursor.checks_ok >= cfg.iso_checks {
            rig.set_wall_controls([WallControl::Fixed; 6]);
            return Ok(Some(PhaseResult { steps: cursor.steps, last: make_record(name, cursor.steps, &s, None, 0.0, rig.kinetic_energy()) }));
        }
        if cursor.steps >= cfg.iso_max_steps {
            return Err(Error::not_reached(
                name,
                format!(
                    "consolidation did not settle within iso_max_steps = {} (worst wall stress error {:.2} %, p_contact/p_wall − 1 = {:.2} %)",
                    cfg.iso_max_steps,
                    100.0 * worst,
                    100.0 * agree
                ),
            ));
        }
    }
}

/// The state of a shear phase; serialisable so that an interrupted run can resume.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShearState {
    /// Loading path.
    pub loading: Loading,
    /// Height and volume at the start of shear.
    pub strain_ref: StrainRef,
    /// Steps done.
    pub steps: u64,
    /// |εz| at which the next record is due.
    pub next_record: f64,
    /// True once the final strain is reached.
    pub done: bool,
}

impl ShearState {
    /// The start of shear from the rig's current box.
    pub fn start<R: Rig>(rig: &R, loading: Loading) -> Self {
        let (lo, hi) = rig.walls();
        let e = hi - lo;
        ShearState { loading, strain_ref: StrainRef { h0: e.z, v0: e.x * e.y * e.z }, steps: 0, next_record: 0.0, done: false }
    }
    /// Current axial strain ln(H0/H) (compression positive).
    pub fn axial_strain<R: Rig>(&self, rig: &R) -> f64 {
        let (lo, hi) = rig.walls();
        (self.strain_ref.h0 / (hi.z - lo.z)).ln()
    }
}

/// The axis controls of a loading path given the current wall stresses.
pub fn shear_controls(loading: Loading, cfg: &ProtocolConfig, wall_stress: [f64; 3]) -> [AxisControl; 3] {
    let s0 = cfg.confining;
    match loading {
        Loading::Compression => [AxisControl::Stress(s0), AxisControl::Stress(s0), AxisControl::Strain(cfg.strain_rate)],
        Loading::Extension => [AxisControl::Stress(s0), AxisControl::Stress(s0), AxisControl::Strain(-cfg.strain_rate)],
        Loading::ConstantB => {
            let s2 = s0 + cfg.b * (wall_stress[2] - s0).max(0.0);
            [AxisControl::Stress(s2), AxisControl::Stress(s0), AxisControl::Strain(cfg.strain_rate)]
        }
    }
}

/// Runs (or resumes) a shear phase until |εz| reaches `final_strain` or `max_steps` more steps
/// have been done (then returns with `state.done == false`, e.g. to write a checkpoint).
/// `record` receives every record.
#[allow(clippy::too_many_arguments)]
pub fn shear<R: Rig>(
    rig: &mut R,
    state: &mut ShearState,
    cfg: &ProtocolConfig,
    d50: f64,
    density: f64,
    max_steps: u64,
    record: &mut dyn FnMut(&Record) -> Result<()>,
    progress: &mut dyn FnMut(&Progress),
) -> Result<()> {
    let name = state.loading.name();
    rig.set_servo(servo_params(rig, cfg, d50));
    let mut done_here = 0u64;
    while done_here < max_steps {
        let ez = state.axial_strain(rig).abs();
        if ez + RECORD_STRAIN_SLACK >= state.next_record || ez >= cfg.final_strain {
            let s = rig.snapshot();
            let (p, _) = measures::p_q(&measures::contact_stress(&s));
            let inertial = measures::inertial_number(cfg.strain_rate, d50, density, p);
            let r = make_record(name, state.steps, &s, Some(state.strain_ref), inertial, rig.kinetic_energy());
            record(&r)?;
            let di = if ez < cfg.fine_until { cfg.record_strain_fine } else { cfg.record_strain };
            state.next_record = ((ez / di).floor() + 1.0) * di;
            progress(&Progress {
                phase: name,
                steps: state.steps,
                fraction: Some((ez / cfg.final_strain).min(1.0)),
                status: format!("εz = {:.4}, q/p = {:.3}, εv = {:.4}", r.ez, r.qp, r.ev),
            });
            if ez >= cfg.final_strain {
                state.done = true;
                rig.set_wall_controls([WallControl::Fixed; 6]);
                return Ok(());
            }
        }
        let w = rig.snapshot_wall_stress();
        let ctl = shear_controls(state.loading, cfg, w);
        rig.set_wall_controls(wall_controls(ctl));
        rig.step(cfg.control_interval)?;
        state.steps += cfg.control_interval;
        done_here += cfg.control_interval;
    }
    Ok(())
}

/// Cheap wall stresses (no contact list), for controllers.
pub trait WallStress {
    /// Wall stress per axis, Pa.
    fn snapshot_wall_stress(&self) -> [f64; 3];
}

impl<R: Rig> WallStress for R {
    fn snapshot_wall_stress(&self) -> [f64; 3] {
        let (lo, hi) = self.walls();
        let e = hi - lo;
        let area = [e.y * e.z, e.x * e.z, e.x * e.y];
        let f = self.wall_forces();
        [0.5 * (f[0] + f[1]) / area[0], 0.5 * (f[2] + f[3]) / area[1], 0.5 * (f[4] + f[5]) / area[2]]
    }
}
