//! Case 6 in curvdem: the chain of one curved contact as the DEM step runs it
//! (`dem::step`, particle contacts), assembled from the kernels' public pieces —
//! `geom::contact_and_curvatures` (contact detection and both bodies' principal curvatures at
//! their contact points, ω), `ContactCurvatures::regularised_with` (the run's curvature floor
//! and ceiling), `Params::interaction().pairs()` and `PairInteraction::evaluate` (the
//! elliptical HM kernel, eq. 13–25, and the contact force: `Fn = Kn δ`, one tangential step
//! from a fresh history). The wrong variants of the perturbation study that act inside this
//! chain are taken where they act ([`crate::perturb`]): the curvature points, the kernel's
//! method (through the law), the ellipse ratio.

use super::spec::{Pair, FRICTION, MATERIAL, TANGENTIAL_FRACTION};
use crate::error::Result;
use crate::perturb::Perturbation;
use curvdem_kernels::dem::Params;
use curvdem_kernels::geom::{contact, contact_and_curvatures, curvature_frame, Contact, WarmStart};
use curvdem_kernels::law::{ContactLaw, ContactState, PairGeometry, PairKinematics};
use curvdem_kernels::phys::ContactCurvatures;
use curvdem_kernels::Vec3;

/// What curvdem's chain gives for one pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chain {
    /// The contact (overlap, normal, surface points).
    pub contact: Contact,
    /// The curvatures the stiffness is evaluated with (after the run's regularisation).
    pub curvatures: ContactCurvatures,
    /// Normal tangent stiffness `kn` the law reports, N/m.
    pub kn: f64,
    /// Tangential stiffness `ks` the law reports, N/m.
    pub ks: f64,
    /// Elastic normal force of the law at the contact's overlap, N.
    pub fn_: f64,
    /// Tangential force of one step from a fresh history over the tangential displacement
    /// `du`, over `|du|`: the tangential stiffness the force carries, N/m.
    pub ks_from_force: f64,
}

/// curvdem's chain for `pair`, Hertz–Mindlin quartz with the accurate kernels, the project's
/// default curvature regularisation, read through `pert`; a cold solve (`WarmStart::default()`,
/// as for a pair's first contact in the step). Errors: a kernel's error (field named), or no
/// contact found.
pub fn run(pair: &Pair, pert: Perturbation) -> Result<Chain> {
    let params = pert.params(Params { model: ContactLaw::hertz_mindlin(MATERIAL), friction: FRICTION, normal_damping: 0.0, ..Params::default() });
    let (si, pi, sj, pj) = (&pair.shape_i, &pair.pose_i, &pair.shape_j, &pair.pose_j);
    let mut warm = WarmStart::default();
    let (c, curv) = if pert == Perturbation::CurvatureOtherPoint {
        // the contact as curvdem finds it, then each body's curvature at the other body's point
        let c = contact(si, pi, sj, pj, &mut warm)?.ok_or_else(|| crate::error::Error::measure(format!("pair {}: no contact", pair.id)))?;
        let (ci, cj) = pert.curvature_points(c.point_i, c.point_j);
        let proper = contact_and_curvatures(si, pi, sj, pj, &mut WarmStart::default())?.map(|(_, k)| k.omega).unwrap_or(0.0);
        (c, ContactCurvatures::from_frames(&curvature_frame(si, pi, ci)?, &curvature_frame(sj, pj, cj)?, proper))
    } else {
        contact_and_curvatures(si, pi, sj, pj, &mut warm)?.ok_or_else(|| crate::error::Error::measure(format!("pair {}: no contact", pair.id)))?
    };
    let curv = curv.regularised_with(si, sj, params.curvature);
    // the law reads the curvatures only through A + B and β (eq. 17–25): a variant of the
    // ellipse ratio is an equivalent gap with the β whose exact ratio is the variant's
    let law_curv = pert.curvatures_for_ratio(&curv)?;
    let law = params.interaction().pairs();
    let n = c.normal;
    let t = n.any_orthonormal();
    let du = c.delta * TANGENTIAL_FRACTION;
    let dt = 1.0;
    let geometry = PairGeometry { delta: c.delta, normal: n, r_eff: r_eff(pair), curvatures: Some(law_curv), factors: None };
    let kinematics = PairKinematics { v_rel: t * (du / dt), omega_rel: Vec3::ZERO, mass_i: 1.0, mass_j: 1.0, dt };
    let mut state = ContactState::default();
    let f = law.evaluate(&geometry, &kinematics, &mut state);
    Ok(Chain { contact: c, curvatures: curv, kn: f.stiffness.kn, ks: f.stiffness.ks, fn_: f.fn_elastic, ks_from_force: f.fs.norm() / du })
}

/// `R*` of the bounding radii, as the step forms it (it enters only the rolling spring,
/// which this case does not use).
fn r_eff(pair: &Pair) -> f64 {
    let (ri, rj) = (pair.shape_i.bounding_radius(), pair.shape_j.bounding_radius());
    ri * rj / (ri + rj)
}
