//! Steps a cached bench packing (`target/bench_packings/KIND_N.json`, made by
//! `cargo bench --bench dem`) for profiling: `dem_profile KIND_N MODEL STEPS`, MODEL = HM or LS.
use curvdem_kernels::dem::Params;
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let path = format!("{}/target/bench_packings/{}.json", env!("CARGO_MANIFEST_DIR"), a.get(1).map_or("superellipsoid_1000", |s| s));
    let mut w = curvdem_lab::checkpoint::load(std::path::Path::new(&path)).expect("packing");
    let model = if a.get(2).map_or("HM", |s| s) == "HM" { ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ) } else { ContactLaw::LinearSpring(LinearSpring::LS1) };
    let p = Params { model, ..*w.params() };
    w.set_params(p).unwrap();
    w.set_dt_fraction(0.5).unwrap();
    let steps: u64 = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(20);
    let t = std::time::Instant::now();
    w.step(steps).unwrap();
    println!("{} steps in {:.3} s, Z = {:.2}", steps, t.elapsed().as_secs_f64(), curvdem_kernels::measure::coordination_number(&w));
}
