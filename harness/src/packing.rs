//! Case 3: a sphere packing (GSD 0.60–0.85 mm) loaded in YADE, LIGGGHTS and curvdem —
//! isotropic servo compression to σ0 = 100 kPa, then axial compression (top and bottom walls at
//! a constant true strain rate, the four lateral walls servo-controlled at σ0) to ≥ 10 %.
//!
//! One initial state per specimen seed: generated once in curvdem's lab (random
//! non-overlapping spheres, frictionless compression to a jammed state at low stress, see
//! `src/crosscheck.rs`) and written as the exchange file [`Packing`] (`packing_s<seed>.csv`)
//! that every code reads. Each code uses its own stress servo: curvdem the kernel servo
//! (`kernels/src/dem/wall.rs`), YADE `TriaxialStressController`, LIGGGHTS
//! `fix mesh/surface/stress/servo` on the lateral walls.
//!
//! Every code writes the same rows ([`Row`]): the six wall coordinates, the six compressive
//! wall forces, the number of particle–particle contacts and their summed normal force. The
//! harness turns them into εz = ln(H0/H), εv = −ln(V/V0), p, q (from the wall stresses,
//! axisymmetric: q = σz − (σx + σy)/2), Z = 2 Nc/Np and ⟨fn⟩.
//!
//! Tolerance: the cross-code difference of each compared curve (mean |Δ| of its εz-bin means,
//! same specimen in both codes) must be within [`crate::tol::PACKING_SPREAD_MULTIPLE`] times
//! the spread between statistically identical specimens (different seeds of the same
//! generator) measured by the suite on the same case ([`spread`], [`cross_difference`]).

use crate::compare::Check;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use std::fmt::Write as _;
use std::path::Path;

/// Interparticle friction coefficient of case 3 (the paper's μ = 0.3, Table 2).
pub const FRICTION: f64 = 0.3;
/// Cundall local damping (the paper's 0.3; YADE `NewtonIntegrator.damping`, curvdem
/// `local_damping`).
pub const LOCAL_DAMPING: f64 = 0.3;
/// The paper's scaled density, kg/m³ (2650 × 10⁶, density scaling).
pub const DENSITY: f64 = 2650e6;
/// Confining stress σ0, Pa.
pub const CONFINING: f64 = 100e3;
/// Time step as a fraction of curvdem's critical step (`World::critical_timestep`), used by
/// all three codes (the paper scene's `dt_fraction`).
pub const DT_FRACTION: f64 = 0.2;
/// Servo relaxation factor of all three codes (curvdem `ServoParams.alpha`, YADE
/// `TriaxialStressController.stressDamping = 1 − 0.2 α`, whose steady gain is α; LIGGGHTS through
/// its gain, [`liggghts_gain`]).
pub const SERVO_ALPHA: f64 = 0.25;
/// Largest wall speed of every servo, m/s (curvdem `ServoParams.max_velocity`, YADE
/// `max_vel`, LIGGGHTS `vel_max`): the curvdem default, ≈ 1e-6 m per step at Δt ≈ 1e-4 s.
pub const SERVO_MAX_VELOCITY: f64 = 0.01;

/// The restitution coefficient LIGGGHTS gets for particle–particle contacts in place of
/// Cundall's local damping α (LIGGGHTS has none): a contact oscillation loses the fraction α of
/// its force on the way out and gains it on the way back, so its energy falls per half cycle by
/// (1 − α)/(1 + α), i.e. `e = √((1 − α)/(1 + α))` = 0.734 for α = 0.3. Walls get e = 1.
pub fn liggghts_restitution(alpha: f64) -> f64 {
    ((1.0 - alpha) / (1.0 + alpha)).sqrt()
}

/// The particle and wall contact laws of one model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// Hertz–Mindlin particles; frictionless Hertz walls of the same material, R* = r (YADE
    /// `Ig2_Wall_Sphere_ScGeom(hertzian=True)`, LIGGGHTS mesh walls, curvdem
    /// `WallLaw::HertzMindlin` with friction 0, [`crate::curvdem_run::packing_wall_law`]).
    Hm(ElasticMaterial),
    /// Linear spring particles; frictionless linear walls of `kn_wall` = 2 kn (YADE FrictPhys
    /// with a wall ~1e20 times stiffer than `kn/r`: `kn_wall = 2 kn (1 − kn/(E_w r))`; LIGGGHTS
    /// `hooke/stiffness` walls; curvdem `WallLaw::LinearSpring`).
    Ls(LinearSpring),
}

impl Model {
    /// Tag used in names.
    pub fn tag(&self) -> &'static str {
        match self {
            Model::Hm(_) => "HM",
            Model::Ls(_) => "LS1",
        }
    }
    /// The linear wall stiffness of the LS model, N/m.
    pub fn ls_wall_kn(ls: &LinearSpring) -> f64 {
        2.0 * ls.kn
    }
}

/// Spheres in a box: the exchange file every code reads.
#[derive(Clone, Debug, PartialEq)]
pub struct Packing {
    /// Box corner with the smallest coordinates (inner wall faces), m.
    pub lo: [f64; 3],
    /// Box corner with the largest coordinates, m.
    pub hi: [f64; 3],
    /// Sphere centres, m.
    pub centres: Vec<[f64; 3]>,
    /// Sphere radii, m.
    pub radii: Vec<f64>,
}

impl Packing {
    /// Number of spheres.
    pub fn len(&self) -> usize {
        self.radii.len()
    }
    /// True when there are no spheres.
    pub fn is_empty(&self) -> bool {
        self.radii.is_empty()
    }
    /// Solid volume, m³.
    pub fn solid_volume(&self) -> f64 {
        self.radii.iter().map(|r| 4.0 / 3.0 * std::f64::consts::PI * r * r * r).sum()
    }
    /// Number-mean diameter, m.
    pub fn mean_diameter(&self) -> f64 {
        2.0 * self.radii.iter().sum::<f64>() / self.len().max(1) as f64
    }
    /// The exchange file: `box,lo_x,lo_y,lo_z,hi_x,hi_y,hi_z` then one `sphere,x,y,z,r` per
    /// sphere, numbers in shortest round-trip form (read back bit for bit by Rust, Python's
    /// `float` and C's `strtod`).
    pub fn to_csv(&self, header: &str) -> String {
        let mut s = String::new();
        for l in header.lines() {
            let _ = writeln!(s, "# {l}");
        }
        let _ = writeln!(s, "box,{:e},{:e},{:e},{:e},{:e},{:e}", self.lo[0], self.lo[1], self.lo[2], self.hi[0], self.hi[1], self.hi[2]);
        for (c, r) in self.centres.iter().zip(&self.radii) {
            let _ = writeln!(s, "sphere,{:e},{:e},{:e},{:e}", c[0], c[1], c[2], r);
        }
        s
    }
    /// Parses [`Packing::to_csv`]; errors name the line.
    pub fn from_csv(text: &str) -> Result<Packing, String> {
        let mut lo = None;
        let mut hi = [0.0; 3];
        let (mut centres, mut radii) = (Vec::new(), Vec::new());
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut it = line.split(',');
            let kind = it.next().unwrap_or("");
            let v: Vec<f64> = it.map(|x| x.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|e| format!("packing line {}: {e}: `{line}`", n + 1))?;
            if v.iter().any(|x| !x.is_finite()) {
                return Err(format!("packing line {}: non-finite number", n + 1));
            }
            match (kind, v.len()) {
                ("box", 6) => {
                    lo = Some([v[0], v[1], v[2]]);
                    hi = [v[3], v[4], v[5]];
                }
                ("sphere", 4) => {
                    if !(v[3] > 0.0) {
                        return Err(format!("packing line {}: radius {} (valid range: r > 0)", n + 1, v[3]));
                    }
                    centres.push([v[0], v[1], v[2]]);
                    radii.push(v[3]);
                }
                _ => return Err(format!("packing line {}: expected `box` with 6 or `sphere` with 4 numbers: `{line}`", n + 1)),
            }
        }
        let lo = lo.ok_or("packing: no `box` line")?;
        if (0..3).any(|k| !(hi[k] > lo[k])) {
            return Err("packing: box must have hi > lo on every axis".into());
        }
        Ok(Packing { lo, hi, centres, radii })
    }
}

/// What the generator of initial states is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenSpec {
    /// Number of spheres.
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
}

/// The generator of initial states (curvdem's lab, supplied by the `curvdem` binary, which
/// this crate cannot depend on).
pub type Generator<'a> = &'a dyn Fn(&GenSpec) -> Result<Packing, String>;

/// The protocol of case 3.
#[derive(Clone, Debug, PartialEq)]
pub struct PackingCase {
    /// Number of spheres.
    pub particles: usize,
    /// Specimen seeds run in curvdem (the spread is measured over them).
    pub seeds_curvdem: Vec<u64>,
    /// Specimen seeds run in YADE and LIGGGHTS (a subset of `seeds_curvdem`).
    pub seeds_other: Vec<u64>,
    /// Axial (true) strain rate, 1/s.
    pub strain_rate: f64,
    /// Final axial strain.
    pub final_strain: f64,
    /// Steps of the isotropic servo phase.
    pub iso_steps: u64,
    /// Records of the axial phase (evenly spaced in steps).
    pub records: u64,
}

impl PackingCase {
    /// Quick (CI): 500 spheres, 5 %/s (inertial number ≈ 6e-3), to 10 %, three curvdem
    /// specimens, two in YADE and LIGGGHTS. With 200 spheres the specimen spread of q/p
    /// (0.13) was so large that doubling YADE's friction moved q/p by only 1.5–1.8 spreads.
    pub fn quick() -> Self {
        PackingCase { particles: 500, seeds_curvdem: vec![1, 2, 3], seeds_other: vec![1, 2], strain_rate: 0.05, final_strain: 0.10, iso_steps: 6000, records: 50 }
    }
    /// Full: 1000 spheres, the paper's 1 %/s (inertial number ≈ 1e-3), to 10 %.
    pub fn full() -> Self {
        PackingCase { particles: 1000, seeds_curvdem: vec![1, 2, 3], seeds_other: vec![1, 2], strain_rate: 0.01, final_strain: 0.10, iso_steps: 10000, records: 100 }
    }
    /// Axial steps for time step `dt`: the final strain at the true strain rate.
    pub fn axial_steps(&self, dt: f64) -> u64 {
        (self.final_strain / (self.strain_rate * dt)).ceil() as u64
    }
    /// Steps between records.
    pub fn record_interval(&self, dt: f64) -> u64 {
        (self.axial_steps(dt) / self.records).max(1)
    }
}

/// Everything a code needs for one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpec {
    /// Contact model.
    pub model: Model,
    /// Time step, s.
    pub dt: f64,
    /// Isotropic steps.
    pub iso_steps: u64,
    /// Axial steps.
    pub axial_steps: u64,
    /// Steps between records (both phases).
    pub record_every: u64,
    /// Axial strain rate, 1/s.
    pub strain_rate: f64,
}

/// Phase of a row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Isotropic servo compression.
    Iso,
    /// Axial compression.
    Axial,
}

/// One record as a code writes it: `phase,step,x0,x1,y0,y1,z0,z1,f0,…,f5,nc,sumfn`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Phase.
    pub phase: Phase,
    /// Step within the phase.
    pub step: u64,
    /// Wall coordinates (x-min, x-max, y-min, y-max, z-min, z-max), m.
    pub walls: [f64; 6],
    /// Compressive normal force of the particles on each wall, N.
    pub forces: [f64; 6],
    /// Particle–particle contacts.
    pub contacts: u64,
    /// Sum of their normal forces, N.
    pub sum_fn: f64,
}

impl Row {
    /// Wall stresses per axis (mean of the two walls), Pa.
    pub fn stresses(&self) -> [f64; 3] {
        let e = self.extent();
        let area = [e[1] * e[2], e[0] * e[2], e[0] * e[1]];
        core::array::from_fn(|a| 0.5 * (self.forces[2 * a] + self.forces[2 * a + 1]) / area[a])
    }
    /// Stress of each wall, Pa.
    pub fn wall_stresses(&self) -> [f64; 6] {
        let e = self.extent();
        let area = [e[1] * e[2], e[0] * e[2], e[0] * e[1]];
        core::array::from_fn(|k| self.forces[k] / area[k / 2])
    }
    /// Box extents, m.
    pub fn extent(&self) -> [f64; 3] {
        core::array::from_fn(|a| self.walls[2 * a + 1] - self.walls[2 * a])
    }
    /// Box volume, m³.
    pub fn volume(&self) -> f64 {
        let e = self.extent();
        e[0] * e[1] * e[2]
    }
}

/// Parses the rows of any code (header line first; `#` lines skipped).
pub fn parse_rows(text: &str) -> Result<Vec<Row>, String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if n == 0 || line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 16 {
            return Err(format!("rows line {}: expected 16 columns, got {}: `{line}`", n + 1, f.len()));
        }
        let phase = match f[0] {
            "iso" => Phase::Iso,
            "axial" => Phase::Axial,
            p => return Err(format!("rows line {}: phase `{p}`", n + 1)),
        };
        let num = |s: &str| s.parse::<f64>().map_err(|e| format!("rows line {}: {e}: `{s}`", n + 1));
        let mut v = [0.0; 13];
        for (k, s) in f[2..15].iter().enumerate() {
            v[k] = num(s)?;
        }
        let step = num(f[1])? as u64;
        out.push(Row {
            phase,
            step,
            walls: core::array::from_fn(|k| v[k]),
            forces: core::array::from_fn(|k| v[6 + k]),
            contacts: v[12] as u64,
            sum_fn: num(f[15])?,
        });
    }
    Ok(out)
}

/// The header of the rows file.
pub const ROW_HEADER: &str = "phase,step,x0,x1,y0,y1,z0,z1,f0,f1,f2,f3,f4,f5,nc,sumfn";

/// Formats one row (shortest round-trip numbers).
pub fn format_row(r: &Row) -> String {
    let mut s = format!("{},{}", if r.phase == Phase::Iso { "iso" } else { "axial" }, r.step);
    for x in r.walls.iter().chain(&r.forces) {
        let _ = write!(s, ",{x:e}");
    }
    let _ = write!(s, ",{},{:e}", r.contacts, r.sum_fn);
    s
}

/// One point of a loading curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Axial strain ln(H0/H).
    pub ez: f64,
    /// Volumetric strain −ln(V/V0) (compression positive).
    pub ev: f64,
    /// Mean stress from the walls, Pa.
    pub p: f64,
    /// Deviatoric stress σz − (σx + σy)/2, Pa.
    pub q: f64,
    /// Coordination number 2 Nc/Np.
    pub z: f64,
    /// Mean normal contact force, N.
    pub fn_mean: f64,
}

/// The axial curve from a code's rows: the reference state (H0, V0) is the first axial row.
pub fn curve(rows: &[Row], particles: usize) -> Result<Vec<Point>, String> {
    let ax: Vec<&Row> = rows.iter().filter(|r| r.phase == Phase::Axial).collect();
    let first = ax.first().ok_or("no axial rows")?;
    let (h0, v0) = (first.extent()[2], first.volume());
    Ok(ax
        .iter()
        .map(|r| {
            let s = r.stresses();
            Point {
                ez: (h0 / r.extent()[2]).ln(),
                ev: -(r.volume() / v0).ln(),
                p: (s[0] + s[1] + s[2]) / 3.0,
                q: s[2] - 0.5 * (s[0] + s[1]),
                z: 2.0 * r.contacts as f64 / particles as f64,
                fn_mean: if r.contacts > 0 { r.sum_fn / r.contacts as f64 } else { 0.0 },
            }
        })
        .collect())
}

/// The compared quantities, by name.
pub const QUANTITIES: [&str; 4] = ["q/p", "εv", "Z", "⟨fn⟩"];

/// Value of compared quantity `k` ([`QUANTITIES`]) at a point.
pub fn quantity(p: &Point, k: usize) -> f64 {
    match k {
        0 => p.q / p.p,
        1 => p.ev,
        2 => p.z,
        _ => p.fn_mean,
    }
}

/// Linear interpolation of quantity `k` at strain `ez` (NaN outside the curve).
pub fn interp(c: &[Point], k: usize, ez: f64) -> f64 {
    for w in c.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if ez >= a.ez && ez <= b.ez {
            let t = if b.ez > a.ez { (ez - a.ez) / (b.ez - a.ez) } else { 0.0 };
            return quantity(a, k) + t * (quantity(b, k) - quantity(a, k));
        }
    }
    f64::NAN
}

/// The εz bins of the comparison: `n` equal bins from 0 to `ez_max`, as (lower, upper).
pub fn bins(ez_max: f64, n: usize) -> Vec<(f64, f64)> {
    (0..n).map(|i| (ez_max * i as f64 / n as f64, ez_max * (i + 1) as f64 / n as f64)).collect()
}

/// Points per bin of the bin average (trapezoid rule on the interpolated curve).
pub const BIN_SAMPLES: usize = 21;

/// The mean of quantity `k` over a bin (trapezoid rule on [`BIN_SAMPLES`] interpolated
/// points): averaging over a bin removes the record-to-record fluctuations of a small
/// packing (stick–slip events) and keeps the trend that the codes must share.
pub fn bin_mean(c: &[Point], k: usize, (a, b): (f64, f64)) -> f64 {
    let n = BIN_SAMPLES - 1;
    let mut s = 0.0;
    for i in 0..=n {
        let w = if i == 0 || i == n { 0.5 } else { 1.0 };
        // the last sample is the bin's edge itself: `a + (b − a)` can round above `b`, past
        // the end of the curve that ends at `b` (NaN)
        let x = if i == n { b } else { a + (b - a) * i as f64 / n as f64 };
        s += w * interp(c, k, x);
    }
    s / n as f64
}

/// Mean over the bins of |bin mean of a − bin mean of b| for quantity `k` (NaN if a curve
/// does not cover the bins).
pub fn mean_abs_diff(a: &[Point], b: &[Point], k: usize, g: &[(f64, f64)]) -> f64 {
    g.iter().map(|&bin| (bin_mean(a, k, bin) - bin_mean(b, k, bin)).abs()).sum::<f64>() / g.len() as f64
}

/// The specimen-to-specimen spread of quantity `k`: the mean of [`mean_abs_diff`] over all
/// pairs of `curves` (one per specimen seed, same code). NaN with fewer than two.
pub fn spread(curves: &[&[Point]], k: usize, g: &[(f64, f64)]) -> f64 {
    let mut s = Vec::new();
    for i in 0..curves.len() {
        for j in i + 1..curves.len() {
            s.push(mean_abs_diff(curves[i], curves[j], k, g));
        }
    }
    if s.is_empty() { f64::NAN } else { s.iter().sum::<f64>() / s.len() as f64 }
}

/// The cross-code difference of quantity `k`: the mean of [`mean_abs_diff`] over the seeds
/// run in both codes (same initial state), pairs `(code curve, reference curve)`.
pub fn cross_difference(pairs: &[(&[Point], &[Point])], k: usize, g: &[(f64, f64)]) -> f64 {
    if pairs.is_empty() {
        return f64::NAN;
    }
    pairs.iter().map(|(a, b)| mean_abs_diff(a, b, k, g)).sum::<f64>() / pairs.len() as f64
}

/// Number of εz bins of the comparison (1 % of strain each at εz = 10 %).
pub const BINS: usize = 10;

/// The LIGGGHTS servo gain `kp` that gives the relaxation `alpha` of the curvdem and YADE
/// servos, `v = α (F0 − F)/(k_w Δt)`: LIGGGHTS moves a wall at `v = v_max kp (F0 − F)/F0`, so
/// `kp = α F0/(k_w Δt v_max)`, with the wall stiffness `k_w` estimated for the state at σ0
/// (one wall contact per d̄² of wall area, each carrying σ0 d̄²).
pub fn liggghts_gain(model: &Model, alpha: f64, d_mean: f64, area: f64, dt: f64, v_max: f64) -> f64 {
    let f = CONFINING * d_mean * d_mean;
    let n = (area / (d_mean * d_mean)).max(1.0);
    let k = match model {
        Model::Ls(ls) => Model::ls_wall_kn(ls),
        Model::Hm(m) => {
            // Hertz wall of the same material: F = (4/3) E* √r δ^{3/2}, k = 2 E* √(r δ)
            let e = 2.0 * m.shear_modulus * (1.0 + m.poisson);
            let es = e / (2.0 * (1.0 - m.poisson * m.poisson));
            let r = 0.5 * d_mean;
            let delta = (f / (4.0 / 3.0 * es * r.sqrt())).powf(2.0 / 3.0);
            2.0 * es * (r * delta).sqrt()
        }
    };
    alpha * CONFINING * area / (n * k * dt * v_max)
}

/// Results of case 3.
#[derive(Default)]
pub struct Case3 {
    /// Checks.
    pub checks: Vec<Check>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall times of the runs.
    pub wall: Vec<(String, f64)>,
}

/// Reason of the curve checks.
pub const CURVE_REASON: &str = "mean |Δ| of εz-bin means (same specimen) within tol::PACKING_SPREAD_MULTIPLE × the specimen-to-specimen spread measured in curvdem";
/// Reason of the isotropic-state check.
pub const ISO_REASON: &str = "every wall stress at the end of the isotropic phase within tol::PACKING_ISO_STRESS_REL of σ0";

/// One code's curves of one model, by seed.
struct CodeRuns {
    code: &'static str,
    curves: Vec<(u64, Vec<Point>)>,
}

/// The checks of one model from the codes' curves (curvdem first). Public for the tests.
pub fn compare_model(tag: &str, curvdem: &[(u64, Vec<Point>)], others: &[(&str, Vec<(u64, Vec<Point>)>)]) -> (Vec<Check>, String) {
    let mut checks = Vec::new();
    let mut md = String::new();
    let mut ez_max = curvdem.iter().map(|(_, c)| c.last().map_or(0.0, |p| p.ez)).fold(f64::INFINITY, f64::min);
    for (_, runs) in others {
        for (_, c) in runs {
            ez_max = ez_max.min(c.last().map_or(0.0, |p| p.ez));
        }
    }
    let g = bins(ez_max, BINS);
    let cd: Vec<&[Point]> = curvdem.iter().map(|(_, c)| c.as_slice()).collect();
    let _ = writeln!(md, "| model | quantity | spread curvdem | spread yade | spread liggghts | Δ yade | Δ liggghts | tol | pass |\n|---|---|---|---|---|---|---|---|---|");
    for (k, q) in QUANTITIES.iter().enumerate() {
        let s = spread(&cd, k, &g);
        let tol = crate::tol::PACKING_SPREAD_MULTIPLE * s;
        let mut cells = Vec::new();
        let mut spreads = Vec::new();
        let mut pass = true;
        for code in ["yade", "liggghts"] {
            let Some((_, runs)) = others.iter().find(|(c, _)| *c == code) else {
                spreads.push("-".to_string());
                cells.push("-".to_string());
                continue;
            };
            let own: Vec<&[Point]> = runs.iter().map(|(_, c)| c.as_slice()).collect();
            let so = spread(&own, k, &g);
            spreads.push(if so.is_nan() { "-".into() } else { format!("{so:.3e}") });
            let pairs: Vec<(&[Point], &[Point])> = runs.iter().filter_map(|(seed, c)| curvdem.iter().find(|(s2, _)| s2 == seed).map(|(_, r)| (c.as_slice(), r.as_slice()))).collect();
            let d = cross_difference(&pairs, k, &g);
            let chk = Check { case: format!("packing_{tag}"), code: code.into(), quantity: format!("{q}(εz) bin-mean |Δ| vs curvdem"), value: d, tol, reason: CURVE_REASON };
            pass &= chk.pass();
            cells.push(format!("{d:.3e}"));
            checks.push(chk);
        }
        let _ = writeln!(md, "| {tag} | {q} | {s:.3e} | {} | {} | {} | {} | {tol:.3e} | {} |", spreads[0], spreads[1], cells[0], cells[1], if pass { "yes" } else { "**NO**" });
    }
    let _ = writeln!(md, "\nBins: {BINS} of εz = 0 … {ez_max:.4}; values are bin means, Δ and spreads mean |Δ| over the bins.\n");
    (checks, md)
}

/// Runs case 3: generates the initial states, runs the three codes for HM and LS1 and compares.
pub fn run(dir: &Path, quick: bool, generator: Option<Generator>) -> Case3 {
    let mut res = Case3::default();
    let case = if quick { PackingCase::quick() } else { PackingCase::full() };
    let _ = writeln!(res.markdown, "## Case 3: sphere packing, isotropic then axial compression\n");
    let Some(gen) = generator else {
        res.errors.push("packing: no generator of initial states (run through `curvdem crosscheck`)".into());
        return res;
    };
    let dir = dir.join("packing");
    if let Err(e) = std::fs::create_dir_all(&dir) {
        res.errors.push(format!("packing: {}: {e}", dir.display()));
        return res;
    }
    let mut states = Vec::new();
    for &seed in &case.seeds_curvdem {
        let t0 = std::time::Instant::now();
        match gen(&GenSpec { particles: case.particles, seed }) {
            Ok(p) => {
                let name = format!("packing_s{seed}.csv");
                let head = format!("case 3 initial state: {} spheres, GSD 0.60–0.85 mm, seed {seed}\ngenerated by curvdem's lab (src/crosscheck.rs): random sequential addition, frictionless compression to jamming", p.len());
                if let Err(e) = std::fs::write(dir.join(&name), p.to_csv(&head)) {
                    res.errors.push(format!("packing: {name}: {e}"));
                }
                res.wall.push((format!("packing generate s{seed}"), t0.elapsed().as_secs_f64()));
                states.push((seed, p));
            }
            Err(e) => res.errors.push(format!("packing: generating seed {seed}: {e}")),
        }
    }
    if states.is_empty() {
        return res;
    }
    let d_mean = states[0].1.mean_diameter();
    let _ = writeln!(
        res.markdown,
        "{} spheres (d̄ = {:.3e} m), μ = {FRICTION}, local damping {LOCAL_DAMPING} (LIGGGHTS: restitution {:.3}), ρ = {DENSITY:e} kg/m³, σ0 = {CONFINING:e} Pa, εz rate {}/s to {}; specimens: curvdem seeds {:?}, YADE and LIGGGHTS seeds {:?}. Definitions and wall laws: `reference/crosscheck/DEFINITIONS.md`.\n",
        case.particles,
        d_mean,
        liggghts_restitution(LOCAL_DAMPING),
        case.strain_rate,
        case.final_strain,
        case.seeds_curvdem,
        case.seeds_other
    );
    let models = [Model::Hm(ElasticMaterial::QUARTZ), Model::Ls(LinearSpring::LS1)];
    let mut table = String::new();
    let mut curves_csv = String::from("model,code,seed,ez,ev,p,q,qp,z,fn_mean\n");
    let mut iso_table = String::from("| model | code | seed | steps | dt (s) | max wall-stress error (iso) | e (iso) | Z (iso) | inertial number | s |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for model in models {
        let dt = match crate::curvdem_run::packing_dt(&states[0].1, &model) {
            Ok(dt) => dt,
            Err(e) => {
                res.errors.push(format!("packing {}: {e}", model.tag()));
                continue;
            }
        };
        let spec = RunSpec { model, dt, iso_steps: case.iso_steps, axial_steps: case.axial_steps(dt), record_every: case.record_interval(dt), strain_rate: case.strain_rate };
        let mut runs: Vec<CodeRuns> = Vec::new();
        for code in ["curvdem", "yade", "liggghts"] {
            let mut cr = CodeRuns { code, curves: Vec::new() };
            for (seed, p) in &states {
                let seeds = if code == "curvdem" { &case.seeds_curvdem } else { &case.seeds_other };
                if !seeds.contains(seed) {
                    continue;
                }
                let stem = format!("packing_{}_{code}_s{seed}", model.tag());
                let t0 = std::time::Instant::now();
                let out = match code {
                    "curvdem" => crate::curvdem_run::run_packing(p, &spec),
                    "yade" => crate::yade::packing::run(&dir, &stem, &format!("packing_s{seed}.csv"), p, &spec),
                    _ => crate::liggghts::packing::run(&dir, &stem, p, &spec),
                };
                let secs = t0.elapsed().as_secs_f64();
                let rows = match out {
                    Ok(r) => r,
                    Err(e) => {
                        res.errors.push(format!("{stem}: {e}"));
                        continue;
                    }
                };
                let mut text = format!("{ROW_HEADER}\n");
                for r in &rows {
                    text.push_str(&format_row(r));
                    text.push('\n');
                }
                let _ = std::fs::write(dir.join(format!("{stem}.rows.csv")), text);
                res.wall.push((stem.clone(), secs));
                let iso = rows.iter().rfind(|r| r.phase == Phase::Iso).copied();
                let c = match curve(&rows, p.len()) {
                    Ok(c) => c,
                    Err(e) => {
                        res.errors.push(format!("{stem}: {e}"));
                        continue;
                    }
                };
                if let Some(iso) = iso {
                    let err = iso.wall_stresses().iter().map(|s| (s / CONFINING - 1.0).abs()).fold(0.0, f64::max);
                    let e_iso = iso.volume() / p.solid_volume() - 1.0;
                    let inertial = case.strain_rate * d_mean * (DENSITY / CONFINING).sqrt();
                    let _ = writeln!(iso_table, "| {} | {code} | {seed} | {} + {} | {dt:.3e} | {err:.2e} | {e_iso:.4} | {:.3} | {inertial:.1e} | {secs:.1} |", model.tag(), spec.iso_steps, spec.axial_steps, 2.0 * iso.contacts as f64 / p.len() as f64);
                    res.checks.push(Check { case: format!("packing_{}", model.tag()), code: format!("{code} s{seed}"), quantity: "isotropic wall stress max rel err".into(), value: err, tol: crate::tol::PACKING_ISO_STRESS_REL, reason: ISO_REASON });
                }
                for q in &c {
                    let _ = writeln!(curves_csv, "{},{code},{seed},{:e},{:e},{:e},{:e},{:e},{:e},{:e}", model.tag(), q.ez, q.ev, q.p, q.q, q.q / q.p, q.z, q.fn_mean);
                }
                cr.curves.push((*seed, c));
            }
            runs.push(cr);
        }
        let cd = runs.iter().find(|r| r.code == "curvdem").map(|r| r.curves.clone()).unwrap_or_default();
        if cd.len() < 2 {
            res.errors.push(format!("packing {}: fewer than two curvdem specimens, no spread", model.tag()));
            continue;
        }
        let others: Vec<(&str, Vec<(u64, Vec<Point>)>)> = runs.iter().filter(|r| r.code != "curvdem" && !r.curves.is_empty()).map(|r| (r.code, r.curves.clone())).collect();
        let (checks, md) = compare_model(model.tag(), &cd, &others);
        res.checks.extend(checks);
        table.push_str(&md);
        write_svgs(&dir, model.tag(), &runs);
        let _ = writeln!(table, "Curves of every run: `packing/packing_curves.csv` (εz, εv, p, q, q/p, Z, ⟨fn⟩ per record).\n\n![q/p](packing/packing_{0}_qp.svg) ![εv](packing/packing_{0}_ev.svg) ![Z](packing/packing_{0}_z.svg) ![fn](packing/packing_{0}_fn.svg)\n", model.tag());
    }
    if let Err(e) = std::fs::write(dir.join("packing_curves.csv"), curves_csv) {
        res.errors.push(format!("packing_curves.csv: {e}"));
    }
    res.markdown.push_str(&iso_table);
    res.markdown.push('\n');
    res.markdown.push_str(&table);
    res
}

fn write_svgs(dir: &Path, tag: &str, runs: &[CodeRuns]) {
    let names = [("qp", "q/p"), ("ev", "εv"), ("z", "Z"), ("fn", "⟨fn⟩ (N)")];
    for (k, (file, label)) in names.iter().enumerate() {
        let mut curves: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for r in runs {
            for (seed, c) in &r.curves {
                curves.push((format!("{} s{seed}", r.code), c.iter().map(|p| (p.ez, quantity(p, k))).collect()));
            }
        }
        let series: Vec<(&str, Vec<(f64, f64)>)> = curves.iter().map(|(l, p)| (l.as_str(), p.clone())).collect();
        let svg = crate::svg::line_chart(&format!("Case 3 ({tag}): {label} against εz"), "εz", label, &series);
        let _ = std::fs::write(dir.join(format!("packing_{tag}_{file}.svg")), svg);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Packing {
        Packing { lo: [0.0, -1e-3, 0.1], hi: [3.000000000000001e-3, 2e-3, 0.1 + 1e-3 / 3.0], centres: vec![[1e-3 / 3.0, 0.1 + 0.2, -7.123456789012345e-4], [2e-3, 1e-3, 0.1]], radii: vec![0.3e-3 + 1e-19, 0.42500000000000004e-3] }
    }

    #[test]
    fn exchange_file_round_trips_bit_for_bit() {
        let p = sample();
        let q = Packing::from_csv(&p.to_csv("two lines\nof header")).unwrap();
        assert_eq!(p, q);
    }

    #[test]
    fn exchange_file_rejects_bad_input() {
        assert!(Packing::from_csv("sphere,0,0,0,1e-3\n").unwrap_err().contains("no `box`"));
        assert!(Packing::from_csv("box,0,0,0,1,1,1\nsphere,0,0,0,-1\n").unwrap_err().contains("valid range"));
        assert!(Packing::from_csv("box,0,0,0,1,1,0\n").unwrap_err().contains("hi > lo"));
        assert!(Packing::from_csv("box,0,0,0,1,1,1\nsphere,0,0,x,1\n").unwrap_err().contains("line 2"));
    }

    #[test]
    fn rows_round_trip() {
        let r = Row { phase: Phase::Axial, step: 17, walls: [0.0, 1e-3, 0.1, 0.2, 1.0 / 3.0, 0.5], forces: [1.0, 2.0, 3.0, 4.0, 5.0, 6.0 + 1e-15], contacts: 512, sum_fn: 12.345678901234567 };
        let text = format!("{ROW_HEADER}\n{}\n", format_row(&r));
        assert_eq!(parse_rows(&text).unwrap(), vec![r]);
    }

    #[test]
    fn curve_of_a_box_uses_first_axial_row() {
        let mk = |phase, h: f64, fz: f64| Row { phase, step: 0, walls: [0.0, 1.0, 0.0, 1.0, 0.0, h], forces: [h, h, h, h, fz, fz], contacts: 10, sum_fn: 20.0 };
        let rows = [mk(Phase::Iso, 1.0, 1.0), mk(Phase::Axial, 1.0, 1.0), mk(Phase::Axial, 0.9, 2.0)];
        let c = curve(&rows, 4).unwrap();
        assert_eq!(c.len(), 2);
        // lateral stress = h·h/(h·1) = 1 at h = 1; the second row: σx = 0.9/0.9 = 1, σz = 2
        assert!((c[1].ez - (1.0f64 / 0.9).ln()).abs() < crate::tol::CLOSED_FORM_REL);
        assert!((c[1].ev - (1.0f64 / 0.9).ln()).abs() < crate::tol::CLOSED_FORM_REL);
        assert!((c[1].q - 1.0).abs() < crate::tol::CLOSED_FORM_REL);
        assert!((c[1].p - 4.0 / 3.0).abs() < crate::tol::CLOSED_FORM_REL);
        assert_eq!((c[1].z, c[1].fn_mean), (5.0, 2.0));
    }

    fn synthetic(amp: f64, phase: f64) -> Vec<Point> {
        (0..=100)
            .map(|i| {
                let ez = 0.001 * i as f64;
                let qp = 1.2 * (1.0 - (-ez / 0.01).exp()) + amp * (ez * 300.0 + phase).sin();
                Point { ez, ev: -0.5 * ez + amp * phase, p: 1.0, q: qp, z: 4.5, fn_mean: 0.1 }
            })
            .collect()
    }

    #[test]
    fn spread_check_passes_for_a_statistically_identical_code_and_fails_when_perturbed() {
        let curvdem = vec![(1, synthetic(0.02, 0.0)), (2, synthetic(0.02, 1.0)), (3, synthetic(0.02, 2.0))];
        // same specimen in another code: a small difference
        let good = vec![("yade", vec![(1, synthetic(0.02, 0.1))])];
        let (checks, _) = compare_model("T", &curvdem, &good);
        assert!(checks.iter().all(|c| c.pass()), "{checks:?}");
        // the q/p curve perturbed by 0.1 (several spreads): the q/p check must fail
        let mut bad_curve = synthetic(0.02, 0.1);
        for p in &mut bad_curve {
            p.q += 0.1;
        }
        let bad = vec![("yade", vec![(1, bad_curve)])];
        let (checks, _) = compare_model("T", &curvdem, &bad);
        let qp = checks.iter().find(|c| c.quantity.starts_with("q/p")).unwrap();
        assert!(!qp.pass(), "{qp:?}");
    }

    #[test]
    fn restitution_for_local_damping() {
        assert!((liggghts_restitution(0.3) - (0.7f64 / 1.3).sqrt()).abs() < crate::tol::CLOSED_FORM_REL);
        assert_eq!(liggghts_restitution(0.0), 1.0);
    }
}
