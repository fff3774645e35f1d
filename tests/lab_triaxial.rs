//! The reduced laboratory run of CI: a few hundred spheres (G1) prepared by the paper's steps
//! (a)–(d) and sheared in axisymmetric compression, with robust physics checks; and the
//! end-to-end pipeline with an interrupted and resumed run.

use curvdem_lab::measures;
use curvdem_lab::protocol::{self, Loading, Rig, ShearState};
use curvdem_lab::record::Record;
use curvdem_lab::specimen::{generate, SpecimenConfig};
use curvdem_lab::triaxial::{self, ModelName, RunOptions, TriaxialScene};
use curvdem_lab::world_rig::DemRig;

/// Particles of the reduced run (the paper: ~5000).
const N: usize = 300;
/// Final axial strain of the reduced run: past the peak of the densest packing we can make.
const FINAL_STRAIN: f64 = 0.08;
/// Strain rate of the reduced run, 1/s: twice the paper's, inertial number still ~2e-3.
const STRAIN_RATE: f64 = 0.02;
/// Lateral servo (the kernel's, with its integral term): the mean of |σ_lateral/σ0 − 1| over the
/// shear records must stay below 2 % (measured 0.49 %; the proportional servo alone measured
/// 2.7 %, a bias from following the dilating specimen), and no record may deviate by more than
/// 8 % (measured 2.4 %: instantaneous loads of ~40 grains per wall fluctuate).
const SERVO_MEAN_TOL: f64 = 0.02;
const SERVO_MAX_TOL: f64 = 0.08;
/// Mean stress from contacts (particle–particle and particle–wall, Love–Weber) against the
/// wall stress: they differ only by the out-of-balance forces of a quasi-static run.
const STRESS_AGREEMENT_TOL: f64 = 0.02;
/// The peak must exceed the final q/p by at least this (softening, not noise).
const SOFTENING_MARGIN: f64 = 0.03;

#[test]
fn reduced_g1_run_physics_checks() {
    let mut scene = TriaxialScene { particles: N, ..TriaxialScene::default() };
    scene.protocol.final_strain = FINAL_STRAIN;
    scene.protocol.strain_rate = STRAIN_RATE;
    let cfg = scene.protocol.clone();
    let d50 = scene.gsd.diameter_at(0.5);
    let sp = generate(&SpecimenConfig::paper(scene.group, N)).unwrap();
    let mut rig = DemRig::new(&sp, scene.params(ModelName::LS1), scene.material.density, scene.dt_fraction).unwrap();
    let none = &mut |_: &protocol::Progress| {};
    protocol::compress_gas(&mut rig, &cfg, scene.material.friction, d50, none).unwrap();
    protocol::cycle(&mut rig, &cfg, none).unwrap();
    protocol::consolidate(&mut rig, scene.material.model(ModelName::LS1), "iso-LS", &cfg, d50, none).unwrap();
    let hm = protocol::consolidate(&mut rig, scene.material.model(ModelName::HM), "iso-HM", &cfg, d50, none).unwrap();
    // Step (d): LS1 and LS2 from the G1-HM configuration.
    let mut r1 = rig.clone();
    let ls1 = protocol::consolidate(&mut r1, scene.material.model(ModelName::LS1), "iso-LS1", &cfg, d50, none).unwrap();
    let mut r2 = rig.clone();
    let ls2 = protocol::consolidate(&mut r2, scene.material.model(ModelName::LS2), "iso-LS2", &cfg, d50, none).unwrap();
    // Paper Table 3: the softer LS2 contacts give the larger coordination number.
    assert!(ls2.last.z > ls1.last.z, "Z(LS2) = {} must exceed Z(LS1) = {}", ls2.last.z, ls1.last.z);
    // All three consolidated at σ0, by the wall and by the contacts.
    for r in [&hm.last, &ls1.last, &ls2.last] {
        assert!((r.p_wall / cfg.confining - 1.0).abs() < cfg.iso_tolerance * 3.0, "{}: p_wall {}", r.phase, r.p_wall);
        assert!((r.p_full / r.p_wall - 1.0).abs() < cfg.iso_stress_agreement, "{}: {} vs {}", r.phase, r.p_full, r.p_wall);
    }

    // Shear G1-HM.
    let mut st = ShearState::start(&rig, Loading::Compression);
    let mut recs: Vec<Record> = Vec::new();
    protocol::shear(&mut rig, &mut st, &cfg, d50, scene.material.density, u64::MAX, &mut |r| { recs.push(r.clone()); Ok(()) }, none).unwrap();
    assert!(st.done && recs.last().unwrap().ez >= FINAL_STRAIN);
    let shear = &recs[1..];
    let dev = |r: &Record| ((r.sx / cfg.confining - 1.0).abs()).max((r.sy / cfg.confining - 1.0).abs());
    let mean_dev = shear.iter().map(dev).sum::<f64>() / shear.len() as f64;
    let max_dev = shear.iter().map(dev).fold(0.0, f64::max);
    assert!(mean_dev < SERVO_MEAN_TOL, "lateral servo: mean deviation {mean_dev}");
    assert!(max_dev < SERVO_MAX_TOL, "lateral servo: max deviation {max_dev}");
    for r in &recs {
        assert!((r.p_full / r.p_wall - 1.0).abs() < STRESS_AGREEMENT_TOL, "εz = {}: p_contacts {} vs p_walls {}", r.ez, r.p_full, r.p_wall);
    }
    let peak = recs.iter().map(|r| r.qp).fold(0.0, f64::max);
    let end = recs.last().unwrap().qp;
    let agree = recs.iter().map(|r| (r.p_full / r.p_wall - 1.0).abs()).fold(0.0, f64::max);
    eprintln!(
        "reduced G1: e0 {:.4}, Z(HM) {:.3}, Z(LS1) {:.3}, Z(LS2) {:.3}; servo mean {:.4} max {:.4}; p agreement {:.4}; peak q/p {:.3}, end {:.3}",
        hm.last.e, hm.last.z, ls1.last.z, ls2.last.z, mean_dev, max_dev, agree, peak, end
    );
    assert!(peak > end + SOFTENING_MARGIN, "peak q/p {peak} must exceed the final {end}");
    // The inertial number stays in the quasi-static range.
    assert!(recs.iter().all(|r| r.inertial < 1e-2));
    // The stress ratio from the contact stress tensor and from the walls agree in sign and size.
    let last = recs.last().unwrap();
    let (p, q) = measures::p_q(&measures::full_stress(&rig.snapshot()));
    assert!(q / p > 0.0 && (q / p - last.q_wall / last.p_wall).abs() < 0.1 * last.q_wall / last.p_wall);
    // The snapshot's wall contacts are the step's: per wall, their normal forces summed in
    // record order give the wall force the servo used, bit for bit (a recomputation with
    // another R* or without the viscous part would not).
    let snap = rig.snapshot();
    for k in 0..6 {
        let axis = k / 2;
        let sum = snap.wall_contacts.iter().filter(|c| c.wall == k).fold(0.0, |acc, c| acc + c.force[axis].abs());
        assert_eq!(sum.to_bits(), snap.wall_forces[k].to_bits(), "wall {k}: {sum} vs {}", snap.wall_forces[k]);
    }
}

#[test]
fn interrupted_run_resumes_to_the_same_records() {
    let mut scene = TriaxialScene { particles: 60, models: vec![ModelName::HM], ..TriaxialScene::default() };
    scene.protocol.final_strain = 0.004;
    scene.protocol.strain_rate = STRAIN_RATE;
    scene.checkpoint_every = 2000;
    let base = std::env::temp_dir().join(format!("curvdem-lab-resume-{}", std::process::id()));
    let (a, b) = (base.join("straight"), base.join("resumed"));
    let rows_a = triaxial::run(&scene, &RunOptions { out: a.clone(), resume: false, force: false, quiet: true, stop_after: None, only_model: None }).unwrap();
    let partial = triaxial::run(&scene, &RunOptions { out: b.clone(), resume: false, force: false, quiet: true, stop_after: Some(3000), only_model: None }).unwrap();
    assert!(partial.is_empty(), "the interrupted run stops before its summary");
    assert!(b.join("G1-HM-compression.ckpt.json").exists());
    let rows_b = triaxial::run(&scene, &RunOptions { out: b.clone(), resume: true, force: false, quiet: true, stop_after: None, only_model: None }).unwrap();
    assert_eq!(rows_a, rows_b);
    let ra = std::fs::read_to_string(a.join("G1-HM-compression.csv")).unwrap();
    let rb = std::fs::read_to_string(b.join("G1-HM-compression.csv")).unwrap();
    assert_eq!(ra, rb, "resumed records must be identical to the uninterrupted run");
    assert!(!b.join("G1-HM-compression.ckpt.json").exists());
    for f in ["G1-HM-compression_end_particles.vtk", "G1-HM-compression_start_contacts.vtk", "summary.txt", "scene.toml"] {
        assert!(b.join(f).exists(), "{f}");
    }
    // The figures come from the CSV.
    let n = curvdem_lab::figures::write_all(&[b.clone()], &b.join("plots")).unwrap();
    assert!(n >= 9 && b.join("plots/fig4_G1_compression_qp.svg").exists());
    std::fs::remove_dir_all(&base).unwrap();
}

/// The files of a run directory, by name (VTK and CSV alike), for byte comparison.
fn run_files(dir: &std::path::Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir).unwrap().filter_map(|e| e.ok()).filter(|e| e.path().is_file()).map(|e| (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap())).collect()
}

#[test]
fn a_run_split_by_model_writes_the_files_of_one_process() {
    let mut scene = TriaxialScene { particles: 60, models: vec![ModelName::HM, ModelName::LS1, ModelName::LS2], ..TriaxialScene::default() };
    scene.protocol.final_strain = 0.003;
    scene.protocol.strain_rate = STRAIN_RATE;
    scene.checkpoint_every = 1000;
    let base = std::env::temp_dir().join(format!("curvdem-lab-parts-{}", std::process::id()));
    let (a, b) = (base.join("one"), base.join("parts"));
    let opt = |out: &std::path::Path, resume: bool, stop_after: Option<u64>, only_model: Option<ModelName>| RunOptions { out: out.to_path_buf(), resume, force: false, quiet: true, stop_after, only_model };
    let rows_a = triaxial::run(&scene, &opt(&a, false, None, None)).unwrap();
    assert_eq!(rows_a.len(), 3);
    // An LS part needs the prepared specimen.
    let e = triaxial::run(&scene, &opt(&b, false, None, Some(ModelName::LS1))).unwrap_err().to_string();
    assert!(e.contains("--only-model") && e.contains("G1-HM.world.json"), "{e}");
    // The HM part prepares and starts its shear.
    let rows = triaxial::run(&scene, &opt(&b, false, Some(1000), Some(ModelName::HM))).unwrap();
    assert!(rows.is_empty());
    // LS2 before LS1 has consolidated is refused: prep.csv would get its rows out of order.
    let e = triaxial::run(&scene, &opt(&b, true, None, Some(ModelName::LS2))).unwrap_err().to_string();
    assert!(e.contains("G1-LS1"), "{e}");
    // The HM and LS1 parts at once, in one directory.
    std::thread::scope(|s| {
        let hm = s.spawn(|| triaxial::run(&scene, &opt(&b, true, None, Some(ModelName::HM))).unwrap());
        let ls1 = s.spawn(|| triaxial::run(&scene, &opt(&b, true, None, Some(ModelName::LS1))).unwrap());
        assert_eq!(hm.join().unwrap().len(), 1);
        assert_eq!(ls1.join().unwrap().len(), 1);
    });
    assert!(!b.join("summary.csv").exists(), "a part writes no summary");
    assert_eq!(triaxial::run(&scene, &opt(&b, true, None, Some(ModelName::LS2))).unwrap().len(), 1);
    let rows_b = triaxial::run(&scene, &opt(&b, true, None, None)).unwrap();
    assert_eq!(rows_a, rows_b);
    let (fa, fb) = (run_files(&a), run_files(&b));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    for (name, bytes) in &fa {
        assert!(bytes == &fb[name], "{name} differs between one process and the parts");
    }
    std::fs::remove_dir_all(&base).unwrap();
}

/// `protocol.shear_overlap_limit`: resumed with a limit below the shear's overlaps, a run stops
/// at the watchdog (the scene's limit applies, not the checkpoint's); resumed again without it
/// (the manifest lets this input differ) it ends with every file of a run that never had it.
/// Caught: the limit not applied to a resumed shear (no trip), the limit compared on resume
/// (refused), the limit set through `World::set_params` (its neighbour-list rebuild and
/// cleared certificates change the bits of the final state, `G1-HM-compression.done.json`).
#[test]
fn a_shear_may_be_resumed_with_another_overlap_limit() {
    let mut scene = TriaxialScene { particles: 60, models: vec![ModelName::HM], ..TriaxialScene::default() };
    scene.protocol.final_strain = 0.004;
    scene.protocol.strain_rate = STRAIN_RATE;
    scene.checkpoint_every = 1000;
    let base = std::env::temp_dir().join(format!("curvdem-lab-overlap-limit-{}", std::process::id()));
    let (a, b) = (base.join("straight"), base.join("resumed"));
    let opt = |out: &std::path::Path, resume: bool, stop_after: Option<u64>| RunOptions { out: out.to_path_buf(), resume, force: false, quiet: true, stop_after, only_model: None };
    let rows_a = triaxial::run(&scene, &opt(&a, false, None)).unwrap();
    assert!(triaxial::run(&scene, &opt(&b, false, Some(2000))).unwrap().is_empty());
    assert!(b.join("G1-HM-compression.ckpt.json").exists());
    // HM overlaps at 100 kPa are ~1e-3 of a grain's size: 1e-6 trips at once
    let tight = TriaxialScene { protocol: protocol::ProtocolConfig { shear_overlap_limit: Some(1e-6), ..scene.protocol.clone() }, ..scene.clone() };
    let e = triaxial::run(&tight, &opt(&b, true, None)).unwrap_err().to_string();
    assert!(e.contains("watchdog") && e.contains("overlap"), "{e}");
    let rows_b = triaxial::run(&scene, &opt(&b, true, None)).unwrap();
    assert_eq!(rows_a, rows_b);
    let (fa, fb) = (run_files(&a), run_files(&b));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    for (name, bytes) in &fa {
        assert!(bytes == &fb[name], "{name} differs from the run that never had the limit");
    }
    // out of range: the error names the field and its range
    let bad = TriaxialScene { protocol: protocol::ProtocolConfig { shear_overlap_limit: Some(1.5), ..scene.protocol.clone() }, ..scene.clone() };
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("shear_overlap_limit") && e.contains("<= 1"), "{e}");
    std::fs::remove_dir_all(&base).unwrap();
}
