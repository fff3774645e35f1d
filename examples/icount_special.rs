//! Load-immune cost of the special-function and Hertz–Mindlin kernels: runs one kernel over the
//! same inputs as `speed_accuracy_special` (the committed reference vectors) `reps` times, so
//! that the instruction count per call is the difference of two runs under callgrind:
//!
//!   for r in 0 100; do valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/icount_special hm-accurate $r 2>&1 | grep refs; done
//!
//! (instructions per call = (I_100 − I_0) / (100 × inputs); inputs are printed). Kernels:
//! elliptic-accurate, elliptic-paper, ratio-accurate, ratio-paper, hm-accurate, hm-paper,
//! hm-sphere.

use curvdem_kernels::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked;
use curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use curvdem_kernels::phys::{ContactCurvatures, ElasticMaterial};
use curvdem_kernels::special::ellipse_ratio::{ellipse_ratio_accurate, ellipse_ratio_paper};
use curvdem_kernels::special::elliptic::{elliptic_agm, elliptic_paper};
use curvdem_kernels::Method;
use std::collections::HashMap;
use std::hint::black_box;

fn vectors(name: &str) -> Vec<HashMap<String, f64>> {
    let path = format!("{}/reference/vectors/{}", env!("CARGO_MANIFEST_DIR"), name);
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_path(&path).expect("reference vectors");
    let h = rdr.headers().unwrap().clone();
    rdr.records().map(|r| { let r = r.unwrap(); h.iter().zip(r.iter()).map(|(k, v)| (k.to_string(), v.parse().unwrap())).collect() }).collect()
}

fn run<T>(xs: &[T], reps: usize, mut f: impl FnMut(&T)) {
    for _ in 0..reps { for x in xs { f(black_box(x)); } }
    eprintln!("inputs {}", xs.len());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kernel = args.get(1).map(String::as_str).unwrap_or("hm-accurate");
    let reps: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let ms: Vec<f64> = vectors("elliptic.csv").iter().map(|r| r["m"]).filter(|&m| m <= 1.0 - 1e-15).collect();
    let bs: Vec<f64> = vectors("ellipse_ratio.csv").iter().map(|r| r["beta"]).collect();
    let cases: Vec<(ContactCurvatures, f64, ElasticMaterial, ElasticMaterial)> = vectors("hm_elliptic.csv").iter().map(|r| (
        ContactCurvatures { rho1_i: r["rho1_i"], rho2_i: r["rho2_i"], rho1_j: r["rho1_j"], rho2_j: r["rho2_j"], omega: r["omega"] },
        r["delta"],
        ElasticMaterial { shear_modulus: r["G_i"], poisson: r["nu_i"] },
        ElasticMaterial { shear_modulus: r["G_j"], poisson: r["nu_j"] },
    )).collect();
    let q = ElasticMaterial::QUARTZ;
    let radii: Vec<f64> = (0..64).map(|i| 1e-4 * (1.0 + i as f64 / 8.0)).collect();
    match kernel {
        "elliptic-accurate" => run(&ms, reps, |&m| { black_box(elliptic_agm(m, 1.0 - m)); }),
        "elliptic-paper" => run(&ms, reps, |&m| { black_box(elliptic_paper(1.0 - m)); }),
        "ratio-accurate" => run(&bs, reps, |&b| { black_box(ellipse_ratio_accurate(b).ok()); }),
        "ratio-paper" => run(&bs, reps, |&b| { black_box(ellipse_ratio_paper(b)); }),
        "hm-accurate" => run(&cases, reps, |(c, d, mi, mj)| { black_box(hertz_mindlin_elliptic_unchecked(c, *d, mi, mj, Method::Accurate)); }),
        "hm-paper" => run(&cases, reps, |(c, d, mi, mj)| { black_box(hertz_mindlin_elliptic_unchecked(c, *d, mi, mj, Method::Paper)); }),
        "hm-sphere" => run(&radii, reps, |&r| { black_box(hertz_mindlin_sphere_unchecked(r, 1e-6, &q, &q)); }),
        other => panic!("unknown kernel {other}"),
    }
}
