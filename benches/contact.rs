//! Contact detection cost per pair, cold and warm-started, for sphere, ellipsoid (ε = 1) and
//! superellipsoid (ε = 0.5, 1.4) pairs of the paper's family (η = 1.5), 64 random overlapping
//! configurations each (δ/r between 1e-4 and 1e-2, seeded). "warm" starts from the solution of
//! the same pair one step earlier (body j rotated by 1e-3 rad and moved by 1e-4 r).
//!
//! Run: `cargo bench --bench contact -- --warm-up-time 1 --measurement-time 2`.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use curvdem_kernels::geom::{contact, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};
use curvdem_lab::rng::SplitMix;


fn support(s: &Shape, p: &Pose, n: Vec3) -> Vec3 {
    match s.as_sphere() {
        Some(sp) => p.position + n * sp.radius,
        None => p.position + p.orientation.rotate(s.support_point(p.orientation.inverse_rotate(n))),
    }
}

type Case = (Shape, Pose, Shape, Pose, WarmStart);

fn cases(shape: Shape, seed: u64) -> Vec<Case> {
    let mut rng = SplitMix::new(seed);
    (0..64)
        .map(|_| {
            let pi = Pose { position: Vec3::ZERO, orientation: rng.quat() };
            let qj = rng.quat();
            let n = rng.unit();
            let delta = 10f64.powf(-4.0 + 2.0 * rng.next());
            let zero = Pose { position: Vec3::ZERO, orientation: qj };
            let pj = Pose { position: support(&shape, &pi, n) - support(&shape, &zero, -n) - n * delta, orientation: qj };
            // One step earlier.
            let before = Pose { position: pj.position - n * 1e-4, orientation: Quat::from_axis_angle(rng.unit(), 1e-3).mul(qj) };
            let mut warm = WarmStart::default();
            let _ = contact(&shape, &pi, &shape, &before, &mut warm).unwrap();
            (shape, pi, shape, pj, warm)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let shapes: [(&str, Shape); 4] = [
        ("sphere", Shape::Sphere(Sphere::new(1.0).unwrap())),
        ("ellipsoid_eps1.0", Shape::Superellipsoid(Superellipsoid::paper_family(1.0, 1.5, 1.0).unwrap())),
        ("superellipsoid_eps0.5", Shape::Superellipsoid(Superellipsoid::paper_family(1.0, 1.5, 0.5).unwrap())),
        ("superellipsoid_eps1.4", Shape::Superellipsoid(Superellipsoid::paper_family(1.0, 1.5, 1.4).unwrap())),
    ];
    let mut g = c.benchmark_group("contact");
    g.throughput(Throughput::Elements(64));
    for (name, s) in shapes {
        let cs = cases(s, 0xbe_4c4);
        g.bench_function(format!("{name}/cold"), |b| {
            b.iter(|| {
                for (si, pi, sj, pj, _) in &cs {
                    black_box(contact(si, pi, sj, pj, &mut WarmStart::default()).unwrap());
                }
            })
        });
        g.bench_function(format!("{name}/warm"), |b| {
            b.iter(|| {
                for (si, pi, sj, pj, w) in &cs {
                    let mut w = *w;
                    black_box(contact(si, pi, sj, pj, &mut w).unwrap());
                }
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
