//! `curvdem eval`: rows whose inputs overflow a kernel, or whose outputs are not finite or
//! saturated, are errors naming the row, the column and the valid range (non-zero exit); and
//! `eval --help` lists every kernel with its input and output columns. Each reproducer below
//! exited 0 before, with `inf` or `1.8e308` in its output.

use curvdem::cli::csv_eval::{check_outputs, run_csv, RowKernel};
use curvdem::cli::{eval_kernel, EVAL_KERNELS};
use curvdem_kernels::Method;
use std::process::Command;

mod common;

fn eval(kernel: &str, input: &str) -> (i32, String, String) { common::curvdem_with_input(&["eval", kernel], input) }

#[track_caller]
fn assert_refused(kernel: &str, input: &str, row: usize, column: &str, range_words: &str) {
    let (code, out, err) = eval(kernel, input);
    assert_ne!(code, 0, "{kernel}: must fail; stdout:\n{out}");
    for want in [format!("row {row}:"), format!("column `{column}`"), "valid range".to_string(), range_words.to_string()] {
        assert!(err.contains(&want), "{kernel}: stderr lacks `{want}`:\n{err}");
    }
    assert!(!out.contains("inf") && !out.contains("NaN") && !out.contains("1.7976931348623157e308"), "{kernel}: no overflowed value is written:\n{out}");
}

#[test]
fn hm_sphere_overflow_is_an_error_naming_row_and_column() {
    // Was: Fn, Kn, kn, ks = inf, exit 0. The first row is valid and is written.
    let input = "R_i,R_j,delta,G_i,nu_i,G_j,nu_j\n1e-3,1e-3,1e-6,29e9,0.3,29e9,0.3\n1e300,1e300,1e300,29e9,0.3,29e9,0.3\n";
    assert_refused("hm-sphere", input, 2, "Fn", "finite");
    let (_, out, _) = eval("hm-sphere", input);
    assert_eq!(out.lines().count(), 2, "header and the valid first row:\n{out}");
}

#[test]
fn hm_overflow_is_an_error() {
    // Was: a, b, Fn, … = inf, exit 0.
    let input = "rho1_i,rho2_i,rho1_j,rho2_j,omega,delta,G_i,nu_i,G_j,nu_j\n1e-100,1e-100,1e-100,1e-100,0,1e300,29e9,0.3,29e9,0.3\n";
    assert_refused("hm", input, 1, "a", "finite");
}

#[test]
fn curvature_of_tiny_or_huge_semi_axes_is_an_error() {
    // Was: rho1 = 1.7976931348623157e308, rho2 = 0, exit 0.
    assert_refused("curvature", "rx,ry,rz,eps1,eps2,theta,phi\n1e-80,2e-80,1e-80,0.7,0.8,0.3,0.4\n", 1, "rx", "1e-50 <= rx <= 1e50");
    // Was: rho1 = rho2 = 0 (underflow), exit 0.
    assert_refused("curvature", "rx,ry,rz,eps1,eps2,theta,phi\n1,1,1,1,1,0,0\n1e80,1.5e80,0.7e80,0.5,0.5,0.3,0.4\n", 2, "rx", "1e-50 <= rx <= 1e50");
    // The ends of the stated range are accepted (catches a narrower range than documented).
    let (code, _, err) = eval("curvature", "rx,ry,rz,eps1,eps2,theta,phi\n1e-50,1e-50,1e-50,0.7,0.8,0.3,0.4\n1e50,1e50,1e50,0.7,0.8,0.3,0.4\n");
    assert_eq!(code, 0, "{err}");
}

/// A kernel that returns what it is given, to test the output guard alone.
struct Echo;
impl RowKernel for Echo {
    fn inputs(&self) -> &'static [&'static str] { &["x"] }
    fn outputs(&self) -> &'static [&'static str] { &["y"] }
    fn eval(&self, i: &[f64], o: &mut Vec<f64>) -> curvdem::cli::Result<()> {
        o.push(i[0]);
        Ok(())
    }
}

#[test]
fn output_guard_refuses_non_finite_and_saturated_values() {
    for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, f64::MAX, -f64::MAX] {
        let e = check_outputs(&Echo, &[bad]).unwrap_err().to_string();
        assert!(e.contains("column `y`") && e.contains("valid range"), "{e}");
    }
    // The largest value below saturation passes (catches a guard that refuses large finite values).
    check_outputs(&Echo, &[f64::MAX * (1.0 - f64::EPSILON)]).unwrap();
    let mut out = Vec::new();
    let e = run_csv(&Echo, "x\n1.5\ninf\n".as_bytes(), &mut out).unwrap_err().to_string();
    assert!(e.starts_with("row 2: column `y`"), "{e}");
}

#[test]
fn eval_help_lists_every_kernel_with_its_columns() {
    let out = Command::new(env!("CARGO_BIN_EXE_curvdem")).args(["eval", "--help"]).output().unwrap();
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    assert_eq!(EVAL_KERNELS.len(), 6);
    for (name, _) in EVAL_KERNELS {
        let k = eval_kernel(name, Method::Accurate).unwrap();
        let block = format!("  {name}: ");
        let at = help.find(&block).unwrap_or_else(|| panic!("help lacks kernel `{name}`:\n{help}"));
        let rest = &help[at..];
        assert!(rest.contains(&format!("in:  {}\n", k.inputs().join(","))), "{name}: input columns missing:\n{help}");
        assert!(rest.contains(&format!("out: {}\n", k.outputs().join(","))), "{name}: output columns missing:\n{help}");
    }
}
