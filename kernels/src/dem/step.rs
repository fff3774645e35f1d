//! One step of [`World`]: for every listed pair and every particle–wall pair, geometry
//! ([`crate::geom`]) → law ([`crate::law`]: stiffness, forces, history) → accumulate; then
//! the integration, the walls' motion, the energy watchdog and the commit. Each stage is one
//! function below; the step writes only scratch buffers until the commit, so a tripped step
//! leaves the last good state in place.

use alloc::boxed::Box;

use crate::error::Error;
use crate::geom::{contact_sphere_plane, contact_sphere_sphere, Contact, CurvatureFrame, Pose};
use crate::law::{contact_force, local_damping_vec, rolling_energy, rolling_epsd2_update, rolling_stiffness, ContactHistory, ContactStiffness, NormalDamping, Tangential, WallPairLaw};
use crate::linalg::{Quat, Vec3};
use crate::math;
use crate::phys::hertz_mindlin_elliptic::ContactCurvatures;
use crate::shape::Shape;

use super::timestep::timestep_mass;
use super::wall::{self, box_extent, wall_area, Wall, WallControl};
use super::error::{FailedPair, Other, StepError, Trip};
use super::records::{separation_certificate, ContactRecord, PairState, WallContactRecord};
use super::world::World;

/// What the contact stages sum over the step.
#[derive(Default)]
struct ContactSums {
    /// Elastic energy stored in the contacts, J.
    elastic_energy: f64,
    /// Active particle–particle contacts.
    active: usize,
    /// Largest tangent stiffness of the Hertz–Mindlin wall contacts, N/m.
    wall_kmax: f64,
    /// The wall law has friction: the particle–wall histories are kept.
    wall_histories: bool,
    /// Rolling resistance acts at the (Hertz–Mindlin) walls: their rolling torques are kept.
    wall_rolling: bool,
}

impl World {
    pub(super) fn step_once(&mut self) -> Result<(), StepError> {
        self.refresh_neighbour_list();
        self.prepare_step();
        // per-contact time-step check: `k h² > m'` trips (never, when the step was forced)
        let h2 = if self.dt_forced { 0.0 } else { self.dt * self.dt };
        let mut sums = ContactSums::default();
        self.particle_contacts(h2, &mut sums)?;
        let mut walls = self.walls;
        self.wall_contacts_into(&mut walls, h2, &mut sums)?;
        let (kinetic, mut work) = self.integrate()?;
        work += self.move_walls(&mut walls)?;
        let budget = self.energy_watchdog(kinetic, sums.elastic_energy, work)?;
        self.commit(walls, sums, budget);
        Ok(())
    }

    /// 1. Rebuilds the Verlet list when a particle moved more than half the skin.
    fn refresh_neighbour_list(&mut self) {
        if self.nl.ref_pos.is_empty() && !self.pos.is_empty() {
            let rmax = self.radius.iter().cloned().fold(0.0, f64::max);
            self.nl.skin = self.params.skin_fraction * rmax;
        }
        if self.nl.needs_rebuild(&self.pos) {
            self.nl.build(&self.pos, &self.radius, &mut self.hist, &mut self.scratch.hist_swap);
        }
    }

    /// Sizes the scratch buffers: forces start from gravity, pair states and records empty.
    fn prepare_step(&mut self) {
        let n = self.len();
        let World { params, mass, inertia, radius, motion, nl, scratch: s, .. } = self;
        if motion.len() != n {
            motion.resize(n, 0.0);
        }
        if s.dt_mass.len() != n {
            s.dt_mass.clear();
            s.dt_mass.extend((0..n).map(|i| timestep_mass(mass[i], inertia[i], radius[i])));
        }
        s.force.clear();
        s.force.extend(mass.iter().map(|&m| params.gravity * m));
        s.torque.clear();
        s.torque.resize(n, Vec3::ZERO);
        s.hist.clear();
        s.hist.resize(nl.pairs.len(), PairState::default());
        s.contacts.clear();
    }

    /// 2. Particle–particle contacts, in pair order: geometry → law → forces and torques.
    fn particle_contacts(&mut self, h2: f64, sums: &mut ContactSums) -> Result<(), StepError> {
        let h = self.dt;
        let step = self.steps;
        let World { params: p, pos, vel, omega, orient, shape, is_sphere, radius, size, mass, motion, nl, hist, scratch: s, .. } = self;
        let law = p.model.prepare();
        let rolling = p.rolling.coefficient();
        let dt_mass = &s.dt_mass[..];
        for (k, pr) in nl.pairs.iter().enumerate() {
            let (i, j) = (pr[0] as usize, pr[1] as usize);
            let (ri, rj) = (radius[i], radius[j]);
            let mut ps = hist[k];
            let other = Some(Other::Particle { j: j as u32, pair: k as u32 });
            let (c, stiffness) = if is_sphere[i] && is_sphere[j] {
                let c = match contact_sphere_sphere(pos[i], ri, pos[j], rj) {
                    Ok(Some(c)) => c,
                    Ok(None) => continue,
                    Err(error) => return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: None }),
                };
                let stiffness = law.spheres(ri * rj / (ri + rj), c.delta);
                (c, stiffness)
            } else {
                // bounding spheres apart: no contact (skips the dispatcher's support-function
                // broad phase, which costs powf calls)
                let rs = ri + rj;
                if (pos[j] - pos[i]).norm2() >= rs * rs {
                    s.hist[k] = PairState { hist: ContactHistory::default(), rolling: Vec3::ZERO, ..ps };
                    continue;
                }
                // apart at the last solve by more than both have moved since: still apart
                let moved = motion[i] + motion[j];
                if ps.clear_until > moved {
                    s.hist[k] = PairState { hist: ContactHistory::default(), rolling: Vec3::ZERO, ..ps };
                    continue;
                }
                ps.warm.gap = 0.0;
                let pi = Pose { position: pos[i], orientation: orient[i] };
                let pj = Pose { position: pos[j], orientation: orient[j] };
                let warm_before = ps.warm;
                let c = match crate::geom::contact(&shape[i], &pi, &shape[j], &pj, &mut ps.warm) {
                    Ok(Some(c)) => c,
                    Ok(None) => {
                        let clear_until = separation_certificate(ps.warm.gap, moved);
                        s.hist[k] = PairState { hist: ContactHistory::default(), rolling: Vec3::ZERO, warm: ps.warm, clear_until };
                        continue;
                    }
                    Err(error) => {
                        let pair = FailedPair { shape_i: shape[i], pose_i: pi, shape_j: shape[j], pose_j: pj, warm: warm_before };
                        return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: Some(Box::new(pair)) });
                    }
                };
                let stiffness = if law.needs_curvatures() {
                    let curv = pair_curvatures(&shape[i], &pi, &shape[j], &pj, &c).map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?;
                    law.curved(&curv, c.delta)
                } else {
                    law.curved(&ContactCurvatures::default(), c.delta)
                };
                (c, stiffness)
            };
            check_overlap(c.delta, size[i].min(size[j]), p.max_overlap_fraction).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
            check_time_step(&stiffness, h2, dt_mass[i].min(dt_mass[j])).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
            let nrm = c.normal;
            let ai = c.point - pos[i];
            let aj = c.point - pos[j];
            let vrel = (vel[j] + omega[j].cross(aj)) - (vel[i] + omega[i].cross(ai));
            let vn = nrm.dot(vrel);
            let vt = vrel - nrm * vn;
            let damping = NormalDamping { beta: p.normal_damping, m_eff: || mass[i] * mass[j] / (mass[i] + mass[j]) };
            let tangential = Tangential { rule: p.history, friction: p.friction, history: &mut ps.hist };
            let cf = contact_force(&stiffness, c.delta, nrm, vn, vt * h, damping, Some(tangential));
            let f = nrm * cf.fn_total + cf.fs;
            s.force[j] += f;
            s.force[i] -= f;
            s.torque[j] += aj.cross(f);
            s.torque[i] -= ai.cross(f);
            if let Some(mu_r) = rolling {
                // R* of the bounding radii (the radii of spheres)
                let r_eff = ri * rj / (ri + rj);
                let kr = rolling_stiffness(stiffness.ks, r_eff);
                let m = rolling_epsd2_update(&mut ps.rolling, nrm, omega[j] - omega[i], h, kr, mu_r * r_eff * cf.fn_elastic);
                s.torque[j] += m;
                s.torque[i] -= m;
                sums.elastic_energy += rolling_energy(m, kr);
            } else {
                ps.rolling = Vec3::ZERO;
            }
            sums.elastic_energy += law.normal_energy(cf.fn_elastic, c.delta);
            if stiffness.ks > 0.0 {
                sums.elastic_energy += 0.5 * cf.fs.norm2() / stiffness.ks;
            }
            let sliding = ps.hist.sliding;
            ps.clear_until = 0.0;
            s.hist[k] = ps;
            sums.active += 1;
            if p.record_contacts {
                s.contacts.push(ContactRecord { i: i as u32, j: j as u32, delta: c.delta, normal: nrm, point: c.point, branch: pos[j] - pos[i], fn_: cf.fn_elastic, fs: cf.fs, kn_secant: stiffness.kn_secant, ks: stiffness.ks, sliding });
            }
        }
        Ok(())
    }

    /// Particle–wall contacts, in (particle, wall) order, into the walls of the next state
    /// (`walls`: their force, stiffness and contact count).
    fn wall_contacts_into(&mut self, walls: &mut [Wall; 6], h2: f64, sums: &mut ContactSums) -> Result<(), StepError> {
        let n = self.len();
        let h = self.dt;
        let step = self.steps;
        let World { params: p, pos, vel, omega, orient, shape, is_sphere, radius, size, mass, wall_hist, wall_rolling, scratch: s, .. } = self;
        for w in walls.iter_mut() {
            w.force = 0.0;
            w.stiffness = 0.0;
            w.contacts = 0;
        }
        let law = p.wall.prepare(&p.model);
        let friction = law.friction();
        let frictional = friction > 0.0;
        sums.wall_histories = frictional;
        if frictional {
            s.wall_hist.clear();
            s.wall_hist.extend_from_slice(wall_hist);
            s.wall_hist.resize(6 * n, ContactHistory::default());
        }
        // the linear wall has no tangential stiffness, hence no rolling stiffness
        let rolling = p.rolling.coefficient().filter(|_| matches!(law, WallPairLaw::HertzMindlin { .. }));
        sums.wall_rolling = rolling.is_some();
        if rolling.is_some() {
            s.wall_rolling.clear();
            s.wall_rolling.extend_from_slice(wall_rolling);
            s.wall_rolling.resize(6 * n, Vec3::ZERO);
        }
        s.wall_contacts.clear();
        let beta = p.wall_normal_damping.unwrap_or(p.normal_damping);
        let dt_mass = &s.dt_mass[..];
        for i in 0..n {
            for (wk, w) in walls.iter_mut().enumerate() {
                let other = Some(Other::Wall(wk as u8));
                let pose = Pose { position: pos[i], orientation: orient[i] };
                let c = if is_sphere[i] {
                    contact_sphere_plane(pos[i], radius[i], &w.plane)
                } else if w.plane.normal.dot(pos[i]) - w.plane.offset >= radius[i] {
                    // bounding sphere clear of the wall
                    None
                } else {
                    crate::geom::contact_plane(&shape[i], &pose, &w.plane).map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?
                };
                let Some(c) = c else {
                    if frictional {
                        s.wall_hist[6 * i + wk] = ContactHistory::default();
                    }
                    if rolling.is_some() {
                        s.wall_rolling[6 * i + wk] = Vec3::ZERO;
                    }
                    continue;
                };
                check_overlap(c.delta, size[i], p.max_overlap_fraction).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
                let stiffness = match law {
                    WallPairLaw::LinearSpring { .. } => law.sphere(radius[i], c.delta),
                    WallPairLaw::HertzMindlin { .. } if is_sphere[i] => law.sphere(radius[i], c.delta),
                    WallPairLaw::HertzMindlin { .. } => {
                        let fr = wall_curvature(&shape[i], &pose, c.point_i).map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?;
                        law.curved(fr.rho1, fr.rho2, c.delta)
                    }
                };
                let nrm = w.plane.normal;
                // the linear wall's force acts midway through the overlap, the Hertz–Mindlin
                // wall's at the contact point on the plane; `vn`: the particle's normal
                // velocity relative to the wall (positive away from it)
                let (arm, vn, vt) = match law {
                    WallPairLaw::LinearSpring { .. } => {
                        let arm = c.point - pos[i];
                        let vp = vel[i] + omega[i].cross(arm);
                        (arm, -(w.velocity - vp.dot(nrm)), Vec3::ZERO)
                    }
                    WallPairLaw::HertzMindlin { .. } => {
                        let arm = c.point_j - pos[i];
                        let vrel = vel[i] + omega[i].cross(arm) - nrm * w.velocity;
                        let vn = nrm.dot(vrel);
                        (arm, vn, vrel - nrm * vn)
                    }
                };
                let damping = NormalDamping { beta, m_eff: || mass[i] };
                let tangential = if frictional { Some(Tangential { rule: p.history, friction, history: &mut s.wall_hist[6 * i + wk] }) } else { None };
                let cf = contact_force(&stiffness, c.delta, nrm, vn, vt * h, damping, tangential);
                let sliding = frictional && s.wall_hist[6 * i + wk].sliding;
                let f = if frictional { nrm * cf.fn_total + cf.fs } else { nrm * cf.fn_total };
                s.force[i] += f;
                if !is_sphere[i] || matches!(law, WallPairLaw::HertzMindlin { .. }) {
                    s.torque[i] += arm.cross(f);
                }
                if let Some(mu_r) = rolling {
                    // the wall is body i (normal from the wall to the particle) and does not
                    // rotate; R* = the particle's (bounding) radius
                    let r_eff = radius[i];
                    let kr = rolling_stiffness(stiffness.ks, r_eff);
                    let m = rolling_epsd2_update(&mut s.wall_rolling[6 * i + wk], nrm, omega[i], h, kr, mu_r * r_eff * cf.fn_elastic);
                    s.torque[i] += m;
                    sums.elastic_energy += rolling_energy(m, kr);
                }
                w.force += cf.fn_total;
                w.stiffness += stiffness.kn;
                w.contacts += 1;
                if frictional && stiffness.ks > 0.0 {
                    sums.elastic_energy += 0.5 * cf.fs.norm2() / stiffness.ks;
                }
                sums.elastic_energy += law.normal_energy(&stiffness, cf.fn_elastic, c.delta);
                if let WallPairLaw::HertzMindlin { .. } = law {
                    sums.wall_kmax = sums.wall_kmax.max(stiffness.max_tangent());
                }
                check_time_step(&stiffness, h2, dt_mass[i]).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
                if p.record_contacts {
                    let point = if let WallPairLaw::HertzMindlin { .. } = law { c.point_j } else { c.point };
                    s.wall_contacts.push(WallContactRecord { particle: i as u32, wall: wk as u8, delta: c.delta, point, fn_: cf.fn_total, fn_elastic: cf.fn_elastic, fs: cf.fs, kn_secant: stiffness.kn_secant, ks: stiffness.ks, sliding });
                }
            }
        }
        Ok(())
    }

    /// 4. Cundall local damping, then leapfrog into the scratch state (slices of equal, known
    /// length: no bounds checks in the loop). Returns the new kinetic energy and the work of
    /// gravity, J.
    fn integrate(&mut self) -> Result<(f64, f64), StepError> {
        let n = self.len();
        let h = self.dt;
        let step = self.steps;
        let World { params: p, pos, vel, omega, orient, angmom, is_sphere, radius, mass, inertia, motion, scratch: s, .. } = self;
        s.pos.resize(n, Vec3::ZERO);
        s.vel.resize(n, Vec3::ZERO);
        s.omega.resize(n, Vec3::ZERO);
        s.orient.resize(n, Quat::IDENTITY);
        s.angmom.resize(n, Vec3::ZERO);
        s.motion.resize(n, 0.0);
        let alpha = p.local_damping;
        let mut ke = 0.0;
        let mut work = 0.0;
        let (pos, vel, omega, orient, angmom) = (&pos[..n], &vel[..n], &omega[..n], &orient[..n], &angmom[..n]);
        let (mass, inertia, is_sphere, force, torque) = (&mass[..n], &inertia[..n], &is_sphere[..n], &s.force[..n], &s.torque[..n]);
        let (xo, vo, wo, qo, lo) = (&mut s.pos[..n], &mut s.vel[..n], &mut s.omega[..n], &mut s.orient[..n], &mut s.angmom[..n]);
        let (motion, mo, radius) = (&motion[..n], &mut s.motion[..n], &radius[..n]);
        let mut all_finite = true;
        for i in 0..n {
            let m = mass[i];
            let f = local_damping_vec(force[i], vel[i], alpha);
            let v = vel[i] + f * (h / m);
            let x = pos[i] + v * h;
            let t = local_damping_vec(torque[i], omega[i], alpha);
            let erot = if is_sphere[i] {
                let ii = inertia[i].x;
                let w = omega[i] + t * (h / ii);
                wo[i] = w;
                qo[i] = orient[i];
                lo[i] = angmom[i];
                0.5 * ii * w.norm2()
            } else {
                let l = angmom[i] + t * h;
                let (q, w) = super::rotation::dlm_step(orient[i], l, inertia[i], h);
                wo[i] = w;
                qo[i] = q;
                lo[i] = l;
                all_finite &= q.is_finite();
                super::rotation::rotational_energy(q, l, inertia[i])
            };
            // displacement bound of the particle's points (see `separation_certificate`)
            let turn = if is_sphere[i] { 0.0 } else { 2.0 * radius[i] * quat_distance(orient[i], qo[i]) };
            mo[i] = motion[i] + ((x - pos[i]).norm() + turn);
            all_finite &= x.is_finite() & v.is_finite() & wo[i].is_finite();
            ke += 0.5 * m * v.norm2() + erot;
            xo[i] = x;
            vo[i] = v;
        }
        if !all_finite {
            let i = (0..n).find(|&i| !(xo[i].is_finite() && vo[i].is_finite() && wo[i].is_finite() && qo[i].is_finite())).unwrap_or(0);
            return Err(StepError::Watchdog { step, trip: Trip::NonFinite("position, velocity or rotation"), particle: i as u32, other: None });
        }
        if p.gravity != Vec3::ZERO {
            for i in 0..n {
                work += mass[i] * p.gravity.dot(xo[i] - pos[i]);
            }
        }
        Ok((ke, work))
    }

    /// 5. Moves the walls of the next state by their controls (velocity, strain rate or the
    /// stress servo on this step's wall forces); returns the work of the last displacement, J.
    fn move_walls(&self, next: &mut [Wall; 6]) -> Result<f64, StepError> {
        let h = self.dt;
        let walls = &self.walls;
        let mut work = 0.0;
        let (box_lo, box_hi) = box_extent(walls);
        for (k, w) in next.iter_mut().enumerate() {
            let v = match w.control {
                WallControl::Fixed => 0.0,
                WallControl::Velocity(v) => v,
                WallControl::Stress(target) => {
                    let area = wall_area(walls, k);
                    wall::servo_velocity(&self.params.servo, target, w.force / area, area, w.stiffness, h, &mut w.servo_integral)
                }
                WallControl::StrainRate(rate) => {
                    let a = wall::wall_axis(k);
                    wall::strain_rate_velocity(rate, box_hi[a] - box_lo[a])
                }
            };
            // work of the previous step's displacement, by the trapezoid rule on the force
            work += 0.5 * (walls[k].force + w.force) * walls[k].velocity * h;
            w.velocity = v;
            w.plane.offset += v * h;
            w.displacement += v * h;
        }
        if !next.iter().all(|w| w.plane.offset.is_finite()) {
            return Err(StepError::Watchdog { step: self.steps, trip: Trip::NonFinite("wall position"), particle: 0, other: None });
        }
        Ok(work)
    }

    /// The energy watchdog: kinetic + elastic energy against the budget (initial energy plus
    /// the positive work of walls and gravity). Returns the new budget.
    fn energy_watchdog(&self, kinetic: f64, elastic: f64, work: f64) -> Result<f64, StepError> {
        let mut budget = self.energy_budget;
        if self.budget_stale {
            budget = self.kinetic_energy() + elastic;
        }
        budget += work.max(0.0);
        let energy = kinetic + elastic;
        if energy > self.params.energy_blowup_factor * budget && energy > 0.0 {
            let s = &self.scratch;
            let ek = |i: usize| 0.5 * self.mass[i] * s.vel[i].norm2();
            let worst = (0..self.len()).max_by(|&a, &b| ek(a).total_cmp(&ek(b))).unwrap_or(0);
            return Err(StepError::Watchdog { step: self.steps, trip: Trip::EnergyBlowUp { energy, budget }, particle: worst as u32, other: None });
        }
        Ok(budget)
    }

    /// Makes the scratch state the world's.
    fn commit(&mut self, walls: [Wall; 6], sums: ContactSums, budget: f64) {
        let s = &mut self.scratch;
        core::mem::swap(&mut self.pos, &mut s.pos);
        core::mem::swap(&mut self.vel, &mut s.vel);
        core::mem::swap(&mut self.omega, &mut s.omega);
        core::mem::swap(&mut self.orient, &mut s.orient);
        core::mem::swap(&mut self.angmom, &mut s.angmom);
        core::mem::swap(&mut self.motion, &mut s.motion);
        core::mem::swap(&mut self.hist, &mut s.hist);
        if sums.wall_histories {
            core::mem::swap(&mut self.wall_hist, &mut s.wall_hist);
        } else {
            self.wall_hist.clear();
        }
        if sums.wall_rolling {
            core::mem::swap(&mut self.wall_rolling, &mut s.wall_rolling);
        } else {
            self.wall_rolling.clear();
        }
        self.walls = walls;
        if self.params.record_contacts {
            core::mem::swap(&mut self.contacts, &mut s.contacts);
            core::mem::swap(&mut self.wall_contacts, &mut s.wall_contacts);
        } else {
            self.contacts.clear();
            self.wall_contacts.clear();
        }
        self.wall_kmax = sums.wall_kmax;
        self.energy_budget = budget;
        self.budget_stale = false;
        self.elastic_energy = sums.elastic_energy;
        self.active = sums.active;
        self.steps += 1;
        self.time += self.dt;
    }
}

/// The overlap watchdog: `delta` above `max_fraction` of the smaller particle `size` trips.
#[inline(always)]
fn check_overlap(delta: f64, size: f64, max_fraction: f64) -> Result<(), Trip> {
    let fraction = delta / size;
    if fraction > max_fraction { Err(Trip::Overlap { delta, fraction }) } else { Ok(()) }
}

/// The per-contact time-step check: a contact stiffer than `m'/h²` (`h2 = h²`, 0 when the
/// step was forced) trips.
#[inline(always)]
fn check_time_step(k: &ContactStiffness, h2: f64, dt_mass: f64) -> Result<(), Trip> {
    let kc = k.max_tangent();
    if kc * h2 > dt_mass { Err(Trip::TimeStep { stiffness: kc, critical: math::sqrt(dt_mass / kc) }) } else { Ok(()) }
}

/// Principal curvatures of a curved pair at its contact points, with each shape's curvature
/// bounds applied (tips and flat faces, see `CURVATURE_CEILING_FACTOR`).
#[inline]
fn pair_curvatures(shape_i: &Shape, pose_i: &Pose, shape_j: &Shape, pose_j: &Pose, c: &Contact) -> Result<ContactCurvatures, Error> {
    Ok(crate::geom::contact_curvatures(shape_i, pose_i, shape_j, pose_j, c)?.regularised(shape_i, shape_j))
}

/// Principal curvatures of a curved body at its deepest point `p` against a wall, bounded by
/// the shape's curvature limits.
#[inline]
fn wall_curvature(shape: &Shape, pose: &Pose, p: Vec3) -> Result<CurvatureFrame, Error> {
    Ok(shape.curvature_limits().apply(crate::geom::curvature_frame(shape, pose, p)?))
}

/// `|q' − q|` for the sign of `q'` with `q·q' ≥ 0` (both unit): `2 sin(θ/4)` for the rotation
/// angle θ between them.
#[inline]
fn quat_distance(a: Quat, b: Quat) -> f64 {
    let d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    let s = if d < 0.0 { -1.0 } else { 1.0 };
    let (w, x, y, z) = (b.w * s - a.w, b.x * s - a.x, b.y * s - a.y, b.z * s - a.z);
    math::sqrt(w * w + x * x + y * y + z * z)
}
