//! `curvdem study scaling`: the cost of a step and the memory of the world against the number
//! of particles N, for spheres (G1) and superellipsoids (G3), HM and LS1.
//!
//! The state is built directly, not prepared: N grains in the `n × n` columns of a square
//! lattice of spacing `a` (`n = ⌈N^(1/3)⌉`; grain `k` in column `k mod n²`, x fastest), stacked
//! in each column with an overlap `o = BOUND_OVERLAP · a` with the grain below and `o/2` with
//! the bottom wall, each centre then jittered by up to `JITTER · a` per coordinate; a fixed wall
//! box `[0, n a]² × [0, h]`, `h` the tallest column's top; every grain at rest. The grains'
//! equatorial semi-axis is `r = (a + o)/2`: spheres (G1, radius r) overlap their six lattice
//! neighbours and the walls by about `o` (Z ≈ 6 inside); superellipsoids (the group's η = rz/r
//! and ε drawn uniform, the axis tilted from z by up to `TILT`) stack on their poles and touch
//! their side neighbours where their heights meet (Z lower). The overlaps are at most about
//! `o + 2√3 JITTER a` (3.4 % of r), plus `2 TILT η r` for superellipsoids (6.4 % of r in all),
//! below the loop's overlap watchdog (10 %). Under a second at N = 50 000.
//!
//! The world is stepped `warmup` steps (the neighbour list and the contacts are built, the
//! histories started), then `steps` steps (the same at every N: the built state relaxes, and
//! every N is timed at the same age) timed with the thread's CPU time ([`super::CpuClock`]);
//! at small N the whole is repeated from the build until about `particle_steps` are timed.
//! Per step, per particle-step and per contact-step (`dem::StepStats`). The counts of contacts,
//! wall contacts and neighbour-list pairs are those after the timed steps. The memory is [`curvdem_kernels::dem::World::heap_bytes`] (capacity-based, the
//! deterministic column) and, measured, the change of the process's resident set (VmRSS of
//! `/proc/self/status`) from before the build to after the timed steps, and the peak (VmHWM).
//! The exponent of the cost is the least-squares slope of log(CPU per step) on log N.

use std::path::{Path, PathBuf};

use curvdem_kernels::dem::{ParticleSpec, World};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::Vec3;
use curvdem_output::plot::{Axis, Chart, Series, Style};

use crate::error::{Error, Result};
use crate::rng::Rng;
use crate::specimen::Group;
use crate::triaxial::{ModelName, TriaxialScene};

use super::CpuClock;

/// Bounding-sphere overlap of lattice neighbours, as a fraction of the spacing.
pub const BOUND_OVERLAP: f64 = 0.01;
/// Largest jitter of a centre per coordinate, as a fraction of the spacing.
pub const JITTER: f64 = 0.002;
/// Largest tilt of a superellipsoid's axis from z, rad.
pub const TILT: f64 = 0.01;
/// Lattice spacing, m (the Ottawa 20–30 median diameter, 0.725 mm).
pub const SPACING: f64 = 0.725e-3;
/// Time step over the critical step (the laboratory's).
pub const DT_FRACTION: f64 = 0.2;
/// Smallest and largest N accepted.
pub const N_RANGE: (usize, usize) = (8, 200_000);

/// The study's inputs (the defaults are the committed charts').
#[derive(Clone, Debug)]
pub struct ScalingStudy {
    /// Groups (default G1 and G3).
    pub groups: Vec<Group>,
    /// Contact models (default HM and LS1).
    pub models: Vec<ModelName>,
    /// Particle counts, each in [`N_RANGE`] (default 500 … 50 000).
    pub sizes: Vec<usize>,
    /// Timed steps of one repeat, in [1, 1e6] (default 20: the same at every N, so that every
    /// N is timed on a state of the same age).
    pub steps: u64,
    /// Particle-steps timed per run, in [1, 1e10] (default 2 000 000): the run repeats the
    /// build, warm-up and timed steps `repeats(N) = clamp(⌈particle_steps / (N steps)⌉, 1,
    /// max_repeats)` times.
    pub particle_steps: u64,
    /// Most repeats, in [1, 10 000] (default 1000).
    pub max_repeats: u64,
    /// Untimed steps before, in [1, 1000] (default 3).
    pub warmup: u64,
    /// Seed of the shapes, orientations and jitter.
    pub seed: u64,
    /// No progress lines.
    pub quiet: bool,
}

impl Default for ScalingStudy {
    fn default() -> Self {
        ScalingStudy {
            groups: vec![Group::G1, Group::G3],
            models: vec![ModelName::HM, ModelName::LS1],
            sizes: vec![500, 1000, 2000, 5000, 10_000, 20_000, 50_000],
            steps: 20,
            particle_steps: 2_000_000,
            max_repeats: 1000,
            warmup: 3,
            seed: 1,
            quiet: false,
        }
    }
}

impl ScalingStudy {
    /// Checks every field; errors name it and its range.
    pub fn validate(&self) -> Result<()> {
        if self.groups.is_empty() { return Err(Error::input("groups", "give at least one of G1, G2, G3")); }
        if self.models.is_empty() { return Err(Error::input("models", "give at least one of HM, LS1, LS2")); }
        if self.sizes.is_empty() { return Err(Error::input("sizes", "give at least one particle count")); }
        let (lo, hi) = N_RANGE;
        for &n in &self.sizes {
            if !(lo..=hi).contains(&n) { return Err(Error::range("sizes", n, format!("{lo} <= N <= {hi}"))); }
        }
        if !(1..=1_000_000).contains(&self.steps) { return Err(Error::range("steps", self.steps, "1 <= steps <= 1e6")); }
        if !(1..=10_000_000_000).contains(&self.particle_steps) { return Err(Error::range("particle_steps", self.particle_steps, "1 <= particle_steps <= 1e10")); }
        if !(1..=10_000).contains(&self.max_repeats) { return Err(Error::range("max_repeats", self.max_repeats, "1 <= max_repeats <= 10000")); }
        if !(1..=1000).contains(&self.warmup) { return Err(Error::range("warmup", self.warmup, "1 <= warmup <= 1000")); }
        Ok(())
    }

    /// Repeats at `n` particles.
    pub fn repeats(&self, n: usize) -> u64 { self.particle_steps.div_ceil(n as u64 * self.steps).clamp(1, self.max_repeats) }
}

/// One run. The columns up to `heap_bytes_per_particle` are deterministic; the `timing_*`
/// columns are measured.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScalingRow {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// Particles.
    pub n: usize,
    /// Time step, s.
    pub dt: f64,
    /// Untimed steps before.
    pub warmup: u64,
    /// Timed steps of one repeat.
    pub steps: u64,
    /// Repeats (each from the build; the counts are the same bits in every repeat).
    pub repeats: u64,
    /// Particle–particle contacts after the timed steps.
    pub contacts: usize,
    /// Mean coordination 2 contacts / N.
    pub z: f64,
    /// Particle–wall contacts after the timed steps.
    pub wall_contacts: usize,
    /// Neighbour-list pairs after the timed steps.
    pub pairs: usize,
    /// Contact-steps over the timed steps of one repeat.
    pub contact_steps: u64,
    /// Contacts solved on the dispatcher's path (not both spheres) over the timed steps.
    pub solves: u64,
    /// Their Newton iterations.
    pub solver_iterations: u64,
    /// Heap bytes of the world after the timed steps ([`World::heap_bytes`]).
    pub heap_bytes: usize,
    /// Per particle.
    pub heap_bytes_per_particle: f64,
    /// Measured: CPU time of the timed steps, all repeats, s.
    pub timing_cpu_s: f64,
    /// Measured: per step, s.
    pub timing_s_per_step: f64,
    /// Measured: per particle-step, ns.
    pub timing_ns_per_particle_step: f64,
    /// Measured: per contact-step, ns.
    pub timing_ns_per_contact_step: f64,
    /// Measured: resident set after the first repeat's timed steps minus before its build,
    /// bytes per particle (0 when `/proc/self/status` is missing).
    pub timing_rss_delta_bytes_per_particle: f64,
    /// Measured: the process's peak resident set after the run, bytes.
    pub timing_vmhwm_bytes: u64,
}

/// The fitted exponent of the cost of one group and model.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScalingFit {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// Runs fitted.
    pub points: usize,
    /// Measured: least-squares slope of log(CPU per step) on log N (1 for O(N)).
    pub timing_exponent_step: f64,
    /// Measured: slope of log(ns per particle-step) on log N (0 for O(N)).
    pub timing_exponent_particle_step: f64,
}

/// What the study produced.
#[derive(Clone, Debug, Default)]
pub struct ScalingReport {
    /// One row per group, model and N.
    pub rows: Vec<ScalingRow>,
    /// One fit per group and model.
    pub fits: Vec<ScalingFit>,
}

/// The built state at `n` particles of `group` under `model` (see the module documentation).
pub fn build(group: Group, model: ModelName, n: usize, seed: u64) -> Result<World> {
    let (lo, hi) = N_RANGE;
    if !(lo..=hi).contains(&n) { return Err(Error::range("n", n, format!("{lo} <= N <= {hi}"))); }
    let scene = TriaxialScene { group, ..TriaxialScene::default() };
    let side = (n as f64).cbrt().ceil() as usize;
    let side = if side.pow(3) < n { side + 1 } else { side };
    let a = SPACING;
    let o = BOUND_OVERLAP * a;
    let ((eta_lo, eta_hi), (eps_lo, eps_hi)) = group.shape_ranges();
    let mut rng = Rng::new(seed);
    // shapes, orientations and centres first: the box height is the tallest column's
    let mut grains = Vec::with_capacity(n);
    let mut top = vec![0.0f64; side * side];
    for k in 0..n {
        let (ix, iy, col) = (k % side, (k / side) % side, k % (side * side));
        let mut j = || rng.range(-JITTER, JITTER) * a;
        let (jx, jy, jz) = (j(), j(), j());
        let (shape, orientation, half) = if group == Group::G1 {
            let r = 0.5 * a + 0.5 * o;
            (Shape::Sphere(Sphere::new(r)?), curvdem_kernels::Quat::IDENTITY, r)
        } else {
            let eta = if eta_hi > eta_lo { rng.range(eta_lo, eta_hi) } else { eta_lo };
            let eps = if eps_hi > eps_lo { rng.range(eps_lo, eps_hi) } else { eps_lo };
            let r = 0.5 * a + 0.5 * o;
            let axis = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).try_normalize().unwrap_or(Vec3::new(1.0, 0.0, 0.0));
            let tilt = curvdem_kernels::Quat::from_axis_angle(axis, rng.range(0.0, TILT));
            (Shape::Superellipsoid(Superellipsoid::paper_family(r, eta, eps)?), tilt, eta * r)
        };
        // stacked in its column: overlap `o` with the grain below, `o / 2` with the bottom wall
        let z = top[col] + half - 0.5 * o;
        top[col] = z + half - 0.5 * o;
        grains.push((shape, orientation, Vec3::new((ix as f64 + 0.5) * a + jx, (iy as f64 + 0.5) * a + jy, z + jz)));
    }
    let height = top.iter().fold(0.0f64, |m, &t| m.max(t));
    let hi = Vec3::new(side as f64 * a, side as f64 * a, height);
    let mut world = World::new(scene.params(model), Vec3::ZERO, hi)?;
    for (shape, orientation, c) in grains {
        let (mass, inertia) = shape.mass_properties(scene.material.density)?;
        world.add_particle(ParticleSpec { shape, position: c, orientation, velocity: Vec3::ZERO, angular_velocity: Vec3::ZERO, mass, inertia })?;
    }
    world.set_dt_fraction(DT_FRACTION)?;
    Ok(world)
}

/// A field of `/proc/self/status` in bytes (`None` where the file or field is missing).
pub fn proc_status_bytes(field: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(field))?;
    let kb: u64 = line[field.len()..].trim_start_matches(':').split_whitespace().next()?.parse().ok()?;
    Some(kb * 1024)
}

fn say(quiet: bool, m: &str) {
    if !quiet {
        eprintln!("study scaling: {m}");
    }
}

/// Least-squares slope of `y` on `x`.
pub fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mx, my) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// One run: `repeats(n)` times build, warm up, time `steps` steps.
pub fn run_one(s: &ScalingStudy, group: Group, model: ModelName, n: usize) -> Result<ScalingRow> {
    let repeats = s.repeats(n);
    let mut cpu = 0.0;
    let mut first = None;
    let mut last = None;
    for _ in 0..repeats {
        drop(last.take());
        let rss0 = proc_status_bytes("VmRSS");
        let mut w = build(group, model, n, s.seed)?;
        w.step(s.warmup)?;
        let clock = CpuClock::start();
        let st = w.step(s.steps)?;
        cpu += clock.seconds();
        if first.is_none() {
            let rss1 = proc_status_bytes("VmRSS");
            first = Some(match (rss0, rss1) {
                (Some(a), Some(b)) => (b as f64 - a as f64) / n as f64,
                _ => 0.0,
            });
        }
        last = Some((w, st));
    }
    let (w, st) = last.ok_or_else(|| Error::range("repeats", 0, "1 <= repeats"))?;
    let heap = w.heap_bytes();
    let contacts = w.contacts().len();
    let particle_steps = (st.particle_steps * repeats).max(1) as f64;
    let contact_steps = (st.contact_steps * repeats).max(1) as f64;
    Ok(ScalingRow {
        group: group.name().into(),
        model: model.name().into(),
        n,
        dt: w.dt(),
        warmup: s.warmup,
        steps: s.steps,
        repeats,
        contacts,
        z: 2.0 * contacts as f64 / n as f64,
        wall_contacts: w.wall_contacts().len(),
        pairs: w.neighbour_list().pairs.len(),
        contact_steps: st.contact_steps,
        solves: st.solves,
        solver_iterations: st.solver_iterations,
        heap_bytes: heap,
        heap_bytes_per_particle: heap as f64 / n as f64,
        timing_cpu_s: cpu,
        timing_s_per_step: cpu / (s.steps * repeats) as f64,
        timing_ns_per_particle_step: 1e9 * cpu / particle_steps,
        timing_ns_per_contact_step: 1e9 * cpu / contact_steps,
        timing_rss_delta_bytes_per_particle: first.unwrap_or(0.0),
        timing_vmhwm_bytes: proc_status_bytes("VmHWM").unwrap_or(0),
    })
}

/// Runs the study (see the module documentation), on the calling thread.
pub fn run(s: &ScalingStudy) -> Result<ScalingReport> {
    s.validate()?;
    let mut rep = ScalingReport::default();
    for &g in &s.groups {
        for &m in &s.models {
            let mut pts = Vec::new();
            for &n in &s.sizes {
                let r = run_one(s, g, m, n)?;
                say(s.quiet, &format!("{} {} N={n}: {} × {} steps, Z={:.2}, {:.0} ns/particle-step, {:.0} B/particle", g.name(), m.name(), r.repeats, r.steps, r.z, r.timing_ns_per_particle_step, r.heap_bytes_per_particle));
                pts.push(((n as f64).ln(), r.timing_s_per_step.ln()));
                rep.rows.push(r);
            }
            let fit = if pts.len() >= 2 { slope(&pts) } else { f64::NAN };
            say(s.quiet, &format!("{} {}: cost per step ∝ N^{fit:.3}", g.name(), m.name()));
            rep.fits.push(ScalingFit { group: g.name().into(), model: m.name().into(), points: pts.len(), timing_exponent_step: fit, timing_exponent_particle_step: fit - 1.0 });
        }
    }
    Ok(rep)
}

/// The charts: ns per particle-step and heap bytes per particle against N.
pub fn charts(rep: &ScalingReport) -> Vec<(&'static str, Chart)> {
    let mut cost = Chart::new("Cost per particle-step against N (built dense lattice state, one thread)", Axis::log("particles N"), Axis::linear("CPU per particle-step, ns"));
    let mut mem = Chart::new("World heap per particle against N (capacities; resident-set change dashed)", Axis::log("particles N"), Axis::linear("bytes per particle"));
    let styles = [Style::LinePoints, Style::Dashed, Style::Line, Style::Dotted];
    for (k, f) in rep.fits.iter().enumerate() {
        let rows: Vec<&ScalingRow> = rep.rows.iter().filter(|r| r.group == f.group && r.model == f.model).collect();
        let st = styles[k % styles.len()];
        cost = cost.with(Series::new(format!("{} {} (step ∝ N^{:.2})", f.group, f.model, f.timing_exponent_step), rows.iter().map(|r| (r.n as f64, r.timing_ns_per_particle_step)).collect(), st));
        if f.model == rep.fits.iter().find(|x| x.group == f.group).map(|x| x.model.clone()).unwrap_or_default() {
            mem = mem
                .with(Series::new(format!("{} {} heap_bytes()", f.group, f.model), rows.iter().map(|r| (r.n as f64, r.heap_bytes_per_particle)).collect(), Style::LinePoints))
                .with(Series::new(format!("{} {} VmRSS change", f.group, f.model), rows.iter().map(|r| (r.n as f64, r.timing_rss_delta_bytes_per_particle)).collect(), Style::Dashed));
        }
    }
    vec![("scaling_cost.svg", cost), ("scaling_memory.svg", mem)]
}

/// Writes `scaling_study.csv`, `scaling_fit.csv` and the charts into `dir`.
pub fn write(rep: &ScalingReport, dir: &Path) -> Result<Vec<PathBuf>> {
    let tables = vec![
        ("scaling_study.csv", super::dt::csv_bytes(&rep.rows, "scaling_study.csv")?),
        ("scaling_fit.csv", super::dt::csv_bytes(&rep.fits, "scaling_fit.csv")?),
    ];
    super::write_outputs(dir, tables, charts(rep))
}
