//! `curvdem study solver`: the common-normal contact solver's settings (`geom::SolverSettings`:
//! stopping angle, iteration budget, warm start, kinematic reuse angle) against the accuracy of
//! the contacts in a sheared packing and the cost of a step.
//!
//! The consolidated HM specimen of [`super::dt`]'s preparation (same scene and work directory)
//! is sheared in triaxial compression (`σ3 = 100 kPa`, the laboratory's strain rate and servo)
//! for `steps` steps at `dt_fraction` of its critical step, once per setting of the grid
//! tolerance × iteration cap × warm start, once per reuse angle (with the default solver
//! otherwise), and once with the reference setting (a tight
//! stopping angle, the default budget, warm start). After the first step (the same
//! configuration for every run: the error of the solves alone) and after the last (the solver's
//! error and its effect on the trajectory), each run's contact list is matched pair by pair with
//! the reference run's: the relative error of the overlap `|δ − δ_ref|/δ_ref` and of the normal
//! force, largest and mean over the pairs both hold. The reference run repeated from the
//! centres scaled by `1 ± 1e-12` (the round-off perturbation of the harness's rerun case) gives
//! the packing's own divergence over the segment: errors below it are not resolved by any
//! comparison of trajectories. The loop's counts (`dem::StepStats`) give the iterations per
//! contact and the contacts the fallback produced; a solve that fails stops the run (reported
//! with the step). The cost is the thread's CPU time per step ([`super::CpuClock`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use curvdem_kernels::dem::{StepStats, World};
use curvdem_kernels::geom::SolverSettings;
use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::error::{Error, Result};
use crate::protocol::{self, Loading, WallStress};
use crate::specimen::Group;
use crate::triaxial::TriaxialScene;
use crate::world_rig::DemRig;

use super::CpuClock;

/// The study's inputs (the defaults are the committed charts').
#[derive(Clone, Debug)]
pub struct SolverStudy {
    /// Particle group (default G3).
    pub group: Group,
    /// Grains (default 300).
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
    /// Steps of the shear segment, in [1, 1e6] (default 300).
    pub steps: u64,
    /// Time step over the consolidated specimen's critical step, in (0, 1] (default 0.2, the
    /// laboratory's).
    pub dt_fraction: f64,
    /// Stopping angles studied, rad (each a valid `solver.tolerance`).
    pub tolerances: Vec<f64>,
    /// Iteration caps studied (each a valid `solver.max_iterations`).
    pub caps: Vec<u32>,
    /// Warm start on, off, or both.
    pub warm: Vec<bool>,
    /// Kinematic reuse angles studied, rad (each a valid `solver.reuse_angle` > 0), each with
    /// the default solver otherwise; may be empty.
    pub reuse: Vec<f64>,
    /// The reference run's stopping angle, rad, below every studied one (default 1e-12).
    pub reference_tolerance: f64,
    /// Where the specimen is prepared (shared with `study dt`; reused when present).
    pub work: PathBuf,
    /// No progress lines.
    pub quiet: bool,
    /// Worker threads, in [1, 64] (default 2).
    pub threads: usize,
}

impl Default for SolverStudy {
    fn default() -> Self {
        SolverStudy {
            group: Group::G3,
            particles: 300,
            seed: 1,
            steps: 300,
            dt_fraction: 0.2,
            tolerances: vec![1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-9],
            caps: vec![1, 2, 3, 5, 40],
            warm: vec![true, false],
            reuse: vec![1e-6, 1e-5, 1e-4],
            reference_tolerance: 1e-12,
            work: PathBuf::from("study-work"),
            quiet: false,
            threads: 2,
        }
    }
}

impl SolverStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.particles < crate::triaxial::MIN_PARTICLES { return Err(Error::range("particles", self.particles, format!("{} <= particles", crate::triaxial::MIN_PARTICLES))); }
        if !(1..=1_000_000).contains(&self.steps) { return Err(Error::range("steps", self.steps, "1 <= steps <= 1e6")); }
        if !(self.dt_fraction > 0.0 && self.dt_fraction <= 1.0) { return Err(Error::range("dt_fraction", self.dt_fraction, "0 < dt_fraction <= 1")); }
        if self.tolerances.is_empty() || self.caps.is_empty() || self.warm.is_empty() { return Err(Error::input("tolerances, caps, warm", "give at least one value of each")); }
        let check = |s: SolverSettings, name: &str| s.validate().map_err(|e| match e {
            curvdem_kernels::Error::InvalidParameter { value, range, .. } => Error::range(name.to_string(), value, range),
            other => Error::from(other),
        });
        for &t in &self.tolerances { check(SolverSettings { tolerance: t, ..SolverSettings::DEFAULT }, "tolerances")?; }
        for &c in &self.caps { check(SolverSettings { max_iterations: c, ..SolverSettings::DEFAULT }, "caps")?; }
        for &r in &self.reuse {
            if !(r > 0.0) { return Err(Error::range("reuse", r, "0 < reuse <= 1e-4 (rad)")); }
            check(SolverSettings { reuse_angle: r, ..SolverSettings::DEFAULT }, "reuse")?;
        }
        check(SolverSettings { tolerance: self.reference_tolerance, ..SolverSettings::DEFAULT }, "reference_tolerance")?;
        let smallest = self.tolerances.iter().cloned().fold(f64::INFINITY, f64::min);
        if self.reference_tolerance >= smallest { return Err(Error::range("reference_tolerance", self.reference_tolerance, format!("1e-14 <= reference_tolerance < {smallest} (the smallest studied tolerance)"))); }
        if !(1..=64).contains(&self.threads) { return Err(Error::range("threads", self.threads, "1 <= threads <= 64")); }
        Ok(())
    }
}

/// One run of the solver study. The columns up to `watchdog` are deterministic (bit-identical
/// across runs of the study); the `timing_*` columns are measured.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SolverRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `reference`, `roundoff` (the reference from perturbed centres) or `study`.
    pub role: String,
    /// Stopping angle, rad.
    pub tolerance: f64,
    /// Iteration cap of the primary Newton run.
    pub max_iterations: u32,
    /// Warm start.
    pub warm_start: bool,
    /// Kinematic reuse angle, rad (0: none).
    pub reuse_angle: f64,
    /// Steps done.
    pub steps: u64,
    /// Contacts after the last step.
    pub contacts: usize,
    /// Pairs in contact in one of this run and the reference after the last step, not both.
    pub unmatched: usize,
    /// After the first step: largest and mean relative overlap error against the reference.
    pub delta_err_max_first: f64,
    /// See `delta_err_max_first`.
    pub delta_err_mean_first: f64,
    /// After the first step: largest and mean relative normal-force error.
    pub fn_err_max_first: f64,
    /// See `fn_err_max_first`.
    pub fn_err_mean_first: f64,
    /// After the last step: largest relative overlap error over the pairs both hold.
    pub delta_err_max: f64,
    /// Mean of it.
    pub delta_err_mean: f64,
    /// After the last step: largest relative normal-force error.
    pub fn_err_max: f64,
    /// Mean of it.
    pub fn_err_mean: f64,
    /// Contacts found on the solver's path, summed over the steps.
    pub solves: u64,
    /// Contacts taken from the pair's last solve instead (kinematic reuse), summed over the steps.
    pub reused: u64,
    /// Newton iterations per contact (the fallback's included).
    pub iterations_per_contact: f64,
    /// Contacts the fallback produced (the primary run did not converge within the cap).
    pub fallbacks: u64,
    /// `ok`, or `stopped` (a solve failed, or a watchdog tripped).
    pub status: String,
    /// The loop's message when stopped.
    pub watchdog: String,
    /// Measured: CPU time of the segment, s.
    pub timing_cpu_s: f64,
    /// Measured: CPU time per step, ms.
    pub timing_ms_per_step: f64,
    /// Measured: cost per step over the default setting's (1e-9 rad, 40, warm), when studied.
    pub timing_cost_over_default: f64,
}

/// Contacts after a step: (i, j) → (δ, fn).
type ContactMap = BTreeMap<(u32, u32), (f64, f64)>;

fn contact_map(w: &World) -> ContactMap { w.contacts().iter().map(|c| ((c.i, c.j), (c.delta, c.fn_))).collect() }

/// Largest and mean relative error of δ and of fn over the pairs both maps hold, and the number
/// of pairs only one holds.
fn errors(a: &ContactMap, r: &ContactMap) -> ([f64; 4], usize) {
    let (mut dm, mut ds, mut fm, mut fs, mut n) = (0.0f64, 0.0, 0.0f64, 0.0, 0usize);
    for (k, &(d, f)) in a {
        if let Some(&(dr, fr)) = r.get(k) {
            let ed = (d - dr).abs() / dr;
            let ef = if fr > 0.0 { (f - fr).abs() / fr } else { (f - fr).abs() };
            dm = dm.max(ed);
            fm = fm.max(ef);
            ds += ed;
            fs += ef;
            n += 1;
        }
    }
    let unmatched = a.len() + r.len() - 2 * n;
    let mean = |s: f64| if n > 0 { s / n as f64 } else { f64::NAN };
    ([dm, mean(ds), fm, mean(fs)], unmatched)
}

/// One shear segment.
struct Segment {
    first: ContactMap,
    last: ContactMap,
    steps: u64,
    stats: StepStats,
    cpu: f64,
    stopped: Option<String>,
}

/// Shears `world` (its own copy) for `steps` steps with `solver`, step by step under the
/// laboratory's compression controls.
fn segment(world: &World, scene: &TriaxialScene, dt: f64, steps: u64, solver: SolverSettings) -> Result<Segment> {
    let mut w = world.clone();
    w.set_params(curvdem_kernels::dem::Params { solver, ..*w.params() })?;
    let mut rig = DemRig::from_world(w, dt / world.critical_timestep());
    rig.world.set_dt(dt, false)?;
    protocol::Rig::set_friction(&mut rig, scene.material.friction);
    let cfg = &scene.protocol;
    let d50 = scene.gsd.diameter_at(0.5);
    let servo = protocol::servo_params(&rig, cfg, d50);
    protocol::Rig::set_servo(&mut rig, servo);
    let mut stats = StepStats::default();
    let (mut first, mut done, mut stopped) = (ContactMap::new(), 0u64, None);
    let clock = CpuClock::start();
    while done < steps {
        let ctl = protocol::shear_controls(Loading::Compression, cfg, rig.snapshot_wall_stress());
        protocol::Rig::set_wall_controls(&mut rig, protocol::wall_controls(ctl));
        match rig.world.step(1) {
            Ok(s) => {
                stats.solves += s.solves;
                stats.solver_iterations += s.solver_iterations;
                stats.solver_fallbacks += s.solver_fallbacks;
                stats.reused += s.reused;
            }
            Err(e) => {
                stopped = Some(e.to_string());
                break;
            }
        }
        done += 1;
        if done == 1 {
            first = contact_map(&rig.world);
        }
    }
    let cpu = clock.seconds();
    Ok(Segment { first, last: contact_map(&rig.world), steps: done, stats, cpu, stopped })
}

/// The world with every centre coordinate scaled by `1 + rel·ξ`, ξ = ±1 from a fixed hash of
/// the particle and axis (the harness's round-off perturbation, `perturbed_state`).
pub fn perturbed_centres(world: &World, rel: f64) -> Result<World> {
    let mut v = serde_json::to_value(world).map_err(|e| Error::parse("world", e))?;
    let pos = v.get_mut("pos").and_then(|p| p.as_array_mut()).ok_or_else(|| Error::input("world", "no positions"))?;
    for (i, c) in pos.iter_mut().enumerate() {
        for (a, key) in ["x", "y", "z"].into_iter().enumerate() {
            let mut h = (3 * i + a) as u64 ^ 0x9E37_79B9_7F4A_7C15;
            h = (h ^ (h >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            h = (h ^ (h >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            h ^= h >> 31;
            let xi = if h & 1 == 0 { 1.0 } else { -1.0 };
            let x = c.get(key).and_then(|x| x.as_f64()).ok_or_else(|| Error::input("world", "a position is not a number"))?;
            c[key] = serde_json::json!(x * (1.0 + rel * xi));
        }
    }
    serde_json::from_value(v).map_err(|e| Error::parse("world", e))
}

/// The relative perturbation of the round-off rerun.
pub const ROUNDOFF_REL: f64 = 1e-12;

/// Runs the study (see the module documentation); the segments run on `threads` workers.
pub fn run(s: &SolverStudy) -> Result<Vec<SolverRow>> {
    s.validate()?;
    let (scene, worlds) = super::dt::prepare_specimens(&s.work, s.group, s.particles, s.seed, s.quiet, false)?;
    let hm = &worlds[0].1;
    let dt = s.dt_fraction * hm.critical_timestep();
    let perturbed = perturbed_centres(hm, ROUNDOFF_REL)?;
    let reference = SolverSettings { tolerance: s.reference_tolerance, ..SolverSettings::DEFAULT };
    let mut jobs: Vec<(&str, SolverSettings)> = vec![("reference", reference), ("roundoff", reference)];
    for &w in &s.warm {
        for &c in &s.caps {
            for &t in &s.tolerances {
                jobs.push(("study", SolverSettings { tolerance: t, max_iterations: c, warm_start: w, ..SolverSettings::DEFAULT }));
            }
        }
    }
    for &r in &s.reuse {
        jobs.push(("study", SolverSettings { reuse_angle: r, ..SolverSettings::DEFAULT }));
    }
    // the most expensive first (cold, small caps), for the workers' balance
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&k| (jobs[k].0 == "study", jobs[k].1.warm_start, jobs[k].1.max_iterations));
    say(s.quiet, &format!("{}: {} segments of {} steps on {} threads", s.group.name(), jobs.len(), s.steps, s.threads));
    let ordered: Vec<(&str, SolverSettings)> = order.iter().map(|&k| jobs[k]).collect();
    let results = super::dt::parallel(&ordered, s.threads, |&(role, st)| {
        let r = segment(if role == "roundoff" { &perturbed } else { hm }, &scene, dt, s.steps, st);
        if let Ok(g) = &r {
            say(s.quiet, &format!("{role} tol {:e} cap {} warm {}: {:.1} s CPU, {} fallbacks{}", st.tolerance, st.max_iterations, st.warm_start, g.cpu, g.stats.solver_fallbacks, g.stopped.as_deref().map(|m| format!(", stopped: {m}")).unwrap_or_default()));
        }
        r
    });
    let mut by_job: Vec<Option<Segment>> = (0..jobs.len()).map(|_| None).collect();
    for (k, r) in order.iter().zip(results) {
        by_job[*k] = Some(r?);
    }
    let segs: Vec<Segment> = by_job.into_iter().map(|x| x.expect("every job ran")).collect();
    let refseg = &segs[0];
    if let Some(m) = &refseg.stopped {
        return Err(Error::input("reference_tolerance", format!("the reference run stopped: {m}")));
    }
    let default_cost = jobs.iter().zip(&segs).find(|((r, st), _)| *r == "study" && st.is_default()).map(|(_, g)| g.cpu / g.steps as f64);
    let rows = jobs
        .iter()
        .zip(&segs)
        .map(|(&(role, st), g)| {
            let (e1, _) = errors(&g.first, &refseg.first);
            let (e, unmatched) = errors(&g.last, &refseg.last);
            let per_step = g.cpu / g.steps.max(1) as f64;
            SolverRow {
                group: s.group.name().into(),
                role: role.into(),
                tolerance: st.tolerance,
                max_iterations: st.max_iterations,
                warm_start: st.warm_start,
                reuse_angle: st.reuse_angle,
                steps: g.steps,
                contacts: g.last.len(),
                unmatched,
                delta_err_max_first: e1[0],
                delta_err_mean_first: e1[1],
                fn_err_max_first: e1[2],
                fn_err_mean_first: e1[3],
                delta_err_max: e[0],
                delta_err_mean: e[1],
                fn_err_max: e[2],
                fn_err_mean: e[3],
                solves: g.stats.solves,
                reused: g.stats.reused,
                iterations_per_contact: if g.stats.solves > 0 { g.stats.solver_iterations as f64 / g.stats.solves as f64 } else { f64::NAN },
                fallbacks: g.stats.solver_fallbacks,
                status: if g.stopped.is_some() { "stopped".into() } else { "ok".into() },
                watchdog: g.stopped.clone().unwrap_or_default(),
                timing_cpu_s: g.cpu,
                timing_ms_per_step: 1e3 * per_step,
                timing_cost_over_default: default_cost.map_or(f64::NAN, |d| per_step / d),
            }
        })
        .collect();
    Ok(rows)
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study solver: {m}");
    }
}

/// The charts: overlap error against cost, errors against the stopping angle, and the
/// fallbacks and iterations against the cap.
pub fn charts(rows: &[SolverRow]) -> Vec<(&'static str, Chart)> {
    let study: Vec<&SolverRow> = rows.iter().filter(|r| r.role == "study" && r.status == "ok" && r.reuse_angle == 0.0).collect();
    let reuse: Vec<&SolverRow> = rows.iter().filter(|r| r.role == "study" && r.status == "ok" && r.reuse_angle > 0.0).collect();
    let floor = rows.iter().find(|r| r.role == "roundoff");
    let mut caps: Vec<u32> = study.iter().map(|r| r.max_iterations).collect();
    caps.sort_unstable();
    caps.dedup();
    let warm_name = |w: bool| if w { "warm" } else { "cold" };
    let mut cost = Chart::new("Contact solver: overlap error after the segment against cost (G3 shear)", Axis::log("CPU time per step, ms"), Axis::log("largest relative overlap error against the reference"));
    for &w in &[true, false] {
        for &c in &caps {
            let pts: Vec<(f64, f64)> = study.iter().filter(|r| r.warm_start == w && r.max_iterations == c).map(|r| (r.timing_ms_per_step, r.delta_err_max)).collect();
            if !pts.is_empty() {
                cost = cost.with(Series::new(format!("{}, cap {c} (tolerance 1e-3 … 1e-9)", warm_name(w)), pts, if w { Style::LinePoints } else { Style::Dashed }));
            }
        }
    }
    if !reuse.is_empty() {
        let lo = reuse.iter().map(|r| r.reuse_angle).fold(f64::INFINITY, f64::min);
        let hi = reuse.iter().map(|r| r.reuse_angle).fold(0.0, f64::max);
        cost = cost.with(Series::new(format!("warm, cap 40, tolerance 1e-9, reuse angle {lo:e} … {hi:e}"), reuse.iter().map(|r| (r.timing_ms_per_step, r.delta_err_max)).collect(), Style::DashDot));
    }
    if let Some(f) = floor {
        let xs: Vec<f64> = study.iter().chain(&reuse).map(|r| r.timing_ms_per_step).collect();
        let (lo, hi) = (xs.iter().cloned().fold(f64::INFINITY, f64::min), xs.iter().cloned().fold(0.0, f64::max));
        cost = cost.with(Series::new("round-off rerun (centres × (1 ± 1e-12))", vec![(lo, f.delta_err_max), (hi, f.delta_err_max)], Style::Dotted));
    }
    let mut tol = Chart::new("Contact solver: errors of the first step against the stopping angle (cap 40)", Axis::log("stopping angle, rad"), Axis::log("relative error against the reference (first step)"));
    let top = caps.last().copied().unwrap_or(40);
    for &w in &[true, false] {
        let sel: Vec<&&SolverRow> = study.iter().filter(|r| r.warm_start == w && r.max_iterations == top).collect();
        if sel.is_empty() { continue; }
        tol = tol
            .with(Series::new(format!("{} δ, largest", warm_name(w)), sel.iter().map(|r| (r.tolerance, r.delta_err_max_first)).collect(), Style::LinePoints))
            .with(Series::new(format!("{} δ, mean", warm_name(w)), sel.iter().map(|r| (r.tolerance, r.delta_err_mean_first)).collect(), Style::Dashed))
            .with(Series::new(format!("{} fn, largest", warm_name(w)), sel.iter().map(|r| (r.tolerance, r.fn_err_max_first)).collect(), Style::DashDot));
    }
    let mut it = Chart::new("Contact solver: iterations and fallbacks against the cap (tolerance 1e-9)", Axis::log("iteration cap of the primary run"), Axis::log("per contact-step"));
    for &w in &[true, false] {
        let sel: Vec<&&SolverRow> = study.iter().filter(|r| r.warm_start == w && r.tolerance == curvdem_kernels::tol::CONTACT_NORMAL_ANGLE).collect();
        if sel.is_empty() { continue; }
        it = it
            .with(Series::new(format!("{} iterations per contact", warm_name(w)), sel.iter().map(|r| (r.max_iterations as f64, r.iterations_per_contact)).collect(), Style::LinePoints))
            .with(Series::new(format!("{} fallbacks per contact", warm_name(w)), sel.iter().map(|r| (r.max_iterations as f64, r.fallbacks as f64 / r.solves.max(1) as f64)).collect(), Style::Dashed));
    }
    vec![("solver_error_cost.svg", cost), ("solver_error_tolerance.svg", tol), ("solver_iterations.svg", it)]
}

/// Writes `solver_study.csv` and the charts into `dir`.
pub fn write(rows: &[SolverRow], dir: &Path) -> Result<Vec<PathBuf>> {
    super::write_outputs(dir, vec![("solver_study.csv", super::dt::csv_bytes(rows, "solver_study.csv")?)], charts(rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every coordinate moves by exactly `rel` relative (to rounding), with both signs, and
    /// nothing else changes. Fails for a perturbation that is not applied (the round-off
    /// floor would be zero) or that touches other fields.
    #[test]
    fn perturbed_centres_move_every_coordinate_by_rel() {
        let mut w = World::new(curvdem_kernels::dem::Params::default(), curvdem_kernels::Vec3::ZERO, curvdem_kernels::Vec3::splat(1e-2)).unwrap();
        for k in 0..4 {
            let c = curvdem_kernels::Vec3::new(1e-3 + 2e-3 * k as f64, 2e-3, 3e-3 + 1e-3 * k as f64);
            w.add_particle(curvdem_kernels::dem::ParticleSpec::sphere(4e-4, c, 2650e6).unwrap()).unwrap();
        }
        let q = perturbed_centres(&w, ROUNDOFF_REL).unwrap();
        let mut signs = Vec::new();
        for (a, b) in w.positions().iter().zip(q.positions()) {
            for k in 0..3 {
                let r = b[k] / a[k] - 1.0;
                assert!((r.abs() - ROUNDOFF_REL).abs() < 1e-15, "{r}");
                signs.push(r > 0.0);
            }
        }
        assert!(signs.iter().any(|&s| s) && signs.iter().any(|&s| !s));
        assert_eq!(q.orientations(), w.orientations());
        assert_eq!(q.velocities(), w.velocities());
    }

    /// The three studies on a 27-grain G3 specimen (a few steps each): the solver study's rows
    /// (reference, round-off rerun, the grid in order), the reference's errors zero and the
    /// round-off rerun's not; the method study's three runs; and both deterministic: a second
    /// run gives the same rows apart from the `timing_*` columns. Catches a grid that loses or
    /// reorders settings, a reference compared with another run, and thread-dependent rows.
    #[test]
    fn studies_smoke() {
        let work = std::env::temp_dir().join(format!("curvdem-study-smoke-{}", std::process::id()));
        let s = SolverStudy { particles: 27, steps: 3, tolerances: vec![1e-4, 1e-9], caps: vec![40], warm: vec![true, false], reuse: vec![1e-4], work: work.clone(), quiet: true, threads: 2, ..SolverStudy::default() };
        let a = run(&s).unwrap();
        assert_eq!(a.len(), 7);
        assert_eq!((a[0].role.as_str(), a[1].role.as_str()), ("reference", "roundoff"));
        assert_eq!(a[0].delta_err_max, 0.0);
        assert!(a[0].contacts > 0);
        assert!(a[1].delta_err_max_first > 0.0, "the round-off rerun equals the reference");
        let grid: Vec<(f64, bool, f64)> = a[2..].iter().map(|r| (r.tolerance, r.warm_start, r.reuse_angle)).collect();
        assert_eq!(grid, vec![(1e-4, true, 0.0), (1e-9, true, 0.0), (1e-4, false, 0.0), (1e-9, false, 0.0), (1e-9, true, 1e-4)]);
        assert!(a[..6].iter().all(|r| r.reused == 0));
        let untimed = |r: &SolverRow| SolverRow { timing_cpu_s: 0.0, timing_ms_per_step: 0.0, timing_cost_over_default: 0.0, ..r.clone() };
        let b = run(&SolverStudy { threads: 1, ..s }).unwrap();
        assert_eq!(a.iter().map(untimed).collect::<Vec<_>>(), b.iter().map(untimed).collect::<Vec<_>>());
        assert_eq!(charts(&a).len(), 3);

        let m = super::super::method::MethodStudy { groups: vec![Group::G3], particles: 27, strain: 4e-4, reuse: vec![1e-4], work: work.clone(), quiet: true, ..Default::default() };
        let r = super::super::method::run(&m).unwrap();
        let runs: Vec<&str> = r.rows.iter().map(|x| x.run.as_str()).collect();
        assert_eq!(runs, ["accurate", "paper", "roundoff", "reuse-1e-4"]);
        assert_eq!(r.rows[0].qp_dev_max, 0.0);
        assert!(r.rows[0].records >= 2 && r.curves.len() == 3 * r.rows[0].records);
        let untimed = |x: &super::super::method::MethodRow| super::super::method::MethodRow { timing_cpu_s: 0.0, timing_cpu_s_per_pct: 0.0, timing_cost_over_accurate: 0.0, ..x.clone() };
        let r2 = super::super::method::run(&super::super::method::MethodStudy { threads: 1, ..m }).unwrap();
        assert_eq!(r.rows.iter().map(untimed).collect::<Vec<_>>(), r2.rows.iter().map(untimed).collect::<Vec<_>>());
        assert_eq!(r.curves, r2.curves);
        let _ = std::fs::remove_dir_all(&work);
    }
}
