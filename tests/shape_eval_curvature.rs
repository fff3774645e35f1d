//! `curvdem eval curvature` end to end: the binary reproduces the high-precision reference vectors,
//! stays NaN-free at singular angles and names invalid columns.

mod common;

/// Agreement with the reference, relative to ρI (the kernel's budget; measured ~1e-14).
const REF_REL: f64 = 1e-10;
/// Points and normals: round-off of a few `powf` calls.
const ROUNDOFF: f64 = 1e-12;

fn run(input: &str) -> (bool, String, String) {
    let (code, out, err) = common::curvdem_with_input(&["eval", "curvature"], input);
    (code == 0, out, err)
}

#[test]
fn reproduces_reference_vectors() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/reference/vectors/shape_curvature.csv");
    let text = std::fs::read_to_string(path).unwrap();
    let rows: Vec<Vec<f64>> = text.lines().filter(|l| !l.starts_with('#')).skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 184, "shape_curvature.csv: {} rows, the generator wrote 184", rows.len());
    let mut input = String::from("rx,ry,rz,eps1,eps2,theta,phi\n");
    for r in &rows {
        input += &r[..7].iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(",");
        input.push('\n');
    }
    let (ok, out, err) = run(&input);
    assert!(ok, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "rx,ry,rz,eps1,eps2,theta,phi,x,y,z,nx,ny,nz,rho1,rho2,d1x,d1y,d1z");
    let mut n = 0;
    for (line, r) in lines.zip(&rows) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        for i in 7..13 { assert!((v[i] - r[i]).abs() < ROUNDOFF * (1.0 + r[i].abs()), "col {i}: {} vs {}", v[i], r[i]); }
        for i in 13..15 { assert!((v[i] - r[i]).abs() < REF_REL * r[13], "col {i}: {} vs {}", v[i], r[i]); }
        let d = (v[15] * r[15] + v[16] * r[16] + v[17] * r[17]).abs();
        let gap = (r[13] - r[14]) / r[13];
        if gap > 1e-4 { assert!(1.0 - d < 1e-8, "direction {:?} vs {:?}", &v[15..], &r[15..]); }
        n += 1;
    }
    assert_eq!(n, rows.len());
}

#[test]
fn nan_free_at_singular_angles_and_umbilics() {
    let mut input = String::from("rx,ry,rz,eps1,eps2,theta,phi\n");
    for (e1, e2) in [(0.5, 0.5), (1.4, 1.4), (1.0, 1.0), (0.3, 1.8)] {
        use std::f64::consts::{FRAC_PI_2, PI};
        for (t, p) in [(0.0, 0.0), (FRAC_PI_2, 0.0), (0.3, FRAC_PI_2), (PI, -FRAC_PI_2)] {
            input += &format!("1,1,1.5,{e1},{e2},{t:?},{p:?}\n");
        }
    }
    input += "2,2,2,1,1,0.4,0.2\n";
    let (ok, out, err) = run(&input);
    assert!(ok, "{err}");
    assert!(!out.contains("NaN") && !out.contains("inf"), "{out}");
    let last: Vec<f64> = out.lines().last().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!((last[13], last[14]), (0.5, 0.5)); // sphere of radius 2
}

#[test]
fn invalid_column_is_named() {
    let (ok, _, err) = run("rx,ry,rz,eps1,eps2,theta,phi\n1,1,1,2.5,1,0,0\n");
    assert!(!ok && err.contains("eps1") && err.contains("row 1"), "{err}");
    let (ok, _, err) = run("rx,ry,rz,eps1,eps2,theta\n1,1,1,1,1,0\n");
    assert!(!ok && err.contains("phi"), "{err}");
}
