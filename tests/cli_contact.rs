//! `curvdem eval contact` end to end: the binary on a small CSV.

use std::io::Write;
use std::process::{Command, Stdio};

/// The CLI writes 17 significant digits; a sphere pair's δ is exact to round-off.
const CLI_REL: f64 = 1e-14;

fn run(input: &str) -> (bool, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_curvdem"))
        .args(["eval", "contact"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

const HEADER: &str = "rx_i,ry_i,rz_i,eps1_i,eps2_i,x_i,y_i,z_i,qw_i,qx_i,qy_i,qz_i,rx_j,ry_j,rz_j,eps1_j,eps2_j,x_j,y_j,z_j,qw_j,qx_j,qy_j,qz_j";

#[test]
fn eval_contact_spheres_superellipsoids_and_separated_rows() {
    let input = format!(
        "{HEADER}\n\
         1,1,1,1,1,0,0,0,1,0,0,0,0.5,0.5,0.5,1,1,1.4,0,0,1,0,0,0\n\
         1,1,1.5,0.5,0.5,0,0,0,1,0,0,0,1,1,1.5,0.5,0.5,0,0,2.9,1,0,0,0\n\
         1,1,1,1,1,0,0,0,1,0,0,0,1,1,1,1,1,3,0,0,1,0,0,0\n"
    );
    let (ok, out, err) = run(&input);
    assert!(ok, "stderr: {err}");
    let mut rdr = csv::Reader::from_reader(out.as_bytes());
    let h = rdr.headers().unwrap().clone();
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let rows: Vec<Vec<f64>> = rdr.records().map(|r| r.unwrap().iter().map(|s| s.parse().unwrap()).collect()).collect();
    // Spheres: δ = 1 + 0.5 − 1.4, normal +x, curvatures 1/r, ω = 0.
    let r = &rows[0];
    assert_eq!(r[col("touching")], 1.0);
    assert!((r[col("delta")] - 0.1).abs() <= CLI_REL);
    assert_eq!((r[col("nx")], r[col("rho1_j")], r[col("omega")], r[col("status")]), (1.0, 2.0, 0.0, 0.0));
    // Two paper superellipsoids stacked along z: δ = 2·1.5 − 2.9, normal +z; at the face
    // centre of ε = 0.5 the curvature is 0 (flat).
    let r = &rows[1];
    assert_eq!(r[col("touching")], 1.0);
    assert!((r[col("delta")] - 0.1).abs() <= CLI_REL * 10.0, "δ = {}", r[col("delta")]);
    assert!((r[col("nz")] - 1.0).abs() <= CLI_REL);
    assert!(r[col("rho1_i")].abs() < 1e-6);
    // Separated spheres.
    assert_eq!(rows[2][col("touching")], 0.0);
}

#[test]
fn eval_contact_bad_row_names_the_field() {
    let input = format!("{HEADER}\n1,1,1,2.5,1,0,0,0,1,0,0,0,1,1,1,1,1,1,0,0,1,0,0,0\n");
    let (ok, _out, err) = run(&input);
    assert!(!ok);
    assert!(err.contains("eps1") && err.contains("_i"), "stderr: {err}");
}
