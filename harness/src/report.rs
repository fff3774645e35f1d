//! The cross-check report: `report.md`, `checks.csv` and `differences.csv` (the cases write
//! their own traces and SVG overlays beside them).

use crate::error::{Error, Result};
use crate::compare::{Check, Difference};
use std::fmt::Write as _;
use std::path::Path;

/// Writes `report.md`, `checks.csv` and `differences.csv` into `out`: the header, the errors,
/// every check, the cases' sections (`body`) and the wall times.
pub fn write(out: &Path, quick: bool, checks: &[Check], diffs: &[Difference], errors: &[String], body: &str, wall: &[(String, f64)], pert: crate::perturb::Perturbation) -> Result<()> {
    let mut md = String::new();
    let n_fail = checks.iter().filter(|c| !c.pass()).count();
    let _ = writeln!(md, "# curvdem cross-check against YADE and LIGGGHTS\n");
    if pert != crate::perturb::Perturbation::None {
        let _ = writeln!(md, "**Perturbed curvdem** (`{}`: {}): a deliberately wrong variant of the perturbation study (`perturbation.md`).\n", pert.name(), pert.description());
    }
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
        std::fs::write(out.join(name), text).map_err(|e| Error::io(&out.join(name), e))?;
    }
    Ok(())
}
