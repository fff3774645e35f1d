//! Nothing lost on resume: `curvdem run` and `curvdem triaxial` killed at seeded random steps
//! (the `CURVDEM_ABORT_AT_STEP` hook: `std::process::abort()` at step N, as a SIGKILL would)
//! and resumed give byte-identical outputs; resuming with different inputs, with missing or
//! edited records, or from a corrupt checkpoint is refused naming the file and the field; a
//! directory with results is refused without `--force`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use curvdem_lab::rng::SplitMix;

const EXE: &str = env!("CARGO_BIN_EXE_curvdem");

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("resume_integrity").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn curvdem(args: &[&str], abort_at: Option<u64>) -> Output {
    let mut c = Command::new(EXE);
    c.args(args);
    match abort_at {
        Some(n) => c.env("CURVDEM_ABORT_AT_STEP", n.to_string()),
        None => c.env_remove("CURVDEM_ABORT_AT_STEP"),
    };
    c.output().unwrap()
}

fn ok(o: &Output) -> String {
    assert!(o.status.success(), "failed:\n{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn err(o: &Output) -> String {
    assert!(!o.status.success(), "accepted:\n{}", String::from_utf8_lossy(&o.stdout));
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Every file of `a` (recursively) exists in `b` with the same bytes, and vice versa.
fn same_tree(a: &Path, b: &Path) {
    let list = |d: &Path| {
        let mut v: Vec<PathBuf> = Vec::new();
        let mut stack = vec![d.to_path_buf()];
        while let Some(x) = stack.pop() {
            for e in std::fs::read_dir(&x).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() { stack.push(p) } else { v.push(p.strip_prefix(d).unwrap().to_path_buf()) }
            }
        }
        v.sort();
        v
    };
    let (la, lb) = (list(a), list(b));
    assert_eq!(la, lb, "different files");
    for f in &la {
        assert!(std::fs::read(a.join(f)).unwrap() == std::fs::read(b.join(f)).unwrap(), "{} differs", f.display());
    }
}

// ------------------------------------------------------------------ curvdem run

const RUN_STEPS: u64 = 3000;

fn run_scene(steps: u64) -> String {
    format!(
        r#"[box]
lo = [0.0, 0.0, 0.0]
hi = [2.64e-3, 2.64e-3, 2.64e-3]
[particles]
grid = {{ n = [4, 4, 3], r0 = 3e-4, seed = 7 }}
density = 2650e6
[model]
kind = "hm"
shear_modulus = 29e9
poisson = 0.31
friction = 0.5
[walls]
control = ["stress:1e5", "stress:1e5", "stress:1e5", "stress:1e5", "stress:2e5", "stress:2e5"]
[run]
steps = {steps}
dt_fraction = 0.4
output = "final.csv"
checkpoint = "run.ckpt.json"
checkpoint_every = 250
"#
    )
}

/// Catches: a resume that loses or repeats steps or restores the state incompletely (e.g.
/// without the contact histories: final.csv and the checkpoint differ), and one that
/// quietly starts again from step 0 (the last invocation must run fewer steps than the run).
#[test]
fn run_killed_at_random_steps_resumes_byte_identically() {
    let a = dir("run_straight");
    std::fs::write(a.join("s.toml"), run_scene(RUN_STEPS)).unwrap();
    ok(&curvdem(&["run", a.join("s.toml").to_str().unwrap(), "--quiet"], None));
    let mut rng = SplitMix::new(0x5eed_0013);
    for trial in 0..3 {
        let b = dir(&format!("run_killed_{trial}"));
        std::fs::write(b.join("s.toml"), run_scene(RUN_STEPS)).unwrap();
        let s = b.join("s.toml");
        let mut kills = 0;
        let mut step = 0u64;
        loop {
            // the next kill somewhere in the rest of the run
            step += 1 + (rng.next() * (RUN_STEPS as f64 / 2.0)) as u64;
            let resume = kills > 0;
            let mut args = vec!["run", s.to_str().unwrap(), "--quiet"];
            if resume { args.push("--resume") }
            if step >= RUN_STEPS {
                let out = ok(&curvdem(&args, None));
                let here: u64 = out.split("(this run ").nth(1).and_then(|x| x.split(')').next()).and_then(|x| x.parse().ok()).unwrap();
                assert!(here < RUN_STEPS, "trial {trial}: the resumed invocation ran {here} steps, from scratch");
                break;
            }
            let o = curvdem(&args, Some(step));
            assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains(&format!("aborting at step {step}")), "trial {trial}: not killed at {step}");
            kills += 1;
        }
        assert!(kills >= 1);
        same_tree(&a, &b);
    }
}

/// Catches: `--resume` that ignores a changed `[model]` (the reproducer: exit 0 with the old
/// model's output), a changed particle CSV, or a run output that is silently overwritten.
#[test]
fn run_refuses_changed_inputs_and_existing_outputs() {
    let d = dir("run_refuse");
    let s = d.join("s.toml");
    std::fs::write(&s, run_scene(1000)).unwrap();
    let sp = s.to_str().unwrap();
    ok(&curvdem(&["run", sp, "--quiet"], None));
    let e = err(&curvdem(&["run", sp, "--quiet"], None));
    assert!(e.contains("run.output") && e.contains("--force"), "{e}");
    ok(&curvdem(&["run", sp, "--quiet", "--force"], None));
    for (from, to, field) in [("poisson = 0.31", "poisson = 0.3", "model.poisson: 0.31 in the run, 0.3 now"), ("kind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.31", "kind = \"ls\"\nkn = 3e5", "model.kind"), ("density = 2650e6", "density = -1.0", "particles.density")] {
        std::fs::write(&s, run_scene(1000).replace(from, to)).unwrap();
        let e = err(&curvdem(&["run", sp, "--quiet", "--resume"], None));
        assert!(e.contains("refusing to resume") && e.contains(field), "`{to}`: {e}");
    }
    // more steps: the run continues from its checkpoint
    std::fs::write(&s, run_scene(1500)).unwrap();
    let out = ok(&curvdem(&["run", sp, "--quiet", "--resume"], None));
    assert!(out.contains("steps 1500 (this run 500)"), "{out}");
}

/// Catches: the unvalidated restore of the reproducers (a shortened `mass` or `hist` panicked
/// in the step; a shortened `pos` ran with 35 of 36 particles; a negative radius or
/// `local_damping = 5` ran), and errors that do not name the file.
#[test]
fn corrupt_checkpoints_are_refused_naming_file_and_field() {
    let d = dir("run_corrupt");
    let s = d.join("s.toml");
    std::fs::write(&s, run_scene(500)).unwrap();
    let sp = s.to_str().unwrap();
    ok(&curvdem(&["run", sp, "--quiet"], None));
    let ck = d.join("run.ckpt.json");
    let good: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&ck).unwrap()).unwrap();
    assert!(!good["world"]["hist"].as_array().unwrap().is_empty(), "the checkpoint must have pairs for the hist case to mean anything");
    type Edit = fn(&mut serde_json::Value);
    let cases: [(&str, Edit, &str); 7] = [
        ("mass", |w| { w["mass"].as_array_mut().unwrap().pop(); }, "field world.mass: invalid length"),
        ("hist", |w| { w["hist"].as_array_mut().unwrap().pop(); }, "field world.hist: invalid length"),
        ("pos", |w| { w["pos"].as_array_mut().unwrap().pop(); }, "field world.pos: invalid length"),
        ("radius", |w| { w["shape"][3]["Sphere"]["radius"] = serde_json::json!(-3e-4); }, "field world.shape[3]: invalid radius = -0.0003"),
        ("local_damping", |w| { w["params"]["local_damping"] = serde_json::json!(5.0); }, "field world.params: invalid local_damping = 5: valid range is 0 <= local_damping < 1"),
        ("pairs", |w| { w["nl"]["pairs"][0] = serde_json::json!([0, 999]); }, "field world.nl.pairs[0]"),
        ("wall_hist", |w| { w["wall_hist"] = serde_json::json!([{"h": [0.0, 0.0, 0.0], "sliding": false}]); }, "field world.wall_hist: invalid length = 1"),
    ];
    for (name, edit, want) in cases {
        let mut v = good.clone();
        edit(&mut v["world"]);
        std::fs::write(&ck, serde_json::to_string(&v).unwrap()).unwrap();
        let e = err(&curvdem(&["run", sp, "--quiet", "--resume"], None));
        assert!(e.contains(&ck.display().to_string()) && e.contains(want), "{name}: {e}");
    }
    // the library loader applies the same validation
    let mut v = good.clone();
    v["world"]["mass"].as_array_mut().unwrap().pop();
    std::fs::write(&ck, serde_json::to_string(&v).unwrap()).unwrap();
    assert!(curvdem_lab::checkpoint::load(&ck).is_err());
    std::fs::write(&ck, serde_json::to_string(&good).unwrap()).unwrap();
    assert!(curvdem_lab::checkpoint::load(&ck).is_ok(), "the unedited checkpoint must load");
}

/// Catches: a run that discovers its output is unwritable only after all its steps.
#[test]
fn unwritable_output_is_refused_before_the_first_step() {
    let d = dir("run_unwritable");
    let s = d.join("s.toml");
    std::fs::write(&s, run_scene(100_000_000).replace("output = \"final.csv\"", "output = \"no/such/dir/final.csv\"")).unwrap();
    let t0 = std::time::Instant::now();
    let e = err(&curvdem(&["run", s.to_str().unwrap(), "--quiet"], None));
    assert!(e.contains("run.output") && e.contains("not writable"), "{e}");
    assert!(t0.elapsed().as_secs() < 30, "refused only after running");
}

// ------------------------------------------------------------------ curvdem triaxial

fn triaxial_scene(d: &Path) -> PathBuf {
    let mut s = curvdem_lab::triaxial::TriaxialScene { particles: 40, models: vec![curvdem_lab::triaxial::ModelName::HM], ..Default::default() };
    s.protocol.final_strain = 0.003;
    s.checkpoint_every = 500;
    let p = d.join("scene-in.toml");
    std::fs::write(&p, s.to_toml()).unwrap();
    p
}

fn triaxial(scene: &Path, out: &Path, extra: &[&str], abort_at: Option<u64>) -> Output {
    let mut a = vec!["triaxial", "--scene", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"];
    a.extend_from_slice(extra);
    curvdem(&a, abort_at)
}

/// Steps of the shear of [`triaxial_scene`] (from its finished state).
fn shear_steps(out: &Path) -> u64 {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("G1-HM-compression.done.json")).unwrap()).unwrap();
    v["state"]["steps"].as_u64().unwrap()
}

/// Catches: records dropped or repeated on resume (the old `filter(step < checkpoint)` after
/// `read_records(..).unwrap_or_default()`), a shear state out of step with the checkpoint,
/// snapshots or summary that differ.
#[test]
fn triaxial_killed_at_random_steps_resumes_byte_identically() {
    let base = dir("tx");
    let scene = triaxial_scene(&base);
    let a = base.join("straight");
    ok(&triaxial(&scene, &a, &[], None));
    let total = shear_steps(&a);
    assert!(total > 2000, "shear of {total} steps: too short to kill");
    let mut rng = SplitMix::new(0x0013_0006);
    for trial in 0..3 {
        let b = base.join(format!("killed_{trial}"));
        let mut step = 0u64;
        let mut kills = 0;
        loop {
            step += 1 + (rng.next() * (total as f64 / 2.0)) as u64;
            let extra: &[&str] = if kills > 0 { &["--resume"] } else { &[] };
            if step >= total {
                ok(&triaxial(&scene, &b, extra, None));
                break;
            }
            let o = triaxial(&scene, &b, extra, Some(step));
            assert!(!o.status.success(), "trial {trial}: not killed at {step}");
            kills += 1;
        }
        assert!(kills >= 1);
        same_tree(&a, &b);
    }
}

/// Steps of the preparation of [`triaxial_scene`]: the sum of prep.csv's `step` column (each
/// row is one phase's step count).
fn prep_steps(out: &Path) -> u64 {
    let mut r = csv::Reader::from_path(out.join("prep.csv")).unwrap();
    let col = r.headers().unwrap().iter().position(|h| h == "step").unwrap();
    r.records().map(|x| x.unwrap()[col].parse::<u64>().unwrap()).sum()
}

/// A preparation killed at seeded random steps (`CURVDEM_ABORT_AT_PREP_STEP`) and resumed
/// from its `G1-prep.ckpt.json` gives a run byte-identical to an uninterrupted one, and more
/// than one checkpoint was taken. Catches: a resumed phase that restarts its step count (the
/// cycle runs longer) or its count of consecutive checks (the consolidation ends later), a
/// prep.csv row lost or repeated, a checkpoint that is not written before the kill (the run
/// restarts from the gas and cannot resume, so every kill would end at the same step).
/// Run: resetting the resumed cursor's step and check counts makes the files differ.
#[test]
fn triaxial_killed_in_preparation_resumes_byte_identically() {
    let base = dir("tx_prep");
    let scene = triaxial_scene(&base);
    let a = base.join("straight");
    ok(&triaxial(&scene, &a, &[], None));
    let total = prep_steps(&a);
    assert!(total > 5000, "preparation of {total} steps: too short to kill");
    let mut rng = SplitMix::new(0x0018_0001);
    let b = base.join("killed");
    let mut step = 0u64;
    let (mut kills, mut resumed_from_checkpoint) = (0, 0u32);
    loop {
        step += 1 + (rng.next() * (total as f64 / 3.0)) as u64;
        let mut c = Command::new(EXE);
        c.args(["triaxial", "--scene", scene.to_str().unwrap(), "--out", b.to_str().unwrap(), "--quiet"]).env_remove("CURVDEM_ABORT_AT_STEP");
        if kills > 0 { c.arg("--resume"); }
        if step >= total {
            ok(&c.env_remove("CURVDEM_ABORT_AT_PREP_STEP").output().unwrap());
            break;
        }
        let o = c.env("CURVDEM_ABORT_AT_PREP_STEP", step.to_string()).output().unwrap();
        assert!(!o.status.success(), "not killed at preparation step {step}");
        resumed_from_checkpoint += b.join("G1-prep.ckpt.json").exists() as u32;
        kills += 1;
    }
    assert!(kills >= 2 && resumed_from_checkpoint >= 2, "{kills} kills, {resumed_from_checkpoint} with a checkpoint");
    assert!(!b.join("G1-prep.ckpt.json").exists(), "the preparation checkpoint is removed once the specimen is consolidated");
    same_tree(&a, &b);
}

/// Catches the reproducers: a resume with a different particle count continuing with the old
/// specimen, deleted or garbled records accepted with a wrong summary, an earlier run's
/// results overwritten or mixed with a new one.
#[test]
fn triaxial_refuses_changed_inputs_lost_records_and_existing_results() {
    let base = dir("tx_refuse");
    let scene = triaxial_scene(&base);
    let out = base.join("rs");
    // killed after a checkpoint
    let o = triaxial(&scene, &out, &[], Some(1200));
    assert!(!o.status.success());
    assert!(out.join("G1-HM-compression.ckpt.json").exists());
    // a different particle count (or seed) is refused, naming the field
    let e = err(&triaxial(&scene, &out, &["--particles", "60", "--seed", "7", "--resume"], None));
    assert!(e.contains("particles: 40 in the run, 60 now") && e.contains("seed: 1 in the run, 7 now"), "{e}");
    // without --resume the directory is refused
    let e = err(&triaxial(&scene, &out, &[], None));
    assert!(e.contains("holds the results of an earlier run") && e.contains("--force"), "{e}");
    // records: deleted, shortened, garbled
    let csv = out.join("G1-HM-compression.csv");
    let full = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = full.lines().collect();
    assert!(lines.len() > 4);
    let shortened = lines[..lines.len() / 2].join("\n") + "\n";
    let garbled = full.replacen(lines[2], &lines[2].replace(',', ";"), 1);
    for (what, content) in [("deleted", None), ("shortened", Some(shortened)), ("garbled", Some(garbled))] {
        match &content {
            None => std::fs::remove_file(&csv).unwrap(),
            Some(c) => std::fs::write(&csv, c).unwrap(),
        }
        let e = err(&triaxial(&scene, &out, &["--resume"], None));
        assert!(e.contains(&csv.display().to_string()), "{what}: {e}");
        std::fs::write(&csv, &full).unwrap();
    }
    // untouched, it resumes
    ok(&triaxial(&scene, &out, &["--resume"], None));
    // --force replaces every result: no file of the earlier run survives
    let old = curvdem_lab::triaxial::result_files(&out);
    assert!(old.iter().any(|f| f == "plots/"));
    std::fs::write(out.join("G1-LS2-compression.csv"), &full).unwrap();
    ok(&triaxial(&scene, &out, &["--force", "--strain", "0.001"], None));
    assert!(!out.join("G1-LS2-compression.csv").exists(), "an earlier run's records survived --force");
}
