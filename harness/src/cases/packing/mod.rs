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
    let mut curves_csv = String::from("model,code,seed,ez,ev,p,q,qp,z,fn_mean\n");
    let mut iso_table = String::from("| model | code | seed | steps | dt (s) | max wall-stress error (iso) | e (iso) | Z (iso) | inertial number | s |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for model in models {
        let dt = match curvdem::time_step(&states[0].1, &model) {
            Ok(dt) => dt,
            Err(e) => {
                res.errors.push(format!("packing {}: {e}", spec::tag(&model)));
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
                let stem = format!("packing_{}_{code}_s{seed}", spec::tag(&model));
                let t0 = std::time::Instant::now();
                let out = match code {
                    "curvdem" => curvdem::run_with(p, &spec, pert),
                    "yade" => yade::run(&dir, &stem, &format!("packing_s{seed}.csv"), p, &spec),
                    _ => liggghts::run(&dir, &stem, p, &spec),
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
                    let _ = writeln!(iso_table, "| {} | {code} | {seed} | {} + {} | {dt:.3e} | {err:.2e} | {e_iso:.4} | {:.3} | {inertial:.1e} | {secs:.1} |", spec::tag(&model), spec.iso_steps, spec.axial_steps, 2.0 * iso.contacts as f64 / p.len() as f64);
                    res.checks.push(Check { case: format!("packing_{}", spec::tag(&model)), code: format!("{code} s{seed}"), quantity: "isotropic wall stress max rel err".into(), value: err, tol: crate::tol::PACKING_ISO_STRESS_REL, reason: ISO_REASON });
                }
                for q in &c {
                    let _ = writeln!(curves_csv, "{},{code},{seed},{:e},{:e},{:e},{:e},{:e},{:e},{:e}", spec::tag(&model), q.ez, q.ev, q.p, q.q, q.q / q.p, q.z, q.fn_mean);
                }
                cr.curves.push((*seed, c));
            }
            runs.push(cr);
        }
        let cd = runs.iter().find(|r| r.code == "curvdem").map(|r| r.curves.clone()).unwrap_or_default();
        if cd.len() < 2 {
            res.errors.push(format!("packing {}: fewer than two curvdem specimens, no spread", spec::tag(&model)));
            continue;
        }
        let others: Vec<(&str, Vec<(u64, Vec<Point>)>)> = runs.iter().filter(|r| r.code != "curvdem" && !r.curves.is_empty()).map(|r| (r.code, r.curves.clone())).collect();
        let (checks, md) = compare_model(spec::tag(&model), &cd, &others);
        res.checks.extend(checks);
        table.push_str(&md);
        write_svgs(&dir, spec::tag(&model), &runs);
        let _ = writeln!(table, "Curves of every run: `packing/packing_curves.csv` (εz, εv, p, q, q/p, Z, ⟨fn⟩ per record).\n\n![q/p](packing/packing_{0}_qp.svg) ![εv](packing/packing_{0}_ev.svg) ![Z](packing/packing_{0}_z.svg) ![fn](packing/packing_{0}_fn.svg)\n", spec::tag(&model));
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
}
