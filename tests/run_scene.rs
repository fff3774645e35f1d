//! `curvdem run` on the committed scenes: superellipsoids from a CSV, and the cost report.

use std::process::Command;

#[test]
fn superellipsoid_csv_scene_runs_and_reports_cost() {
    let exe = env!("CARGO_BIN_EXE_curvdem");
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/reference/scenes/superellipsoids_8.toml");
    let out = Command::new(exe).arg("run").arg(scene).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("particles 8"), "{stdout}");
    assert!(stdout.contains("ns per particle-step") && stdout.contains("ns per contact-step"), "{stdout}");
}
