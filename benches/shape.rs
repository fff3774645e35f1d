//! Cost of the superellipsoid curvature routes and of the sphere / ellipsoid fast paths.
//! Run: `cargo bench --bench shape -- --warm-up-time 1 --measurement-time 2`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use curvdem_kernels::shape::{Sphere, Superellipsoid};

fn bench(c: &mut Criterion) {
    let s = Superellipsoid::paper_family(1.0, 1.25, 0.8).unwrap();
    let gen = Superellipsoid::new(1.0, 1.3, 0.8, 0.6, 1.3).unwrap();
    let ell = Superellipsoid::new(1.0, 1.3, 0.8, 1.0, 1.0).unwrap();
    let sph = Superellipsoid::new(1.0, 1.0, 1.0, 1.0, 1.0).unwrap();
    let (t, p) = (0.7, 0.4);
    let x = s.point(t, p);
    let xg = gen.point(t, p);
    let xe = ell.point(t, p);
    let xs = sph.point(t, p);
    let mut g = c.benchmark_group("curvature");
    g.bench_function("implicit_at_point_paper_shape", |b| b.iter(|| s.curvature(black_box(x))));
    g.bench_function("implicit_at_point_general", |b| b.iter(|| gen.curvature(black_box(xg))));
    g.bench_function("parametric_at_angles", |b| b.iter(|| s.curvature_parametric(black_box(t), black_box(p))));
    g.bench_function("implicit_at_angles", |b| b.iter(|| s.curvature_at(black_box(t), black_box(p))));
    g.bench_function("ellipsoid_fast_path", |b| b.iter(|| ell.curvature(black_box(xe))));
    g.bench_function("sphere_fast_path", |b| b.iter(|| sph.curvature(black_box(xs))));
    let sp = Sphere::new(1.0).unwrap();
    g.bench_function("sphere_shape", |b| b.iter(|| sp.curvature(black_box(xs))));
    g.finish();
    let mut g = c.benchmark_group("baseline");
    g.bench_function("one_powf", |b| b.iter(|| curvdem_kernels::math::powf(black_box(0.37), black_box(2.5))));
    g.finish();
    let mut g = c.benchmark_group("surface");
    g.bench_function("support_point", |b| b.iter(|| s.support_point(black_box(x))));
    g.bench_function("implicit", |b| b.iter(|| s.implicit(black_box(x))));
    g.bench_function("outward_normal", |b| b.iter(|| s.outward_normal(black_box(x))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
