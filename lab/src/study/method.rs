//! `curvdem study method`: the elliptical Hertz–Mindlin kernels' two methods
//! (`Method::Accurate`, the default, against `Method::Paper`, the paper's printed approximations
//! of K, E and the ellipse ratio) over a whole triaxial curve, set against the packing's own
//! round-off divergence.
//!
//! For each group the consolidated HM specimen of [`super::dt`]'s preparation (same scene and
//! work directory) is sheared in compression (`σ3 = 100 kPa`) to `strain` three times from the
//! same state at `dt_fraction` of its critical step: with `Accurate`, with `Paper`, and with
//! `Accurate` from the centres scaled by `1 ± 1e-12` ([`super::solver::perturbed_centres`],
//! the harness's rerun perturbation). Record by record (the records are taken at the same axial
//! strains), the deviation of q/p, εv, Z and ⟨fn⟩ (relative) of the `Paper` run and of the
//! perturbed run from the `Accurate` run: when the method's deviation is not above the
//! perturbed run's, the two methods are indistinguishable in this test (the packing's chaos
//! hides the difference). The cost is each run's thread CPU time per 1 % of axial strain. One
//! more `Accurate` shear per kinematic reuse angle (`SolverSettings::reuse_angle`) puts the
//! reuse's speed against its effect on the curve.

use std::path::{Path, PathBuf};

use curvdem_kernels::Method;
use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::error::{Error, Result};
use crate::record::Record;
use crate::specimen::Group;

/// The study's inputs (the defaults are the committed charts').
#[derive(Clone, Debug)]
pub struct MethodStudy {
    /// Groups (default G3 and G2).
    pub groups: Vec<Group>,
    /// Grains (default 300).
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
    /// Axial strain of each shear, in (0, 0.4] (default 0.03).
    pub strain: f64,
    /// Time step over the consolidated specimen's critical step, in (0, 1] (default 0.2).
    pub dt_fraction: f64,
    /// Kinematic contact reuse angles, rad (`solver.reuse_angle`, each in (0, 1e-4]): one more
    /// `Accurate` shear per angle, named `reuse-ANGLE` (default 1e-5 and 1e-4; may be empty).
    pub reuse: Vec<f64>,
    /// Where the specimens are prepared (shared with `study dt`; reused when present).
    pub work: PathBuf,
    /// No progress lines.
    pub quiet: bool,
    /// Worker threads, in [1, 64] (default 2).
    pub threads: usize,
}

impl Default for MethodStudy {
    fn default() -> Self {
        MethodStudy { groups: vec![Group::G3, Group::G2], particles: 300, seed: 1, strain: 0.03, dt_fraction: 0.2, reuse: vec![1e-5, 1e-4], work: PathBuf::from("study-work"), quiet: false, threads: 2 }
    }
}

impl MethodStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.groups.is_empty() { return Err(Error::input("groups", "give at least one of G1, G2, G3")); }
        if self.particles < crate::triaxial::MIN_PARTICLES { return Err(Error::range("particles", self.particles, format!("{} <= particles", crate::triaxial::MIN_PARTICLES))); }
        if !(self.strain > 0.0 && self.strain <= 0.4) { return Err(Error::range("strain", self.strain, "0 < strain <= 0.4")); }
        if !(self.dt_fraction > 0.0 && self.dt_fraction <= 1.0) { return Err(Error::range("dt_fraction", self.dt_fraction, "0 < dt_fraction <= 1")); }
        if !(1..=64).contains(&self.threads) { return Err(Error::range("threads", self.threads, "1 <= threads <= 64")); }
        for &r in &self.reuse {
            if !(r > 0.0 && r <= curvdem_kernels::geom::SolverSettings::REUSE_ANGLE_MAX) { return Err(Error::range("reuse", r, "0 < reuse <= 1e-4 (rad)")); }
        }
        Ok(())
    }
}

/// One shear of the method study. The columns up to `watchdog` are deterministic; the
/// `timing_*` columns are measured.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MethodRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `accurate`, `paper`, `roundoff` (accurate from the perturbed centres), or `reuse-ANGLE`
    /// (accurate with kinematic contact reuse at ANGLE rad).
    pub run: String,
    /// Time step, s.
    pub dt: f64,
    /// Steps done.
    pub steps: u64,
    /// Axial strain reached.
    pub strain: f64,
    /// Records compared with the accurate run's.
    pub records: usize,
    /// Largest |q/p − q/p_accurate| over the test.
    pub qp_dev_max: f64,
    /// Mean of it over the records.
    pub qp_dev_mean: f64,
    /// Largest |εv − εv_accurate|.
    pub ev_dev_max: f64,
    /// Largest |Z − Z_accurate|.
    pub z_dev_max: f64,
    /// Largest |⟨fn⟩ − ⟨fn⟩_accurate| / ⟨fn⟩_accurate.
    pub fn_dev_max: f64,
    /// Peak q/p of the run.
    pub qp_peak: f64,
    /// `ok` or `stopped`.
    pub status: String,
    /// The loop's message when stopped.
    pub watchdog: String,
    /// Measured: CPU time of the shear, s.
    pub timing_cpu_s: f64,
    /// Measured: CPU time per 1 % of axial strain, s.
    pub timing_cpu_s_per_pct: f64,
    /// Measured: its ratio to the accurate run's.
    pub timing_cost_over_accurate: f64,
}

/// One record's deviations from the accurate run's (the curves of the charts).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MethodCurveRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `paper`, `roundoff` or `reuse-ANGLE`.
    pub run: String,
    /// Axial strain of the accurate run's record.
    pub ez: f64,
    /// q/p − q/p_accurate.
    pub dqp: f64,
    /// εv − εv_accurate.
    pub dev: f64,
    /// Z − Z_accurate.
    pub dz: f64,
    /// (⟨fn⟩ − ⟨fn⟩_accurate) / ⟨fn⟩_accurate.
    pub dfn_rel: f64,
}

/// What the study produced.
#[derive(Clone, Debug, Default)]
pub struct MethodReport {
    /// One row per shear.
    pub rows: Vec<MethodRow>,
    /// The deviations record by record.
    pub curves: Vec<MethodCurveRow>,
}

pub(super) fn deviations(group: &str, run: &str, a: &[Record], r: &[Record]) -> Vec<MethodCurveRow> {
    a.iter()
        .zip(r)
        .map(|(x, y)| MethodCurveRow {
            group: group.into(),
            run: run.into(),
            ez: y.ez,
            dqp: x.qp - y.qp,
            dev: x.ev - y.ev,
            dz: x.micro.z - y.micro.z,
            dfn_rel: if y.micro.mean_fn > 0.0 { (x.micro.mean_fn - y.micro.mean_fn) / y.micro.mean_fn } else { 0.0 },
        })
        .collect()
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study method: {m}");
    }
}

/// Runs the study (see the module documentation); the shears of a group run on `threads`
/// workers.
pub fn run(s: &MethodStudy) -> Result<MethodReport> {
    s.validate()?;
    let mut rep = MethodReport::default();
    for &g in &s.groups {
        let (mut scene, worlds) = super::dt::prepare_specimens(&s.work, g, s.particles, s.seed, s.quiet, false)?;
        scene.protocol.final_strain = s.strain;
        let acc = worlds[0].1.clone();
        let with_method = |w: &curvdem_kernels::dem::World, m: Method| -> Result<curvdem_kernels::dem::World> {
            let mut w = w.clone();
            let p = *w.params();
            w.set_params(curvdem_kernels::dem::Params { model: p.model.with_method(m), ..p })?;
            Ok(w)
        };
        let with_reuse = |w: &curvdem_kernels::dem::World, angle: f64| -> Result<curvdem_kernels::dem::World> {
            let mut w = with_method(w, Method::Accurate)?;
            let p = *w.params();
            w.set_params(curvdem_kernels::dem::Params { solver: curvdem_kernels::geom::SolverSettings { reuse_angle: angle, ..p.solver }, ..p })?;
            Ok(w)
        };
        let mut runs = vec![("accurate".to_string(), with_method(&acc, Method::Accurate)?), ("paper".to_string(), with_method(&acc, Method::Paper)?), ("roundoff".to_string(), super::solver::perturbed_centres(&acc, super::solver::ROUNDOFF_REL)?)];
        for &r in &s.reuse {
            runs.push((format!("reuse-{r:e}"), with_reuse(&acc, r)?));
        }
        let dt = s.dt_fraction * acc.critical_timestep();
        say(s.quiet, &format!("{}: {} shears to {} on {} threads", g.name(), runs.len(), s.strain, s.threads));
        let shears = super::dt::parallel(&runs, s.threads, |(name, w)| {
            let r = super::dt::shear(w, &scene, dt, false);
            if let Ok(sh) = &r {
                say(s.quiet, &format!("{} {name}: {} steps to {:.4}, {:.1} s CPU", g.name(), sh.steps, sh.strain, sh.cpu));
            }
            r
        });
        let shears = shears.into_iter().collect::<Result<Vec<_>>>()?;
        let reference = &shears[0];
        if let Some(m) = &reference.stopped {
            return Err(Error::input("strain", format!("the accurate run of {} stopped: {m}", g.name())));
        }
        let ref_cost = reference.cpu / (100.0 * reference.strain);
        for ((name, _), sh) in runs.iter().zip(&shears) {
            let dev = deviations(g.name(), name, &sh.records, &reference.records);
            let max = |f: fn(&MethodCurveRow) -> f64| dev.iter().map(|d| f(d).abs()).fold(0.0, f64::max);
            let cost = sh.cpu / (100.0 * sh.strain);
            rep.rows.push(MethodRow {
                group: g.name().into(),
                run: name.clone(),
                dt: sh.dt,
                steps: sh.steps,
                strain: sh.strain,
                records: dev.len(),
                qp_dev_max: max(|d| d.dqp),
                qp_dev_mean: if dev.is_empty() { f64::NAN } else { dev.iter().map(|d| d.dqp.abs()).sum::<f64>() / dev.len() as f64 },
                ev_dev_max: max(|d| d.dev),
                z_dev_max: max(|d| d.dz),
                fn_dev_max: max(|d| d.dfn_rel),
                qp_peak: sh.records.iter().map(|r| r.qp).fold(f64::NEG_INFINITY, f64::max),
                status: if sh.stopped.is_some() { "stopped".into() } else { "ok".into() },
                watchdog: sh.stopped.clone().unwrap_or_default(),
                timing_cpu_s: sh.cpu,
                timing_cpu_s_per_pct: cost,
                timing_cost_over_accurate: cost / ref_cost,
            });
            if name != "accurate" {
                rep.curves.extend(dev);
            }
        }
    }
    Ok(rep)
}

/// The charts: the deviations of q/p and εv, and of Z and ⟨fn⟩, against the axial strain.
pub fn charts(rep: &MethodReport) -> Vec<(&'static str, Chart)> {
    let mut groups: Vec<String> = rep.rows.iter().map(|r| r.group.clone()).collect();
    groups.dedup();
    let label = |run: &str| match run {
        "paper" => "Paper − Accurate".to_string(),
        "roundoff" => "round-off rerun − Accurate".to_string(),
        r => format!("reuse {} rad − Accurate", r.strip_prefix("reuse-").unwrap_or(r)),
    };
    let mut runs: Vec<String> = rep.curves.iter().map(|c| c.run.clone()).collect();
    runs.dedup();
    runs.sort_by_key(|r| (r != "paper", r != "roundoff", r.clone()));
    runs.dedup();
    let mut macro_ = Chart::new("HM kernels: Paper against Accurate over the triaxial curve, with the round-off divergence", Axis::linear("axial strain εz"), Axis::log("|deviation from the Accurate run|"));
    let mut micro = Chart::new("HM kernels: coordination and mean normal force, Paper and round-off against Accurate", Axis::linear("axial strain εz"), Axis::log("|deviation from the Accurate run|"));
    for g in &groups {
        for run in &runs {
            let run = run.as_str();
            let c: Vec<&MethodCurveRow> = rep.curves.iter().filter(|c| &c.group == g && c.run == run).collect();
            if c.is_empty() { continue; }
            let (st, st2) = match run { "paper" => (Style::LinePoints, Style::Line), "roundoff" => (Style::Dashed, Style::Dotted), _ => (Style::DashDot, Style::DashDot) };
            macro_ = macro_
                .with(Series::new(format!("{g} q/p, {}", label(run)), c.iter().map(|d| (d.ez, d.dqp.abs())).collect(), st))
                .with(Series::new(format!("{g} εv, {}", label(run)), c.iter().map(|d| (d.ez, d.dev.abs())).collect(), st2));
            micro = micro
                .with(Series::new(format!("{g} Z, {}", label(run)), c.iter().map(|d| (d.ez, d.dz.abs())).collect(), st))
                .with(Series::new(format!("{g} ⟨fn⟩ relative, {}", label(run)), c.iter().map(|d| (d.ez, d.dfn_rel.abs())).collect(), st2));
        }
    }
    vec![("method_deviation_macro.svg", macro_), ("method_deviation_micro.svg", micro)]
}

/// Writes `method_study.csv`, `method_curves.csv` and the charts into `dir`.
pub fn write(rep: &MethodReport, dir: &Path) -> Result<Vec<PathBuf>> {
    let tables = vec![
        ("method_study.csv", super::dt::csv_bytes(&rep.rows, "method_study.csv")?),
        ("method_curves.csv", super::dt::csv_bytes(&rep.curves, "method_curves.csv")?),
    ];
    super::write_outputs(dir, tables, charts(rep))
}
