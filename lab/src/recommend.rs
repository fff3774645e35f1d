//! `curvdem recommend SCENE.toml --tolerance T`: the cheapest contact model, HM kernel method
//! and time-step fraction whose measured deviation from HM stays within `T` for the scene's
//! particle group, from the committed measurement tables (embedded at build time, so that
//! the answer is versioned with the code):
//!
//! - `reference/charts/models_study.csv` (`curvdem study models`): LS1 and LS2 against the
//!   same seed's HM, at the common step and at each model's own fraction of its critical step,
//!   several seeds; and HM of every seed against seed 1's (the spread between specimens);
//! - `reference/charts/method_study.csv` (`curvdem study method`): HM with the paper's kernels
//!   (`Method::Paper`), and with kinematic contact reuse (`[solver] reuse_angle`, rows
//!   `reuse-ANGLE`), against the accurate ones at 0.2 of the critical step;
//! - `reference/charts/dt_study.csv` (`curvdem study dt`): HM at larger fractions of the
//!   critical step (at most 1: the loop's own step check on). Its deviations are from a run
//!   at 0.025, so the deviation from HM at 0.2 is bounded by the triangle inequality,
//!   `|x_f − x_0.2| <= |x_f − x_ref| + |x_0.2 − x_ref|`, and that bound is what counts (q/p
//!   and εv only: the study records no Z or ⟨fn⟩).
//!
//! The reference of every deviation is HM with the accurate kernels at 0.2 of its critical
//! step, the laboratory's default; its cost is 1. A choice's measured error is the largest
//! deviation of the quantity over the test, the largest over the seeds measured; its cost the
//! mean over the seeds of its CPU per 1 % of axial strain over the reference's. The answer is
//! the cheapest choice with error `<= T` that costs less than the reference; when there is
//! none, the reference itself, with the smallest error any cheaper choice reached. Warnings
//! name every way the scene lies outside what was measured (particle count, time step,
//! strain, loading, material and protocol constants).

use curvdem_kernels::Method;

use crate::error::{Error, Result};
use crate::specimen::Group;
use crate::triaxial::{ModelName, TriaxialScene};

/// A scene's particle count is within the measured region when it is within this factor of a
/// measured count. The costs per contact-step are flat in N (`scaling_*`: within 1.1× from
/// 500 to 20 000 grains), but the deviations are not: at 300 grains LS1's largest |Δq/p| from
/// HM is 0.09–0.17 over three seeds, at 5000 grains (G1 campaign) its seed-to-seed spread
/// shrinks with the specimen; a factor 2 keeps the scene within the specimen sizes where the
/// committed numbers apply without extrapolation.
pub const PARTICLES_FACTOR: f64 = 2.0;

/// The time-step fraction of the runs of `method_study.csv` (`curvdem study method`'s
/// default, with which the committed table was made: `reference/charts/README.md`).
pub const METHOD_STUDY_DT_FRACTION: f64 = 0.2;

/// The fraction of the critical step of the reference (HM, accurate kernels): the
/// laboratory's default, at which `models_study.csv` and `method_study.csv` shear HM.
pub const REFERENCE_DT_FRACTION: f64 = 0.2;

/// Relative slack when two fractions are compared (the tables' fractions are computed, e.g.
/// 0.19999999999999998 for 0.2).
const FRACTION_SLACK: f64 = 1e-9;

/// The quantity whose deviation is held to the tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// The stress ratio q/p (eq. 6).
    Qp,
    /// The volumetric strain εv.
    Ev,
    /// The coordination number Z.
    Z,
    /// The mean normal contact force ⟨fn⟩, relative.
    Fn,
}

impl Quantity {
    /// Parses `qp`, `ev`, `z`, `fn`.
    pub fn parse(s: &str) -> Result<Quantity> {
        match s {
            "qp" => Ok(Quantity::Qp),
            "ev" => Ok(Quantity::Ev),
            "z" => Ok(Quantity::Z),
            "fn" => Ok(Quantity::Fn),
            _ => Err(Error::input("quantity", format!("must be qp, ev, z or fn, got `{s}`"))),
        }
    }
    /// How the quantity is printed.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::Qp => "|Δ q/p|",
            Quantity::Ev => "|Δ εv|",
            Quantity::Z => "|Δ Z|",
            Quantity::Fn => "|Δ⟨fn⟩|/⟨fn⟩",
        }
    }
}

/// The four largest deviations of a row (the columns of `models_study.csv` and
/// `method_study.csv`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviations {
    /// Largest |Δ q/p|.
    pub qp: f64,
    /// Largest |Δ εv|.
    pub ev: f64,
    /// Largest |Δ Z|.
    pub z: f64,
    /// Largest |Δ⟨fn⟩| / ⟨fn⟩.
    pub fn_rel: f64,
}

impl Deviations {
    /// The deviation of `q`.
    pub fn of(&self, q: Quantity) -> f64 {
        match q {
            Quantity::Qp => self.qp,
            Quantity::Ev => self.ev,
            Quantity::Z => self.z,
            Quantity::Fn => self.fn_rel,
        }
    }
}

/// A row of `models_study.csv` (the columns the recommender reads).
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct ModelsMeasurement {
    /// Group.
    pub group: String,
    /// Grains.
    pub particles: usize,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// `common` or `own`.
    pub dt_rule: String,
    /// Seed.
    pub seed: u64,
    /// `same-seed HM` or `seed-1 HM`.
    pub against: String,
    /// Step over the model's own critical step.
    pub dt_fraction_own: f64,
    /// Strain reached.
    pub strain: f64,
    /// Largest |Δ q/p|.
    pub qp_dev_max: f64,
    /// Largest |Δ εv|.
    pub ev_dev_max: f64,
    /// Largest |Δ Z|.
    pub z_dev_max: f64,
    /// Largest |Δ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_max: f64,
    /// `ok` or `stopped`.
    pub status: String,
    /// Cost over the same seed's HM at the common step.
    pub timing_cost_over_hm: f64,
}

impl ModelsMeasurement {
    /// The deviations.
    pub fn dev(&self) -> Deviations { Deviations { qp: self.qp_dev_max, ev: self.ev_dev_max, z: self.z_dev_max, fn_rel: self.fn_dev_max } }
}

/// A row of `method_study.csv`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct MethodMeasurement {
    /// Group.
    pub group: String,
    /// `accurate`, `paper`, `roundoff`, `reuse-ANGLE`.
    pub run: String,
    /// Strain reached.
    pub strain: f64,
    /// Largest |Δ q/p| from the accurate run.
    pub qp_dev_max: f64,
    /// Largest |Δ εv|.
    pub ev_dev_max: f64,
    /// Largest |Δ Z|.
    pub z_dev_max: f64,
    /// Largest |Δ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_max: f64,
    /// `ok` or `stopped`.
    pub status: String,
    /// Cost over the accurate run.
    pub timing_cost_over_accurate: f64,
}

impl MethodMeasurement {
    /// The deviations.
    pub fn dev(&self) -> Deviations { Deviations { qp: self.qp_dev_max, ev: self.ev_dev_max, z: self.z_dev_max, fn_rel: self.fn_dev_max } }
}

/// A row of `dt_study.csv`.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct DtMeasurement {
    /// Group.
    pub group: String,
    /// `reference` or `study`.
    pub role: String,
    /// Step over the critical step.
    pub dt_fraction: f64,
    /// Strain reached.
    pub strain: f64,
    /// CPU per 1 %.
    pub cpu_s_per_pct: f64,
    /// Largest |Δ q/p| from the reference run.
    pub qp_error: f64,
    /// Largest |Δ εv| from the reference run.
    pub ev_error: f64,
    /// `ok` or `stopped`.
    pub status: String,
}

/// The measurement tables.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Measurements {
    /// `models_study.csv`.
    pub models: Vec<ModelsMeasurement>,
    /// `method_study.csv`.
    pub method: Vec<MethodMeasurement>,
    /// `dt_study.csv`.
    pub dt: Vec<DtMeasurement>,
}

fn parse_table<T: serde::de::DeserializeOwned>(name: &str, text: &str) -> Result<Vec<T>> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    r.deserialize().enumerate().map(|(i, x)| x.map_err(|e| Error::parse(format!("{name} row {}", i + 1), e))).collect()
}

impl Measurements {
    /// The committed tables, embedded when the crate was built.
    pub fn committed() -> Result<Measurements> {
        Measurements::from_csv(
            include_str!("../../reference/charts/models_study.csv"),
            include_str!("../../reference/charts/method_study.csv"),
            include_str!("../../reference/charts/dt_study.csv"),
        )
    }
    /// Tables from CSV text (the columns of the study outputs; extra columns are ignored).
    pub fn from_csv(models: &str, method: &str, dt: &str) -> Result<Measurements> {
        Ok(Measurements { models: parse_table("models_study.csv", models)?, method: parse_table("method_study.csv", method)?, dt: parse_table("dt_study.csv", dt)? })
    }
}

/// One measured choice.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// The contact model.
    pub model: ModelName,
    /// The HM kernel method (`Accurate` for LS, where it does not enter).
    pub method: Method,
    /// The time step over the model's own critical step.
    pub dt_fraction: f64,
    /// The kinematic contact reuse angle, rad (`[solver] reuse_angle`; 0: none).
    pub reuse_angle: f64,
    /// The largest measured deviation of the quantity from the reference, over the test and
    /// the seeds (for the dt-study choices, the triangle-inequality bound).
    pub error: f64,
    /// CPU per 1 % of axial strain over the reference's (mean over the seeds).
    pub cost: f64,
    /// Specimens measured.
    pub seeds: usize,
    /// The strain over which the deviation was measured.
    pub strain: f64,
    /// Where the measurement comes from.
    pub source: &'static str,
}

impl Choice {
    fn describe(&self) -> String {
        let method = if self.model == ModelName::HM { format!(", {} kernels", if self.method.is_accurate() { "accurate" } else { "paper's" }) } else { String::new() };
        let reuse = if self.reuse_angle > 0.0 { format!(", contact reuse {:e} rad ([solver] reuse_angle)", self.reuse_angle) } else { String::new() };
        format!("{}{method}{reuse}, dt = {:.3} of its critical step", self.model.name(), self.dt_fraction)
    }
}

/// The reference: HM, accurate kernels, at [`REFERENCE_DT_FRACTION`].
fn reference_choice() -> Choice {
    Choice { model: ModelName::HM, method: Method::Accurate, dt_fraction: REFERENCE_DT_FRACTION, reuse_angle: 0.0, error: 0.0, cost: 1.0, seeds: 0, strain: 0.0, source: "the reference of every measurement" }
}

fn near(a: f64, b: f64) -> bool { (a - b).abs() <= FRACTION_SLACK * a.abs().max(b.abs()) }

/// Every measured choice other than the reference for `group` and `q`. A choice with a
/// stopped run in any seed is left out (it did not finish the test).
pub fn choices(m: &Measurements, group: Group, q: Quantity) -> Vec<Choice> {
    let g = group.name();
    let mut out = Vec::new();
    // LS1 and LS2 (and HM under the `own` rule when its step differs from the reference's).
    let rows: Vec<&ModelsMeasurement> = m.models.iter().filter(|r| r.group == g && r.against == "same-seed HM").collect();
    let mut keys: Vec<(&str, &str)> = rows.iter().map(|r| (r.model.as_str(), r.dt_rule.as_str())).collect();
    keys.sort();
    keys.dedup();
    for (model, rule) in keys {
        let set: Vec<&&ModelsMeasurement> = rows.iter().filter(|r| r.model == model && r.dt_rule == rule).collect();
        let Ok(name) = ModelName::parse(model) else { continue };
        let fraction = set.iter().map(|r| r.dt_fraction_own).sum::<f64>() / set.len() as f64;
        if name == ModelName::HM && near(fraction, REFERENCE_DT_FRACTION) {
            continue;
        }
        if set.iter().any(|r| r.status != "ok") {
            continue;
        }
        let error = set.iter().map(|r| r.dev().of(q)).fold(0.0f64, f64::max);
        out.push(Choice {
            model: name,
            method: Method::Accurate,
            dt_fraction: fraction,
            reuse_angle: 0.0,
            error,
            cost: set.iter().map(|r| r.timing_cost_over_hm).sum::<f64>() / set.len() as f64,
            seeds: set.len(),
            strain: set.iter().map(|r| r.strain).fold(f64::INFINITY, f64::min),
            source: if rule == "common" { "study models (the three models at one step)" } else { "study models (each model at its own fraction)" },
        });
    }
    // HM with the paper's kernels.
    let paper: Vec<&MethodMeasurement> = m.method.iter().filter(|r| r.group == g && r.run == "paper").collect();
    if !paper.is_empty() && paper.iter().all(|r| r.status == "ok") {
        out.push(Choice {
            model: ModelName::HM,
            method: Method::Paper,
            dt_fraction: METHOD_STUDY_DT_FRACTION,
            reuse_angle: 0.0,
            error: paper.iter().map(|r| r.dev().of(q)).fold(0.0f64, f64::max),
            cost: paper.iter().map(|r| r.timing_cost_over_accurate).sum::<f64>() / paper.len() as f64,
            seeds: paper.len(),
            strain: paper.iter().map(|r| r.strain).fold(f64::INFINITY, f64::min),
            source: "study method (the paper's kernels against the accurate ones)",
        });
    }
    // HM with kinematic contact reuse, one choice per measured angle.
    let mut angles: Vec<f64> = m.method.iter().filter(|r| r.group == g).filter_map(|r| r.run.strip_prefix("reuse-")?.parse().ok()).collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    for angle in angles {
        let set: Vec<&MethodMeasurement> = m.method.iter().filter(|r| r.group == g && r.run.strip_prefix("reuse-").and_then(|a| a.parse::<f64>().ok()) == Some(angle)).collect();
        if set.iter().any(|r| r.status != "ok") {
            continue;
        }
        out.push(Choice {
            model: ModelName::HM,
            method: Method::Accurate,
            dt_fraction: METHOD_STUDY_DT_FRACTION,
            reuse_angle: angle,
            error: set.iter().map(|r| r.dev().of(q)).fold(0.0f64, f64::max),
            cost: set.iter().map(|r| r.timing_cost_over_accurate).sum::<f64>() / set.len() as f64,
            seeds: set.len(),
            strain: set.iter().map(|r| r.strain).fold(f64::INFINITY, f64::min),
            source: "study method (kinematic contact reuse against solving every contact)",
        });
    }
    // HM at other fractions (q/p and εv only), bounded through the dt study's reference run.
    let dt_err = |r: &DtMeasurement| match q {
        Quantity::Qp => Some(r.qp_error),
        Quantity::Ev => Some(r.ev_error),
        Quantity::Z | Quantity::Fn => None,
    };
    let study: Vec<&DtMeasurement> = m.dt.iter().filter(|r| r.group == g && r.role == "study" && r.status == "ok" && r.dt_fraction <= 1.0).collect();
    if let Some(base) = study.iter().find(|r| near(r.dt_fraction, REFERENCE_DT_FRACTION)) {
        for r in study.iter().filter(|r| !near(r.dt_fraction, REFERENCE_DT_FRACTION)) {
            let (Some(e), Some(e0)) = (dt_err(r), dt_err(base)) else { continue };
            out.push(Choice {
                model: ModelName::HM,
                method: Method::Accurate,
                dt_fraction: r.dt_fraction,
                reuse_angle: 0.0,
                error: e + e0,
                cost: r.cpu_s_per_pct / base.cpu_s_per_pct,
                seeds: 1,
                strain: r.strain.min(base.strain),
                source: "study dt (HM at another step; bound through the study's reference run)",
            });
        }
    }
    out
}

/// The cheapest choice with `error <= tolerance` that costs less than the reference (ties:
/// the smaller error); `None` when there is none.
pub fn cheapest_within(choices: &[Choice], tolerance: f64) -> Option<&Choice> {
    choices.iter().filter(|c| c.error <= tolerance && c.cost < 1.0).min_by(|a, b| a.cost.total_cmp(&b.cost).then(a.error.total_cmp(&b.error)))
}

/// The recommender's answer for one scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Recommendation {
    /// The scene's group.
    pub group: Group,
    /// The quantity.
    pub quantity: Quantity,
    /// The tolerance.
    pub tolerance: f64,
    /// The answer: a cheaper choice, or the reference.
    pub choice: Choice,
    /// True when `choice` is the reference because no cheaper choice stays within the tolerance.
    pub fallback: bool,
    /// With a fallback: the cheaper choice of smallest error (what would be needed).
    pub closest: Option<Choice>,
    /// The largest deviation of HM between specimens (seed k against seed 1), when measured.
    pub spread: Option<f64>,
    /// The scene's requested models that exceed the tolerance, with their measured error.
    pub requested_over: Vec<(ModelName, f64)>,
    /// Every way the scene lies outside the measurements.
    pub warnings: Vec<String>,
}

/// Checks a tolerance: `0 < tolerance < inf`.
pub fn check_tolerance(tolerance: f64) -> Result<()> {
    if tolerance > 0.0 && tolerance.is_finite() { Ok(()) } else { Err(Error::range("tolerance", tolerance, "0 < tolerance < inf")) }
}

/// The recommendation for `scene` (see the module documentation).
pub fn recommend(m: &Measurements, scene: &TriaxialScene, q: Quantity, tolerance: f64) -> Result<Recommendation> {
    check_tolerance(tolerance)?;
    let group = scene.group;
    let all = choices(m, group, q);
    let mut warnings = Vec::new();
    if all.is_empty() {
        warnings.push(format!("no measurement of {} for {} in the tables: the reference is the only answer", q.label(), group.name()));
    }
    let measured_n: Vec<usize> = {
        let mut v: Vec<usize> = m.models.iter().filter(|r| r.group == group.name()).map(|r| r.particles).collect();
        v.sort();
        v.dedup();
        v
    };
    let n = scene.particles as f64;
    if !measured_n.iter().any(|&k| n <= k as f64 * PARTICLES_FACTOR && n >= k as f64 / PARTICLES_FACTOR) {
        warnings.push(format!("{} particles: the models were measured at {:?} grains (within a factor {PARTICLES_FACTOR} counts as measured); the deviations between models and between specimens depend on the specimen size", scene.particles, measured_n));
    }
    let max_fraction = all.iter().map(|c| c.dt_fraction).fold(REFERENCE_DT_FRACTION, f64::max);
    if scene.dt_fraction > max_fraction * (1.0 + FRACTION_SLACK) {
        warnings.push(format!("dt_fraction {}: measured up to {max_fraction} of the critical step for {}", scene.dt_fraction, group.name()));
    }
    let (choice, fallback, closest) = match cheapest_within(&all, tolerance) {
        Some(c) => (c.clone(), false, None),
        None => (reference_choice(), true, all.iter().filter(|c| c.cost < 1.0).min_by(|a, b| a.error.total_cmp(&b.error)).cloned()),
    };
    // The strain to which the answer was measured (with a fallback, the furthest any choice was).
    let strain = scene.protocol.final_strain;
    let measured_strain = if fallback { all.iter().map(|c| c.strain).fold(0.0, f64::max) } else { choice.strain };
    if strain > measured_strain * (1.0 + FRACTION_SLACK) {
        warnings.push(format!("protocol.final_strain {strain}: the deviations were measured up to εz = {measured_strain:.4} for {}; beyond it they may grow (the 5000-grain G1 campaign: reference/charts/models_campaign_g1_5000.csv)", group.name()));
    }
    let other_loadings: Vec<&str> = scene.loadings.iter().filter(|l| **l != crate::protocol::Loading::Compression).map(|l| l.name()).collect();
    if !other_loadings.is_empty() {
        warnings.push(format!("loadings {other_loadings:?}: measured in triaxial compression only"));
    }
    let d = TriaxialScene::default();
    let (a, b) = (&scene.material, &d.material);
    let differs: Vec<&str> = [
        ("material.friction", a.friction, b.friction),
        ("material.shear_modulus", a.shear_modulus, b.shear_modulus),
        ("material.poisson", a.poisson, b.poisson),
        ("material.ls1", a.ls1, b.ls1),
        ("material.ls2", a.ls2, b.ls2),
        ("material.local_damping", a.local_damping, b.local_damping),
        ("material.density", a.density, b.density),
        ("protocol.confining", scene.protocol.confining, d.protocol.confining),
        ("protocol.strain_rate", scene.protocol.strain_rate, d.protocol.strain_rate),
    ]
    .into_iter()
    .filter(|(_, x, y)| x != y)
    .map(|(n, _, _)| n)
    .collect();
    if !differs.is_empty() {
        warnings.push(format!("{} differ from the measured scenes' (the laboratory's defaults)", differs.join(", ")));
    }
    let spread = m.models.iter().filter(|r| r.group == group.name() && r.against == "seed-1 HM" && r.dt_rule == "common").map(|r| r.dev().of(q)).fold(None, |a: Option<f64>, d| Some(a.map_or(d, |a| a.max(d))));
    let requested_over = scene
        .models
        .iter()
        .filter(|&&mn| mn != ModelName::HM)
        .filter_map(|&mn| all.iter().filter(|c| c.model == mn).map(|c| c.error).reduce(f64::min).filter(|&e| e > tolerance).map(|e| (mn, e)))
        .collect();
    Ok(Recommendation { group, quantity: q, tolerance, choice, fallback, closest, spread, requested_over, warnings })
}

impl std::fmt::Display for Recommendation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let q = self.quantity.label();
        writeln!(f, "{}: {q} <= {}", self.group.name(), self.tolerance)?;
        let c = &self.choice;
        if self.fallback {
            writeln!(f, "use {} (the reference, cost 1.00)", c.describe())?;
            match &self.closest {
                Some(x) => writeln!(f, "  no cheaper measured choice stays within {}: the closest, {}, deviates by {:.3e} at {:.2}× the cost ({}, {} specimen(s) to εz = {:.4})", self.tolerance, x.describe(), x.error, x.cost, x.source, x.seeds, x.strain)?,
                None => writeln!(f, "  no cheaper choice was measured for this group and quantity")?,
            }
        } else {
            writeln!(f, "use {}", c.describe())?;
            writeln!(f, "  measured {q} from HM (accurate, 0.2): {:.3e} (largest over {} specimen(s), to εz = {:.4}); cost {:.2}× HM's CPU per 1 % ({})", c.error, c.seeds, c.strain, c.cost, c.source)?;
        }
        if let Some(s) = self.spread {
            let rel = if s > self.tolerance { "above" } else { "within" };
            writeln!(f, "  for scale: HM's own spread between specimens of this scene is {s:.3e} ({rel} the tolerance)")?;
        }
        for (m, e) in &self.requested_over {
            writeln!(f, "  the scene asks for {}: its smallest measured {q} is {e:.3e}, above the tolerance", m.name())?;
        }
        for w in &self.warnings {
            writeln!(f, "warning: outside the measured region: {w}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small hand-made table for G3: the choices, their errors (largest over seeds) and
    /// costs (mean over seeds) for q/p are
    /// LS1 common 0.03 at 0.6; LS1 own 0.06 at 0.4375 (seeds 0.04, 0.06: mean 0.05);
    /// LS2 own 0.25 at 0.3; LS2 common stopped in one seed (left out, however cheap);
    /// HM paper 0.02 at 0.9; HM at 0.5 of the critical step 0.02 + 0.01 = 0.03 at 0.5; HM at
    /// 3.0 stopped; HM seed-to-seed spread 0.05.
    const MODELS: &str = "group,particles,model,dt_rule,seed,against,dt_fraction_own,strain,qp_dev_max,ev_dev_max,z_dev_max,fn_dev_max,status,timing_cost_over_hm
G3,300,HM,common,1,same-seed HM,0.2,0.005,0,0,0,0,ok,1.0
G3,300,HM,own,1,same-seed HM,0.19999999999999998,0.005,0,0,0,0,ok,1.0
G3,300,LS1,common,1,same-seed HM,0.14,0.005,0.03,1e-4,0.1,0.02,ok,0.6
G3,300,LS1,own,1,same-seed HM,0.2,0.005,0.04,1e-4,0.1,0.02,ok,0.375
G3,300,LS1,own,2,same-seed HM,0.2,0.005,0.06,2e-4,0.2,0.03,ok,0.5
G3,300,LS2,own,1,same-seed HM,0.2,0.005,0.2,1e-3,0.5,0.1,ok,0.3
G3,300,LS2,own,2,same-seed HM,0.2,0.005,0.25,1e-3,0.6,0.1,ok,0.3
G3,300,LS2,common,1,same-seed HM,0.14,0.005,0.001,1e-5,0.01,0.001,ok,0.1
G3,300,LS2,common,2,same-seed HM,0.14,0.002,0.001,1e-5,0.01,0.001,stopped,0.1
G3,300,HM,common,2,seed-1 HM,0.2,0.005,0.05,3e-4,0.3,0.04,ok,1.0
";
    const METHOD: &str = "group,run,strain,qp_dev_max,ev_dev_max,z_dev_max,fn_dev_max,status,timing_cost_over_accurate
G3,accurate,0.03,0,0,0,0,ok,1.0
G3,paper,0.03,0.02,1e-4,0.1,0.05,ok,0.9
";
    const DT: &str = "group,role,dt_fraction,strain,cpu_s_per_pct,qp_error,ev_error,status
G3,reference,0.025,0.005,80,0,0,ok
G3,study,0.2,0.005,10,0.01,1e-5,ok
G3,study,0.5,0.005,5,0.02,2e-5,ok
G3,study,3.0,0.001,1,0,0,stopped
";

    fn table() -> Measurements { Measurements::from_csv(MODELS, METHOD, DT).unwrap() }

    fn scene(group: Group) -> TriaxialScene {
        let mut s = TriaxialScene { group, particles: 300, ..TriaxialScene::default() };
        s.protocol.final_strain = 0.005;
        s
    }

    fn answer(t: f64) -> Recommendation { recommend(&table(), &scene(Group::G3), Quantity::Qp, t).unwrap() }

    /// The cheapest choice within the tolerance, at five tolerances. Wrong variants run and
    /// caught: choosing the most expensive choice within the tolerance (0.3 gives HM paper);
    /// ignoring the tolerance (every answer LS2); the mean over seeds in place of the largest
    /// (0.055 gives LS1 own, mean 0.05); keeping a choice with a stopped seed (every answer
    /// LS2 common at 0.1); the dt-study deviation without the reference's share (0.025 gives
    /// HM at 0.5, 0.02).
    #[test]
    fn the_cheapest_choice_within_the_tolerance_is_chosen() {
        let pick = |t: f64| {
            let r = answer(t);
            (r.choice.model, r.choice.method, r.choice.dt_fraction, r.fallback)
        };
        assert_eq!(pick(0.3), (ModelName::LS2, Method::Accurate, 0.2, false));
        assert_eq!(pick(0.1), (ModelName::LS1, Method::Accurate, 0.2, false));
        assert_eq!(pick(0.055), (ModelName::HM, Method::Accurate, 0.5, false));
        assert_eq!(pick(0.04), (ModelName::HM, Method::Accurate, 0.5, false));
        assert_eq!(pick(0.025), (ModelName::HM, Method::Paper, 0.2, false));
        let r = answer(0.1);
        assert_eq!((r.choice.error, r.choice.cost, r.choice.seeds), (0.06, 0.4375, 2));
        assert_eq!(r.spread, Some(0.05));
    }

    /// Below every cheaper choice's error the answer is the reference, with the closest choice
    /// named (HM paper, 0.02). Fails if the fallback picks the cheapest choice anyway, or names
    /// another closest choice.
    #[test]
    fn nothing_within_the_tolerance_falls_back_to_the_reference() {
        let r = answer(0.01);
        assert!(r.fallback);
        assert_eq!((r.choice.model, r.choice.method, r.choice.dt_fraction, r.choice.cost), (ModelName::HM, Method::Accurate, REFERENCE_DT_FRACTION, 1.0));
        let c = r.closest.clone().unwrap();
        assert_eq!((c.model, c.method, c.error), (ModelName::HM, Method::Paper, 0.02));
        let text = r.to_string();
        assert!(text.contains("the reference") && text.contains("no cheaper measured choice") && text.contains("2.000e-2"), "{text}");
        assert!(text.contains("above the tolerance") && text.contains("LS1"), "{text}");
    }

    /// The quantities read their own columns: for Z the HM-at-0.5 choice is not measured
    /// (the dt study has no Z), so 0.15 gives LS1 common (0.1, 0.6) and not HM at 0.5; for εv
    /// 1.5e-4 gives HM at 0.5 (3e-5) over LS1 own (2e-4). Fails if a quantity reads q/p's column.
    #[test]
    fn each_quantity_reads_its_own_deviation() {
        let t = table();
        let z = recommend(&t, &scene(Group::G3), Quantity::Z, 0.15).unwrap();
        assert_eq!((z.choice.model, z.choice.dt_fraction), (ModelName::LS1, 0.14));
        let ev = recommend(&t, &scene(Group::G3), Quantity::Ev, 1.5e-4).unwrap();
        assert_eq!((ev.choice.model, ev.choice.dt_fraction), (ModelName::HM, 0.5));
        let f = recommend(&t, &scene(Group::G3), Quantity::Fn, 0.025).unwrap();
        assert_eq!((f.choice.model, f.choice.dt_fraction), (ModelName::LS1, 0.14));
    }

    /// A scene inside the table's region has no warning; one with 5000 grains, friction 0.5,
    /// the strain of a full test, extension and dt 0.9 has one for each, naming the field.
    /// A group the table does not hold falls back with a warning. Each fails if its check is
    /// removed.
    #[test]
    fn a_scene_outside_the_measured_region_is_warned_about() {
        assert!(answer(0.1).warnings.is_empty(), "{:?}", answer(0.1).warnings);
        let mut s = scene(Group::G3);
        s.particles = 5000;
        s.material.friction = 0.5;
        s.protocol.final_strain = 0.4;
        s.loadings = vec![crate::protocol::Loading::Extension];
        s.dt_fraction = 0.9;
        let w = recommend(&table(), &s, Quantity::Qp, 0.1).unwrap().warnings.join("\n");
        for key in ["5000 particles", "material.friction", "final_strain 0.4", "extension", "dt_fraction 0.9"] {
            assert!(w.contains(key), "{key} missing from {w}");
        }
        let g1 = recommend(&table(), &scene(Group::G1), Quantity::Qp, 0.1).unwrap();
        assert!(g1.fallback && g1.warnings.iter().any(|w| w.contains("no measurement")), "{:?}", g1.warnings);
    }

    /// Kinematic reuse rows (`reuse-ANGLE`) are choices: with a reuse at 1e-4 rad of q/p error
    /// 0.035 at 0.45 of the cost, 0.04 takes it over HM at 0.5 (0.03 at 0.5); the answer names
    /// the scene key. A reuse angle with a stopped run is left out (1e-5 at 0.2 would otherwise
    /// win at 0.1), and a reuse above the tolerance is not taken (0.025 stays HM paper).
    #[test]
    fn reuse_rows_are_choices() {
        let method = format!("{METHOD}G3,reuse-1e-4,0.03,0.035,1e-4,0.1,0.05,ok,0.45\nG3,reuse-1e-5,0.03,0.001,1e-5,0.01,0.001,stopped,0.2\n");
        let t = Measurements::from_csv(MODELS, &method, DT).unwrap();
        let r = recommend(&t, &scene(Group::G3), Quantity::Qp, 0.04).unwrap();
        assert_eq!((r.choice.model, r.choice.method, r.choice.reuse_angle, r.choice.cost), (ModelName::HM, Method::Accurate, 1e-4, 0.45));
        assert!(r.to_string().contains("contact reuse 1e-4 rad ([solver] reuse_angle)"), "{r}");
        let r = recommend(&t, &scene(Group::G3), Quantity::Qp, 0.1).unwrap();
        assert_eq!(r.choice.model, ModelName::LS1);
        let r = recommend(&t, &scene(Group::G3), Quantity::Qp, 0.025).unwrap();
        assert_eq!((r.choice.method, r.choice.reuse_angle), (Method::Paper, 0.0));
    }

    /// Tolerances that are not positive and finite, and unknown quantities, are refused naming
    /// the field and its range.
    #[test]
    fn bad_tolerance_and_quantity_are_refused() {
        for t in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            let e = recommend(&table(), &scene(Group::G3), Quantity::Qp, t).unwrap_err().to_string();
            assert!(e.contains("tolerance") && e.contains("0 < tolerance < inf"), "{e}");
        }
        let e = Quantity::parse("q").unwrap_err().to_string();
        assert!(e.contains("quantity") && e.contains("qp, ev, z or fn"), "{e}");
    }
}
