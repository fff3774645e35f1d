//! DEM loop cost: ns per particle-step and per contact-step on dense packings at ~100 kPa
//! (N ≈ 1000, 5000, 27 000), spheres and superellipsoids, HM and LS; and the idealised
//! floor: a loop over a fixed contact list (no neighbour search, no walls).
//!
//! Packings are made once (jittered grid → affine compression → six-wall servo at 100 kPa
//! with LS1, μ = 0.5) and cached as checkpoints under `target/bench_packings/`.
//! Run briefly: `cargo bench --bench dem -- --warm-up-time 1 --measurement-time 2`.
//! `DEM_BENCH_SIZES=1000,5000` limits the sizes; `DEM_BENCH_SHAPES=sphere` the shapes.
//!
//! Measured 2026-12-12 on the shared 2-core machine at load average 8–10, so absolute times
//! are inflated several-fold; ratios within one run are what these numbers support.
//! Sphere HM, ns per particle-step (loop / idealised floor): N = 1000: 328 / 47 (7.0×);
//! N = 4913: 2219 / 170; N = 27 000: 2048 / 315 (6.5×); LS 452, 1750, 1827. Z ≈ 3.4–3.7.
//! Contention-free instruction counts (callgrind, `tests/run_perf_probe.rs`, N = 1000 HM):
//! 1486 instructions per particle-step for the loop vs 469 for the floor (3.2×). Where the
//! difference goes: the Verlet list has 1.7× as many pairs as contacts, each distance-tested;
//! six wall tests per particle; the double-buffered state (five arrays) and the 64-byte pair
//! state rewritten every step (what makes a tripped step roll back); the 144-byte contact
//! record per contact for the measures (≈ 30 % of the wall clock at N = 4913); energy
//! bookkeeping for the watchdog; bounds checks on the pair loop's indexed arrays.
//! Superellipsoids (η = 1.25, ε = 0.8, N = 1000, Z ≈ 3.1–3.4, same load): HM 15.5 µs and LS
//! 12.5 µs per contact-step (HM/LS = 1.24); about 60 % of it is `powf` inside the
//! superellipsoid support maps of the contact detection. N = 5000 and 27 000 not run.
//! After the contact-kernel speed-up (2026-12-17, load ≈ 3, `DEM_BENCH_SIZES=1000
//! DEM_BENCH_SHAPES=superellipsoid`): HM 2.80 µs and LS 2.28 µs per contact-step
//! (HM/LS = 1.23; absolute times not comparable with the line above, the load differed).
//! With the orientations drawn from the laboratory's SplitMix64 (a different packing: HM
//! Z = 3.38, LS Z = 3.55) and the contact-shortcut guard, two runs on an idle machine gave
//! HM 2.58 / 2.75 µs and LS 1.64 / 2.05 µs per contact-step (HM/LS = 1.58 / 1.34): the
//! ratio moves by more than the kernel change between runs.
//! 2026-12-18, the same machine with one other job: HM 2196 → 1634 ns and LS 1646 → 1007 ns
//! per contact-step (1.34×, 1.63×) from extrapolated warm starts and separation certificates.
//! 2026-12-23, the consolidated 5000-grain G3 specimen of the campaign
//! (`reference/lab/campaign/g3-5000-s1/G3-HM.world.json.gz`, HM, Z = 7.1, stepped by
//! `examples/dem_profile.rs` with its own parameters): HM 7 559 → 6 028 instructions per
//! contact-step (callgrind, 5 steps), CPU time 1.50 → 1.21 µs per contact-step (three
//! interleaved 40-step runs, load ≈ 14 on 2 cores: 1.24×), from the pair curvatures of the
//! solver's own tensors (`geom::contact_and_curvatures`). On that specimen the neighbour
//! list's non-spherical pairs reach the contact solve 90 644 times for 89 206 contacts
//! (bounding spheres and separation certificates reject the rest): a finer broad phase has
//! nothing left to gain there. Where the 6 028 instructions go: Newton 1 830; the rest of the
//! contact call 1 880 (the dispatcher's checks, broad phase, curvatures and ω with its `atan2`
//! 1 200; the posed maps, warm start and contact record 680); the elliptical HM stiffness 610;
//! the rest of the step (law, integration with the DLM rotation's `sin_cos`, walls, records)
//! 1 710.
//! Neighbour-list build alone (loose jittered grid): 568, 577, 595 ns per particle at
//! N = 512, 4913, 50 653: flat, i.e. O(N); a build happens every few hundred steps.

use std::path::PathBuf;
use std::time::Instant;

mod ideal_loop;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use curvdem_lab::checkpoint;
use curvdem_lab::rng::SplitMix;
use curvdem_lab::scene::{jittered_grid, GridSpec};
use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::measure;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::Vec3;

const R0: f64 = 3e-4;
const SIGMA0: f64 = 1e5;

fn side(n: usize) -> usize { (n as f64).cbrt().round() as usize }

fn cache_path(kind: &str, n: usize) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench_packings");
    std::fs::create_dir_all(&d).unwrap();
    d.join(format!("{kind}_{n}.json"))
}

/// A dense packing of `m³` particles at ~100 kPa (cached).
fn packing(kind: &str, m: usize) -> World {
    let n = m * m * m;
    let path = cache_path(kind, n);
    if let Ok(w) = checkpoint::load(&path) {
        return w;
    }
    let t0 = Instant::now();
    let params = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), friction: 0.5, servo: ServoParams { alpha: 0.5, max_velocity: 0.02, integral: 0.0 }, ..Params::default() };
    let l = 2.2 * R0 * m as f64;
    let mut w = World::new(params, Vec3::ZERO, Vec3::splat(l)).unwrap();
    let g = jittered_grid(GridSpec { n: [m, m, m], r0: R0, seed: 2018 }, Vec3::ZERO, PAPER_DENSITY).unwrap();
    let mut rng = SplitMix::new(77);
    for sp in g {
        let spec = if kind == "sphere" {
            sp
        } else {
            // paper-family superellipsoid η = 1.25, ε = 0.8 inside the sphere's bounding radius
            let r = sp.shape_radius();
            let se0 = Superellipsoid::paper_family(1.0, 1.25, 0.8).unwrap();
            let k = r / se0.bounding_radius();
            let se = Superellipsoid::paper_family(k, 1.25, 0.8).unwrap();
            let q = rng.quat();
            ParticleSpec::superellipsoid(se, sp.position, q, PAPER_DENSITY).unwrap()
        };
        w.add_particle(spec).unwrap();
    }
    w.set_dt_fraction(0.5).unwrap();
    // affine compression until the contacts carry ~20 kPa
    for _ in 0..400 {
        w.step(100).unwrap();
        let p = measure::mean_stress(&measure::stress_from_contacts(&w));
        if p > 0.2 * SIGMA0 {
            break;
        }
        w.affine_scale(Vec3::splat(0.996)).unwrap();
        w.zero_velocities();
    }
    w.set_isotropic_stress(SIGMA0).unwrap();
    for _ in 0..100 {
        w.step(200).unwrap();
        if (0..6).all(|k| (w.wall_stress(k) / SIGMA0 - 1.0).abs() < 0.03) {
            break;
        }
    }
    eprintln!(
        "packing {kind} N={n}: Z = {:.2}, wall stress {:.3e} Pa, {} steps, made in {:.1} s",
        measure::coordination_number(&w),
        (0..6).map(|k| w.wall_stress(k)).sum::<f64>() / 6.0,
        w.steps(),
        t0.elapsed().as_secs_f64()
    );
    checkpoint::save(&w, &path).unwrap();
    w
}

trait ShapeRadius {
    fn shape_radius(&self) -> f64;
}
impl ShapeRadius for ParticleSpec {
    fn shape_radius(&self) -> f64 {
        self.shape.bounding_radius()
    }
}

fn with_model(mut w: World, model: ContactLaw) -> World {
    let p = Params { model, ..*w.params() };
    w.set_params(p).unwrap();
    w.set_dt_fraction(0.5).unwrap();
    w.step(50).unwrap();
    w
}

fn sizes() -> Vec<usize> {
    std::env::var("DEM_BENCH_SIZES")
        .map(|s| s.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .unwrap_or_else(|_| vec![1000, 5000, 27000])
}

fn shapes() -> Vec<String> {
    std::env::var("DEM_BENCH_SHAPES").map(|s| s.split(',').filter(|x| !x.is_empty()).map(String::from).collect()).unwrap_or_else(|_| vec!["sphere".into(), "superellipsoid".into()])
}

fn bench_loop(c: &mut Criterion) {
    for kind in shapes() {
        for n in sizes() {
            let base = packing(&kind, side(n));
            for (name, model) in [("HM", ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ)), ("LS", ContactLaw::LinearSpring(LinearSpring::LS1))] {
                let mut w = with_model(base.clone(), model);
                let np = w.len();
                let steps = 5u64;
                let mut g = c.benchmark_group(format!("dem_{kind}_{name}"));
                g.throughput(Throughput::Elements(np as u64 * steps));
                g.sample_size(10);
                let mut stats = (0u64, 0u64, 0u128);
                g.bench_function(format!("N{np}"), |b| {
                    b.iter_custom(|iters| {
                        let t = Instant::now();
                        for _ in 0..iters {
                            let st = w.step(steps).unwrap();
                            stats.0 += st.particle_steps;
                            stats.1 += st.contact_steps;
                        }
                        let e = t.elapsed();
                        stats.2 += e.as_nanos();
                        e
                    })
                });
                g.finish();
                // Benchmarks left out by a filter ran no iterations: print nothing for them.
                if stats.0 == 0 { continue; }
                eprintln!(
                    "RESULT {kind} {name} N={np}: {:.1} ns/particle-step, {:.1} ns/contact-step, Z = {:.2}",
                    stats.2 as f64 / stats.0 as f64,
                    stats.2 as f64 / stats.1 as f64,
                    2.0 * stats.1 as f64 / stats.0 as f64
                );
            }
        }
    }
}

/// The floor: see `ideal_loop.rs`.
fn bench_ideal(c: &mut Criterion) {
    if !shapes().iter().any(|s| s == "sphere") {
        return;
    }
    for n in sizes() {
        let w = with_model(packing("sphere", side(n)), ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ));
        let mut il = ideal_loop::IdealLoop::from_world(&w);
        let np = il.len();
        let nc = il.pairs.len();
        let steps = 5u64;
        let mut g = c.benchmark_group("dem_ideal_sphere_HM");
        g.throughput(Throughput::Elements(np as u64 * steps));
        g.sample_size(10);
        let mut tot = (0u64, 0u128);
        g.bench_function(format!("N{np}"), |b| {
            b.iter_custom(|iters| {
                let t0 = Instant::now();
                for _ in 0..iters * steps {
                    il.step();
                }
                let e = t0.elapsed();
                tot.0 += iters * steps;
                tot.1 += e.as_nanos();
                e
            })
        });
        g.finish();
        if tot.0 == 0 { continue; }
        eprintln!(
            "RESULT ideal sphere HM N={np}: {:.1} ns/particle-step, {:.1} ns/contact-step ({nc} contacts)",
            tot.1 as f64 / (tot.0 as f64 * np as f64),
            tot.1 as f64 / (tot.0 as f64 * nc as f64),
        );
    }
}

/// Neighbour-list build alone, N = 500 … 50 000 on jittered grids: O(N) means a flat cost per
/// particle.
fn bench_neighbour(c: &mut Criterion) {
    let mut g = c.benchmark_group("neighbour_build");
    g.sample_size(10);
    for n in [500usize, 5000, 50_000] {
        let m = side(n);
        let specs = jittered_grid(GridSpec { n: [m, m, m], r0: R0, seed: 9 }, Vec3::ZERO, PAPER_DENSITY).unwrap();
        let pos: Vec<Vec3> = specs.iter().map(|s| s.position).collect();
        let rad: Vec<f64> = specs.iter().map(|s| s.shape_radius()).collect();
        let mut nl = curvdem_kernels::dem::NeighbourList::new(0.2 * R0);
        let mut hist: Vec<u8> = Vec::new();
        let mut scratch: Vec<u8> = Vec::new();
        g.throughput(Throughput::Elements(pos.len() as u64));
        let mut tot = (0u64, 0u128);
        g.bench_function(format!("N{}", pos.len()), |b| {
            b.iter_custom(|iters| {
                let t = Instant::now();
                for _ in 0..iters {
                    nl.build(&pos, &rad, &mut hist, &mut scratch);
                }
                let e = t.elapsed();
                tot.0 += iters;
                tot.1 += e.as_nanos();
                e
            })
        });
        if tot.0 == 0 { continue; }
        eprintln!("RESULT neighbour build N={}: {:.1} ns/particle, {} pairs", pos.len(), tot.1 as f64 / (tot.0 as f64 * pos.len() as f64), nl.pairs.len());
    }
    g.finish();
}

criterion_group!(benches, bench_loop, bench_ideal, bench_neighbour);
criterion_main!(benches);
