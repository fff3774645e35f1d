//! Case 5: rolling resistance (EPSD2). A sphere on a flat Hertz–Mindlin floor in LIGGGHTS
//! (`rolling_friction epsd2`) and curvdem (`RollingResistance::Epsd2`): the deceleration of a
//! sphere rolling at the plastic cap, an incline that holds and one that rolls, and the period
//! of the elastic rolling spring, each code against the closed forms of [`spec`] (with its own
//! lever arm of the wall force); the two codes' measures are reported side by side.
//!
//! [`spec`] describes the runs and their closed forms; [`liggghts`] and [`curvdem`] run one in
//! each code; this module compares and writes the case's report section.

pub mod curvdem;
pub mod liggghts;
pub mod spec;

use crate::compare::{Check, Difference};
use spec::*;
use std::fmt::Write as _;
use std::path::Path;
use crate::perturb::Perturbation;

/// Results of case 5.
#[derive(Default)]
pub struct Case5 {
    /// Checked quantities.
    pub checks: Vec<Check>,
    /// The two codes' measures against each other.
    pub differences: Vec<Difference>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall time per run, s.
    pub wall: Vec<(String, f64)>,
}

const ACCELERATION_REASON: &str = "fit over thousands of steps of the undamped springs' oscillation about the mean motion (rolling::ACCELERATION_REL)";
const PERIOD_REASON: &str = "leapfrog's period of the rolling spring; kt modulated by the normal oscillation (rolling::PERIOD_REL)";
const HOLD_REASON: &str = "creep within the elastic angles of the rolling and tangential springs (closed form)";

/// Runs case 5 into `dir` (the quick suite runs it whole: a few seconds); curvdem's inputs are
/// read through `pert` (the perturbation study).
pub fn run(dir: &Path, _quick: bool, pert: Perturbation) -> Case5 {
    let mut res = Case5::default();
    let _ = writeln!(res.markdown, "## Case 5: rolling resistance (EPSD2)\n");
    let _ = writeln!(res.markdown, "A sphere (E = {YOUNG:e} Pa, ν = {POISSON}, R = {RADIUS} m) on a floor of the same material, μ = {FRICTION}, μr = {MU_R}, dt = {DT:e} s, no damping. Closed forms with the code's lever arm R − kδ0 (curvdem k = 1, LIGGGHTS k = 1/2).\n");
    let _ = writeln!(res.markdown, "| run | code | quantity | closed form | measured | rel err | tol | pass |\n|---|---|---|---|---|---|---|---|");
    for r in runs() {
        let mut measured = Vec::new();
        for code in ["liggghts", "curvdem"] {
            let stem = format!("rolling_{}_{code}", r.name);
            let got = match code {
                "liggghts" => liggghts::run(dir, &r, &stem),
                _ => curvdem::run(&r, pert),
            };
            let (secs, samples) = match got {
                Ok(x) => x,
                Err(e) => {
                    res.errors.push(format!("{stem}: {e}"));
                    continue;
                }
            };
            res.wall.push((stem.clone(), secs));
            let m = match measure(&r, code, &samples) {
                Ok(m) => m,
                Err(e) => {
                    res.errors.push(format!("{stem}: {e}"));
                    continue;
                }
            };
            let th = r.theory(code);
            let (quantity, value, tol, reason) = match r.kind {
                Kind::Floor => ("deceleration, m/s²", ((m - th) / th).abs(), ACCELERATION_REL, ACCELERATION_REASON),
                Kind::Incline if r.holds(code) => ("creep |y| max over the elastic bound", m / th, 1.0, HOLD_REASON),
                Kind::Incline => ("acceleration down the slope, m/s²", ((m - th) / th).abs(), ACCELERATION_REL, ACCELERATION_REASON),
                Kind::Elastic => ("period of the rolling spring, s", ((m - th) / th).abs(), PERIOD_REL, PERIOD_REASON),
            };
            let chk = Check { case: format!("rolling_{}", r.name), code: code.into(), quantity: quantity.into(), value, tol, reason };
            let _ = writeln!(res.markdown, "| {} | {code} | {quantity} | {th:.8e} | {m:.8e} | {value:.2e} | {tol:.1e} | {} |", r.name, if chk.pass() { "yes" } else { "**NO**" });
            res.checks.push(chk);
            measured.push(m);
        }
        if let [l, c] = measured[..] {
            res.differences.push(Difference { case: format!("rolling_{}", r.name), code: "curvdem vs liggghts".into(), definition: "the run's measure".into(), max_rel: (c - l).abs() / l.abs() });
        }
    }
    res.markdown.push('\n');
    res
}
