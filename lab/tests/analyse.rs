//! The micro-structure analysis (`curvdem_lab::analyse`) on worlds built here: contacts rebuilt
//! from particle positions against the DEM step's own records at the same positions (spheres
//! with HM and LS, superellipsoids with HM), through the particle-snapshot CSV as the
//! laboratory writes it; and the directory analysis against the values computed directly.

use curvdem_kernels::dem::{ParticleSpec, Params, World};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::Vec3;
use curvdem_lab::analyse::contacts::{read_particles_csv, rebuild_contacts};
use curvdem_lab::analyse::{self, AnalyseOptions, When};
use curvdem_lab::rng::SplitMix;
use curvdem_lab::snapshot::{ParticleState, Snapshot};

/// An `m³` jittered lattice of spheres (radii `r (1 ± 5 %)`, spacing `1.97 r`) or of posed
/// superellipsoids, far from the walls, under `law`; no step taken yet.
fn lattice(m: usize, law: ContactLaw, superellipsoids: bool, seed: u64) -> World {
    let r = 3e-4;
    let params = Params { model: law, friction: 0.3, max_overlap_fraction: 1.0, ..Params::default() };
    let span = m as f64 * 2.0 * r;
    let mut w = World::new(params, Vec3::splat(-4.0 * r), Vec3::splat(span + 4.0 * r)).unwrap();
    let mut rng = SplitMix::new(seed);
    for a in 0..m {
        for b in 0..m {
            for c in 0..m {
                let p = Vec3::new(a as f64, b as f64, c as f64) * (1.97 * r) + Vec3::new(rng.next(), rng.next(), rng.next()) * (0.004 * r);
                let spec = if superellipsoids {
                    let s = Superellipsoid::new(1.1 * r, 1.0 * r, 0.95 * r, 0.8, 0.9).unwrap();
                    ParticleSpec::superellipsoid(s, p, rng.quat(), 2650.0).unwrap()
                } else {
                    ParticleSpec::sphere(r * (0.95 + 0.1 * rng.next()), p, 2650.0).unwrap()
                };
                w.add_particle(spec).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    w
}

/// The world's particles as a snapshot writes them.
fn states(w: &World) -> Vec<ParticleState> {
    (0..w.len()).map(|i| ParticleState { shape: w.shapes()[i], position: w.positions()[i], orientation: w.orientations()[i], velocity: w.velocities()[i], volume: w.shapes()[i].volume() }).collect()
}

/// Largest relative difference of two slices.
fn rel(a: &[f64], b: &[f64]) -> f64 { a.iter().zip(b).map(|(x, y)| ((x - y) / y.abs().max(f64::MIN_POSITIVE)).abs()).fold(0.0, f64::max) }

/// Rebuilt contacts against the first step's records (computed from the same positions):
/// the same pairs, and δ, Kn, ks, fn bit for bit (the same kernels on the same inputs; the
/// superellipsoids' solver starts cold in both). The positions go through the particle CSV of the
/// laboratory's snapshot (`vtk::particles_csv`), so its round trip is checked too. Wrong variant
/// caught: the HM tangent stiffness `kn = 3/2 Kn` in place of the secant (off by 0.5).
#[test]
fn rebuilt_contacts_equal_the_step_records() {
    let hm = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    for (law, se, name) in [(hm, false, "HM spheres"), (ContactLaw::LS1, false, "LS1 spheres"), (hm, true, "HM superellipsoids")] {
        let mut w = lattice(5, law, se, 7);
        let before = states(&w);
        let snap = Snapshot { particles: before.clone(), ..Snapshot::default() };
        let dir = std::env::temp_dir().join(format!("curvdem-analyse-rebuild-{}-{}", std::process::id(), name.replace(' ', "-")));
        std::fs::create_dir_all(&dir).unwrap();
        let csv = dir.join("p.csv");
        std::fs::write(&csv, curvdem_lab::vtk::particles_csv(&snap)).unwrap();
        let read = read_particles_csv(&csv).unwrap();
        for (a, b) in read.iter().zip(&before) {
            assert_eq!((a.shape, a.position, a.orientation), (b.shape, b.position, b.orientation), "{name}: the particle CSV round trip");
        }
        let rebuilt = rebuild_contacts(&read, &law).unwrap();
        w.step(1).unwrap();
        let mut rec: Vec<_> = w.contacts().to_vec();
        rec.sort_by_key(|c| (c.i, c.j));
        assert!(rec.len() > 50, "{name}: {} contacts", rec.len());
        let pairs_r: Vec<(usize, usize)> = rebuilt.iter().map(|c| (c.i, c.j)).collect();
        let pairs_s: Vec<(usize, usize)> = rec.iter().map(|c| (c.i as usize, c.j as usize)).collect();
        assert_eq!(pairs_r, pairs_s, "{name}: the same contacts");
        let f = |v: &dyn Fn(usize) -> (f64, f64)| -> f64 {
            let (a, b): (Vec<f64>, Vec<f64>) = (0..rec.len()).map(v).unzip();
            rel(&a, &b)
        };
        let d_delta = f(&|k| (rebuilt[k].delta, rec[k].delta));
        let d_kn = f(&|k| (rebuilt[k].kn, rec[k].kn_secant));
        let d_ks = f(&|k| (rebuilt[k].ks, rec[k].ks));
        let d_fn = f(&|k| (rebuilt[k].fn_, rec[k].fn_));
        eprintln!("{name}: {} contacts, δ {d_delta:e}, Kn {d_kn:e}, ks {d_ks:e}, fn {d_fn:e}", rec.len());
        assert_eq!(d_delta.max(d_kn).max(d_ks).max(d_fn), 0.0, "{name}: the same kernels on the same inputs");
        if matches!(law, ContactLaw::HertzMindlin { .. }) {
            let wrong = f(&|k| (1.5 * rebuilt[k].kn, rec[k].kn_secant));
            assert!(wrong > 0.4, "{name}: the tangent stiffness is caught ({wrong})");
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// The directory analysis on a world (records) and a particle snapshot (rebuilt) of the same
/// HM lattice: the fits in `fig6_fits.csv` equal the fits of the records computed directly
/// (the same sample), and the rebuilt "after" state equals the records too; the figures exist.
/// Wrong variant caught: the LS1 law for the rebuild (Kn constant: the Weibull fit refuses it).
#[test]
fn directory_analysis_writes_the_fits_of_the_records() {
    let hm = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    let mut w = lattice(6, hm, false, 9);
    let snap = Snapshot { particles: states(&w), ..Snapshot::default() };
    w.step(1).unwrap();
    let dir = std::env::temp_dir().join(format!("curvdem-analyse-dir-{}", std::process::id()));
    let out = dir.join("out");
    std::fs::create_dir_all(&dir).unwrap();
    curvdem_lab::checkpoint::save(&w, &dir.join("G1-HM.world.json")).unwrap();
    std::fs::write(dir.join("G1-HM-compression_end_particles.csv"), curvdem_lab::vtk::particles_csv(&snap)).unwrap();
    let a = analyse::analyse(std::slice::from_ref(&dir), &out, &AnalyseOptions::default()).unwrap();
    let kn: Vec<f64> = w.contacts().iter().map(|c| c.kn_secant).collect();
    let direct = analyse::fit::fit_weibull(&kn).unwrap();
    for when in [When::Before, When::After] {
        let row = a.stiffness.iter().find(|r| r.when == when && r.quantity == "Kn").unwrap();
        assert_eq!(row.n, kn.len());
        assert!((row.weibull.shape / direct.shape - 1.0).abs() < 1e-12 && (row.weibull.scale / direct.scale - 1.0).abs() < 1e-12, "{when:?}: {:?} vs {direct:?}", row.weibull);
    }
    assert_eq!(a.forces.len(), 2);
    // Fig. 7: a before (walls) and an after (envelope) state, each with eq. 9 to rounding
    // (measured ≤ 1.4e-14 on the campaign's specimens)
    assert_eq!(a.voids.len(), 2);
    for v in &a.voids {
        assert!((v.e_ms / v.e_global - 1.0).abs() < 1e-13 && v.tiling_error.abs() < 1e-13 && v.nonpositive == 0, "{v:?}");
    }
    for f in ["fig6_fits.csv", "fig8_fits.csv", "fig7_voids.csv", "fig7_curvdem-analyse-dir-{}_G1_before.svg", "fig6_curvdem-analyse-dir-{}_G1_kn.svg", "fig8_curvdem-analyse-dir-{}_G1_before.svg"] {
        let f = f.replace("{}", &std::process::id().to_string());
        assert!(out.join(&f).exists(), "{f}");
    }
    let text = std::fs::read_to_string(out.join("fig6_fits.csv")).unwrap();
    assert_eq!(text.lines().count(), 1 + 4, "{text}");
    // wrong law: LS1 constants for an HM snapshot
    std::fs::write(dir.join("scene.toml"), "[material]\nls1 = 300000.0\n").unwrap();
    let ls = rebuild_contacts(&snap.particles, &ContactLaw::LS1).unwrap();
    assert!(analyse::fit::fit_weibull(&ls.iter().map(|c| c.kn).collect::<Vec<_>>()).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

/// Fig. 7 of a superellipsoid world: the state gets its row from the set-Voronoi cells with
/// the points per grain asked for, tiling the world's box (measured 0) and so eq. 9 (2e-16) (the
/// laboratory's worlds: `reference/lab/analyse/fig7_voids.csv`), plus its figure. Wrong
/// variant caught: skipping the non-spherical state as the sphere-only analysis did (no row).
/// A points-per-grain setting out of range is an error naming the field and its range.
#[test]
fn superellipsoid_world_gets_set_voronoi_cells() {
    let hm = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    let mut w = lattice(4, hm, true, 11);
    w.step(1).unwrap();
    let dir = std::env::temp_dir().join(format!("curvdem-analyse-se-{}", std::process::id()));
    let out = dir.join("out");
    std::fs::create_dir_all(&dir).unwrap();
    curvdem_lab::checkpoint::save(&w, &dir.join("G3-HM.world.json")).unwrap();
    let opt = AnalyseOptions { points_per_particle: 30, ..AnalyseOptions::default() };
    let a = analyse::analyse(std::slice::from_ref(&dir), &out, &opt).unwrap();
    assert_eq!(a.voids.len(), 1, "the non-spherical state has no Fig. 7 row");
    let v = &a.voids[0];
    eprintln!("set-Voronoi world: tiling {:e}, eq. 9 {:e}, m {}, s {}", v.tiling_error, v.e_ms / v.e_global - 1.0, v.lognormal_m, v.lognormal_s);
    assert!(v.method == "set-voronoi" && v.points_per_particle == 30 && v.n == 64 && v.box_source == "walls", "{v:?}");
    assert!(v.tiling_error.abs() < 1e-13 && (v.e_ms / v.e_global - 1.0).abs() < 1e-13 && v.nonpositive == 0, "{v:?}");
    let csv = std::fs::read_to_string(out.join("fig7_voids.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",method,points_per_particle") && csv.lines().nth(1).unwrap().ends_with(",set-voronoi,30"), "{csv}");
    let svg = format!("fig7_curvdem-analyse-se-{}_G3_before.svg", std::process::id());
    assert!(out.join(&svg).exists(), "{svg}");
    for bad in [9, 2001] {
        let e = analyse::analyse(std::slice::from_ref(&dir), &out, &AnalyseOptions { points_per_particle: bad, ..AnalyseOptions::default() }).unwrap_err().to_string();
        assert!(e.contains("points_per_particle") && e.contains("10 <= points_per_particle <= 2000"), "{e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
