//! CPU of the laboratory's shear path against the contact solver's reuse angle, from one
//! consolidated specimen: `lab_shear_cost WORLD SCENE STRAIN ANGLE...`.
//!
//! WORLD is a consolidated world (a campaign run's `G3-HM.world.json.gz` unpacked), SCENE the
//! run's effective scene (`scene.toml` beside it). Each ANGLE (rad; 0 is the default, no
//! reuse) shears a copy of the world in compression by STRAIN on the path `curvdem triaxial`
//! takes (`protocol::shear` with the scene's servo, friction, overlap watchdog, records and
//! their measures at the scene's interval, each record written to a CSV file), and prints its
//! thread CPU per 1 % of axial strain, per step and per contact-step, and its ratio to the
//! first angle's. The runs go one after the other in one process, so their ratios share the
//! machine's load.
use std::path::Path;

use curvdem_kernels::dem::Params;
use curvdem_kernels::geom::SolverSettings;
use curvdem_lab::protocol::{self, Loading, Rig, ShearState};
use curvdem_lab::record::{Record, Recorder};
use curvdem_lab::triaxial::TriaxialScene;
use curvdem_lab::world_rig::DemRig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 5 {
        eprintln!("usage: lab_shear_cost WORLD SCENE STRAIN ANGLE...");
        std::process::exit(2);
    }
    let world = curvdem_lab::checkpoint::load(Path::new(&a[1])).expect("WORLD: a world or checkpoint file");
    let scene = TriaxialScene::from_toml(&std::fs::read_to_string(&a[2]).expect("SCENE: readable")).expect("SCENE: a triaxial scene");
    let strain: f64 = a[3].parse().expect("STRAIN: a number");
    let angles: Vec<f64> = a[4..].iter().map(|s| s.parse().expect("ANGLE: a number")).collect();
    let cfg = protocol::ProtocolConfig { final_strain: strain, ..scene.protocol.clone() };
    let d50 = scene.gsd.diameter_at(0.5);
    let dir = std::env::temp_dir();
    let mut first = None;
    for angle in angles {
        let mut rig = DemRig::from_world(world.clone(), scene.dt_fraction);
        let p = *rig.world.params();
        rig.world.set_params(Params { solver: SolverSettings { reuse_angle: angle, ..p.solver }, ..p }).expect("ANGLE: a valid solver.reuse_angle");
        rig.set_friction(scene.material.friction);
        let overlap = cfg.shear_overlap_limit.unwrap_or(Params::default().max_overlap_fraction);
        rig.world.set_max_overlap_fraction(overlap).expect("protocol.shear_overlap_limit");
        let mut state = ShearState::start(&rig, Loading::Compression);
        let csv = dir.join(format!("lab_shear_cost_{}_{angle:e}.csv", std::process::id()));
        let _ = std::fs::remove_file(&csv);
        let mut rec = Recorder::append(&csv).expect("record file");
        let (c0, z0) = (thread_cpu_ns(), rig.world.contacts().len());
        protocol::shear(&mut rig, &mut state, &cfg, d50, scene.material.density, u64::MAX, &mut |r: &Record| rec.write(r).map_err(|e| curvdem_lab::Error::io("writing", &csv, e)), &mut |_| {})
            .expect("shear");
        let cpu = (thread_cpu_ns() - c0) as f64 * 1e-9;
        // the contact-steps from the contacts at the start and the end (their mean per step)
        let contact_steps = 0.5 * (z0 + rig.world.contacts().len()) as f64 * state.steps as f64;
        let reached = state.axial_strain(&rig).abs();
        let per_percent = cpu / (reached * 100.0);
        let base = *first.get_or_insert(per_percent);
        println!(
            "reuse angle {angle:e} rad: {} steps to {:.4} in {:.1} s CPU: {:.1} s per 1 %, {:.2} ms per step, {:.0} ns per contact-step (the mean of the contacts at the start and the end); {:.3}× the first angle's CPU per 1 %",
            state.steps,
            reached,
            cpu,
            per_percent,
            cpu * 1e3 / state.steps as f64,
            cpu * 1e9 / contact_steps,
            per_percent / base
        );
        let _ = std::fs::remove_file(&csv);
    }
}

/// This thread's CPU time, ns (the first field of `/proc/thread-self/schedstat`).
fn thread_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat").ok().and_then(|s| s.split_whitespace().next()?.parse().ok()).unwrap_or(0)
}
