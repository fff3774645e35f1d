//! The perturbation study on curvdem's side of case 1 (needs no external program): the checks
//! the cross-check makes on curvdem's two-sphere rows pass for curvdem as it is and fail for
//! deliberately wrong variants (`curvdem_harness::perturb`). The whole study, with YADE and
//! LIGGGHTS, is `curvdem crosscheck --quick --perturb all` (README, verification).

use curvdem_harness::cases::two_sphere::curvdem::{run_path_with, run_sweep_with};
use curvdem_harness::cases::two_sphere::spec::{closed_form, normal_sweep, replay_tangential, tangential_path, Arm, History, TangentialDef};
use curvdem_harness::compare::{max_rel_each, max_rel_peak};
use curvdem_harness::perturb::Perturbation;
use curvdem_harness::tol::{CLOSED_FORM_REL, PATH_REL};
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::law::ContactLaw;

/// Case 1's sweep checks of the `curvdem-force` row: (Fn max rel err, ks-from-Ft max rel err)
/// against the closed form of the unperturbed law.
fn sweep_errors(pert: Perturbation) -> (f64, f64) {
    let c = normal_sweep(ContactLaw::HM_QUARTZ, 7);
    let t = run_sweep_with(&c, TangentialHistory::Force, pert).unwrap();
    let (mut fc, mut fr, mut kc, mut kr) = (vec![], vec![], vec![], vec![]);
    for (i, s) in t.samples.iter().enumerate() {
        let cf = closed_form(&c.model, c.r1, c.r2, s.delta).unwrap();
        fc.push(s.fn_);
        fr.push(cf.fn_);
        kc.push(s.ft / (c.omega(i) * c.dt * (c.r2 - 0.5 * s.delta)));
        kr.push(cf.ks);
    }
    (max_rel_each(&fc, &fr), max_rel_each(&kc, &kr))
}

/// Case 1's path check of the `curvdem-force` row: Ft against the replay of the force-history
/// rule (lever arm to the mid-plane) on curvdem's own overlaps.
fn path_error(pert: Perturbation) -> f64 {
    let c = tangential_path(ContactLaw::HM_QUARTZ, 100);
    let omegas: Vec<f64> = c.stages.iter().flat_map(|s| std::iter::repeat(s.omega2).take(s.steps)).collect();
    let t = run_path_with(&c, TangentialHistory::Force, pert).unwrap();
    let deltas: Vec<f64> = t.samples.iter().map(|s| s.delta).collect();
    let ft: Vec<f64> = t.samples.iter().map(|s| s.ft).collect();
    let own = replay_tangential(&c.model, c.r1, c.r2, c.mu, c.dt, TangentialDef { history: History::Force, arm: Arm::MidPlane }, &deltas, &omegas).unwrap();
    max_rel_peak(&ft, &own)
}

#[test]
fn unperturbed_curvdem_passes_case_1_checks() {
    let (e_fn, e_ks) = sweep_errors(Perturbation::None);
    assert!(e_fn <= CLOSED_FORM_REL && e_ks <= CLOSED_FORM_REL, "Fn {e_fn:e}, ks {e_ks:e}");
    let e = path_error(Perturbation::None);
    assert!(e <= PATH_REL, "path {e:e}");
}

#[test]
fn wrong_variants_fail_case_1_checks() {
    // G × 1.5: Fn off by far more than the closed-form tolerance
    let (e_fn, _) = sweep_errors(Perturbation::ShearModulus);
    assert!(e_fn > 1e6 * CLOSED_FORM_REL, "G × 1.5 not caught: {e_fn:e}");
    // ks = kn: Fn unchanged (kn kept), ks off by kn/ks − 1
    let (e_fn, e_ks) = sweep_errors(Perturbation::KsEqualsKn);
    assert!(e_fn <= 1e3 * CLOSED_FORM_REL, "ks = kn changed Fn: {e_fn:e}");
    assert!(e_ks > 1e6 * CLOSED_FORM_REL, "ks = kn not caught: {e_ks:e}");
    // μ × 1.2 and the other history rule: the path (it slides, and its hold stages change δ)
    for p in [Perturbation::Friction, Perturbation::History] {
        let e = path_error(p);
        assert!(e > 1e3 * PATH_REL, "{} not caught by the path: {e:e}", p.name());
    }
}

#[test]
fn paper_fit_is_invisible_to_sphere_cases() {
    // The printed approximations enter only curved contacts: sphere results are bit-identical,
    // which is why only case 6 (the curved chain, below) can catch this variant.
    let c = normal_sweep(ContactLaw::HM_QUARTZ, 7);
    let a = run_sweep_with(&c, TangentialHistory::Force, Perturbation::None).unwrap();
    let b = run_sweep_with(&c, TangentialHistory::Force, Perturbation::PaperFit).unwrap();
    assert_eq!(a.samples, b.samples);
}

/// Case 3 on curvdem's side (no external program): curvdem on the laboratory's protocol, on the
/// committed 500-sphere state, LS1 to εz = 2 %. The packing's σlat/σ0 check passes for curvdem's
/// round-off rerun in the place of another code and fails for the variant
/// `lateral-servo-axial-x1.05` (the lateral target × 1.05 in shear only), whose isotropic state
/// is unchanged; the rerun is not bit-identical (the divergence the tolerance is built on).
#[test]
fn packing_lateral_stress_check_catches_the_axial_servo_target() {
    use curvdem_harness::cases::packing::spec::{curve, GenSpec, PackingCase, Phase, RunSpec};
    use curvdem_harness::cases::packing::{compare_model, curvdem, state};
    use curvdem_kernels::phys::LinearSpring;
    let p = state::packing_state(&GenSpec { particles: 500, seed: 1 }).unwrap();
    let model = ContactLaw::LinearSpring(LinearSpring::LS1);
    let dt = curvdem::time_step(&p, &model).unwrap();
    let rate = PackingCase::quick().strain_rate;
    let axial = (0.02 / (rate * dt)).ceil() as u64;
    let spec = RunSpec { model, dt, iso_steps: 0, axial_steps: axial, record_every: axial / 20, strain_rate: rate };
    let base = curvdem::run(&p, &spec).unwrap();
    let rerun = curvdem::run(&curvdem::perturbed_state(&p, curvdem_harness::tol::PACKING_ROUNDOFF_REL), &spec).unwrap();
    let var = curvdem::run_with(&p, &spec, Perturbation::LateralServoAxial).unwrap();
    let iso = |r: &[curvdem_harness::cases::packing::spec::Row]| *r.iter().find(|r| r.phase == Phase::Iso).unwrap();
    assert_eq!(iso(&base), iso(&var), "the isotropic phase must not see the axial-only variant");
    let (b, r) = (iso(&base), iso(&rerun));
    assert!(b != r, "the rerun from the perturbed state is bit-identical: {b:?}");
    let c = |rows: &[_]| curve(rows, p.len()).unwrap();
    let cd = vec![(1, c(&base))];
    let ro = vec![(1, c(&rerun))];
    let lat = |checks: &[curvdem_harness::compare::Check]| checks.iter().find(|k| k.quantity.starts_with("σlat") && k.quantity.contains("full")).unwrap().clone();
    let (ok, _) = compare_model("LS1", &cd, &ro, &[("yade", ro.clone())]);
    let (bad, _) = compare_model("LS1", &cd, &ro, &[("yade", vec![(1, c(&var))])]);
    assert!(lat(&ok).pass(), "{:?}", lat(&ok));
    assert!(!lat(&bad).pass() && lat(&bad).value > 0.03, "{:?}", lat(&bad));
}

/// Case 6 (the Hertz–Mindlin chain of curved contacts; curvdem only, no external program):
/// every chain check passes for curvdem as it is, and fails for each of the three variants that
/// act only in curved contacts — `paper-fit` (`Method::Paper`: kn off by 1.1e-5–1.5e-5 against
/// tolerances 2e-7–5e-6), `curvature-other-point` (each body's curvature at the other body's
/// contact point: ρ off by 9e-3–2.8, kn by 4e-3–0.12) and `antoine-fit-as-printed` (ERRATA 4:
/// kn off by 1.1e-4–4.5e-3 outside the near-circular group). Contact detection is the same in
/// all four runs.
#[test]
fn curved_chain_checks_catch_the_curved_variants() {
    use curvdem_harness::cases::curved::{checks, measure, spec};
    let pairs = spec::pairs().unwrap();
    assert_eq!(pairs.len(), spec::UNIT_KEPT + spec::DEM_ROWS);
    let run = |p: Perturbation| checks(&pairs, &measure(&pairs, p));
    let base = run(Perturbation::None);
    assert_eq!(base.len(), 4 * 9);
    let failing: Vec<String> = base.iter().filter(|c| !c.pass()).map(|c| c.failure_line()).collect();
    assert!(failing.is_empty(), "unperturbed: {failing:?}");
    for (p, quantity) in [(Perturbation::PaperFit, "kn"), (Perturbation::CurvatureOtherPoint, "ρI"), (Perturbation::AntoineFitAsPrinted, "kn")] {
        let var = run(p);
        let caught: Vec<&str> = var.iter().filter(|c| !c.pass()).map(|c| c.case.as_str()).collect();
        assert!(!caught.is_empty(), "{} caught by no chain check", p.name());
        let by_quantity = var.iter().filter(|c| c.quantity.starts_with(quantity) && !c.pass()).count();
        assert!(by_quantity >= 3, "{}: only {by_quantity} groups fail {quantity}: {var:?}", p.name());
        for (b, v) in base.iter().zip(&var).filter(|(b, _)| b.quantity.starts_with('δ') || b.quantity.starts_with("normal") || b.quantity.starts_with("surface")) {
            assert_eq!(b.value, v.value, "{} changed contact detection: {}", p.name(), b.quantity);
        }
    }
}
