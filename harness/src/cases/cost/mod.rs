//! Case 4: cost. The same dense FCC packing stepped a fixed number of steps in YADE, LIGGGHTS
//! and curvdem, one core each, one after the other in one run; reported: ns per particle-step
//! and per contact-step, and the ratios to curvdem; checked: the packing stays dense.
//!
//! [`spec`] describes the lattice; [`yade`], [`liggghts`] and [`curvdem`] time it in each
//! code; this module runs them and writes the case's report section.

pub mod curvdem;
pub mod liggghts;
pub mod spec;
pub mod yade;

use crate::compare::Check;
use spec::{fcc, fcc_pairs, CONTACT_LOSS_REL, D, OVERLAP};
use std::fmt::Write as _;
use std::path::Path;
use crate::perturb::Perturbation;

/// Results of case 4.
#[derive(Default)]
pub struct Case4 {
    /// Checks (contact counts equal the lattice's pair count).
    pub checks: Vec<Check>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
}

const COUNT_REASON: &str = "packing stays dense: contacts at the end within 1 % of the lattice's pairs (cost::CONTACT_LOSS_REL)";

/// Runs case 4 into `dir`; curvdem's inputs are read through `pert` (the perturbation study).
pub fn run(dir: &Path, quick: bool, pert: Perturbation) -> Case4 {
    let mut res = Case4::default();
    let p = fcc(6, 6, 7);
    let pairs = fcc_pairs(&p);
    let steps = if quick { 500 } else { 3000 };
    // a quarter of the Rayleigh-type critical step of the curvdem loop
    let dt = match curvdem::time_step() {
        Ok(dt) => dt,
        Err(e) => {
            res.errors.push(format!("cost: {e}"));
            return res;
        }
    };
    let _ = writeln!(res.markdown, "## Case 4: cost\n\nFCC lattice of {} spheres (d = {D} m, neighbours overlapping by {OVERLAP} d; {pairs} contacts), Hertz–Mindlin quartz, dt = {dt:.3e} s, {steps} timed steps after 10 warm-up steps, one core each, run one after the other.\n", p.len());
    let _ = writeln!(res.markdown, "| code | particles | contacts | s | ns/particle-step | ns/contact-step | ratio to curvdem |\n|---|---|---|---|---|---|---|");
    let mut costs = Vec::new();
    for code in ["curvdem", "yade", "liggghts"] {
        let r = match code {
            "curvdem" => curvdem::run(&p, dt, steps, pert),
            "yade" => yade::run(dir, &p, dt, steps),
            _ => liggghts::run(dir, &p, dt, steps),
        };
        match r {
            Ok(c) => {
                res.checks.push(Check { case: "cost_fcc".into(), code: code.into(), quantity: "|contacts at end − lattice pairs| / lattice pairs".into(), value: (c.contacts as f64 - pairs as f64).abs() / pairs as f64, tol: CONTACT_LOSS_REL, reason: COUNT_REASON });
                costs.push(c);
            }
            Err(e) => res.errors.push(format!("cost / {code}: {e}")),
        }
    }
    let base = costs.iter().find(|c| c.code == "curvdem").map(|c| c.ns_particle_step());
    for c in &costs {
        let ratio = base.map_or("-".to_string(), |b| format!("{:.2}", c.ns_particle_step() / b));
        let _ = writeln!(res.markdown, "| {} | {} | {} | {:.3} | {:.1} | {:.1} | {ratio} |", c.code, c.particles, c.contacts, c.seconds, c.ns_particle_step(), c.ns_contact_step());
    }
    res.markdown.push('\n');
    res
}
