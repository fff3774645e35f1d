//! Case 3, the description: the protocol (isotropic servo compression to σ0, then axial
//! compression at a true strain rate), the exchange file of the initial state ([`Packing`])
//! that every code reads, the rows every code writes ([`Row`]) and the loading curves and
//! specimen spread computed from them.
//!
//! The rows hold the six wall coordinates, the six compressive wall forces, the number of
//! particle–particle contacts and their summed normal force; [`curve`] turns them into
//! εz = ln(H0/H), εv = −ln(V/V0), p, q (from the wall stresses, axisymmetric:
//! q = σz − (σx + σy)/2), Z = 2 Nc/Np and ⟨fn⟩.
//!
//! Tolerance: see the case's module (`cases::packing`): curvdem's round-off rerun divergence
//! plus a physical tolerance per quantity; the specimen spread ([`spread`]) is reported.

use crate::error::{Error, Result};
use curvdem_kernels::phys::LinearSpring;
use std::fmt::Write as _;
use curvdem_kernels::law::ContactLaw;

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
/// its gain, [`super::liggghts::liggghts_gain`]).
pub const SERVO_ALPHA: f64 = 0.25;
/// Largest wall speed of every servo, m/s (curvdem `ServoParams.max_velocity`, YADE
/// `max_vel`, LIGGGHTS `vel_max`): the curvdem default, ≈ 1e-6 m per step at Δt ≈ 1e-4 s.
pub const SERVO_MAX_VELOCITY: f64 = 0.01;

/// The models of case 3 and their walls. Hertz–Mindlin particles get frictionless Hertz walls of
/// the same material, R* = r (YADE `Ig2_Wall_Sphere_ScGeom(hertzian=True)`, LIGGGHTS mesh walls,
/// curvdem `WallLaw::HertzMindlin` with friction 0, [`super::curvdem::wall_law`]); linear-spring
/// particles frictionless linear walls of `kn_wall` = 2 kn (YADE FrictPhys with a wall ~1e20
/// times stiffer than `kn/r`: `kn_wall = 2 kn (1 − kn/(E_w r))`; LIGGGHTS `hooke/stiffness`
/// walls; curvdem `WallLaw::LinearSpring`, [`ls_wall_kn`]). Tag used in names: `HM` or `LS1`.
pub fn tag(model: &ContactLaw) -> &'static str {
    match model {
        ContactLaw::HertzMindlin { .. } => "HM",
        ContactLaw::LinearSpring(_) => "LS1",
    }
}

/// The linear wall stiffness of the LS model, N/m.
pub fn ls_wall_kn(ls: &LinearSpring) -> f64 {
    2.0 * ls.kn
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
    pub fn from_csv(text: &str) -> Result<Packing> {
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
            let v: Vec<f64> = it.map(|x| x.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|e| Error::number(format!("packing line {}", n + 1), format!("{e}: `{line}`")))?;
            if v.iter().any(|x| !x.is_finite()) {
                return Err(Error::parse(format!("packing line {}", n + 1), "non-finite number"));
            }
            match (kind, v.len()) {
                ("box", 6) => {
                    lo = Some([v[0], v[1], v[2]]);
                    hi = [v[3], v[4], v[5]];
                }
                ("sphere", 4) => {
                    if !(v[3] > 0.0) {
                        return Err(Error::parse(format!("packing line {}", n + 1), format!("radius {} (valid range: r > 0)", v[3])));
                    }
                    centres.push([v[0], v[1], v[2]]);
                    radii.push(v[3]);
                }
                _ => return Err(Error::parse(format!("packing line {}", n + 1), format!("expected `box` with 6 or `sphere` with 4 numbers: `{line}`"))),
            }
        }
        let lo = lo.ok_or_else(|| Error::parse("packing", "no `box` line"))?;
        if (0..3).any(|k| !(hi[k] > lo[k])) {
            return Err(Error::parse("packing", "box must have hi > lo on every axis"));
        }
        Ok(Packing { lo, hi, centres, radii })
    }
}

/// What the generator of initial states ([`super::state::packing_state`]) is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenSpec {
    /// Number of spheres.
    pub particles: usize,
    /// Specimen seed.
    pub seed: u64,
}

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
    /// Records of the axial phase (evenly spaced in steps).
    pub records: u64,
}

impl PackingCase {
    /// Quick (CI): 500 spheres, 5 %/s (inertial number ≈ 6e-3), to 10 %, three curvdem
    /// specimens, two in YADE and LIGGGHTS. With 200 spheres the specimen spread of q/p
    /// (0.13) was so large that doubling YADE's friction moved q/p by only 1.5–1.8 spreads.
    pub fn quick() -> Self {
        PackingCase { particles: 500, seeds_curvdem: vec![1, 2, 3], seeds_other: vec![1, 2], strain_rate: 0.05, final_strain: 0.10, records: 50 }
    }
    /// Full: 1000 spheres, the paper's 1 %/s (inertial number ≈ 1e-3), to 10 %.
    pub fn full() -> Self {
        PackingCase { particles: 1000, seeds_curvdem: vec![1, 2, 3], seeds_other: vec![1, 2], strain_rate: 0.01, final_strain: 0.10, records: 100 }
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
    pub model: ContactLaw,
    /// Time step, s.
    pub dt: f64,
    /// Isotropic steps (YADE, LIGGGHTS; curvdem's consolidation ends by the laboratory's
    /// criterion, which took this many steps unperturbed, `curvdem::consolidation_steps`).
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
pub fn parse_rows(text: &str) -> Result<Vec<Row>> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if n == 0 || line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 16 {
            return Err(Error::parse(format!("rows line {}", n + 1), format!("expected 16 columns, got {}: `{line}`", f.len())));
        }
        let phase = match f[0] {
            "iso" => Phase::Iso,
            "axial" => Phase::Axial,
            p => return Err(Error::parse(format!("rows line {}", n + 1), format!("phase `{p}`"))),
        };
        let num = |s: &str| s.parse::<f64>().map_err(|e| Error::number(format!("rows line {}", n + 1), format!("{e}: `{s}`")));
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
    /// Mean stress of the four lateral walls, Pa (the confining pressure the servo holds).
    pub lat: f64,
}

/// The axial curve from a code's rows: the reference state (H0, V0) is the first axial row.
pub fn curve(rows: &[Row], particles: usize) -> Result<Vec<Point>> {
    let ax: Vec<&Row> = rows.iter().filter(|r| r.phase == Phase::Axial).collect();
    let first = ax.first().ok_or_else(|| Error::measure("no axial rows"))?;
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
                lat: 0.5 * (s[0] + s[1]),
            }
        })
        .collect())
}

/// The compared quantities, by name (σlat/σ0: the mean lateral wall stress over σ0, the
/// confining pressure held in shear).
pub const QUANTITIES: [&str; 5] = ["q/p", "εv", "Z", "⟨fn⟩", "σlat/σ0"];

/// Value of compared quantity `k` ([`QUANTITIES`]) at a point.
pub fn quantity(p: &Point, k: usize) -> f64 {
    match k {
        0 => p.q / p.p,
        1 => p.ev,
        2 => p.z,
        3 => p.fn_mean,
        _ => p.lat / CONFINING,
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
/// The last bin ends at `ez_max` itself: `ez_max · n / n` can round one ulp above it, past the
/// end of the shortest curve (NaN bin means, met in a perturbation run).
pub fn bins(ez_max: f64, n: usize) -> Vec<(f64, f64)> {
    let edge = |i: usize| if i == n { ez_max } else { ez_max * i as f64 / n as f64 };
    (0..n).map(|i| (edge(i), edge(i + 1))).collect()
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
        assert!(Packing::from_csv("sphere,0,0,0,1e-3\n").unwrap_err().to_string().contains("no `box`"));
        assert!(Packing::from_csv("box,0,0,0,1,1,1\nsphere,0,0,0,-1\n").unwrap_err().to_string().contains("valid range"));
        assert!(Packing::from_csv("box,0,0,0,1,1,0\n").unwrap_err().to_string().contains("hi > lo"));
        assert!(Packing::from_csv("box,0,0,0,1,1,1\nsphere,0,0,x,1\n").unwrap_err().to_string().contains("line 2"));
    }

    /// Fails with the former edge `ez_max · n/n`, which rounds above 0.100000005 and
    /// 0.100000013.
    #[test]
    fn last_bin_ends_at_the_curve_end() {
        for ez in [0.100000005, 0.100000013, 0.100003, 0.07, 1.0 / 3.0] {
            assert_eq!(bins(ez, 10)[9].1, ez);
        }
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
        assert_eq!((c[1].z, c[1].fn_mean, c[1].lat), (5.0, 2.0, 1.0));
    }
}
