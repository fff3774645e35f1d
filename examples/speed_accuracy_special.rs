//! Speed against accuracy of the special functions and the Hertz–Mindlin stiffness, every
//! method: ns per call (minimum over many short timed chunks, see `time`) against the maximum
//! relative error over the committed reference vectors. Also the table of how the naive
//! differences (K − E)/m fail as m → 0.
//!
//! Regenerate (one command):
//!   cargo run --release --example speed_accuracy_special
//! Writes reference/charts/special_speed_accuracy.{csv,svg} and
//! reference/charts/special_naive_d.csv, and prints both tables. Timings depend on the
//! machine and its load; compare ratios.

use curvdem_lab::plot::{Axis, Chart, Series, Style};
use curvdem_kernels::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked;
use curvdem_kernels::phys::{hertz_mindlin_sphere, ContactCurvatures, ElasticMaterial};
use curvdem_kernels::special::ellipse_ratio::{ellipse_ratio_accurate, ellipse_ratio_paper};
use curvdem_kernels::special::elliptic::{elliptic_agm, elliptic_d_naive, elliptic_paper};
use curvdem_kernels::Method;
use std::collections::HashMap;
use std::hint::black_box;
use std::time::Instant;

fn vectors(name: &str) -> Vec<HashMap<String, f64>> {
    let path = format!("{}/reference/vectors/{}", env!("CARGO_MANIFEST_DIR"), name);
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_path(&path).expect("reference vectors");
    let h = rdr.headers().unwrap().clone();
    rdr.records().map(|r| { let r = r.unwrap(); h.iter().zip(r.iter()).map(|(k, v)| (k.to_string(), v.parse().unwrap())).collect() }).collect()
}

fn rel(x: f64, r: f64) -> f64 { if r == 0.0 { x.abs() } else { ((x - r) / r).abs() } }

/// ns per call of `f` over the batch `xs`: the minimum over 400 short timed chunks of about
/// 1000 calls each (≈ 50 µs). On a loaded machine a long timed run is likely to be preempted
/// and a short one is not, so the minimum over many short chunks is the unloaded cost; chunks
/// of the same length for every kernel keep the kernels comparable (a fixed repetition count
/// over batches of different sizes would not).
fn time<T>(xs: &[T], mut f: impl FnMut(&T)) -> f64 {
    let reps = (1000 + xs.len() - 1) / xs.len();
    let mut best = f64::INFINITY;
    for _ in 0..400 {
        let t = Instant::now();
        for _ in 0..reps { for x in xs { f(black_box(x)); } }
        best = best.min(t.elapsed().as_nanos() as f64 / (reps * xs.len()) as f64);
    }
    best
}

fn main() {
    // Timings on a shared machine drift with its load: run every measurement in 5 interleaved
    // passes and keep each kernel's minimum, so that ratios compare like with like.
    let mut best: Vec<(String, String, f64, f64)> = Vec::new();
    for _pass in 0..5 {
        let rows = measure();
        if best.is_empty() { best = rows; } else { for (b, r) in best.iter_mut().zip(rows) { b.2 = b.2.min(r.2); } }
    }
    report(best);
}

fn measure() -> Vec<(String, String, f64, f64)> {
    let ell = vectors("elliptic.csv");
    let rat = vectors("ellipse_ratio.csv");
    let hm = vectors("hm_elliptic.csv");
    let mut rows: Vec<(String, String, f64, f64)> = Vec::new();

    // elliptic integrals (K, E, D1, D2), inputs m < 1 − 1e-15
    let ms: Vec<f64> = ell.iter().map(|r| r["m"]).filter(|&m| m <= 1.0 - 1e-15).collect();
    let err_of = |f: &dyn Fn(f64) -> [f64; 4], abs_for_paper: bool| {
        ell.iter().filter(|r| r["m"] <= 1.0 - 1e-15).map(|r| {
            let v = f(r["m"]);
            ["K", "E", "D1", "D2"].iter().zip(v).map(|(c, x)| if abs_for_paper { rel(x, r[*c]) } else { rel(x, r[*c]) }).fold(0.0, f64::max)
        }).fold(0.0, f64::max)
    };
    let acc = |m: f64| { let k = elliptic_agm(m, 1.0 - m).ke; [k.k, k.e, k.d1, k.d2] };
    let pap = |m: f64| { let k = elliptic_paper(1.0 - m); [k.k, k.e, k.d1, k.d2] };
    let nai = |m: f64| { let k = elliptic_agm(m, 1.0 - m).ke; let (d1, d2) = if m > 0.0 { elliptic_d_naive(m).unwrap() } else { (f64::NAN, f64::NAN) }; [k.k, k.e, d1, d2] };
    rows.push(("elliptic".into(), "accurate".into(), time(&ms, |&m| { black_box(elliptic_agm(m, 1.0 - m)); }), err_of(&acc, false)));
    rows.push(("elliptic".into(), "paper".into(), time(&ms, |&m| { black_box(elliptic_paper(1.0 - m)); }), err_of(&pap, true)));
    let ms_pos: Vec<f64> = ms.iter().copied().filter(|&m| m > 0.0).collect();
    rows.push(("elliptic".into(), "naive-D1-D2".into(), time(&ms_pos, |&m| { black_box(elliptic_d_naive(m).ok()); }), err_of(&nai, false)));

    // ellipse ratio
    let bs: Vec<f64> = rat.iter().map(|r| r["beta"]).collect();
    let e_acc = rat.iter().map(|r| rel(ellipse_ratio_accurate(r["beta"]).unwrap().alpha, r["alpha"])).fold(0.0, f64::max);
    let e_pap = rat.iter().map(|r| rel(ellipse_ratio_paper(r["beta"]).alpha, r["alpha"])).fold(0.0, f64::max);
    rows.push(("ellipse-ratio".into(), "accurate".into(), time(&bs, |&b| { black_box(ellipse_ratio_accurate(b).ok()); }), e_acc));
    rows.push(("ellipse-ratio".into(), "paper".into(), time(&bs, |&b| { black_box(ellipse_ratio_paper(b)); }), e_pap));

    // Hertz–Mindlin elliptic
    let cases: Vec<(ContactCurvatures, f64, ElasticMaterial, ElasticMaterial)> = hm.iter().map(|r| (
        ContactCurvatures { rho1_i: r["rho1_i"], rho2_i: r["rho2_i"], rho1_j: r["rho1_j"], rho2_j: r["rho2_j"], omega: r["omega"] },
        r["delta"],
        ElasticMaterial { shear_modulus: r["G_i"], poisson: r["nu_i"] },
        ElasticMaterial { shear_modulus: r["G_j"], poisson: r["nu_j"] },
    )).collect();
    for (name, method) in [("accurate", Method::Accurate), ("paper", Method::Paper)] {
        let err = hm.iter().zip(&cases).map(|(r, (c, d, mi, mj))| {
            let h = hertz_mindlin_elliptic_unchecked(c, *d, mi, mj, method);
            [("alpha", h.alpha), ("a", h.a), ("b", h.b), ("Fn", h.fn_), ("Kn", h.kn_secant), ("kn", h.kn), ("kx", h.kx), ("ky", h.ky), ("ks", h.ks)]
                .iter().map(|(k, x)| rel(*x, r[*k])).fold(0.0, f64::max)
        }).fold(0.0, f64::max);
        let ns = time(&cases, |(c, d, mi, mj)| { black_box(hertz_mindlin_elliptic_unchecked(c, *d, mi, mj, method)); });
        rows.push(("hm".into(), name.into(), ns, err));
    }
    let sph = vectors("hm_sphere.csv");
    let e_sph = sph.iter().map(|r| {
        let h = hertz_mindlin_sphere(r["R_i"], r["R_j"], r["delta"], &ElasticMaterial { shear_modulus: r["G_i"], poisson: r["nu_i"] }, &ElasticMaterial { shear_modulus: r["G_j"], poisson: r["nu_j"] }).unwrap();
        [("Fn", h.fn_), ("Kn", h.kn_secant), ("kn", h.kn), ("ks", h.ks)].iter().map(|(k, x)| rel(*x, r[*k])).fold(0.0, f64::max)
    }).fold(0.0, f64::max);
    let q = ElasticMaterial::QUARTZ;
    let radii: Vec<f64> = (0..64).map(|i| 1e-4 * (1.0 + i as f64 / 8.0)).collect();
    rows.push(("hm-sphere".into(), "closed form".into(), time(&radii, |&r| { black_box(curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked(r, 1e-6, &q, &q)); }), e_sph));
    rows
}

fn report(rows: Vec<(String, String, f64, f64)>) {
    let ell = vectors("elliptic.csv");

    let out = format!("{}/reference/charts", env!("CARGO_MANIFEST_DIR"));
    std::fs::create_dir_all(&out).unwrap();
    let mut csv = String::from("# cargo run --release --example speed_accuracy_special; max relative error over reference/vectors/*.csv;\n# per_sphere = ns_per_call / ns_per_call of hm-sphere in the same run (compare these: the machine's load varies)\nkernel,method,ns_per_call,per_sphere,max_rel_err\n");
    let sphere_ns = rows.iter().find(|r| r.0 == "hm-sphere").map(|r| r.2).unwrap();
    println!("{:<14} {:<12} {:>12} {:>11} {:>14}", "kernel", "method", "ns/call", "per sphere", "max rel err");
    for (k, m, ns, e) in &rows {
        let q = ns / sphere_ns;
        println!("{k:<14} {m:<12} {ns:>12.1} {q:>11.2} {e:>14.2e}");
        csv += &format!("{k},{m},{ns:.2},{q:.2},{e:.3e}\n");
    }
    std::fs::write(format!("{out}/special_speed_accuracy.csv"), csv).unwrap();

    // naive-difference table
    let mut t = String::from("# relative error of D1 = (K-E)/m and D2 = ((1-m)K-E)/m against reference/vectors/elliptic.csv\nm,naive_D1,naive_D2,accurate_D1,accurate_D2,paper_D1,paper_D2\n");
    println!("\n{:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}", "m", "naive D1", "naive D2", "AGM D1", "AGM D2", "paper D1", "paper D2");
    for k in 2..=16 {
        let m = 10f64.powi(-k);
        let r = ell.iter().find(|r| r["m"] == m).expect("row");
        let (n1, n2) = elliptic_d_naive(m).unwrap();
        let a = elliptic_agm(m, 1.0 - m).ke;
        let p = elliptic_paper(1.0 - m);
        let e = [rel(n1, r["D1"]), rel(n2, r["D2"]), rel(a.d1, r["D1"]), rel(a.d2, r["D2"]), rel(p.d1, r["D1"]), rel(p.d2, r["D2"])];
        println!("{m:>8.0e} {:>11.2e} {:>11.2e} {:>11.2e} {:>11.2e} {:>11.2e} {:>11.2e}", e[0], e[1], e[2], e[3], e[4], e[5]);
        t += &format!("{m:e},{:.3e},{:.3e},{:.3e},{:.3e},{:.3e},{:.3e}\n", e[0], e[1], e[2], e[3], e[4], e[5]);
    }
    std::fs::write(format!("{out}/special_naive_d.csv"), t).unwrap();

    // chart: error floor 1e-17 so that exact results stay on a log axis
    let mut chart = Chart::new("Special functions and HM stiffness: speed against accuracy", Axis::log("ns per call"), Axis::log("max relative error vs reference"));
    for (k, m, ns, e) in &rows {
        chart = chart.with(Series::new(format!("{k} {m}"), vec![(*ns, e.max(1e-17))], Style::Points));
    }
    chart.write(std::path::Path::new(&format!("{out}/special_speed_accuracy.svg"))).unwrap();
    println!("\nwrote {out}/special_speed_accuracy.{{csv,svg}}, {out}/special_naive_d.csv");
}
