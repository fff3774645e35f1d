//! The curvdem DEM loop on the two-sphere tangential path (kinematically driven spheres) against
//! the replay of its documented rule: force history or displacement history, lever arm to the
//! mid-plane contact point. Needs no external program.

use curvdem_harness::cases::two_sphere::curvdem::run_path;
use curvdem_harness::cases::two_sphere::spec::{replay_tangential, tangential_path, Arm, History, TangentialDef};
use curvdem_harness::compare::max_rel_peak;
use curvdem_harness::tol::PATH_REL;
use curvdem_kernels::law::tangential::TangentialHistory;
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::LinearSpring;

#[test]
fn curvdem_path_follows_its_documented_tangential_rules() {
    for model in [ContactLaw::HM_QUARTZ, ContactLaw::LinearSpring(LinearSpring::LS1)] {
        let c = tangential_path(model, 100);
        let omegas: Vec<f64> = c.stages.iter().flat_map(|s| std::iter::repeat(s.omega2).take(s.steps)).collect();
        for (mode, history) in [(TangentialHistory::Force, History::Force), (TangentialHistory::Displacement, History::Displacement)] {
            let t = run_path(&c, mode).unwrap();
            let deltas: Vec<f64> = t.samples.iter().map(|s| s.delta).collect();
            let ft: Vec<f64> = t.samples.iter().map(|s| s.ft).collect();
            let own = replay_tangential(&c.model, c.r1, c.r2, c.mu, c.dt, TangentialDef { history, arm: Arm::MidPlane }, &deltas, &omegas).unwrap();
            let e = max_rel_peak(&ft, &own);
            assert!(e <= PATH_REL, "{} {mode:?}: {e:e}", model.family());
            // the other rule is far away on HM (the hold stages change δ): the test can fail
            let other = match history { History::Force => History::Displacement, History::Displacement => History::Force };
            let alt = replay_tangential(&c.model, c.r1, c.r2, c.mu, c.dt, TangentialDef { history: other, arm: Arm::MidPlane }, &deltas, &omegas).unwrap();
            if let ContactLaw::HertzMindlin { .. } = model {
                assert!(max_rel_peak(&ft, &alt) > 1e3 * PATH_REL, "rules indistinguishable");
            }
        }
    }
}
