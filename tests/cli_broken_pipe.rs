//! A closed standard output (`curvdem … | head`) ends a command quietly with success, not with
//! a panic: each command writes its report through `outln!`/`out!` or the CSV writer, whose
//! write error `main` recognises as a broken pipe.
//!
//! The pipe's reader is closed before the command starts, so its first write fails every time.
//! Failing variant, run: the binary before `outln!` (`println!`) exits 101 with "failed
//! printing to stdout: Broken pipe" on `triaxial --print-scene`.

use std::io::Write as _;
use std::process::{Command, Stdio};

/// Runs curvdem with `args` into a pipe without a reader; returns its exit status and stderr.
fn run_into_closed_pipe(args: &[&str], stdin: &str) -> (std::process::ExitStatus, String) {
    let (reader, writer) = std::io::pipe().expect("pipe");
    drop(reader);
    let mut child = Command::new(env!("CARGO_BIN_EXE_curvdem"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(writer)
        .stderr(Stdio::piped())
        .spawn()
        .expect("curvdem runs");
    // (a command that stops at its first failed write may close its input before reading it all:
    // a failed write here is that, and the status below tells)
    let _ = child.stdin.take().expect("stdin").write_all(stdin.as_bytes());
    let out = child.wait_with_output().expect("curvdem ends");
    (out.status, String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn report_into_a_closed_pipe_ends_quietly() {
    let (status, stderr) = run_into_closed_pipe(&["triaxial", "--group", "G1", "--print-scene"], "");
    assert!(status.success(), "status {status:?}, stderr: {stderr}");
    assert!(stderr.is_empty(), "stderr: {stderr}");
}

#[test]
fn csv_output_into_a_closed_pipe_ends_quietly() {
    let rows = "R_i,R_j,delta,G_i,nu_i,G_j,nu_j\n1e-3,1e-3,1e-6,29e9,0.31,29e9,0.31\n";
    let (status, stderr) = run_into_closed_pipe(&["eval", "hm-sphere"], rows);
    assert!(status.success(), "status {status:?}, stderr: {stderr}");
    assert!(stderr.is_empty(), "stderr: {stderr}");
}

#[test]
fn other_errors_are_still_reported() {
    // a bad input row into the same closed pipe: the error is the row's, not the pipe's
    let (status, stderr) = run_into_closed_pipe(&["eval", "hm-sphere"], "R_i\n1e-3\n");
    assert_eq!(status.code(), Some(2), "stderr: {stderr}");
    assert!(stderr.contains("missing input column"), "stderr: {stderr}");
}
