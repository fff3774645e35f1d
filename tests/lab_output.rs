//! Output formats: VTK legacy files, snapshot tables, the CSV recorder, run-file names, the
//! progress line.

use curvdem_lab::figures::parse_run_name;
use curvdem_lab::progress::ProgressBar;
use curvdem_lab::protocol::Progress;
use curvdem_lab::record::{read_records, Record, Recorder};
use curvdem_lab::snapshot::{ContactState, ParticleState, Snapshot};
use curvdem_lab::vtk;
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

fn snap() -> Snapshot {
    let sph = Shape::Sphere(Sphere { radius: 1e-3 });
    let se = Shape::Superellipsoid(Superellipsoid::paper_family(1e-3, 1.5, 0.5).unwrap());
    let p = |shape, x| ParticleState { shape, position: Vec3::new(x, 0.0, 0.0), orientation: Quat::IDENTITY, velocity: Vec3::X, volume: 4e-9 };
    Snapshot {
        time: 1.0,
        particles: vec![p(sph, 0.0), p(se, 2e-3), p(sph, 4e-3)],
        contacts: vec![
            ContactState { i: 0, j: 1, point: Vec3::new(1e-3, 0.0, 0.0), normal: Vec3::X, delta: 1e-6, fn_: 0.5, ft: Vec3::ZERO, kn: 3e5, ks: 3e5, sliding: false },
            ContactState { i: 1, j: 2, point: Vec3::new(3e-3, 0.0, 0.0), normal: Vec3::X, delta: 1e-6, fn_: 0.25, ft: Vec3::Y * 0.1, kn: 3e5, ks: 3e5, sliding: true },
        ],
        wall_contacts: vec![],
        lo: Vec3::splat(-1e-3),
        hi: Vec3::splat(5e-3),
        wall_forces: [0.0; 6],
    }
}

#[test]
fn vtk_files_have_consistent_counts() {
    let s = snap();
    let p = vtk::particles_vtk(&s, "t");
    assert!(p.starts_with("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n"));
    assert!(p.contains("VERTICES 3 6\n") && p.contains("POINT_DATA 3\n") && p.contains("quat 4 3 double\n"));
    // Every VECTORS block of the particle file has 3 rows.
    for block in p.split("VECTORS ").skip(1) {
        let rows = block.lines().skip(1).take_while(|l| l.split_whitespace().count() == 3).count();
        assert!(rows >= 3, "{block}");
    }
    let c = vtk::contacts_vtk(&s, "t");
    assert!(c.contains("LINES 2 6\n2 0 1\n2 1 2\n") && c.contains("CELL_DATA 2\n"));
    assert_eq!(vtk::particles_csv(&s).lines().count(), 4);
    assert_eq!(vtk::contacts_csv(&s).lines().count(), 3);
    assert!(vtk::particles_csv(&s).lines().nth(2).unwrap().contains(",0.5,0.5,"), "ε of the superellipsoid");
}

#[test]
fn recorder_appends_without_repeating_the_header() {
    let path = std::env::temp_dir().join(format!("curvdem-lab-rec-{}.csv", std::process::id()));
    let _ = std::fs::remove_file(&path);
    let r = |step| Record { phase: "compression".into(), step, ..Record::default() };
    Recorder::append(&path).unwrap().write(&r(1)).unwrap();
    let mut w = Recorder::append(&path).unwrap();
    w.write(&r(2)).unwrap();
    w.write(&r(3)).unwrap();
    let back = read_records(&path).unwrap();
    assert_eq!(back.iter().map(|r| r.step).collect::<Vec<_>>(), vec![1, 2, 3]);
    assert_eq!(std::fs::read_to_string(&path).unwrap().matches("phase,step").count(), 1);
    std::fs::remove_file(&path).unwrap();
}

/// Committed records read back and written again are the same bytes: the column order, the
/// headers and the number formatting of the record files (with the micro-measures nested in
/// `Record::micro`) are those the committed data was written with.
#[test]
fn committed_records_round_trip_byte_for_byte() {
    for file in ["reference/lab/campaign/g1-5000-s2/G1-HM-compression.csv", "reference/lab/demo/G1-LS1-compression.csv"] {
        let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let records = read_records(&src).unwrap();
        assert!(records.len() > 10 && records.iter().any(|r| r.micro.contacts > 0 && r.micro.a_f > 0.0), "{file}: records with contacts");
        let out = std::env::temp_dir().join(format!("curvdem-lab-roundtrip-{}.csv", std::process::id()));
        let _ = std::fs::remove_file(&out);
        let mut w = Recorder::append(&out).unwrap();
        for r in &records {
            w.write(r).unwrap();
        }
        drop(w);
        let (a, b) = (std::fs::read_to_string(&src).unwrap(), std::fs::read_to_string(&out).unwrap());
        assert_eq!(a.lines().next(), b.lines().next(), "{file}: header");
        for (k, (x, y)) in a.lines().zip(b.lines()).enumerate() {
            assert_eq!(x, y, "{file}: line {}", k + 1);
        }
        assert_eq!(a.lines().count(), b.lines().count(), "{file}");
        std::fs::remove_file(&out).unwrap();
    }
}

#[test]
fn run_names() {
    assert_eq!(parse_run_name("G3-LS2-constant-b.csv"), Some(("G3".into(), "LS2".into(), "constant-b".into())));
    assert_eq!(parse_run_name("G1-HM-compression.csv").unwrap().2, "compression");
    for bad in ["G1-HM-compression_start_particles.csv", "prep.csv", "summary.csv", "G4-HM-compression.csv", "G1-XX-extension.csv"] {
        assert_eq!(parse_run_name(bad), None, "{bad}");
    }
}

#[test]
fn progress_line_shows_rate_and_eta() {
    let p = Progress { phase: "compression", steps: 50_000, fraction: Some(0.25), status: "q/p = 0.5".into() };
    let l = ProgressBar::line("G1-HM", &p, 10.0);
    assert!(l.contains("25.0%") && l.contains("5.0k steps/s") && l.contains("ETA 30s"), "{l}");
    assert!(ProgressBar::line("x", &p, 0.0).contains("-- steps/s"));
    assert_eq!(ProgressBar::hms(3725.0), "1h02m");
    assert_eq!(ProgressBar::hms(f64::INFINITY), "?");
}

/// A density histogram integrates to one (sum of density × bin width), to round-off.
const HIST_TOL: f64 = 1e-12;

#[test]
fn histogram_is_a_density() {
    let x: Vec<f64> = (0..1000).map(|i| ((i * 7919) % 1000) as f64 / 10.0).collect();
    let h = curvdem_lab::figures::histogram(&x, 25);
    assert_eq!(h.len(), 25);
    let w = h[1].0 - h[0].0;
    assert!((h.iter().map(|p| p.1 * w).sum::<f64>() - 1.0).abs() < HIST_TOL);
    assert!(curvdem_lab::figures::histogram(&[], 5).is_empty());
    // Equal values: one bin, narrow against the value, holds all the mass (it had unit width:
    // an LS stiffness of 3e5 N/m was a "1 m/N" spike).
    let h = curvdem_lab::figures::histogram(&[3e5, 3e5], 3);
    assert_eq!(h.len(), 1);
    assert_eq!(h[0].0, 3e5);
    assert!((h[0].1 * curvdem_lab::figures::CONSTANT_BIN_WIDTH * 3e5 - 1.0).abs() < HIST_TOL, "{h:?}");
}

/// Catches the Fig. 6 failure with an LS model present: a constant sample beside a spread
/// one, and disjoint samples, on one grid. A linear grid puts a disjoint sample into a single
/// bin (its spread lost) and gives the constant one a bin of width 1.
#[test]
fn shared_log_histogram_keeps_constant_and_disjoint_samples_readable() {
    use curvdem_lab::figures::histograms_log_shared;
    let hm: Vec<f64> = (0..500).map(|i| 1e5 * 10f64.powf(i as f64 / 499.0)).collect(); // 1e5..1e6
    let ls = vec![3e5; 200];
    let far: Vec<f64> = (0..300).map(|i| 1e8 * (1.0 + i as f64 / 299.0)).collect(); // 1e8..2e8, disjoint
    let h = histograms_log_shared(&[&hm, &ls, &far], 30);
    assert_eq!(h.len(), 3);
    for (k, s) in h.iter().enumerate() {
        assert_eq!(s.len(), 30);
        assert!((s.iter().map(|p| p.1).sum::<f64>() - 1.0).abs() < HIST_TOL, "sample {k} does not sum to 1");
        assert!(s.windows(2).all(|w| w[1].0 > w[0].0), "shared, increasing bin centres");
    }
    let nonzero = |s: &[(f64, f64)]| s.iter().filter(|p| p.1 > 0.0).count();
    // The constant sample: one bin, holding everything, whose centre is within a bin of 3e5.
    assert_eq!(nonzero(&h[1]), 1);
    let at = h[1].iter().find(|p| p.1 > 0.0).unwrap().0;
    let bin = 10f64.powf((2e8f64.log10() - 1e5f64.log10()) / 30.0);
    assert!(at / 3e5 < bin && 3e5 / at < bin, "constant sample drawn at {at}");
    // The spread samples keep their shape: HM spans its decade (9 of 30 bins over 3.3 decades),
    // the disjoint one its factor 2.
    assert!(nonzero(&h[0]) >= 8, "HM flattened into {} bins", nonzero(&h[0]));
    assert!(nonzero(&h[2]) >= 2, "disjoint sample in {} bin(s)", nonzero(&h[2]));
    // Every value equal across all samples: one decade around it, still a single full bin.
    let h = histograms_log_shared(&[&ls, &ls], 30);
    assert!(h.iter().all(|s| nonzero(s) == 1 && (s.iter().map(|p| p.1).sum::<f64>() - 1.0).abs() < HIST_TOL));
    // Non-positive values fall outside (the total drops, so the caller can say so).
    let h = histograms_log_shared(&[&[0.0, 1.0, 2.0]], 4);
    assert!((h[0].iter().map(|p| p.1).sum::<f64>() - 2.0 / 3.0).abs() < HIST_TOL);
}
