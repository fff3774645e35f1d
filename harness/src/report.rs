//! The cross-check report: `report.md`, `checks.csv`, `differences.csv` and the per-case
//! traces and SVG overlays under one output directory.

use crate::case::ContactModel;
use crate::compare::{Check, Difference};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use std::fmt::Write as _;
use std::path::Path;

/// The outcome of a cross-check run.
pub struct Outcome {
    /// Every failing quantity, one line each, and every error (missing program, failed run).
    pub failures: Vec<String>,
    /// Number of checks made.
    pub n_checks: usize,
}

/// Runs all implemented cases into `out` and writes the report. `quick` is the CI variant.
pub fn run_all(out: &Path, quick: bool) -> Result<Outcome, String> {
    run_selected(out, quick, &[])
}

/// The case groups, by the name `--case` takes.
pub const CASES: [&str; 4] = ["two-sphere", "impact", "cost", "packing"];

/// Runs the case groups named in `only` (all when empty) into `out` and writes the report.
pub fn run_selected(out: &Path, quick: bool, only: &[String]) -> Result<Outcome, String> {
    run_selected_with(out, quick, only, None)
}

/// As [`run_selected`], with the generator of case 3's initial states (curvdem's lab, which
/// only the `curvdem` binary can supply); without it case 3 reports an error.
pub fn run_selected_with(out: &Path, quick: bool, only: &[String], generator: Option<crate::packing::Generator>) -> Result<Outcome, String> {
    for o in only {
        if !CASES.contains(&o.as_str()) {
            return Err(format!("unknown case `{o}`; known: {}", CASES.join(", ")));
        }
    }
    let want = |c: &str| only.is_empty() || only.iter().any(|o| o == c);
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut errors = Vec::new();
    for p in ["yade", "liggghts"] {
        if let Err(e) = crate::run::require(p) {
            errors.push(e);
        }
    }
    let models = [ContactModel::Hm(ElasticMaterial::QUARTZ), ContactModel::Ls(LinearSpring::LS1)];
    // Progress on stderr: one line when a case starts and one when it ends (the external
    // runs print their own, `run::run_logged`).
    let selected: Vec<&str> = ["two-sphere", "impact", "cost", "packing"].into_iter().filter(|c| want(c)).collect();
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
    let c1 = if want("two-sphere") { crate::two_sphere::run(out, &models, quick) } else { Default::default() };
    done("two-sphere", t, c1.checks.len(), c1.errors.len());
    errors.extend(c1.errors.iter().cloned());
    let t = case("impact");
    let c2 = if want("impact") { crate::impact::run(out, quick) } else { Default::default() };
    done("impact", t, c2.checks.len(), c2.errors.len());
    errors.extend(c2.errors.iter().cloned());
    let t = case("cost");
    let c4 = if want("cost") { crate::cost::run(out, quick) } else { Default::default() };
    done("cost", t, c4.checks.len(), c4.errors.len());
    errors.extend(c4.errors.iter().cloned());
    let t = case("packing");
    let c3 = if want("packing") { crate::packing::run(out, quick, generator) } else { Default::default() };
    done("packing", t, c3.checks.len(), c3.errors.len());
    errors.extend(c3.errors.iter().cloned());
    let checks: Vec<Check> = c1.checks.iter().chain(&c2.checks).chain(&c3.checks).chain(&c4.checks).cloned().collect();
    let diffs: Vec<Difference> = c1.differences.iter().chain(&c2.differences).cloned().collect();
    let wall: Vec<(String, f64)> = c1.wall.iter().chain(&c2.wall).chain(&c3.wall).cloned().collect();
    let body = format!("{}{}{}{}", c1.markdown, c2.markdown, c3.markdown, c4.markdown);
    write(out, quick, &checks, &diffs, &errors, &body, &wall)?;
    let mut failures = errors;
    failures.extend(checks.iter().filter(|c| !c.pass()).map(Check::failure_line));
    Ok(Outcome { failures, n_checks: checks.len() })
}

fn write(out: &Path, quick: bool, checks: &[Check], diffs: &[Difference], errors: &[String], body: &str, wall: &[(String, f64)]) -> Result<(), String> {
    let mut md = String::new();
    let n_fail = checks.iter().filter(|c| !c.pass()).count();
    let _ = writeln!(md, "# curvdem cross-check against YADE and LIGGGHTS\n");
    let _ = writeln!(md, "Mode: {}. Checks: {}, failing: {}, errors: {}. Definitions: `reference/crosscheck/DEFINITIONS.md`.\n", if quick { "quick" } else { "full" }, checks.len(), n_fail, errors.len());
    if !errors.is_empty() {
        let _ = writeln!(md, "## Errors\n");
        for e in errors {
            let _ = writeln!(md, "- {}", e.replace('\n', " "));
        }
        md.push('\n');
    }
    let _ = writeln!(md, "## Checks\n\n| case | code | quantity | value | tol | pass | reason |\n|---|---|---|---|---|---|---|");
    let mut csv = String::from("case,code,quantity,value,tol,pass,reason\n");
    for c in checks {
        let _ = writeln!(md, "| {} | {} | {} | {:.3e} | {:.0e} | {} | {} |", c.case, c.code, c.quantity, c.value, c.tol, if c.pass() { "yes" } else { "**NO**" }, c.reason);
        let _ = writeln!(csv, "{},{},\"{}\",{:e},{:e},{},\"{}\"", c.case, c.code, c.quantity, c.value, c.tol, c.pass(), c.reason);
    }
    md.push('\n');
    md.push_str(body);
    let _ = writeln!(md, "## Wall time of the external runs\n\n| run | s |\n|---|---|");
    for (k, s) in wall {
        let _ = writeln!(md, "| {k} | {s:.2} |");
    }
    let mut dcsv = String::from("case,code,definition,max_rel\n");
    for d in diffs {
        let _ = writeln!(dcsv, "{},{},\"{}\",{:e}", d.case, d.code, d.definition, d.max_rel);
    }
    for (name, text) in [("report.md", md), ("checks.csv", csv), ("differences.csv", dcsv)] {
        std::fs::write(out.join(name), text).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(())
}
