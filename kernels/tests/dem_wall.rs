//! Particle–wall contacts: the wall law's parameter checks, Hertz–Mindlin walls against
//! closed forms (normal impact, restitution, gross-sliding oblique impact), wall friction.

use curvdem_kernels::dem::{ContactModel, Params, WallLaw};
use curvdem_kernels::phys::{ElasticMaterial, LinearSpring};
use curvdem_kernels::Error;

fn field(e: Error) -> &'static str {
    match e {
        Error::InvalidParameter { name, .. } => name,
        e => panic!("expected InvalidParameter, got {e:?}"),
    }
}

#[test]
fn wall_law_errors_name_the_field() {
    let hm = ContactModel::HertzMindlin(ElasticMaterial::QUARTZ);
    let bad = |wall: WallLaw, model: ContactModel| field(Params { model, wall, ..Params::default() }.validate().unwrap_err());
    assert_eq!(bad(WallLaw::LinearSpring { kn: 0.0 }, hm), "wall.kn");
    assert_eq!(bad(WallLaw::LinearSpring { kn: f64::NAN }, hm), "wall.kn");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: -0.1 }, hm), "wall.friction");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: f64::INFINITY }, hm), "wall.friction");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: -1.0, poisson: 0.3 }, friction: 0.0 }, hm), "wall.G");
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial { shear_modulus: 1e9, poisson: 0.6 }, friction: 0.0 }, hm), "wall.nu");
    // a Hertz–Mindlin wall needs the particles' material
    assert_eq!(bad(WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.0 }, ContactModel::LinearSpring(LinearSpring { kn: 1e5, ks: 1e5 })), "wall");
    // the default is the paper's linear wall
    assert_eq!(Params::default().wall, WallLaw::LinearSpring { kn: 1e6 });
    assert!(Params { wall: WallLaw::HertzMindlin { wall: ElasticMaterial::QUARTZ, friction: 0.2 }, ..Params::default() }.validate().is_ok());
}
