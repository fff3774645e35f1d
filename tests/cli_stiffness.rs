//! `curvdem stiffness WORLD.json…`: a lattice world written as the laboratory writes worlds,
//! its moduli printed and in the CSV (bit-identical on a second run), a floppy world reported
//! with its free-mode count and a non-zero exit, a gzip-compressed world read like a plain one.

mod common;

use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::Vec3;

/// A 3³ simple-cubic Hertz–Mindlin lattice between linear walls, one step taken; the
/// series-spring Young modulus.
fn lattice(dir: &std::path::Path) -> (std::path::PathBuf, f64) {
    let (n, r, delta, kw): (usize, f64, f64, f64) = (3, 3e-4, 1e-6, 1e6);
    let m = ElasticMaterial::QUARTZ;
    let kn = 2.0 * m.shear_modulus / (1.0 - m.poisson) * (0.5 * r * delta).sqrt();
    let dw = 2.0 / 3.0 * kn * delta / kw;
    let s = 2.0 * r - delta;
    let (lo, hi) = (-(r - dw), (n - 1) as f64 * s + r - dw);
    let params = Params { model: ContactLaw::hertz_mindlin(m), friction: 0.5, wall: WallLaw::LinearSpring { kn: kw }, ..Params::default() };
    let mut w = World::new(params, Vec3::splat(lo), Vec3::splat(hi)).unwrap();
    for a in 0..n {
        for b in 0..n {
            for c in 0..n {
                w.add_particle(ParticleSpec::sphere(r, Vec3::new(a as f64 * s, b as f64 * s, c as f64 * s), 2650.0).unwrap()).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    w.step(1).unwrap();
    let path = dir.join("lattice.world.json");
    curvdem_lab::checkpoint::save(&w, &path).unwrap();
    let l = hi - lo;
    (path, (n * n) as f64 / ((n - 1) as f64 / kn + 2.0 / kw) / l)
}

#[test]
fn stiffness_command_prints_and_writes_the_moduli() {
    let dir = std::env::temp_dir().join(format!("curvdem-cli-stiffness-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (world, e_exact) = lattice(&dir);
    let csv = dir.join("out.csv");
    let w = world.to_str().unwrap();
    let c = csv.to_str().unwrap();
    // the lattice's 9 gear modes are an error unless allowed
    let (code, _, err) = common::curvdem_with_input(&["stiffness", w, "--csv", c], "");
    assert_ne!(code, 0);
    assert!(err.contains("9 free mode(s)"), "{err}");
    let (code, out, err) = common::curvdem_with_input(&["stiffness", w, "--csv", c, "--allow-free-modes"], "");
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("K = ") && out.contains("E = ") && out.contains("27 particles, 0 rattlers"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| row[header.iter().position(|h| *h == name).unwrap()].parse::<f64>().unwrap();
    assert!((col("young_modulus") / e_exact - 1.0).abs() < 1e-10, "E {} vs {e_exact}", col("young_modulus"));
    assert!((col("bulk_modulus") / (e_exact / 3.0) - 1.0).abs() < 1e-10);
    assert_eq!(col("free_modes_iso"), 9.0);
    // deterministic: the same world gives the same bytes
    let again = dir.join("again.csv");
    let (code, _, _) = common::curvdem_with_input(&["stiffness", w, "--csv", again.to_str().unwrap(), "--allow-free-modes"], "");
    assert_eq!(code, 0);
    assert_eq!(std::fs::read(&again).unwrap(), text.as_bytes());
    // a gzip-compressed world (as the campaign stores them) gives the same moduli
    let gz = dir.join("lattice.world.json.gz");
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    std::io::Write::write_all(&mut enc, &std::fs::read(&world).unwrap()).unwrap();
    std::fs::write(&gz, enc.finish().unwrap()).unwrap();
    let (code, out_gz, err) = common::curvdem_with_input(&["stiffness", gz.to_str().unwrap(), "--csv", dir.join("gz.csv").to_str().unwrap(), "--allow-free-modes"], "");
    assert_eq!(code, 0, "{err}");
    let moduli = |s: &str| s.lines().filter(|l| l.contains(" = ")).map(String::from).collect::<Vec<_>>();
    assert_eq!(moduli(&out_gz), moduli(&out), "{out_gz}");
    let _ = std::fs::remove_dir_all(&dir);
}
