//! `[model] method` of a `curvdem run` scene reaches the kernel's contact law: "paper" selects
//! the paper's approximations, "accurate" (or nothing) the accurate kernels; anything else, or
//! a method on a linear-spring model (which has no elliptical kernel), is refused naming the
//! field.

use curvdem_lab::scene::RunScene;
use curvdem_kernels::Method;
use std::path::PathBuf;

const BOX: &str = "[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2.64e-3, 2.64e-3, 2.64e-3]\n";
const GRID: &str = "[particles]\ngrid = { n = [2, 2, 2], r0 = 3e-4, seed = 1 }\ndensity = 2650e6\n";
const HM: &str = "[model]\nkind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.31\n";
const LS: &str = "[model]\nkind = \"ls\"\nkn = 3e5\nks = 3e5\n";
const RUN: &str = "[run]\nsteps = 5\ndt_fraction = 0.5\n";

fn load(name: &str, text: &str) -> curvdem_lab::Result<RunScene> {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scene_method").join(name);
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join("s.toml");
    std::fs::write(&p, text).unwrap();
    RunScene::load(&p)
}

#[test]
fn the_method_reaches_the_contact_law() {
    let paper = load("paper", &format!("{BOX}{GRID}{HM}method = \"paper\"\n{RUN}")).unwrap();
    assert_eq!(paper.params().unwrap().model.method(), Method::Paper);
    let accurate = load("accurate", &format!("{BOX}{GRID}{HM}method = \"accurate\"\n{RUN}")).unwrap();
    assert_eq!(accurate.params().unwrap().model.method(), Method::Accurate);
    let default = load("default", &format!("{BOX}{GRID}{HM}{RUN}")).unwrap();
    assert_eq!(default.params().unwrap().model.method(), Method::Accurate);
}

#[test]
fn a_wrong_or_inapplicable_method_is_refused() {
    let e = load("typo", &format!("{BOX}{GRID}{HM}method = \"papr\"\n{RUN}")).and_then(|s| s.params().map(|_| ())).unwrap_err().to_string();
    assert!(e.contains("model.method") && e.contains("accurate") && e.contains("paper"), "{e}");
    let e = load("ls", &format!("{BOX}{GRID}{LS}method = \"paper\"\n{RUN}")).and_then(|s| s.params().map(|_| ())).unwrap_err().to_string();
    assert!(e.contains("model.method") && e.contains("kind = \"ls\""), "{e}");
}
