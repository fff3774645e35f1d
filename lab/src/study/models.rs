//! `curvdem study models`: HM, LS1 and LS2 over the first per cent of a triaxial test, each
//! model's deviation from HM against its cost, with the seed-to-seed spread of HM for scale.
//!
//! For each group and each seed `1..=seeds`, the laboratory prepares the three specimens
//! ([`super::dt::prepare_specimens`]: paper steps (a)–(d), HM consolidated and LS1, LS2 from
//! the HM configuration, into `WORK/s<seed>/G*/`). Each consolidated specimen is sheared in
//! compression (`σ3 = 100 kPa`) to `strain` under two time-step rules:
//!
//! - `common`: one step for the three models, `dt_fraction` times the smallest of their
//!   critical steps ([`common_dt`], the step of `study dt`'s model comparison);
//! - `own`: each model at `dt_fraction` of its own critical step (the laboratory's rule).
//!
//! A shear whose step is the same under both rules (HM's, whose critical step is the smallest)
//! is run once and reported under both. Record by record (the records are taken at the same
//! axial strains), each run's q/p, εv, Z and ⟨fn⟩ (relative) are compared with the same seed's
//! HM run under the same rule (`against = same-seed HM`): the largest and the mean absolute
//! deviation over the test. For scale, the HM run of every seed after the first is compared
//! with seed 1's (`against = seed-1 HM`): the spread between specimens of one scene, which no
//! choice of model can be asked to beat. Costs are each shear's thread CPU time per 1 % of
//! axial strain and per contact-step (the mean contact count of the records times the steps).
//!
//! [`campaign_g1`] reads the committed 5000-grain G1 campaign (three seeds, HM, LS1, LS2 each
//! at 0.2 of its own critical step to εz = 40 %) and gives the same deviations at full size.

use std::path::{Path, PathBuf};

use curvdem_kernels::dem::World;
use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::error::{Error, Result};
use crate::record::{read_records, Record};
use crate::specimen::Group;
use crate::triaxial::{self, ModelName};

use super::method::{deviations, MethodCurveRow};

/// The study's inputs (the defaults are the committed charts').
#[derive(Clone, Debug)]
pub struct ModelsStudy {
    /// Groups (default G1, G2, G3).
    pub groups: Vec<Group>,
    /// Grains per specimen (default 300).
    pub particles: usize,
    /// Specimens per group, seeds `1..=seeds`, in [1, 16] (default 3).
    pub seeds: u64,
    /// Axial strain of each shear, in (0, 0.4] (default 0.005).
    pub strain: f64,
    /// The time step over the critical step of either rule, in (0, 1] (default 0.2, the
    /// laboratory's).
    pub dt_fraction: f64,
    /// Where the specimens are prepared, `WORK/s<seed>/G*/` (reused when present).
    pub work: PathBuf,
    /// No progress lines.
    pub quiet: bool,
    /// Worker threads, in [1, 64] (default 2).
    pub threads: usize,
}

impl Default for ModelsStudy {
    fn default() -> Self {
        ModelsStudy { groups: vec![Group::G1, Group::G2, Group::G3], particles: 300, seeds: 3, strain: 0.005, dt_fraction: 0.2, work: PathBuf::from("study-work"), quiet: false, threads: 2 }
    }
}

impl ModelsStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.groups.is_empty() { return Err(Error::input("groups", "give at least one of G1, G2, G3")); }
        if self.particles < triaxial::MIN_PARTICLES { return Err(Error::range("particles", self.particles, format!("{} <= particles", triaxial::MIN_PARTICLES))); }
        if !(1..=16).contains(&self.seeds) { return Err(Error::range("seeds", self.seeds, "1 <= seeds <= 16")); }
        if !(self.strain > 0.0 && self.strain <= 0.4) { return Err(Error::range("strain", self.strain, "0 < strain <= 0.4")); }
        if !(self.dt_fraction > 0.0 && self.dt_fraction <= 1.0) { return Err(Error::range("dt_fraction", self.dt_fraction, "0 < dt_fraction <= 1")); }
        if !(1..=64).contains(&self.threads) { return Err(Error::range("threads", self.threads, "1 <= threads <= 64")); }
        Ok(())
    }
}

/// The common step of a set of consolidated specimens: `fraction` times the smallest of their
/// critical steps (shared with `study dt`'s model comparison).
pub fn common_dt<'a>(worlds: impl IntoIterator<Item = &'a World>, fraction: f64) -> f64 {
    fraction * worlds.into_iter().map(World::critical_timestep).fold(f64::INFINITY, f64::min)
}

/// The largest and mean absolute deviations of q/p, εv, Z and ⟨fn⟩ (relative) over a test.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Deviation {
    /// Records compared.
    pub records: usize,
    /// Largest |Δ q/p|.
    pub qp_dev_max: f64,
    /// Mean |Δ q/p|.
    pub qp_dev_mean: f64,
    /// Largest |Δ εv|.
    pub ev_dev_max: f64,
    /// Mean |Δ εv|.
    pub ev_dev_mean: f64,
    /// Largest |Δ Z|.
    pub z_dev_max: f64,
    /// Mean |Δ Z|.
    pub z_dev_mean: f64,
    /// Largest |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_max: f64,
    /// Mean |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_mean: f64,
}

impl Deviation {
    /// Of `a` from `reference`, record by record over the records both have.
    pub fn of(a: &[Record], reference: &[Record]) -> Deviation {
        let d = deviations("", "", a, reference);
        let n = d.len();
        let max = |f: fn(&MethodCurveRow) -> f64| d.iter().map(|r| f(r).abs()).fold(0.0, f64::max);
        let mean = |f: fn(&MethodCurveRow) -> f64| if n == 0 { f64::NAN } else { d.iter().map(|r| f(r).abs()).sum::<f64>() / n as f64 };
        Deviation {
            records: n,
            qp_dev_max: max(|r| r.dqp),
            qp_dev_mean: mean(|r| r.dqp),
            ev_dev_max: max(|r| r.dev),
            ev_dev_mean: mean(|r| r.dev),
            z_dev_max: max(|r| r.dz),
            z_dev_mean: mean(|r| r.dz),
            fn_dev_max: max(|r| r.dfn_rel),
            fn_dev_mean: mean(|r| r.dfn_rel),
        }
    }
}

/// Builds a row struct from its other fields and a [`Deviation`], whose fields the row holds
/// as its own columns (the CSV writer cannot write flattened structs).
macro_rules! row_with_deviation {
    ($d:expr, $name:ident { $($f:ident : $v:expr),* $(,)? }) => {{
        let d: Deviation = $d;
        $name {
            $($f: $v,)*
            records: d.records,
            qp_dev_max: d.qp_dev_max,
            qp_dev_mean: d.qp_dev_mean,
            ev_dev_max: d.ev_dev_max,
            ev_dev_mean: d.ev_dev_mean,
            z_dev_max: d.z_dev_max,
            z_dev_mean: d.z_dev_mean,
            fn_dev_max: d.fn_dev_max,
            fn_dev_mean: d.fn_dev_mean,
        }
    }};
}

/// One shear of the study, against one HM run. The columns before `timing_*` are
/// deterministic; the `timing_*` columns are measured.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModelsRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// Grains.
    pub particles: usize,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// `common` (one step for the three models) or `own` (each model's own fraction).
    pub dt_rule: String,
    /// Specimen seed.
    pub seed: u64,
    /// `same-seed HM` (the model's deviation) or `seed-1 HM` (the spread between specimens).
    pub against: String,
    /// Time step, s.
    pub dt: f64,
    /// It over this model's own critical step.
    pub dt_fraction_own: f64,
    /// Steps done.
    pub steps: u64,
    /// Axial strain reached.
    pub strain: f64,
    /// Mean particle–particle contacts over the records.
    pub mean_contacts: f64,
    /// Records compared.
    pub records: usize,
    /// Largest |Δ q/p|.
    pub qp_dev_max: f64,
    /// Mean |Δ q/p|.
    pub qp_dev_mean: f64,
    /// Largest |Δ εv|.
    pub ev_dev_max: f64,
    /// Mean |Δ εv|.
    pub ev_dev_mean: f64,
    /// Largest |Δ Z|.
    pub z_dev_max: f64,
    /// Mean |Δ Z|.
    pub z_dev_mean: f64,
    /// Largest |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_max: f64,
    /// Mean |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_mean: f64,
    /// `ok` or `stopped`.
    pub status: String,
    /// The loop's message when stopped.
    pub watchdog: String,
    /// Measured: CPU time of the shear, s.
    pub timing_cpu_s: f64,
    /// Measured: CPU time per 1 % of axial strain, s.
    pub timing_cpu_s_per_pct: f64,
    /// Measured: CPU time per contact-step, ns.
    pub timing_ns_per_contact_step: f64,
    /// Measured: CPU per 1 % over the same seed's HM at the common step.
    pub timing_cost_over_hm: f64,
}

/// One model and seed of the 5000-grain G1 campaign, against one HM run.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CampaignRow {
    /// `G1`.
    pub group: String,
    /// Grains.
    pub particles: usize,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// Specimen seed.
    pub seed: u64,
    /// `same-seed HM` or `seed-1 HM`.
    pub against: String,
    /// Axial strain of the last record.
    pub strain: f64,
    /// Steps of the shear per 1 % of axial strain.
    pub steps_per_pct: f64,
    /// Mean particle–particle contacts over the records.
    pub mean_contacts: f64,
    /// Contact-steps per 1 % of axial strain (the cost at a per-contact-step price).
    pub contact_steps_per_pct: f64,
    /// Its ratio to the same seed's HM.
    pub contact_steps_over_hm: f64,
    /// Records compared (the deviations are over the whole test, to 40 %).
    pub records: usize,
    /// Largest |Δ q/p|.
    pub qp_dev_max: f64,
    /// Mean |Δ q/p|.
    pub qp_dev_mean: f64,
    /// Largest |Δ εv|.
    pub ev_dev_max: f64,
    /// Mean |Δ εv|.
    pub ev_dev_mean: f64,
    /// Largest |Δ Z|.
    pub z_dev_max: f64,
    /// Mean |Δ Z|.
    pub z_dev_mean: f64,
    /// Largest |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_max: f64,
    /// Mean |Δ ⟨fn⟩| / ⟨fn⟩.
    pub fn_dev_mean: f64,
    /// Largest |Δ q/p| up to the study's strain (1 %).
    pub qp_dev_max_1pct: f64,
    /// Measured: CPU seconds of the whole run (preparation and the three shears, `cpu.log`).
    pub timing_run_cpu_s: f64,
}

/// What the study produced.
#[derive(Clone, Debug, Default)]
pub struct ModelsReport {
    /// The shears at 300 grains.
    pub rows: Vec<ModelsRow>,
    /// The 5000-grain G1 campaign.
    pub campaign: Vec<CampaignRow>,
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study models: {m}");
    }
}

/// The mean contact count over the records.
fn mean_contacts(r: &[Record]) -> f64 { if r.is_empty() { 0.0 } else { r.iter().map(|x| x.micro.contacts as f64).sum::<f64>() / r.len() as f64 } }

/// Runs the study (see the module documentation). The shears of a group (every seed, model
/// and rule) are independent and run on `threads` workers; each one's cost is its own thread's
/// CPU time.
pub fn run(s: &ModelsStudy) -> Result<ModelsReport> {
    s.validate()?;
    let mut rep = ModelsReport::default();
    for &g in &s.groups {
        // Per seed: the scene and the three consolidated worlds.
        let mut specimens = Vec::new();
        for seed in 1..=s.seeds {
            let (mut scene, worlds) = super::dt::prepare_specimens(&s.work.join(format!("s{seed}")), g, s.particles, seed, s.quiet, true)?;
            scene.protocol.final_strain = s.strain;
            specimens.push((seed, scene, worlds));
        }
        // Jobs: (specimen index, model index, dt); a step shared by both rules is run once.
        let mut jobs: Vec<(usize, usize, f64)> = Vec::new();
        let mut index = |job: (usize, usize, f64)| match jobs.iter().position(|j| j.0 == job.0 && j.1 == job.1 && j.2.to_bits() == job.2.to_bits()) {
            Some(k) => k,
            None => {
                jobs.push(job);
                jobs.len() - 1
            }
        };
        // (specimen, model, rule, job)
        let mut plan: Vec<(usize, usize, &'static str, usize)> = Vec::new();
        for (i, (_, _, worlds)) in specimens.iter().enumerate() {
            let common = common_dt(worlds.iter().map(|(_, w)| w), s.dt_fraction);
            for (k, (_, w)) in worlds.iter().enumerate() {
                plan.push((i, k, "common", index((i, k, common))));
                plan.push((i, k, "own", index((i, k, s.dt_fraction * w.critical_timestep()))));
            }
        }
        say(s.quiet, &format!("{}: {} shears to {} on {} threads", g.name(), jobs.len(), s.strain, s.threads));
        let shears = super::dt::parallel(&jobs, s.threads, |&(i, k, dt)| {
            let (seed, scene, worlds) = &specimens[i];
            let r = super::dt::shear(&worlds[k].1, scene, dt, false);
            if let Ok(sh) = &r {
                say(s.quiet, &format!("{} seed {seed} {} dt {dt:.3e} s: {} steps to {:.4}, {:.1} s CPU", g.name(), worlds[k].0.name(), sh.steps, sh.strain, sh.cpu));
            }
            r
        });
        let shears = shears.into_iter().collect::<Result<Vec<_>>>()?;
        let job_of = |i: usize, k: usize, rule: &str| plan.iter().find(|p| p.0 == i && p.1 == k && p.2 == rule).map(|p| p.3).expect("planned");
        for (i, k, rule, j) in plan.iter().copied() {
            let (seed, _, worlds) = &specimens[i];
            let sh = &shears[j];
            let hm = &shears[job_of(i, 0, rule)];
            let hm_common = &shears[job_of(i, 0, "common")];
            if let Some(m) = &hm.stopped {
                return Err(Error::input("strain", format!("the HM run of {} seed {seed} ({rule} step) stopped: {m}", g.name())));
            }
            let cost = |x: &super::dt::Shear| x.cpu / (100.0 * x.strain);
            let contacts = mean_contacts(&sh.records);
            let row = |against: &str, reference: &[Record]| row_with_deviation!(Deviation::of(&sh.records, reference), ModelsRow {
                group: g.name().into(),
                particles: s.particles,
                model: worlds[k].0.name().into(),
                dt_rule: rule.into(),
                seed: *seed,
                against: against.into(),
                dt: sh.dt,
                dt_fraction_own: sh.dt / worlds[k].1.critical_timestep(),
                steps: sh.steps,
                strain: sh.strain,
                mean_contacts: contacts,
                status: if sh.stopped.is_some() { "stopped".into() } else { "ok".into() },
                watchdog: sh.stopped.clone().unwrap_or_default(),
                timing_cpu_s: sh.cpu,
                timing_cpu_s_per_pct: cost(sh),
                timing_ns_per_contact_step: 1e9 * sh.cpu / (sh.steps as f64 * contacts),
                timing_cost_over_hm: cost(sh) / cost(hm_common),
            });
            let r = row("same-seed HM", &hm.records);
            say(s.quiet, &format!("{} seed {seed} {} ({rule} step, {:.3} of its own): {:.2} s per 1 %, {:.2}× HM, |Δq/p| {:.3}, |Δεv| {:.2e}, |ΔZ| {:.3}, |Δfn|/fn {:.3}", r.group, r.model, r.dt_fraction_own, r.timing_cpu_s_per_pct, r.timing_cost_over_hm, r.qp_dev_max, r.ev_dev_max, r.z_dev_max, r.fn_dev_max));
            rep.rows.push(r);
            if k == 0 && i > 0 {
                let seed1 = &shears[job_of(0, 0, rule)];
                rep.rows.push(row("seed-1 HM", &seed1.records));
            }
        }
    }
    Ok(rep)
}

/// The sum of the CPU seconds of a campaign run's `cpu.log` (date, CPU s, wall s per advance;
/// lines starting with `#` are notes).
fn campaign_cpu(path: &Path) -> Result<f64> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io("reading", path, e))?;
    let mut sum = 0.0;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cpu = line.split_whitespace().nth(1).and_then(|v| v.parse::<f64>().ok()).filter(|v| v.is_finite() && *v >= 0.0);
        sum += cpu.ok_or_else(|| Error::input(format!("{} line {}", path.display(), n + 1), "expected `DATE CPU_SECONDS WALL_SECONDS` with 0 <= CPU_SECONDS < inf"))?;
    }
    Ok(sum)
}

/// The 5000-grain G1 campaign's HM, LS1 and LS2 against HM, from the committed records under
/// `campaign/g1-5000-s<seed>/` (seeds 1–3): deviations over the whole test and up to
/// `strain`, steps and contact-steps per 1 %, and each run's total CPU time (the campaign
/// logs one figure per advance of a run, its three shears and preparation together, so the
/// CPU time per model is not in the data; the contact-steps are).
pub fn campaign_g1(campaign: &Path, strain: f64) -> Result<Vec<CampaignRow>> {
    let mut runs = Vec::new();
    for seed in 1..=3u64 {
        let dir = campaign.join(format!("g1-5000-s{seed}"));
        let mut models = Vec::new();
        for m in [ModelName::HM, ModelName::LS1, ModelName::LS2] {
            let recs: Vec<Record> = read_records(&dir.join(format!("G1-{}-compression.csv", m.name())))?.into_iter().filter(|r| r.phase == "compression").collect();
            if recs.len() < 2 {
                return Err(Error::input(dir.display().to_string(), format!("{} has fewer than two compression records", m.name())));
            }
            models.push((m, recs));
        }
        runs.push((seed, campaign_cpu(&dir.join("cpu.log"))?, models));
    }
    let mut out = Vec::new();
    for (seed, cpu, models) in &runs {
        let hm = &models[0].1;
        let per_pct = |r: &[Record]| {
            let last = &r[r.len() - 1];
            let steps = (last.step - r[0].step) as f64 / (100.0 * last.ez);
            (last.ez, steps, mean_contacts(r), steps * mean_contacts(r))
        };
        let hm_cs = per_pct(hm).3;
        let upto = |r: &[Record]| r.iter().take_while(|x| x.ez <= strain * (1.0 + 1e-6)).count();
        let row = |m: ModelName, recs: &[Record], against: &str, reference: &[Record]| {
            let (ez, steps, contacts, cs) = per_pct(recs);
            let n = upto(recs).min(upto(reference));
            row_with_deviation!(Deviation::of(recs, reference), CampaignRow {
                group: "G1".into(),
                particles: 5000,
                model: m.name().into(),
                seed: *seed,
                against: against.into(),
                strain: ez,
                steps_per_pct: steps,
                mean_contacts: contacts,
                contact_steps_per_pct: cs,
                contact_steps_over_hm: cs / hm_cs,
                qp_dev_max_1pct: Deviation::of(&recs[..n], &reference[..n]).qp_dev_max,
                timing_run_cpu_s: *cpu,
            })
        };
        for (m, recs) in models {
            out.push(row(*m, recs, "same-seed HM", hm));
        }
        if *seed > 1 {
            out.push(row(ModelName::HM, hm, "seed-1 HM", &runs[0].2[0].1));
        }
    }
    Ok(out)
}

/// The quantities of the charts: the name, the label, and the largest deviation of a row.
const QUANTITIES: [(&str, &str, fn(&ModelsRow) -> f64); 4] = [
    ("models_qp.svg", "largest |Δ q/p| from the same seed's HM", |d| d.qp_dev_max),
    ("models_ev.svg", "largest |Δ εv| from the same seed's HM", |d| d.ev_dev_max),
    ("models_z.svg", "largest |Δ Z| from the same seed's HM", |d| d.z_dev_max),
    ("models_fn.svg", "largest |Δ⟨fn⟩| / ⟨fn⟩ from the same seed's HM", |d| d.fn_dev_max),
];

/// The charts: per quantity, every LS run's largest deviation from its seed's HM against its
/// CPU per 1 % (one line per group and rule through the seeds' means, HM drawn at its cost and
/// zero), and the HM seed-to-seed spread of each group as a horizontal dashed line.
pub fn charts(rep: &ModelsReport) -> Vec<(&'static str, Chart)> {
    let mut groups: Vec<String> = rep.rows.iter().map(|r| r.group.clone()).collect();
    groups.dedup();
    let mut out = Vec::new();
    for (name, label, f) in QUANTITIES {
        let mut c = Chart::new(format!("HM, LS1, LS2: {} against cost, seed-to-seed spread of HM dashed", label.split(" from").next().unwrap_or(label)), Axis::log("CPU time per 1 % axial strain, s"), Axis::linear(label));
        for g in &groups {
            let rows: Vec<&ModelsRow> = rep.rows.iter().filter(|r| &r.group == g && r.status == "ok").collect();
            let mut xs = Vec::new();
            for rule in ["common", "own"] {
                let mut line = Vec::new();
                for m in ["HM", "LS1", "LS2"] {
                    let pts: Vec<(f64, f64)> = rows.iter().filter(|r| r.model == m && r.dt_rule == rule && r.against == "same-seed HM").map(|r| (r.timing_cpu_s_per_pct, f(r))).collect();
                    if pts.is_empty() {
                        continue;
                    }
                    let n = pts.len() as f64;
                    line.push((pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n));
                    xs.extend(pts.iter().map(|p| p.0));
                    c = c.with(Series::new(format!("{g} {m} {rule} step, each seed"), pts, Style::Points));
                }
                c = c.with(Series::new(format!("{g} {rule} step: HM, LS1, LS2 (mean of seeds)"), line, if rule == "common" { Style::LinePoints } else { Style::Line }));
            }
            let spread = rows.iter().filter(|r| r.against == "seed-1 HM" && r.dt_rule == "common").map(|r| f(r)).fold(f64::NAN, f64::max);
            if spread.is_finite() && !xs.is_empty() {
                let lo = xs.iter().cloned().fold(f64::INFINITY, f64::min);
                let hi = xs.iter().cloned().fold(0.0, f64::max);
                c = c.with(Series::new(format!("{g} HM seed-to-seed spread"), vec![(lo, spread), (hi, spread)], Style::Dashed));
            }
        }
        out.push((name, c));
    }
    out
}

/// Writes `models_study.csv`, `models_campaign_g1_5000.csv` (when the campaign was read) and
/// the charts into `dir`.
pub fn write(rep: &ModelsReport, dir: &Path) -> Result<Vec<PathBuf>> {
    let mut tables = vec![("models_study.csv", super::dt::csv_bytes(&rep.rows, "models_study.csv")?)];
    if !rep.campaign.is_empty() {
        tables.push(("models_campaign_g1_5000.csv", super::dt::csv_bytes(&rep.campaign, "models_campaign_g1_5000.csv")?));
    }
    super::write_outputs(dir, tables, charts(rep))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(qp: f64, ev: f64, z: f64, mean_fn: f64) -> Record {
        let mut r = Record { qp, ev, ..Record::default() };
        r.micro.z = z;
        r.micro.mean_fn = mean_fn;
        r
    }

    /// Largest and mean absolute deviations over the records both runs have, ⟨fn⟩ relative.
    /// Fails for a signed in place of an absolute deviation (qp mean 0 in place of 0.15), for
    /// ⟨fn⟩ absolute in place of relative (0.5 in place of 0.25), or for the records beyond the
    /// shorter run counted.
    #[test]
    fn deviation_is_largest_and_mean_of_absolute_differences() {
        let a = [rec(0.1, 0.0, 4.0, 2.0), rec(0.5, 1e-3, 4.5, 2.5), rec(9.0, 9.0, 9.0, 9.0)];
        let b = [rec(0.2, 0.0, 4.0, 2.0), rec(0.3, 3e-3, 4.0, 2.0)];
        let d = Deviation::of(&a, &b);
        assert_eq!(d.records, 2);
        assert!((d.qp_dev_max - 0.2).abs() < 1e-15 && (d.qp_dev_mean - 0.15).abs() < 1e-15, "{d:?}");
        assert!((d.ev_dev_max - 2e-3).abs() < 1e-18 && (d.ev_dev_mean - 1e-3).abs() < 1e-18, "{d:?}");
        assert_eq!((d.z_dev_max, d.z_dev_mean), (0.5, 0.25));
        assert_eq!((d.fn_dev_max, d.fn_dev_mean), (0.25, 0.125));
    }

    /// The rows go through the study's CSV writer with the deviation columns in place (a
    /// flattened struct, which the CSV writer refuses, fails here), and the committed campaign
    /// reads back: per seed HM, LS1, LS2 against their HM (HM's own deviation 0, contact-steps
    /// over HM 1) and HM of seeds 2 and 3 against seed 1 (a spread above 0), to εz = 40 %.
    #[test]
    fn the_campaign_table_reads_and_writes() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../reference/lab/campaign");
        let rows = campaign_g1(&dir, 0.01).unwrap();
        assert_eq!(rows.len(), 11);
        for r in &rows {
            assert!(r.strain > 0.399 && r.records > 200, "{r:?}");
            match (r.model.as_str(), r.against.as_str()) {
                ("HM", "same-seed HM") => assert_eq!((r.qp_dev_max, r.contact_steps_over_hm), (0.0, 1.0)),
                ("HM", _) => assert!(r.seed > 1 && r.qp_dev_max > 0.0 && r.qp_dev_max_1pct <= r.qp_dev_max, "{r:?}"),
                _ => assert!(r.qp_dev_max > 0.0 && r.contact_steps_over_hm < 1.0, "{r:?}"),
            }
        }
        let csv = String::from_utf8(super::super::dt::csv_bytes(&rows, "t").unwrap()).unwrap();
        assert!(csv.lines().next().unwrap().contains(",records,qp_dev_max,qp_dev_mean,ev_dev_max,"), "{csv}");
        assert_eq!(csv.lines().count(), 12);
    }
}
