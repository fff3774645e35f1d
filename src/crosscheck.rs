//! `curvdem crosscheck [--quick] --out DIR`: runs the cross-code regression suite against YADE
//! and LIGGGHTS (crate `curvdem-harness`) and writes its report under DIR.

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
