//! `curvdem study dt`: the time step against the accuracy of a whole triaxial test, and the
//! three contact models' cost against their deviation from HM.
//!
//! For each group, one specimen is prepared by the laboratory ([`triaxial::run`], paper
//! steps (a)–(d), into `WORK/G*/`) and its consolidated HM configuration is sheared
//! (compression, `σ3 = 100 kPa`) to `strain` once per time-step fraction `f` of the critical
//! step (`World::critical_timestep` of the consolidated specimen; `f <= 1` through
//! `set_dt_fraction`, with the loop's per-contact step check; `f > 1` forced, which turns that
//! check off and leaves the energy and overlap watchdogs), and once at the reference fraction.
//! The curve error of a run is the largest difference over the test of its q/p (eq. 6) and εv
//! from the reference run's, record by record (the records are taken at the same axial strains:
//! every 2e-4 below 1 %, every 2e-3 above). A run the loop stops reports the watchdog's message
//! and the strain it reached. The cost is the thread's CPU time per 1 % of axial strain
//! ([`super::CpuClock`]).
//!
//! The model comparison shears the HM, LS1 and LS2 specimens of the same group (LS from the HM
//! configuration, step (d)) at one common step, `model_fraction` times the smallest of their
//! critical steps, and reports each one's cost per 1 % and its largest deviation from HM in
//! q/p and εv over the test.

use std::path::{Path, PathBuf};

use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::checkpoint;
use crate::error::{Error, Result};
use crate::protocol::{self, Loading, ShearState};
use crate::record::Record;
use crate::specimen::Group;
use crate::triaxial::{self, ModelName, RunOptions, TriaxialScene};
use crate::world_rig::DemRig;
use crate::protocol::Rig;

use super::CpuClock;

/// The study's inputs (the defaults are the committed charts').
#[derive(Clone, Debug)]
pub struct DtStudy {
    /// Groups (default G1 and G3).
    pub groups: Vec<Group>,
    /// Grains per specimen (default 300).
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
    /// Axial strain of each shear, in (0, 0.4] (default 0.005).
    pub strain: f64,
    /// The time-step fractions studied, each in (0, 10] (default 0.05 … 1, then 1.25 … 4
    /// beyond the critical step).
    pub fractions: Vec<f64>,
    /// The fraction of the reference run, in (0, 10], below every studied fraction (default 0.025).
    pub reference: f64,
    /// Shear HM, LS1 and LS2 at one step for the model comparison (default true).
    pub models: bool,
    /// The common step of the model comparison as a fraction of the smallest of the models'
    /// critical steps, in (0, 1] (default 0.2, the laboratory's).
    pub model_fraction: f64,
    /// Where the specimens are prepared (reused when present: `--resume` semantics).
    pub work: PathBuf,
    /// No progress lines.
    pub quiet: bool,
    /// Worker threads for the shears of a group, in [1, 64] (default 2).
    pub threads: usize,
}

impl Default for DtStudy {
    fn default() -> Self {
        DtStudy {
            groups: vec![Group::G1, Group::G3],
            particles: 300,
            seed: 1,
            strain: 0.005,
            fractions: vec![0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.85, 1.0, 1.25, 1.5, 2.0, 3.0, 4.0],
            reference: 0.025,
            models: true,
            model_fraction: 0.2,
            work: PathBuf::from("study-work"),
            quiet: false,
            threads: 2,
        }
    }
}

impl DtStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.groups.is_empty() { return Err(Error::input("groups", "give at least one of G1, G2, G3")); }
        if self.particles < triaxial::MIN_PARTICLES { return Err(Error::range("particles", self.particles, format!("{} <= particles", triaxial::MIN_PARTICLES))); }
        if !(self.strain > 0.0 && self.strain <= 0.4) { return Err(Error::range("strain", self.strain, "0 < strain <= 0.4")); }
        if self.fractions.is_empty() { return Err(Error::input("fractions", "give at least one time-step fraction")); }
        for &f in &self.fractions {
            if !(f > 0.0 && f <= 10.0) { return Err(Error::range("fractions", f, "0 < fraction <= 10")); }
        }
        if !(self.reference > 0.0 && self.reference <= 10.0) { return Err(Error::range("reference", self.reference, "0 < reference <= 10")); }
        let smallest = self.fractions.iter().cloned().fold(f64::INFINITY, f64::min);
        if self.reference >= smallest { return Err(Error::range("reference", self.reference, format!("0 < reference < {smallest} (the smallest studied fraction)"))); }
        if !(1..=64).contains(&self.threads) { return Err(Error::range("threads", self.threads, "1 <= threads <= 64")); }
        if !(self.model_fraction > 0.0 && self.model_fraction <= 1.0) { return Err(Error::range("model_fraction", self.model_fraction, "0 < model_fraction <= 1")); }
        Ok(())
    }
}

/// One shear of the time-step study.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DtRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `reference` or `study`.
    pub role: String,
    /// Time step over the critical step.
    pub dt_fraction: f64,
    /// Time step, s.
    pub dt: f64,
    /// Steps done.
    pub steps: u64,
    /// Axial strain reached.
    pub strain: f64,
    /// CPU time of the shear, s.
    pub cpu_s: f64,
    /// CPU time per 1 % of axial strain, s.
    pub cpu_s_per_pct: f64,
    /// Largest |q/p − q/p_ref| over the records both runs have.
    pub qp_error: f64,
    /// Largest |εv − εv_ref| over the records both runs have.
    pub ev_error: f64,
    /// `ok`, or `stopped` (the loop refused a step).
    pub status: String,
    /// The loop's message when stopped (the watchdog's trip), else empty.
    pub watchdog: String,
}

/// One shear of the model comparison.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModelRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// The common time step, s.
    pub dt: f64,
    /// It over this model's own critical step.
    pub dt_fraction_own: f64,
    /// Steps done.
    pub steps: u64,
    /// Axial strain reached.
    pub strain: f64,
    /// CPU time per 1 % of axial strain, s.
    pub cpu_s_per_pct: f64,
    /// Cost over HM's.
    pub cost_over_hm: f64,
    /// Largest |q/p − q/p_HM| over the test.
    pub qp_dev: f64,
    /// Largest |εv − εv_HM| over the test.
    pub ev_dev: f64,
    /// `ok` or `stopped`.
    pub status: String,
    /// The loop's message when stopped.
    pub watchdog: String,
}

/// What the study produced.
#[derive(Clone, Debug, Default)]
pub struct DtReport {
    /// The time-step study.
    pub dt: Vec<DtRow>,
    /// The model comparison.
    pub models: Vec<ModelRow>,
}

/// A finished or stopped shear.
pub(super) struct Shear {
    pub(super) records: Vec<Record>,
    pub(super) steps: u64,
    pub(super) strain: f64,
    pub(super) cpu: f64,
    pub(super) dt: f64,
    pub(super) stopped: Option<String>,
}

/// Largest |a − b| of q/p and of εv over the records both have.
fn curve_difference(a: &[Record], b: &[Record]) -> (f64, f64) {
    a.iter().zip(b).fold((0.0f64, 0.0f64), |(q, v), (x, y)| (q.max((x.qp - y.qp).abs()), v.max((x.ev - y.ev).abs())))
}

/// Shears a consolidated world to `scene.protocol.final_strain` at `dt`.
pub(super) fn shear(world: &curvdem_kernels::dem::World, scene: &TriaxialScene, dt: f64, force: bool) -> Result<Shear> {
    let mut rig = DemRig::from_world(world.clone(), dt / world.critical_timestep());
    rig.world.set_dt(dt, force)?;
    rig.set_friction(scene.material.friction);
    let mut state = ShearState::start(&rig, Loading::Compression);
    let d50 = scene.gsd.diameter_at(0.5);
    let mut records = Vec::new();
    let clock = CpuClock::start();
    let r = protocol::shear(&mut rig, &mut state, &scene.protocol, d50, scene.material.density, u64::MAX, &mut |r: &Record| { records.push(r.clone()); Ok(()) }, &mut |_| {});
    let cpu = clock.seconds();
    let strain = state.axial_strain(&rig).abs();
    let stopped = match r {
        Ok(()) => None,
        Err(e @ (Error::Step(_) | Error::Kernel(_))) => Some(e.to_string()),
        Err(e) => return Err(e),
    };
    Ok(Shear { records, steps: state.steps, strain, cpu, dt, stopped })
}

/// The laboratory scene of one group's specimens.
fn scene_of(group: Group, particles: usize, seed: u64) -> TriaxialScene {
    // The three specimens always (one preparation serves every study).
    TriaxialScene { group, particles, seed, models: vec![ModelName::HM, ModelName::LS1, ModelName::LS2], loadings: vec![Loading::Compression], ..TriaxialScene::default() }
}

/// Prepares (or finds) a group's consolidated specimens; returns the scene of the shears
/// (`final_strain = strain`) and the consolidated worlds by model.
fn prepare(s: &DtStudy, group: Group) -> Result<(TriaxialScene, Vec<(ModelName, curvdem_kernels::dem::World)>)> {
    let (mut scene, worlds) = prepare_specimens(&s.work, group, s.particles, s.seed, s.quiet, s.models)?;
    scene.protocol.final_strain = s.strain;
    Ok((scene, worlds))
}

/// Prepares (or finds, under `work/G*/`) a group's consolidated specimens (paper steps
/// (a)–(d), the laboratory's scene with `particles` grains and `seed`): the scene and the
/// consolidated worlds, HM first, and LS1 and LS2 when `all_models`. Shared by the studies.
pub fn prepare_specimens(work: &Path, group: Group, particles: usize, seed: u64, quiet: bool, all_models: bool) -> Result<(TriaxialScene, Vec<(ModelName, curvdem_kernels::dem::World)>)> {
    let mut prep = scene_of(group, particles, seed);
    // The laboratory's own shear is a token 1e-4 (its records are not used).
    prep.protocol.final_strain = 1e-4;
    let dir = work.join(group.name());
    triaxial::run(&prep, &RunOptions { out: dir.clone(), resume: true, force: false, quiet, stop_after: None, only_model: None })?;
    let mut worlds = Vec::new();
    for &m in prep.models.iter().take(if all_models { 3 } else { 1 }) {
        let p = dir.join(format!("{}-{}.world.json", group.name(), m.name()));
        worlds.push((m, checkpoint::load_checkpoint(&p)?.world));
    }
    Ok((prep, worlds))
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study: {m}");
    }
}

/// Runs independent jobs on `threads` worker threads; the results in the jobs' order (the
/// same bits for any number of threads: every job works on its own copy of the world).
pub(super) fn parallel<J: Sync, T: Send>(jobs: &[J], threads: usize, f: impl Fn(&J) -> T + Sync) -> Vec<T> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let out: Vec<std::sync::Mutex<Option<T>>> = jobs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|sc| {
        for _ in 0..threads.max(1) {
            sc.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(j) = jobs.get(k) else { break };
                let r = f(j);
                if let Ok(mut slot) = out[k].lock() {
                    *slot = Some(r);
                }
            });
        }
    });
    out.into_iter().map(|m| m.into_inner().ok().flatten().expect("every job ran")).collect()
}

/// Runs the study (see the module documentation). The shears of a group are independent and
/// run on `threads` workers, longest first; each one's cost is its own thread's CPU time.
pub fn run(s: &DtStudy) -> Result<DtReport> {
    s.validate()?;
    let mut rep = DtReport::default();
    for &g in &s.groups {
        let (scene, worlds) = prepare(s, g)?;
        let hm = &worlds[0].1;
        let crit = hm.critical_timestep();
        let mut fr: Vec<f64> = s.fractions.clone();
        fr.sort_by(f64::total_cmp);
        // Jobs: (world index, dt, forced); the reference first, then the fractions, then the
        // models at the common step.
        let mut jobs: Vec<(usize, f64, bool)> = vec![(0, s.reference * crit, false)];
        jobs.extend(fr.iter().map(|&f| (0, f * crit, f > 1.0)));
        let common = super::models::common_dt(worlds.iter().map(|(_, w)| w), s.model_fraction);
        if s.models && worlds.len() > 1 {
            jobs.extend((0..worlds.len()).map(|k| (k, common, false)));
        }
        say(s.quiet, &format!("{}: {} shears on {} threads", g.name(), jobs.len(), s.threads));
        let results = parallel(&jobs, s.threads, |&(k, dt, force)| shear(&worlds[k].1, &scene, dt, force));
        let mut results = results.into_iter().collect::<Result<Vec<_>>>()?.into_iter();
        let reference = results.next().ok_or_else(|| Error::input("reference", "no reference run"))?;
        if let Some(m) = &reference.stopped {
            return Err(Error::input("reference", format!("the reference run of {} at {} of the critical step stopped: {m}", g.name(), s.reference)));
        }
        let row = |role: &str, f: f64, sh: &Shear| {
            let (q, v) = curve_difference(&sh.records, &reference.records);
            DtRow {
                group: g.name().into(),
                role: role.into(),
                dt_fraction: f,
                dt: sh.dt,
                steps: sh.steps,
                strain: sh.strain,
                cpu_s: sh.cpu,
                cpu_s_per_pct: if sh.strain > 0.0 { sh.cpu / (100.0 * sh.strain) } else { f64::NAN },
                qp_error: q,
                ev_error: v,
                status: if sh.stopped.is_some() { "stopped".into() } else { "ok".into() },
                watchdog: sh.stopped.clone().unwrap_or_default(),
            }
        };
        rep.dt.push(row("reference", s.reference, &reference));
        say(s.quiet, &format!("{} reference f = {}: {} steps, {:.1} s CPU", g.name(), s.reference, reference.steps, reference.cpu));
        for &f in &fr {
            let sh = results.next().ok_or_else(|| Error::input("fractions", "a run is missing"))?;
            let r = row("study", f, &sh);
            say(s.quiet, &format!("{} f = {f}: {} steps, {:.1} s CPU, |Δq/p| {:.2e}, |Δεv| {:.2e}, {} {}", g.name(), r.steps, r.cpu_s, r.qp_error, r.ev_error, r.status, r.watchdog));
            rep.dt.push(r);
        }
        if s.models && worlds.len() > 1 {
            let runs: Vec<Shear> = results.collect();
            let hm_run = &runs[0];
            let hm_cost = hm_run.cpu / (100.0 * hm_run.strain);
            for ((m, w), sh) in worlds.iter().zip(&runs) {
                let (q, v) = curve_difference(&sh.records, &hm_run.records);
                let cost = sh.cpu / (100.0 * sh.strain);
                let r = ModelRow {
                    group: g.name().into(),
                    model: m.name().into(),
                    dt: common,
                    dt_fraction_own: common / w.critical_timestep(),
                    steps: sh.steps,
                    strain: sh.strain,
                    cpu_s_per_pct: cost,
                    cost_over_hm: cost / hm_cost,
                    qp_dev: q,
                    ev_dev: v,
                    status: if sh.stopped.is_some() { "stopped".into() } else { "ok".into() },
                    watchdog: sh.stopped.clone().unwrap_or_default(),
                };
                say(s.quiet, &format!("{} {} at dt {:.3e} s: {:.2} s CPU per 1 %, {:.2}× HM, |Δq/p| {:.3}, |Δεv| {:.2e}", r.group, r.model, common, r.cpu_s_per_pct, r.cost_over_hm, r.qp_dev, r.ev_dev));
                rep.models.push(r);
            }
        }
    }
    Ok(rep)
}

pub(super) fn csv_bytes<T: serde::Serialize>(rows: &[T], name: &str) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| Error::parse(name, e))?;
    }
    w.into_inner().map_err(|e| Error::parse(name, e.into_error()))
}

/// The charts of a report: error against cost, error against the fraction, and (with the
/// model comparison) the models' deviation from HM against their cost.
pub fn charts(rep: &DtReport) -> Vec<(&'static str, Chart)> {
    let groups: Vec<String> = {
        let mut g: Vec<String> = rep.dt.iter().map(|r| r.group.clone()).collect();
        g.dedup();
        g
    };
    let ok = |r: &&DtRow| r.role == "study" && r.status == "ok";
    let mut cost = Chart::new("Time step: curve error against cost (triaxial compression)", Axis::log("CPU time per 1 % axial strain, s"), Axis::log("largest error against the reference run"));
    let mut frac = Chart::new("Time step: curve error against dt / dt_crit", Axis::log("dt / critical step"), Axis::log("largest error against the reference run"));
    for g in &groups {
        let rows: Vec<&DtRow> = rep.dt.iter().filter(|r| &r.group == g).filter(ok).collect();
        cost = cost
            .with(Series::new(format!("{g} q/p"), rows.iter().map(|r| (r.cpu_s_per_pct, r.qp_error)).collect(), Style::LinePoints))
            .with(Series::new(format!("{g} εv"), rows.iter().map(|r| (r.cpu_s_per_pct, r.ev_error)).collect(), Style::Dashed));
        frac = frac
            .with(Series::new(format!("{g} q/p"), rows.iter().map(|r| (r.dt_fraction, r.qp_error)).collect(), Style::LinePoints))
            .with(Series::new(format!("{g} εv"), rows.iter().map(|r| (r.dt_fraction, r.ev_error)).collect(), Style::Dashed));
        let stopped: Vec<(f64, f64)> = rep.dt.iter().filter(|r| &r.group == g && r.status != "ok").map(|r| (r.dt_fraction, 1.0)).collect();
        if !stopped.is_empty() {
            frac = frac.with(Series::new(format!("{g} stopped by the loop (drawn at 1)"), stopped, Style::Points));
        }
    }
    let mut out = vec![("dt_error_cost.svg", cost), ("dt_error_fraction.svg", frac)];
    if !rep.models.is_empty() {
        let mut m = Chart::new("Contact models at one time step: deviation from HM against cost", Axis::log("CPU time per 1 % axial strain, s"), Axis::linear("largest deviation from HM over the test"));
        for g in &groups {
            let rows: Vec<&ModelRow> = rep.models.iter().filter(|r| &r.group == g && r.model != "HM").collect();
            let hm: Vec<&ModelRow> = rep.models.iter().filter(|r| &r.group == g && r.model == "HM").collect();
            let pts = |f: fn(&ModelRow) -> f64| hm.iter().chain(rows.iter()).map(|r| (r.cpu_s_per_pct, f(r))).collect::<Vec<_>>();
            m = m.with(Series::new(format!("{g} q/p (HM, LS1, LS2)"), pts(|r| r.qp_dev), Style::LinePoints)).with(Series::new(format!("{g} εv × 10 (HM, LS1, LS2)"), pts(|r| 10.0 * r.ev_dev), Style::Dashed));
        }
        out.push(("dt_models.svg", m));
    }
    out
}

/// Writes `dt_study.csv`, `dt_models.csv` (with the comparison) and the charts into `dir`.
pub fn write(rep: &DtReport, dir: &Path) -> Result<Vec<PathBuf>> {
    let mut tables = vec![("dt_study.csv", csv_bytes(&rep.dt, "dt_study.csv")?)];
    if !rep.models.is_empty() {
        tables.push(("dt_models.csv", csv_bytes(&rep.models, "dt_models.csv")?));
    }
    super::write_outputs(dir, tables, charts(rep))
}
