//! Compiles `tests/c/check.c` against the static library with the system C compiler, runs it,
//! and compares every printed result with the Rust API's, bit for bit.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

use curvdem_kernels::phys::{hertz_mindlin_sphere, ElasticMaterial, LinearSpring};

/// The directory holding `libcurvdem_c.a`: the profile directory above `deps/`.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().unwrap().parent().unwrap().to_path_buf()
}

fn compile_and_run(source: &str, compiler: &str, out_name: &str) -> String {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = profile_dir().join("libcurvdem_c.a");
    assert!(lib.exists(), "static library not built at {}", lib.display());
    let exe = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(out_name);
    let status = Command::new(compiler)
        .args(["-O2", "-Wall", "-Wextra", "-Werror", if compiler == "gcc" { "-std=c11" } else { "-std=c++17" }])
        .arg("-I")
        .arg(manifest.join("include"))
        .arg(manifest.join(source))
        .arg(&lib)
        .args(["-lm", "-lpthread", "-ldl", "-o"])
        .arg(&exe)
        .status()
        .unwrap_or_else(|e| panic!("{compiler} not runnable: {e}"));
    assert!(status.success(), "{compiler} failed on {source}");
    let out = Command::new(&exe).output().unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(out.status.success(), "{out_name} failed:\n{}\n{}", stdout, String::from_utf8_lossy(&out.stderr));
    stdout
}

fn parse_bits(stdout: &str) -> BTreeMap<String, u64> {
    stdout
        .lines()
        .filter(|l| !l.starts_with("status "))
        .map(|l| {
            let (name, hex) = l.split_once(' ').unwrap();
            (name.to_string(), u64::from_str_radix(hex, 16).unwrap())
        })
        .collect()
}

#[test]
fn c_results_equal_rust_results_bit_for_bit() {
    let stdout = compile_and_run("tests/c/check.c", "gcc", "curvdem_check_c");
    let c = parse_bits(&stdout);
    let quartz = ElasticMaterial::new(29e9, 0.31).unwrap();
    let steel = ElasticMaterial::new(79e9, 0.29).unwrap();
    let radii = [(3.5e-4, 3.5e-4), (3.0e-4, 4.2e-4), (1e-3, 2.5e-3)];
    let deltas = [1e-8, 3.3e-7, 1e-5];
    let mut rust = BTreeMap::new();
    for (r, &(ri, rj)) in radii.iter().enumerate() {
        for (d, &delta) in deltas.iter().enumerate() {
            let hm = hertz_mindlin_sphere(ri, rj, delta, &quartz, &steel).unwrap();
            rust.insert(format!("hm_sphere_{r}_{d}_fn"), hm.fn_.to_bits());
            rust.insert(format!("hm_sphere_{r}_{d}_kn_secant"), hm.kn_secant.to_bits());
            rust.insert(format!("hm_sphere_{r}_{d}_kn"), hm.kn.to_bits());
            rust.insert(format!("hm_sphere_{r}_{d}_ks"), hm.ks.to_bits());
        }
    }
    rust.insert("ls_fn".into(), LinearSpring::new(3e5, 3e5).unwrap().normal_force(2e-7).to_bits());
    assert_eq!(c.keys().collect::<Vec<_>>(), rust.keys().collect::<Vec<_>>(), "C and Rust evaluate different sets");
    for (k, v) in &rust {
        assert_eq!(c[k], *v, "{k}: C {:e} vs Rust {:e}", f64::from_bits(c[k]), f64::from_bits(*v));
    }
    // The error paths were checked inside the C program (non-zero exit on mismatch); make sure
    // they ran.
    assert!(stdout.contains("status bad_nu 1 nu"), "{stdout}");
    assert!(stdout.contains("status null_out 4 out"), "{stdout}");
}
