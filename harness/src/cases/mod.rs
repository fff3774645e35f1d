//! The cases of the cross-check, one module each, and the suite that runs them.
//!
//! Each case is a folder: `spec.rs` describes it (inputs, tolerances, its reference), one file
//! per code runs it there (`yade.rs`, `liggghts.rs`, `curvdem.rs`: deck, run, parse) and
//! `mod.rs` runs the codes, compares and writes the case's report section. Dependencies run
//! one way: `mod.rs` → the code files → `spec.rs` → `crate::codes` and the shared modules.

pub mod cost;
pub mod impact;
pub mod packing;
pub mod rolling;
pub mod two_sphere;

use crate::error::{Error, Result};
use crate::compare::{Check, Difference};
use curvdem_kernels::phys::LinearSpring;
use std::path::Path;
use curvdem_kernels::law::ContactLaw;

/// The outcome of a cross-check run.
pub struct Outcome {
    /// Every failing quantity, one line each, and every error (missing program, failed run).
    pub failures: Vec<String>,
    /// Number of checks made.
    pub n_checks: usize,
}

/// Runs all implemented cases into `out` and writes the report. `quick` is the CI variant.
pub fn run_all(out: &Path, quick: bool) -> Result<Outcome> {
    run_selected(out, quick, &[])
}

/// The case groups, by the name `--case` takes.
pub const CASES: [&str; 5] = ["two-sphere", "impact", "rolling", "cost", "packing"];

/// Runs the case groups named in `only` (all when empty) into `out` and writes the report.
pub fn run_selected(out: &Path, quick: bool, only: &[String]) -> Result<Outcome> {
    for o in only {
        if !CASES.contains(&o.as_str()) {
            return Err(Error::UnknownCase { case: o.clone(), known: &CASES });
        }
    }
    let want = |c: &str| only.is_empty() || only.iter().any(|o| o == c);
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut errors = Vec::new();
    for require in [crate::codes::yade::require, crate::codes::liggghts::require] {
        if let Err(e) = require() {
            errors.push(e.to_string());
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
    let c1 = if want("two-sphere") { two_sphere::run(out, &models, quick) } else { Default::default() };
    done("two-sphere", t, c1.checks.len(), c1.errors.len());
    errors.extend(c1.errors.iter().cloned());
    let t = case("impact");
    let c2 = if want("impact") { impact::run(out, quick) } else { Default::default() };
    done("impact", t, c2.checks.len(), c2.errors.len());
    errors.extend(c2.errors.iter().cloned());
    let t = case("rolling");
    let c5 = if want("rolling") { rolling::run(out, quick) } else { Default::default() };
    done("rolling", t, c5.checks.len(), c5.errors.len());
    errors.extend(c5.errors.iter().cloned());
    let t = case("cost");
    let c4 = if want("cost") { cost::run(out, quick) } else { Default::default() };
    done("cost", t, c4.checks.len(), c4.errors.len());
    errors.extend(c4.errors.iter().cloned());
    let t = case("packing");
    let c3 = if want("packing") { packing::run(out, quick) } else { Default::default() };
    done("packing", t, c3.checks.len(), c3.errors.len());
    errors.extend(c3.errors.iter().cloned());
    let checks: Vec<Check> = c1.checks.iter().chain(&c2.checks).chain(&c5.checks).chain(&c3.checks).chain(&c4.checks).cloned().collect();
    let diffs: Vec<Difference> = c1.differences.iter().chain(&c2.differences).chain(&c5.differences).cloned().collect();
    let wall: Vec<(String, f64)> = c1.wall.iter().chain(&c2.wall).chain(&c5.wall).chain(&c3.wall).cloned().collect();
    let body = format!("{}{}{}{}{}", c1.markdown, c2.markdown, c5.markdown, c3.markdown, c4.markdown);
    crate::report::write(out, quick, &checks, &diffs, &errors, &body, &wall)?;
    let mut failures = errors;
    failures.extend(checks.iter().filter(|c| !c.pass()).map(Check::failure_line));
    Ok(Outcome { failures, n_checks: checks.len() })
}
