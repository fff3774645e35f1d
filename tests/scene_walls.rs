//! `[walls]` of a scene: the linear default, `law = "hm"`, and the errors naming the field.

use curvdem_lab::scene::RunScene;
use curvdem_kernels::law::WallLaw;
use curvdem_kernels::phys::ElasticMaterial;

fn scene(model: &str, walls: &str) -> Result<RunScene, String> {
    let text = format!("[box]\nlo = [0.0, 0.0, 0.0]\nhi = [2e-3, 2e-3, 2e-3]\n[particles]\ngrid = {{ n = [2, 2, 2], r0 = 3e-4, seed = 1 }}\ndensity = 2650e6\n[model]\n{model}\n[walls]\n{walls}\n[run]\nsteps = 10\ndt_fraction = 0.5\n");
    toml::from_str(&text).map_err(|e| e.to_string())
}

const HM: &str = "kind = \"hm\"\nshear_modulus = 29e9\npoisson = 0.31";

#[test]
fn walls_law_linear_by_default_and_hm_on_request() {
    assert_eq!(scene(HM, "kn = 2e6").unwrap().params().unwrap().wall, WallLaw::LinearSpring { kn: 2e6 });
    assert_eq!(scene(HM, "").unwrap().params().unwrap().wall, WallLaw::LinearSpring { kn: 1e6 });
    let p = scene(HM, "law = \"hm\"\nshear_modulus = 80e9\npoisson = 0.29\nfriction = 0.2").unwrap().params().unwrap();
    assert_eq!(p.wall, WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: 80e9, poisson: 0.29 }, friction: 0.2 });
    // defaults: the particles' material, frictionless
    let p = scene(HM, "law = \"hm\"").unwrap().params().unwrap();
    assert_eq!(p.wall, WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.0 });
    // a scene with HM walls builds and runs
    let s = scene(HM, "law = \"hm\"\nfriction = 0.3").unwrap();
    let mut w = s.build(std::path::Path::new(".")).unwrap();
    s.set_dt(&mut w).unwrap();
    w.step(10).unwrap();
}

#[test]
fn walls_law_errors_name_the_field() {
    let err = |m: &str, w: &str| scene(m, w).unwrap().params().unwrap_err().to_string();
    assert!(err(HM, "law = \"soft\"").starts_with("walls.law"));
    assert!(err("kind = \"ls\"\nkn = 1e5", "law = \"hm\"").starts_with("walls.law"));
    assert!(err(HM, "law = \"hm\"\nkn = 1e6").starts_with("walls.kn"));
    assert!(err(HM, "friction = 0.2").starts_with("walls"));
    let e = err(HM, "law = \"hm\"\nfriction = -1");
    assert!(e.starts_with("walls.friction = -1: valid range is 0 <= friction < inf"), "{e}");
    let e = err(HM, "law = \"hm\"\npoisson = 0.7");
    assert!(e.starts_with("walls.poisson = 0.7: valid range is 0 <= poisson <= 0.5"), "{e}");
}
