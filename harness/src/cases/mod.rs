//! The cases of the cross-check, one module each, and the suite that runs them.
//!
//! Each case is a folder: `spec.rs` describes it (inputs, tolerances, its reference), one file
//! per code runs it there (`yade.rs`, `liggghts.rs`, `curvdem.rs`: deck, run, parse) and
//! `mod.rs` runs the codes, compares and writes the case's report section. Dependencies run
//! one way: `mod.rs` → the code files → `spec.rs` → `crate::codes` and the shared modules.

pub mod cost;
pub mod curved;
pub mod impact;
pub mod packing;
pub mod rolling;
pub mod two_sphere;

use crate::error::{Error, Result};
use crate::compare::{Check, Difference};
use curvdem_kernels::phys::LinearSpring;
use std::path::Path;
use curvdem_kernels::law::ContactLaw;
use crate::perturb::{Perturbation, RunRecord, Study};

/// The outcome of a cross-check run.
pub struct Outcome {
    /// Every failing quantity, one line each, and every error (missing program, failed run).
    pub failures: Vec<String>,
    /// Number of checks made.
    pub n_checks: usize,
    /// Every check and error with its case group (a name of [`CASES`]; `""` for a missing
    /// program).
    pub record: RunRecord,
}

/// Runs all implemented cases into `out` and writes the report. `quick` is the CI variant.
pub fn run_all(out: &Path, quick: bool) -> Result<Outcome> {
    run_selected(out, quick, &[])
}

/// The case groups, by the name `--case` takes.
pub const CASES: [&str; 6] = ["two-sphere", "impact", "rolling", "curved", "cost", "packing"];

/// Runs the case groups named in `only` (all when empty) into `out` and writes the report.
pub fn run_selected(out: &Path, quick: bool, only: &[String]) -> Result<Outcome> {
    run_selected_with(out, out, quick, only, Perturbation::None)
}

/// As [`run_selected`], with curvdem's inputs read through `pert` (the perturbation study,
/// [`crate::perturb`]); the cases write their files into `out`, the report goes to `report_dir`.
pub fn run_selected_with(out: &Path, report_dir: &Path, quick: bool, only: &[String], pert: Perturbation) -> Result<Outcome> {
    for o in only {
        if !CASES.contains(&o.as_str()) {
            return Err(Error::UnknownCase { case: o.clone(), known: &CASES });
        }
    }
    let want = |c: &str| only.is_empty() || only.iter().any(|o| o == c);
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    std::fs::create_dir_all(report_dir).map_err(|e| Error::io(report_dir, e))?;
    let mut errors: Vec<(&'static str, String)> = Vec::new();
    for require in [crate::codes::yade::require, crate::codes::liggghts::require] {
        if let Err(e) = require() {
            errors.push(("", e.to_string()));
        }
    }
    let models = [ContactLaw::HM_QUARTZ, ContactLaw::LinearSpring(LinearSpring::LS1)];
    // Progress on stderr: one line when a case starts and one when it ends (the external
    // runs print their own, `run::run_logged`).
    let selected: Vec<&str> = CASES.into_iter().filter(|c| want(c)).collect();
    let t_all = std::time::Instant::now();
    let mut k = 0;
    let mut case = |name: &str| -> Option<std::time::Instant> {
        if !want(name) { return None; }
        k += 1;
        eprintln!("crosscheck: case {k}/{} {name} ({:.0} s so far) ...", selected.len(), t_all.elapsed().as_secs_f64());
        Some(std::time::Instant::now())
    };
    let done = |name: &str, t: Option<std::time::Instant>, n: usize, e: usize| {
        if let Some(t) = t { eprintln!("crosscheck: case {name} done in {:.1} s: {n} checks, {e} errors", t.elapsed().as_secs_f64()); }
    };
    let t = case("two-sphere");
    let c1 = if want("two-sphere") { two_sphere::run(out, &models, quick, pert) } else { Default::default() };
    done("two-sphere", t, c1.checks.len(), c1.errors.len());
    errors.extend(c1.errors.iter().map(|e| ("two-sphere", e.clone())));
    let t = case("impact");
    let c2 = if want("impact") { impact::run(out, quick, pert) } else { Default::default() };
    done("impact", t, c2.checks.len(), c2.errors.len());
    errors.extend(c2.errors.iter().map(|e| ("impact", e.clone())));
    let t = case("rolling");
    let c5 = if want("rolling") { rolling::run(out, quick, pert) } else { Default::default() };
    done("rolling", t, c5.checks.len(), c5.errors.len());
    errors.extend(c5.errors.iter().map(|e| ("rolling", e.clone())));
    let t = case("curved");
    let c6 = if want("curved") { curved::run(out, quick, pert) } else { Default::default() };
    done("curved", t, c6.checks.len(), c6.errors.len());
    errors.extend(c6.errors.iter().map(|e| ("curved", e.clone())));
    let t = case("cost");
    let c4 = if want("cost") { cost::run(out, quick, pert) } else { Default::default() };
    done("cost", t, c4.checks.len(), c4.errors.len());
    errors.extend(c4.errors.iter().map(|e| ("cost", e.clone())));
    let t = case("packing");
    let c3 = if want("packing") { packing::run(out, quick, pert) } else { Default::default() };
    done("packing", t, c3.checks.len(), c3.errors.len());
    errors.extend(c3.errors.iter().map(|e| ("packing", e.clone())));
    let tagged: Vec<(&'static str, Check)> = [("two-sphere", &c1.checks), ("impact", &c2.checks), ("rolling", &c5.checks), ("curved", &c6.checks), ("packing", &c3.checks), ("cost", &c4.checks)]
        .into_iter()
        .flat_map(|(g, cs)| cs.iter().map(move |c| (g, c.clone())))
        .collect();
    let checks: Vec<Check> = tagged.iter().map(|(_, c)| c.clone()).collect();
    let diffs: Vec<Difference> = c1.differences.iter().chain(&c2.differences).chain(&c5.differences).cloned().collect();
    let wall: Vec<(String, f64)> = c1.wall.iter().chain(&c2.wall).chain(&c5.wall).chain(&c6.wall).chain(&c3.wall).cloned().collect();
    let body = format!("{}{}{}{}{}{}", c1.markdown, c2.markdown, c5.markdown, c6.markdown, c3.markdown, c4.markdown);
    let error_lines: Vec<String> = errors.iter().map(|(_, e)| e.clone()).collect();
    crate::report::write(report_dir, quick, &checks, &diffs, &error_lines, &body, &wall, pert)?;
    let mut failures = error_lines;
    failures.extend(checks.iter().filter(|c| !c.pass()).map(Check::failure_line));
    Ok(Outcome { failures, n_checks: checks.len(), record: RunRecord { checks: tagged, errors } })
}

/// The perturbation study ([`crate::perturb`]) into `out`: each variant (its report under
/// `out/perturb-<name>/`), then the unperturbed suite (its report in `out`, as
/// `curvdem crosscheck` writes it), YADE and LIGGGHTS run once (an identical deck is not run
/// again, [`crate::run::set_reuse_identical_runs`]); writes `out/perturbation.md` and `.csv`.
pub fn perturbation_study(out: &Path, quick: bool, only: &[String], variants: &[Perturbation]) -> Result<Study> {
    crate::run::set_reuse_identical_runs(true);
    let groups: Vec<&'static str> = CASES.into_iter().filter(|c| only.is_empty() || only.iter().any(|o| o == c)).collect();
    let mut runs = Vec::new();
    for &v in variants {
        eprintln!("crosscheck: perturbation {} ({}) ...", v.name(), v.description());
        match run_selected_with(out, &out.join(format!("perturb-{}", v.name())), quick, only, v) {
            Ok(o) => runs.push((v, o.record)),
            Err(e) => {
                crate::run::set_reuse_identical_runs(false);
                return Err(e);
            }
        }
    }
    eprintln!("crosscheck: unperturbed run ...");
    let base = run_selected_with(out, out, quick, only, Perturbation::None);
    crate::run::set_reuse_identical_runs(false);
    let base = base?;
    let rows = runs.iter().map(|(v, r)| (*v, crate::perturb::compare(&groups, &base.record, r))).collect();
    let s = Study { baseline_failures: base.failures, rows };
    crate::perturb::write_table(out, quick, &groups, &s)?;
    Ok(s)
}
