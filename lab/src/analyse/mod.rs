//! The paper's micro-structure analysis on the laboratory's snapshots (`curvdem analyse`):
//!
//! * **Fig. 6**: histograms (probability density) of the HM normal-secant stiffness
//!   `Kn = Fn/δ` and the tangential stiffness `ks` per contact, before and after shear, with the
//!   Gaussian and Weibull maximum-likelihood fits of the paper and their Kolmogorov–Smirnov
//!   distances ([`fit`]); the LS1 and LS2 constants drawn as vertical lines, so that the HM
//!   spread stays readable next to them.
//! * **Fig. 8**: the PDF of `fn/⟨fn⟩` of every model, before and after shear, on a log axis,
//!   with the eq. 10 fits (power law `x^β1` below the mean, exponential `e^(α1 x)` above it,
//!   conditional maximum likelihood, [`fit::fit_eq10`]) and the share of contacts within
//!   `0.5–2 ⟨fn⟩` (the paper's claim for LS2), and below `0.1 ⟨fn⟩` (its HM/LS1 left tail).
//! * **Fig. 7**: the local void ratio `e_i = V_cell/V_s − 1` of every grain from its cell in
//!   the box — the walls of a world; the grains' envelope (the union of their bounding boxes)
//!   for a particle snapshot, which holds no walls: the radical (Laguerre) cell of a sphere
//!   ([`voronoi`], exact) when every grain is a sphere, the set-Voronoi cell (Schaller et al.
//!   2013; [`set_voronoi`], sampled with [`AnalyseOptions::points_per_particle`] surface points
//!   per grain) for superellipsoids and ellipsoids (a state with capsules is left out) — its
//!   solid-weighted distribution with the paper's lognormal fit (weighted MLE of `ln e_i`),
//!   and eq. 9 (`Σ V_s e_i/Σ V_s` against `V_box/V_s − 1`) as the tessellation's check.
//!
//! **Inputs** (per directory, see [`find_states`]): the laboratory's run directories or the
//! campaign's packed runs. "Before shear" is the consolidated specimen `G?-MODEL.world.json[.gz]`
//! (its last step's contact records), or the start-of-shear snapshot
//! `G?-MODEL-compression_start_{contacts,particles}.csv[.gz]`; "after shear" the end-of-shear
//! snapshot `…_end_{contacts,particles}.csv[.gz]`. A contact snapshot is read as it is; a
//! particle snapshot has its contacts rebuilt from the positions ([`contacts`]) with the law of
//! the directory's `scene.toml` (the paper's constants without one). Only the axisymmetric
//! compression runs enter (the paper's figures); other loadings are ignored.
//!
//! **Outputs** (`--out`): `fig6_fits.csv` (per HM specimen, state and quantity: n, mean,
//! standard deviation, Gaussian μ σ D, Weibull k λ mean D, the better fit), `fig8_fits.csv`
//! (per specimen and state: n, ⟨fn⟩, β1, α1 and their D, the shares), `fig7_voids.csv` (per
//! state with positions: e, eq. 9's e_ms and its error, the tiling error, lognormal m and s,
//! the method `laguerre` or `set-voronoi` and the points per grain, 0 for Laguerre), and per
//! directory and group `fig6_{dir}_{G}_{kn,ks}.svg`, `fig8_{dir}_{G}_{before,after}.svg`,
//! `fig7_{dir}_{G}_{before,after}.svg`.

pub mod contacts;
pub mod fit;
pub mod set_voronoi;
pub mod tol;
pub mod voronoi;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::figures::histogram;
use crate::fmt17;
use crate::plot::{Axis, Chart, Series, Style};
use crate::triaxial::{Material, ModelName, TriaxialScene};
use contacts::{ContactValues, Source};

/// Before or after shear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum When {
    /// The consolidated specimen, or the start of shear.
    Before,
    /// The end of shear.
    After,
}

impl When {
    /// `before`, `after`.
    pub fn name(&self) -> &'static str {
        match self {
            When::Before => "before",
            When::After => "after",
        }
    }
}

/// One file that holds (or lets us rebuild) the contacts of a specimen state.
#[derive(Clone, Debug, PartialEq)]
pub struct StateFile {
    /// `G1`, `G2`, `G3`.
    pub group: String,
    /// `HM`, `LS1`, `LS2`.
    pub model: String,
    /// Before or after shear.
    pub when: When,
    /// How its contacts are obtained.
    pub source: Source,
    /// The file.
    pub path: PathBuf,
}

/// Splits `name` into its stem and whether it is gzip-compressed (`x.csv.gz` → `x.csv`).
fn plain_name(name: &str) -> &str { name.strip_suffix(".gz").unwrap_or(name) }

/// Classifies a file name of the laboratory's outputs (see the module documentation).
pub fn classify(name: &str) -> Option<(String, String, When, Source)> {
    let n = plain_name(name);
    let group_model = |s: &str| -> Option<(String, String)> {
        let (g, m) = s.split_once('-')?;
        (matches!(g, "G1" | "G2" | "G3") && matches!(m, "HM" | "LS1" | "LS2")).then(|| (g.to_string(), m.to_string()))
    };
    if let Some(stem) = n.strip_suffix(".world.json") {
        let (g, m) = group_model(stem)?;
        return Some((g, m, When::Before, Source::WorldRecords));
    }
    for (suffix, when, source) in [
        ("-compression_start_contacts.csv", When::Before, Source::ContactCsv),
        ("-compression_start_particles.csv", When::Before, Source::Rebuilt),
        ("-compression_end_contacts.csv", When::After, Source::ContactCsv),
        ("-compression_end_particles.csv", When::After, Source::Rebuilt),
    ] {
        if let Some(stem) = n.strip_suffix(suffix) {
            let (g, m) = group_model(stem)?;
            return Some((g, m, when, source));
        }
    }
    None
}

/// Preference among the sources of one state: the step's records first.
fn rank(s: Source) -> u8 {
    match s {
        Source::ContactCsv => 0,
        Source::WorldRecords => 1,
        Source::Rebuilt => 2,
    }
}

/// The specimen states of a directory, one file each (the most direct source when several
/// exist), sorted by group, model and state.
pub fn find_states(dir: &Path) -> Result<Vec<StateFile>> {
    let rd = std::fs::read_dir(dir).map_err(|e| Error::io("reading", dir, e))?;
    let mut names: Vec<String> = rd.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    let mut best: BTreeMap<(String, String, When), StateFile> = BTreeMap::new();
    for n in names {
        let Some((group, model, when, source)) = classify(&n) else { continue };
        let f = StateFile { group: group.clone(), model: model.clone(), when, source, path: dir.join(&n) };
        let e = best.entry((group, model, when)).or_insert_with(|| f.clone());
        if rank(f.source) < rank(e.source) {
            *e = f;
        }
    }
    Ok(best.into_values().collect())
}

/// The material of a directory: its `scene.toml`'s, or the paper's (Table 2) without one.
fn material(dir: &Path) -> Result<(Material, &'static str)> {
    let p = dir.join("scene.toml");
    if p.exists() {
        let text = std::fs::read_to_string(&p).map_err(|e| Error::io("reading", &p, e))?;
        Ok((TriaxialScene::from_toml(&text).map_err(|e| e.context(p.display().to_string()))?.material, "scene.toml"))
    } else {
        Ok((Material::default(), "paper Table 2"))
    }
}

/// The contact values of one state file.
pub fn load_state(f: &StateFile, material: &Material) -> Result<ContactValues> {
    match f.source {
        Source::ContactCsv => contacts::read_contacts_csv(&f.path),
        Source::WorldRecords => {
            let w = crate::checkpoint::load(&f.path)?;
            Ok(ContactValues { fn_: w.contacts().iter().map(|c| c.fn_).collect(), kn: w.contacts().iter().map(|c| c.kn_secant).collect(), ks: w.contacts().iter().map(|c| c.ks).collect() })
        }
        Source::Rebuilt => {
            let ps = contacts::read_particles_csv(&f.path)?;
            let law = material.model(ModelName::parse(&f.model)?);
            Ok(ContactValues::from_states(&contacts::rebuild_contacts(&ps, &law)?))
        }
    }
}

/// The grains of a state and its box, for the tessellation: a world's particles and walls,
/// or a particle snapshot's particles in their envelope (the union of their bounding boxes
/// `c ± aabb_half_extents(q)`; the snapshot does not hold the walls, which sit within a wall
/// overlap of it). `None` for a contact snapshot (no positions).
pub struct Grains {
    /// Shape, centre (m) and orientation (body → world) of every grain.
    pub grains: Vec<(curvdem_kernels::shape::Shape, curvdem_kernels::Vec3, curvdem_kernels::Quat)>,
    /// The box.
    pub lo: curvdem_kernels::Vec3,
    /// The box.
    pub hi: curvdem_kernels::Vec3,
    /// `walls` or `envelope`.
    pub box_source: &'static str,
}

/// The grains of a state file (see [`Grains`]).
pub fn load_grains(f: &StateFile) -> Result<Option<Grains>> {
    use curvdem_kernels::Vec3;
    match f.source {
        Source::ContactCsv => Ok(None),
        Source::WorldRecords => {
            let w = crate::checkpoint::load(&f.path)?;
            let (lo, hi) = w.box_extent();
            let grains = (0..w.len()).map(|i| (w.shapes()[i], w.positions()[i], w.orientations()[i])).collect();
            Ok(Some(Grains { grains, lo, hi, box_source: "walls" }))
        }
        Source::Rebuilt => {
            let ps = contacts::read_particles_csv(&f.path)?;
            let half: Vec<Vec3> = ps.iter().map(|p| p.shape.aabb_half_extents(p.orientation)).collect();
            let lo = ps.iter().zip(&half).fold(Vec3::splat(f64::INFINITY), |a, (p, h)| a.min(p.position - *h));
            let hi = ps.iter().zip(&half).fold(Vec3::splat(f64::NEG_INFINITY), |a, (p, h)| a.max(p.position + *h));
            Ok(Some(Grains { grains: ps.iter().map(|p| (p.shape, p.position, p.orientation)).collect(), lo, hi, box_source: "envelope" }))
        }
    }
}

/// The cell volumes of a state's grains and the method used: the Laguerre cells
/// ([`voronoi`]) when every grain is a sphere (`"laguerre"`, no sampling: 0 points), the
/// set-Voronoi cells ([`set_voronoi`]) with `points` surface points per grain otherwise;
/// `None` when a grain is neither a sphere nor a superellipsoid (a capsule).
pub fn cell_volumes(g: &Grains, points: usize) -> Option<(Vec<f64>, &'static str, usize)> {
    let radii: Option<Vec<f64>> = g.grains.iter().map(|(s, _, _)| s.as_sphere().map(|sp| sp.radius)).collect();
    if let Some(radii) = radii {
        let centres: Vec<curvdem_kernels::Vec3> = g.grains.iter().map(|x| x.1).collect();
        return Some((voronoi::laguerre_volumes(&centres, &radii, g.lo, g.hi), voronoi::METHOD, 0));
    }
    set_voronoi::set_voronoi_volumes(&g.grains, points, g.lo, g.hi).map(|v| (v, set_voronoi::METHOD, points))
}

/// The Fig. 7 values of one state: local void ratios of the grains' cells.
#[derive(Clone, Debug, PartialEq)]
pub struct VoidRow {
    /// Directory label.
    pub dir: String,
    /// Group.
    pub group: String,
    /// Model.
    pub model: String,
    /// Before or after.
    pub when: When,
    /// `walls` or `envelope`.
    pub box_source: &'static str,
    /// Cells.
    pub n: usize,
    /// `V_box/V_s − 1`.
    pub e_global: f64,
    /// Eq. 9's `Σ V_s e_i / Σ V_s`.
    pub e_ms: f64,
    /// `Σ V_cell / V_box − 1`.
    pub tiling_error: f64,
    /// Solid-weighted lognormal fit of `e_i` in the paper's form `exp(−(ln x + m)²/(2s²))`:
    /// `m = −Σ w ln e_i/Σ w`.
    pub lognormal_m: f64,
    /// Its `s`: `s² = Σ w (ln e_i + m)²/Σ w`.
    pub lognormal_s: f64,
    /// Cells with `e_i ≤ 0` (left out of the lognormal fit).
    pub nonpositive: usize,
    /// `laguerre` (spheres) or `set-voronoi` (other grains).
    pub method: &'static str,
    /// Surface points per grain of the set-Voronoi cells (0 for the exact Laguerre cells).
    pub points_per_particle: usize,
}

/// Options of the analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyseOptions {
    /// Histogram bins, in [2, 10 000].
    pub bins: usize,
    /// Surface points per grain of the set-Voronoi cells (non-spherical grains, Fig. 7), in
    /// [`POINTS_RANGE`].
    pub points_per_particle: usize,
}

/// The valid range of [`AnalyseOptions::points_per_particle`]: below 10 a grain's points do not
/// resolve its shape; above 2000 a 5000-grain specimen takes hours.
pub const POINTS_RANGE: (usize, usize) = (10, 2000);

/// The default points per grain, from the convergence study on the G2 and G3 specimens (README
/// of `reference/lab/analyse/`): the lognormal `s` of the local void ratios converges about as
/// `1/n` (G2: 0.330, 0.284, 0.259 at 50, 100, 200 points), `m` within 0.01 from 100 points on;
/// 200 points cost ≈ 3 CPU minutes per 5000-grain specimen and leave `s` ≈ 0.03 (G2) and
/// ≈ 0.06 (G3) above its extrapolated limit, `m` ≈ 0.01.
pub const DEFAULT_POINTS: usize = 200;

impl Default for AnalyseOptions {
    fn default() -> Self { AnalyseOptions { bins: 40, points_per_particle: DEFAULT_POINTS } }
}

/// The Fig. 6 values of one HM specimen state and quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct StiffnessRow {
    /// Directory label.
    pub dir: String,
    /// Group, model, state, `Kn` or `ks`, source.
    pub group: String,
    /// `HM`.
    pub model: String,
    /// Before or after.
    pub when: When,
    /// `Kn` or `ks`.
    pub quantity: &'static str,
    /// The contacts' source.
    pub source: Source,
    /// The sample.
    pub n: usize,
    /// Sample mean, N/m.
    pub mean: f64,
    /// Sample standard deviation (1/n), N/m.
    pub sd: f64,
    /// The Gaussian fit.
    pub gauss: fit::GaussianFit,
    /// The Weibull fit.
    pub weibull: fit::WeibullFit,
}

/// The Fig. 8 values of one specimen state.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceRow {
    /// Directory label.
    pub dir: String,
    /// Group.
    pub group: String,
    /// Model.
    pub model: String,
    /// Before or after.
    pub when: When,
    /// The contacts' source.
    pub source: Source,
    /// Contacts.
    pub n: usize,
    /// `⟨fn⟩`, N.
    pub mean_fn: f64,
    /// The eq. 10 fits.
    pub eq10: fit::Eq10Fit,
    /// Share of contacts with `0.5 ≤ fn/⟨fn⟩ ≤ 2`.
    pub share_05_2: f64,
    /// Share with `fn/⟨fn⟩ < 0.1`.
    pub share_below_01: f64,
    /// Share below the mean (the weak contacts, ζw).
    pub share_below_1: f64,
}

/// What [`analyse`] found and wrote.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Analysis {
    /// Fig. 6 rows.
    pub stiffness: Vec<StiffnessRow>,
    /// Fig. 8 rows.
    pub forces: Vec<ForceRow>,
    /// Fig. 7 rows (states with positions).
    pub voids: Vec<VoidRow>,
    /// Files written.
    pub written: Vec<PathBuf>,
    /// Per state read: `dir/G-M before|after: source (file)`.
    pub inputs: Vec<String>,
}

/// A unique label per directory: its last component, with `#k` appended on a repeat.
fn labels(dirs: &[PathBuf]) -> Vec<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    dirs.iter()
        .map(|d| {
            let base = d.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "dir".into());
            let k = seen.entry(base.clone()).or_insert(0);
            *k += 1;
            if *k == 1 { base } else { format!("{base}#{k}") }
        })
        .collect()
}

/// `n` points of `f` on `[lo, hi]`.
fn curve(lo: f64, hi: f64, n: usize, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> { (0..=n).map(|i| lo + (hi - lo) * i as f64 / n as f64).map(|x| (x, f(x))).collect() }

/// Reads every state of `dirs`, fits, and writes the figures and CSV files into `out`.
pub fn analyse(dirs: &[PathBuf], out: &Path, opt: &AnalyseOptions) -> Result<Analysis> {
    if !(2..=10_000).contains(&opt.bins) {
        return Err(Error::range("bins", opt.bins, "2 <= bins <= 10000"));
    }
    if !(POINTS_RANGE.0..=POINTS_RANGE.1).contains(&opt.points_per_particle) {
        return Err(Error::range("points_per_particle", opt.points_per_particle, format!("{} <= points_per_particle <= {}", POINTS_RANGE.0, POINTS_RANGE.1)));
    }
    if dirs.is_empty() {
        return Err(Error::input("DIR", "give at least one directory"));
    }
    let mut a = Analysis::default();
    let mut found: Vec<(String, Material, Vec<(StateFile, ContactValues)>)> = Vec::new();
    for (dir, label) in dirs.iter().zip(labels(dirs)) {
        if !dir.is_dir() {
            return Err(Error::input(dir.display().to_string(), "not a directory"));
        }
        let states = find_states(dir)?;
        if states.is_empty() {
            return Err(Error::input(dir.display().to_string(), "no snapshot to analyse: need G?-MODEL.world.json[.gz] or G?-MODEL-compression_{start,end}_{contacts,particles}.csv[.gz]"));
        }
        let (mat, mat_src) = material(dir)?;
        let mut vals = Vec::new();
        for s in states {
            let v = load_state(&s, &mat)?;
            let law = if s.source == Source::Rebuilt { format!(", law from {mat_src}") } else { String::new() };
            a.inputs.push(format!("{label}/{}-{} {}: {} contacts, {}{law} ({})", s.group, s.model, s.when.name(), v.len(), s.source.name(), s.path.display()));
            vals.push((s, v));
        }
        found.push((label, mat, vals));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::io("creating", out, e))?;
    for (label, mat, vals) in &found {
        let groups: Vec<String> = {
            let mut g: Vec<String> = vals.iter().map(|(s, _)| s.group.clone()).collect();
            g.dedup();
            g
        };
        for g in &groups {
            let of = |m: &str, w: When| vals.iter().find(|(s, _)| &s.group == g && s.model == m && s.when == w);
            // Fig. 6: HM stiffness, both states, both quantities
            for (quantity, pick) in [("Kn", 0usize), ("ks", 1)] {
                let mut chart = Chart::new(format!("{label} {g}-HM: {} per contact, before and after shear", if pick == 0 { "normal-secant stiffness Kn" } else { "tangential stiffness ks" }), Axis::linear(format!("{quantity} (N/m)")), Axis::linear("probability density (1/(N/m))"));
                let mut any = false;
                let mut xmax = mat.ls1.max(mat.ls2);
                let mut ymax: f64 = 0.0;
                for w in [When::Before, When::After] {
                    let Some((s, v)) = of("HM", w) else { continue };
                    let x = if pick == 0 { &v.kn } else { &v.ks };
                    let at = |e: fit::FitError| Error::input(format!("{}: {quantity}", s.path.display()), e.to_string());
                    let (gf, wf) = (fit::fit_gaussian(x).map_err(at)?, fit::fit_weibull(x).map_err(at)?);
                    let n = x.len() as f64;
                    let mean = x.iter().sum::<f64>() / n;
                    let sd = (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt();
                    let hist = histogram(x, opt.bins);
                    let hi = x.iter().cloned().fold(0.0, f64::max);
                    xmax = xmax.max(hi);
                    ymax = ymax.max(hist.iter().map(|p| p.1).fold(0.0, f64::max));
                    let gd = statrs::distribution::Normal::new(gf.mu, gf.sigma).expect("fitted");
                    let wd = statrs::distribution::Weibull::new(wf.shape, wf.scale).expect("fitted");
                    use statrs::distribution::Continuous;
                    let wn = w.name();
                    chart = chart
                        .with(Series::new(format!("{wn} shear ({} contacts)", x.len()), hist, if w == When::Before { Style::LinePoints } else { Style::Points }))
                        .with(Series::new(format!("{wn}: Gaussian μ {:.3e}, σ {:.3e} (D {:.3})", gf.mu, gf.sigma, gf.ks_distance), curve(0.0, hi * 1.05, 200, |t| gd.pdf(t)), Style::Dashed))
                        .with(Series::new(format!("{wn}: Weibull λ {:.3e}, k {:.2} (D {:.3})", wf.scale, wf.shape, wf.ks_distance), curve(hi * 1e-3, hi * 1.05, 200, |t| wd.pdf(t)), Style::Dotted));
                    a.stiffness.push(StiffnessRow { dir: label.clone(), group: g.clone(), model: "HM".into(), when: w, quantity, source: s.source, n: x.len(), mean, sd, gauss: gf, weibull: wf });
                    any = true;
                }
                if any {
                    for (name, k) in [("LS1", mat.ls1), ("LS2", mat.ls2)] {
                        chart = chart.with(Series::new(format!("{name}: kn = ks = {k:.0e} N/m"), vec![(k, 0.0), (k, ymax)], Style::DashDot));
                    }
                    chart.x = chart.x.with_range(0.0, xmax * 1.05);
                    let p = out.join(format!("fig6_{label}_{g}_{}.svg", quantity.to_lowercase()));
                    chart.write(&p).map_err(Error::Write)?;
                    a.written.push(p);
                }
            }
            // Fig. 8: PDF of fn/⟨fn⟩ per model and state
            for w in [When::Before, When::After] {
                let mut chart = Chart::new(format!("{label} {g}: PDF of fn/⟨fn⟩, {} shear, with the eq. 10 fits", w.name()), Axis::linear("fn/⟨fn⟩"), Axis::log("PDF"));
                let mut any = false;
                let mut xmax: f64 = 0.0;
                for m in ["HM", "LS1", "LS2"] {
                    let Some((s, v)) = of(m, w) else { continue };
                    if v.is_empty() {
                        continue;
                    }
                    let mean = v.fn_.iter().sum::<f64>() / v.len() as f64;
                    let x: Vec<f64> = v.fn_.iter().map(|f| f / mean).collect();
                    let e = fit::fit_eq10(&x).map_err(|e| Error::input(format!("{}: fn", s.path.display()), e.to_string()))?;
                    let hi = x.iter().cloned().fold(0.0, f64::max);
                    xmax = xmax.max(hi);
                    let hist: Vec<(f64, f64)> = histogram(&x, opt.bins).into_iter().filter(|p| p.1 > 0.0).collect();
                    chart = chart
                        .with(Series::new(format!("{g}-{m} ({} contacts)", x.len()), hist, Style::LinePoints))
                        .with(Series::new(format!("{g}-{m} eq. 10: β1 {:.2}, α1 {:.2}", e.beta1, e.alpha1), curve(1e-3, hi, 400, |t| e.pdf(t)).into_iter().filter(|p| p.1 > 0.0).collect(), Style::Dashed));
                    a.forces.push(ForceRow {
                        dir: label.clone(),
                        group: g.clone(),
                        model: m.into(),
                        when: w,
                        source: s.source,
                        n: x.len(),
                        mean_fn: mean,
                        eq10: e,
                        share_05_2: fit::share_within(&x, 0.5, 2.0),
                        share_below_01: x.iter().filter(|&&t| t < 0.1).count() as f64 / x.len() as f64,
                        share_below_1: e.n_below as f64 / x.len() as f64,
                    });
                    any = true;
                }
                if any {
                    chart.x = chart.x.with_range(0.0, xmax);
                    let p = out.join(format!("fig8_{label}_{g}_{}.svg", w.name()));
                    chart.write(&p).map_err(Error::Write)?;
                    a.written.push(p);
                }
            }
        }
    }
    // Fig. 7: the local void ratio of every grain from its Laguerre or set-Voronoi cell
    for (dir, label) in dirs.iter().zip(labels(dirs)) {
        let states = find_states(dir)?;
        let mut charts: BTreeMap<(String, When), (Chart, f64)> = BTreeMap::new();
        for s in &states {
            let Some(gr) = load_grains(s)? else { continue };
            let Some((cells, method, points)) = cell_volumes(&gr, opt.points_per_particle) else { continue };
            let vs: Vec<f64> = gr.grains.iter().map(|g| g.0.volume()).collect();
            let svs: f64 = vs.iter().sum();
            let e = (gr.hi.x - gr.lo.x) * (gr.hi.y - gr.lo.y) * (gr.hi.z - gr.lo.z);
            let ei: Vec<f64> = cells.iter().zip(&vs).map(|(c, v)| c / v - 1.0).collect();
            let e_ms = vs.iter().zip(&ei).map(|(v, x)| v * x).sum::<f64>() / svs;
            let pos: Vec<(f64, f64)> = ei.iter().zip(&vs).filter(|(x, _)| **x > 0.0).map(|(x, v)| (*x, *v)).collect();
            let sw: f64 = pos.iter().map(|p| p.1).sum();
            let mu = pos.iter().map(|(x, w)| w * x.ln()).sum::<f64>() / sw;
            let s2 = pos.iter().map(|(x, w)| w * (x.ln() - mu).powi(2)).sum::<f64>() / sw;
            let row = VoidRow { dir: label.clone(), group: s.group.clone(), model: s.model.clone(), when: s.when, box_source: gr.box_source, n: cells.len(), e_global: e / svs - 1.0, e_ms, tiling_error: cells.iter().sum::<f64>() / e - 1.0, lognormal_m: -mu, lognormal_s: s2.sqrt(), nonpositive: ei.len() - pos.len(), method, points_per_particle: points };
            // the solid-weighted density histogram
            let (lo, hi) = (pos.iter().map(|p| p.0).fold(f64::INFINITY, f64::min), pos.iter().map(|p| p.0).fold(0.0, f64::max));
            let w = (hi - lo) / opt.bins as f64;
            let mut h = vec![0.0; opt.bins];
            for (x, v) in &pos {
                h[(((x - lo) / w) as usize).min(opt.bins - 1)] += v;
            }
            let hist: Vec<(f64, f64)> = h.iter().enumerate().map(|(k, c)| (lo + (k as f64 + 0.5) * w, c / (sw * w))).collect();
            let (m, sd) = (row.lognormal_m, row.lognormal_s);
            let pdf = |x: f64| (-(x.ln() + m).powi(2) / (2.0 * sd * sd)).exp() / ((2.0 * std::f64::consts::PI).sqrt() * sd * x);
            let entry = charts.entry((s.group.clone(), s.when)).or_insert_with(|| {
                (Chart::new(format!("{label} {}: solid-weighted local void ratio ({}), {} shear", s.group, if points == 0 { "Laguerre cells".to_string() } else { format!("set-Voronoi cells, {points} points per grain") }, s.when.name()), Axis::linear("local void ratio e_i"), Axis::linear("solid-weighted probability density")), 0.0)
            });
            entry.1 = entry.1.max(hi);
            entry.0.series.push(Series::new(format!("{}-{} (e {:.3}, box: {})", s.group, s.model, row.e_global, gr.box_source), hist, Style::LinePoints));
            entry.0.series.push(Series::new(format!("{}-{} lognormal m {:.3}, s {:.3}", s.group, s.model, m, sd), curve(lo.max(1e-3), hi, 200, pdf), Style::Dashed));
            a.voids.push(row);
        }
        for ((g, when), (mut c, xmax)) in charts {
            c.x = c.x.with_range(0.0, xmax);
            let p = out.join(format!("fig7_{label}_{g}_{}.svg", when.name()));
            c.write(&p).map_err(Error::Write)?;
            a.written.push(p);
        }
    }
    // the CSV files
    let mut s6 = String::from("dir,group,model,state,quantity,source,n,mean,sd,gauss_mu,gauss_sigma,gauss_ks_d,weibull_k,weibull_lambda,weibull_mean,weibull_ks_d,better\n");
    for r in &a.stiffness {
        let better = if r.weibull.ks_distance < r.gauss.ks_distance { "Weibull" } else { "Gaussian" };
        let f = [r.mean, r.sd, r.gauss.mu, r.gauss.sigma, r.gauss.ks_distance, r.weibull.shape, r.weibull.scale, r.weibull.mean, r.weibull.ks_distance].map(fmt17);
        let _ = writeln!(s6, "{},{},{},{},{},{},{},{},{better}", r.dir, r.group, r.model, r.when.name(), r.quantity, r.source.name(), r.n, f.join(","));
    }
    let mut s8 = String::from("dir,group,model,state,source,n,mean_fn,beta1,beta1_ks_d,n_below,alpha1,alpha1_ks_d,n_above,share_0.5_2,share_below_0.1,share_below_1\n");
    for r in &a.forces {
        let _ = writeln!(
            s8,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.dir, r.group, r.model, r.when.name(), r.source.name(), r.n, fmt17(r.mean_fn), fmt17(r.eq10.beta1), fmt17(r.eq10.ks_below), r.eq10.n_below, fmt17(r.eq10.alpha1), fmt17(r.eq10.ks_above), r.eq10.n_above, fmt17(r.share_05_2), fmt17(r.share_below_01), fmt17(r.share_below_1)
        );
    }
    let mut s7 = String::from("dir,group,model,state,box,n,e_global,e_ms,eq9_rel_error,tiling_error,lognormal_m,lognormal_s,nonpositive,method,points_per_particle\n");
    for r in &a.voids {
        let _ = writeln!(s7, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.dir, r.group, r.model, r.when.name(), r.box_source, r.n, fmt17(r.e_global), fmt17(r.e_ms), fmt17(r.e_ms / r.e_global - 1.0), fmt17(r.tiling_error), fmt17(r.lognormal_m), fmt17(r.lognormal_s), r.nonpositive, r.method, r.points_per_particle);
    }
    for (name, text) in [("fig6_fits.csv", s6), ("fig8_fits.csv", s8), ("fig7_voids.csv", s7)] {
        let p = out.join(name);
        crate::io_util::write_atomic(&p, text.as_bytes()).map_err(Error::Write)?;
        a.written.push(p);
    }
    Ok(a)
}
