//! `scripts/campaign.sh` on a small campaign: a run advanced in pieces — killed mid-shear, its
//! checkpoints packed (gzip) into the campaign's store and unpacked again — ends with records
//! and summary byte-identical to an uninterrupted run, and its checkpoints are removed once it
//! has finished.

use std::path::{Path, PathBuf};
use std::process::Command;

const ARGS: &str = "--group G1 --particles 40 --model HM --strain 0.01 --strain-rate 0.02 --seed 5";

fn root() -> PathBuf { PathBuf::from(env!("CARGO_MANIFEST_DIR")) }

fn advance(campaign: &Path, abort_at: Option<u64>) -> String { advance_with(campaign, abort_at, &[]) }

fn advance_with(campaign: &Path, abort_at: Option<u64>, extra: &[&str]) -> String {
    let mut c = Command::new("bash");
    c.arg(root().join("scripts/campaign.sh")).arg("advance").arg(campaign).args(["--budget", "600"]).args(extra).env("CURVDEM", env!("CARGO_BIN_EXE_curvdem"));
    match abort_at {
        Some(n) => c.env("CURVDEM_ABORT_AT_STEP", n.to_string()),
        None => c.env_remove("CURVDEM_ABORT_AT_STEP"),
    };
    let o = c.output().unwrap();
    assert!(o.status.success(), "campaign.sh: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Every advance line of `cpu.log` (not a `#` note) ends with the git commit of the build that
/// advanced it: the commit of `curvdem --version` (the version the run's manifest records).
/// Caught: a line without it, a line with "unknown" or another build's commit.
fn assert_builds_logged(log: &str, store: &Path) {
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(store.join("manifest.json")).unwrap()).unwrap();
    let version = manifest["version"].as_str().unwrap();
    let commit = version.split("(git ").nth(1).and_then(|c| c.strip_suffix(')')).unwrap_or_else(|| panic!("manifest version {version}"));
    let printed = Command::new(env!("CARGO_BIN_EXE_curvdem")).arg("--version").output().unwrap();
    let printed = String::from_utf8_lossy(&printed.stdout);
    assert!(printed.trim().ends_with(&format!("(git {commit})")), "curvdem --version {printed:?} against the manifest's {version}");
    for l in log.lines().filter(|l| !l.starts_with('#')) {
        assert_eq!(l.split(' ').nth(3), Some(commit), "cpu.log line without the build's commit {commit}: {l:?}");
    }
}

/// `campaign.sh status`'s CPU seconds spent and projected CPU seconds left for run `name`.
fn status_cpu(campaign: &Path, name: &str) -> (f64, f64) {
    let st = Command::new("bash").arg(root().join("scripts/campaign.sh")).arg("status").arg(campaign).output().unwrap();
    let st = String::from_utf8_lossy(&st.stdout);
    let row: Vec<&str> = st.lines().find(|l| l.starts_with(name)).map(|l| l.split_whitespace().collect()).unwrap_or_default();
    let num = |k: usize| row.get(k).and_then(|c| c.parse::<f64>().ok()).unwrap_or_else(|| panic!("status column {k}: {st}"));
    (num(1), num(2))
}

/// A one-run test campaign under a fresh temporary directory: the run `TAG-PID` with `run_args`
/// after a scene of `checkpoint_every = 300`, and the same run done uninterrupted into
/// `BASE/straight` as the reference. Returns (base, name, runs.txt, straight).
fn small_campaign(tag: &str, run_args: &str) -> (PathBuf, String, PathBuf, PathBuf) { small_campaign_with(tag, run_args, true) }

/// [`small_campaign`], with the uninterrupted reference run only if `reference`.
fn small_campaign_with(tag: &str, run_args: &str, reference: bool) -> (PathBuf, String, PathBuf, PathBuf) {
    let base = std::env::temp_dir().join(format!("curvdem-campaign-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).unwrap();
    std::fs::write(base.join("small.toml"), "checkpoint_every = 300\n").unwrap();
    let name = format!("{tag}-{}", std::process::id());
    let args = format!("--scene {} {run_args}", base.join("small.toml").display());
    let campaign = base.join("runs.txt");
    std::fs::write(&campaign, format!("# a test campaign\n{name} {args}\n")).unwrap();
    let straight = base.join("straight");
    if !reference {
        return (base, name, campaign, straight);
    }
    let o = Command::new(env!("CARGO_BIN_EXE_curvdem")).arg("triaxial").args(args.split(' ')).arg("--out").arg(&straight).arg("--quiet").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    (base, name, campaign, straight)
}

/// Caught: a pack that drops the checkpoint (the second advance restarts the shear: the records
/// repeat or the manifest refuses), a pack that keeps records beyond the checkpoint without the
/// resume truncating them (a duplicated row), a non-exact compression (the resumed state
/// differs), a finished run that keeps its checkpoint.
#[test]
fn a_campaign_run_advanced_in_pieces_equals_an_uninterrupted_run() {
    let (base, name, campaign, straight) = small_campaign("small", ARGS);

    // killed after the checkpoint at step 600, before the next: records past it must go
    advance(&campaign, Some(750));
    let store = base.join(&name);
    assert!(store.join("G1-HM-compression.ckpt.json.gz").exists(), "checkpoint packed");
    assert!(!store.join("summary.csv").exists(), "not finished yet");
    // the rest
    let out = advance(&campaign, None);
    assert!(out.contains(&name), "{out}");
    for f in ["G1-HM-compression.csv", "summary.csv", "prep.csv"] {
        let a = std::fs::read(straight.join(f)).unwrap();
        let b = std::fs::read(store.join(f)).unwrap();
        assert!(a == b, "{f} differs from the uninterrupted run");
    }
    assert!(!store.join("G1-HM-compression.ckpt.json.gz").exists(), "a finished run keeps no checkpoint");
    assert!(store.join("G1-HM-compression_end_particles.csv.gz").exists(), "final snapshot kept");
    // a finished run is not advanced again; status says finished
    let again = advance(&campaign, None);
    assert!(!again.contains(&name), "{again}");
    let st = Command::new("bash").arg(root().join("scripts/campaign.sh")).arg("status").arg(&campaign).output().unwrap();
    let st = String::from_utf8_lossy(&st.stdout);
    assert!(st.contains("finished"), "{st}");
    let _ = std::fs::remove_dir_all(&base);
    let _ = std::fs::remove_dir_all(root().join("target/campaign").join(&name));
}

/// `advance --by-model`: the three models of one run on two cores at once, killed mid-shear and
/// advanced again, give the files of one uninterrupted process. Caught: a part started before the
/// LS model ahead of it has consolidated (refused by `--only-model`, a core wasted), parts whose
/// CPU is not logged; `curvdem triaxial --only-model` itself is tested in tests/lab_triaxial.rs.
#[test]
fn a_run_advanced_by_model_equals_one_process() {
    let (base, name, campaign, straight) = small_campaign("parts", "--group G1 --particles 40 --model HM,LS1,LS2 --strain 0.006 --strain-rate 0.02 --seed 5");

    let by_model = ["--only", name.as_str(), "--jobs", "2", "--by-model"];
    let parts_refused = || {
        ["HM", "LS1", "LS2"].iter().filter_map(|m| std::fs::read_to_string(root().join(format!("target/campaign/{name}.{m}.log"))).ok()).filter(|l| l.contains("--only-model")).collect::<Vec<_>>()
    };
    advance_with(&campaign, Some(750), &by_model);
    assert!(parts_refused().is_empty(), "{:?}", parts_refused());
    let store = base.join(&name);
    assert!(!store.join("summary.csv").exists(), "not finished yet");
    assert!(store.join("G1-HM-compression.ckpt.json.gz").exists());
    // status projects the CPU left from the run's rate per unit strain over its three models
    // (caught: one model counted, or the strain reached taken as the strain to go)
    let (cpu, left) = status_cpu(&campaign, &name);
    let reached: f64 = ["HM", "LS1", "LS2"]
        .iter()
        .filter_map(|m| std::fs::read_to_string(store.join(format!("G1-{m}-compression.csv"))).ok())
        .filter_map(|t| t.lines().last().and_then(|l| l.split(',').nth(3)).and_then(|e| e.parse::<f64>().ok()))
        .map(|e| e.abs().min(0.006))
        .sum();
    assert!(reached > 0.0 && reached < 3.0 * 0.006, "strain reached {reached}");
    let expected = cpu * (3.0 * 0.006 - reached) / reached;
    assert!((left - expected).abs() <= 0.5 + 1e-9 * expected, "CPU left {left} against {expected} (CPU {cpu}, strain reached {reached})");
    advance_with(&campaign, None, &by_model);
    assert!(parts_refused().is_empty(), "{:?}", parts_refused());
    for f in ["prep.csv", "G1-HM-compression.csv", "G1-LS1-compression.csv", "G1-LS2-compression.csv", "summary.csv", "manifest.json"] {
        let a = std::fs::read(straight.join(f)).unwrap();
        let b = std::fs::read(store.join(f)).unwrap();
        assert!(a == b, "{f} differs from one uninterrupted process");
    }
    assert!(!std::fs::read_dir(&store).unwrap().any(|e| e.unwrap().file_name().to_string_lossy().ends_with(".ckpt.json.gz")), "finished: no checkpoint");
    let log = std::fs::read_to_string(store.join("cpu.log")).unwrap();
    assert_eq!(log.lines().count(), 2, "{log}");
    assert_builds_logged(&log, &store);
    assert!(log.lines().all(|l| l.split(' ').nth(1).and_then(|c| c.parse::<f64>().ok()).is_some_and(|c| c > 0.0)), "{log}");
    // status sums the advances' CPU seconds; a note line (`#`) is not one, whatever its words
    let logged: f64 = log.lines().map(|l| l.split(' ').nth(1).unwrap().parse::<f64>().unwrap()).sum();
    std::fs::write(store.join("cpu.log"), format!("{log}# 2026-12-24 a note: 1456 s by hand\n")).unwrap();
    let st = Command::new("bash").arg(root().join("scripts/campaign.sh")).arg("status").arg(&campaign).output().unwrap();
    let st = String::from_utf8_lossy(&st.stdout);
    let shown: f64 = st.lines().find(|l| l.starts_with(&name)).and_then(|l| l.split_whitespace().nth(1)).and_then(|c| c.parse().ok()).unwrap_or(f64::NAN);
    assert!((shown - logged).abs() < 0.01, "status {shown} against the log's {logged}: {st}");
    assert_eq!(status_cpu(&campaign, &name).1, 0.0, "a finished run has no CPU left: {st}");
    let _ = std::fs::remove_dir_all(&base);
    let _ = std::fs::remove_dir_all(root().join("target/campaign").join(&name));
}

/// `campaign.sh stop` during an advance (by model, then one process per run): the parts end, their
/// CPU seconds are logged and the run is packed with its checkpoint, as at the end of a budget.
/// Caught: a stop that ends /usr/bin/time with the parts (the CPU is lost: `pkill -f` on the
/// command line does this), an advance without the trap (it dies unpacked, with no log line).
fn stop_during_advance(tag: &str, extra: &[&str]) {
    let (base, name, campaign, _) = small_campaign_with(tag, "--group G1 --particles 40 --model HM,LS1 --strain 0.3 --strain-rate 0.02 --seed 5", false);
    let mut extra: Vec<&str> = extra.to_vec();
    if extra.contains(&"--by-model") {
        extra.extend(["--only", name.as_str()]);
    }
    let advance = Command::new("bash")
        .arg(root().join("scripts/campaign.sh"))
        .arg("advance")
        .arg(&campaign)
        .args(["--budget", "600"])
        .args(&extra)
        .env("CURVDEM", env!("CARGO_BIN_EXE_curvdem"))
        .env_remove("CURVDEM_ABORT_AT_STEP")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let ckpt = root().join("target/campaign").join(&name).join("G1-HM-compression.ckpt.json");
    let t0 = std::time::Instant::now();
    while !ckpt.exists() {
        assert!(t0.elapsed().as_secs() < 300, "no shear checkpoint after 300 s");
        std::thread::sleep(std::time::Duration::from_millis(200));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    // the stop of this campaign file only (an advance of another campaign goes on)
    let stop = Command::new("bash").arg(root().join("scripts/campaign.sh")).arg("stop").arg(&campaign).output().unwrap();
    let said = String::from_utf8_lossy(&stop.stdout);
    assert!(stop.status.success() && said.contains("stopped"), "stop: {said} {}", String::from_utf8_lossy(&stop.stderr));
    let out = advance.wait_with_output().unwrap();
    assert!(out.status.success(), "the stopped advance failed");
    let store = base.join(&name);
    assert!(store.join("G1-HM-compression.ckpt.json.gz").exists(), "checkpoint packed");
    assert!(!store.join("summary.csv").exists(), "stopped before the end");
    let log = std::fs::read_to_string(store.join("cpu.log")).unwrap();
    assert_eq!(log.lines().count(), 1, "{log}");
    assert_builds_logged(&log, &store);
    let cpu: f64 = log.split(' ').nth(1).and_then(|c| c.parse().ok()).unwrap_or(0.0);
    assert!(cpu > 0.0, "CPU seconds of the stopped parts logged: {log}");
    let _ = std::fs::remove_dir_all(&base);
    let _ = std::fs::remove_dir_all(root().join("target/campaign").join(&name));
}

#[test]
fn a_stopped_advance_by_model_logs_its_cpu_and_packs_its_run() { stop_during_advance("stop-parts", &["--jobs", "2", "--by-model"]); }

#[test]
fn a_stopped_advance_logs_its_cpu_and_packs_its_run() { stop_during_advance("stop-runs", &[]); }
