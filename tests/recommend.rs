//! `curvdem recommend` on the committed measurement tables (`reference/charts/models_study.csv`,
//! `method_study.csv`, `dt_study.csv`, embedded in the binary). The expected answers were read
//! off the tables by hand (numbers in each test's comment); when the tables are regenerated,
//! these tests say whether the answers moved.

mod common;

use common::curvdem_with_input;

fn recommend(scene: &str, args: &[&str]) -> (i32, String, String) {
    let path = format!("{}/reference/lab/recommend/{scene}", env!("CARGO_MANIFEST_DIR"));
    let mut a = vec!["recommend", path.as_str()];
    a.extend_from_slice(args);
    curvdem_with_input(&a, "")
}

/// The line naming the answer.
fn answer(out: &str) -> &str { out.lines().find(|l| l.starts_with("use ")).unwrap_or("") }

/// G1 and G3 at 300 grains, q/p. At 0.1: HM at the critical step — the dt study's bound
/// |Δ q/p| <= 0.0199 + 0.0318 = 0.052 at 1.23 / 3.15 = 0.39 of the cost for G1, 0.0166 + 0.0170
/// = 0.034 at 13.1 / 37.2 = 0.35 for G3 — is cheaper than LS1 at its own step (G1 0.166 over
/// three seeds, above 0.1; G3 0.087 at 0.55). At 0.02 nothing cheaper qualifies (smallest:
/// HM at 0.35 of the step, G1 0.047, G3 0.031) and the answer is the reference.
/// Fails for the most expensive choice (G1 at 0.1: LS1, the dearest below 1) or the
/// reference's share of the dt bound left out (G3 at 0.02 would then take HM at 1.0, 0.0166).
#[test]
fn g1_and_g3_at_a_loose_and_a_tight_tolerance() {
    let (c, out, err) = recommend("g1-300.toml", &["--tolerance", "0.1"]);
    assert_eq!(c, 0, "{err}");
    assert_eq!(answer(&out), "use HM, accurate kernels, dt = 1.000 of its critical step", "{out}");
    assert!(out.contains("5.165e-2") && out.contains("cost 0.39×"), "{out}");
    let (_, out, _) = recommend("g3-300.toml", &["--tolerance", "0.1"]);
    assert_eq!(answer(&out), "use HM, accurate kernels, dt = 1.000 of its critical step", "{out}");
    assert!(out.contains("3.358e-2") && out.contains("cost 0.35×"), "{out}");
    for g in ["g1-300.toml", "g3-300.toml"] {
        let (_, out, _) = recommend(g, &["--tolerance", "0.02"]);
        assert_eq!(answer(&out), "use HM, accurate kernels, dt = 0.200 of its critical step (the reference, cost 1.00)", "{out}");
        assert!(out.contains("no cheaper measured choice stays within 0.02"), "{out}");
    }
}

/// The coordination number, where the dt study has no measurement: LS1 at its own step is the
/// answer for G1 at 0.15 (largest |ΔZ| over three seeds 0.140, cost 0.78); G3 at 0.2 and at
/// 0.15 takes kinematic contact reuse at 1e-4 rad (`method_study.csv`: 0.140 at 0.53, cheaper
/// than LS1's 0.167 at 0.55 since the kept contacts keep the HM law's factors — before that,
/// 0.71, and LS1 was G3's answer at 0.2; the paper's kernels, 0.167, are above 0.15). Fails if
/// Z read q/p's column (G3 at 0.15 would then take HM at the critical step, whose q/p bound is
/// 0.034 at 0.35).
#[test]
fn coordination_number_answers_are_the_models() {
    let (_, out, _) = recommend("g3-300.toml", &["--tolerance", "0.2", "--quantity", "z"]);
    assert_eq!(answer(&out), "use HM, accurate kernels, contact reuse 1e-4 rad ([solver] reuse_angle), dt = 0.200 of its critical step", "{out}");
    assert!(out.contains("cost 0.53×"), "{out}");
    let (_, out, _) = recommend("g1-300.toml", &["--tolerance", "0.15", "--quantity", "z"]);
    assert_eq!(answer(&out), "use LS1, dt = 0.200 of its critical step", "{out}");
    let (_, out, _) = recommend("g3-300.toml", &["--tolerance", "0.15", "--quantity", "z"]);
    assert_eq!(answer(&out), "use HM, accurate kernels, contact reuse 1e-4 rad ([solver] reuse_angle), dt = 0.200 of its critical step", "{out}");
}

/// The paper's scene (5000 grains to εz = 40 %) lies outside the measured region: a warning for
/// the particle count and one for the strain. Fails with the strain check removed (run); the
/// particle-count check removed fails `curvdem_lab::recommend`'s unit test.
#[test]
fn a_scene_outside_the_measured_region_is_warned_about() {
    let path = format!("{}/reference/lab/campaign/g1-5000-s1/scene.toml", env!("CARGO_MANIFEST_DIR"));
    let (c, out, err) = curvdem_with_input(&["recommend", &path, "--tolerance", "0.1"], "");
    assert_eq!(c, 0, "{err}");
    assert!(out.contains("warning: outside the measured region: 5000 particles"), "{out}");
    assert!(out.contains("warning: outside the measured region: protocol.final_strain 0.4"), "{out}");
    let (_, inside, _) = recommend("g1-300.toml", &["--tolerance", "0.1"]);
    assert!(!inside.contains("warning"), "{inside}");
}

/// A tolerance that is not positive and finite, or an unknown quantity, is an error naming it.
#[test]
fn bad_flags_are_refused_naming_the_field() {
    for t in ["--tolerance=0", "--tolerance=-1", "--tolerance=inf", "--tolerance=NaN"] {
        let (c, _, err) = recommend("g1-300.toml", &[t]);
        assert_ne!(c, 0);
        assert!(err.contains("tolerance") && err.contains("0 < tolerance < inf"), "{t}: {err}");
    }
    let (c, _, err) = recommend("g1-300.toml", &["--tolerance", "0.1", "--quantity", "pq"]);
    assert_ne!(c, 0);
    assert!(err.contains("quantity") && err.contains("qp, ev, z or fn"), "{err}");
}

/// A `curvdem run` scene is refused with what recommend answers for, not a parse error about
/// its first table (the error before: "unknown field `box`").
#[test]
fn a_run_scene_is_refused_saying_what_is_measured() {
    let path = format!("{}/reference/scenes/superellipsoids_8.toml", env!("CARGO_MANIFEST_DIR"));
    let (c, _, err) = curvdem_with_input(&["recommend", path.as_str(), "--tolerance", "0.1"], "");
    assert_ne!(c, 0);
    assert!(err.contains("superellipsoids_8.toml") && err.contains("`curvdem run` scene") && err.contains("G1–G3") && !err.contains("unknown field"), "{err}");
}
