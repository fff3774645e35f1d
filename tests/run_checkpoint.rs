//! Checkpoint/restart: a run killed mid-way resumes and finishes bit-identically to an
//! uninterrupted one; a bad scene is refused with the field named.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use curvdem_lab::{checkpoint, scene};

fn scene_text(steps: u64, ckpt: bool) -> String {
    let mut s = String::from(
        r#"[box]
lo = [0.0, 0.0, 0.0]
hi = [2.64e-3, 2.64e-3, 2.64e-3]
[particles]
grid = { n = [4, 4, 4], r0 = 3e-4, seed = 7 }
density = 2650e6
[model]
kind = "hm"
shear_modulus = 29e9
poisson = 0.31
friction = 0.5
[walls]
control = ["stress:1e5", "stress:1e5", "stress:1e5", "stress:1e5", "stress:2e5", "stress:2e5"]
servo_max_velocity = 0.01
[run]
"#,
    );
    s.push_str(&format!("steps = {steps}\ndt_fraction = 0.4\noutput = \"final.csv\"\n"));
    if ckpt {
        s.push_str("checkpoint = \"run.ckpt.json\"\ncheckpoint_every = 500\n");
    }
    s
}

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn restored_world_continues_bit_identically() {
    let d = dir("ckpt_lib");
    let p = d.join("s.toml");
    std::fs::write(&p, scene_text(2000, false)).unwrap();
    let sc = scene::RunScene::load(&p).unwrap();
    let mut a = sc.build(&d).unwrap();
    sc.set_dt(&mut a).unwrap();
    let mut b = a.clone();
    a.step(2000).unwrap();
    b.step(1000).unwrap();
    checkpoint::save(&b, &d.join("b.json")).unwrap();
    drop(b);
    let mut b = checkpoint::load(&d.join("b.json")).unwrap();
    b.step(1000).unwrap();
    assert_eq!(checkpoint::to_json(&a).unwrap(), checkpoint::to_json(&b).unwrap());
    assert!(!a.contacts().is_empty(), "the run must be loaded for the test to mean anything");
}

#[test]
fn killed_run_resumes_bit_identically() {
    let exe = env!("CARGO_BIN_EXE_curvdem");
    let steps = 40_000;
    // uninterrupted
    let d1 = dir("ckpt_full");
    std::fs::write(d1.join("s.toml"), scene_text(steps, false)).unwrap();
    let st = Command::new(exe).arg("run").arg(d1.join("s.toml")).output().unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    // killed as soon as the first checkpoint exists, then resumed
    let d2 = dir("ckpt_killed");
    std::fs::write(d2.join("s.toml"), scene_text(steps, true)).unwrap();
    let mut child = Command::new(exe).arg("run").arg(d2.join("s.toml")).spawn().unwrap();
    let t0 = Instant::now();
    while !d2.join("run.ckpt.json").exists() && t0.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!d2.join("final.csv").exists(), "the run finished before it could be killed");
    let ck = checkpoint::load(&d2.join("run.ckpt.json")).unwrap();
    assert!(ck.steps() < steps, "checkpoint at {} of {steps}", ck.steps());
    let st = Command::new(exe).arg("run").arg("--resume").arg(d2.join("s.toml")).output().unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    let a = std::fs::read(d1.join("final.csv")).unwrap();
    let b = std::fs::read(d2.join("final.csv")).unwrap();
    assert!(a == b, "resumed output differs from the uninterrupted one");
}

#[test]
fn bad_scene_names_the_field_and_range() {
    let d = dir("bad_scene");
    let cases = [
        ("poisson = 0.31", "poisson = 0.7", "model.poisson = 0.7: valid range is 0 <= poisson <= 0.5"),
        ("friction = 0.5", "friction = -1.0", "model.friction = -1: valid range is 0 <= friction < inf"),
        ("dt_fraction = 0.4", "dt_fraction = 1.5", "run.dt_fraction = 1.5: valid range is 0 < dt_fraction <= 1"),
        ("kind = \"hm\"", "kind = \"xx\"", "model.kind"),
        ("density = 2650e6", "density = -1.0", "particles.density"),
        ("\"stress:2e5\", \"stress:2e5\"", "\"stress:2e5\"", "walls.control: 5 entries"),
    ];
    for (from, to, expect) in cases {
        let p = d.join("s.toml");
        std::fs::write(&p, scene_text(10, false).replace(from, to)).unwrap();
        let e = scene::run(&p, false).err().unwrap_or_else(|| panic!("`{to}` accepted")).to_string();
        assert!(e.contains(expect), "`{to}`: got `{e}`, want `{expect}`");
    }
    // a time step above the critical one is refused unless forced
    let p = d.join("s.toml");
    std::fs::write(&p, scene_text(10, false).replace("dt_fraction = 0.4", "dt = 1.0")).unwrap();
    let e = scene::run(&p, false).err().unwrap().to_string();
    assert!(e.contains("run.dt = 1: valid range is 0 < dt <= critical time step"), "{e}");
}
