//! The perturbation study: deliberately wrong variants of curvdem, applied only to curvdem's
//! side of each case — its inputs (the contact law, the wall law, the loop's [`Params`], the
//! servo target) or, for the two variants that no input can select, the step in case 6's
//! assembly of curvdem's contact chain where the variant acts (the point at which each body's
//! curvature is taken, the ellipse ratio) — to show which checks of the cross-check catch each
//! one (`curvdem crosscheck --perturb VARIANT|all`).
//!
//! The other codes' inputs do not change (every time step the cases derive from curvdem is
//! taken from the unperturbed law), so their runs are done once and reused
//! (`run::set_reuse_identical_runs`); only curvdem runs again per variant. The study itself
//! is run by the suite (`cases::perturbation_study`); this module holds the variants and the
//! comparison and writes the table. A check is
//! counted as catching a variant when it passes in the unperturbed run and fails (or its run
//! fails) with the variant.
//!
//! The two chain variants are implemented here, labelled as wrong, and not in the kernels:
//! [`Perturbation::curvature_points`] swaps the points (the seed code's error; emulated on
//! a whole packing by `curvdem_lab::curvature_error`), and [`antoine_fit_as_printed`] is the
//! Antoine et al. fit with its variable as printed (ERRATA 4), which
//! [`Perturbation::curvatures_for_ratio`] hands to curvdem's own elliptical kernel.

use crate::compare::Check;
use crate::error::{Error, Result};
use curvdem_kernels::dem::Params;
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::{relative_curvatures, ContactCurvatures, ElasticMaterial, LinearSpring};
use curvdem_kernels::special::elliptic_ke;
use curvdem_kernels::{Method, Vec3};
use std::fmt::Write as _;
use std::path::Path;

/// A deliberately wrong variant of curvdem (or none).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Perturbation {
    /// curvdem as it is.
    #[default]
    None,
    /// Every friction coefficient (particle pairs and walls) × 1.2.
    Friction,
    /// Hertz–Mindlin tangential stiffness equal to the normal one: the material (G, ν) is
    /// replaced by (G/(1 − ν), 0), which keeps `E* = G/(1 − ν)` and so `kn = 2 E* a` and makes
    /// `ks = 8 G* a = 2 G a/(1 − ν) = kn`; linear springs get `ks = kn`.
    KsEqualsKn,
    /// Hertz–Mindlin shear modulus G × 1.5 (particles and Hertz–Mindlin walls).
    ShearModulus,
    /// The paper's approximations in the elliptical kernel (`Method::Paper`: A&S 17.3.34/36
    /// and the Antoine et al. fit, with the fit variable corrected by erratum 4) instead of the
    /// accurate kernels.
    PaperFit,
    /// The tangential history in the other code's convention: force history ↔ displacement
    /// history.
    History,
    /// The lateral walls' stress-servo target 5 % above σ0 (packing case, both phases).
    LateralServo,
    /// The lateral walls' stress-servo target 5 % above σ0 in the axial phase only (packing
    /// case): the isotropic state is right, the shear is not.
    LateralServoAxial,
    /// Each body's principal curvatures taken at the *other* body's contact point (which lies
    /// inside the body, by δ): the error of the seed paper's own code (case 6).
    CurvatureOtherPoint,
    /// The contact-ellipse ratio α from the Antoine et al. fit with its variable as printed,
    /// `x = log10 β` instead of `(log10 β)²` (ERRATA 4; [`antoine_fit_as_printed`]), the rest
    /// of the elliptical kernel accurate (case 6).
    AntoineFitAsPrinted,
}

/// The wrong variants, in the order of the table.
pub const VARIANTS: [Perturbation; 9] = [
    Perturbation::Friction,
    Perturbation::KsEqualsKn,
    Perturbation::ShearModulus,
    Perturbation::PaperFit,
    Perturbation::History,
    Perturbation::LateralServo,
    Perturbation::LateralServoAxial,
    Perturbation::CurvatureOtherPoint,
    Perturbation::AntoineFitAsPrinted,
];

/// Friction factor of [`Perturbation::Friction`].
pub const FRICTION_FACTOR: f64 = 1.2;
/// Shear-modulus factor of [`Perturbation::ShearModulus`].
pub const SHEAR_MODULUS_FACTOR: f64 = 1.5;
/// Servo-target factor of [`Perturbation::LateralServo`].
pub const LATERAL_SERVO_FACTOR: f64 = 1.05;

impl Perturbation {
    /// The name `--perturb` takes.
    pub fn name(self) -> &'static str {
        match self {
            Perturbation::None => "none",
            Perturbation::Friction => "friction-x1.2",
            Perturbation::KsEqualsKn => "hm-ks-eq-kn",
            Perturbation::ShearModulus => "shear-modulus-x1.5",
            Perturbation::PaperFit => "paper-fit",
            Perturbation::History => "history-swapped",
            Perturbation::LateralServo => "lateral-servo-x1.05",
            Perturbation::LateralServoAxial => "lateral-servo-axial-x1.05",
            Perturbation::CurvatureOtherPoint => "curvature-other-point",
            Perturbation::AntoineFitAsPrinted => "antoine-fit-as-printed",
        }
    }

    /// One line of description for the table.
    pub fn description(self) -> &'static str {
        match self {
            Perturbation::None => "curvdem as it is",
            Perturbation::Friction => "μ × 1.2 (pairs and walls)",
            Perturbation::KsEqualsKn => "HM ks = kn ((G, ν) → (G/(1 − ν), 0): kn kept); LS ks = kn",
            Perturbation::ShearModulus => "HM shear modulus G × 1.5 (pairs and HM walls)",
            Perturbation::PaperFit => "the paper's approximations: A&S elliptic integrals, Antoine fit with erratum 4 (Method::Paper)",
            Perturbation::History => "tangential history in the other code's convention (force ↔ displacement)",
            Perturbation::LateralServo => "lateral walls' servo target σ0 × 1.05 (packing)",
            Perturbation::LateralServoAxial => "lateral walls' servo target σ0 × 1.05 in the axial phase only (packing)",
            Perturbation::CurvatureOtherPoint => "each body's curvature at the other body's contact point (the seed code's error; curved chain)",
            Perturbation::AntoineFitAsPrinted => "ellipse ratio from the Antoine fit with x = log10 β as printed (ERRATA 4; curved chain)",
        }
    }

    /// Parses `--perturb`: a variant's [`name`](Self::name), `all` (every variant of
    /// [`VARIANTS`]) or a comma-separated list.
    pub fn parse_list(s: &str) -> Result<Vec<Perturbation>> {
        let mut out = Vec::new();
        for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            if part == "all" {
                out.extend(VARIANTS);
                continue;
            }
            match VARIANTS.iter().find(|v| v.name() == part) {
                Some(v) => out.push(*v),
                None => {
                    let names: Vec<&str> = VARIANTS.iter().map(|v| v.name()).collect();
                    return Err(Error::input("--perturb", format!("unknown variant `{part}` (valid: all, {})", names.join(", "))));
                }
            }
        }
        if out.is_empty() {
            return Err(Error::input("--perturb", "no variant given (valid: all or a variant name)"));
        }
        out.dedup();
        Ok(out)
    }

    /// A Hertz–Mindlin material as the variant reads it.
    pub fn material(self, m: ElasticMaterial) -> ElasticMaterial {
        match self {
            Perturbation::KsEqualsKn => ElasticMaterial { shear_modulus: m.shear_modulus / (1.0 - m.poisson), poisson: 0.0 },
            Perturbation::ShearModulus => ElasticMaterial { shear_modulus: SHEAR_MODULUS_FACTOR * m.shear_modulus, poisson: m.poisson },
            _ => m,
        }
    }

    /// The particle–particle law as the variant reads it.
    pub fn law(self, law: ContactLaw) -> ContactLaw {
        match law {
            ContactLaw::HertzMindlin { shear_modulus, poisson, method } => {
                let m = self.material(ElasticMaterial { shear_modulus, poisson });
                let method = if self == Perturbation::PaperFit { Method::Paper } else { method };
                ContactLaw::HertzMindlin { shear_modulus: m.shear_modulus, poisson: m.poisson, method }
            }
            ContactLaw::LinearSpring(ls) if self == Perturbation::KsEqualsKn => ContactLaw::LinearSpring(LinearSpring { kn: ls.kn, ks: ls.kn }),
            other => other,
        }
    }

    /// The particle–wall law as the variant reads it.
    pub fn wall_law(self, w: WallLaw) -> WallLaw {
        match w {
            WallLaw::HertzMindlin { wall, friction } => WallLaw::HertzMindlin { wall: self.material(wall), friction: self.friction(friction) },
            other => other,
        }
    }

    /// A friction coefficient as the variant reads it.
    pub fn friction(self, mu: f64) -> f64 {
        if self == Perturbation::Friction { FRICTION_FACTOR * mu } else { mu }
    }

    /// The tangential history rule as the variant reads it.
    pub fn history(self, h: TangentialHistory) -> TangentialHistory {
        match (self, h) {
            (Perturbation::History, TangentialHistory::Force) => TangentialHistory::Displacement,
            (Perturbation::History, TangentialHistory::Displacement) => TangentialHistory::Force,
            (_, h) => h,
        }
    }

    /// The loop's parameters as the variant reads them: law, wall law, friction, history.
    pub fn params(self, p: Params) -> Params {
        Params { model: self.law(p.model), wall: self.wall_law(p.wall), friction: self.friction(p.friction), history: self.history(p.history), ..p }
    }

    /// The lateral walls' servo target, Pa, for the case's σ0 in the isotropic phase.
    pub fn lateral_servo_target(self, sigma0: f64) -> f64 {
        if self == Perturbation::LateralServo { LATERAL_SERVO_FACTOR * sigma0 } else { sigma0 }
    }

    /// The points at which body `i`'s and body `j`'s curvatures are evaluated, given their
    /// contact points: as they are, or — [`Perturbation::CurvatureOtherPoint`], wrong on
    /// purpose — swapped.
    pub fn curvature_points(self, point_i: Vec3, point_j: Vec3) -> (Vec3, Vec3) {
        if self == Perturbation::CurvatureOtherPoint { (point_j, point_i) } else { (point_i, point_j) }
    }

    /// The curvatures handed to the elliptical kernel: `curv` as it is, or — for
    /// [`Perturbation::AntoineFitAsPrinted`], wrong on purpose — those of an equivalent gap
    /// whose kernel ratio is the as-printed fit's. The kernel reads the curvatures only through
    /// `A + B` and `β = A/B` (eq. 17–25), so the gap `(ρI_i, ρII_i) = (2A', 2B')`, body `j` flat,
    /// `ω = 0`, with `A' + B' = A + B` and `β'` the exact eq. 18 of `α = `
    /// [`antoine_fit_as_printed`]`(β)` (`β' = −D2/(α² D1)` at `m = 1 − α²`, curvdem's accurate
    /// `K, E`), makes curvdem's own kernel evaluate eq. 17–25 with the wrong `α`. Errors: the
    /// curvatures out of the kernel's range (field named).
    pub fn curvatures_for_ratio(self, curv: &ContactCurvatures) -> Result<ContactCurvatures> {
        if self != Perturbation::AntoineFitAsPrinted {
            return Ok(*curv);
        }
        let (a, b) = relative_curvatures(curv)?;
        let alpha = antoine_fit_as_printed(a / b);
        let m1 = alpha * alpha;
        let m = 1.0 - m1;
        let beta = if m > 0.0 {
            let ke = elliptic_ke(m, Method::Accurate)?;
            -ke.d2 / (m1 * ke.d1)
        } else {
            1.0
        };
        let b_eq = (a + b) / (1.0 + beta);
        Ok(ContactCurvatures { rho1_i: 2.0 * beta * b_eq, rho2_i: 2.0 * b_eq, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 })
    }

    /// The lateral walls' servo target, Pa, for the case's σ0 in the axial phase.
    pub fn lateral_servo_target_axial(self, sigma0: f64) -> f64 {
        if matches!(self, Perturbation::LateralServo | Perturbation::LateralServoAxial) { LATERAL_SERVO_FACTOR * sigma0 } else { sigma0 }
    }
}

/// Antoine et al. (2006) fit coefficients γ1…γ8 (paper Table 4).
const ANTOINE_GAMMA: [f64; 8] = [0.40227436, 3.7491752e-2, 7.4855761e-4, 2.1667028e-6, 0.42678878, 4.2605401e-2, 9.0786922e-4, 2.7868927e-6];

/// WRONG ON PURPOSE (the variant [`Perturbation::AntoineFitAsPrinted`]): the contact-ellipse
/// ratio `α = β^γ(x)` of the Antoine et al. fit (paper eq. 28–29, Table 4) with
/// `x = log10 β` as the paper prints it; the fit was made for `x = (log10 β)²` (ERRATA 4,
/// applied in `curvdem_kernels::special::ellipse_ratio`): with the printed variable α is off by
/// up to 3.3e-3 absolute (59 % relative) over `1 ≤ β ≤ 1e8`. Exact at `β = 1`.
pub fn antoine_fit_as_printed(beta: f64) -> f64 {
    let x = beta.log10();
    let g = &ANTOINE_GAMMA;
    let num = 1.0 + x * (g[0] + x * (g[1] + x * (g[2] + x * g[3])));
    let den = 1.0 + x * (g[4] + x * (g[5] + x * (g[6] + x * g[7])));
    beta.powf(-2.0 * num / (3.0 * den))
}

/// What one variant did to one case group.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// Case group (`two-sphere`, …).
    pub case: &'static str,
    /// Checks of the group in this run.
    pub n_checks: usize,
    /// Checks that pass unperturbed and fail with the variant (failure lines).
    pub caught_by: Vec<String>,
    /// Errors of the variant's runs that the unperturbed run did not have.
    pub new_errors: Vec<String>,
}

impl CaseResult {
    /// Whether a check (or a run) of this group failed because of the variant.
    pub fn caught(&self) -> bool {
        !self.caught_by.is_empty() || !self.new_errors.is_empty()
    }
}

/// The study's result.
#[derive(Clone, Debug)]
pub struct Study {
    /// Failing checks and errors of the unperturbed run (must be empty for a valid study).
    pub baseline_failures: Vec<String>,
    /// Per variant, per case group.
    pub rows: Vec<(Perturbation, Vec<CaseResult>)>,
}

impl Study {
    /// Variants that no check caught.
    pub fn uncaught(&self) -> Vec<Perturbation> {
        self.rows.iter().filter(|(_, r)| !r.iter().any(CaseResult::caught)).map(|(v, _)| *v).collect()
    }
}

fn key(c: &Check) -> (String, String, String) {
    (c.case.clone(), c.code.clone(), c.quantity.clone())
}

/// The checks and errors of one run of the suite, each with its case group.
#[derive(Clone, Debug, Default)]
pub struct RunRecord {
    /// Every check, with its case group.
    pub checks: Vec<(&'static str, Check)>,
    /// Every error, with its case group.
    pub errors: Vec<(&'static str, String)>,
}

/// Compares a variant's run with the unperturbed one, per case group.
pub fn compare(groups: &[&'static str], base: &RunRecord, var: &RunRecord) -> Vec<CaseResult> {
    groups
        .iter()
        .map(|&g| {
            let passing: std::collections::BTreeSet<_> = base.checks.iter().filter(|(cg, c)| *cg == g && c.pass()).map(|(_, c)| key(c)).collect();
            let base_err: std::collections::BTreeSet<&String> = base.errors.iter().filter(|(cg, _)| *cg == g).map(|(_, e)| e).collect();
            let mine: Vec<&Check> = var.checks.iter().filter(|(cg, _)| *cg == g).map(|(_, c)| c).collect();
            CaseResult {
                case: g,
                n_checks: mine.len(),
                caught_by: mine.iter().filter(|c| !c.pass() && passing.contains(&key(c))).map(|c| c.failure_line()).collect(),
                new_errors: var.errors.iter().filter(|(cg, e)| *cg == g && !base_err.contains(e)).map(|(_, e)| e.clone()).collect(),
            }
        })
        .collect()
}

/// Writes `perturbation.md` and `perturbation.csv` into `out`.
pub fn write_table(out: &Path, quick: bool, groups: &[&'static str], s: &Study) -> Result<()> {
    let mut md = String::new();
    let _ = writeln!(md, "# Perturbation study of the cross-check\n");
    let _ = writeln!(
        md,
        "Generated by `curvdem crosscheck{} --perturb all`. Each variant is applied to curvdem's side only: its inputs (the law, the wall law, the loop's parameters, the servo target) or, for `curvature-other-point` and `antoine-fit-as-printed`, the step of the curved case's assembly of curvdem's contact chain where it acts (`harness/src/perturb.rs`); YADE and LIGGGHTS run once. A check *catches* a variant when it passes unperturbed and fails with the variant. Unperturbed run: {}.\n",
        if quick { " --quick" } else { "" },
        if s.baseline_failures.is_empty() { "every check passes".to_string() } else { format!("{} failures (the study is not valid for the checks concerned): {}", s.baseline_failures.len(), s.baseline_failures.join("; ")) }
    );
    let _ = write!(md, "| variant | what |");
    for g in groups {
        let _ = write!(md, " {g} |");
    }
    let _ = writeln!(md, " caught |\n|---|---|{}---|", "---|".repeat(groups.len()));
    let mut csv = String::from("variant,case,checks,failed,caught,failing\n");
    for (v, rs) in &s.rows {
        let _ = write!(md, "| `{}` | {} |", v.name(), v.description());
        for r in rs {
            let n = r.caught_by.len() + r.new_errors.len();
            let _ = write!(md, " {} |", if n > 0 { format!("**{n}**/{}", r.n_checks) } else { format!("0/{}", r.n_checks) });
            let fl: Vec<String> = r.caught_by.iter().chain(&r.new_errors).map(|l| l.replace('"', "'")).collect();
            let _ = writeln!(csv, "{},{},{},{},{},\"{}\"", v.name(), r.case, r.n_checks, n, r.caught(), fl.join("; "));
        }
        let caught = rs.iter().any(CaseResult::caught);
        let _ = writeln!(md, " {} |", if caught { "yes" } else { "**NO**" });
    }
    let _ = writeln!(md, "\nCells: checks that catch the variant / checks of the case group.\n");
    let uncaught = s.uncaught();
    if !uncaught.is_empty() {
        let _ = writeln!(md, "## Not caught\n");
        for v in &uncaught {
            let _ = writeln!(md, "- `{}` ({}): no check fails.{}", v.name(), v.description(), match v {
                Perturbation::PaperFit | Perturbation::CurvatureOtherPoint | Perturbation::AntoineFitAsPrinted => " The variant acts only in curved (non-spherical) Hertz–Mindlin contacts, which only the curved case has; its chain checks did not fail.",
                Perturbation::History => " Expected from case 1's HM tangential path (its hold stages change δ at a fixed tangential state).",
                Perturbation::LateralServoAxial => " The packing's σlat/σ0 checks (curvdem's lateral stress in shear against YADE's and LIGGGHTS') did not fail.",
                _ => "",
            });
        }
        md.push('\n');
    }
    let _ = writeln!(md, "## Checks that catch each variant\n");
    for (v, rs) in &s.rows {
        let _ = writeln!(md, "### `{}`\n", v.name());
        let mut any = false;
        for r in rs {
            for l in r.caught_by.iter().chain(&r.new_errors) {
                let _ = writeln!(md, "- {}: {}", r.case, l.replace('\n', " "));
                any = true;
            }
        }
        if !any {
            let _ = writeln!(md, "- none");
        }
        md.push('\n');
    }
    for (name, text) in [("perturbation.md", md), ("perturbation.csv", csv)] {
        curvdem_output::write_atomic(&out.join(name), text.as_bytes()).map_err(|e| Error::io(&out.join(name), e))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use curvdem_kernels::phys::hertz_mindlin_sphere;

    #[test]
    fn ks_equals_kn_keeps_kn() {
        let m = ElasticMaterial::QUARTZ;
        let p = Perturbation::KsEqualsKn.material(m);
        let a = hertz_mindlin_sphere(4e-4, 6e-4, 1e-6, &m, &m).unwrap();
        let b = hertz_mindlin_sphere(4e-4, 6e-4, 1e-6, &p, &p).unwrap();
        assert!(((b.kn - a.kn) / a.kn).abs() < 1e-14, "{} {}", a.kn, b.kn);
        assert!(((b.ks - b.kn) / b.kn).abs() < 1e-14, "{} {}", b.ks, b.kn);
        assert!(((a.ks - a.kn) / a.kn).abs() > 0.05);
    }

    #[test]
    fn parses_names() {
        assert_eq!(Perturbation::parse_list("all").unwrap(), VARIANTS.to_vec());
        assert_eq!(Perturbation::parse_list("paper-fit, friction-x1.2").unwrap(), vec![Perturbation::PaperFit, Perturbation::Friction]);
        assert_eq!(Perturbation::parse_list("curvature-other-point,antoine-fit-as-printed").unwrap(), vec![Perturbation::CurvatureOtherPoint, Perturbation::AntoineFitAsPrinted]);
        assert!(Perturbation::parse_list("").unwrap_err().to_string().contains("no variant"));
        assert!(Perturbation::parse_list("mu").unwrap_err().to_string().contains("valid: all"));
    }

    /// The as-printed fit agrees with the kernels' corrected one at β = 1 and departs from it
    /// by ERRATA 4's 3.3e-3 at most over 1 ≤ β ≤ 1e8 (so the variant is the printed formula,
    /// not another error).
    #[test]
    fn as_printed_fit_departs_as_erratum_4_says() {
        use curvdem_kernels::special::ellipse_ratio;
        assert_eq!(antoine_fit_as_printed(1.0), 1.0);
        let mut worst = 0.0f64;
        for k in 0..=800 {
            let beta = 10f64.powf(k as f64 / 100.0);
            let good = ellipse_ratio(beta, Method::Paper).unwrap().alpha;
            worst = worst.max((antoine_fit_as_printed(beta) - good).abs());
        }
        assert!(worst > 3.0e-3 && worst < 3.5e-3, "{worst:e}");
    }

    /// The equivalent gap of `antoine-fit-as-printed` makes curvdem's own elliptical kernel
    /// use the as-printed α, with A + B kept; every other variant hands the curvatures on.
    #[test]
    fn equivalent_gap_carries_the_as_printed_ratio() {
        use curvdem_kernels::phys::hertz_mindlin_elliptic;
        let q = ElasticMaterial::QUARTZ;
        for c in [
            ContactCurvatures { rho1_i: 3000.0, rho2_i: 1000.0, rho1_j: 2500.0, rho2_j: 500.0, omega: 0.7 },
            ContactCurvatures { rho1_i: 5000.0, rho2_i: 10.0, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 },
            ContactCurvatures { rho1_i: 2000.0, rho2_i: 1999.0, rho1_j: 2000.0, rho2_j: 2000.0, omega: 0.3 },
        ] {
            let (a, b) = relative_curvatures(&c).unwrap();
            let e = Perturbation::AntoineFitAsPrinted.curvatures_for_ratio(&c).unwrap();
            let (ae, be) = relative_curvatures(&e).unwrap();
            assert!(((ae + be) / (a + b) - 1.0).abs() < 1e-14);
            let alpha = hertz_mindlin_elliptic(&e, 1e-6, &q, &q, Method::Accurate).unwrap().alpha;
            assert!((alpha - antoine_fit_as_printed(a / b)).abs() < 1e-13, "{alpha} {}", antoine_fit_as_printed(a / b));
            assert_eq!(Perturbation::PaperFit.curvatures_for_ratio(&c).unwrap(), c);
        }
    }

    fn outcome(checks: Vec<(&'static str, Check)>, errors: Vec<(&'static str, String)>) -> RunRecord {
        RunRecord { checks, errors }
    }

    fn chk(q: &str, value: f64) -> Check {
        Check { case: "c".into(), code: "curvdem".into(), quantity: q.into(), value, tol: 1.0, reason: "" }
    }

    #[test]
    fn a_check_catches_only_when_it_passed_unperturbed() {
        let base = outcome(vec![("two-sphere", chk("a", 0.5)), ("two-sphere", chk("b", 2.0)), ("impact", chk("c", 0.5))], vec![("impact", "old".into())]);
        let var = outcome(vec![("two-sphere", chk("a", 3.0)), ("two-sphere", chk("b", 3.0)), ("impact", chk("c", 0.5))], vec![("impact", "old".into())]);
        let r = compare(&["two-sphere", "impact"], &base, &var);
        // `a` newly fails; `b` failed already and does not count
        assert_eq!(r[0].caught_by.len(), 1);
        assert!(r[0].caught() && !r[1].caught());
        let var2 = outcome(vec![("impact", chk("c", 0.5))], vec![("impact", "old".into()), ("impact", "new run failed".into())]);
        assert!(compare(&["impact"], &base, &var2)[0].caught());
    }

    #[test]
    fn none_leaves_params_unchanged() {
        let p = Params { friction: 0.5, wall: WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.3 }, ..Params::default() };
        assert_eq!(Perturbation::None.params(p), p);
        assert_eq!(Perturbation::None.lateral_servo_target(1e5), 1e5);
    }
}
