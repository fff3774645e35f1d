//! Sphere loop cost, curvdem against LIGGGHTS on the same random packing and scene:
//! `sphere_cost N STEPS [DIR] [REPEATS]`.
//!
//! The packing: a jittered grid of ≈ N quartz spheres (radii uniform in [0.8, 1] · 0.3 mm, the
//! paper's scaled density) compressed in curvdem (HM, μ = 0.1, frictionless walls, local
//! damping 0.3) affinely until the contacts carry 20 kPa, then by the six-wall servo to 100 kPa
//! (N = 5184: Z = 4.7 in 65 s; N = 50 653: Z = 3.2, the servo not settled after 24 200 steps, in
//! 13 min); cached as `DIR/packing_N.json`. The scene both codes step:
//! those positions and radii at rest, no contact history, Hertz–Mindlin quartz with μ = 0.5,
//! no damping, six fixed Hertz–Mindlin walls (quartz, μ = 0.5) at the packing's box, no
//! gravity, dt = ¼ of curvdem's critical step, Verlet skin 0.2 r_max checked every step (the
//! rebuild at half the skin in both). The scene is written as `DIR/scene_N.json` so that
//! `dem_profile DIR/scene_N.json - STEPS` steps exactly it (old and new builds: same digest).
//!
//! Timed, REPEATS times (default 3), each time curvdem then LIGGGHTS: curvdem's thread CPU
//! over STEPS steps after 10 warm-up steps; LIGGGHTS' process CPU (user + system of the child,
//! `/proc/self/stat`) of a deck running 10 + STEPS steps minus that of the same deck running
//! 10 steps (start-up, reading and the warm-up cancel), one process on one core. Printed: the
//! median CPU ns per particle-step of each, the median of the pairs' ratios with their range
//! and each pair (the machine's load moves a single run by more than a change to the loop
//! does; the two runs of a pair share a load), the contact counts at the end, and curvdem's
//! heap per particle (particles, pairs with their states, contact records, wall states,
//! scratch), against LIGGGHTS' own "Memory usage per processor".
//!
//! Measured 2026-12-24 on the shared 2-core machine (load 8–10), curvdem / LIGGGHTS per
//! particle-step: 1.23–1.40 at N = 5184 (1000 steps, four runs), 1.19 at 50 653 (200 steps);
//! after the pair buffers were written once per pair 0.79 and 0.85 (N = 5184, two runs), and
//! 1.15 on 2026-12-25 (one run, a campaign part on the other core): the ratio moves with the
//! load by more than the changes. With the records written on a call's last step only, 0.976
//! (median of three pairs, range 0.608–0.995, a campaign part on the other core; curvdem 1 887
//! instructions per particle-step, LIGGGHTS 2 137 by callgrind). The table rows are in README's
//! Speed section.
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use curvdem_kernels::dem::{Params, ParticleSpec, World};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;
use curvdem_lab::scene::{jittered_grid, GridSpec};

const R0: f64 = 3e-4;
/// The paper's scaled density (`dem::PAPER_DENSITY`), kg/m³.
const DENSITY: f64 = curvdem_kernels::dem::PAPER_DENSITY;
const SIGMA0: f64 = 1e5;
const MU: f64 = 0.5;
/// Friction while the packing is made (lower than the scene's: a denser packing, Z ≈ 4 at 100 kPa).
const MU_PREPARATION: f64 = 0.1;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let n: usize = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(5000);
    let steps: u64 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let dir = PathBuf::from(a.get(3).map_or("target/sphere_cost", |s| s));
    let repeats: usize = match a.get(4).map(|s| s.parse::<usize>()) {
        None => 3,
        Some(Ok(r)) if r >= 1 => r,
        _ => {
            eprintln!("REPEATS: a whole number >= 1 (the curvdem/LIGGGHTS pairs of runs)");
            std::process::exit(2);
        }
    };
    std::fs::create_dir_all(&dir).expect("output directory");
    let packing = packing(n, &dir);
    let scene = scene(&packing);
    curvdem_lab::checkpoint::save(&scene, &dir.join(format!("scene_{n}.json"))).expect("scene");
    let n = scene.len();
    // curvdem and LIGGGHTS one after the other, REPEATS times: each pair of runs sees about the
    // same load, and the spread of the ratios shows how much the load moved it
    let mut runs = Vec::new();
    let mut last = None;
    for _ in 0..repeats {
        let mut w = scene.clone();
        w.step(10).expect("warm-up");
        let c0 = thread_cpu_ns();
        let st = w.step(steps).expect("timed steps");
        let cpu = (thread_cpu_ns() - c0) as f64 * 1e-9;
        let ns_c = cpu * 1e9 / (n as f64 * steps as f64);
        let (lig_cpu, lig_contacts, lig_mem) = liggghts(&scene, &dir, steps);
        let ns_l = lig_cpu * 1e9 / (n as f64 * steps as f64);
        runs.push((ns_c, ns_l));
        last = Some((w, st, lig_contacts, lig_mem));
    }
    let (w, st, lig_contacts, lig_mem) = last.expect("REPEATS >= 1");
    let heap = w.heap_bytes() as f64 / n as f64;
    let mut ratios: Vec<f64> = runs.iter().map(|(c, l)| c / l).collect();
    ratios.sort_by(f64::total_cmp);
    let median = |v: &[f64]| if v.len() % 2 == 1 { v[v.len() / 2] } else { 0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2]) };
    let mut ns_c: Vec<f64> = runs.iter().map(|r| r.0).collect();
    let mut ns_l: Vec<f64> = runs.iter().map(|r| r.1).collect();
    ns_c.sort_by(f64::total_cmp);
    ns_l.sort_by(f64::total_cmp);
    let each: Vec<String> = runs.iter().map(|(c, l)| format!("{:.1}/{:.1} = {:.3}", c, l, c / l)).collect();
    println!(
        "N = {n}, {steps} steps, dt = {:.3e} s; curvdem: Z = {:.2}, {} contacts, {:.0} contact-steps per particle-step, {:.1} listed pairs per contact, {:.1} ns CPU per particle-step (median of {repeats}), heap {heap:.0} B per particle ({}); LIGGGHTS: {lig_contacts} contacts, {:.1} ns CPU per particle-step (median), {:.0} B per particle (its \"Memory usage per processor\"); curvdem / LIGGGHTS = {:.3} (median of {repeats} interleaved pairs, range {:.3}–{:.3}; each pair curvdem/LIGGGHTS ns: {})",
        scene.dt(),
        curvdem_kernels::measure::coordination_number(&w),
        w.contacts().len(),
        st.contact_steps as f64 / st.particle_steps as f64,
        w.neighbour_list().pairs.len() as f64 / w.contacts().len().max(1) as f64,
        median(&ns_c),
        heap_breakdown(&w),
        median(&ns_l),
        lig_mem * 1048576.0 / n as f64,
        median(&ratios),
        ratios[0],
        ratios[ratios.len() - 1],
        each.join(", ")
    );
}

/// A random packing of ≈ `n` spheres at Z ≥ 4 (cached in `dir`).
fn packing(n: usize, dir: &Path) -> World {
    let path = dir.join(format!("packing_{n}.json"));
    if let Ok(w) = curvdem_lab::checkpoint::load(&path) {
        return w;
    }
    let t0 = Instant::now();
    let m = (n as f64).cbrt().ceil() as usize;
    let dims = [m, m, (n + m * m - 1) / (m * m)];
    let q = ElasticMaterial::QUARTZ;
    let params = Params { model: ContactLaw::hertz_mindlin(q), friction: MU_PREPARATION, wall: WallLaw::HertzMindlin { wall: q, friction: 0.0 }, ..Params::default() };
    let l = Vec3::new(dims[0] as f64, dims[1] as f64, dims[2] as f64) * (2.2 * R0);
    let mut w = World::new(params, Vec3::ZERO, l).expect("box");
    for sp in jittered_grid(GridSpec { n: dims, r0: R0, seed: 2018 }, Vec3::ZERO, DENSITY).expect("grid") {
        w.add_particle(sp).expect("sphere");
    }
    w.set_dt_fraction(0.5).expect("dt");
    // affine stages of 0.4 % with the velocities zeroed until the contacts carry 20 kPa, then
    // the six-wall servo at 100 kPa
    for _ in 0..400 {
        w.step(100).expect("compression");
        if curvdem_kernels::measure::mean_stress(&curvdem_kernels::measure::stress_from_contacts(&w)) > 0.2 * SIGMA0 {
            break;
        }
        w.affine_scale(Vec3::splat(0.996)).expect("scale");
        w.zero_velocities();
    }
    w.set_isotropic_stress(SIGMA0).expect("servo");
    for _ in 0..100 {
        w.step(200).expect("servo");
        if (0..6).all(|k| (w.wall_stress(k) / SIGMA0 - 1.0).abs() < 0.03) {
            break;
        }
    }
    eprintln!("packing N = {}: Z = {:.2} after {} steps, made in {:.1} s", w.len(), curvdem_kernels::measure::coordination_number(&w), w.steps(), t0.elapsed().as_secs_f64());
    curvdem_lab::checkpoint::save(&w, &path).expect("packing");
    w
}

/// The timed scene: the packing's spheres at rest in its box, HM, fixed HM walls, no history.
fn scene(p: &World) -> World {
    let q = ElasticMaterial::QUARTZ;
    let params = Params { model: ContactLaw::hertz_mindlin(q), friction: MU, local_damping: 0.0, wall: WallLaw::HertzMindlin { wall: q, friction: MU }, record_contacts: true, ..Params::default() };
    let (lo, hi) = p.box_extent();
    let mut w = World::new(params, lo, hi).expect("box");
    for (x, r) in p.positions().iter().zip(p.bounding_radii()) {
        w.add_particle(ParticleSpec::sphere(*r, *x, DENSITY).expect("sphere")).expect("sphere");
    }
    let dt = 0.25 * w.critical_timestep();
    w.set_dt(dt, false).expect("dt");
    w
}

/// curvdem's heap per particle by part, B.
fn heap_breakdown(w: &World) -> String {
    let n = w.len() as f64;
    let pairs = w.neighbour_list().pairs.len();
    let pair_b = pairs as f64 * (8.0 + 2.0 * std::mem::size_of::<curvdem_kernels::dem::PairState>() as f64);
    let rec_b = w.contacts().len() as f64 * std::mem::size_of::<curvdem_kernels::dem::ContactRecord>() as f64 * 2.0;
    format!(
        "listed pairs with their two state buffers {:.0}, contact records (two buffers) {:.0}, the rest (particle arrays, scratch state, wall states) {:.0}",
        pair_b / n,
        rec_b / n,
        w.heap_bytes() as f64 / n - pair_b / n - rec_b / n
    )
}

/// Runs the scene in LIGGGHTS: (CPU seconds of `steps` steps, contacts at the end, MB of its
/// memory report).
fn liggghts(w: &World, dir: &Path, steps: u64) -> (f64, usize, f64) {
    let q = ElasticMaterial::QUARTZ;
    let young = 2.0 * q.shear_modulus * (1.0 + q.poisson);
    let (lo, hi) = w.box_extent();
    let rmax = w.bounding_radii().iter().cloned().fold(0.0, f64::max);
    let mut data = String::new();
    let _ = writeln!(data, "LIGGGHTS data file\n\n{} atoms\n1 atom types\n\n{:e} {:e} xlo xhi\n{:e} {:e} ylo yhi\n{:e} {:e} zlo zhi\n\nAtoms\n", w.len(), lo.x - rmax, hi.x + rmax, lo.y - rmax, hi.y + rmax, lo.z - rmax, hi.z + rmax);
    for (k, (x, r)) in w.positions().iter().zip(w.bounding_radii()).enumerate() {
        let _ = writeln!(data, "{} 1 {:e} {DENSITY:e} {:.17e} {:.17e} {:.17e}", k + 1, 2.0 * r, x.x, x.y, x.z);
    }
    std::fs::write(dir.join("sphere_cost.data"), data).expect("data file");
    let deck = |timed: u64| {
        let mut s = String::new();
        let _ = writeln!(s, "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\nhard_particles yes\nread_data sphere_cost.data");
        let _ = writeln!(s, "neighbor {:e} bin\nneigh_modify delay 0", w.params().skin_fraction * rmax);
        let _ = writeln!(s, "fix m1 all property/global youngsModulus peratomtype {young:e}\nfix m2 all property/global poissonsRatio peratomtype {:e}", q.poisson);
        let _ = writeln!(s, "fix m3 all property/global coefficientRestitution peratomtypepair 1 1\nfix m4 all property/global coefficientFriction peratomtypepair 1 {MU}");
        let _ = writeln!(s, "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep {:e}", w.dt());
        let (l, h) = ([lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z]);
        for (k, ax) in ["xplane", "yplane", "zplane"].iter().enumerate() {
            let _ = writeln!(s, "fix wl{k} all wall/gran model hertz tangential history primitive type 1 {ax} {:e}\nfix wh{k} all wall/gran model hertz tangential history primitive type 1 {ax} {:e}", l[k], h[k]);
        }
        let _ = writeln!(s, "fix i all nve/sphere\ncompute c all contact/atom\ncompute n all reduce sum c_c\nthermo_style custom step c_n\nthermo {}\nrun 10", timed.max(1));
        if timed > 0 {
            let _ = writeln!(s, "run {timed}");
        }
        s
    };
    let mut cpu = [0.0; 2];
    let mut log = String::new();
    for (k, timed) in [0, steps].into_iter().enumerate() {
        let file = format!("sphere_cost_{k}.in");
        std::fs::write(dir.join(&file), deck(timed)).expect("deck");
        let c0 = children_cpu_s();
        let out = std::process::Command::new("liggghts").args(["-in", &file, "-log", "none"]).current_dir(dir).output().expect("liggghts on PATH");
        cpu[k] = children_cpu_s() - c0;
        assert!(out.status.success(), "liggghts failed: {}", String::from_utf8_lossy(&out.stderr));
        log = String::from_utf8_lossy(&out.stdout).into_owned();
    }
    std::fs::write(dir.join("sphere_cost.liggghts.log"), &log).expect("log");
    // last thermo row "step c_n" (c_n = 2 × particle contacts + wall contacts) and the memory line
    let mut contacts = 0.0;
    let mut mem = 0.0;
    for l in log.lines() {
        let f: Vec<&str> = l.split_whitespace().collect();
        if f.len() == 2 && f[0].parse::<u64>().is_ok() {
            contacts = f[1].parse().unwrap_or(0.0);
        }
        if l.starts_with("Memory usage per processor") {
            mem = f.get(5).and_then(|x| x.parse().ok()).unwrap_or(0.0);
        }
    }
    (cpu[1] - cpu[0], (contacts / 2.0f64).round() as usize, mem)
}

/// CPU time of this thread, ns (`/proc/thread-self/schedstat`).
fn thread_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat").ok().and_then(|s| s.split_whitespace().next()?.parse().ok()).unwrap_or(0)
}

/// User + system CPU of the waited-for children, s (`/proc/self/stat` fields 16–17, in clock
/// ticks of 1/100 s).
fn children_cpu_s() -> f64 {
    let s = std::fs::read_to_string("/proc/self/stat").expect("/proc/self/stat");
    let rest = &s[s.rfind(')').expect("stat") + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    // fields after the command: state is field 3, so cutime (16) and cstime (17) are at 13, 14
    (f[13].parse::<f64>().unwrap() + f[14].parse::<f64>().unwrap()) / 100.0
}
