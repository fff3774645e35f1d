//! Case 2: normal impacts (Chung & Ooi 2011, tests 1 and 2): elastic sphere–sphere and
//! sphere–wall impacts in YADE, LIGGGHTS and curvdem (its Hertz–Mindlin walls for the
//! sphere–wall impacts) against Hertz theory — maximum force, maximum
//! overlap, contact duration and restitution; then damped (test 3) and oblique (test 4)
//! impacts.
//!
//! [`spec`] describes the impacts and their theory; [`yade`], [`liggghts`] and [`curvdem`]
//! run one impact in each code; this module runs them at `dt` and `dt/2`, compares and writes
//! the case's report section.

pub mod curvdem;
pub mod liggghts;
pub mod spec;
pub mod yade;

use crate::error::Result;
use crate::compare::{Check, Difference};
use crate::svg::line_chart;
use spec::*;
use std::fmt::Write as _;
use std::path::Path;
use crate::perturb::Perturbation;

fn run_code(dir: &Path, c: &ImpactCase, code: &str, dt: f64, tag: &str, pert: Perturbation) -> Result<(Measured, f64)> {
    run_code_curve(dir, c, code, dt, tag, pert).map(|(m, s, _)| (m, s))
}

/// Runs `code` on case `c` at `dt` and at `dt / 2` (the halving check), logging both wall
/// times in `res`; an error of either run goes to `res.errors` and gives `None`.
fn run_at_dt_and_half(dir: &Path, c: &ImpactCase, code: &str, dt: f64, pert: Perturbation, res: &mut Case2) -> Option<(Measured, Measured)> {
    match (run_code(dir, c, code, dt, "dt", pert), run_code(dir, c, code, dt / 2.0, "dt2", pert)) {
        (Ok(a), Ok(b)) => {
            res.wall.push((format!("{} {code} dt", c.name), a.1));
            res.wall.push((format!("{} {code} dt/2", c.name), b.1));
            Some((a.0, b.0))
        }
        (Err(e), _) | (_, Err(e)) => {
            res.errors.push(format!("{} / {code}: {e}", c.name));
            None
        }
    }
}

/// As [`run_code`], also returning the normal force on sphere 0 against time, (s, N).
fn run_code_curve(dir: &Path, c: &ImpactCase, code: &str, dt: f64, tag: &str, pert: Perturbation) -> Result<(Measured, f64, Vec<(f64, f64)>)> {
    let stem = format!("{}_{code}_{tag}", c.name);
    let (secs, samples) = match code {
        "curvdem" => curvdem::run_impact(c, dt, pert)?,
        "liggghts" => liggghts::run(dir, c, dt, &stem)?,
        _ => yade::run(dir, c, dt, code == "yade", &stem)?,
    };
    let curve = samples.iter().enumerate().map(|(k, p)| ((k + 1) as f64 * dt, -p.f0)).collect();
    Ok((measure(c, dt, &samples).map_err(|e| e.context(stem))?, secs, curve))
}

/// Results of case 2.
#[derive(Default)]
pub struct Case2 {
    /// Checked quantities.
    pub checks: Vec<Check>,
    /// Informational differences (YADE's default wall R* = r/2).
    pub differences: Vec<Difference>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall time per run, s.
    pub wall: Vec<(String, f64)>,
}

const DT_REASON: &str = "error at dt/2 within 2× the change from halving dt, plus 1e-11 rounding (impact::HALVING_FACTOR)";

/// Runs case 2 into `dir`; `quick` uses ~100 steps per contact, the full run ~400; curvdem's
/// inputs are read through `pert` (the perturbation study).
pub fn run(dir: &Path, quick: bool, pert: Perturbation) -> Case2 {
    let mut res = Case2::default();
    let per_contact = if quick { 100.0 } else { 400.0 };
    let _ = writeln!(res.markdown, "## Case 2: elastic normal impacts (Chung & Ooi 2011, tests 1–2)\n");
    let _ = writeln!(res.markdown, "dt = tc/{per_contact} and dt/2. Relative errors against Hertz theory at dt / at dt/2. `yade` uses `Ig2_Wall_Sphere_ScGeom(hertzian=True)` (R* = r); `yade-default` the default wall geometry, compared with theory at R* = r/2.\n");
    let _ = writeln!(res.markdown, "| case | code | quantity | theory | err (dt) | err (dt/2) | tol | pass |\n|---|---|---|---|---|---|---|---|");
    let mut overlay: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for c in chung_ooi_cases() {
        let mut codes = vec!["yade", "liggghts"];
        if c.kind == Kind::SphereWall {
            codes.push("yade-default");
        }
        // sphere–wall impacts use curvdem's Hertz–Mindlin walls (R* = r)
        codes.push("curvdem");
        for code in codes {
            let half_r = code == "yade-default";
            let th = c.theory(half_r);
            let dt = th.t_c / per_contact;
            let runs = (run_code(dir, &c, code, dt, "dt", pert), run_code_curve(dir, &c, code, dt / 2.0, "dt2", pert));
            let (m1, m2) = match runs {
                (Ok(a), Ok(b)) => {
                    if c.name == "T1_glass" {
                        overlay.push((code.to_string(), b.2.clone()));
                    }
                    res.wall.push((format!("{} {code} dt", c.name), a.1));
                    res.wall.push((format!("{} {code} dt/2", c.name), b.1));
                    (a.0, b.0)
                }
                (Err(e), _) | (_, Err(e)) => {
                    res.errors.push(format!("{} / {code}: {e}", c.name));
                    continue;
                }
            };
            for (q, t, a, b) in [("Fmax", th.f_max, m1.f_max, m2.f_max), ("δmax", th.delta_max, m1.delta_max, m2.delta_max), ("tc", th.t_c, m1.t_c, m2.t_c), ("e", 1.0, m1.e, m2.e)] {
                let (e1, e2) = (((a - t) / t).abs(), ((b - t) / t).abs());
                let tol = HALVING_FACTOR * ((a - b) / t).abs() + IMPACT_FLOOR_REL;
                let chk = Check { case: c.name.into(), code: code.into(), quantity: format!("{q} rel err at dt/2"), value: e2, tol, reason: DT_REASON };
                let _ = writeln!(res.markdown, "| {} | {code} | {q} | {t:.6e} | {e1:.2e} | {e2:.2e} | {tol:.1e} | {} |", c.name, if chk.pass() { "yes" } else { "**NO**" });
                res.checks.push(chk);
                if code == "yade-default" {
                    let tr = match q { "Fmax" => c.theory(false).f_max, "δmax" => c.theory(false).delta_max, "tc" => c.theory(false).t_c, _ => 1.0 };
                    res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: format!("{q}, Hertz theory with R* = r"), max_rel: ((b - tr) / tr).abs() });
                }
            }
        }
    }
    if let Some(c) = chung_ooi_cases().first() {
        // Hertz theory curve by the reference integration of x'' = −x^{3/2} in physical units
        let th = c.theory(false);
        let (l, t_scale) = (th.delta_max / (1.25f64).powf(0.4), th.delta_max / (1.25f64).powf(0.4) / c.v0);
        let k = th.f_max / th.delta_max.powf(1.5);
        let (mut x, mut v, h) = (0.0f64, 1.0f64, 1e-3);
        let mut pts = Vec::new();
        let t_in = overlay.first().and_then(|(_, p)| p.iter().position(|q| q.1 > 0.0)).map_or(0.0, |i| overlay[0].1[i.saturating_sub(1)].0);
        let mut tau = 0.0;
        while !(x < 0.0 && v < 0.0) {
            pts.push((t_in + tau * t_scale, k * (x.max(0.0) * l).powf(1.5)));
            let acc = |x: f64| -x.max(0.0).powf(1.5);
            let (k1x, k1v) = (v, acc(x));
            let (k2x, k2v) = (v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x));
            let (k3x, k3v) = (v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x));
            let (k4x, k4v) = (v + h * k3v, acc(x + h * k3x));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            tau += h;
        }
        overlay.push(("Hertz theory (contact start aligned)".into(), pts));
    }
    let series: Vec<(&str, Vec<(f64, f64)>)> = overlay.iter().map(|(l, p)| (l.as_str(), p.clone())).collect();
    let _ = std::fs::write(dir.join("impact_T1_glass.svg"), line_chart("Chung & Ooi test 1 (glass): normal force, dt/2", "t (s)", "Fn (N)", &series));
    let _ = writeln!(res.markdown, "\n![impact](impact_T1_glass.svg)\n");
    restitution(dir, quick, per_contact, pert, &mut res);
    oblique(dir, quick, per_contact, pert, &mut res);
    res
}

const SLIDE_REASON: &str = "gross-sliding limit (closed form, measured e; spin with the code's lever arm r − kδ to first order, (δ/r)² model term): error at dt/2 within 2× the halving change, plus 1e-11";

/// Chung & Ooi test 4: oblique impacts. Above the gross-sliding angle (tan θ ≥ 7μ) the codes
/// are checked against [`gross_sliding`]; below it the result depends on the tangential model
/// and the codes are compared with each other.
fn oblique(dir: &Path, quick: bool, per_contact: f64, pert: Perturbation, res: &mut Case2) {
    let angles: &[f64] = if quick { &[10.0, 45.0, 70.0] } else { &[2.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 45.0, 60.0, 70.0, 80.0] };
    let _ = writeln!(res.markdown, "### Oblique impacts (Chung & Ooi test 4)\n");
    let _ = writeln!(res.markdown, "Gross sliding for tan θ ≥ 7μ (θ ≥ {:.1}°): et = 1 − μ(1 + e)/tan θ, ω r = (5/2) μ (1 + e) vn (1 − k c δmax/r) with the code's lever arm r − kδ (YADE k = 1, LIGGGHTS k = 1/2, curvdem k = 1) and c = 0.8176 (`impact::force_weighted_overlap`).\n", (7.0f64 * 0.092).atan().to_degrees());
    let _ = writeln!(res.markdown, "| case | code | et (dt/2) | et theory | ω r (dt/2), m/s | ω r theory | err et | err ω | tol et | tol ω | pass |\n|---|---|---|---|---|---|---|---|---|---|---|");
    let cw = force_weighted_overlap(1e-5);
    let mut svg_pts: Vec<(String, Vec<(f64, f64)>)> = vec![("yade".into(), vec![]), ("liggghts".into(), vec![]), ("curvdem".into(), vec![]), ("gross sliding".into(), vec![])];
    for c in chung_ooi_test4(angles) {
        let vn = c.v0 * c.incidence.cos();
        let vt = c.v0 * c.incidence.sin();
        let dt = c.theory(false).t_c / per_contact;
        let sliding = vt / vn >= 3.5 * c.mu * 2.0;
        let mut ets = Vec::new();
        for (ci, code) in ["yade", "liggghts", "curvdem"].into_iter().enumerate() {
            let Some((m1, m2)) = run_at_dt_and_half(dir, &c, code, dt, pert, res) else { continue };
            let et = m2.vt_out / vt;
            let wr = m2.w_out.abs() * c.radius;
            ets.push(et);
            svg_pts[ci].1.push((c.incidence.to_degrees(), et));
            if sliding {
                let arm = 1.0 - wall_arm_k(code) * cw * c.theory(false).delta_max / c.radius;
                let (vt_th, wr_th) = gross_sliding(vn, vt, c.mu, m2.e);
                let (vt_th1, wr_th1) = gross_sliding(vn, vt, c.mu, m1.e);
                res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: "ω r, gross sliding with lever arm r".into(), max_rel: (wr - wr_th).abs() / wr_th });
                let (wr_th, wr_th1) = (wr_th * arm, wr_th1 * arm);
                let et_th = vt_th / vt;
                let e_et = (et - et_th).abs() / et_th;
                let e_w = (wr - wr_th).abs() / wr_th;
                let tol_et = HALVING_FACTOR * ((m1.vt_out - vt_th1) - (m2.vt_out - vt_th)).abs() / vt_th + IMPACT_FLOOR_REL;
                let tol_w = HALVING_FACTOR * ((m1.w_out.abs() * c.radius - wr_th1) - (wr - wr_th)).abs() / wr_th + arm_model_tol(&c) + IMPACT_FLOOR_REL;
                let a = Check { case: c.name.into(), code: code.into(), quantity: "et vs gross sliding at dt/2".into(), value: e_et, tol: tol_et, reason: SLIDE_REASON };
                let b = Check { case: c.name.into(), code: code.into(), quantity: "ω r vs gross sliding at dt/2".into(), value: e_w, tol: tol_w, reason: SLIDE_REASON };
                let ok = a.pass() && b.pass();
                let _ = writeln!(res.markdown, "| {} | {code} | {et:.8} | {et_th:.8} | {wr:.8} | {wr_th:.8} | {e_et:.2e} | {e_w:.2e} | {tol_et:.1e} | {tol_w:.1e} | {} |", c.name, if ok { "yes" } else { "**NO**" });
                res.checks.push(a);
                res.checks.push(b);
                if ci == 0 {
                    svg_pts[3].1.push((c.incidence.to_degrees(), et_th));
                }
            } else {
                let _ = writeln!(res.markdown, "| {} | {code} | {et:.8} | (sticking) | {wr:.8} | - | - | - | - | - | - |", c.name);
            }
        }
        if ets.len() >= 2 {
            res.differences.push(Difference { case: c.name.into(), code: "yade vs liggghts".into(), definition: "tangential restitution et".into(), max_rel: (ets[0] - ets[1]).abs() / ets[1].abs() });
        }
        if ets.len() == 3 {
            res.differences.push(Difference { case: c.name.into(), code: "curvdem vs yade".into(), definition: "tangential restitution et".into(), max_rel: (ets[2] - ets[0]).abs() / ets[0].abs() });
        }
    }
    let _ = writeln!(res.markdown, "\n![oblique](oblique_et.svg)\n");
    let series: Vec<(&str, Vec<(f64, f64)>)> = svg_pts.iter().map(|(l, p)| (&l[..], p.clone())).collect();
    let _ = std::fs::write(dir.join("oblique_et.svg"), line_chart("Chung & Ooi test 4: tangential restitution", "incidence angle (deg)", "et = vt_out/vt_in", &series));
}



const E_REASON: &str = "error at dt/2 within 2× the change from halving dt, plus the reference's step error, plus 0.1·(dt/2)/tc for the separation inside a step (impact::SEPARATION_SAMPLING_K)";

/// Chung & Ooi test 3: restitution with damping, each code against the damped-Hertz reference
/// for its documented damping force (the same force in all three codes, see `damping_ratio`).
fn restitution(dir: &Path, quick: bool, per_contact: f64, pert: Perturbation, res: &mut Case2) {
    let es: &[f64] = if quick { &[0.5, 0.9] } else { &[0.1, 0.3, 0.5, 0.7, 0.9] };
    let _ = writeln!(res.markdown, "### Restitution with damping (Chung & Ooi test 3)\n");
    let _ = writeln!(res.markdown, "Reference: RK4 of the dimensionless damped Hertz impact (`impact::restitution_reference`), step h and h/2 (difference = its error), without and with the no-attraction clamp.\n");
    let _ = writeln!(res.markdown, "| case | code | e input | e ref (unclamped) | e ref (clamped) | e (dt) | e (dt/2) | err (dt/2) | tol | pass |\n|---|---|---|---|---|---|---|---|---|---|");
    for c in chung_ooi_test3(es) {
        let b = damping_ratio(c.restitution);
        let r1 = restitution_reference(b, false, RESTITUTION_REF_STEP);
        let r2 = restitution_reference(b, false, RESTITUTION_REF_STEP / 2.0);
        let rc1 = restitution_reference(b, true, RESTITUTION_REF_STEP);
        let rc = restitution_reference(b, true, RESTITUTION_REF_STEP / 2.0);
        let dt = c.theory(false).t_c / per_contact;
        for code in ["yade", "liggghts", "curvdem"] {
            let Some((m1, m2)) = run_at_dt_and_half(dir, &c, code, dt, pert, res) else { continue };
            // YADE's Mindlin law never lets the normal force become attractive (measured: it
            // matches the clamped reference); LIGGGHTS' `model hertz` does (no `limitForce`),
            // and so does curvdem (the total normal force is not clipped, `law::damping`).
            let (rf, ref_err, label) = if code == "yade" { (rc, (rc1 - rc).abs(), "clamped") } else { (r2, (r1 - r2).abs(), "unclamped") };
            let err = (m2.e - rf).abs();
            let tol = HALVING_FACTOR * (m1.e - m2.e).abs() + ref_err + SEPARATION_SAMPLING_K * dt / 2.0 / c.theory(false).t_c + IMPACT_FLOOR_REL;
            let chk = Check { case: c.name.into(), code: code.into(), quantity: format!("e vs damped-Hertz reference ({label}) at dt/2"), value: err, tol, reason: E_REASON };
            let _ = writeln!(res.markdown, "| {} | {code} | {} | {r2:.8} | {rc:.8} | {:.8} | {:.8} | {err:.2e} | {tol:.1e} | {} |", c.name, c.restitution, m1.e, m2.e, if chk.pass() { "yes" } else { "**NO**" });
            res.checks.push(chk);
            res.differences.push(Difference { case: c.name.into(), code: code.into(), definition: "e = input coefficientRestitution".into(), max_rel: (m2.e - c.restitution).abs() / c.restitution });
        }
    }
    res.markdown.push('\n');
}
