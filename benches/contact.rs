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

/// A small seeded generator (SplitMix64) so the bench needs no RNG crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0, 2.0 * self.next() - 1.0);
            if v.norm() > 0.1 && v.norm() < 1.0 { return v.try_normalize().unwrap(); }
        }
    }
    fn quat(&mut self) -> Quat { Quat::from_axis_angle(self.unit(), std::f64::consts::TAU * self.next()) }
}

fn support(s: &Shape, p: &Pose, n: Vec3) -> Vec3 {
    match s {
        Shape::Sphere(sp) => p.position + n * sp.radius,
        Shape::Superellipsoid(se) => p.position + p.orientation.rotate(se.support_point(p.orientation.inverse_rotate(n))),
    }
}

type Case = (Shape, Pose, Shape, Pose, WarmStart);

fn cases(shape: Shape, seed: u64) -> Vec<Case> {
    let mut rng = Rng(seed);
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
