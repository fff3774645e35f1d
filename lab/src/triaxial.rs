//! The paper's laboratory run end to end: generate a group's specimen, prepare it (steps
//! (a)–(d)), shear each specimen along the requested loading paths, record, snapshot,
//! checkpoint, and summarise.
//!
//! Output directory layout (`DIR`):
//!
//! | file | content |
//! |---|---|
//! | `scene.toml` | the effective scene (every parameter, defaults filled in) |
//! | `prep.csv` | one record at the end of each preparation phase |
//! | `G1-prep.ckpt.json` | the preparation's running checkpoint: world, phase and its cursor, mark of prep.csv (removed when G1-HM is consolidated) |
//! | `G1-HM.world.json` | the consolidated specimen G1-HM (checkpoint; LS1/LS2 start from it) |
//! | `G1-LS1.world.json` | the re-consolidated G1-LS1, likewise for every model |
//! | `G1-HM-compression.csv` | the shear records of one specimen and loading path |
//! | `G1-HM-compression_{start,end}_{particles,contacts}.{csv,vtk}` | snapshots |
//! | `G1-HM-compression.ckpt.json` | the running checkpoint: world, shear state, manifest, mark of the records (removed when done) |
//! | `G1-HM-compression.done.json` | the final state of a finished shear with the mark of its records |
//! | `manifest.json` | the effective inputs, their hash and the code version |
//! | `summary.csv`, `summary.txt` | the summary table |

use crate::checkpoint;
use crate::error::{Error, Result};
use crate::io_util::write_atomic;
use crate::gsd::Gsd;
use crate::progress::ProgressBar;
use crate::protocol::{self, Loading, ProtocolConfig, Rig, ShearState};
use crate::record::{read_records, Record, Recorder};
use crate::specimen::{self, Group, SpecimenConfig, DEFAULT_GAS_FRACTION};
use crate::vtk;
use crate::world_rig::DemRig;
use curvdem_kernels::law::{ContactLaw, TangentialHistory};
use curvdem_kernels::shape::CurvatureRegularisation;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::dem::Params;
use curvdem_kernels::geom::SolverSettings;
use curvdem_kernels::Method;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A specimen's contact model (paper Table 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ModelName {
    /// Hertz–Mindlin.
    HM,
    /// Linear spring, kn = ks = 3e5 N/m.
    LS1,
    /// Linear spring, kn = ks = 3e4 N/m.
    LS2,
}

impl ModelName {
    /// Parses `HM`, `LS1`, `LS2` (case-insensitive).
    pub fn parse(s: &str) -> Result<ModelName> {
        match s.to_ascii_uppercase().as_str() {
            "HM" => Ok(ModelName::HM),
            "LS1" => Ok(ModelName::LS1),
            "LS2" => Ok(ModelName::LS2),
            _ => Err(Error::input("model", format!("must be HM, LS1 or LS2, got `{s}`"))),
        }
    }
    /// `HM`, `LS1`, `LS2`.
    pub fn name(self) -> &'static str {
        match self {
            ModelName::HM => "HM",
            ModelName::LS1 => "LS1",
            ModelName::LS2 => "LS2",
        }
    }
}

/// Material constants (paper Table 2 and §"Specimen preparation").
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Material {
    /// Scaled density, kg/m³ (paper: 2650 × 10⁶).
    pub density: f64,
    /// Interparticle friction (paper: 0.3), also during preparation.
    pub friction: f64,
    /// Cundall local damping (paper: 0.3).
    pub local_damping: f64,
    /// Wall–particle normal stiffness, N/m (paper: 1e6, frictionless).
    pub wall_kn: f64,
    /// HM shear modulus, Pa (paper: 29 GPa).
    pub shear_modulus: f64,
    /// HM Poisson ratio (paper: 0.31).
    pub poisson: f64,
    /// LS1 stiffness kn = ks, N/m (paper: 3e5).
    pub ls1: f64,
    /// LS2 stiffness kn = ks, N/m (paper: 3e4).
    pub ls2: f64,
    /// The LS model of preparation step (b) (paper: "LS"; we take LS1).
    pub prep_model: ModelName,
    /// The HM elliptical kernel (curved contacts): `"accurate"` (default) or `"paper"` (the
    /// paper's printed approximations of K, E and the ellipse ratio). Listed in the manifest
    /// only when not the default, so that runs made before it existed resume.
    #[serde(skip_serializing_if = "Method::is_accurate")]
    pub hm_method: Method,
    /// The tangential history rule of every contact (`law::tangential`): `"force"` (default,
    /// incremental, the paper's eq. 1b) or `"displacement"` (total, `Fs = −ks u`). Listed in
    /// the manifest only when not the default.
    #[serde(skip_serializing_if = "is_force_history")]
    pub history: TangentialHistory,
    /// Curvature floor factor of the HM stiffness (`shape::CurvatureRegularisation`), in
    /// (0, 1] (default 0.01: no surface flatter than a sphere of 100 × the largest semi-axis).
    /// Listed in the manifest only when not the default.
    #[serde(skip_serializing_if = "is_default_floor")]
    pub curvature_floor: f64,
    /// Curvature ceiling factor, in [1, inf) (default 100: no radius of curvature below 1 % of
    /// the smallest semi-axis). Listed in the manifest only when not the default.
    #[serde(skip_serializing_if = "is_default_ceiling")]
    pub curvature_ceiling: f64,
}

fn is_force_history(h: &TangentialHistory) -> bool { *h == TangentialHistory::Force }
fn is_default_floor(f: &f64) -> bool { *f == CurvatureRegularisation::DEFAULT.floor }
fn is_default_ceiling(f: &f64) -> bool { *f == CurvatureRegularisation::DEFAULT.ceiling }

impl Default for Material {
    fn default() -> Self {
        Material { density: 2650e6, friction: 0.3, local_damping: 0.3, wall_kn: 1e6, shear_modulus: 29e9, poisson: 0.31, ls1: 3e5, ls2: 3e4, prep_model: ModelName::LS1, hm_method: Method::Accurate, history: TangentialHistory::Force, curvature_floor: CurvatureRegularisation::DEFAULT.floor, curvature_ceiling: CurvatureRegularisation::DEFAULT.ceiling }
    }
}

impl Material {
    /// The curvature regularisation of [`Self::curvature_floor`], [`Self::curvature_ceiling`].
    pub fn curvature(&self) -> CurvatureRegularisation { CurvatureRegularisation { floor: self.curvature_floor, ceiling: self.curvature_ceiling } }

    /// The contact law of a model name (paper Table 2, with this material's constants).
    pub fn model(&self, m: ModelName) -> ContactLaw {
        match m {
            ModelName::HM => ContactLaw::hertz_mindlin(ElasticMaterial { shear_modulus: self.shear_modulus, poisson: self.poisson }).with_method(self.hm_method),
            ModelName::LS1 => ContactLaw::LinearSpring(LinearSpring { kn: self.ls1, ks: self.ls1 }),
            ModelName::LS2 => ContactLaw::LinearSpring(LinearSpring { kn: self.ls2, ks: self.ls2 }),
        }
    }
}

/// Smallest specimen: 3 grains per box edge. With 8 grains (2 per edge) the sub-box one d50
/// in from every wall is empty (the interior void ratio is undefined); with 1 grain there are
/// no contacts, so q/p = 0 and the inertial number (from the contact p) is inf. 27 grains give
/// every summary column (measured: `curvdem triaxial --particles N --model LS1 --strain 0.004`
/// for N = 1, 8, 27, 50).
pub const MIN_PARTICLES: usize = 27;

/// The projected estimate of [`TriaxialScene::shear_projection`] against the time step of generated
/// specimens of 60 grains, `estimate / actual` (`tests/lab_inputs.rs`), lies within
/// `[1/DT_ESTIMATE_RATIO, DT_ESTIMATE_RATIO]` for G1, G2, G3 and HM, LS1, LS2. Measured: G1
/// 0.970–0.975, G2 1.375–1.435, G3 1.340–1.407 (non-spheres have a smaller rotational mass
/// than the sphere of their smallest diameter, so the projected steps are up to 1.44× short).
pub const DT_ESTIMATE_RATIO: f64 = 2.0;

/// The projected length of one shear run (one specimen, one loading path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShearProjection {
    /// Estimated time step, s.
    pub dt: f64,
    /// Estimated steps to `final_strain`.
    pub steps: f64,
}

/// A scene for `curvdem triaxial`: everything a laboratory run needs (specimen, materials,
/// protocol). Every field has the paper's default (see `reference/lab/paper.toml`). A single
/// DEM world stepped from data is `scene::RunScene` (`curvdem run`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TriaxialScene {
    /// Particle group.
    pub group: Group,
    /// Number of particles (paper: ~5000).
    pub particles: usize,
    /// Specimens to prepare and shear (paper: HM, LS1, LS2).
    pub models: Vec<ModelName>,
    /// Loading paths (paper: compression for all groups; extension and constant-b for G3).
    pub loadings: Vec<Loading>,
    /// RNG seed of the specimen.
    pub seed: u64,
    /// Grain size distribution.
    pub gsd: Gsd,
    /// Bounding-sphere packing fraction of the generated gas.
    pub gas_fraction: f64,
    /// Material constants.
    pub material: Material,
    /// Protocol parameters.
    pub protocol: ProtocolConfig,
    /// Time step as a fraction of the critical step (ours: 0.2).
    pub dt_fraction: f64,
    /// Steps between checkpoints during shear.
    pub checkpoint_every: u64,
    /// The common-normal contact solver (`[solver] tolerance, max_iterations, warm_start`,
    /// `geom::SolverSettings`) of every stage. Listed in the manifest only when not the
    /// default, so that runs made before it existed resume.
    #[serde(skip_serializing_if = "SolverSettings::is_default")]
    pub solver: SolverSettings,
}

impl Default for TriaxialScene {
    fn default() -> Self {
        TriaxialScene {
            group: Group::G1,
            particles: 5000,
            models: vec![ModelName::HM, ModelName::LS1, ModelName::LS2],
            loadings: vec![Loading::Compression],
            seed: 1,
            gsd: Gsd::ottawa_20_30(),
            gas_fraction: DEFAULT_GAS_FRACTION,
            material: Material::default(),
            protocol: ProtocolConfig::default(),
            dt_fraction: 0.2,
            checkpoint_every: 20_000,
            solver: SolverSettings::DEFAULT,
        }
    }
}

impl TriaxialScene {
    /// The embedded demo: 500 spheres, HM and LS1, compression to 10 % axial strain.
    pub fn demo() -> Self {
        let mut s = TriaxialScene { particles: 500, models: vec![ModelName::HM, ModelName::LS1], ..TriaxialScene::default() };
        s.protocol.final_strain = 0.10;
        s
    }

    /// Parses a TOML scene (unknown keys are errors).
    pub fn from_toml(text: &str) -> Result<TriaxialScene> {
        let s: TriaxialScene = toml::from_str(text).map_err(|e| Error::parse("scene", e))?;
        s.validate()?;
        Ok(s)
    }

    /// The scene as TOML.
    pub fn to_toml(&self) -> String { toml::to_string(self).unwrap_or_default() }

    /// Checks every field; errors name it and its range. Also refuses a shear run whose
    /// projected steps ([`TriaxialScene::shear_projection`]) exceed `protocol.max_shear_steps`.
    pub fn validate(&self) -> Result<()> {
        self.gsd.validate()?;
        self.protocol.validate()?;
        if self.particles < MIN_PARTICLES {
            return Err(Error::range(
                "particles",
                self.particles,
                format!("{MIN_PARTICLES} <= particles (3 grains per box edge; with fewer the specimen has no interior grains, and with 1 no contacts: q/p = 0, inertial number inf)"),
            ));
        }
        if self.models.is_empty() { return Err(Error::input("models", "give at least one of HM, LS1, LS2")); }
        if self.loadings.is_empty() { return Err(Error::input("loadings", "give at least one of compression, extension, constant-b")); }
        if !(self.dt_fraction > 0.0 && self.dt_fraction <= 1.0) { return Err(Error::range("dt_fraction", self.dt_fraction, "0 < dt_fraction <= 1")); }
        if self.checkpoint_every == 0 { return Err(Error::range("checkpoint_every", 0, "1 <= checkpoint_every")); }
        let m = &self.material;
        for (n, v) in [("material.density", m.density), ("material.wall_kn", m.wall_kn), ("material.shear_modulus", m.shear_modulus), ("material.ls1", m.ls1), ("material.ls2", m.ls2)] {
            if !(v > 0.0 && v.is_finite()) { return Err(Error::range(n, v, format!("0 < {n} < inf"))); }
        }
        if !(0.0..=0.5).contains(&m.poisson) { return Err(Error::range("material.poisson", m.poisson, "0 <= poisson <= 0.5")); }
        if !(m.friction >= 0.0 && m.friction.is_finite()) { return Err(Error::range("material.friction", m.friction, "0 <= friction < inf")); }
        if !(0.0..1.0).contains(&m.local_damping) { return Err(Error::range("material.local_damping", m.local_damping, "0 <= local_damping < 1")); }
        m.curvature().validate().map_err(|e| match e {
            curvdem_kernels::Error::InvalidParameter { name, value, range } => {
                let key = if name.ends_with("floor") { "material.curvature_floor" } else { "material.curvature_ceiling" };
                Error::range(key, value, range.replace(name, key))
            }
            other => Error::from(other),
        })?;
        self.solver.validate().map_err(|e| match e {
            curvdem_kernels::Error::InvalidParameter { name, value, range } => Error::range(name, value, range),
            other => Error::from(other),
        })?;
        if m.prep_model == ModelName::HM { return Err(Error::input("material.prep_model", "step (b) uses an LS model (LS1 or LS2)")); }
        let pr = self.shear_projection();
        if !(pr.steps <= self.protocol.max_shear_steps as f64) {
            return Err(Error::value(
                "protocol.strain_rate",
                format!("{:e}", self.protocol.strain_rate),
                format!(
                    "the shear to final_strain = {} would take ≈ {:.2e} steps per specimen and loading (dt ≈ {:.2e} s), above protocol.max_shear_steps = {}; raise the strain rate, or raise protocol.max_shear_steps (flag --max-steps) to run that long",
                    self.protocol.final_strain, pr.steps, pr.dt, self.protocol.max_shear_steps
                ),
            ));
        }
        Ok(())
    }

    /// The projected length of each shear run, before any specimen exists: the time step is
    /// `dt_fraction` times the critical step of the loop (`World::critical_timestep`) for a
    /// sphere of the smallest diameter of the grain size distribution (rotational mass
    /// `I/r² = 0.4 m`), against the stiffest law of the sheared models (LS `kn`, `ks`, the
    /// wall `Kn`; HM at the loop's reference overlap between the largest and smallest grain),
    /// and the shear takes `final_strain/(strain_rate·dt)` steps. Measured against the time
    /// step of generated specimens (`tests/lab_inputs.rs`): see [`DT_ESTIMATE_RATIO`].
    pub fn shear_projection(&self) -> ShearProjection {
        let (dmin, dmax) = self.gsd.range();
        let (rmin, rmax) = (0.5 * dmin, 0.5 * dmax);
        let mass = self.material.density * std::f64::consts::PI / 6.0 * dmin * dmin * dmin;
        let mut kmax = self.material.wall_kn;
        for &model in &self.models {
            let k = match self.material.model(model) {
                ContactLaw::LinearSpring(ls) => ls.kn.max(ls.ks),
                ContactLaw::HertzMindlin { shear_modulus, poisson, .. } => {
                    let mat = ElasticMaterial { shear_modulus, poisson };
                    // a² = R* δ with R* = rmax/2, δ = reference overlap × rmin, as the loop does
                    let h = curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked(0.5 * rmax, curvdem_kernels::tol::DEM_HM_REFERENCE_OVERLAP * rmin, &mat, &mat);
                    h.kn.max(h.ks)
                }
            };
            kmax = kmax.max(k);
        }
        let dt = self.dt_fraction * (0.4 * mass / kmax).sqrt();
        ShearProjection { dt, steps: self.protocol.final_strain / (self.protocol.strain_rate * dt) }
    }

    /// The kernel parameters for a model.
    pub fn params(&self, m: ModelName) -> Params {
        Params {
            model: self.material.model(m),
            friction: self.material.friction,
            local_damping: self.material.local_damping,
            wall: curvdem_kernels::law::WallLaw::LinearSpring { kn: self.material.wall_kn },
            history: self.material.history,
            curvature: self.material.curvature(),
            solver: self.solver,
            ..Params::default()
        }
    }
}

/// One row of the summary table.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SummaryRow {
    /// Specimen, e.g. `G1-HM`.
    pub specimen: String,
    /// Loading path.
    pub loading: String,
    /// Void ratio after consolidation.
    pub e0: f64,
    /// Interior void ratio after consolidation (sub-box one d50 in from every wall,
    /// [`crate::measures::interior_void_ratio_d50`]).
    #[serde(default)]
    pub e0_interior: Option<f64>,
    /// Coordination number after consolidation.
    pub z0: f64,
    /// Mean normal contact force after consolidation, N.
    pub fn0: f64,
    /// Peak q/p.
    pub peak_qp: f64,
    /// εz at the peak.
    pub ez_at_peak: f64,
    /// q/p at the end.
    pub qp_end: f64,
    /// εv at the end.
    pub ev_end: f64,
    /// Mean Kn after consolidation, N/m.
    pub kn0: f64,
    /// Mean ks after consolidation, N/m.
    pub ks0: f64,
    /// Largest inertial number during shear.
    pub inertial_max: f64,
    /// Largest relative deviation of the lateral wall stress from its target during shear.
    pub servo_error: f64,
    /// Largest relative difference between contact and wall mean stress during shear.
    pub stress_mismatch: f64,
    /// Largest bias of a lateral wall held at σ0 during shear: `|mean(σ_wall)/σ0 − 1|` over the
    /// shear records, the worst of the walls at σ0 (x and y walls; y walls for constant b).
    #[serde(default)]
    pub lateral_bias: f64,
    /// The standard deviation of that wall's stress over the shear records, over σ0 (the
    /// largest of the walls at σ0).
    #[serde(default)]
    pub lateral_std: f64,
    /// Peak q/p from the wall stresses (beside the paper's `peak_qp` from eq. 6).
    #[serde(default)]
    pub peak_qp_wall: f64,
    /// q/p from the wall stresses at the end.
    #[serde(default)]
    pub qp_end_wall: f64,
    /// DEM steps of the shear.
    #[serde(default)]
    pub steps: u64,
    /// The time step of the shear, s (`dt_fraction` of this model's own critical step: the
    /// steps of two models compare their costs at their own stable steps; at one common step
    /// the cost scales with `steps · dt / dt_common`).
    #[serde(default)]
    pub dt: f64,
}

/// Summarises the records of one shear run.
pub fn summarise(specimen: &str, loading: Loading, confining: f64, recs: &[Record]) -> Option<SummaryRow> {
    let first = recs.first()?;
    let last = recs.last()?;
    let peak = recs.iter().max_by(|a, b| a.qp.total_cmp(&b.qp))?;
    let servo_error = recs
        .iter()
        .skip(1)
        .map(|r| match loading {
            Loading::ConstantB => (r.sy / confining - 1.0).abs(),
            _ => (r.sx / confining - 1.0).abs().max((r.sy / confining - 1.0).abs()),
        })
        .fold(0.0, f64::max);
    let stress_mismatch = recs.iter().map(|r| if r.p_wall > 0.0 { (r.p_full / r.p_wall - 1.0).abs() } else { 0.0 }).fold(0.0, f64::max);
    let shear = &recs[1.min(recs.len() - 1)..];
    let walls_at_confining: &[fn(&Record) -> f64] = match loading {
        Loading::ConstantB => &[|r| r.s_ylo, |r| r.s_yhi],
        _ => &[|r| r.s_xlo, |r| r.s_xhi, |r| r.s_ylo, |r| r.s_yhi],
    };
    let (mut lateral_bias, mut lateral_std) = (0.0f64, 0.0f64);
    for wall in walls_at_confining {
        let n = shear.len() as f64;
        let mean = shear.iter().map(wall).sum::<f64>() / n;
        let var = shear.iter().map(|r| (wall(r) - mean).powi(2)).sum::<f64>() / n;
        lateral_bias = lateral_bias.max((mean / confining - 1.0).abs());
        lateral_std = lateral_std.max(var.sqrt() / confining);
    }
    let peak_wall = recs.iter().map(|r| r.qp_wall).fold(0.0, f64::max);
    Some(SummaryRow {
        specimen: specimen.to_string(),
        loading: loading.name().to_string(),
        e0: first.e,
        e0_interior: first.e_interior,
        z0: first.z,
        fn0: first.mean_fn,
        peak_qp: peak.qp,
        ez_at_peak: peak.ez,
        qp_end: last.qp,
        ev_end: last.ev,
        kn0: first.mean_kn,
        ks0: first.mean_ks,
        inertial_max: recs.iter().map(|r| r.inertial).fold(0.0, f64::max),
        servo_error,
        stress_mismatch,
        lateral_bias,
        lateral_std,
        peak_qp_wall: peak_wall,
        qp_end_wall: last.qp_wall,
        steps: last.step,
        dt: if last.step > first.step { (last.time - first.time) / (last.step - first.step) as f64 } else { 0.0 },
    })
}

/// The summary as a fixed-width text table.
pub fn summary_table(rows: &[SummaryRow]) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "q/p: eq. 6 over particle contacts (the paper's); qp_w: from the wall stresses. σ3 bias/std: the lateral walls at σ0, mean and spread over the shear.");
    let _ = writeln!(
        o,
        "{:<8} {:<11} {:>6} {:>6} {:>6} {:>9} {:>7} {:>7} {:>7} {:>8} {:>9} {:>9} {:>8} {:>7} {:>7} {:>8} {:>8} {:>9} {:>9}",
        "specimen", "loading", "e0", "e0_int", "Z0", "<fn>0 N", "peakq/p", "at ez", "q/p end", "ev end", "Kn0 N/m", "ks0 N/m", "I max", "peak_w", "end_w", "σ3 bias", "σ3 std", "steps", "dt s"
    );
    for r in rows {
        let _ = writeln!(
            o,
            "{:<8} {:<11} {:>6.3} {:>6} {:>6.3} {:>9.4} {:>7.3} {:>7.4} {:>7.3} {:>8.4} {:>9.3e} {:>9.3e} {:>8.1e} {:>7.3} {:>7.3} {:>7.2}% {:>7.2}% {:>9} {:>9.3e}",
            r.specimen,
            r.loading,
            r.e0,
            r.e0_interior.map_or("-".to_string(), |x| format!("{x:.3}")),
            r.z0,
            r.fn0,
            r.peak_qp,
            r.ez_at_peak,
            r.qp_end,
            r.ev_end,
            r.kn0,
            r.ks0,
            r.inertial_max,
            r.peak_qp_wall,
            r.qp_end_wall,
            100.0 * r.lateral_bias,
            100.0 * r.lateral_std,
            r.steps,
            r.dt
        );
    }
    o
}

/// Options of a run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Continue from the checkpoints in `out` (refused when the scene differs from the run's
    /// manifest).
    pub resume: bool,
    /// Replace the results of an earlier run in `out` (without it they are refused).
    pub force: bool,
    /// No progress bar.
    pub quiet: bool,
    /// Stop (with checkpoints written) after this many shear steps in this invocation; for
    /// tests of `--resume`.
    pub stop_after: Option<u64>,
    /// Run only this model's part of the run (its step (d) and shears), so that the models of
    /// one run can go on at once in the same directory, each in its own process. Scheduling
    /// only: the files written are those of the whole run. The preparation (steps (a)–(c))
    /// must be done (`{group}-HM.world.json`), and an LS model needs the consolidated worlds
    /// of the LS models before it in `models`, so that `prep.csv` gains its rows in the same
    /// order as in one process. `summary.csv` is written by a run without this option once
    /// every part is done.
    pub only_model: Option<ModelName>,
}

/// The run directory's manifest file.
pub const MANIFEST_FILE: &str = "manifest.json";

/// True for the files a run writes into its directory (see the module documentation).
pub fn is_result_file(name: &str) -> bool {
    let fixed = ["scene.toml", MANIFEST_FILE, "prep.csv", "summary.csv", "summary.txt"];
    let suffixes = [".world.json", ".ckpt.json", ".state.json", ".done.json"];
    let snapshot = ["_start_", "_end_"].iter().any(|m| name.contains(m)) && (name.ends_with(".csv") || name.ends_with(".vtk")) && name.starts_with('G');
    fixed.contains(&name) || suffixes.iter().any(|x| name.ends_with(x)) || crate::figures::parse_run_name(name).is_some() || snapshot
}

/// The result files of an earlier run in `dir` (sorted), plus `plots/` if it holds figures.
pub fn result_files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).into_iter().flatten().filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).filter(|n| is_result_file(n)).collect();
    v.sort();
    let plots = dir.join("plots");
    if std::fs::read_dir(&plots).into_iter().flatten().filter_map(|e| e.ok()).any(|e| e.file_name().to_string_lossy().ends_with(".svg")) {
        v.push("plots/".into());
    }
    v
}

/// Removes the result files of an earlier run (only files a run writes; others are kept).
fn clear_results(dir: &Path) -> Result<()> {
    for n in result_files(dir) {
        if n == "plots/" {
            for e in std::fs::read_dir(dir.join("plots")).into_iter().flatten().filter_map(|e| e.ok()) {
                if e.file_name().to_string_lossy().ends_with(".svg") {
                    std::fs::remove_file(e.path()).map_err(|x| Error::io("removing", &e.path(), x))?;
                }
            }
        } else {
            let p = dir.join(&n);
            std::fs::remove_file(&p).map_err(|e| Error::io("removing", &p, e))?;
        }
    }
    Ok(())
}

/// The manifest of a scene: every field of the effective scene (`section.key`).
pub fn manifest(scene: &TriaxialScene) -> Result<checkpoint::Manifest> {
    let v = toml::Value::try_from(scene).map_err(|e| Error::parse("scene", e))?;
    let mut inputs = std::collections::BTreeMap::new();
    checkpoint::flatten_toml(&v, "", &mut inputs);
    Ok(checkpoint::Manifest::new("triaxial", inputs))
}

/// A checkpoint of the run: the world, the manifest, the marks of `outputs` (files in `out`).
fn save_ckpt<S: serde::Serialize>(rig: &DemRig, path: &Path, out: &Path, manifest: &checkpoint::Manifest, state: Option<&S>, outputs: &[&str]) -> Result<()> {
    let outputs = outputs.iter().map(|f| checkpoint::OutputMark::of(out, f)).collect::<Result<Vec<_>, _>>()?;
    let state = state.map(|s| serde_json::to_value(s).map_err(|e| Error::parse_file(path, e))).transpose()?;
    let c = checkpoint::Checkpoint { manifest: Some(manifest.clone()), state, outputs, ..checkpoint::Checkpoint::bare(rig.world.clone()) };
    checkpoint::save_checkpoint(&c, path)
}

/// Loads a checkpoint of this run: validated, its manifest equal to `manifest`.
fn load_ckpt(path: &Path, manifest: &checkpoint::Manifest) -> Result<checkpoint::Checkpoint> {
    let c = checkpoint::load_checkpoint(path)?;
    let m = c.manifest.as_ref().ok_or_else(|| Error::resume(path, "no manifest (written by an older curvdem); start afresh with --force"))?;
    m.check_resume(manifest, path, RESUME_MAY_DIFFER)?;
    Ok(c)
}

/// The shear's overlap watchdog, `protocol.shear_overlap_limit` (absent: the DEM default),
/// set without touching the world's caches (`World::set_max_overlap_fraction`): a no-op
/// where the world has it already, so resumed runs stay bit-identical.
fn set_shear_overlap_limit(rig: &mut DemRig, cfg: &protocol::ProtocolConfig) -> Result<()> {
    let f = cfg.shear_overlap_limit.unwrap_or(Params::default().max_overlap_fraction);
    rig.world.set_max_overlap_fraction(f).map_err(|e| Error::input("protocol.shear_overlap_limit", e.to_string()))
}

/// Inputs a run may be resumed with at another value: checks that change no bit of a run they
/// do not stop (`protocol.shear_overlap_limit`, the shear's overlap watchdog).
const RESUME_MAY_DIFFER: &[&str] = &["protocol.shear_overlap_limit"];

/// The preparation's phases, steps (a)–(c), in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
enum PrepPhase {
    Gas,
    Cycle,
    ConsolidatePrep,
    ConsolidateHm,
}

/// Where an interrupted preparation stands (the state of `{group}-prep.ckpt.json`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct PrepState {
    phase: PrepPhase,
    cursor: protocol::PhaseCursor,
    /// Steps of the earlier phases (for the abort hook's step count).
    steps_before: u64,
}

/// Steps (a)–(c): generates the specimen and prepares the G-HM specimen, writing `prep.csv`
/// (one row per phase) and `{group}-HM.world.json`. Every `checkpoint_every` steps of a phase
/// (at its next chunk, zeroing or check) the rig, the phase's cursor and prep.csv's mark go to
/// `{group}-prep.ckpt.json`, from which `resume` continues bit for bit; the file is removed once
/// the specimen is consolidated.
fn prepare(scene: &TriaxialScene, out: &Path, manifest: &checkpoint::Manifest, resume: bool, bar: &mut ProgressBar) -> Result<DemRig> {
    let g = scene.group.name();
    let cfg = &scene.protocol;
    let d50 = scene.gsd.diameter_at(0.5);
    let prep_csv = out.join("prep.csv");
    let prep_ckpt = out.join(format!("{g}-prep.ckpt.json"));
    let hm_path = out.join(format!("{g}-HM.world.json"));
    let (mut rig, mut st) = if resume && prep_ckpt.exists() {
        let c = load_ckpt(&prep_ckpt, manifest)?;
        let st: PrepState = c.state_as(&prep_ckpt)?;
        if !c.outputs.iter().any(|m| m.file == "prep.csv") {
            return Err(Error::resume(&prep_ckpt, "no mark of prep.csv; start afresh with --force"));
        }
        c.reconcile_outputs(out, &prep_ckpt)?;
        bar.message(&format!("{g}-prep: resuming in phase {:?} at step {}", st.phase, st.cursor.steps));
        (DemRig::from_world(c.world, scene.dt_fraction), st)
    } else {
        let _ = std::fs::remove_file(&prep_csv);
        let sp = specimen::generate(&SpecimenConfig { group: scene.group, particles: scene.particles, gsd: scene.gsd.clone(), gas_fraction: scene.gas_fraction, seed: scene.seed })?;
        bar.message(&format!("{g}: {} grains generated, gas void ratio {:.3}, box {:.3} mm", sp.grains.len(), sp.void_ratio(), 1e3 * (sp.hi.x - sp.lo.x)));
        let mut rig = DemRig::new(&sp, scene.params(scene.material.prep_model), scene.material.density, scene.dt_fraction)?;
        if let Some(f) = cfg.prep_overlap_limit { rig.set_overlap_limit(f); }
        (rig, PrepState { phase: PrepPhase::Gas, cursor: protocol::PhaseCursor::default(), steps_before: 0 })
    };
    // An empty prep.csv exists from the start, so that every checkpoint can mark it.
    let mut prep = Recorder::append(&prep_csv).map_err(|e| Error::io("appending to", &prep_csv, e))?;
    let label = format!("{g}-prep");
    let prep_friction = cfg.prep_friction.unwrap_or(scene.material.friction);
    let prep_name = format!("iso-{}", scene.material.prep_model.name());
    loop {
        let before = st.steps_before;
        let mut pr = |p: &protocol::Progress| {
            bar.report(&label, p);
            checkpoint::abort_point_in_preparation(before + p.steps);
        };
        let pause_at = st.cursor.steps.saturating_add(scene.checkpoint_every);
        let c = &mut st.cursor;
        let done = match st.phase {
            PrepPhase::Gas => protocol::compress_gas_until(&mut rig, cfg, prep_friction, d50, c, pause_at, &mut pr)?,
            PrepPhase::Cycle => protocol::cycle_until(&mut rig, cfg, c, pause_at, &mut pr)?,
            PrepPhase::ConsolidatePrep => protocol::consolidate_until(&mut rig, scene.material.model(scene.material.prep_model), &prep_name, cfg, d50, [cfg.confining; 3], c, pause_at, &mut pr)?,
            PrepPhase::ConsolidateHm => protocol::consolidate_until(&mut rig, scene.material.model(ModelName::HM), "iso-HM", cfg, d50, [cfg.confining; 3], c, pause_at, &mut pr)?,
        };
        if let Some(r) = done {
            prep.write(&r.last).map_err(|e| Error::io("writing", &prep_csv, e))?;
            let next = match st.phase {
                PrepPhase::Gas => PrepPhase::Cycle,
                PrepPhase::Cycle => PrepPhase::ConsolidatePrep,
                PrepPhase::ConsolidatePrep => {
                    if cfg.prep_overlap_limit.is_some() { rig.set_overlap_limit(Params::default().max_overlap_fraction); }
                    PrepPhase::ConsolidateHm
                }
                PrepPhase::ConsolidateHm => {
                    bar.message(&format!("{g}-HM consolidated: e = {:.4}, Z = {:.3}, p_wall = {:.1} kPa, p (all contacts) = {:.1} kPa, p (particle contacts, eq. 6) = {:.1} kPa", r.last.e, r.last.z, r.last.p_wall / 1e3, r.last.p_full / 1e3, r.last.p / 1e3));
                    break;
                }
            };
            st = PrepState { phase: next, cursor: protocol::PhaseCursor::default(), steps_before: st.steps_before + r.steps };
        }
        save_ckpt(&rig, &prep_ckpt, out, manifest, Some(&st), &["prep.csv"])?;
    }
    save_ckpt(&rig, &hm_path, out, manifest, None::<&PrepState>, &["prep.csv"])?;
    let _ = std::fs::remove_file(&prep_ckpt);
    Ok(rig)
}

/// Runs a scene. Returns the summary rows (also written to `summary.csv` / `summary.txt`).
///
/// Without `resume`, a directory that holds results ([`result_files`]) is refused unless
/// `force` (then they are removed first). With `resume`, the directory's manifest and every
/// checkpoint's must equal the scene's (differences are refused, naming the fields); each
/// checkpoint carries the marks of the record files, which are checked (missing or edited
/// rows are an error naming the file) and truncated to the checkpoint, so the resumed
/// outputs are byte-identical to an uninterrupted run.
pub fn run(scene: &TriaxialScene, opt: &RunOptions) -> Result<Vec<SummaryRow>> {
    scene.validate()?;
    let out = &opt.out;
    std::fs::create_dir_all(out).map_err(|e| Error::io("creating", out, e))?;
    let manifest = manifest(scene)?;
    let manifest_path = out.join(MANIFEST_FILE);
    let earlier = result_files(out);
    let hm_path = out.join(format!("{}-HM.world.json", scene.group.name()));
    if let Some(only) = opt.only_model {
        if !scene.models.contains(&only) {
            return Err(Error::input("--only-model", format!("{}: valid is one of the run's models ({})", only.name(), scene.models.iter().map(|m| m.name()).collect::<Vec<_>>().join(", "))));
        }
        if only != ModelName::HM && !(opt.resume && hm_path.exists()) {
            return Err(Error::input("--only-model", format!("{}: needs --resume and the prepared specimen {} (the HM part prepares it)", only.name(), hm_path.display())));
        }
    }
    if opt.resume {
        if manifest_path.exists() {
            checkpoint::Manifest::read(&manifest_path)?.check_resume(&manifest, &manifest_path, RESUME_MAY_DIFFER)?;
        } else if !earlier.is_empty() {
            return Err(Error::resume(&manifest_path, format!("missing, so the results in {} cannot be checked against the scene; start afresh with --force", out.display())));
        }
    } else if !earlier.is_empty() {
        if !opt.force {
            return Err(Error::resume(out, format!(
                "holds the results of an earlier run ({}{}): continue it with --resume or replace them with --force",
                earlier.iter().take(4).cloned().collect::<Vec<_>>().join(", "),
                if earlier.len() > 4 { format!(" and {} more", earlier.len() - 4) } else { String::new() }
            )));
        }
        clear_results(out)?;
    }
    // The first write is the probe: an unwritable directory fails before any step.
    manifest.write(&manifest_path).map_err(|e| Error::NothingRun(Box::new(e)))?;
    write_atomic(&out.join("scene.toml"), scene.to_toml().as_bytes()).map_err(Error::Write)?;
    let mut bar = ProgressBar::new(opt.quiet);
    let g = scene.group.name();
    let cfg = &scene.protocol;
    let d50 = scene.gsd.diameter_at(0.5);
    let prep_csv = out.join("prep.csv");

    // Steps (a)–(c): the G-HM specimen. `prep_mark` is prep.csv at the last consolidated
    // checkpoint; a consolidation that is run again first truncates prep.csv to it.
    let (hm, mut prep_mark) = if opt.resume && hm_path.exists() {
        bar.message(&format!("resuming: {} found", hm_path.display()));
        let c = load_ckpt(&hm_path, &manifest)?;
        let mark = c.outputs.iter().find(|m| m.file == "prep.csv").cloned();
        if let Some(m) = &mark {
            m.check(out, &hm_path)?;
        }
        (DemRig::from_world(c.world, scene.dt_fraction), mark)
    } else {
        let rig = prepare(scene, out, &manifest, opt.resume, &mut bar)?;
        let mark = checkpoint::OutputMark::of(out, "prep.csv")?;
        (rig, Some(mark))
    };

    let mut rows = Vec::new();
    let mut budget = opt.stop_after;
    for &m in &scene.models {
        let spec = format!("{g}-{}", m.name());
        // Step (d): LS1 / LS2 from the G-HM configuration.
        let cons_path = out.join(format!("{spec}.world.json"));
        if let Some(only) = opt.only_model {
            if m != only {
                // Another part's model: an LS model before `only` must be consolidated already
                // (its row in prep.csv comes first); its mark is the one to reconcile against.
                let before = scene.models.iter().position(|&x| x == m) < scene.models.iter().position(|&x| x == only);
                if m != ModelName::HM && before {
                    if !cons_path.exists() {
                        return Err(Error::input("--only-model", format!("{}: the consolidated {} comes first ({} missing; run --only-model {} until it is written)", only.name(), spec, cons_path.display(), m.name())));
                    }
                    let c = load_ckpt(&cons_path, &manifest)?;
                    prep_mark = c.outputs.iter().find(|m| m.file == "prep.csv").cloned();
                    if let Some(mk) = &prep_mark {
                        mk.check(out, &cons_path)?;
                    }
                }
                continue;
            }
        }
        let consolidated = if m == ModelName::HM {
            hm.clone()
        } else if opt.resume && cons_path.exists() {
            let c = load_ckpt(&cons_path, &manifest)?;
            prep_mark = c.outputs.iter().find(|m| m.file == "prep.csv").cloned();
            if let Some(m) = &prep_mark {
                m.check(out, &cons_path)?;
            }
            DemRig::from_world(c.world, scene.dt_fraction)
        } else {
            if let Some(mk) = &prep_mark {
                mk.reconcile(out, &hm_path)?;
            }
            let mut rig = hm.clone();
            let mut prep = Recorder::append(&prep_csv).map_err(|e| Error::io("appending to", &prep_csv, e))?;
            let label = spec.clone();
            let r = protocol::consolidate(&mut rig, scene.material.model(m), &format!("iso-{}", m.name()), cfg, d50, &mut |p| bar.report(&label, p))?;
            prep.write(&r.last).map_err(|e| Error::io("writing", &prep_csv, e))?;
            bar.message(&format!("{spec} consolidated: e = {:.4}, Z = {:.3}, p_wall = {:.1} kPa, p (all contacts) = {:.1} kPa, p (particle contacts, eq. 6) = {:.1} kPa", r.last.e, r.last.z, r.last.p_wall / 1e3, r.last.p_full / 1e3, r.last.p / 1e3));
            save_ckpt(&rig, &cons_path, out, &manifest, None::<&ShearState>, &["prep.csv"])?;
            prep_mark = Some(checkpoint::OutputMark::of(out, "prep.csv")?);
            rig
        };
        for &loading in &scene.loadings {
            let run = format!("{spec}-{}", loading.name());
            let csv_name = format!("{run}.csv");
            let csv = out.join(&csv_name);
            let ckpt = out.join(format!("{run}.ckpt.json"));
            let done_path = out.join(format!("{run}.done.json"));
            // A shear state beside the checkpoint is the layout before the state moved into
            // the checkpoint; it is never read.
            let _ = std::fs::remove_file(out.join(format!("{run}.state.json")));
            let done = if opt.resume && done_path.exists() {
                let c = load_ckpt(&done_path, &manifest)?;
                c.reconcile_outputs(out, &done_path)?;
                true
            } else {
                false
            };
            if !done {
                let (mut rig, mut state) = if opt.resume && ckpt.exists() {
                    let c = load_ckpt(&ckpt, &manifest)?;
                    let st: ShearState = c.state_as(&ckpt)?;
                    if st.loading != loading {
                        return Err(Error::resume(&ckpt, format!("field state.loading = {}: valid is {} (the file's run)", st.loading.name(), loading.name())));
                    }
                    if !c.outputs.iter().any(|m| m.file == csv_name) {
                        return Err(Error::resume(&ckpt, format!("no mark of {csv_name}; start afresh with --force")));
                    }
                    c.reconcile_outputs(out, &ckpt)?;
                    bar.message(&format!("{run}: resuming at step {}", st.steps));
                    let mut rig = DemRig::from_world(c.world, scene.dt_fraction);
                    // the scene's limit, not the checkpoint's (a run may be resumed with another)
                    set_shear_overlap_limit(&mut rig, cfg)?;
                    (rig, st)
                } else {
                    if opt.resume && csv.exists() {
                        bar.message(&format!("{run}: no checkpoint {}: the shear restarts from step 0", ckpt.display()));
                    }
                    let mut rig = consolidated.clone();
                    // Shear always uses the paper's friction (preparation may have used
                    // `protocol.prep_friction`).
                    rig.set_friction(scene.material.friction);
                    set_shear_overlap_limit(&mut rig, cfg)?;
                    let st = ShearState::start(&rig, loading);
                    let _ = std::fs::remove_file(&csv);
                    vtk::write_snapshot(out, &format!("{run}_start"), &rig.snapshot()).map_err(Error::Write)?;
                    (rig, st)
                };
                let mut rec = Recorder::append(&csv).map_err(|e| Error::io("appending to", &csv, e))?;
                loop {
                    let chunk = match budget {
                        Some(b) => scene.checkpoint_every.min(b),
                        None => scene.checkpoint_every,
                    };
                    let label = run.clone();
                    let mut record = |r: &Record| {
                        rec.write(r).map_err(|e| Error::io("writing", &csv, e))?;
                        checkpoint::abort_point(r.step);
                        Ok(())
                    };
                    protocol::shear(&mut rig, &mut state, cfg, d50, scene.material.density, chunk, &mut record, &mut |p| bar.report(&label, p))?;
                    if let Some(b) = budget.as_mut() {
                        *b = b.saturating_sub(chunk);
                    }
                    if state.done { break; }
                    // Checkpoint: the world, the shear state and the records' mark, one file.
                    save_ckpt(&rig, &ckpt, out, &manifest, Some(&state), &[&csv_name])?;
                    checkpoint::abort_point(state.steps);
                    if budget == Some(0) {
                        bar.message(&format!("{run}: stopped at step {} (checkpoint written; continue with --resume)", state.steps));
                        return Ok(rows);
                    }
                }
                vtk::write_snapshot(out, &format!("{run}_end"), &rig.snapshot()).map_err(Error::Write)?;
                save_ckpt(&rig, &done_path, out, &manifest, Some(&state), &[&csv_name])?;
                let _ = std::fs::remove_file(&ckpt);
            }
            let recs = read_records(&csv)?;
            let row = summarise(&spec, loading, cfg.confining, &recs).ok_or_else(|| Error::input(csv.display().to_string(), "no records"))?;
            bar.message(&format!("{run}: peak q/p {:.3} at εz {:.4}, end q/p {:.3}, εv {:.4}", row.peak_qp, row.ez_at_peak, row.qp_end, row.ev_end));
            rows.push(row);
        }
    }
    if let Some(only) = opt.only_model {
        bar.message(&format!("{g}-{}: part done; run again without --only-model for summary.csv", only.name()));
        return Ok(rows);
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in &rows {
        w.serialize(r).map_err(|e| Error::parse("summary.csv", e))?;
    }
    let summary = w.into_inner().map_err(|e| Error::parse("summary.csv", e.into_error()))?;
    write_atomic(&out.join("summary.csv"), &summary).map_err(Error::Write)?;
    write_atomic(&out.join("summary.txt"), summary_table(&rows).as_bytes()).map_err(Error::Write)?;
    Ok(rows)
}
