//! Case 1: two spheres, HM and LS — normal sweep (Fn, kn, ks) and the tangential path (ramp to
//! sliding, hold while δ goes up and down, unload–reload), in YADE (with and without
//! `avoidGranularRatcheting`), LIGGGHTS and curvdem, each against the definition it documents.
//!
//! [`spec`] describes the case and its reference (closed form, replay of the documented
//! tangential rules); [`yade`], [`liggghts`] and [`curvdem`] run it in each code; this module
//! runs them, compares and writes the case's report section.

pub mod curvdem;
pub mod liggghts;
pub mod spec;
pub mod yade;

use crate::error::Result;
use crate::compare::{max_rel_each, max_rel_peak, Check, Difference};
use crate::svg::line_chart;
use crate::tol::{CLOSED_FORM_REL, PATH_REL};
use crate::trace::Trace;
use curvdem_kernels::law::tangential::TangentialHistory;
use spec::{closed_form, normal_sweep, replay_tangential, tangential_path, Arm, History, PathCase, SweepCase, TangentialDef};
use std::fmt::Write as _;
use std::path::Path;
use yade::YadeOptions;
use curvdem_kernels::law::ContactLaw;
use crate::perturb::Perturbation;

const CF_REASON: &str = "closed form in double precision on the code's own overlap (tol::CLOSED_FORM_REL)";
const PATH_REASON: &str = "step-by-step replay of the documented history rule (tol::PATH_REL)";

/// A code run of case 1 and the tangential definition it documents.
struct Variant {
    code: &'static str,
    def: TangentialDef,
}

const VARIANTS: [Variant; 5] = [
    Variant { code: "yade", def: TangentialDef { history: History::Force, arm: Arm::Radius } },
    Variant { code: "yade-noAGR", def: TangentialDef { history: History::Force, arm: Arm::MidPlane } },
    Variant { code: "liggghts", def: TangentialDef { history: History::Displacement, arm: Arm::MidPlane } },
    Variant { code: "curvdem-force", def: TangentialDef { history: History::Force, arm: Arm::MidPlane } },
    Variant { code: "curvdem-displacement", def: TangentialDef { history: History::Displacement, arm: Arm::MidPlane } },
];

const ALL_DEFS: [TangentialDef; 4] = [
    TangentialDef { history: History::Force, arm: Arm::Radius },
    TangentialDef { history: History::Force, arm: Arm::MidPlane },
    TangentialDef { history: History::Displacement, arm: Arm::Radius },
    TangentialDef { history: History::Displacement, arm: Arm::MidPlane },
];

fn run_variant_sweep(dir: &Path, v: &Variant, c: &SweepCase, pert: Perturbation) -> Result<Trace> {
    let stem = format!("{}_{}", c.name, v.code);
    match v.code {
        "yade" => yade::run_sweep(dir, c, YadeOptions { avoid_granular_ratcheting: true }, &stem),
        "yade-noAGR" => yade::run_sweep(dir, c, YadeOptions { avoid_granular_ratcheting: false }, &stem),
        "curvdem-force" => curvdem::run_sweep_with(c, TangentialHistory::Force, pert),
        "curvdem-displacement" => curvdem::run_sweep_with(c, TangentialHistory::Displacement, pert),
        _ => liggghts::run_sweep(dir, c, &stem),
    }
}

fn run_variant_path(dir: &Path, v: &Variant, c: &PathCase, pert: Perturbation) -> Result<Trace> {
    let stem = format!("{}_{}", c.name, v.code);
    match v.code {
        "yade" => yade::run_path(dir, c, YadeOptions { avoid_granular_ratcheting: true }, &stem),
        "yade-noAGR" => yade::run_path(dir, c, YadeOptions { avoid_granular_ratcheting: false }, &stem),
        "curvdem-force" => curvdem::run_path_with(c, TangentialHistory::Force, pert),
        "curvdem-displacement" => curvdem::run_path_with(c, TangentialHistory::Displacement, pert),
        _ => liggghts::run_path(dir, c, &stem),
    }
}

/// Results of case 1.
#[derive(Default)]
pub struct Case1 {
    /// Checked quantities.
    pub checks: Vec<Check>,
    /// Informational differences between definitions.
    pub differences: Vec<Difference>,
    /// Errors that prevented a comparison (each also counts as a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall time of the external runs, s, per code.
    pub wall: Vec<(String, f64)>,
}

fn check(case: &str, code: &str, quantity: &str, value: f64, tol: f64, reason: &'static str) -> Check {
    Check { case: case.into(), code: code.into(), quantity: quantity.into(), value, tol, reason }
}

/// Runs case 1 for both models into `dir`. `quick` shortens the path (fewer steps per stage);
/// curvdem's inputs are read through `pert` (the perturbation study).
pub fn run(dir: &Path, models: &[ContactLaw], quick: bool, pert: Perturbation) -> Case1 {
    let mut res = Case1::default();
    let n_sweep = if quick { 7 } else { 13 };
    let steps = if quick { 200 } else { 1000 };
    let _ = writeln!(res.markdown, "## Case 1: two spheres\n");
    let _ = writeln!(
        res.markdown,
        "Radii r1 = {} m, r2 = {} m, μ = {}. Sweep: {n_sweep} overlaps log-spaced in 1e-8…1e-5 m, one step with a spin giving a \
         tangential displacement of 1e-3 δ. Path: δ0 = 1e-6 m, {steps} steps per stage (ramp to sliding; partial unload; hold while \
         δ → 2δ0 → δ0/2 → δ0; unload through zero; reload).\n",
        spec::R1, spec::R2, spec::MU
    );
    for model in models {
        sweep(dir, model, n_sweep, pert, &mut res);
        path(dir, model, steps, pert, &mut res);
    }
    res
}

fn sweep(dir: &Path, model: &ContactLaw, n: usize, pert: Perturbation, res: &mut Case1) {
    let c = normal_sweep(*model, n);
    let _ = writeln!(res.markdown, "### {} ({})\n", c.name, model.family());
    let _ = writeln!(res.markdown, "| code | δ (m) | Fn (N) | rel err Fn | rel err kn | rel err ks (reported) | rel err ks (from Ft) |\n|---|---|---|---|---|---|---|");
    for v in &VARIANTS {
        let t = match run_variant_sweep(dir, v, &c, pert) {
            Ok(t) => t,
            Err(e) => {
                res.errors.push(format!("{} / {}: {e}", c.name, v.code));
                continue;
            }
        };
        res.wall.push((format!("{} {}", c.name, v.code), t.wall_seconds));
        if t.samples.len() != c.deltas.len() {
            res.errors.push(format!("{} / {}: {} samples for {} pairs", c.name, v.code, t.samples.len(), c.deltas.len()));
            continue;
        }
        let (mut fn_c, mut fn_r, mut kn_c, mut kn_r, mut ks_c, mut ks_r, mut kst_c) = (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
        for (i, s) in t.samples.iter().enumerate() {
            let cf = match closed_form(model, c.r1, c.r2, s.delta) {
                Ok(cf) => cf,
                Err(e) => {
                    res.errors.push(format!("{} / {}: {e}", c.name, v.code));
                    return;
                }
            };
            fn_c.push(s.fn_);
            fn_r.push(cf.fn_);
            ks_r.push(cf.ks);
            kst_c.push(s.ft / (c.omega(i) * c.dt * v.def.arm(c.r2, s.delta)));
            if let Some(kn) = s.kn {
                kn_c.push(kn);
                kn_r.push(cf.kn);
            }
            if let Some(ks) = s.ks {
                ks_c.push(ks);
            }
            let e = |a: f64, b: f64| if b != 0.0 { format!("{:.2e}", ((a - b) / b).abs()) } else { "-".into() };
            let kn_s = s.kn.map_or("-".into(), |k| e(k, cf.kn));
            let ks_s = s.ks.map_or("-".into(), |k| e(k, cf.ks));
            let _ = writeln!(res.markdown, "| {} | {:.4e} | {:.6e} | {} | {kn_s} | {ks_s} | {} |", v.code, s.delta, s.fn_, e(s.fn_, cf.fn_), e(*kst_c.last().unwrap(), cf.ks));
        }
        res.checks.push(check(&c.name, v.code, "Fn(δ) max rel err", max_rel_each(&fn_c, &fn_r), CLOSED_FORM_REL, CF_REASON));
        res.checks.push(check(&c.name, v.code, "ks from Ft = ks·ω·dt·arm, max rel err", max_rel_each(&kst_c, &ks_r), CLOSED_FORM_REL, CF_REASON));
        if !kn_c.is_empty() {
            res.checks.push(check(&c.name, v.code, "kn reported, max rel err", max_rel_each(&kn_c, &kn_r), CLOSED_FORM_REL, CF_REASON));
        }
        if !ks_c.is_empty() {
            res.checks.push(check(&c.name, v.code, "ks reported, max rel err", max_rel_each(&ks_c, &ks_r), CLOSED_FORM_REL, CF_REASON));
        }
    }
    res.markdown.push('\n');
}

fn path(dir: &Path, model: &ContactLaw, steps: usize, pert: Perturbation, res: &mut Case1) {
    let c = tangential_path(*model, steps);
    let omegas: Vec<f64> = c.stages.iter().flat_map(|s| std::iter::repeat(s.omega2).take(s.steps)).collect();
    let _ = writeln!(res.markdown, "### {} ({})\n", c.name, model.family());
    let mut table = String::from("| code | documented rule | rel err Ft (own rule) | rel err Fn |");
    for d in &ALL_DEFS {
        let _ = write!(table, " vs {} |", d.label());
    }
    table.push_str("\n|---|---|---|---|");
    table.push_str(&"---|".repeat(ALL_DEFS.len()));
    table.push('\n');
    let mut series_data: Vec<(String, Vec<f64>)> = Vec::new();
    let mut csv = String::from("code,step,delta,fn,ft,ft_reference\n");
    for v in &VARIANTS {
        let t = match run_variant_path(dir, v, &c, pert) {
            Ok(t) => t,
            Err(e) => {
                res.errors.push(format!("{} / {}: {e}", c.name, v.code));
                continue;
            }
        };
        res.wall.push((format!("{} {}", c.name, v.code), t.wall_seconds));
        if t.samples.len() != omegas.len() {
            res.errors.push(format!("{} / {}: {} samples for {} steps", c.name, v.code, t.samples.len(), omegas.len()));
            continue;
        }
        let deltas: Vec<f64> = t.samples.iter().map(|s| s.delta).collect();
        let ft: Vec<f64> = t.samples.iter().map(|s| s.ft).collect();
        let fnc: Vec<f64> = t.samples.iter().map(|s| s.fn_).collect();
        let fnr: Result<Vec<f64>> = deltas.iter().map(|&d| closed_form(model, c.r1, c.r2, d).map(|x| x.fn_)).collect();
        let own = replay_tangential(model, c.r1, c.r2, c.mu, c.dt, v.def, &deltas, &omegas);
        let (fnr, own) = match (fnr, own) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), _) | (_, Err(e)) => {
                res.errors.push(format!("{} / {}: {e}", c.name, v.code));
                continue;
            }
        };
        let e_own = max_rel_peak(&ft, &own);
        let e_fn = max_rel_peak(&fnc, &fnr);
        res.checks.push(check(&c.name, v.code, &format!("Ft path vs {}", v.def.label()), e_own, PATH_REL, PATH_REASON));
        res.checks.push(check(&c.name, v.code, "Fn(δ) along path, max err / peak", e_fn, CLOSED_FORM_REL, CF_REASON));
        let _ = write!(table, "| {} | {} | {:.2e} | {:.2e} |", v.code, v.def.label(), e_own, e_fn);
        for d in &ALL_DEFS {
            match replay_tangential(model, c.r1, c.r2, c.mu, c.dt, *d, &deltas, &omegas) {
                Ok(r) => {
                    let m = max_rel_peak(&ft, &r);
                    let _ = write!(table, " {m:.2e} |");
                    res.differences.push(Difference { case: c.name.clone(), code: v.code.into(), definition: d.label(), max_rel: m });
                }
                Err(_) => table.push_str(" - |"),
            }
        }
        table.push('\n');
        for (k, s) in t.samples.iter().enumerate() {
            let _ = writeln!(csv, "{},{},{:e},{:e},{:e},{:e}", v.code, k + 1, s.delta, s.fn_, s.ft, own[k]);
        }
        series_data.push((v.code.to_string(), ft));
    }
    res.markdown.push_str(&table);
    let _ = writeln!(res.markdown, "\nEach row: the code's tangential force against the replay of every rule on the code's own overlaps (max |ΔFt| / peak). Trace: `{}.csv`; plot: `{}.svg`.\n\n![{}]({}.svg)\n", c.name, c.name, c.name, c.name);
    let _ = std::fs::write(dir.join(format!("{}.csv", c.name)), csv);
    let series: Vec<(&str, Vec<(f64, f64)>)> = series_data
        .iter()
        .map(|(label, ft)| (&label[..], ft.iter().enumerate().map(|(k, &f)| ((k + 1) as f64, f)).collect()))
        .collect();
    let svg = line_chart(&format!("{}: tangential force on sphere 2", c.name), "step", "Ft (N)", &series);
    let _ = std::fs::write(dir.join(format!("{}.svg", c.name)), svg);
}
