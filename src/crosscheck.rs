//! `curvdem crosscheck [--quick] --out DIR`: runs the cross-code regression suite against YADE
//! and LIGGGHTS (crate `curvdem-harness`) and writes its report under DIR. With
//! `--perturb VARIANT|all`: the perturbation study (`curvdem_harness::perturb`), its table in
//! DIR/perturbation.md and .csv.

use std::path::Path;

use crate::cli::error::{Error, Result};

/// Runs the suite; `Ok(())` when every quantity passes, otherwise an error listing every
/// failing quantity (and every missing program or failed run).
pub fn run(out: &Path, quick: bool, only: &[String]) -> Result<()> {
    let o = curvdem_harness::cases::run_selected(out, quick, only)?;
    eprintln!("crosscheck: {} checks, report in {}", o.n_checks, out.join("report.md").display());
    if o.failures.is_empty() {
        Ok(())
    } else {
        Err(Error::Failing { failures: o.failures })
    }
}

/// The perturbation study: `variants` (`all`, a name or a comma-separated list) on the selected
/// cases; `Ok(())` when the unperturbed run passes and every variant is caught by a check,
/// otherwise an error naming the uncaught variants and the unperturbed failures.
pub fn perturb(out: &Path, quick: bool, only: &[String], variants: &str) -> Result<()> {
    let v = curvdem_harness::perturb::Perturbation::parse_list(variants)?;
    let s = curvdem_harness::cases::perturbation_study(out, quick, only, &v)?;
    eprintln!("crosscheck: perturbation table in {}", out.join("perturbation.md").display());
    let mut failures: Vec<String> = s.baseline_failures.iter().map(|f| format!("unperturbed: {f}")).collect();
    failures.extend(s.uncaught().iter().map(|v| format!("variant {} ({}) caught by no check", v.name(), v.description())));
    if failures.is_empty() {
        Ok(())
    } else {
        Err(Error::Failing { failures })
    }
}
