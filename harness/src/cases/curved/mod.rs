//! Case 6: the Hertz–Mindlin chain of curved contacts. For ellipsoid and superellipsoid pairs
//! at fixed poses, curvdem's whole chain as the DEM step runs it — contact detection → both
//! bodies' principal curvatures at their contact points and the angle ω → the run's curvature
//! regularisation → the elliptical HM kernel (eq. 13–25) → the law's normal force and one
//! tangential step — against independent high-precision references (mpmath: contacts polished
//! on the implicit surfaces at 40 digits, curvatures of the implicit surfaces there, kn, ks and
//! Fn by Boussinesq and Cerruti quadrature; [`spec`]).
//!
//! curvdem only: neither other code has the elliptical Hertz–Mindlin contact of eq. 13–25 for
//! superellipsoids. YADE 2023.02a has superellipsoids only as level-set bodies, with no
//! Hertz–Mindlin law on their curvatures; LIGGGHTS 3.8.0's superquadric model takes the sphere
//! formula on one effective radius from the mean or Gaussian curvature at the contact points
//! (`surface_model_superquadric.h`, `curvatureLimitFactor`). The mpmath references stand in for
//! them. The spheres of the other cases take the closed form (eq. 3–4) and never reach this
//! chain.
//!
//! Checks, per group of pairs ([`spec::Group`]), each the largest error over the group's pairs:
//! δ, normal, surface points; principal curvatures; ω; kn, ks; Fn; the tangential force of one
//! step over its displacement. Per-pair errors go to `DIR/curved/chain_errors.csv`.

pub mod curvdem;
pub mod spec;

use crate::compare::Check;
use crate::perturb::Perturbation;
use crate::tol;
use spec::{Group, Pair};
use std::fmt::Write as _;
use std::path::Path;

/// Results of case 6.
#[derive(Default)]
pub struct Case6 {
    /// Checked quantities.
    pub checks: Vec<Check>,
    /// Errors (each a failure).
    pub errors: Vec<String>,
    /// Markdown section.
    pub markdown: String,
    /// Wall time of curvdem's chain over all pairs, s.
    pub wall: Vec<(String, f64)>,
}

/// The errors of one pair against its reference.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairErrors {
    /// |δ − δref| / size.
    pub delta: f64,
    /// |n − nref| (≈ the angle, rad).
    pub normal: f64,
    /// max |p − pref| / size over both points.
    pub points: f64,
    /// Largest relative error of ρI, ρII of both bodies.
    pub rho: f64,
    /// |ω − ωref|, rad.
    pub omega: f64,
    /// Relative error of kn.
    pub kn: f64,
    /// Relative error of ks.
    pub ks: f64,
    /// Relative error of Fn.
    pub fn_: f64,
    /// Relative error of the tangential force over the displacement against ks.
    pub ks_force: f64,
}

impl PairErrors {
    /// The measured values in the order of [`QUANTITIES`].
    pub fn values(&self) -> [f64; 9] {
        [self.delta, self.normal, self.points, self.rho, self.omega, self.kn, self.ks, self.fn_, self.ks_force]
    }
}

/// The checked quantities: (name, tolerance, reason).
pub const QUANTITIES: [(&str, [f64; 4], &str); 9] = [
    ("δ max |err| / size", tol::CHAIN_DELTA_REL, "contact solver against the 40-digit polish (tol::CHAIN_DELTA_REL)"),
    ("normal max |err|, rad", tol::CHAIN_NORMAL_ABS, "Newton stops at a predicted correction of 1e-9 rad (tol::CHAIN_NORMAL_ABS)"),
    ("surface points max |err| / size", tol::CHAIN_POINT_REL, "the normal error times the radius of curvature (tol::CHAIN_POINT_REL)"),
    ("ρI, ρII max rel err", tol::CHAIN_RHO_REL, "the solver's last curvature tensors, at a normal ~1e-9 rad from the converged one (tol::CHAIN_RHO_REL)"),
    ("ω max |err|, rad", tol::CHAIN_OMEGA_ABS, "principal directions from the same tensors (tol::CHAIN_OMEGA_ABS)"),
    ("kn max rel err", tol::CHAIN_STIFFNESS_REL, "curvature errors damped by the kernel; the kernel at round-off (tol::CHAIN_STIFFNESS_REL)"),
    ("ks max rel err", tol::CHAIN_STIFFNESS_REL, "as kn (tol::CHAIN_STIFFNESS_REL)"),
    ("Fn max rel err", tol::CHAIN_STIFFNESS_REL, "Fn = 2 kn δ/3 of the law, δ to round-off (tol::CHAIN_STIFFNESS_REL)"),
    ("Ft/du max rel err vs ks", tol::CHAIN_STIFFNESS_REL, "one no-slip step from a fresh history: Ft = ks du (tol::CHAIN_STIFFNESS_REL)"),
];

/// The errors of curvdem's chain `c` for `pair`.
pub fn errors(pair: &Pair, c: &curvdem::Chain) -> PairErrors {
    let r = &pair.reference;
    let rel = |x: f64, y: f64| ((x - y) / y).abs();
    let k = &c.curvatures;
    let rho = [k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j].iter().zip(&r.rho).fold(0.0f64, |m, (x, y)| m.max(rel(*x, *y)));
    let ct = &c.contact;
    PairErrors {
        delta: (ct.delta - r.delta).abs() / pair.size,
        normal: (ct.normal - r.normal).norm(),
        points: (ct.point_i - r.point_i).norm().max((ct.point_j - r.point_j).norm()) / pair.size,
        rho,
        omega: (k.omega - r.omega).abs(),
        kn: rel(c.kn, r.kn),
        ks: rel(c.ks, r.ks),
        fn_: rel(c.fn_, r.fn_),
        ks_force: rel(c.ks_from_force, r.ks),
    }
}

/// Runs curvdem's chain on every pair (read through `pert`), returning each pair's errors (or
/// the run's error, per pair).
pub fn measure(pairs: &[Pair], pert: Perturbation) -> Vec<Result<PairErrors, String>> {
    pairs.iter().map(|p| curvdem::run(p, pert).map(|c| errors(p, &c)).map_err(|e| format!("{} pair {}: {e}", p.group.name(), p.id))).collect()
}

/// The group checks from per-pair errors: the largest of each quantity over the group (NaN,
/// which fails, when a pair's run failed or the group is empty).
pub fn checks(pairs: &[Pair], errs: &[Result<PairErrors, String>]) -> Vec<Check> {
    let mut out = Vec::new();
    for g in Group::ALL {
        let mine: Vec<&Result<PairErrors, String>> = pairs.iter().zip(errs).filter(|(p, _)| p.group == g).map(|(_, e)| e).collect();
        for (k, (q, tol, reason)) in QUANTITIES.iter().enumerate() {
            let value = if mine.is_empty() {
                f64::NAN
            } else {
                mine.iter().fold(0.0f64, |m, e| match e {
                    Ok(e) => {
                        let v = e.values()[k];
                        if v.is_nan() || m.is_nan() { f64::NAN } else { m.max(v) }
                    }
                    Err(_) => f64::NAN,
                })
            };
            out.push(Check { case: g.name().into(), code: "curvdem".into(), quantity: (*q).into(), value, tol: tol[g.index()], reason });
        }
    }
    out
}

/// Runs case 6 into `dir` (a few milliseconds: the quick suite runs it whole); curvdem's chain
/// is read through `pert` (the perturbation study).
pub fn run(dir: &Path, _quick: bool, pert: Perturbation) -> Case6 {
    let mut res = Case6::default();
    let _ = writeln!(res.markdown, "## Case 6: Hertz–Mindlin chain of curved contacts\n");
    let _ = writeln!(res.markdown, "curvdem's chain as the DEM step runs it (`geom::contact_and_curvatures` → the run's curvature regularisation → `PairInteraction::evaluate`: the elliptical kernel, eq. 13–25, Fn and one tangential step), quartz on quartz, against mpmath references (contacts at 40 digits, curvatures of the implicit surfaces, kn, ks, Fn by Boussinesq and Cerruti quadrature). curvdem only: YADE and LIGGGHTS have no curvature-based Hertz–Mindlin law for superellipsoids.\n");
    let pairs = match spec::pairs() {
        Ok(p) => p,
        Err(e) => {
            res.errors.push(format!("curved: {e}"));
            return res;
        }
    };
    let t0 = std::time::Instant::now();
    let errs = measure(&pairs, pert);
    res.wall.push(("curved_chain_curvdem".into(), t0.elapsed().as_secs_f64()));
    for e in errs.iter().filter_map(|e| e.as_ref().err()) {
        res.errors.push(e.clone());
    }
    res.checks = checks(&pairs, &errs);
    let _ = writeln!(res.markdown, "| group | pairs | quantity | max | tol | pass |\n|---|---|---|---|---|---|");
    for g in Group::ALL {
        let n = pairs.iter().filter(|p| p.group == g).count();
        for c in res.checks.iter().filter(|c| c.case == g.name()) {
            let _ = writeln!(res.markdown, "| {} ({}) | {n} | {} | {:.2e} | {:.1e} | {} |", g.name(), g.description(), c.quantity, c.value, c.tol, if c.pass() { "yes" } else { "**NO**" });
        }
    }
    res.markdown.push('\n');
    let mut csv = String::from("group,id,delta,normal,points,rho,omega,kn,ks,fn,ks_force\n");
    for (p, e) in pairs.iter().zip(&errs) {
        match e {
            Ok(e) => {
                let v: Vec<String> = e.values().iter().map(|x| format!("{x:.3e}")).collect();
                let _ = writeln!(csv, "{},{},{}", p.group.name(), p.id, v.join(","));
            }
            Err(_) => {
                let _ = writeln!(csv, "{},{},{}", p.group.name(), p.id, vec!["NaN"; 9].join(","));
            }
        }
    }
    let out = dir.join("curved");
    if let Err(e) = std::fs::create_dir_all(&out).map_err(|e| crate::error::Error::io(&out, e)).and_then(|_| curvdem_output::write_atomic(&out.join("chain_errors.csv"), csv.as_bytes()).map_err(|e| crate::error::Error::io(&out.join("chain_errors.csv"), e))) {
        res.errors.push(format!("curved: {e}"));
    }
    res
}
