//! Instruction-count driver for the superellipsoid contact (for `valgrind --tool=callgrind`,
//! which is immune to machine load): the 64 warm-started cases of `benches/contact.rs` for one
//! shape (paper family, r = 1, η = 1.5, ε from the first argument), repeated `reps` times.
//! Per-contact cost = (Ir(reps) − Ir(0)) / (64 · reps). Also prints the largest error of the
//! 64 solves against the constructed common normal and overlap (r = 1), and the wall time per
//! pair of the repeated loop (indicative: use callgrind, or interleaved runs, for ratios).
//!
//! With a fourth argument `prepared`, the same solves go through the DEM loop's route
//! ([`contact_prepared`] of bodies prepared once), which leaves out the per-call validation
//! and the shape's constants: the difference is what `contact` adds per call.
//!
//! Run: `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/contact_cost 0.5 200 warm [prepared]`

use curvdem_kernels::geom::{contact, contact_prepared, Pose, PreparedSuperellipsoid, SolverSettings, WarmStart};
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};
use std::hint::black_box;
use curvdem_lab::rng::SplitMix;


fn support(s: &Superellipsoid, p: &Pose, n: Vec3) -> Vec3 { p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n))) }

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let eps: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(0.5);
    let reps: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(100);
    let warm_start = args.get(3).map_or(true, |a| a != "cold");
    let prepared = args.get(4).is_some_and(|a| a == "prepared");
    let s = Superellipsoid::paper_family(1.0, 1.5, eps).unwrap();
    let shape = Shape::Superellipsoid(s);
    let mut rng = SplitMix::new(0xbe_4c4);
    let cases: Vec<(Pose, Pose, WarmStart, Vec3, f64)> = (0..64)
        .map(|_| {
            let pi = Pose { position: Vec3::ZERO, orientation: rng.quat() };
            let qj = rng.quat();
            let n = rng.unit();
            let delta = 10f64.powf(-4.0 + 2.0 * rng.next());
            let zero = Pose { position: Vec3::ZERO, orientation: qj };
            let pj = Pose { position: support(&s, &pi, n) - support(&s, &zero, -n) - n * delta, orientation: qj };
            let before = Pose { position: pj.position - n * 1e-4, orientation: Quat::from_axis_angle(rng.unit(), 1e-3).mul(qj) };
            let mut warm = WarmStart::default();
            let _ = contact(&shape, &pi, &shape, &before, &mut warm).unwrap();
            (pi, pj, warm, n, delta)
        })
        .collect();
    // Accuracy of the warm solves against the constructed common normal and overlap (exact up
    // to the rounding of the support points); outside the counted loop.
    let (mut err_delta, mut err_normal) = (0.0f64, 0.0f64);
    for (pi, pj, w, n, delta) in &cases {
        let mut w = if warm_start { *w } else { WarmStart::default() };
        let c = contact(&shape, pi, &shape, pj, &mut w).unwrap().expect("overlap");
        err_delta = err_delta.max((c.delta - delta).abs());
        err_normal = err_normal.max((c.normal - *n).norm());
    }
    let bodies: Vec<(PreparedSuperellipsoid, PreparedSuperellipsoid)> = cases
        .iter()
        .map(|(pi, pj, ..)| (PreparedSuperellipsoid::new(&shape, pi).expect("valid"), PreparedSuperellipsoid::new(&shape, pj).expect("valid")))
        .collect();
    let mut iters = 0u64;
    let start = std::time::Instant::now();
    for _ in 0..reps {
        for ((pi, pj, w, _, _), (bi, bj)) in cases.iter().zip(&bodies) {
            let mut w = if warm_start { *w } else { WarmStart::default() };
            let c = if prepared { contact_prepared(bi, bj, &mut w, &SolverSettings::DEFAULT) } else { contact(&shape, pi, &shape, pj, &mut w) };
            if let Some(c) = black_box(c.unwrap()) { iters += u64::from(c.iterations); }
        }
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / (64 * reps.max(1)) as f64;
    println!("eps {eps} reps {reps} warm {warm_start} prepared {prepared} {ns:.0} ns per pair; mean iterations {:.3}; against the construction: max |δ − δ0|/r {err_delta:.2e}, normal {err_normal:.2e} rad", iters as f64 / (64 * reps.max(1)) as f64);
}
