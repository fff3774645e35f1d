//! Contact detection against `reference/vectors/contact_reference.csv`: dense brute-force
//! sampling polished to 40 digits on the implicit common-normal equations (generator
//! `reference/generate/contact_reference.py`, independent of the kernels' support-map solver).
//! Also the contact curvatures and ω against their definitions.

use curvdem_kernels::geom::{contact, contact_curvatures, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// δ agreement with the 40-digit reference, relative to the smaller semi-axis: the kernel's
/// support points are good to ~1e-15 relative; cancellation in δ = n·(p_i − p_j) at body
/// positions up to 4 sizes from the origin costs another factor ~10; measured max below.
const DELTA_REL: f64 = 1e-12;
/// Normal agreement (rad): Newton stops at a predicted correction of 1e-9 rad.
const NORMAL_ANGLE: f64 = 1e-8;
/// Surface points: the normal error times the radius of curvature (flat faces of ε = 0.3 have
/// radii ~1e3 sizes near their centres).
const POINT_REL: f64 = 1e-6;

fn shape(v: &[f64]) -> Shape {
    if v[0] == v[1] && v[1] == v[2] && v[3] == 1.0 && v[4] == 1.0 {
        Shape::Sphere(Sphere::new(v[0]).unwrap())
    } else {
        Shape::Superellipsoid(Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).unwrap())
    }
}

#[test]
fn contacts_match_the_high_precision_reference() {
    let text = include_str!("../../reference/vectors/contact_reference.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    let mut rows = 0;
    for rec in rdr.records() {
        let rec = rec.unwrap();
        let v: Vec<f64> = rec.iter().map(|s| s.parse::<f64>().unwrap()).collect();
        let (bi, bj) = (&v[1..13], &v[13..25]);
        let pose = |b: &[f64]| Pose { position: Vec3::new(b[5], b[6], b[7]), orientation: Quat::new(b[8], b[9], b[10], b[11]).try_normalize().unwrap() };
        let (si, sj) = (shape(bi), shape(bj));
        let (pi, pj) = (pose(bi), pose(bj));
        let c = contact(&si, &pi, &sj, &pj, &mut WarmStart::default()).unwrap().unwrap_or_else(|| panic!("case {}: no contact", v[0]));
        let scale = bi[0].min(bi[1]).min(bi[2]).min(bj[0]).min(bj[1]).min(bj[2]);
        let (dref, nref) = (v[25], Vec3::new(v[26], v[27], v[28]));
        let (piref, pjref) = (Vec3::new(v[29], v[30], v[31]), Vec3::new(v[32], v[33], v[34]));
        let ed = (c.delta - dref).abs() / scale;
        let en = (c.normal - nref).norm();
        let ep = ((c.point_i - piref).norm().max((c.point_j - pjref).norm())) / scale;
        assert!(ed <= DELTA_REL, "case {}: δ {} vs {dref} (rel {ed:e})", v[0], c.delta);
        assert!(en <= NORMAL_ANGLE, "case {}: normal {:?} vs {nref:?}", v[0], c.normal);
        assert!(ep <= POINT_REL, "case {}: points off by {ep:e}", v[0]);
        worst = (worst.0.max(ed), worst.1.max(en), worst.2.max(ep));
        rows += 1;
        // Curvatures: finite, ordered, ω in [0, π/2].
        let k = contact_curvatures(&si, &pi, &sj, &pj, &c).unwrap();
        for (rho1, rho2) in [(k.rho1_i, k.rho2_i), (k.rho1_j, k.rho2_j)] {
            assert!(rho1 >= rho2 && rho2 >= 0.0 && rho1.is_finite(), "case {}: curvatures {k:?}", v[0]);
        }
        assert!((0.0..=std::f64::consts::FRAC_PI_2).contains(&k.omega));
    }
    assert!(rows >= 50, "only {rows} reference rows");
    eprintln!("contact reference: {rows} rows; max rel δ error {:.2e}, normal {:.2e} rad, points {:.2e}", worst.0, worst.1, worst.2);
}

/// ω of two ellipsoids pressed together with their long axes crossed at a known angle α:
/// both touch at the end of their short axis, ρI directions are the (world) long axes, so
/// ω = α folded into [0, π/2].
#[test]
fn omega_of_crossed_ellipsoids_is_the_crossing_angle() {
    let s = Shape::Superellipsoid(Superellipsoid::new(1.0, 3.0, 0.5, 1.0, 1.0).unwrap());
    for alpha in [0.0, 0.3, 1.0, std::f64::consts::FRAC_PI_2, 2.5] {
        let pi = Pose { position: Vec3::ZERO, orientation: Quat::IDENTITY };
        let pj = Pose { position: Vec3::new(0.0, 0.0, 0.99), orientation: Quat::from_axis_angle(Vec3::Z, alpha) };
        let c = contact(&s, &pi, &s, &pj, &mut WarmStart::default()).unwrap().unwrap();
        let k = contact_curvatures(&s, &pi, &s, &pj, &c).unwrap();
        // At the tip of the 0.5 axis the curvatures are c/a² and c/b² with c = 0.5.
        assert!((k.rho1_i - 0.5).abs() < 1e-12 && (k.rho2_i - 0.5 / 9.0).abs() < 1e-12, "{k:?}");
        let expect = { let a = alpha % std::f64::consts::PI; if a > std::f64::consts::FRAC_PI_2 { std::f64::consts::PI - a } else { a } };
        // ρI is along body x (the short in-plane axis): ω between the two bodies' x axes.
        assert!((k.omega - expect).abs() < 1e-9, "α = {alpha}: ω = {}", k.omega);
    }
}

/// The whole Hertz–Mindlin chain of each reference contact — contact detection, curvatures at
/// the contact points, ω, stiffness — against `reference/vectors/contact_chain.csv` (principal
/// curvatures of the implicit surfaces at the 40-digit reference points, ω from their
/// directions, kn and ks by Boussinesq/Cerruti quadrature; generator
/// `reference/generate/contact_chain_reference.py`; ridge contacts of ε = 1.9 bodies left out
/// there). Quartz on quartz.
///
/// Catches the error of the seed's own code (curvature evaluated at the other body's contact
/// point, which lies inside the body by δ: `wrong_point` below) and a chain that ignores ω.
#[test]
fn hm_chain_matches_the_high_precision_reference() {
    use curvdem_kernels::geom::curvature_frame;
    use curvdem_kernels::phys::hertz_mindlin_elliptic::{hertz_mindlin_elliptic, ContactCurvatures};
    use curvdem_kernels::phys::ElasticMaterial;
    use curvdem_kernels::tol;
    use curvdem_kernels::Method;
    let text = include_str!("../../reference/vectors/contact_reference.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(text.as_bytes());
    let cases: std::collections::HashMap<u64, Vec<f64>> = rdr
        .records()
        .map(|r| r.unwrap().iter().map(|s| s.parse::<f64>().unwrap()).collect::<Vec<f64>>())
        .map(|v| (v[0] as u64, v))
        .collect();
    let chain = include_str!("../../reference/vectors/contact_chain.csv");
    let mut rdr = csv::ReaderBuilder::new().comment(Some(b'#')).from_reader(chain.as_bytes());
    let q = ElasticMaterial::QUARTZ;
    let (mut worst_rho, mut worst_omega, mut worst_k) = (0.0f64, 0.0f64, 0.0f64);
    let (mut worst_wrong, mut worst_no_omega) = (0.0f64, 0.0f64);
    let mut rows = 0;
    for rec in rdr.records() {
        let r: Vec<f64> = rec.unwrap().iter().map(|s| s.parse::<f64>().unwrap()).collect();
        let v = &cases[&(r[0] as u64)];
        let (bi, bj) = (&v[1..13], &v[13..25]);
        let pose = |b: &[f64]| Pose { position: Vec3::new(b[5], b[6], b[7]), orientation: Quat::new(b[8], b[9], b[10], b[11]).try_normalize().unwrap() };
        let (si, sj) = (shape(bi), shape(bj));
        let (pi, pj) = (pose(bi), pose(bj));
        let c = contact(&si, &pi, &sj, &pj, &mut WarmStart::default()).unwrap().unwrap();
        let k = contact_curvatures(&si, &pi, &sj, &pj, &c).unwrap();
        let rel = |x: f64, y: f64| ((x - y) / y).abs();
        let e_rho = rel(k.rho1_i, r[1]).max(rel(k.rho2_i, r[2])).max(rel(k.rho1_j, r[3])).max(rel(k.rho2_j, r[4]));
        let e_omega = (k.omega - r[5]).abs();
        let hm = |cc: &ContactCurvatures| hertz_mindlin_elliptic(cc, r[6], &q, &q, Method::Accurate).unwrap();
        let curv = k;
        let h = hm(&curv);
        let e_k = rel(h.kn, r[7]).max(rel(h.ks, r[8]));
        assert!(e_rho <= tol::CHAIN_CURVATURE_REL, "case {}: curvatures off by {e_rho:e}: {k:?} vs {:?}", r[0], &r[1..6]);
        assert!(e_omega <= tol::CHAIN_OMEGA_ABS, "case {}: ω {} vs {} ({e_omega:e})", r[0], k.omega, r[5]);
        assert!(e_k <= tol::CHAIN_STIFFNESS_REL, "case {}: kn {:e} vs {:e}, ks {:e} vs {:e}", r[0], h.kn, r[7], h.ks, r[8]);
        (worst_rho, worst_omega, worst_k) = (worst_rho.max(e_rho), worst_omega.max(e_omega), worst_k.max(e_k));
        // The seed's error: each body's curvature at the other body's contact point.
        let wrong_point = |s: &Shape, p: &Pose, at: Vec3| curvature_frame(s, p, at).unwrap();
        let (wi, wj) = (wrong_point(&si, &pi, c.point_j), wrong_point(&sj, &pj, c.point_i));
        let hw = hm(&ContactCurvatures::from_frames(&wi, &wj, k.omega));
        worst_wrong = worst_wrong.max(rel(hw.kn, r[7]));
        let h0 = hm(&ContactCurvatures { omega: 0.0, ..curv });
        worst_no_omega = worst_no_omega.max(rel(h0.kn, r[7]).max(rel(h0.ks, r[8])));
        rows += 1;
    }
    eprintln!("HM chain: {rows} rows; max rel error ρ {worst_rho:.2e}, ω {worst_omega:.2e} rad, kn/ks {worst_k:.2e}; curvature at the other body's point: kn off by up to {worst_wrong:.2e}; ω = 0: {worst_no_omega:.2e}");
    assert!(rows >= 50, "only {rows} chain rows");
    assert!(worst_wrong > tol::CHAIN_STIFFNESS_REL, "the wrong-point variant was not caught: {worst_wrong:e}");
    assert!(worst_no_omega > tol::CHAIN_STIFFNESS_REL, "ignoring ω was not caught: {worst_no_omega:e}");
}
