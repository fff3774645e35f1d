//! Load-robust timing of the curvature routes (min over many short interleaved runs, so other
//! processes on the machine inflate nothing but the spread). Ignored by default; run with
//! `cargo test --release -p curvdem-kernels --test shape_timing -- --ignored --nocapture`.
//! Criterion numbers are in `benches/shape.rs`.

use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::Vec3;
use std::hint::black_box;
use std::time::Instant;

/// A timed closure.
type Case<'a> = (&'static str, Box<dyn FnMut() -> f64 + 'a>);

fn min_ns(f: &mut dyn FnMut() -> f64) -> f64 {
    let iters = 2000;
    let mut best = f64::INFINITY;
    for _ in 0..300 {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for _ in 0..iters { acc += f(); }
        black_box(acc);
        best = best.min(t0.elapsed().as_nanos() as f64 / iters as f64);
    }
    best
}

#[test]
#[ignore]
fn timing_min_of_runs() {
    let s = Superellipsoid::paper_family(1.0, 1.25, 0.8).unwrap();
    // ε = 0.8 has the exponent 2/ε − 2 = 1/2 (a square root, see `pow_shape_exponent`);
    // ε = 0.7 needs `powf`.
    let s7 = Superellipsoid::paper_family(1.0, 1.25, 0.7).unwrap();
    let gen = Superellipsoid::new(1.0, 1.3, 0.8, 0.6, 1.3).unwrap();
    let ell = Superellipsoid::new(1.0, 1.3, 0.8, 1.0, 1.0).unwrap();
    let sph = Superellipsoid::new(1.0, 1.0, 1.0, 1.0, 1.0).unwrap();
    let (t, p) = (0.7, 0.4);
    let (x, xg, xe, xs) = (s.point(t, p), gen.point(t, p), ell.point(t, p), sph.point(t, p));
    let x7 = s7.point(t, p);
    let mut cases: Vec<Case> = vec![
        ("one powf (baseline)", Box::new(|| curvdem_kernels::math::powf(black_box(0.37), black_box(2.5)))),
        ("curvature, implicit, paper shape eps = 0.8 (sqrt)", Box::new(|| s.curvature(black_box(x)).rho1)),
        ("curvature, implicit, paper shape, eps = 0.7 (powf)", Box::new(|| s7.curvature(black_box(x7)).rho1)),
        ("curvature, implicit, general shape", Box::new(|| gen.curvature(black_box(xg)).rho1)),
        ("curvature, parametric route at (theta, phi)", Box::new(|| s.curvature_parametric(black_box(t), black_box(p)).rho1)),
        ("curvature at (theta, phi) incl. point()", Box::new(|| s.curvature_at(black_box(t), black_box(p)).rho1)),
        ("curvature, ellipsoid fast path", Box::new(|| ell.curvature(black_box(xe)).rho1)),
        ("curvature, sphere fast path", Box::new(|| sph.curvature(black_box(xs)).rho1)),
        ("support_point", Box::new(|| s.support_point(black_box(Vec3::new(0.3, 0.5, 0.8))).x)),
        ("implicit", Box::new(|| s.implicit(black_box(x)))),
    ];
    let mut res = vec![f64::INFINITY; cases.len()];
    for _ in 0..3 {
        for (k, (_, f)) in cases.iter_mut().enumerate() { res[k] = res[k].min(min_ns(f.as_mut())); }
    }
    for (k, (name, _)) in cases.iter().enumerate() {
        eprintln!("{name:50} {:7.1} ns  ({:.2} powf)", res[k], res[k] / res[0]);
    }
}
