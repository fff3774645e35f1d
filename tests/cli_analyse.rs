//! `curvdem analyse DIR… --out DIR`: a directory as the laboratory writes it (consolidated
//! worlds, an end-of-shear particle snapshot) gives the Fig. 6 and Fig. 8 values and figures,
//! bit-identical on a second run; bad input is an error naming the directory, file, row and
//! column or the valid range, with a non-zero exit.

mod common;

use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;
use curvdem_lab::rng::SplitMix;
use curvdem_lab::snapshot::{ParticleState, Snapshot};

/// A 6³ jittered lattice of spheres (radii ±5 %) under `law`, one step taken.
fn lattice(law: ContactLaw) -> (World, Snapshot) {
    let (m, r) = (6usize, 3e-4);
    let params = Params { model: law, friction: 0.3, max_overlap_fraction: 1.0, ..Params::default() };
    let mut w = World::new(params, Vec3::splat(-4.0 * r), Vec3::splat(m as f64 * 2.0 * r + 4.0 * r)).unwrap();
    let mut rng = SplitMix::new(5);
    for a in 0..m {
        for b in 0..m {
            for c in 0..m {
                let p = Vec3::new(a as f64, b as f64, c as f64) * (1.97 * r) + Vec3::new(rng.next(), rng.next(), rng.next()) * (0.004 * r);
                w.add_particle(ParticleSpec::sphere(r * (0.95 + 0.1 * rng.next()), p, 2650.0).unwrap()).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    let particles = (0..w.len()).map(|i| ParticleState { shape: w.shapes()[i], position: w.positions()[i], orientation: w.orientations()[i], velocity: Vec3::ZERO, volume: w.shapes()[i].volume() }).collect();
    w.step(1).unwrap();
    (w, Snapshot { particles, ..Snapshot::default() })
}

/// The analysis of a laboratory-like directory: exit 0, the expected rows, the same bytes on
/// a rerun, HM's mean Kn equal to the world's records. Wrong variant caught: an LS1 world
/// named as HM (its constant Kn cannot be fitted: the command fails naming the file).
#[test]
fn analyse_writes_the_figures_and_values() {
    let dir = std::env::temp_dir().join(format!("curvdem-cli-analyse-{}", std::process::id()));
    let data = dir.join("g1-test");
    std::fs::create_dir_all(&data).unwrap();
    let (hm, snap) = lattice(ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ));
    let (ls1, _) = lattice(ContactLaw::LS1);
    curvdem_lab::checkpoint::save(&hm, &data.join("G1-HM.world.json")).unwrap();
    curvdem_lab::checkpoint::save(&ls1, &data.join("G1-LS1.world.json")).unwrap();
    std::fs::write(data.join("G1-HM-compression_end_particles.csv"), curvdem_lab::vtk::particles_csv(&snap)).unwrap();
    let out = dir.join("out");
    let (d, o) = (data.to_str().unwrap(), out.to_str().unwrap());
    let (code, stdout, err) = common::curvdem_with_input(&["analyse", d, "--out", o], "");
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("fig6 g1-test/G1-HM before Kn") && stdout.contains("fig8 g1-test/G1-LS1 before") && stdout.contains("fig7 g1-test/G1-HM after") && stdout.contains("rebuilt"), "{stdout}");
    let fig6 = std::fs::read_to_string(out.join("fig6_fits.csv")).unwrap();
    let fig8 = std::fs::read_to_string(out.join("fig8_fits.csv")).unwrap();
    assert_eq!(fig6.lines().count(), 1 + 4, "{fig6}");
    assert_eq!(fig8.lines().count(), 1 + 3, "{fig8}");
    assert_eq!(std::fs::read_to_string(out.join("fig7_voids.csv")).unwrap().lines().count(), 1 + 3);
    for f in ["fig7_g1-test_G1_before.svg", "fig6_g1-test_G1_kn.svg", "fig6_g1-test_G1_ks.svg", "fig8_g1-test_G1_before.svg", "fig8_g1-test_G1_after.svg"] {
        assert!(out.join(f).exists(), "{f}");
    }
    let header: Vec<&str> = fig6.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = fig6.lines().nth(1).unwrap().split(',').collect();
    let col = |n: &str| row[header.iter().position(|h| *h == n).unwrap()].parse::<f64>().unwrap();
    let kn: Vec<f64> = hm.contacts().iter().map(|c| c.kn_secant).collect();
    let mean = kn.iter().sum::<f64>() / kn.len() as f64;
    assert!((col("mean") / mean - 1.0).abs() < 1e-14 && col("n") as usize == kn.len(), "{} vs {mean}", col("mean"));
    // bit-identical rerun
    let (code, _, err) = common::curvdem_with_input(&["analyse", d, "--out", o], "");
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(out.join("fig6_fits.csv")).unwrap(), fig6);
    assert_eq!(std::fs::read_to_string(out.join("fig8_fits.csv")).unwrap(), fig8);
    assert_eq!(std::fs::read_to_string(out.join("fig7_voids.csv")).unwrap().lines().count(), 1 + 3);
    // wrong variant: constant stiffness under the HM name
    let bad = dir.join("bad");
    std::fs::create_dir_all(&bad).unwrap();
    curvdem_lab::checkpoint::save(&ls1, &bad.join("G1-HM.world.json")).unwrap();
    let (code, _, err) = common::curvdem_with_input(&["analyse", bad.to_str().unwrap(), "--out", o], "");
    assert_ne!(code, 0);
    assert!(err.contains("G1-HM.world.json") && err.contains("no spread"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Bad input: a missing directory, one without snapshots, a snapshot with a bad number, bins
/// out of range — each an error naming what was refused (exit 2).
#[test]
fn bad_input_is_a_clear_error() {
    let dir = std::env::temp_dir().join(format!("curvdem-cli-analyse-bad-{}", std::process::id()));
    let empty = dir.join("empty");
    let broken = dir.join("broken");
    std::fs::create_dir_all(&empty).unwrap();
    std::fs::create_dir_all(&broken).unwrap();
    let (_, snap) = lattice(ContactLaw::LS1);
    let text = curvdem_lab::vtk::particles_csv(&snap);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let cols: Vec<&str> = lines[3].split(',').collect();
    lines[3] = format!("{},{},nan?,{}", cols[0], cols[1], cols[3..].join(","));
    std::fs::write(broken.join("G1-LS1-compression_end_particles.csv"), lines.join("\n")).unwrap();
    let o = dir.join("out");
    let o = o.to_str().unwrap();
    let missing = dir.join("nowhere");
    let cases: [(&[&str], &[&str]); 4] = [
        (&["analyse", missing.to_str().unwrap(), "--out", o], &["nowhere", "not a directory"]),
        (&["analyse", empty.to_str().unwrap(), "--out", o], &["empty", "no snapshot to analyse"]),
        (&["analyse", broken.to_str().unwrap(), "--out", o], &["G1-LS1-compression_end_particles.csv row 3", "column `y`", "not a finite number"]),
        (&["analyse", empty.to_str().unwrap(), "--out", o, "--bins", "1"], &["bins = 1", "valid range is 2 <= bins <= 10000"]),
    ];
    for (args, want) in cases {
        let (code, _, err) = common::curvdem_with_input(args, "");
        assert_eq!(code, 2, "{args:?}: {err}");
        for w in want {
            assert!(err.contains(w), "{args:?}: `{w}` not in {err}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
