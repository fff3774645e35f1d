//! Validation of a [`World`] that did not come from [`World::new`] and
//! [`World::add_particle`] — a deserialised checkpoint — before it is stepped.
//!
//! A fresh world is valid by construction: every setter checks its input. A restored world
//! bypasses the setters, so [`World::validate_restored`] applies the same checks to the
//! restored state (the same kernel functions: [`Params::validate`], each shape's
//! [`ConvexShape::validate`](crate::shape::ConvexShape::validate), positive mass and inertia, finite kinematics) and adds what the
//! step relies on without checking: every per-particle array has one entry per particle, the
//! per-pair history is parallel to the neighbour list (a sphere pair's holding no warm start
//! or certificate, which the step never sets), the list's pairs are sorted and refer
//! to existing particles, and the derived arrays (`radius`, `size`, `is_sphere`) agree with the
//! shapes. A world that passes can be stepped without an out-of-bounds index or a silent
//! loss of particles; one that fails reports the field (its name in the checkpoint), the
//! entry and the valid range.

use core::fmt;

use super::params::Params;
use super::wall::WallControl;
use super::world::World;
use crate::error::{check_positive, Error};
use crate::geom::WarmStart;

/// Largest `| |q| − 1 |` of a restored superellipsoid orientation (and `| |n| − 1 |` of a
/// wall normal). The step keeps `q` unit to
/// round-off (≈ 1e-15 per step, renormalised by the rotation); 1e-9 leaves six orders of
/// magnitude for accumulated round-off and still catches a hand-edited or corrupt quaternion.
pub const RESTORED_UNIT_TOL: f64 = 1e-9;

/// A restored world that is not valid: the checkpoint field (e.g. `mass`, `nl.pairs`,
/// `params`), the entry when the field is an array, and what is wrong with it.
#[derive(Clone, Debug, PartialEq)]
pub struct RestoreError {
    /// The field's name in the serialised world.
    pub field: &'static str,
    /// The offending entry of an array field.
    pub index: Option<usize>,
    /// What is wrong, with the valid range.
    pub error: Error,
}

impl fmt::Display for RestoreError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.index {
            Some(i) => write!(f, "{}[{i}]: {}", self.field, self.error),
            None => write!(f, "{}: {}", self.field, self.error),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for RestoreError {}

fn err(field: &'static str, index: Option<usize>, error: Error) -> RestoreError { RestoreError { field, index, error } }

fn finite3(field: &'static str, i: usize, v: crate::linalg::Vec3) -> Result<(), RestoreError> {
    if v.is_finite() { Ok(()) } else { Err(err(field, Some(i), Error::invalid(field, f64::NAN, "finite components"))) }
}

fn finite(field: &'static str, v: f64) -> Result<(), RestoreError> {
    if v.is_finite() { Ok(()) } else { Err(err(field, None, Error::invalid(field, v, "finite"))) }
}

impl World {
    /// Checks a restored (deserialised) world; see the module documentation. `Ok` means the
    /// world satisfies every invariant that [`World::new`], [`World::add_particle`] and the
    /// step establish, so it can be stepped.
    pub fn validate_restored(&self) -> Result<(), RestoreError> {
        let p: &Params = &self.params;
        p.validate().map_err(|e| err("params", None, e))?;
        if !(self.dt >= 0.0 && self.dt.is_finite()) {
            return Err(err("dt", None, Error::invalid("dt", self.dt, "0 <= dt < inf")));
        }
        if self.steps > 0 && !(self.dt > 0.0) {
            return Err(err("dt", None, Error::invalid("dt", self.dt, "0 < dt < inf once steps > 0")));
        }
        finite("time", self.time)?;
        finite("energy_budget", self.energy_budget)?;
        finite("elastic_energy", self.elastic_energy)?;
        if !(self.wall_kmax >= 0.0 && self.wall_kmax.is_finite()) {
            return Err(err("wall_kmax", None, Error::invalid("wall_kmax", self.wall_kmax, "0 <= wall_kmax < inf")));
        }

        // Per-particle arrays: one entry per particle. The odd one out (against the length most
        // arrays share) is named, so a shortened `pos` is reported as `pos`.
        let n = self.pos.len();
        let lens = [
            ("pos", n),
            ("shape", self.shape.len()),
            ("is_sphere", self.is_sphere.len()),
            ("radius", self.radius.len()),
            ("size", self.size.len()),
            ("mass", self.mass.len()),
            ("inertia", self.inertia.len()),
            ("vel", self.vel.len()),
            ("omega", self.omega.len()),
            ("orient", self.orient.len()),
            ("angmom", self.angmom.len()),
        ];
        let count = |l: usize| lens.iter().filter(|x| x.1 == l).count();
        let common = lens.iter().map(|x| x.1).fold(n, |best, l| if count(l) > count(best) { l } else { best });
        if let Some(&(name, len)) = lens.iter().find(|x| x.1 != common) {
            return Err(err(name, None, Error::invalid("length", len as f64, "the length of the other per-particle arrays")));
        }
        if n > u32::MAX as usize {
            return Err(err("pos", None, Error::invalid("length", n as f64, "at most 2^32 - 1 particles")));
        }

        // Per particle: the checks of `add_particle`, and the derived arrays.
        for i in 0..n {
            check_positive("mass", self.mass[i]).map_err(|e| err("mass", Some(i), e))?;
            for k in 0..3 {
                check_positive("inertia", self.inertia[i][k]).map_err(|e| err("inertia", Some(i), e))?;
            }
            finite3("pos", i, self.pos[i])?;
            finite3("vel", i, self.vel[i])?;
            finite3("omega", i, self.omega[i])?;
            finite3("angmom", i, self.angmom[i])?;
            self.shape[i].validate().map_err(|e| err("shape", Some(i), e))?;
            let (sphere, radius, size) = super::world::shape_arrays(&self.shape[i]);
            if self.is_sphere[i] != sphere {
                return Err(err("is_sphere", Some(i), Error::invalid("is_sphere", f64::from(u8::from(self.is_sphere[i])), "true exactly for a sphere `shape`")));
            }
            if self.radius[i] != radius {
                return Err(err("radius", Some(i), Error::invalid("radius", self.radius[i], "the bounding radius of `shape`")));
            }
            if self.size[i] != size {
                return Err(err("size", Some(i), Error::invalid("size", self.size[i], "the radius or smallest semi-axis of `shape`")));
            }
            let q = self.orient[i];
            let qn = q.norm();
            if !q.is_finite() || (qn - 1.0).abs() > RESTORED_UNIT_TOL {
                return Err(err("orient", Some(i), Error::invalid("orient", qn, "a unit quaternion (|q| = 1 within 1e-9)")));
            }
        }

        // Walls.
        for (k, w) in self.walls.iter().enumerate() {
            let nn = w.plane.normal.norm();
            if !w.plane.normal.is_finite() || !w.plane.offset.is_finite() || (nn - 1.0).abs() > RESTORED_UNIT_TOL {
                return Err(err("walls", Some(k), Error::invalid("plane", nn, "a finite plane with a unit normal")));
            }
            let c = match w.control {
                WallControl::Fixed => 0.0,
                WallControl::Velocity(v) | WallControl::Stress(v) | WallControl::StrainRate(v) => v,
            };
            if !c.is_finite() {
                return Err(err("walls", Some(k), Error::invalid("control", c, "finite velocity, strain rate or stress")));
            }
            if let WallControl::Stress(v) = w.control {
                if v < 0.0 {
                    return Err(err("walls", Some(k), Error::invalid("control", v, "stress target 0 <= sigma < inf (compression positive)")));
                }
            }
            for (name, v) in [("velocity", w.velocity), ("force", w.force), ("stiffness", w.stiffness), ("displacement", w.displacement), ("servo_integral", w.servo_integral)] {
                if !v.is_finite() {
                    return Err(err("walls", Some(k), Error::invalid(name, v, "finite")));
                }
            }
        }
        let (lo, hi) = self.box_extent();
        for a in 0..3 {
            if !(hi[a] > lo[a]) {
                return Err(err("walls", None, Error::invalid("box", hi[a] - lo[a], "finite lo < hi on every axis")));
            }
        }

        // Neighbour list and the per-pair history parallel to it.
        let nl = &self.nl;
        if !(nl.skin >= 0.0 && nl.skin.is_finite()) {
            return Err(err("nl.skin", None, Error::invalid("skin", nl.skin, "0 <= skin < inf")));
        }
        if !nl.ref_pos.is_empty() {
            if nl.ref_pos.len() != n {
                return Err(err("nl.ref_pos", None, Error::invalid("length", nl.ref_pos.len() as f64, "0 or one entry per particle")));
            }
            for (i, r) in nl.ref_pos.iter().enumerate() {
                finite3("nl.ref_pos", i, *r)?;
            }
        }
        let mut prev: Option<[u32; 2]> = None;
        for (k, &[i, j]) in nl.pairs.iter().enumerate() {
            if !(i < j && (j as usize) < n) {
                return Err(err("nl.pairs", Some(k), Error::invalid("pair", j as f64, "i < j < number of particles")));
            }
            if prev.is_some_and(|q| q >= [i, j]) {
                return Err(err("nl.pairs", Some(k), Error::invalid("pair", i as f64, "pairs sorted by (i, j), no duplicates")));
            }
            prev = Some([i, j]);
        }
        if self.hist.len() != nl.pairs.len() {
            return Err(err("hist", None, Error::invalid("length", self.hist.len() as f64, "one entry per listed pair (the length of `nl.pairs`)")));
        }
        for (k, h) in self.hist.iter().enumerate() {
            if !h.law.is_finite() || !h.warm.normal_body_i.is_finite() || !h.warm.previous_body_i.is_finite() {
                return Err(err("hist", Some(k), Error::invalid("hist", f64::NAN, "finite components")));
            }
            if !(h.clear_until >= 0.0 && h.clear_until.is_finite() && h.warm.gap >= 0.0 && h.warm.gap.is_finite()) {
                return Err(err("hist", Some(k), Error::invalid("clear_until", h.clear_until, "finite, >= 0 (with a finite gap >= 0)")));
            }
            // a sphere pair's contact is closed-form: the step never sets its warm start or
            // certificate (and in a world of spheres only writes only its law's part)
            let [i, j] = nl.pairs[k];
            if self.is_sphere[i as usize] && self.is_sphere[j as usize] {
                if h.warm != WarmStart::default() {
                    return Err(err("hist", Some(k), Error::invalid("warm", h.warm.normal_body_i.norm(), "the default (none) for a sphere pair")));
                }
                if h.clear_until != 0.0 {
                    return Err(err("hist", Some(k), Error::invalid("clear_until", h.clear_until, "0 for a sphere pair")));
                }
            }
        }
        if !(self.motion.is_empty() || self.motion.len() == n) {
            return Err(err("motion", None, Error::invalid("length", self.motion.len() as f64, "0 or one entry per particle")));
        }
        if let Some(k) = self.motion.iter().position(|m| !(*m >= 0.0 && m.is_finite())) {
            return Err(err("motion", Some(k), Error::invalid("motion", self.motion[k], "finite, >= 0")));
        }
        // a certificate is a bound on the motion totals: without them it would skip pairs
        if self.motion.is_empty() {
            if let Some(k) = self.hist.iter().position(|h| h.clear_until > 0.0) {
                return Err(err("hist", Some(k), Error::invalid("clear_until", self.hist[k].clear_until, "0 when the checkpoint has no `motion`")));
            }
        }
        if !(self.reuse.is_empty() || self.reuse.len() == nl.pairs.len()) {
            return Err(err("reuse", None, Error::invalid("length", self.reuse.len() as f64, "0, or one entry per listed pair (the length of `nl.pairs`)")));
        }
        for (k, r) in self.reuse.iter().enumerate() {
            let c = &r.curvatures;
            let finite = r.point_i.is_finite() && r.point_j.is_finite() && r.centre_j.is_finite() && r.turn_j.is_finite() && [c.rho1_i, c.rho2_i, c.rho1_j, c.rho2_j, c.omega].iter().all(|x| x.is_finite());
            if !(finite && r.shift >= 0.0 && r.shift.is_finite() && r.turn >= 0.0 && r.turn.is_finite()) {
                return Err(err("reuse", Some(k), Error::invalid("shift", r.shift, "finite, >= 0 (with a finite turn >= 0 and finite points, pose and curvatures)")));
            }
            if !(r.shift > 0.0 || r.holds_nothing()) {
                return Err(err("reuse", Some(k), Error::invalid("shift", r.shift, "> 0, or 0 with every field of the entry 0 (nothing to reuse)")));
            }
        }
        self.wall_state.validate(6 * n).map_err(|(field, index, e)| err(field, index, e))?;
        if self.active > nl.pairs.len() {
            return Err(err("active", None, Error::invalid("active", self.active as f64, "0 <= active <= the length of `nl.pairs`")));
        }
        for (k, c) in self.contacts.iter().enumerate() {
            if !(c.i < c.j && (c.j as usize) < n) {
                return Err(err("contacts", Some(k), Error::invalid("j", c.j as f64, "i < j < number of particles")));
            }
            let ok = c.delta.is_finite() && c.normal.is_finite() && c.point.is_finite() && c.branch.is_finite() && c.fn_.is_finite() && c.fs.is_finite() && c.kn_secant.is_finite() && c.ks.is_finite();
            if !ok {
                return Err(err("contacts", Some(k), Error::invalid("contact", f64::NAN, "finite components")));
            }
        }
        for (k, c) in self.wall_contacts.iter().enumerate() {
            if !((c.particle as usize) < n && c.wall < 6) {
                return Err(err("wall_contacts", Some(k), Error::invalid("particle", c.particle as f64, "particle < number of particles, wall <= 5")));
            }
            let ok = c.delta.is_finite() && c.point.is_finite() && c.fn_.is_finite() && c.fn_elastic.is_finite() && c.fs.is_finite() && c.kn_secant.is_finite() && c.ks.is_finite();
            if !ok {
                return Err(err("wall_contacts", Some(k), Error::invalid("contact", f64::NAN, "finite components")));
            }
        }
        Ok(())
    }
}
