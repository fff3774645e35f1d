//! What SudoDEM's Hertz–Mindlin path does to the normal stiffness of non-spherical contacts:
//! the HM stiffness of a snapshot's contacts recomputed with the principal curvatures taken at
//! the surface points SudoDEM uses, against the curvatures at the contact points.
//!
//! **The point SudoDEM uses** (read from `SudoDEM3D/pkg/dem/Superquadrics_Ig2.cpp`,
//! `Ig2_Superquadrics_Superquadrics_SuperquadricsGeom2::go`, repository SudoDEM/SudoDEM). The
//! contact search parametrises the normal in a frame `G` that takes x̂ onto the centre line
//! `e1 = (xj − xi)/|xj − xi|` (the rotation about x̂ × e1 by the angle between them; a half
//! turn about ẑ when e1 = −x̂): `n = G (cos α cos β, sin α cos β, sin β)`. The HM block then
//! rebuilds the normal from the converged (α, β) with the other spherical convention,
//! `n_w = G (cos α sin β, sin α sin β, cos β)`, and takes the principal curvatures of body i
//! at its surface point with outward normal `n_w` and of body j at the one with outward
//! normal `−n_w`. For a contact near the centre line (α, β ≈ 0) `n_w = G ẑ` is perpendicular
//! to the true normal: the curvatures come from a point a quarter turn away. Spheres (a closed
//! form there) and the linear spring are not affected.
//!
//! We model exactly that: the same δ, the same true normal (the ρI directions are projected
//! onto its tangent plane for the angle ω), HM of `curvdem_kernels::phys` with the accurate
//! ellipse ratio and the shapes' curvature limits, curvatures at `n_w` instead of `n`.

use crate::error::Result;
use crate::snapshot::{ContactState, ParticleState, Snapshot};
use curvdem_kernels::geom::{contact_curvatures, Contact, ContactStatus, Pose};
use curvdem_kernels::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::Shape;
use curvdem_kernels::{Method, Quat, Vec3};

/// Below this `1 + x̂·e1` the centre line is taken as −x̂ (SudoDEM's own switch, `|cos| > 1 − 1e-10`).
pub const CENTRE_LINE_ANTIPARALLEL: f64 = 1e-10;

/// SudoDEM's contact frame `G`: the rotation taking x̂ onto the unit centre line `e1`.
pub fn centre_line_frame(e1: Vec3) -> Quat {
    let c = e1.x.clamp(-1.0, 1.0);
    if c > 1.0 - CENTRE_LINE_ANTIPARALLEL { return Quat::IDENTITY; }
    if c < -1.0 + CENTRE_LINE_ANTIPARALLEL { return Quat::from_axis_angle(Vec3::Z, std::f64::consts::PI); }
    let axis = Vec3::X.cross(e1).try_normalize().unwrap_or(Vec3::Z);
    Quat::from_axis_angle(axis, c.acos())
}

/// The normal SudoDEM's HM block evaluates the curvatures at, for the true unit normal `n`
/// (from i to j) and the unit centre line `e1`: `n_w = G (cos α sin β, sin α sin β, cos β)`
/// with `(cos α cos β, sin α cos β, sin β) = Gᵀ n`.
pub fn sudodem_curvature_normal(n: Vec3, e1: Vec3) -> Vec3 {
    let g = centre_line_frame(e1);
    let m = g.inverse_rotate(n);
    let beta = m.z.clamp(-1.0, 1.0).asin();
    let alpha = m.y.atan2(m.x);
    g.rotate(Vec3::new(alpha.cos() * beta.sin(), alpha.sin() * beta.sin(), beta.cos()))
}

/// The surface point of particle `p` whose outward normal is the world direction `d`.
fn point_with_normal(p: &ParticleState, d: Vec3) -> Vec3 {
    let q = p.orientation;
    p.position + q.rotate(p.shape.support_point(q.inverse_rotate(d)))
}

/// HM normal secant and tangential stiffness of contact `c` between `pi` and `pj` with the
/// curvatures of i at the point with outward normal `ni` and of j at the one with `−ni`.
fn hm_with_curvature_normal(pi: &ParticleState, pj: &ParticleState, c: &ContactState, ni: Vec3, mat: &ElasticMaterial) -> Result<(f64, f64)> {
    let fake = Contact { delta: c.delta, normal: c.normal, point: c.point, point_i: point_with_normal(pi, ni), point_j: point_with_normal(pj, -ni), iterations: 0, status: ContactStatus::Converged };
    let pose = |p: &ParticleState| Pose { position: p.position, orientation: p.orientation };
    let curv = contact_curvatures(&pi.shape, &pose(pi), &pj.shape, &pose(pj), &fake)?.regularised(&pi.shape, &pj.shape);
    let hm = hertz_mindlin_elliptic(&curv, c.delta, mat, mat, Method::Accurate)?;
    Ok((hm.kn_secant, hm.ks))
}

/// One contact recomputed both ways.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Recheck {
    /// Kn stored in the snapshot (the DEM's own), N/m.
    pub kn_stored: f64,
    /// Kn with the curvatures at the contact points (normal ±n), N/m.
    pub kn_contact: f64,
    /// Kn with the curvatures at SudoDEM's points (normal ±n_w), N/m.
    pub kn_sudodem: f64,
    /// ks with the curvatures at the contact points, N/m.
    pub ks_contact: f64,
    /// ks with the curvatures at SudoDEM's points, N/m.
    pub ks_sudodem: f64,
    /// Angle between n and n_w, rad.
    pub angle: f64,
}

/// Recomputes one contact; `None` for sphere–sphere contacts (SudoDEM's closed form is right)
/// and contacts without overlap.
pub fn recheck_contact(pi: &ParticleState, pj: &ParticleState, c: &ContactState, mat: &ElasticMaterial) -> Result<Option<Recheck>> {
    if matches!((pi.shape, pj.shape), (Shape::Sphere(_), Shape::Sphere(_))) || !(c.delta > 0.0) { return Ok(None); }
    let e1 = (pj.position - pi.position).try_normalize().ok_or(curvdem_kernels::Error::coincident_centres())?;
    let nw = sudodem_curvature_normal(c.normal, e1);
    let (kn_contact, ks_contact) = hm_with_curvature_normal(pi, pj, c, c.normal, mat)?;
    let (kn_sudodem, ks_sudodem) = hm_with_curvature_normal(pi, pj, c, nw, mat)?;
    Ok(Some(Recheck { kn_stored: c.kn, kn_contact, kn_sudodem, ks_contact, ks_sudodem, angle: c.normal.dot(nw).clamp(-1.0, 1.0).acos() }))
}

/// Every non-spherical contact of a snapshot recomputed (see [`recheck_contact`]).
pub fn recheck_snapshot(s: &Snapshot, mat: &ElasticMaterial) -> Result<Vec<Recheck>> {
    let mut out = Vec::new();
    for c in &s.contacts {
        if let Some(r) = recheck_contact(&s.particles[c.i], &s.particles[c.j], c, mat)? { out.push(r); }
    }
    Ok(out)
}
