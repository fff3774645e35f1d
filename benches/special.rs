//! Criterion benches of the special functions and the Hertz–Mindlin stiffness, every method.
//! Each iteration evaluates a fixed batch of 64 inputs; the reported time divided by 64 is the
//! cost per call. Run: `cargo bench --bench special -- --warm-up-time 1 --measurement-time 2`.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use curvdem_lab::rng::SplitMix;
use curvdem_kernels::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked;
use curvdem_kernels::phys::hertz_mindlin_sphere::hertz_mindlin_sphere_unchecked;
use curvdem_kernels::phys::{ContactCurvatures, ElasticMaterial};
use curvdem_kernels::special::ellipse_ratio::{ellipse_ratio_accurate, ellipse_ratio_paper};
use curvdem_kernels::special::elliptic::{elliptic_agm, elliptic_paper};
use curvdem_kernels::Method;

const N: usize = 64;

/// Deterministic inputs: m on (0, 1), β log-spaced on [1, 1e4] (typical grain contacts), and
/// contact curvatures of superellipsoid-like grains.
fn inputs() -> (Vec<f64>, Vec<f64>, Vec<ContactCurvatures>) {
    let ms: Vec<f64> = (0..N).map(|i| (i as f64 + 0.5) / N as f64).collect();
    let betas: Vec<f64> = (0..N).map(|i| 10f64.powf(4.0 * i as f64 / N as f64)).collect();
    let mut rng = SplitMix::new(0x2545_f491_4f6c_dd1d);
    let mut u = || rng.next();
    let curv = (0..N)
        .map(|_| {
            let r1i = 1e3 + 9e3 * u();
            let r1j = 1e3 + 9e3 * u();
            ContactCurvatures { rho1_i: r1i, rho2_i: r1i * (0.1 + 0.9 * u()), rho1_j: r1j, rho2_j: r1j * (0.1 + 0.9 * u()), omega: 3.0 * u() }
        })
        .collect();
    (ms, betas, curv)
}

fn bench(c: &mut Criterion) {
    let (ms, betas, curv) = inputs();
    let mat = ElasticMaterial::QUARTZ;
    let mut g = c.benchmark_group("special");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("elliptic/accurate", |b| b.iter(|| for &m in &ms { black_box(elliptic_agm(black_box(m), 1.0 - m)); }));
    g.bench_function("elliptic/paper", |b| b.iter(|| for &m in &ms { black_box(elliptic_paper(black_box(1.0 - m))); }));
    g.bench_function("ellipse_ratio/accurate", |b| b.iter(|| for &x in &betas { black_box(ellipse_ratio_accurate(black_box(x)).ok()); }));
    g.bench_function("ellipse_ratio/paper", |b| b.iter(|| for &x in &betas { black_box(ellipse_ratio_paper(black_box(x))); }));
    for (name, method) in [("hm_elliptic/accurate", Method::Accurate), ("hm_elliptic/paper", Method::Paper)] {
        g.bench_function(name, |b| b.iter(|| for cc in &curv { black_box(hertz_mindlin_elliptic_unchecked(black_box(cc), 1e-6, &mat, &mat, method)); }));
    }
    g.bench_function("hm_sphere", |b| b.iter(|| for cc in &curv { black_box(hertz_mindlin_sphere_unchecked(black_box(1.0 / cc.rho1_i), 1e-6, &mat, &mat)); }));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
