//! Steps a packing for profiling: `dem_profile PACKING MODEL STEPS [REUSE]`.
//! PACKING is a cached bench packing `KIND_N` (`target/bench_packings/KIND_N.json`, made by
//! `cargo bench --bench dem`) stepped with MODEL = HM or LS at half the critical step, or a
//! path to a world or checkpoint file (e.g. the campaign's consolidated G3 specimen,
//! `reference/lab/campaign/g3-5000-s1/G3-HM.world.json.gz` unpacked) stepped with its own
//! parameters and time step (MODEL `-`). Prints the time, Z, and ns per contact-step.
use curvdem_kernels::dem::Params;
use curvdem_kernels::geom::SolverSettings;
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let arg = a.get(1).map_or("superellipsoid_1000", |s| s);
    let file = arg.contains('/') || arg.ends_with(".json");
    let path = if file { arg.to_string() } else { format!("{}/target/bench_packings/{}.json", env!("CARGO_MANIFEST_DIR"), arg) };
    let mut w = curvdem_lab::checkpoint::load(std::path::Path::new(&path)).expect("packing");
    let m = a.get(2).map_or("HM", |s| s);
    if m != "-" {
        let model = if m == "HM" { ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ) } else { ContactLaw::LinearSpring(LinearSpring::LS1) };
        let p = Params { model, ..*w.params() };
        w.set_params(p).unwrap();
        w.set_dt_fraction(0.5).unwrap();
    }
    let steps: u64 = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(20);
    // REUSE: the contact solver's reuse angle, rad (`SolverSettings::reuse_angle`; given as 0,
    // the parameters are set again as for any other value, so that both runs rebuild alike)
    if let Some(angle) = a.get(4).map(|s| s.parse::<f64>().expect("REUSE: a number")) {
        let p = Params { solver: SolverSettings { reuse_angle: angle, ..w.params().solver }, ..*w.params() };
        w.set_params(p).unwrap();
    }
    let (t, c0) = (std::time::Instant::now(), thread_cpu_ns());
    let st = w.step(steps).unwrap();
    let (el, cpu) = (t.elapsed().as_secs_f64(), (thread_cpu_ns() - c0) as f64 * 1e-9);
    let cs = st.contact_steps;
    println!(
        "{} steps in {:.3} s wall, {:.3} s CPU, Z = {:.2}, {:.0} ns CPU per contact-step ({} contact-steps, {:.3} solver iterations per solve, {} solves, {} reused), state digest {:016x}",
        steps, el, cpu, curvdem_kernels::measure::coordination_number(&w), cpu * 1e9 / cs as f64, cs, st.solver_iterations as f64 / st.solves.max(1) as f64, st.solves, st.reused, digest(&w)
    );
}

/// CPU time of this thread, ns (`/proc/thread-self/schedstat`, Linux; 0 elsewhere): on a
/// loaded machine it excludes the time the thread waited for a core.
fn thread_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat").ok().and_then(|s| s.split_whitespace().next()?.parse().ok()).unwrap_or(0)
}

/// FNV-1a over the positions' and orientations' bits: equal digests for bit-identical states.
fn digest(w: &curvdem_kernels::dem::World) -> u64 {
    let mut h = 0xcbf29ce484222325u64;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x100000001b3);
        }
    };
    for p in w.positions() {
        eat(p.x);
        eat(p.y);
        eat(p.z);
    }
    for q in w.orientations() {
        eat(q.w);
        eat(q.x);
        eat(q.y);
        eat(q.z);
    }
    h
}
