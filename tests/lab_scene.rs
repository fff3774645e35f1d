//! Scene files and the command-line overrides.

use curvdem::cli::lab::{scene_from_args, TriaxialArgs};
use curvdem_lab::protocol::Loading;
use curvdem_lab::specimen::Group;
use curvdem_lab::triaxial::{ModelName, TriaxialScene};
use std::path::PathBuf;

fn reference(name: &str) -> PathBuf { PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reference/lab").join(name) }

#[test]
fn paper_toml_is_the_default_scene() {
    let s = TriaxialScene::from_toml(&std::fs::read_to_string(reference("paper.toml")).unwrap()).unwrap();
    assert_eq!(s, TriaxialScene::default());
    assert_eq!(TriaxialScene::from_toml(&TriaxialScene::default().to_toml()).unwrap(), TriaxialScene::default());
}

/// The defaults against the paper's own numbers, typed here from its text (Zhao, Evans & Zhou
/// 2018: Table 2, and the preparation and loading paragraphs), not from the code: catches a
/// default that drifts from the paper while `paper.toml` is regenerated along with it.
#[test]
fn defaults_are_the_papers_values() {
    let s = TriaxialScene::default();
    let m = &s.material;
    // Table 2: density 2650 × 10^6 kg/m³ (scaled), ν = 0.31, G of quartz 29 GPa, LS1 Kn = ks =
    // 3 × 10^5 N/m, LS2 3 × 10^4 N/m, μ = 0.3; text: local damping 0.3, wall Kn = 10^6 N/m.
    assert_eq!((m.density, m.poisson, m.shear_modulus, m.ls1, m.ls2, m.friction), (2650e6, 0.31, 29e9, 3e5, 3e4, 0.3));
    assert_eq!((m.local_damping, m.wall_kn), (0.3, 1e6));
    // Preparation: about 5000 particles at an initial void ratio of 0.6, σ0 = 100 kPa.
    assert_eq!((s.particles, s.protocol.initial_void_ratio, s.protocol.confining), (5000, 0.6, 1e5));
    // Loading: 0.01/s to 40 % axial strain; the constant-b tests (Fig. 13) at b0 = 0.5.
    assert_eq!((s.protocol.strain_rate, s.protocol.final_strain, s.protocol.b), (0.01, 0.4, 0.5));
    assert_eq!(s.models, vec![ModelName::HM, ModelName::LS1, ModelName::LS2]);
}

#[test]
fn demo_toml_is_the_embedded_demo() {
    let s = TriaxialScene::from_toml(&std::fs::read_to_string(reference("demo.toml")).unwrap()).unwrap();
    assert_eq!(s, TriaxialScene::demo());
    assert_eq!(s.particles, 500);
    assert_eq!(s.models, vec![ModelName::HM, ModelName::LS1]);
}

#[test]
fn unknown_keys_and_bad_values_are_errors_naming_the_field() {
    assert!(TriaxialScene::from_toml("particels = 10").unwrap_err().to_string().contains("particels"));
    let e = TriaxialScene::from_toml("[protocol]\nstrain_rate = -1.0").unwrap_err().to_string();
    assert!(e.contains("strain_rate"), "{e}");
    let e = TriaxialScene::from_toml("[material]\npoisson = 0.7").unwrap_err().to_string();
    assert!(e.contains("poisson") && e.contains("0.5"), "{e}");
    assert!(TriaxialScene::from_toml("models = []").unwrap_err().to_string().contains("models"));
}

#[test]
fn flags_override_the_scene_file() {
    let a = TriaxialArgs {
        scene: Some(reference("demo.toml")),
        group: Some("g3".into()),
        model: vec!["LS2".into()],
        loading: vec!["extension".into(), "constant-b".into()],
        particles: Some(42),
        ..TriaxialArgs::default()
    };
    let s = scene_from_args(&a).unwrap();
    assert_eq!((s.group, s.particles), (Group::G3, 42));
    assert_eq!(s.models, vec![ModelName::LS2]);
    assert_eq!(s.loadings, vec![Loading::Extension, Loading::ConstantB]);
    assert_eq!(s.protocol.final_strain, 0.10);
    let bad = TriaxialArgs { model: vec!["LS3".into()], ..TriaxialArgs::default() };
    assert!(scene_from_args(&bad).unwrap_err().to_string().contains("LS3"));
}

#[test]
fn preparation_study_scenes_differ_from_the_paper_scene_only_in_their_switches() {
    let k = TriaxialScene::from_toml(&std::fs::read_to_string(reference("prep-overlap.toml")).unwrap()).unwrap();
    assert_eq!((k.protocol.prep_friction, k.protocol.prep_overlap_limit), (Some(0.0), Some(0.5)));
    let mut back = k.clone();
    back.protocol.prep_friction = None;
    back.protocol.prep_overlap_limit = None;
    back.protocol.gas_stress_cap = TriaxialScene::default().protocol.gas_stress_cap;
    assert_eq!(back, TriaxialScene::default());
    let f = TriaxialScene::from_toml(&std::fs::read_to_string(reference("prep-frictionless.toml")).unwrap()).unwrap();
    let mut back = f.clone();
    assert_eq!(f.protocol.prep_friction, Some(0.0));
    back.protocol.prep_friction = None;
    assert_eq!(back, TriaxialScene::default());
    // Round trip keeps the switches.
    assert_eq!(TriaxialScene::from_toml(&k.to_toml()).unwrap(), k);
    let e = TriaxialScene::from_toml("[protocol]\nprep_overlap_limit = 1.5").unwrap_err().to_string();
    assert!(e.contains("prep_overlap_limit") && e.contains("<= 1"), "{e}");
    let e = TriaxialScene::from_toml("[protocol]\nprep_friction = -0.1").unwrap_err().to_string();
    assert!(e.contains("prep_friction"), "{e}");
}

#[test]
fn the_hm_method_is_a_scene_choice_that_reaches_the_contact_law() {
    use curvdem_kernels::Method;
    use curvdem_lab::triaxial::ModelName;
    let paper = TriaxialScene::from_toml("[material]\nhm_method = \"paper\"").unwrap();
    assert_eq!(paper.material.model(ModelName::HM).method(), Method::Paper);
    assert_eq!(paper.params(ModelName::HM).model.method(), Method::Paper);
    // the manifest lists it when chosen, and not at its default (runs made before it resume)
    let listed = |s: &TriaxialScene| curvdem_lab::triaxial::manifest(s).unwrap().inputs.contains_key("material.hm_method");
    assert!(listed(&paper));
    assert!(!listed(&TriaxialScene::default()));
    assert_eq!(TriaxialScene::default().material.model(ModelName::HM).method(), Method::Accurate);
    let e = TriaxialScene::from_toml("[material]\nhm_method = \"papr\"").unwrap_err().to_string();
    assert!(e.contains("papr") && e.contains("hm_method"), "{e}");
}
