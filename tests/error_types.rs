//! The errors of the laboratory, the harness and the CLI are typed: a refusal carries the
//! field, its value and its valid range (or the path, or every differing input) as data, and
//! its message is the one the CLI prints. Each check names the variant it expects, so an error
//! that lost its fields (a plain message) fails it.

use std::collections::BTreeMap;
use std::path::PathBuf;

use curvdem_lab::checkpoint::{self, Manifest};
use curvdem_lab::scene::RunScene;
use curvdem_lab::Error;

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("error_types").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_scene_value_out_of_range_carries_field_value_and_range() {
    let text = "[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2e-3, 2e-3, 2e-3]\n[particles]\ngrid = { n = [2, 2, 2], r0 = 3e-4, seed = 1 }\ndensity = 2650e6\n[model]\nkind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.7\n[run]\nsteps = 1\ndt_fraction = 0.5\n";
    let scene: RunScene = toml::from_str(text).unwrap();
    let e = scene.params().unwrap_err();
    match &e {
        Error::Range { field, value, range } => {
            assert_eq!(field, "model.poisson");
            assert_eq!(value, "0.7");
            assert!(range.contains("poisson"), "the kernel's name `nu` is replaced by the scene key: {range}");
        }
        other => panic!("expected Error::Range, got {other:?}"),
    }
    assert_eq!(e.to_string(), "model.poisson = 0.7: valid range is 0 <= poisson <= 0.5");
}

#[test]
fn a_missing_checkpoint_is_an_io_error_with_its_path() {
    let p = dir("io").join("absent.ckpt.json");
    let _ = std::fs::remove_file(&p);
    let e = checkpoint::load(&p).unwrap_err();
    match &e {
        Error::Io { op, path, source } => {
            assert_eq!(*op, "reading");
            assert_eq!(path, &p);
            assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
        }
        other => panic!("expected Error::Io, got {other:?}"),
    }
    assert!(e.to_string().starts_with(&format!("reading {}: ", p.display())), "{e}");
}

#[test]
fn resuming_with_other_inputs_lists_every_difference() {
    let inputs = |steps: &str, seed: &str| BTreeMap::from([("run.steps".to_string(), steps.to_string()), ("grid.seed".to_string(), seed.to_string())]);
    let run = Manifest::new("run", inputs("10", "1"));
    let now = Manifest::new("run", inputs("20", "2"));
    let file = PathBuf::from("run.ckpt.json");
    match run.check_resume(&now, &file, &[]).unwrap_err() {
        Error::InputsDiffer { file: f, differences } => {
            assert_eq!(f, file);
            assert_eq!(differences, ["grid.seed: 1 in the run, 2 now", "run.steps: 10 in the run, 20 now"]);
        }
        other => panic!("expected Error::InputsDiffer, got {other:?}"),
    }
    // An ignored key is not a difference.
    match run.check_resume(&now, &file, &["run.steps"]).unwrap_err() {
        Error::InputsDiffer { differences, .. } => assert_eq!(differences, ["grid.seed: 1 in the run, 2 now"]),
        other => panic!("expected Error::InputsDiffer, got {other:?}"),
    }
}

#[test]
fn a_kernel_error_is_carried_not_restated() {
    // The kernel's own error, wrapped: the lab adds no second copy of its fields.
    let e = curvdem_lab::world_rig::mass_properties(&curvdem_kernels::shape::Shape::Sphere(curvdem_kernels::shape::Sphere { radius: 1e-3 }), -1.0).unwrap_err();
    assert!(matches!(e, Error::Kernel(curvdem_kernels::Error::InvalidParameter { .. })), "{e:?}");
}

#[test]
fn a_missing_program_names_it() {
    match curvdem_harness::run::require("curvdem-no-such-program").unwrap_err() {
        curvdem_harness::Error::CodeMissing { program } => assert_eq!(program, "curvdem-no-such-program"),
        other => panic!("expected CodeMissing, got {other:?}"),
    }
}

#[test]
fn a_cli_row_error_names_row_and_column() {
    let k = curvdem::cli::eval_kernel("elliptic", curvdem_kernels::Method::Accurate).unwrap();
    let mut out = Vec::new();
    let e = curvdem::cli::csv_eval::run_csv(k.as_ref(), "m\n0.5\n1.5\n".as_bytes(), &mut out).unwrap_err();
    match &e {
        curvdem::cli::Error::Row { row, source } => {
            assert_eq!(*row, 2);
            assert!(matches!(**source, curvdem::cli::Error::Column { ref column, .. } if column == "m"), "{source:?}");
        }
        other => panic!("expected Error::Row, got {other:?}"),
    }
    assert!(e.to_string().starts_with("row 2: column `m`: invalid 1.5: valid range is"), "{e}");
}
