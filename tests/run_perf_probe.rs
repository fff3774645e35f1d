//! Perf probe (ignored by default): where the step's time goes on a cached bench packing.
//! `cargo test --release --test run_perf_probe -- --ignored --nocapture` after the bench has
//! made `target/bench_packings/sphere_1000.json`.

use std::time::Instant;

#[path = "../benches/ideal_loop.rs"]
#[allow(dead_code)]
mod ideal_loop;

use curvdem_kernels::dem::Params;
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;

#[test]
#[ignore]
fn probe() {
    let name = std::env::var("PROBE_PACKING").unwrap_or_else(|_| "sphere_1000".into());
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("target/bench_packings/{name}.json"));
    let Ok(base) = curvdem_lab::checkpoint::load(&path) else { return };
    for (label, f) in [
        ("default", (|p: Params| p) as fn(Params) -> Params),
        ("no record", |p: Params| Params { record_contacts: false, ..p }),
    ] {
        let mut w = base.clone();
        let p = f(Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), ..*w.params() });
        w.set_params(p).unwrap();
        w.set_dt_fraction(0.5).unwrap();
        w.step(10).unwrap();
        let b0 = w.neighbour_list().builds;
        let t = Instant::now();
        let n: u64 = std::env::var("PROBE_STEPS").map(|s| s.parse().unwrap()).unwrap_or(2000);
        let st = w.step(n).unwrap();
        let ns = t.elapsed().as_nanos() as f64;
        eprintln!("{label}: {:.1} ns/particle-step, {:.1} ns/contact-step, {} rebuilds, {} pairs listed, {} contacts", ns / st.particle_steps.max(1) as f64, ns / st.contact_steps.max(1) as f64, w.neighbour_list().builds - b0, w.neighbour_list().pairs.len(), w.contacts().len());
    }
    // the idealised floor on the same packing
    let mut w = base.clone();
    w.set_params(Params { model: ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ), ..*w.params() }).unwrap();
    w.set_dt_fraction(0.5).unwrap();
    w.step(10).unwrap();
    let mut il = ideal_loop::IdealLoop::from_world(&w);
    let n: u64 = std::env::var("PROBE_STEPS").map(|s| s.parse().unwrap()).unwrap_or(2000);
    let t = Instant::now();
    for _ in 0..n {
        il.step();
    }
    let ns = t.elapsed().as_nanos() as f64;
    eprintln!("ideal: {:.1} ns/particle-step", ns / (n as f64 * il.len() as f64).max(1.0));
}
