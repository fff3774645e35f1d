//! Case 3: a sphere packing (GSD 0.60–0.85 mm) loaded in YADE, LIGGGHTS and curvdem —
//! isotropic servo compression to σ0 = 100 kPa, then axial compression (top and bottom walls at
//! a constant true strain rate, the four lateral walls servo-controlled at σ0) to ≥ 10 %.
//!
//! One initial state per specimen seed: generated once in curvdem's lab (random
//! non-overlapping spheres, frictionless compression to a jammed state at low stress, see
//! `src/crosscheck.rs`) and written as the exchange file [`Packing`] (`packing_s<seed>.csv`)
//! that every code reads. Each code uses its own stress servo: curvdem the laboratory's own
//! protocol (`curvdem_lab::protocol::{consolidate_to, shear}` on the kernel servo and strain
//! control, [`curvdem`]), YADE `TriaxialStressController`, LIGGGHTS
//! `fix mesh/surface/stress/servo` on the lateral walls. The isotropic phase of YADE and
//! LIGGGHTS is as long as the laboratory's consolidation of unperturbed curvdem took on the
//! same state ([`curvdem::consolidation_steps`]).
//!
//! Every code writes the same rows ([`Row`]): the six wall coordinates, the six compressive
//! wall forces, the number of particle–particle contacts and their summed normal force. The
//! harness turns them into εz = ln(H0/H), εv = −ln(V/V0), p, q (from the wall stresses,
//! axisymmetric: q = σz − (σx + σy)/2), Z = 2 Nc/Np, ⟨fn⟩ and σlat/σ0 (the mean lateral wall
//! stress in shear: the confining pressure held).
//!
//! Tolerance: curvdem is rerun from each state that YADE and LIGGGHTS run with every centre
//! coordinate perturbed by 1e-12 relative ([`curvdem::perturbed_state`]); the rerun's
//! difference per εz bin measures the chaotic divergence from round-off. The cross-code
//! difference of each quantity (mean |Δ| of εz-bin means, same state in both codes) must be
//! within `tol::PACKING_ROUNDOFF_MULTIPLE` × that rerun divergence plus a stated physical
//! tolerance per code and quantity (`tol::packing_physical`), in two ranges: the bins before
//! the rerun's q/p has diverged ([`divergence_bin`], early) and all bins (full). The
//! specimen-to-specimen spread (different seeds) is reported, not used as a tolerance.
//!
//! [`spec`] describes the case; [`yade`], [`liggghts`] and [`curvdem`] run one specimen in
//! each code; this module generates the states, runs the codes, compares and writes the case's
//! report section.

pub mod curvdem;
pub mod liggghts;
pub mod spec;
pub mod state;
pub mod yade;

use crate::compare::Check;
use curvdem_kernels::phys::LinearSpring;
use spec::*;
use std::fmt::Write as _;
use std::path::Path;
use curvdem_kernels::law::ContactLaw;
use crate::perturb::Perturbation;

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
pub const CURVE_REASON: &str = "mean |Δ| of εz-bin means (same initial state) within tol::PACKING_ROUNDOFF_MULTIPLE × curvdem's round-off rerun divergence + the stated physical tolerance of the quantity (tol::packing_physical)";
/// Reason of the isotropic-state check.
pub const ISO_REASON: &str = "every wall stress at the end of the isotropic phase within tol::PACKING_ISO_STRESS_REL of σ0";

/// One code's curves of one model, by seed.
struct CodeRuns {
    code: &'static str,
    curves: Vec<(u64, Vec<Point>)>,
}

/// The strain range of a check: the bins before the round-off divergence dominates, or all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Range {
    /// The first `tol::PACKING_EARLY_BINS` εz bins, before the round-off divergence dominates
    /// ([`divergence_bin`]).
    Early,
    /// Every bin, εz = 0 … 10 %.
    Full,
}

impl Range {
    /// Name used in the check's quantity.
    pub fn name(self) -> &'static str {
        match self {
            Range::Early => "early",
            Range::Full => "full",
        }
    }
}

/// Per bin: the mean over seeds of |bin mean of a − bin mean of b| for quantity `k`, pairs
/// `(a, b)` (one per seed).
pub fn per_bin(pairs: &[(&[Point], &[Point])], k: usize, g: &[(f64, f64)]) -> Vec<f64> {
    g.iter().map(|&bin| pairs.iter().map(|(a, b)| (bin_mean(a, k, bin) - bin_mean(b, k, bin)).abs()).sum::<f64>() / pairs.len().max(1) as f64).collect()
}

/// Per bin: the specimen-to-specimen spread (mean over all pairs of seeds, same code).
pub fn per_bin_spread(curves: &[&[Point]], k: usize, g: &[(f64, f64)]) -> Vec<f64> {
    let mut pairs = Vec::new();
    for i in 0..curves.len() {
        for j in i + 1..curves.len() {
            pairs.push((curves[i], curves[j]));
        }
    }
    per_bin(&pairs, k, g)
}

/// The chaotic divergence: the index of the first εz bin in which the round-off rerun
/// divergence of q/p (`rerun`, per bin) exceeds half its mean over all bins (its plateau:
/// the rerun has then forgotten the initial state as far as it ever does); `rerun.len()` when
/// it never does. Reported; the early range of the checks is fixed
/// (`tol::PACKING_EARLY_BINS`, before this bin in the measured runs).
pub fn divergence_bin(rerun: &[f64]) -> usize {
    let plateau = mean(rerun);
    rerun.iter().position(|r| *r > 0.5 * plateau).unwrap_or(rerun.len())
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// The checks of one model from the codes' curves: curvdem's by seed (`curvdem`), curvdem's
/// reruns from the round-off-perturbed states (`rerun`, by seed), the other codes' (`others`).
/// For each quantity, code and range ([`Range`]): the mean over the range's bins of the
/// cross-code |Δ| (same initial state, mean over the seeds run in both) against
/// `tol::PACKING_ROUNDOFF_MULTIPLE` × the same measure between curvdem and its rerun plus
/// `tol::packing_physical(code, quantity)`. Public for the tests.
pub fn compare_model(tag: &str, curvdem: &[(u64, Vec<Point>)], rerun: &[(u64, Vec<Point>)], others: &[(&str, Vec<(u64, Vec<Point>)>)]) -> (Vec<Check>, String) {
    let mut checks = Vec::new();
    let mut md = String::new();
    let mut ez_max = curvdem.iter().chain(rerun).map(|(_, c)| c.last().map_or(0.0, |p| p.ez)).fold(f64::INFINITY, f64::min);
    for (_, runs) in others {
        for (_, c) in runs {
            ez_max = ez_max.min(c.last().map_or(0.0, |p| p.ez));
        }
    }
    let g = bins(ez_max, BINS);
    let cd: Vec<&[Point]> = curvdem.iter().map(|(_, c)| c.as_slice()).collect();
    let pairs_with = |runs: &[(u64, Vec<Point>)]| -> Vec<(usize, usize)> { runs.iter().enumerate().filter_map(|(i, (seed, _))| curvdem.iter().position(|(s2, _)| s2 == seed).map(|j| (i, j))).collect() };
    let rr = pairs_with(rerun);
    let rpairs: Vec<(&[Point], &[Point])> = rr.iter().map(|&(i, j)| (rerun[i].1.as_slice(), curvdem[j].1.as_slice())).collect();
    let seeds_qp = per_bin_spread(&cd, 0, &g);
    let rerun_qp = per_bin(&rpairs, 0, &g);
    let nb = crate::tol::PACKING_EARLY_BINS.min(g.len());
    let dv = divergence_bin(&rerun_qp);
    let _ = writeln!(md, "Round-off divergence ({tag}): curvdem rerun from the same states with every centre coordinate × (1 ± {:.0e}) (`curvdem::perturbed_state`); q/p |Δ| rerun / specimen spread per 1 % bin of εz: {}. The rerun's q/p reaches half its mean over all bins (its plateau, {:.2e}) in bin {}; the early range of the checks is the first {nb} bin(s), εz ≤ {:.4}.\n",
        crate::tol::PACKING_ROUNDOFF_REL,
        rerun_qp.iter().zip(&seeds_qp).map(|(r, s)| format!("{r:.1e}/{s:.1e}")).collect::<Vec<_>>().join(", "),
        mean(&rerun_qp), dv + 1, g[nb - 1].1);
    let _ = writeln!(md, "| model | quantity | range | specimen spread | round-off rerun | Δ yade | tol yade | Δ liggghts | tol liggghts | pass |\n|---|---|---|---|---|---|---|---|---|---|");
    for (k, q) in QUANTITIES.iter().enumerate() {
        let sp = per_bin_spread(&cd, k, &g);
        let ro = per_bin(&rpairs, k, &g);
        for range in [Range::Early, Range::Full] {
            let b = if range == Range::Early { nb } else { g.len() };
            let (s, r) = (mean(&sp[..b]), mean(&ro[..b]));
            let mut cells = Vec::new();
            let mut pass = true;
            for code in ["yade", "liggghts"] {
                let Some((_, runs)) = others.iter().find(|(c, _)| *c == code) else {
                    cells.push("- | -".to_string());
                    continue;
                };
                let pairs: Vec<(&[Point], &[Point])> = pairs_with(runs).iter().map(|&(i, j)| (runs[i].1.as_slice(), curvdem[j].1.as_slice())).collect();
                let d = mean(&per_bin(&pairs, k, &g)[..b]);
                let tol = crate::tol::PACKING_ROUNDOFF_MULTIPLE * r + crate::tol::packing_physical(code, range == Range::Early, k);
                let chk = Check { case: format!("packing_{tag}"), code: code.into(), quantity: format!("{q}(εz) bin-mean |Δ| vs curvdem, {} range", range.name()), value: d, tol, reason: CURVE_REASON };
                pass &= chk.pass();
                cells.push(format!("{d:.3e} | {tol:.3e}"));
                checks.push(chk);
            }
            let _ = writeln!(md, "| {tag} | {q} | {} | {s:.3e} | {r:.3e} | {} | {} | {} |", range.name(), cells[0], cells[1], if pass { "yes" } else { "**NO**" });
        }
    }
    let _ = writeln!(md, "\nBins: {BINS} of εz = 0 … {ez_max:.4}; values are bin means; Δ, spreads and the rerun divergence mean |Δ| over the range's bins (early: the first {nb}).\n");
    (checks, md)
}

/// Runs case 3: generates the initial states, runs the three codes for HM and LS1 and compares;
/// curvdem's inputs are read through `pert` (the perturbation study).
pub fn run(dir: &Path, quick: bool, pert: Perturbation) -> Case3 {
    let mut res = Case3::default();
    let case = if quick { PackingCase::quick() } else { PackingCase::full() };
    let _ = writeln!(res.markdown, "## Case 3: sphere packing, isotropic then axial compression\n");
    let dir = dir.join("packing");
    if let Err(e) = std::fs::create_dir_all(&dir) {
        res.errors.push(format!("packing: {}: {e}", dir.display()));
        return res;
    }
    let mut states = Vec::new();
    for &seed in &case.seeds_curvdem {
        let t0 = std::time::Instant::now();
        match state::packing_state(&GenSpec { particles: case.particles, seed }) {
            Ok(p) => {
                let name = format!("packing_s{seed}.csv");
                let head = format!("case 3 initial state: {} spheres, GSD 0.60–0.85 mm, seed {seed}\ngenerated by curvdem-lab (harness/src/cases/packing/state.rs): random sequential addition, frictionless compression to jamming", p.len());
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
        liggghts::liggghts_restitution(LOCAL_DAMPING),
        case.strain_rate,
        case.final_strain,
        case.seeds_curvdem,
        case.seeds_other
    );
    let models = [ContactLaw::HM_QUARTZ, ContactLaw::LinearSpring(LinearSpring::LS1)];
    let mut table = String::new();
    let mut curves_csv = String::from("model,code,seed,ez,ev,p,q,qp,z,fn_mean,lat\n");
    let mut iso_table = String::from("| model | code | seed | steps (iso + axial) | dt (s) | max wall-stress error (iso) | e (iso) | Z (iso) | σlat/σ0 in shear, mean ± sd | inertial number | s |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for model in models {
        let dt = match curvdem::time_step(&states[0].1, &model) {
            Ok(dt) => dt,
            Err(e) => {
                res.errors.push(format!("packing {}: {e}", spec::tag(&model)));
                continue;
            }
        };
        let base = RunSpec { model, dt, iso_steps: 0, axial_steps: case.axial_steps(dt), record_every: case.record_interval(dt), strain_rate: case.strain_rate };
        // the isotropic phase of every code: as long as the laboratory's consolidation of
        // unperturbed curvdem takes on that state
        let mut specs = Vec::new();
        for (seed, p) in &states {
            match curvdem::consolidation_steps(p, &base) {
                Ok(n) => specs.push((*seed, RunSpec { iso_steps: n, ..base.clone() })),
                Err(e) => res.errors.push(format!("packing {} s{seed}: consolidation: {e}", spec::tag(&model))),
            }
        }
        let mut runs: Vec<CodeRuns> = Vec::new();
        for code in ["curvdem", "curvdem-roundoff", "yade", "liggghts"] {
            let mut cr = CodeRuns { code, curves: Vec::new() };
            for (seed, p) in &states {
                let seeds = if code == "curvdem" { &case.seeds_curvdem } else { &case.seeds_other };
                let Some((_, spec)) = specs.iter().find(|(s, _)| s == seed) else { continue };
                if !seeds.contains(seed) {
                    continue;
                }
                let stem = format!("packing_{}_{code}_s{seed}", spec::tag(&model));
                let t0 = std::time::Instant::now();
                let out = match code {
                    "curvdem" => curvdem::run_with(p, spec, pert),
                    "curvdem-roundoff" => curvdem::run_with(&curvdem::perturbed_state(p, crate::tol::PACKING_ROUNDOFF_REL), spec, pert),
                    "yade" => yade::run(&dir, &stem, &format!("packing_s{seed}.csv"), p, spec),
                    _ => liggghts::run(&dir, &stem, p, spec),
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
                    let lat: Vec<f64> = c.iter().skip(1).map(|q| q.lat / CONFINING).collect();
                    let lm = lat.iter().sum::<f64>() / lat.len().max(1) as f64;
                    let lsd = (lat.iter().map(|x| (x - lm).powi(2)).sum::<f64>() / lat.len().max(1) as f64).sqrt();
                    let _ = writeln!(iso_table, "| {} | {code} | {seed} | {} + {} | {dt:.3e} | {err:.2e} | {e_iso:.4} | {:.3} | {lm:.4} ± {lsd:.4} | {inertial:.1e} | {secs:.1} |", spec::tag(&model), iso.step, spec.axial_steps, 2.0 * iso.contacts as f64 / p.len() as f64);
                    res.checks.push(Check { case: format!("packing_{}", spec::tag(&model)), code: format!("{code} s{seed}"), quantity: "isotropic wall stress max rel err".into(), value: err, tol: crate::tol::PACKING_ISO_STRESS_REL, reason: ISO_REASON });
                }
                for q in &c {
                    let _ = writeln!(curves_csv, "{},{code},{seed},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}", spec::tag(&model), q.ez, q.ev, q.p, q.q, q.q / q.p, q.z, q.fn_mean, q.lat);
                }
                cr.curves.push((*seed, c));
            }
            runs.push(cr);
        }
        let get = |code: &str| runs.iter().find(|r| r.code == code).map(|r| r.curves.clone()).unwrap_or_default();
        let (cd, ro) = (get("curvdem"), get("curvdem-roundoff"));
        if cd.len() < 2 || ro.is_empty() {
            res.errors.push(format!("packing {}: fewer than two curvdem specimens or no round-off rerun, no reference spread", spec::tag(&model)));
            continue;
        }
        let others: Vec<(&str, Vec<(u64, Vec<Point>)>)> = runs.iter().filter(|r| !r.code.starts_with("curvdem") && !r.curves.is_empty()).map(|r| (r.code, r.curves.clone())).collect();
        let (checks, md) = compare_model(spec::tag(&model), &cd, &ro, &others);
        res.checks.extend(checks);
        table.push_str(&md);
        write_svgs(&dir, spec::tag(&model), &runs);
        let _ = writeln!(table, "Curves of every run: `packing/packing_curves.csv` (εz, εv, p, q, q/p, Z, ⟨fn⟩, σlat per record).\n\n![q/p](packing/packing_{0}_qp.svg) ![εv](packing/packing_{0}_ev.svg) ![Z](packing/packing_{0}_z.svg) ![fn](packing/packing_{0}_fn.svg) ![σlat](packing/packing_{0}_lat.svg)\n", spec::tag(&model));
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
    let names = [("qp", "q/p"), ("ev", "εv"), ("z", "Z"), ("fn", "⟨fn⟩ (N)"), ("lat", "σlat/σ0")];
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

    fn synthetic(amp: f64, phase: f64) -> Vec<Point> {
        (0..=100)
            .map(|i| {
                let ez = 0.001 * i as f64;
                let qp = 1.2 * (1.0 - (-ez / 0.01).exp()) + amp * (ez * 300.0 + phase).sin();
                Point { ez, ev: -0.5 * ez + amp * phase, p: 1.0, q: qp, z: 4.5, fn_mean: 0.1, lat: CONFINING }
            })
            .collect()
    }

    /// The check can fail: a code whose q/p is off by 0.1, or whose lateral stress is 5 % high
    /// (the perturbation `lateral-servo-axial-x1.05`), fails where the same code unperturbed
    /// passes.
    #[test]
    fn check_passes_for_a_close_code_and_fails_when_perturbed() {
        let curvdem = vec![(1, synthetic(0.02, 0.0)), (2, synthetic(0.02, 1.0)), (3, synthetic(0.02, 2.0))];
        let rerun = vec![(1, synthetic(0.02, 0.001))];
        let good = vec![("yade", vec![(1, synthetic(0.02, 0.001))])];
        let (checks, _) = compare_model("T", &curvdem, &rerun, &good);
        assert!(checks.iter().all(|c| c.pass()), "{checks:?}");
        let mut bad_curve = synthetic(0.02, 0.002);
        for p in &mut bad_curve {
            p.q += 0.1;
            p.lat *= 1.05;
        }
        let bad = vec![("yade", vec![(1, bad_curve)])];
        let (checks, _) = compare_model("T", &curvdem, &rerun, &bad);
        for q in ["q/p", "σlat"] {
            let c = checks.iter().find(|c| c.quantity.starts_with(q)).unwrap();
            assert!(!c.pass(), "{c:?}");
        }
    }

    #[test]
    fn divergence_bin_is_the_first_bin_past_half_the_plateau() {
        // mean 0.04: first above 0.02 is index 2
        assert_eq!(divergence_bin(&[1e-9, 1e-3, 0.06, 0.099]), 2);
        assert_eq!(divergence_bin(&[0.09, 0.09]), 0);
    }
}
