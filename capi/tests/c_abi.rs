//! Compiles `tests/c/check.c` against the static library with the system C compiler, runs it,
//! and compares every printed result with the Rust API's, bit for bit.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

use curvdem_kernels::geom::{self, Pose, WarmStart};
use curvdem_kernels::law::tangential::{tangential_update, ContactHistory, TangentialHistory};
use curvdem_kernels::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic, ContactCurvatures};
use curvdem_kernels::phys::{hertz_mindlin_sphere, ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::{CurvatureRegularisation, Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Method, Quat, Vec3};

/// Builds the static library (`cargo build --release -p curvdem-capi --lib`) into a target
/// directory of its own — `cargo test` links tests against the rlib and need not produce the
/// `staticlib` artefact, and a separate directory avoids waiting on the running build's lock —
/// and returns the path of `libcurvdem_c.a`.
fn static_library() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let exe = std::env::current_exe().unwrap();
            // target/<profile>/deps/c_abi-… → target/
            let target = exe.parent().unwrap().parent().unwrap().parent().unwrap().join("capi-staticlib");
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let status = Command::new(cargo)
                .args(["build", "--release", "--quiet", "-p", "curvdem-capi", "--lib", "--target-dir"])
                .arg(&target)
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .status()
                .expect("cargo not runnable");
            assert!(status.success(), "building the static library failed");
            target.join("release").join("libcurvdem_c.a")
        })
        .clone()
}

fn compile_and_run(source: &str, compiler: &str, out_name: &str) -> String {
    compile_and_run_with(source, compiler, out_name, &[])
}

fn compile_and_run_with(source: &str, compiler: &str, out_name: &str, include_dirs: &[&str]) -> String {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let lib = static_library();
    assert!(lib.exists(), "static library not built at {}", lib.display());
    let exe = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(out_name);
    let status = Command::new(compiler)
        .args(["-O2", "-Wall", "-Wextra", "-Werror", if compiler == "gcc" { "-std=c11" } else { "-std=c++17" }])
        .arg("-I")
        .arg(manifest.join("include"))
        .args(include_dirs.iter().flat_map(|d| ["-I".to_string(), manifest.join(d).display().to_string()]))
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

    let shapes = [(1e-3, 1e-3, 1.5e-3, 0.5, 0.5), (4e-4, 3e-4, 5e-4, 1.4, 0.8), (1e-3, 1e-3, 1e-3, 1.0, 1.0)];
    let angles = [(0.3, 0.2), (1.2, -0.7), (0.0, 0.0), (2.5, 1.5)];
    for (k, &(rx, ry, rz, e1, e2)) in shapes.iter().enumerate() {
        let s = Superellipsoid::new(rx, ry, rz, e1, e2).unwrap();
        for (a, &(t, f)) in angles.iter().enumerate() {
            let p = s.point(t, f);
            let n = s.outward_normal(p);
            let c = s.curvature(p);
            for i in 0..3 {
                rust.insert(format!("curv_{k}_{a}_p{i}"), p[i].to_bits());
                rust.insert(format!("curv_{k}_{a}_n{i}"), n[i].to_bits());
                rust.insert(format!("curv_{k}_{a}_d{i}"), c.dir1[i].to_bits());
            }
            rust.insert(format!("curv_{k}_{a}_rho1"), c.rho1.to_bits());
            rust.insert(format!("curv_{k}_{a}_rho2"), c.rho2.to_bits());
        }
    }

    let curv = [(2000.0, 1000.0, 1500.0, 500.0, 0.4), (3000.0, 3000.0, 3000.0, 3000.0, 0.0), (1e5, 10.0, 2e4, 5.0, 1.1)];
    for (k, &(rho1_i, rho2_i, rho1_j, rho2_j, omega)) in curv.iter().enumerate() {
        let cc = ContactCurvatures { rho1_i, rho2_i, rho1_j, rho2_j, omega };
        for (m, method) in [Method::Accurate, Method::Paper].into_iter().enumerate() {
            for (d, &delta) in deltas.iter().enumerate() {
                let h = hertz_mindlin_elliptic(&cc, delta, &quartz, &steel, method).unwrap();
                for (q, v) in [h.alpha, h.a, h.b, h.fn_, h.kn_secant, h.kn, h.kx, h.ky, h.ks].into_iter().enumerate() {
                    rust.insert(format!("hme_{k}_{m}_{d}_{q}"), v.to_bits());
                }
            }
        }
    }

    let q = |w: f64, x: f64, y: f64, z: f64| Quat::new(w, x, y, z);
    let bodies = [
        (Shape::Superellipsoid(Superellipsoid::new(1e-3, 1e-3, 1.5e-3, 0.5, 0.5).unwrap()), Vec3::new(0.0, 0.0, 0.0), q(0.9238795325112867, 0.0, 0.3826834323650898, 0.0)),
        (Shape::Superellipsoid(Superellipsoid::new(8e-4, 1e-3, 1.2e-3, 1.4, 1.2).unwrap()), Vec3::new(2.1e-3, 3e-4, -1e-4), q(0.8775825618903728, 0.479425538604203, 0.0, 0.0)),
        (Shape::Sphere(Sphere::new(9e-4).unwrap()), Vec3::new(-1.6e-3, 6e-4, 2e-4), Quat::IDENTITY),
        (Shape::Sphere(Sphere::new(7e-4).unwrap()), Vec3::new(-1.5e-3, 2.0e-3, 2e-4), Quat::IDENTITY),
    ];
    for (p, &(i, j)) in [(0usize, 1usize), (2, 0), (2, 3)].iter().enumerate() {
        let mut ws = WarmStart::default();
        let (si, pi) = (bodies[i].0, Pose { position: bodies[i].1, orientation: bodies[i].2 });
        let (sj, pj) = (bodies[j].0, Pose { position: bodies[j].1, orientation: bodies[j].2 });
        for pass in 0..2 {
            let c = geom::contact(&si, &pi, &sj, &pj, &mut ws).unwrap().expect("test pairs overlap");
            let k = geom::contact_curvatures(&si, &pi, &sj, &pj, &c).unwrap();
            rust.insert(format!("contact_{p}_{pass}_delta"), c.delta.to_bits());
            for a in 0..3 {
                rust.insert(format!("contact_{p}_{pass}_n{a}"), c.normal[a].to_bits());
                rust.insert(format!("contact_{p}_{pass}_c{a}"), c.point[a].to_bits());
            }
            for (n, v) in [k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j, k.omega].into_iter().enumerate() {
                rust.insert(format!("contact_{p}_{pass}_k{n}"), v.to_bits());
            }
            let d = k.regularised(&si, &sj);
            let x = k.regularised_with(&si, &sj, CurvatureRegularisation { floor: 0.5, ceiling: 2.0 });
            for (n, v) in [d.rho1_i, d.rho2_i, d.rho1_j, d.rho2_j, d.omega, x.rho1_i, x.rho2_i, x.rho1_j, x.rho2_j, x.omega].into_iter().enumerate() {
                rust.insert(format!("contact_{p}_{pass}_r{n}"), v.to_bits());
            }
        }
    }

    for (m, mode) in [TangentialHistory::Force, TangentialHistory::Displacement].into_iter().enumerate() {
        let mut hist = ContactHistory::default();
        for step in 0..6 {
            let ang = 0.05 * step as f64;
            let n = Vec3::new(ang.cos(), ang.sin(), 0.0);
            let du = Vec3::new(-1e-7 * ang.sin(), 1e-7 * ang.cos(), 3e-8);
            let fs = tangential_update(mode, &mut hist, n, du, 3e5, 0.05 + 0.01 * step as f64, 0.3);
            for a in 0..3 {
                rust.insert(format!("tan_{m}_{step}_f{a}"), fs[a].to_bits());
            }
            rust.insert(format!("tan_{m}_{step}_sliding"), (hist.sliding as i32 as f64).to_bits());
        }
    }
    assert_eq!(c.keys().collect::<Vec<_>>(), rust.keys().collect::<Vec<_>>(), "C and Rust evaluate different sets");
    for (k, v) in &rust {
        assert_eq!(c[k], *v, "{k}: C {:e} vs Rust {:e}", f64::from_bits(c[k]), f64::from_bits(*v));
    }
    // The error paths were checked inside the C program (non-zero exit on mismatch); make sure
    // they ran.
    assert!(stdout.contains("status bad_nu 1 nu"), "{stdout}");
    assert!(stdout.contains("status null_out 4 out"), "{stdout}");
    assert!(stdout.contains("status bad_eps1 1 eps1"), "{stdout}");
    assert!(stdout.contains("status bad_method 1 method"), "{stdout}");
    assert!(stdout.contains("status bad_mu 1 mu"), "{stdout}");
    assert!(stdout.contains("status bad_floor 1 curvature.floor"), "{stdout}");
}

#[test]
fn cpp_liggghts_style_model_compiles_and_passes_its_checks() {
    let stdout = compile_and_run_with("examples/liggghts_style/main.cpp", "g++", "curvdem_liggghts_style", &["examples/liggghts_style"]);
    assert!(stdout.starts_with("touching steps "), "{stdout}");
}
