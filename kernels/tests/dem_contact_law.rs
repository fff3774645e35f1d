//! The contact law's choices reach the loop: the elliptical kernel's method changes the forces
//! of curved contacts (and only theirs), by the size of the paper's approximations.

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::tol;
use curvdem_kernels::{Method, Quat, Vec3};

/// Two bodies pressed together along x by an overlap of 1 % of the radius (no walls touched),
/// one step; returns the normal force and the normal secant stiffness of the contact.
fn pair(law: ContactLaw, superellipsoids: bool) -> (f64, f64) {
    let r = 1e-3;
    let p = Params { model: law, wall: WallLaw::default(), ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-10.0 * r), Vec3::splat(10.0 * r)).unwrap();
    // the second body turned about the x axis: both tips stay on the line of centres, the
    // principal directions at the contact differ (ω ≠ 0)
    let q = Quat { w: 0.9, x: 0.4, y: 0.0, z: 0.0 }.try_normalize().unwrap();
    for (k, x) in [-0.995 * r, 0.995 * r].into_iter().enumerate() {
        let c = Vec3::new(x, 0.0, 0.0);
        let spec = if superellipsoids {
            let s = Superellipsoid::new(r, 0.7 * r, 0.5 * r, 0.8, 1.2).unwrap();
            ParticleSpec::superellipsoid(s, c, if k == 0 { Quat::IDENTITY } else { q }, PAPER_DENSITY).unwrap()
        } else {
            ParticleSpec::sphere(r, c, PAPER_DENSITY).unwrap()
        };
        w.add_particle(spec).unwrap();
    }
    w.set_dt_fraction(0.5).unwrap();
    w.step(1).unwrap();
    let c = w.contacts().first().copied().expect("the bodies are in contact");
    (c.fn_, c.kn_secant)
}

#[test]
fn the_paper_method_changes_curved_contacts_by_its_approximation_only() {
    let accurate = ContactLaw::hertz_mindlin(ElasticMaterial::QUARTZ);
    let paper = accurate.with_method(Method::Paper);
    assert_eq!(paper.method(), Method::Paper);
    let (fa, ka) = pair(accurate, true);
    let (fp, kp) = pair(paper, true);
    let rel = (kp - ka).abs() / ka;
    // measured 1.23e-6 (Kn and Fn); zero would mean the method never reached the kernel (the
    // loop hard-coding `Method::Accurate`, as it did, fails here)
    assert!(rel > 1e-9 && rel < tol::PAPER_METHOD_KN_REL, "Kn paper {kp:e} vs accurate {ka:e}: {rel:e}");
    assert!((fp - fa).abs() / fa > 1e-9, "Fn unchanged: the method did not reach the loop");
    // spheres take eq. 3–4, which has no method: bit-identical
    assert_eq!(pair(accurate, false), pair(paper, false));
}

#[test]
fn a_law_written_before_the_method_existed_reads_as_accurate() {
    let law = ContactLaw::HM_QUARTZ;
    assert_eq!(law.method(), Method::Accurate);
    assert_eq!(law.material(), Some(ElasticMaterial::QUARTZ));
    assert_eq!(ContactLaw::LS1.with_method(Method::Paper), ContactLaw::LS1);
    assert_eq!(ContactLaw::LS1.material(), None);
}
