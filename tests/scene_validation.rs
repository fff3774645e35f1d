//! `curvdem run SCENE.toml`: settings that would be accepted but ignored, tensile wall targets
//! and particle sizes outside the stated range are refused, naming the field. Every refusal
//! below was accepted before (the comment says what happened instead).

use curvdem_lab::scene::{self, RunScene};
use std::path::{Path, PathBuf};

const BOX: &str = "[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2.64e-3, 2.64e-3, 2.64e-3]\n";
const GRID: &str = "[particles]\ngrid = { n = [2, 2, 2], r0 = 3e-4, seed = 1 }\ndensity = 2650e6\n";
const HM: &str = "[model]\nkind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.31\n";
const LS: &str = "[model]\nkind = \"ls\"\nkn = 3e5\nks = 3e5\n";
const WALLS: &str = "[walls]\ncontrol = [\"stress:1e5\", \"stress:1e5\", \"stress:1e5\", \"stress:1e5\", \"stress:1e5\", \"stress:1e5\"]\nservo_alpha = 0.5\n";
const RUN: &str = "[run]\nsteps = 5\ndt_fraction = 0.5\n";

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scene_validation").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes the scene (and a particle CSV if given) and loads, builds and sets the time step.
fn try_scene(name: &str, text: &str, csv: Option<&str>) -> curvdem_lab::Result<f64> {
    let d = dir(name);
    if let Some(c) = csv {
        std::fs::write(d.join("p.csv"), c).unwrap();
    }
    let p = d.join("s.toml");
    std::fs::write(&p, text).unwrap();
    let s = RunScene::load(&p)?;
    let mut w = s.build(&d)?;
    s.set_dt(&mut w)?;
    Ok(w.dt())
}

#[track_caller]
fn refused(name: &str, text: &str, csv: Option<&str>, want: &[&str]) {
    let e = try_scene(name, text, csv).err().unwrap_or_else(|| panic!("{name}: accepted:\n{text}")).to_string();
    for w in want {
        assert!(e.contains(w), "{name}: `{e}` lacks `{w}`");
    }
}

#[test]
fn model_fields_of_the_other_kind_are_refused() {
    // Was: kn and ks silently ignored by kind = "hm".
    refused("hm_kn", &format!("{BOX}{GRID}{HM}kn = 1e6\nks = 1e6\n{WALLS}{RUN}"), None, &["model.kn, model.ks", "kind = \"hm\"", "shear_modulus, poisson"]);
    refused("hm_ks", &format!("{BOX}{GRID}{HM}ks = 1e6\n{WALLS}{RUN}"), None, &["model.ks:", "kind = \"hm\""]);
    // Was: shear_modulus and poisson silently ignored by kind = "ls".
    refused("ls_g", &format!("{BOX}{GRID}{LS}poisson = 0.3\n{WALLS}{RUN}"), None, &["model.poisson", "kind = \"ls\"", "kn, ks"]);
    // The valid ones still run (catches a check that refuses the kind's own fields).
    assert!(try_scene("hm_ok", &format!("{BOX}{GRID}{HM}{WALLS}{RUN}"), None).is_ok());
    assert!(try_scene("ls_ok", &format!("{BOX}{GRID}{LS}{WALLS}{RUN}"), None).is_ok());
}

#[test]
fn rolling_resistance_is_a_model_choice() {
    // `[model] rolling` reaches the loop, and a bad coefficient is refused naming it.
    for bad in ["-0.1", "inf", "nan"] {
        refused(&format!("rolling_{bad}"), &format!("{BOX}{GRID}{HM}rolling = {bad}\n{WALLS}{RUN}"), None, &["model.rolling", "0 <= rolling < inf"]);
    }
    let d = dir("rolling_ok");
    let p = d.join("s.toml");
    std::fs::write(&p, format!("{BOX}{GRID}{HM}rolling = 0.1\n{WALLS}{RUN}")).unwrap();
    let s = RunScene::load(&p).unwrap();
    assert_eq!(s.params().unwrap().rolling, curvdem_kernels::law::RollingResistance::Epsd2 { coefficient: 0.1 });
    std::fs::write(&p, format!("{BOX}{GRID}{LS}{WALLS}{RUN}")).unwrap();
    assert_eq!(RunScene::load(&p).unwrap().params().unwrap().rolling, curvdem_kernels::law::RollingResistance::None);
}

#[test]
fn settings_without_effect_are_refused() {
    let fixed = "[walls]\ncontrol = [\"fixed\", \"fixed\", \"fixed\", \"fixed\", \"velocity:0.01\", \"fixed\"]\n";
    // Was: servo parameters accepted with no stress-controlled wall.
    refused("servo_alpha", &format!("{BOX}{GRID}{LS}{fixed}servo_alpha = 0.5\n{RUN}"), None, &["walls.servo_alpha", "stress:S"]);
    refused("servo_v", &format!("{BOX}{GRID}{LS}[walls]\nservo_max_velocity = 0.01\n{RUN}"), None, &["walls.servo_max_velocity"]);
    assert!(try_scene("fixed_ok", &format!("{BOX}{GRID}{LS}{fixed}{RUN}"), None).is_ok());
    // Was: force_dt ignored with dt_fraction.
    refused("force_dt", &format!("{BOX}{GRID}{LS}{WALLS}{RUN}force_dt = true\n"), None, &["run.force_dt", "run.dt"]);
    // Was: checkpoint_every ignored without a checkpoint file.
    refused("ckpt_every", &format!("{BOX}{GRID}{LS}{WALLS}{RUN}checkpoint_every = 100\n"), None, &["run.checkpoint_every", "run.checkpoint"]);
}

#[test]
fn tensile_wall_targets_are_refused() {
    // Was: stress:-1e5 accepted (a wall pulling on the grains).
    let walls = WALLS.replacen("stress:1e5", "stress:-1e5", 1);
    refused("tension", &format!("{BOX}{GRID}{LS}{walls}{RUN}"), None, &["walls.control", "stress:-1e5", "0 <= S < inf"]);
    // Zero is a free wall and stays valid (catches a strict `S > 0`).
    let walls = WALLS.replacen("stress:1e5", "stress:0", 1);
    assert!(try_scene("free_wall", &format!("{BOX}{GRID}{LS}{walls}{RUN}"), None).is_ok());
    assert!(scene::parse_control("stress:-0.5").is_err());
}

const CSV_SCENE: &str = "[particles]\ncsv = \"p.csv\"\ndensity = 2650e6\n";

fn spheres(radii: &[&str]) -> String {
    let mut s = String::from("x,y,z,radius\n");
    for (k, r) in radii.iter().enumerate() {
        s.push_str(&format!("{},1.3e-3,1.3e-3,{r}\n", 4e-4 + 6e-4 * k as f64));
    }
    s
}

#[test]
fn particle_sizes_outside_the_range_are_refused_naming_the_row() {
    let text = format!("{BOX}{CSV_SCENE}{LS}{WALLS}{RUN}");
    // Reference: three spheres of 0.25 mm run, with dt of order 1e-5 s.
    let dt = try_scene("sizes_ok", &text, Some(&spheres(&["2.5e-4", "2.5e-4", "2.5e-4"]))).unwrap();
    assert!(dt > 1e-7, "dt {dt}");
    // Was: one radius of 1e-30 m accepted, dt = 3e-44 s.
    refused("tiny", &text, Some(&spheres(&["2.5e-4", "1e-30", "2.5e-4"])), &["particles.csv row 2", "column `radius`", "1e-9 <= radius <= 1e4 m"]);
    refused("huge", &text, Some(&spheres(&["2.5e-4", "2.5e-4", "1e5"])), &["particles.csv row 3", "column `radius`"]);
    // In range but 2.5e3 times smaller than its neighbours (was accepted, dt / 1e5).
    refused("ratio", &text, Some(&spheres(&["2.5e-4", "1e-7", "2.5e-4"])), &["particles.csv row 2", "largest/smallest size <= 1e3"]);
    // A ratio of 1e3 exactly is valid (catches an off-by-one comparison).
    assert!(scene::check_particle_sizes(&[sphere(1e-3), sphere(1e-6)]).is_ok());
    assert!(scene::check_particle_sizes(&[sphere(1e-3), sphere(0.99e-6)]).is_err());
    // The grid's r0 likewise (was: r0 = 1e-30 accepted).
    refused("grid_tiny", &format!("{BOX}{}{LS}{WALLS}{RUN}", GRID.replace("3e-4", "1e-30")), None, &["particles.grid.r0", "1e-9 <= r0 <= 1e4 m"]);
}

fn sphere(r: f64) -> curvdem_kernels::dem::ParticleSpec {
    curvdem_kernels::dem::ParticleSpec::sphere(r, curvdem_kernels::Vec3::ZERO, 2650.0).unwrap()
}

#[test]
fn csv_columns_that_would_be_ignored_are_refused() {
    let text = format!("{BOX}{CSV_SCENE}{LS}{WALLS}{RUN}");
    // Was: velocities silently dropped.
    refused("vx", &text, Some("x,y,z,radius,vx\n1e-3,1e-3,1e-3,2.5e-4,1.0\n"), &["column `vx` is not read"]);
    // Was: rx alone (not all superellipsoid columns) silently ignored, the row read as a sphere.
    refused("partial_se", &text, Some("x,y,z,radius,rx\n1e-3,1e-3,1e-3,2.5e-4,3e-4\n"), &["column `rx` is not read"]);
    // Was: radius silently ignored next to the superellipsoid columns.
    let se = "x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz,radius\n1e-3,1e-3,1e-3,2.4e-4,2.4e-4,3.6e-4,0.8,0.8,1,0,0,0,2e-4\n";
    refused("se_radius", &text, Some(se), &["column `radius` is not read"]);
}

#[test]
fn committed_scenes_still_validate() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/scenes");
    for name in ["servo_spheres.toml", "superellipsoids_8.toml"] {
        let p = root.join(name);
        let s = RunScene::load(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
        s.build(&root).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

/// Capsule rows: `x,y,z,half_length,radius,qw,qx,qy,qz` (the quaternion normalised), run
/// through the closed-form capsule contacts; partial capsule columns, a stray column or an
/// out-of-range size are refused naming it.
#[test]
fn capsule_rows_are_read_and_checked() {
    let text = format!("{BOX}{CSV_SCENE}{HM}{WALLS}{RUN}");
    let rows = "x,y,z,half_length,radius,qw,qx,qy,qz\n1e-3,1e-3,6e-4,3e-4,2.5e-4,2,0,0,0\n1e-3,1e-3,1.5e-3,2e-4,2.5e-4,1,1,0,0\n";
    let dt = try_scene("capsules", &text, Some(rows)).unwrap();
    assert!(dt > 0.0);
    let specs = scene::read_particles_csv(&dir("capsules").join("p.csv"), 2650.0).unwrap();
    let cap = curvdem_kernels::shape::Capsule::new(3e-4, 2.5e-4).unwrap();
    assert_eq!(specs[0].shape, curvdem_kernels::shape::Shape::Capsule(cap));
    assert_eq!((specs[0].orientation.w, specs[0].mass), (1.0, 2650.0 * cap.volume()));
    assert!((specs[1].orientation.norm() - 1.0).abs() <= 1e-15);
    refused("cap_partial", &text, Some("x,y,z,half_length,radius\n1e-3,1e-3,1e-3,3e-4,2.5e-4\n"), &["`half_length` (capsules) needs all of half_length,radius,qw,qx,qy,qz"]);
    refused("cap_stray", &text, Some("x,y,z,half_length,radius,qw,qx,qy,qz,rx\n1e-3,1e-3,1e-3,3e-4,2.5e-4,1,0,0,0,1\n"), &["column `rx` is not read with the capsule columns"]);
    refused("cap_radius", &text, Some("x,y,z,half_length,radius,qw,qx,qy,qz\n1e-3,1e-3,1e-3,3e-4,1e-30,1,0,0,0\n"), &["particles.csv row 1", "radius"]);
}
