//! Runs the two-sphere Hertz–Mindlin sweep in YADE and LIGGGHTS (a few overlaps) and requires
//! every closed-form check to pass. A missing program fails the test with its name.

use curvdem_harness::cases::two_sphere::spec::{closed_form, normal_sweep};
use curvdem_harness::cases::two_sphere::yade::YadeOptions;
use curvdem_harness::tol::CLOSED_FORM_REL;
use curvdem_kernels::law::ContactLaw;

fn out_dir(name: &str) -> std::path::PathBuf {
    let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn hm_sweep_yade_and_liggghts_match_closed_form() {
    let c = normal_sweep(ContactLaw::HM_QUARTZ, 4);
    let dir = out_dir("crosscheck_two_sphere");
    let y = curvdem_harness::cases::two_sphere::yade::run_sweep(&dir, &c, YadeOptions { avoid_granular_ratcheting: true }, "t_yade").unwrap();
    let l = curvdem_harness::cases::two_sphere::liggghts::run_sweep(&dir, &c, "t_liggghts").unwrap();
    for (code, t, arm_mid) in [("yade", &y, false), ("liggghts", &l, true)] {
        assert_eq!(t.samples.len(), c.deltas.len());
        for (i, s) in t.samples.iter().enumerate() {
            let cf = closed_form(&c.model, c.r1, c.r2, s.delta).unwrap();
            let arm = if arm_mid { c.r2 - 0.5 * s.delta } else { c.r2 };
            let ks = s.ft / (c.omega(i) * c.dt * arm);
            assert!(((s.fn_ - cf.fn_) / cf.fn_).abs() <= CLOSED_FORM_REL, "{code} Fn at δ = {:e}", s.delta);
            assert!(((ks - cf.ks) / cf.ks).abs() <= CLOSED_FORM_REL, "{code} ks at δ = {:e}", s.delta);
        }
    }
}

#[test]
fn missing_program_is_an_error_naming_it() {
    let dir = out_dir("crosscheck_missing");
    let e = curvdem_harness::run::run_logged("curvdem-no-such-program", &[], &dir, "x.log").unwrap_err().to_string();
    assert!(e.contains("curvdem-no-such-program"), "{e}");
}
