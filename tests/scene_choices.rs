//! The loop choices of issue 16 as scene keys: the curvature regularisation (`[model]
//! curvature_floor`, `curvature_ceiling` of `curvdem run`; `[material] curvature_floor`,
//! `curvature_ceiling` of the laboratory) and the tangential history rule (`[model] history`;
//! `[material] history`). Each reaches `dem::Params`, changes the run as expected, is recorded
//! in the manifest when not the default, and a bad value is refused naming the key and its
//! range. The same for the contact solver's settings (`[solver] tolerance, max_iterations,
//! warm_start` of both scenes; their effect on single solves is checked in
//! `kernels/tests/dem_solver_settings.rs`). The curvature factors' effect on the forces is checked in
//! `kernels/tests/dem_curvature_regularisation.rs` (a factor 4 halves the force of clamped
//! contacts).

use curvdem_kernels::law::TangentialHistory;
use curvdem_kernels::shape::CurvatureRegularisation;
use curvdem_lab::scene::RunScene;
use curvdem_lab::triaxial::{ModelName, TriaxialScene};
use std::path::PathBuf;

const BOX: &str = "[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2.0e-3, 2.0e-3, 2.0e-3]\n";
const GRID: &str = "[particles]\ngrid = { n = [3, 3, 3], r0 = 3e-4, seed = 3 }\ndensity = 2650e6\n";
const HM: &str = "[model]\nkind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.31\n";
const LS: &str = "[model]\nkind = \"ls\"\nkn = 3e5\nks = 3e5\n";
const WALLS: &str = "[walls]\ncontrol = [\"fixed\", \"fixed\", \"fixed\", \"fixed\", \"fixed\", \"velocity:0.01\"]\n";
const RUN: &str = "[run]\nsteps = 1000\ndt_fraction = 0.3\n";

fn path(name: &str, text: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scene_choices").join(name);
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join("s.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn load(name: &str, text: &str) -> curvdem_lab::Result<RunScene> { RunScene::load(&path(name, text)) }

fn err(name: &str, text: &str) -> String { load(name, text).and_then(|s| s.params().map(|_| ())).unwrap_err().to_string() }

#[test]
fn run_scene_curvature_factors_reach_the_params() {
    let s = load("curv", &format!("{BOX}{GRID}{HM}curvature_floor = 0.05\ncurvature_ceiling = 400.0\n{WALLS}{RUN}")).unwrap();
    assert_eq!(s.params().unwrap().curvature, CurvatureRegularisation { floor: 0.05, ceiling: 400.0 });
    let d = load("curv-default", &format!("{BOX}{GRID}{HM}{WALLS}{RUN}")).unwrap();
    assert_eq!(d.params().unwrap().curvature, CurvatureRegularisation::DEFAULT);
    // recorded in the manifest (every key of the scene file)
    let m = curvdem_lab::scene::manifest(&path("curv", &format!("{BOX}{GRID}{HM}curvature_floor = 0.05\ncurvature_ceiling = 400.0\n{WALLS}{RUN}")), &s).unwrap();
    assert_eq!(m.inputs.get("model.curvature_floor").map(String::as_str), Some("0.05"));
}

/// Fails if a bad factor is accepted, or the message names the kernel's field (`curvature.floor`)
/// instead of the scene key.
#[test]
fn run_scene_bad_curvature_factors_are_refused_naming_the_key() {
    for (key, v, range) in [("curvature_floor", "0.0", "0 < curvature_floor <= 1"), ("curvature_floor", "2.0", "0 < curvature_floor <= 1"), ("curvature_ceiling", "0.5", "1 <= curvature_ceiling < inf")] {
        let e = err(&format!("bad-{key}-{v}"), &format!("{BOX}{GRID}{HM}{key} = {v}\n{WALLS}{RUN}"));
        assert!(e.contains(&format!("model.{key}")) && e.contains(range), "{key} = {v}: {e}");
    }
    let e = err("ls-curv", &format!("{BOX}{GRID}{LS}curvature_floor = 0.05\n{WALLS}{RUN}"));
    assert!(e.contains("model.curvature_floor") && e.contains("kind = \"ls\""), "{e}");
}

/// `history = "displacement"` changes an HM run (the tangential stiffness varies with the
/// overlap, so the incremental and total rules part), "force" is the default bit for bit, and
/// the scene's choice is the loop's: the same world stepped with `Params::history` set
/// directly is bit-identical. Fails if the key is parsed but not passed to `Params`.
#[test]
fn run_scene_history_rule_reaches_the_loop() {
    let run = |name: &str, extra: &str| {
        let p = path(name, &format!("{BOX}{GRID}{HM}{extra}{WALLS}{RUN}"));
        let s = RunScene::load(&p).unwrap();
        let mut w = s.build(p.parent().unwrap()).unwrap();
        s.set_dt(&mut w).unwrap();
        w.step(s.run.steps).unwrap();
        assert!(!w.contacts().is_empty());
        w.positions().iter().flat_map(|x| [x.x.to_bits(), x.y.to_bits(), x.z.to_bits()]).collect::<Vec<_>>()
    };
    let default = run("h-default", "");
    let force = run("h-force", "history = \"force\"\n");
    let disp = run("h-disp", "history = \"displacement\"\n");
    assert_eq!(default, force);
    assert_ne!(default, disp, "the displacement rule left the HM run unchanged");
    // the same world with the rule set on the params directly
    let p = path("h-default", &format!("{BOX}{GRID}{HM}{WALLS}{RUN}"));
    let s = RunScene::load(&p).unwrap();
    let mut w = s.build(p.parent().unwrap()).unwrap();
    s.set_dt(&mut w).unwrap();
    let mut prm = *w.params();
    prm.history = TangentialHistory::Displacement;
    w.set_params(prm).unwrap();
    w.step(s.run.steps).unwrap();
    let direct: Vec<u64> = w.positions().iter().flat_map(|x| [x.x.to_bits(), x.y.to_bits(), x.z.to_bits()]).collect();
    assert_eq!(direct, disp);
}

#[test]
fn triaxial_scene_history_and_curvature_reach_every_model() {
    let s = TriaxialScene::from_toml("[material]\nhistory = \"displacement\"\ncurvature_floor = 0.05\ncurvature_ceiling = 400.0").unwrap();
    for m in [ModelName::HM, ModelName::LS1, ModelName::LS2] {
        let p = s.params(m);
        assert_eq!(p.history, TangentialHistory::Displacement);
        assert_eq!(p.curvature, CurvatureRegularisation { floor: 0.05, ceiling: 400.0 });
    }
    let d = TriaxialScene::default();
    assert_eq!(d.params(ModelName::HM).history, TangentialHistory::Force);
    assert_eq!(d.params(ModelName::HM).curvature, CurvatureRegularisation::DEFAULT);
    // listed in the manifest when chosen, and not at their defaults (earlier runs resume)
    let keys = |s: &TriaxialScene| curvdem_lab::triaxial::manifest(s).unwrap().inputs;
    let k = keys(&s);
    assert_eq!(k.get("material.history").map(String::as_str), Some("\"Displacement\""), "{k:?}");
    assert!(k.contains_key("material.curvature_floor") && k.contains_key("material.curvature_ceiling"));
    let kd = keys(&d);
    assert!(!kd.keys().any(|k| k.contains("history") || k.contains("curvature")), "{kd:?}");
    // the effective scene reads back as itself
    assert_eq!(TriaxialScene::from_toml(&s.to_toml()).unwrap(), s);
}

#[test]
fn triaxial_scene_bad_values_are_refused_naming_the_key() {
    let e = TriaxialScene::from_toml("[material]\ncurvature_floor = 0.0").unwrap_err().to_string();
    assert!(e.contains("material.curvature_floor") && e.contains("<= 1"), "{e}");
    let e = TriaxialScene::from_toml("[material]\ncurvature_ceiling = 0.5").unwrap_err().to_string();
    assert!(e.contains("material.curvature_ceiling") && e.contains("1 <="), "{e}");
    let e = TriaxialScene::from_toml("[material]\nhistory = \"total\"").unwrap_err().to_string();
    assert!(e.contains("history") && e.contains("total"), "{e}");
}

/// 27 superellipsoids (ε1 from 0.6 to 1.4) on a grid pressing neighbours into each other by
/// ~1e-5 m, walls 2e-4 m away: the pairs go through the common-normal solver.
const SE_CSV: &str = "x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz\n";
const SE_BOX: &str = "[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2.17e-3, 2.11e-3, 2.05e-3]\n";
const SE_PARTICLES: &str = "[particles]\ncsv = \"se.csv\"\ndensity = 2650e6\n";
const SE_RUN: &str = "[run]\nsteps = 20\ndt_fraction = 0.3\n";

fn se_scene(name: &str, solver: &str) -> PathBuf {
    let p = path(name, &format!("{SE_BOX}{SE_PARTICLES}{HM}{solver}{SE_RUN}"));
    let mut csv = String::from(SE_CSV);
    let mut k = 0;
    for i in 0..3 {
        for j in 0..3 {
            for l in 0..3 {
                let eps = 0.6 + 0.1 * (k % 9) as f64;
                let c = [5e-4 + 5.9e-4 * i as f64, 5e-4 + 5.7e-4 * j as f64, 5e-4 + 5.5e-4 * l as f64];
                csv.push_str(&format!("{},{},{},3e-4,2.88e-4,2.79e-4,{eps},1.0,1.0,0.0,0.0,0.0\n", c[0], c[1], c[2]));
                k += 1;
            }
        }
    }
    std::fs::write(p.parent().unwrap().join("se.csv"), csv).unwrap();
    p
}

/// Steps a superellipsoid scene: positions' bits and the solver's counts.
fn se_run(p: &std::path::Path, direct: Option<curvdem_kernels::geom::SolverSettings>) -> (Vec<u64>, curvdem_kernels::dem::StepStats) {
    let s = RunScene::load(p).unwrap();
    let mut w = s.build(p.parent().unwrap()).unwrap();
    if let Some(solver) = direct {
        let prm = *w.params();
        w.set_params(curvdem_kernels::dem::Params { solver, ..prm }).unwrap();
    }
    s.set_dt(&mut w).unwrap();
    let st = w.step(s.run.steps).unwrap();
    assert!(st.solves > 0, "no contact went through the solver");
    (w.positions().iter().flat_map(|x| [x.x.to_bits(), x.y.to_bits(), x.z.to_bits()]).collect(), st)
}

/// The `[solver]` keys of `curvdem run` reach the loop: `max_iterations = 1` sends solves to
/// the fallback (none by default), `warm_start = false` costs iterations, `tolerance = 1e-4`
/// moves the run; an absent section is the default bit for bit, and each scene equals the same
/// world with `Params::solver` set directly. Catches a key parsed but not passed to `Params`
/// (the counts and bits would equal the default's), or one passed to the wrong field.
#[test]
fn run_scene_solver_settings_reach_the_loop() {
    use curvdem_kernels::geom::SolverSettings;
    let (d_bits, d) = se_run(&se_scene("solver-default", ""), None);
    let (e_bits, _) = se_run(&se_scene("solver-explicit", "[solver]\ntolerance = 1e-9\nmax_iterations = 40\nwarm_start = true\n"), None);
    assert_eq!(d_bits, e_bits);
    assert_eq!(d.solver_fallbacks, 0);
    let cap = SolverSettings { max_iterations: 1, ..SolverSettings::DEFAULT };
    let (c_bits, c) = se_run(&se_scene("solver-cap", "[solver]\nmax_iterations = 1\n"), None);
    assert!(c.solver_fallbacks > 0, "{c:?}");
    assert_eq!(se_run(&se_scene("solver-cap-direct", ""), Some(cap)).0, c_bits);
    let (w_bits, cold) = se_run(&se_scene("solver-cold", "[solver]\nwarm_start = false\n"), None);
    assert!(cold.solver_iterations > d.solver_iterations, "{cold:?} against {d:?}");
    assert_eq!(se_run(&se_scene("solver-cold-direct", ""), Some(SolverSettings { warm_start: false, ..SolverSettings::DEFAULT })).0, w_bits);
    let (t_bits, loose) = se_run(&se_scene("solver-loose", "[solver]\ntolerance = 1e-4\n"), None);
    assert_ne!(t_bits, d_bits, "tolerance = 1e-4 left the run unchanged");
    assert!(loose.solver_iterations < d.solver_iterations, "{loose:?} against {d:?}");
    assert_eq!(se_run(&se_scene("solver-loose-direct", ""), Some(SolverSettings { tolerance: 1e-4, ..SolverSettings::DEFAULT })).0, t_bits);
    let (r_bits, reuse) = se_run(&se_scene("solver-reuse", "[solver]\nreuse_angle = 1e-4\n"), None);
    assert!(reuse.reused > 0 && d.reused == 0, "{reuse:?} against {d:?}");
    assert_ne!(r_bits, d_bits, "reuse_angle = 1e-4 left the run unchanged");
    assert_eq!(se_run(&se_scene("solver-reuse-direct", ""), Some(SolverSettings { reuse_angle: 1e-4, ..SolverSettings::DEFAULT })).0, r_bits);
    // recorded in the manifest (every key of the scene file)
    let p = se_scene("solver-cap", "[solver]\nmax_iterations = 1\n");
    let m = curvdem_lab::scene::manifest(&p, &RunScene::load(&p).unwrap()).unwrap();
    assert_eq!(m.inputs.get("solver.max_iterations").map(String::as_str), Some("1"));
}

/// Fails if an out-of-range solver key is accepted, or the message does not name
/// `solver.<key>` and its range.
#[test]
fn run_scene_bad_solver_settings_are_refused_naming_the_key() {
    for (key, v, range) in [("tolerance", "0.0", "1e-14 <= tolerance <= 1e-2"), ("tolerance", "0.5", "1e-14 <= tolerance <= 1e-2"), ("max_iterations", "0", "1 <= max_iterations <= 10000"), ("reuse_angle", "1e-3", "0 <= reuse_angle <= 1e-4")] {
        let e = err(&format!("bad-solver-{key}-{v}"), &format!("{BOX}{GRID}{HM}[solver]\n{key} = {v}\n{WALLS}{RUN}"));
        assert!(e.contains(&format!("solver.{key}")) && e.contains(range), "{key} = {v}: {e}");
    }
    let e = err("bad-solver-unknown", &format!("{BOX}{GRID}{HM}[solver]\niterations = 5\n{WALLS}{RUN}"));
    assert!(e.contains("iterations"), "{e}");
}

/// The laboratory's `[solver]` reaches every model's params, is listed in the manifest only
/// when not the default, and a bad value is refused naming it. Catches the section parsed but
/// left out of `TriaxialScene::params`, and a default that changes the manifest (earlier
/// runs would no longer resume).
#[test]
fn triaxial_scene_solver_settings_reach_every_model() {
    use curvdem_kernels::geom::SolverSettings;
    let s = TriaxialScene::from_toml("[solver]\ntolerance = 1e-6\nmax_iterations = 5\nwarm_start = false").unwrap();
    let want = SolverSettings { tolerance: 1e-6, max_iterations: 5, warm_start: false, reuse_angle: 0.0 };
    for m in [ModelName::HM, ModelName::LS1, ModelName::LS2] {
        assert_eq!(s.params(m).solver, want);
    }
    assert_eq!(TriaxialScene::default().params(ModelName::HM).solver, SolverSettings::DEFAULT);
    let keys = |s: &TriaxialScene| curvdem_lab::triaxial::manifest(s).unwrap().inputs;
    let k = keys(&s);
    assert_eq!(k.get("solver.max_iterations").map(String::as_str), Some("5"), "{k:?}");
    assert!(!keys(&TriaxialScene::default()).keys().any(|k| k.starts_with("solver")));
    assert_eq!(TriaxialScene::from_toml(&s.to_toml()).unwrap(), s);
    let e = TriaxialScene::from_toml("[solver]\ntolerance = 1.0").unwrap_err().to_string();
    assert!(e.contains("solver.tolerance") && e.contains("1e-14 <= solver.tolerance <= 1e-2"), "{e}");
    let e = TriaxialScene::from_toml("[solver]\nmax_iterations = 0").unwrap_err().to_string();
    assert!(e.contains("solver.max_iterations") && e.contains("1 <= solver.max_iterations"), "{e}");
    // the reuse angle: in every model's params, in the manifest, its range refused by name
    let r = TriaxialScene::from_toml("[solver]\nreuse_angle = 1e-5").unwrap();
    assert_eq!(r.params(ModelName::LS2).solver, SolverSettings { reuse_angle: 1e-5, ..SolverSettings::DEFAULT });
    assert_eq!(keys(&r).get("solver.reuse_angle").map(String::as_str), Some("0.00001"), "{:?}", keys(&r));
    let e = TriaxialScene::from_toml("[solver]\nreuse_angle = 1e-3").unwrap_err().to_string();
    assert!(e.contains("solver.reuse_angle") && e.contains("0 <= solver.reuse_angle <= 1e-4"), "{e}");
}
