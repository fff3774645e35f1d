//! `curvdem study stability`: for each method with a known failure, the region of its
//! parameters where it is accurate, where it degrades and where it fails, the error measured
//! in each, and the failure's name as the code reports it (an error, a watchdog trip, or none).
//!
//! Six maps, each classified by the thresholds below (`*_ACCURATE`: at most this is accurate;
//! `*_DEGRADED`: at most this is degraded; above it, failed):
//!
//! 1. **Servo oscillation** (`stability_servo.csv`): the consolidated G1-HM specimen of the
//!    `study dt` preparation (300 spheres) in triaxial compression (the laboratory's strain
//!    rate, lateral walls servo-controlled to σ0) for `servo_strain`, once per relaxation
//!    factor α × integral gain γ of the kernel servo (`dem::ServoParams`). Over the second half
//!    of the run, each lateral wall's stress is sampled every step; the error is the largest
//!    over the four walls of the rms of `σ/σ0 − 1` (bias and oscillation together, also
//!    reported apart: `|mean − 1|` and the rms about the mean). α > 1 is refused by the kernel
//!    (its `servo.alpha` error is the row's diagnostic).
//! 2. **LS2 small-overlap validity** (`stability_overlap.csv`): the consolidated G3-LS2
//!    specimen (300 superellipsoids, LS2 from the HM configuration) isotropically servo-loaded
//!    from σ0 to each confining stress for `overlap_steps` steps; the error is the largest
//!    overlap over the particle size, over every contact (particle pairs: the smaller size;
//!    walls: the particle's) and every 100th step. The overlap watchdog (`max_overlap_fraction`,
//!    the kernel's `DEM_MAX_OVERLAP_FRACTION` = 0.1) stops a run: its message is the failure.
//!    LS1 at the same stresses for contrast.
//! 3. **Zero curvature on flat faces** (`stability_flat.csv`): two paper-family
//!    superellipsoids (η = 1, block exponent ε, radius r) face to face at the surface point a
//!    distance `s r` from the face centre along the face's diagonal (`x = y = s r/√2`, `z` on
//!    the surface; on a meridian plane `x = 0` or `y = 0` the curvature across it vanishes for
//!    every ε < 1, a line the floor also covers), pressed by `flat_overlap` of the radius with the paper's
//!    material; the elliptical HM normal force from the raw curvatures and from the curvatures
//!    the DEM loop uses (`CurvatureLimits::apply`, the default floor `CURVATURE_FLOOR_FACTOR /
//!    r_max`), each also over the force of two spheres of radius r. The error is how far the
//!    raw force lies above the floored one, `F_raw/F_floor − 1`; curvatures too flat or too
//!    unequal are refused by the kernel (`beta` above 1e8, `rho_sum` = 0 at an exactly flat
//!    face), an infinite error.
//! 4. **Rotation drift of elongated bodies** (`stability_spin.csv`): a torque-free
//!    prolate ellipsoid (`rx = ry = r`, `rz = η r`) spinning with `|ω| = 1 rad/s` at 30° from its
//!    long axis, advanced by the loop's rotation step (`dem::rotation::dlm_step`) through
//!    `spin_angle` rad of rotation, against the exact torque-free symmetric top (Landau &
//!    Lifshitz §33: `q(t) = q_L(|L| t/I1) ⊗ q0 ⊗ q_z((1/I3 − 1/I1) L3 t)`); the error is the
//!    angle between the two orientations at the end; the energy drift is reported beside it.
//! 5. **Naive D1/D2 cancellation** (read from `special_naive_d.csv`, committed by the elliptic
//!    kernels' accuracy chart): the relative error of `(K − E)/m` and `((1 − m)K − E)/m` formed
//!    naively, against the parameter m of the contact ellipse (m → 0: near-circular contacts).
//! 6. **Newton failure on blocky or pointed shapes** (read from `contact_convergence.csv`,
//!    `examples/contact_convergence_map.rs`): per (ε, η) of the superellipsoid pair, the
//!    fraction of cold solves that did not give the right contact, and the largest relative
//!    overlap error.
//!
//! `stability_map.csv` summarises them: one row per failure, the parameters swept, the three
//! regions as the points measured in each, the largest error in each and the diagnostic.

use std::path::{Path, PathBuf};

use curvdem_kernels::dem::rotation::{dlm_step, rotational_energy};
use curvdem_kernels::dem::{ServoParams, WallControl, World};
use curvdem_kernels::phys::{hertz_mindlin_elliptic, hertz_mindlin_sphere, ContactCurvatures, ElasticMaterial};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::tol::DEM_MAX_OVERLAP_FRACTION;
use curvdem_kernels::{Method, Quat, Vec3};
use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::error::{Error, Result};
use crate::protocol::{servo_params, Rig};
use crate::specimen::Group;
use crate::triaxial::{ModelName, TriaxialScene};
use crate::world_rig::DemRig;

use super::dt::{csv_bytes, parallel, prepare_specimens};
use super::CpuClock;

/// Servo: rms of `σlat/σ0 − 1` at most this is accurate. The laboratory's own tolerance on a
/// consolidated wall stress (`ProtocolConfig::iso_tolerance` = 0.01): a servo that holds σ0
/// within it is as good as the protocol asks.
pub const SERVO_ACCURATE: f64 = 0.01;
/// Servo: at most this is degraded, above it failed: 10 % of σ0, an order above the
/// protocol's tolerance and above the proportional servo's documented bias (2–9 %,
/// `dem::wall`): the lateral stress is no longer the imposed σ3.
pub const SERVO_DEGRADED: f64 = 0.10;
/// LS2: largest overlap over size at most this is accurate: 1 %, the reference overlap of the
/// kernels' HM critical-step estimate (`tol::DEM_HM_REFERENCE_OVERLAP`), above which the
/// small-overlap picture (contact at one point, the grain volume undisturbed) is no longer
/// the typical contact's.
pub const OVERLAP_ACCURATE: f64 = 0.01;
/// LS2: at most this is degraded; the run fails where the overlap watchdog trips, at the
/// kernel's default `max_overlap_fraction` (0.1).
pub const OVERLAP_DEGRADED: f64 = DEM_MAX_OVERLAP_FRACTION;
/// Flat faces: `F_raw/F_floor − 1` at most this is accurate: the floor does not act (0
/// exactly) or changes the force below the HM chain's own accuracy (`tol::CHAIN_STIFFNESS_REL`
/// = 3e-8, rounded up to 1e-6).
pub const FLAT_ACCURATE: f64 = 1e-6;
/// Flat faces: at most this is degraded (the raw force at most 10× the floored one, the same
/// factor as the floor's own bound on a face-to-face force over two spheres of radius
/// `r_max`); beyond it, or where the kernel refuses the raw curvatures, the raw Hertz force
/// has failed: it grows without bound toward the flat face (`R* = 1/(A + B) → ∞`), and the
/// floor's force replaces it.
pub const FLAT_DEGRADED: f64 = 9.0;
/// Rotation: orientation error at the end at most this is accurate (1 mrad: below the angular
/// resolution of the fabric measures, which bin orientations by degrees).
pub const SPIN_ACCURATE: f64 = 1e-3;
/// Rotation: at most this is degraded (0.1 rad ≈ 6°, a bin of the fabric histograms), beyond
/// it the orientation is lost.
pub const SPIN_DEGRADED: f64 = 0.1;
/// D1/D2: relative error at most this is accurate: the accurate kernels' tolerance
/// (`reference/vectors/elliptic.csv`, 1e-14 relative, the README's verification table).
pub const D_ACCURATE: f64 = 1e-14;
/// D1/D2: at most this is degraded: the paper's own approximations are within 5.9e-6 of D2
/// (`special_naive_d.csv`, `paper_D2`); an error no larger than the paper's printed formulas is
/// usable, a larger one is not.
pub const D_DEGRADED: f64 = 1e-5;
/// Contact solver: largest relative overlap error at most this is accurate (the solver study's
/// measured error at the default stopping angle is ~1e-8; 1e-6 leaves two decades).
pub const NEWTON_ACCURATE: f64 = 1e-6;
/// Contact solver: at most this relative overlap error, with every cold solve right, is
/// degraded (10 % of the overlap); a wrong solve (`converged_fraction < 1`) or a larger error
/// is a failure.
pub const NEWTON_DEGRADED: f64 = 0.1;

/// Where a measured error falls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Class {
    /// Within the accurate bound.
    Accurate,
    /// Between the bounds.
    Degraded,
    /// Above the degraded bound, or stopped by the code.
    Failed,
}

impl Class {
    /// The class of `error` for the bounds (`accurate <= degraded`); a NaN error is a failure.
    pub fn of(error: f64, accurate: f64, degraded: f64) -> Class {
        if error <= accurate {
            Class::Accurate
        } else if error <= degraded {
            Class::Degraded
        } else {
            Class::Failed
        }
    }
    /// `accurate`, `degraded`, `failed`.
    pub fn name(self) -> &'static str {
        match self {
            Class::Accurate => "accurate",
            Class::Degraded => "degraded",
            Class::Failed => "failed",
        }
    }
}

/// The study's inputs (the defaults are the committed maps').
#[derive(Clone, Debug)]
pub struct StabilityStudy {
    /// Grains per specimen (default 300).
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
    /// Where the specimens are prepared (shared with `study dt`; reused when present).
    pub work: PathBuf,
    /// Where the committed D1/D2 and convergence CSVs are read (default `reference/charts`).
    pub charts: PathBuf,
    /// Servo relaxation factors α studied (each in (0, 1]; one above 1 shows the refusal).
    pub servo_alphas: Vec<f64>,
    /// Servo integral gains γ studied, each in [0, 1].
    pub servo_integrals: Vec<f64>,
    /// Axial strain of each servo run, in (0, 0.05].
    pub servo_strain: f64,
    /// Confining stresses of the overlap map, Pa.
    pub overlap_stresses: Vec<f64>,
    /// Steps of each overlap run, in [100, 1e7].
    pub overlap_steps: u64,
    /// Block exponents ε of the flat-face map, each in (0, 1].
    pub flat_eps: Vec<f64>,
    /// Distances of the contact point from the face centre along its diagonal, in units of
    /// the radius, each in [0, 1).
    pub flat_offsets: Vec<f64>,
    /// Overlap of the flat-face contact over the radius, in (0, 0.1].
    pub flat_overlap: f64,
    /// Aspect ratios η of the spinning body, each in [1, 10].
    pub spin_aspects: Vec<f64>,
    /// Rotation per step |ω| Δt, rad, each in (0, 2].
    pub spin_steps: Vec<f64>,
    /// Total rotation |ω| T of each spin run, rad, in (0, 1e4].
    pub spin_angle: f64,
    /// No progress lines.
    pub quiet: bool,
    /// Worker threads for the DEM runs, in [1, 64].
    pub threads: usize,
}

impl Default for StabilityStudy {
    fn default() -> Self {
        StabilityStudy {
            particles: 300,
            seed: 1,
            work: PathBuf::from("study-work"),
            charts: PathBuf::from("reference/charts"),
            servo_alphas: vec![0.1, 0.25, 0.5, 1.0, 1.5],
            servo_integrals: vec![0.0, 0.002, 0.02, 0.1, 0.3, 1.0],
            servo_strain: 0.002,
            overlap_stresses: vec![1e5, 2e5, 3e5, 5e5, 7e5, 1e6, 2e6, 4e6, 8e6],
            overlap_steps: 20_000,
            flat_eps: vec![1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1],
            flat_offsets: vec![0.0, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9],
            flat_overlap: 1e-3,
            spin_aspects: vec![1.0, 1.25, 1.5, 2.0, 3.0, 5.0],
            spin_steps: vec![1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0],
            spin_angle: 100.0,
            quiet: false,
            threads: 2,
        }
    }
}

impl StabilityStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.particles < crate::triaxial::MIN_PARTICLES { return Err(Error::range("particles", self.particles, format!("{} <= particles", crate::triaxial::MIN_PARTICLES))); }
        let each = |name: &str, v: &[f64], ok: &dyn Fn(f64) -> bool, range: &str| -> Result<()> {
            if v.is_empty() { return Err(Error::input(name, "give at least one value")); }
            for &x in v {
                if !ok(x) { return Err(Error::range(name, x, range)); }
            }
            Ok(())
        };
        each("servo_alphas", &self.servo_alphas, &|x| x > 0.0 && x <= 10.0, "0 < alpha <= 10 (above 1 refused by the kernel: the map shows it)")?;
        each("servo_integrals", &self.servo_integrals, &|x| (0.0..=1.0).contains(&x), "0 <= integral <= 1")?;
        if !(self.servo_strain > 0.0 && self.servo_strain <= 0.05) { return Err(Error::range("servo_strain", self.servo_strain, "0 < servo_strain <= 0.05")); }
        each("overlap_stresses", &self.overlap_stresses, &|x| x > 0.0 && x <= 1e9, "0 < stress <= 1e9 Pa")?;
        if !(100..=10_000_000).contains(&self.overlap_steps) { return Err(Error::range("overlap_steps", self.overlap_steps, "100 <= overlap_steps <= 1e7")); }
        each("flat_eps", &self.flat_eps, &|x| x > 0.0 && x <= 1.0, "0 < eps <= 1")?;
        each("flat_offsets", &self.flat_offsets, &|x| (0.0..1.0).contains(&x), "0 <= offset < 1 (units of the radius)")?;
        if !(self.flat_overlap > 0.0 && self.flat_overlap <= 0.1) { return Err(Error::range("flat_overlap", self.flat_overlap, "0 < flat_overlap <= 0.1")); }
        each("spin_aspects", &self.spin_aspects, &|x| (1.0..=10.0).contains(&x), "1 <= eta <= 10")?;
        each("spin_steps", &self.spin_steps, &|x| x > 0.0 && x <= 2.0, "0 < |omega| dt <= 2 rad")?;
        if !(self.spin_angle > 0.0 && self.spin_angle <= 1e4) { return Err(Error::range("spin_angle", self.spin_angle, "0 < spin_angle <= 1e4 rad")); }
        if !(1..=64).contains(&self.threads) { return Err(Error::range("threads", self.threads, "1 <= threads <= 64")); }
        Ok(())
    }
}

/// One servo run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ServoRow {
    /// Relaxation factor α.
    pub alpha: f64,
    /// Integral gain γ per step.
    pub integral: f64,
    /// Steps done.
    pub steps: u64,
    /// Largest over the lateral walls of `|mean(σ/σ0) − 1|` over the second half.
    pub bias: f64,
    /// Largest over the lateral walls of the rms of `σ/σ0` about its mean (the oscillation).
    pub oscillation: f64,
    /// Largest over the lateral walls of the rms of `σ/σ0 − 1` (the classified error).
    pub error: f64,
    /// Largest `|σ/σ0 − 1|` of any lateral wall over the second half.
    pub peak: f64,
    /// Class of `error` ([`SERVO_ACCURATE`], [`SERVO_DEGRADED`]); failed when refused or stopped.
    pub class: Class,
    /// The code's message when refused or stopped, else empty.
    pub diagnostic: String,
    /// CPU time of the run, s.
    pub timing_cpu_s: f64,
}

/// One overlap run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct OverlapRow {
    /// `LS2` or `LS1`.
    pub model: String,
    /// Target confining stress, Pa.
    pub confining: f64,
    /// Steps done.
    pub steps: u64,
    /// Mean wall stress at the end over the target.
    pub p_over_target: f64,
    /// Largest overlap over size seen.
    pub max_overlap: f64,
    /// Mean overlap over size of the particle contacts at the end.
    pub mean_overlap: f64,
    /// Largest rotation per step `|ω| Δt` of a grain at the end, rad (where the rotation map's
    /// runs lie).
    pub max_rotation_per_step: f64,
    /// Class of `max_overlap` ([`OVERLAP_ACCURATE`], [`OVERLAP_DEGRADED`]); failed when stopped.
    pub class: Class,
    /// The watchdog's message when stopped, else empty.
    pub diagnostic: String,
    /// CPU time of the run, s.
    pub timing_cpu_s: f64,
}

/// One flat-face contact.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FlatRow {
    /// Block exponent ε.
    pub eps: f64,
    /// Distance of the contact point from the face centre along the diagonal / r.
    pub offset: f64,
    /// Raw smaller principal curvature × r.
    pub rho2_raw: f64,
    /// The smaller principal curvature the loop uses (floored) × r.
    pub rho2_used: f64,
    /// The floor acts.
    pub floor_acts: bool,
    /// HM normal force from the raw curvatures, N (NaN when refused).
    pub fn_raw: f64,
    /// HM normal force with the floor, N.
    pub fn_floor: f64,
    /// `fn_raw` over the force of two spheres of radius r at the same overlap.
    pub raw_over_sphere: f64,
    /// `fn_floor` over the same sphere force.
    pub floor_over_sphere: f64,
    /// `fn_raw / fn_floor − 1` (the classified error; infinite when the raw force is refused).
    pub raw_over_floor: f64,
    /// Class of `raw_over_floor` ([`FLAT_ACCURATE`], [`FLAT_DEGRADED`]): the raw method's.
    pub class: Class,
    /// Without the floor: `ok` or the kernel's error.
    pub raw_status: String,
}

/// One spin run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SpinRow {
    /// Aspect ratio η.
    pub eta: f64,
    /// Rotation per step |ω| Δt, rad.
    pub rotation_per_step: f64,
    /// Steps done.
    pub steps: u64,
    /// Angle between the integrated and the exact orientation at the end, rad.
    pub orientation_error: f64,
    /// Largest |E/E0 − 1| over the run (sampled every step).
    pub energy_error: f64,
    /// `| |q| − 1 |` at the end.
    pub quat_norm_error: f64,
    /// Class of `orientation_error` ([`SPIN_ACCURATE`], [`SPIN_DEGRADED`]).
    pub class: Class,
}

/// A row of the summary table.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MapRow {
    /// The failure's name.
    pub failure: String,
    /// The method.
    pub method: String,
    /// The parameters swept.
    pub swept: String,
    /// The error measured and its bounds.
    pub error_measure: String,
    /// The points measured accurate.
    pub accurate: String,
    /// The points measured degraded.
    pub degraded: String,
    /// The points measured failed.
    pub failed: String,
    /// Largest error among the accurate points.
    pub error_accurate: f64,
    /// Largest error among the degraded points.
    pub error_degraded: f64,
    /// Smallest error among the failed points (NaN: none, or every one stopped).
    pub error_failed: f64,
    /// What the code reports where it fails.
    pub diagnostic: String,
    /// The CSV the row summarises.
    pub source: String,
}

/// What the study produced.
#[derive(Clone, Debug, Default)]
pub struct StabilityReport {
    /// Servo map.
    pub servo: Vec<ServoRow>,
    /// Overlap map.
    pub overlap: Vec<OverlapRow>,
    /// Flat-face map.
    pub flat: Vec<FlatRow>,
    /// Spin map.
    pub spin: Vec<SpinRow>,
    /// Summary.
    pub map: Vec<MapRow>,
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study: {m}");
    }
}

/// One servo run from the consolidated `world` (see the module documentation).
pub fn servo_run(world: &World, scene: &TriaxialScene, alpha: f64, integral: f64, strain: f64) -> ServoRow {
    let clock = CpuClock::start();
    let mut rig = DemRig::from_world(world.clone(), scene.dt_fraction);
    rig.set_friction(scene.material.friction);
    let d50 = scene.gsd.diameter_at(0.5);
    let cfg = &scene.protocol;
    let servo = ServoParams { alpha, integral, ..servo_params(&rig, cfg, d50) };
    let mut row = ServoRow { alpha, integral, steps: 0, bias: f64::NAN, oscillation: f64::NAN, error: f64::NAN, peak: f64::NAN, class: Class::Failed, diagnostic: String::new(), timing_cpu_s: 0.0 };
    let mut p = *rig.world.params();
    p.servo = servo;
    if let Err(e) = rig.world.set_params(p) {
        row.diagnostic = Error::Kernel(e).to_string();
        return row;
    }
    let s0 = cfg.confining;
    let ctl = [WallControl::Stress(s0), WallControl::Stress(s0), WallControl::Stress(s0), WallControl::Stress(s0), WallControl::StrainRate(cfg.strain_rate), WallControl::StrainRate(cfg.strain_rate)];
    for (k, c) in ctl.into_iter().enumerate() {
        if let Err(e) = rig.world.set_wall_control(k, c) {
            row.diagnostic = Error::Kernel(e).to_string();
            return row;
        }
    }
    let n = (strain / (cfg.strain_rate * rig.dt())).ceil().max(2.0) as u64;
    // Per lateral wall: sum and sum of squares of σ/σ0 − 1, and the largest |σ/σ0 − 1|.
    let (mut s1, mut s2, mut peak, mut m) = ([0.0f64; 4], [0.0f64; 4], 0.0f64, 0u64);
    for step in 0..n {
        if let Err(e) = rig.world.step(1) {
            row.diagnostic = Error::Step(e).to_string();
            row.steps = step;
            row.timing_cpu_s = clock.seconds();
            return row;
        }
        if step >= n / 2 {
            for k in 0..4 {
                let x = rig.world.wall_stress(k) / s0 - 1.0;
                s1[k] += x;
                s2[k] += x * x;
                peak = peak.max(x.abs());
            }
            m += 1;
        }
    }
    let mf = m as f64;
    let bias = (0..4).map(|k| (s1[k] / mf).abs()).fold(0.0, f64::max);
    let osc = (0..4).map(|k| (s2[k] / mf - (s1[k] / mf).powi(2)).max(0.0).sqrt()).fold(0.0, f64::max);
    let err = (0..4).map(|k| (s2[k] / mf).sqrt()).fold(0.0, f64::max);
    ServoRow { alpha, integral, steps: n, bias, oscillation: osc, error: err, peak, class: Class::of(err, SERVO_ACCURATE, SERVO_DEGRADED), diagnostic: String::new(), timing_cpu_s: clock.seconds() }
}

/// Largest overlap over size of the world's contacts (pairs: the smaller size; walls: the
/// particle's, as the watchdog judges them) and the mean over the particle contacts.
fn overlap_fractions(w: &World) -> (f64, f64) {
    let size = w.sizes();
    let mut max = 0.0f64;
    let mut sum = 0.0;
    for c in w.contacts() {
        let f = c.delta / size[c.i as usize].min(size[c.j as usize]);
        max = max.max(f);
        sum += f;
    }
    for c in w.wall_contacts() {
        max = max.max(c.delta / size[c.particle as usize]);
    }
    let n = w.contacts().len();
    (max, if n > 0 { sum / n as f64 } else { 0.0 })
}

/// One overlap run: the consolidated `world` servo-loaded isotropically to `target` Pa.
pub fn overlap_run(world: &World, scene: &TriaxialScene, model: &str, target: f64, steps: u64) -> OverlapRow {
    let clock = CpuClock::start();
    let mut rig = DemRig::from_world(world.clone(), scene.dt_fraction);
    rig.set_friction(scene.material.friction);
    rig.set_servo(servo_params(&rig, &scene.protocol, scene.gsd.diameter_at(0.5)));
    rig.set_wall_controls([WallControl::Stress(target); 6]);
    let (mut max, mut done, mut diagnostic) = (overlap_fractions(&rig.world).0, 0u64, String::new());
    while done < steps {
        let n = 100.min(steps - done);
        match rig.world.step(n) {
            Ok(_) => done += n,
            Err(e) => {
                diagnostic = Error::Step(e).to_string();
                break;
            }
        }
        max = max.max(overlap_fractions(&rig.world).0);
    }
    let (_, mean) = overlap_fractions(&rig.world);
    let p = (0..6).map(|k| rig.world.wall_stress(k)).sum::<f64>() / 6.0;
    let spin = rig.world.angular_velocities().iter().map(|w| w.norm()).fold(0.0, f64::max) * rig.world.dt();
    let class = if diagnostic.is_empty() { Class::of(max, OVERLAP_ACCURATE, OVERLAP_DEGRADED) } else { Class::Failed };
    OverlapRow { model: model.into(), confining: target, steps: done, p_over_target: p / target, max_overlap: max, mean_overlap: mean, max_rotation_per_step: spin, class, diagnostic, timing_cpu_s: clock.seconds() }
}

/// The paper's grain material (G = 29 GPa, ν = 0.31) and the radius of the flat-face bodies
/// (the G3 grains' 0.36 mm).
const FLAT_RADIUS: f64 = 0.36e-3;

/// One flat-face contact (see the module documentation).
pub fn flat_contact(eps: f64, offset: f64, overlap: f64) -> Result<FlatRow> {
    if !(0.0..1.0).contains(&offset) {
        return Err(Error::range("offset", offset, "0 <= offset < 1"));
    }
    let shape = Superellipsoid::paper_family(FLAT_RADIUS, 1.0, eps)?;
    // |x|^(2/ε) + |y|^(2/ε) + |z|^(2/ε) = r^(2/ε) (ε1 = ε2 = ε) with x = y = s r/√2.
    let x = offset * std::f64::consts::FRAC_1_SQRT_2;
    let z = (1.0 - 2.0 * x.powf(2.0 / eps)).powf(0.5 * eps);
    let p = Vec3::new(x, x, z) * FLAT_RADIUS;
    let raw = shape.curvature(p);
    let limits = shape.curvature_limits();
    let used = limits.apply(raw);
    let mat = ElasticMaterial::new(29e9, 0.31)?;
    let delta = overlap * FLAT_RADIUS;
    let floor = hertz_mindlin_elliptic(&ContactCurvatures::from_frames(&used, &used, 0.0), delta, &mat, &mat, Method::Accurate)?;
    let (fn_raw, raw_status) = match hertz_mindlin_elliptic(&ContactCurvatures::from_frames(&raw, &raw, 0.0), delta, &mat, &mat, Method::Accurate) {
        Ok(h) => (h.fn_, "ok".to_string()),
        Err(e) => (f64::NAN, e.to_string()),
    };
    let sphere = hertz_mindlin_sphere(FLAT_RADIUS, FLAT_RADIUS, delta, &mat, &mat)?.fn_;
    let change = if fn_raw.is_nan() { f64::INFINITY } else { fn_raw / floor.fn_ - 1.0 };
    Ok(FlatRow {
        eps,
        offset,
        rho2_raw: raw.rho2 * FLAT_RADIUS,
        rho2_used: used.rho2 * FLAT_RADIUS,
        floor_acts: limits.acts_on(&raw),
        fn_raw,
        fn_floor: floor.fn_,
        raw_over_sphere: fn_raw / sphere,
        floor_over_sphere: floor.fn_ / sphere,
        raw_over_floor: change,
        class: Class::of(change, FLAT_ACCURATE, FLAT_DEGRADED),
        raw_status,
    })
}

/// The exact orientation of a torque-free symmetric top (`I1 = I2`, body axis 3) at time `t`
/// from `q0`, world angular momentum `l` (Landau & Lifshitz §33): the body turns about `L` at
/// `|L|/I1` and about its own axis 3 at `(1/I3 − 1/I1) L3`.
pub fn symmetric_top(q0: Quat, l: Vec3, inertia: Vec3, t: f64) -> Quat {
    let l3 = q0.inverse_rotate(l).z;
    let about_l = Quat::from_axis_angle(l / l.norm(), l.norm() / inertia.x * t);
    let about_3 = Quat::from_axis_angle(Vec3::Z, (1.0 / inertia.z - 1.0 / inertia.x) * l3 * t);
    about_l.mul(q0).mul(about_3)
}

/// The angle between two orientations, rad: `2 atan2(|v|, |w|)` of `a* ⊗ b`.
fn orientation_angle(a: Quat, b: Quat) -> f64 {
    let d = a.conj().mul(b);
    2.0 * (d.x * d.x + d.y * d.y + d.z * d.z).sqrt().atan2(d.w.abs())
}

/// One spin run (see the module documentation).
pub fn spin_run(eta: f64, rotation_per_step: f64, angle: f64) -> Result<SpinRow> {
    let shape = Superellipsoid::paper_family(1.0, eta, 1.0)?;
    let inertia = shape.inertia(1.0)?;
    let tilt = 30f64.to_radians();
    let omega_body = Vec3::new(tilt.sin(), 0.0, tilt.cos());
    let q0 = Quat::IDENTITY;
    let l = omega_body.mul_elem(inertia);
    let e0 = rotational_energy(q0, l, inertia);
    let h = rotation_per_step;
    let n = (angle / h).ceil() as u64;
    let mut q = q0;
    let mut de = 0.0f64;
    for _ in 0..n {
        q = dlm_step(q, l, inertia, h).0;
        de = de.max((rotational_energy(q, l, inertia) / e0 - 1.0).abs());
    }
    let exact = symmetric_top(q0, l, inertia, n as f64 * h);
    let err = orientation_angle(q, exact);
    Ok(SpinRow { eta, rotation_per_step: h, steps: n, orientation_error: err, energy_error: de, quat_norm_error: (q.norm() - 1.0).abs(), class: Class::of(err, SPIN_ACCURATE, SPIN_DEGRADED) })
}

/// Reads a committed CSV (comment lines `#`) as rows of named fields.
fn read_table(path: &Path) -> Result<Vec<std::collections::BTreeMap<String, String>>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io("reading", path, e))?;
    let mut r = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    let name = path.display().to_string();
    let head = r.headers().map_err(|e| Error::parse(&name, e))?.clone();
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| Error::parse(&name, e))?;
        out.push(head.iter().zip(rec.iter()).map(|(h, v)| (h.to_string(), v.to_string())).collect());
    }
    Ok(out)
}

fn field(row: &std::collections::BTreeMap<String, String>, k: &str, file: &str) -> Result<f64> {
    let v = row.get(k).ok_or_else(|| Error::input(file, format!("column `{k}` missing")))?;
    v.trim().parse().map_err(|_| Error::input(file, format!("column `{k}`: `{v}` is not a number")))
}

/// A classified point of a map: its label, error and class.
#[derive(Clone, Debug)]
pub struct Point {
    /// The parameter values, as text.
    pub label: String,
    /// The error.
    pub error: f64,
    /// The class.
    pub class: Class,
}

/// A summary row from classified points: each region the labels of its points (`;`-joined),
/// the largest error of the accurate and degraded points and the smallest of the failed ones
/// (finite ones only).
#[allow(clippy::too_many_arguments)]
pub fn summarise(failure: &str, method: &str, swept: &str, measure: &str, points: &[Point], diagnostic: &str, source: &str) -> MapRow {
    let region = |c: Class| {
        let v: Vec<&str> = points.iter().filter(|p| p.class == c).map(|p| p.label.as_str()).collect();
        if v.is_empty() { "none".to_string() } else { v.join("; ") }
    };
    let worst = |c: Class| points.iter().filter(|p| p.class == c && p.error.is_finite()).map(|p| p.error).fold(f64::NAN, f64::max);
    let least = points.iter().filter(|p| p.class == Class::Failed && p.error.is_finite()).map(|p| p.error).fold(f64::NAN, f64::min);
    MapRow {
        failure: failure.into(),
        method: method.into(),
        swept: swept.into(),
        error_measure: measure.into(),
        accurate: region(Class::Accurate),
        degraded: region(Class::Degraded),
        failed: region(Class::Failed),
        error_accurate: worst(Class::Accurate),
        error_degraded: worst(Class::Degraded),
        error_failed: least,
        diagnostic: diagnostic.into(),
        source: source.into(),
    }
}

/// The D1/D2 points from `special_naive_d.csv`: per m, the larger naive error of D1 and D2.
pub fn naive_d_points(charts: &Path) -> Result<Vec<Point>> {
    let f = "special_naive_d.csv";
    read_table(&charts.join(f))?
        .iter()
        .map(|r| {
            let e = field(r, "naive_D1", f)?.max(field(r, "naive_D2", f)?);
            let m = r.get("m").cloned().unwrap_or_default();
            Ok(Point { label: format!("m={m}"), error: e, class: Class::of(e, D_ACCURATE, D_DEGRADED) })
        })
        .collect()
}

/// The contact-solver points from `contact_convergence.csv`: per (ε, η) over the overlap
/// decades, the largest relative overlap error (the point's error) and the fraction of cold
/// solves not right (1 − converged, weighted by cases, in the label); any wrong solve is a
/// failure.
pub fn newton_points(charts: &Path) -> Result<Vec<Point>> {
    let f = "contact_convergence.csv";
    let mut cells: Vec<((String, String), f64, f64, f64)> = Vec::new();
    for r in read_table(&charts.join(f))? {
        let key = (r.get("eps").cloned().unwrap_or_default(), r.get("eta").cloned().unwrap_or_default());
        let cases = field(&r, "cases", f)?;
        let wrong = (1.0 - field(&r, "converged_fraction", f)?) * cases;
        let rel = field(&r, "max_rel_err", f)?;
        match cells.iter_mut().find(|c| c.0 == key) {
            Some(c) => {
                c.1 += cases;
                c.2 += wrong;
                c.3 = c.3.max(rel);
            }
            None => cells.push((key, cases, wrong, rel)),
        }
    }
    Ok(cells
        .into_iter()
        .map(|((eps, eta), cases, wrong, rel)| {
            let wrong_fraction = wrong / cases;
            let class = if wrong_fraction > 1e-12 { Class::Failed } else { Class::of(rel, NEWTON_ACCURATE, NEWTON_DEGRADED) };
            Point { label: format!("eps={eps} eta={eta} (wrong {:.2} %, rel {rel:.1e})", 100.0 * wrong_fraction), error: rel, class }
        })
        .collect())
}

/// Runs the study (see the module documentation). The DEM runs of a map are independent and
/// run on `threads` workers.
pub fn run(s: &StabilityStudy) -> Result<StabilityReport> {
    s.validate()?;
    let mut rep = StabilityReport::default();

    // 1. Servo, G1-HM.
    let (mut g1, w1) = prepare_specimens(&s.work, Group::G1, s.particles, s.seed, s.quiet, false)?;
    g1.dt_fraction = w1[0].1.dt() / w1[0].1.critical_timestep();
    let jobs: Vec<(f64, f64)> = s.servo_alphas.iter().flat_map(|&a| s.servo_integrals.iter().map(move |&g| (a, g))).collect();
    say(s.quiet, &format!("servo: {} runs on G1-HM to εz = {}", jobs.len(), s.servo_strain));
    rep.servo = parallel(&jobs, s.threads, |&(a, g)| servo_run(&w1[0].1, &g1, a, g, s.servo_strain));
    for r in &rep.servo {
        say(s.quiet, &format!("servo α = {} γ = {}: error {:.2e} (bias {:.2e}, oscillation {:.2e}) {} {}", r.alpha, r.integral, r.error, r.bias, r.oscillation, r.class.name(), r.diagnostic));
    }

    // 2. Overlap, G3-LS2 (and LS1).
    let (mut g3, w3) = prepare_specimens(&s.work, Group::G3, s.particles, s.seed, s.quiet, true)?;
    g3.dt_fraction = w3[0].1.dt() / w3[0].1.critical_timestep();
    let pick = |m: ModelName| w3.iter().find(|(n, _)| *n == m).map(|(_, w)| w).ok_or_else(|| Error::input("models", format!("no consolidated {} specimen", m.name())));
    let (ls2, ls1) = (pick(ModelName::LS2)?, pick(ModelName::LS1)?);
    let jobs: Vec<(&str, f64)> = ["LS2", "LS1"].iter().flat_map(|&m| s.overlap_stresses.iter().map(move |&p| (m, p))).collect();
    say(s.quiet, &format!("overlap: {} runs on G3-LS2 / LS1, {} steps each", jobs.len(), s.overlap_steps));
    rep.overlap = parallel(&jobs, s.threads, |&(m, p)| overlap_run(if m == "LS2" { ls2 } else { ls1 }, &g3, m, p, s.overlap_steps));
    for r in &rep.overlap {
        say(s.quiet, &format!("overlap {} {:.0} kPa: max δ/size {:.3e} after {} steps, p/target {:.3} {} {}", r.model, r.confining / 1e3, r.max_overlap, r.steps, r.p_over_target, r.class.name(), r.diagnostic));
    }

    // 3. Flat faces.
    for &e in &s.flat_eps {
        for &t in &s.flat_offsets {
            rep.flat.push(flat_contact(e, t, s.flat_overlap)?);
        }
    }
    // 4. Spin.
    for &eta in &s.spin_aspects {
        for &h in &s.spin_steps {
            rep.spin.push(spin_run(eta, h, s.spin_angle)?);
        }
    }
    rep.map = summary(&rep, &s.charts)?;
    Ok(rep)
}

/// The summary table of a report (and of the committed D1/D2 and convergence CSVs in `charts`).
pub fn summary(rep: &StabilityReport, charts: &Path) -> Result<Vec<MapRow>> {
    let first_diag = |v: Vec<&String>| v.into_iter().find(|d| !d.is_empty()).cloned().unwrap_or_default();
    let mut out = vec![
        summarise(
            "naive D1/D2 cancellation (near-circular contacts)",
            "D1 = (K - E)/m, D2 = ((1 - m)K - E)/m formed naively",
            "m of the contact ellipse, 1e-2 ... 1e-16",
            &format!("larger relative error of D1, D2; accurate <= {D_ACCURATE:e}, degraded <= {D_DEGRADED:e}"),
            &naive_d_points(charts)?,
            "none: a silent loss of digits (the kernels use the cancellation-free series, error <= 2.8e-16)",
            "special_naive_d.csv",
        ),
        summarise(
            "Newton failure on blocky or pointed shapes",
            "common-normal contact solver, cold start",
            "eps x eta of a superellipsoid pair, overlap decades 1e-8 ... 1e-1",
            &format!("largest relative overlap error; accurate <= {NEWTON_ACCURATE:e}, degraded <= {NEWTON_DEGRADED:e}; any wrong cold solve: failed"),
            &newton_points(charts)?,
            "none for a wrong solve: it returns a contact (the map's non_global / missed / false_contact counts); a solve that does not converge stops the step (StepError::Kernel: '... did not converge in N iterations (residual r)', with the pair for replay)",
            "contact_convergence.csv",
        ),
    ];
    let flat: Vec<Point> = rep.flat.iter().map(|r| Point { label: format!("eps={} s={}", r.eps, r.offset), error: r.raw_over_floor, class: r.class }).collect();
    out.push(summarise(
        "zero curvature on flat faces (and the floor that replaces it)",
        "elliptical HM with the curvature floor (CURVATURE_FLOOR_FACTOR / r_max)",
        "block exponent eps x distance s/r of the contact from the face centre (diagonal)",
        &format!("raw HM force over the floored one - 1; accurate <= {FLAT_ACCURATE:e}, degraded <= {FLAT_DEGRADED} (refused raw curvatures: failed)"),
        &flat,
        &format!("without the floor the kernel refuses: {}; with it every contact has a force (at most 10x two spheres of radius r_max)", first_diag(rep.flat.iter().filter(|r| r.raw_status != "ok").map(|r| &r.raw_status).collect())),
        "stability_flat.csv",
    ));
    let spin: Vec<Point> = rep.spin.iter().map(|r| Point { label: format!("eta={} w*dt={}", r.eta, r.rotation_per_step), error: r.orientation_error, class: r.class }).collect();
    out.push(summarise(
        "rotation drift of elongated bodies",
        "DLM rotation step of the loop (dem::rotation::dlm_step), torque-free",
        "aspect ratio eta x rotation per step |w| dt",
        &format!("orientation error against the exact symmetric top after the run, rad; accurate <= {SPIN_ACCURATE:e}, degraded <= {SPIN_DEGRADED}"),
        &spin,
        "none: the orientation drifts silently (|q| is renormalised and the energy stays bounded)",
        "stability_spin.csv",
    ));
    let servo: Vec<Point> = rep.servo.iter().map(|r| Point { label: format!("alpha={} gamma={}", r.alpha, r.integral), error: r.error, class: r.class }).collect();
    out.push(summarise(
        "servo oscillation at high gain",
        "lateral stress servo (dem::wall, proportional + integral)",
        "relaxation factor alpha x integral gain gamma",
        &format!("largest rms of sigma_lat/sigma0 - 1 over the lateral walls; accurate <= {SERVO_ACCURATE}, degraded <= {SERVO_DEGRADED}"),
        &servo,
        &{
            let d = first_diag(rep.servo.iter().map(|r| &r.diagnostic).collect());
            if d.is_empty() { "none: the servo clamps at v_max and oscillates silently".to_string() } else { format!("unstable gains: none reported (the servo clamps at v_max); above the kernel's range: {d}") }
        },
        "stability_servo.csv",
    ));
    let ov: Vec<Point> = rep.overlap.iter().map(|r| Point { label: format!("{} {} kPa", r.model, r.confining / 1e3), error: r.max_overlap, class: r.class }).collect();
    out.push(summarise(
        "LS2 leaving small-overlap validity",
        "linear spring LS2 (and LS1), G3",
        "confining stress",
        &format!("largest overlap / size; accurate <= {OVERLAP_ACCURATE}, degraded < {OVERLAP_DEGRADED} (the watchdog's limit)"),
        &ov,
        &first_diag(rep.overlap.iter().map(|r| &r.diagnostic).collect()),
        "stability_overlap.csv",
    ));
    Ok(out)
}

/// The maps' charts.
pub fn charts(rep: &StabilityReport) -> Vec<(&'static str, Chart)> {
    let mut out = Vec::new();
    // Servo: error against γ (γ = 0 drawn at 1e-4), one line per α.
    let mut servo = Chart::new("Servo: lateral stress error against the integral gain", Axis::log("integral gain γ per step (γ = 0 drawn at 1e-4)"), Axis::log("rms of σlat/σ0 − 1, worst wall"));
    let mut alphas: Vec<f64> = rep.servo.iter().map(|r| r.alpha).collect();
    alphas.dedup();
    for a in alphas {
        let pts: Vec<(f64, f64)> = rep.servo.iter().filter(|r| r.alpha == a && r.error.is_finite()).map(|r| (r.integral.max(1e-4), r.error)).collect();
        if !pts.is_empty() {
            servo = servo.with(Series::new(format!("α = {a}"), pts, Style::LinePoints));
        }
    }
    if !rep.servo.is_empty() {
        let xs = [1e-4, 1.0];
        servo = servo.with(Series::new(format!("accurate bound {SERVO_ACCURATE}"), xs.iter().map(|&x| (x, SERVO_ACCURATE)).collect(), Style::Dotted)).with(Series::new(format!("degraded bound {SERVO_DEGRADED}"), xs.iter().map(|&x| (x, SERVO_DEGRADED)).collect(), Style::Dashed));
        out.push(("stability_servo.svg", servo));
    }
    // Overlap: largest δ/size against the confining stress.
    if !rep.overlap.is_empty() {
        let mut ov = Chart::new("Linear springs on G3: largest overlap against confining stress", Axis::log("confining stress, kPa"), Axis::log("largest overlap / size"));
        for m in ["LS2", "LS1"] {
            let ok: Vec<(f64, f64)> = rep.overlap.iter().filter(|r| r.model == m && r.diagnostic.is_empty()).map(|r| (r.confining / 1e3, r.max_overlap)).collect();
            let stopped: Vec<(f64, f64)> = rep.overlap.iter().filter(|r| r.model == m && !r.diagnostic.is_empty()).map(|r| (r.confining / 1e3, r.max_overlap)).collect();
            ov = ov.with(Series::new(format!("{m}"), ok, Style::LinePoints));
            if !stopped.is_empty() {
                ov = ov.with(Series::new(format!("{m} stopped by the overlap watchdog"), stopped, Style::Points));
            }
        }
        let (lo, hi) = rep.overlap.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| (a.min(r.confining / 1e3), b.max(r.confining / 1e3)));
        ov = ov.with(Series::new(format!("accurate bound {OVERLAP_ACCURATE}"), vec![(lo, OVERLAP_ACCURATE), (hi, OVERLAP_ACCURATE)], Style::Dotted)).with(Series::new(format!("watchdog {OVERLAP_DEGRADED}"), vec![(lo, OVERLAP_DEGRADED), (hi, OVERLAP_DEGRADED)], Style::Dashed));
        out.push(("stability_overlap.svg", ov));
    }
    // Flat faces: the raw force over the floored one against ε, one line per offset.
    if !rep.flat.is_empty() {
        let mut fl = Chart::new("Flat faces: raw HM force over the floored one, face to face", Axis::linear("block exponent ε"), Axis::log("Fn(raw)/Fn(floor) − 1 (1e-16 where 0; refused: not drawn)"));
        let mut offsets: Vec<f64> = rep.flat.iter().map(|r| r.offset).collect();
        offsets.sort_by(f64::total_cmp);
        offsets.dedup();
        for t in offsets {
            let pts: Vec<(f64, f64)> = rep.flat.iter().filter(|r| r.offset == t && r.raw_over_floor.is_finite()).map(|r| (r.eps, r.raw_over_floor.max(1e-16))).collect();
            if !pts.is_empty() {
                fl = fl.with(Series::new(format!("s = {t} r"), pts, Style::LinePoints));
            }
        }
        let (lo, hi) = rep.flat.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| (a.min(r.eps), b.max(r.eps)));
        fl = fl.with(Series::new(format!("degraded bound {FLAT_DEGRADED}"), vec![(lo, FLAT_DEGRADED), (hi, FLAT_DEGRADED)], Style::Dashed));
        out.push(("stability_flat.svg", fl));
    }
    // Spin: orientation error against the rotation per step, one line per η.
    if !rep.spin.is_empty() {
        let mut sp = Chart::new("Free elongated body: orientation error against rotation per step", Axis::log("|ω| Δt, rad"), Axis::log("orientation error after the run, rad (1e-16 where 0)"));
        let mut etas: Vec<f64> = rep.spin.iter().map(|r| r.eta).collect();
        etas.dedup();
        for e in etas {
            sp = sp.with(Series::new(format!("η = {e}"), rep.spin.iter().filter(|r| r.eta == e).map(|r| (r.rotation_per_step, r.orientation_error.max(1e-16))).collect(), Style::LinePoints));
        }
        out.push(("stability_spin.svg", sp));
    }
    out
}

/// Writes `stability_map.csv`, the maps' CSVs and their charts into `dir`.
pub fn write(rep: &StabilityReport, dir: &Path) -> Result<Vec<PathBuf>> {
    let tables = vec![
        ("stability_map.csv", csv_bytes(&rep.map, "stability_map.csv")?),
        ("stability_servo.csv", csv_bytes(&rep.servo, "stability_servo.csv")?),
        ("stability_overlap.csv", csv_bytes(&rep.overlap, "stability_overlap.csv")?),
        ("stability_flat.csv", csv_bytes(&rep.flat, "stability_flat.csv")?),
        ("stability_spin.csv", csv_bytes(&rep.spin, "stability_spin.csv")?),
    ];
    super::write_outputs(dir, tables, charts(rep))
}
