//! One step of [`World`]: for every listed pair and every particle–wall pair, geometry
//! ([`crate::geom`]) → law ([`crate::law::Interaction`], prepared once per step: stiffness,
//! force, moment, energy, the contact's state) → accumulate; then
//! the integration, the walls' motion, the energy watchdog and the commit. Each stage is one
//! function below; the step writes only scratch buffers until the commit, so a tripped step
//! leaves the last good state in place.
//!
//! The stages but the two small ones (the walls' motion, the watchdog) are out of line
//! (`#[inline(never)]`, one call each per step), so that a profile names each:
//! `valgrind --tool=callgrind --toggle-collect='*World*integrate*'` etc.

use alloc::boxed::Box;
use alloc::vec::Vec;

use crate::error::Error;
use crate::geom::{contact_sphere_plane, contact_sphere_sphere, Contact, ContactStatus, CurvatureFrame, Plane, Pose, PreparedSuperellipsoid};
use crate::law::{local_damping_vec, ContactState, ContactStiffness, PairGeometry, PairKinematics, WallGeometry, WallKinematics};
use crate::linalg::{Quat, Vec3};
use crate::math;
use crate::phys::hertz_mindlin_elliptic::ContactCurvatures;
use crate::shape::{CurvatureRegularisation, Shape};

use super::timestep::timestep_mass;
use super::wall::{self, box_extent, wall_area, Wall, WallControl};
use super::error::{FailedPair, Other, StepError, Trip};
use super::records::{reuse_rates, separation_certificate, ContactRecord, ContactReuse, PairState, WallContactRecord};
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
    /// Contacts of non-spherical pairs (the dispatcher's path), their solver iterations (0 for
    /// closed forms), and those of them the common-normal fallback produced.
    solves: u64,
    iterations: u64,
    fallbacks: u64,
    /// Contacts of non-spherical pairs taken from the pair's last solve (kinematic reuse).
    reused: u64,
}

impl World {
    /// One step; returns the contact solver's counts of the step (solves that found a
    /// contact, their iterations, fallbacks, contacts reused without a solve). `record`:
    /// write the contact records (else the world's are emptied at the commit).
    pub(super) fn step_once(&mut self, record: bool) -> Result<[u64; 4], StepError> {
        self.refresh_neighbour_list();
        self.prepare_step();
        // per-contact time-step check: `k h² > m'` trips (never, when the step was forced)
        let h2 = if self.dt_forced { 0.0 } else { self.dt * self.dt };
        let mut sums = ContactSums::default();
        // a world of spheres only takes the loop without the other shapes' path (the same
        // operations on every pair)
        if self.is_sphere.iter().all(|&b| b) {
            self.particle_contacts::<true>(h2, record, &mut sums)?;
        } else {
            self.particle_contacts::<false>(h2, record, &mut sums)?;
        }
        let mut walls = self.walls;
        self.wall_contacts_into(&mut walls, h2, record, &mut sums)?;
        let (kinetic, mut work) = self.integrate()?;
        work += self.move_walls(&mut walls)?;
        let budget = self.energy_watchdog(kinetic, sums.elastic_energy, work)?;
        let counts = [sums.solves, sums.iterations, sums.fallbacks, sums.reused];
        self.commit(walls, sums, budget, record);
        Ok(counts)
    }

    /// 1. Rebuilds the Verlet list when a particle moved more than half the skin.
    #[inline(never)]
    fn refresh_neighbour_list(&mut self) {
        if self.nl.ref_pos.is_empty() && !self.pos.is_empty() {
            let rmax = self.radius.iter().cloned().fold(0.0, f64::max);
            self.nl.skin = self.params.skin_fraction * rmax;
        }
        if self.nl.needs_rebuild(&self.pos) {
            self.nl.build(&self.pos, &self.radius, &mut self.hist, &mut self.scratch.hist_swap);
            // the reusable contacts are not carried to the new list: every contact is solved
            // on the step after a rebuild
            self.reuse.clear();
        }
    }

    /// Sizes the scratch buffers: forces start from gravity, records empty. The next pair
    /// states are sized to the list and not filled: the pair loop writes every pair's entry
    /// (a fill per step wrote each twice). The kept contacts stay in one buffer (at the
    /// list's length with reuse on, else empty); the loop records its changes to them.
    #[inline(never)]
    fn prepare_step(&mut self) {
        let n = self.len();
        let World { params, mass, inertia, radius, motion, nl, reuse, scratch: s, .. } = self;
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
        s.hist.resize(nl.pairs.len(), PairState::default());
        s.contacts.clear();
        // the reusable contacts (none kept when reuse is off) and the step's changes to them
        if params.solver.reuse_angle > 0.0 {
            if reuse.len() != nl.pairs.len() {
                reuse.clear();
                reuse.resize(nl.pairs.len(), ContactReuse::default());
            }
        } else {
            reuse.clear();
        }
        s.reuse_changes.clear();
    }

    /// 2. Particle–particle contacts, in pair order: geometry → law → forces and torques.
    /// `ALL_SPHERES`: every particle is a sphere (the caller's test), so that every pair takes
    /// the sphere path and the compiled loop holds no other.
    #[inline(never)]
    fn particle_contacts<const ALL_SPHERES: bool>(&mut self, h2: f64, record: bool, sums: &mut ContactSums) -> Result<(), StepError> {
        let h = self.dt;
        let step = self.steps;
        let World { params: p, pos, vel, omega, orient, shape, is_sphere, radius, size, mass, motion, nl, hist, reuse, scratch: s, .. } = self;
        let law = p.interaction().pairs();
        let reuse_angle = p.solver.reuse_angle;
        // each superellipsoid's rotation matrix and shape constants once per step for all its
        // pairs (`None`: a sphere, another shape, or a shape or pose that fails validation,
        // whose pairs take the dispatcher's path and its error)
        s.prepared.clear();
        // (none at all when every particle is a sphere: no pair reaches the dispatcher's path)
        if !ALL_SPHERES {
            // the shapes' constants once: shapes never change, a particle added resizes
            if s.prepared_shapes.len() != pos.len() {
                s.prepared_shapes.clear();
                s.prepared_shapes.extend((0..pos.len()).map(|i| if is_sphere[i] { None } else { PreparedSuperellipsoid::of_shape(&shape[i]) }));
            }
            s.prepared.extend(s.prepared_shapes.iter().zip(pos.iter().zip(orient.iter())).map(|(b, (&position, &orientation))| b.as_ref().and_then(|b| b.at(&Pose { position, orientation }))));
        }
        let n = pos.len();
        // every per-particle slice at the particle count, the pair lists at the pair count: one
        // index test per pair below lets the compiler drop the bounds checks of the loop
        let (prepared, dt_mass) = (&s.prepared[..], &s.dt_mass[..n]);
        let (vel, omega, orient, shape, is_sphere, radius, size, mass, motion) = (&vel[..n], &omega[..n], &orient[..n], &shape[..n], &is_sphere[..n], &radius[..n], &size[..n], &mass[..n], &motion[..n]);
        let (force, torque) = (&mut s.force[..n], &mut s.torque[..n]);
        let np = nl.pairs.len();
        let (hist, next) = (&hist[..np], &mut s.hist[..np]);
        // the reusable contacts, at the pair count when reuse is on (`prepare_step`), else
        // empty; the step records its changes to them, applied at the commit
        let (reuse, reuse_next) = (&reuse[..], &mut s.reuse_changes);
        'pairs: for (k, pr) in nl.pairs.iter().enumerate() {
            let (i, j) = (pr[0] as usize, pr[1] as usize);
            if i >= n || j >= n {
                // the list is built from these positions: never taken
                return Err(StepError::Kernel { step, particle: i as u32, other: None, error: Error::invalid("pair", j as f64, "particle indices below the particle count"), pair: None });
            }
            let (ri, rj) = (radius[i], radius[j]);
            let other = Some(Other::Particle { j: j as u32, pair: k as u32 });
            let both_spheres = ALL_SPHERES || (is_sphere[i] && is_sphere[j]);
            if both_spheres {
                // sphere pair apart (`contact_sphere_sphere`'s test; a non-finite centre goes on to its
                // error):
                // nothing read from the pair's state, nothing written (it starts at the default)
                let d2 = (pos[j] - pos[i]).norm2();
                let rs = ri + rj;
                if d2 >= rs * rs && (d2 + rs).is_finite() {
                    set_sphere_pair::<ALL_SPHERES>(&mut next[k], ContactState::default());
                    forget(reuse, reuse_next, k);
                    continue;
                }
            }
            // the sphere path reads and writes only the laws' part of the state
            let mut ps = if both_spheres { PairState { law: hist[k].law, ..PairState::default() } } else { hist[k] };
            let (c, curvatures, factors) = if both_spheres {
                let c = match contact_sphere_sphere(pos[i], ri, pos[j], rj) {
                    Ok(Some(c)) => c,
                    Ok(None) => {
                        set_sphere_pair::<ALL_SPHERES>(&mut next[k], ContactState::default());
                        forget(reuse, reuse_next, k);
                        continue;
                    }
                    Err(error) => return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: None }),
                };
                (c, None, None)
            } else {
                'found: {
                    // bounding spheres apart: no contact (skips the dispatcher's support-function
                    // broad phase, which costs powf calls)
                    let rs = ri + rj;
                    if (pos[j] - pos[i]).norm2() >= rs * rs {
                        next[k] = PairState { law: ContactState::default(), ..ps };
                        forget(reuse, reuse_next, k);
                        continue 'pairs;
                    }
                    // apart at the last solve by more than both have moved since: still apart
                    let moved = motion[i] + motion[j];
                    if ps.clear_until > moved {
                        next[k] = PairState { law: ContactState::default(), ..ps };
                        forget(reuse, reuse_next, k);
                        continue 'pairs;
                    }
                    let bodies = (prepared.get(i).and_then(Option::as_ref), prepared.get(j).and_then(Option::as_ref));
                    // the last solve's contact while its normal is within the reuse angle
                    if let (Some(r), (Some(a), Some(b))) = (reuse.get(k), bodies) {
                        if r.shift > 0.0 {
                            let (centre_j, turn_j) = relative_pose(a, b);
                            if r.holds(centre_j, turn_j, ps.warm.normal_body_i) {
                                if let Some(c) = reused_contact(a, b, ps.warm.normal_body_i, r) {
                                    // the law's factors at the kept curvatures: cached, or
                                    // computed once after a restore
                                    let factors = r.factors.or_else(|| law.elliptic_factors(&r.curvatures));
                                    if r.factors.is_none() && factors.is_some() {
                                        reuse_next.push((k as u32, ContactReuse { factors, ..*r }));
                                    }
                                    sums.reused += 1;
                                    break 'found (c, Some(r.curvatures), factors);
                                }
                            }
                        }
                    }
                    ps.warm.gap = 0.0;
                    // (the poses are built where they are read: the unprepared routes and the
                    // error report)
                    let pose = |b: usize| Pose { position: pos[b], orientation: orient[b] };
                    let warm_before = ps.warm;
                    // reuse needs the curvatures for its budget (see `reuse_rates`)
                    let curved = law.needs_curvatures() || reuse_angle > 0.0;
                    let found = match bodies {
                        (Some(a), Some(b)) if curved => crate::geom::contact_and_curvatures_prepared(a, b, &mut ps.warm, &p.solver),
                        (Some(a), Some(b)) => crate::geom::contact_prepared(a, b, &mut ps.warm, &p.solver).map(|c| c.map(|c| (c, ContactCurvatures::default()))),
                        _ if curved => crate::geom::contact_and_curvatures_with(&shape[i], &pose(i), &shape[j], &pose(j), &mut ps.warm, &p.solver),
                        _ => crate::geom::contact_with(&shape[i], &pose(i), &shape[j], &pose(j), &mut ps.warm, &p.solver).map(|c| c.map(|c| (c, ContactCurvatures::default()))),
                    };
                    let (c, curv) = match found {
                        Ok(Some(c)) => c,
                        Ok(None) => {
                            let clear_until = separation_certificate(ps.warm.gap, moved);
                            next[k] = PairState { law: ContactState::default(), warm: ps.warm, clear_until };
                            forget(reuse, reuse_next, k);
                            continue 'pairs;
                        }
                        Err(error) => {
                            let pair = FailedPair { shape_i: shape[i], pose_i: pose(i), shape_j: shape[j], pose_j: pose(j), warm: warm_before };
                            return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: Some(Box::new(pair)) });
                        }
                    };
                    // each body's curvature bounds with the run's factors (tips and flat faces, see
                    // `CURVATURE_CEILING_FACTOR`)
                    let raw = curv;
                    let curv = if curved { curv.regularised_with(&shape[i], &shape[j], p.curvature) } else { curv };
                    let mut factors = None;
                    // with reuse on, the pair's next kept contact: this one, or nothing to reuse
                    if !reuse.is_empty() {
                        let rates = if c.status == ContactStatus::Converged { reuse_rates(reuse_angle, rj, &raw, &curv, c.delta) } else { None };
                        let kept = match (bodies, rates) {
                            ((Some(a), Some(b)), Some((shift, turn))) => {
                                let (centre_j, turn_j) = relative_pose(a, b);
                                factors = law.elliptic_factors(&curv);
                                ContactReuse { point_i: a.rot.tr_mul_vec(c.point_i - pos[i]), point_j: b.rot.tr_mul_vec(c.point_j - pos[j]), centre_j, turn_j, curvatures: curv, shift, turn, factors }
                            }
                            _ => ContactReuse::default(),
                        };
                        // (every solve: its entry replaces whatever the pair kept)
                        reuse_next.push((k as u32, kept));
                    }
                    sums.solves += 1;
                    sums.iterations += c.iterations as u64;
                    sums.fallbacks += (c.status == ContactStatus::Fallback) as u64;
                    (c, Some(curv), factors)
                }
            };
            check_overlap(c.delta, size[i].min(size[j]), p.max_overlap_fraction).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
            let nrm = c.normal;
            let ai = c.point - pos[i];
            let aj = c.point - pos[j];
            // R* of the bounding radii (the radii of spheres)
            let r_eff = ri * rj / (ri + rj);
            let geometry = PairGeometry { delta: c.delta, normal: nrm, r_eff, curvatures, factors };
            let v_rel = (vel[j] + omega[j].cross(aj)) - (vel[i] + omega[i].cross(ai));
            let kinematics = PairKinematics { v_rel, omega_rel: omega[j] - omega[i], mass_i: mass[i], mass_j: mass[j], dt: h };
            let cf = law.evaluate(&geometry, &kinematics, &mut ps.law);
            check_time_step(&cf.stiffness, h2, dt_mass[i].min(dt_mass[j])).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
            let f = cf.force;
            force[j] += f;
            force[i] -= f;
            torque[j] += aj.cross(f);
            torque[i] -= ai.cross(f);
            // a zero moment or energy term leaves these sums' bits as they were: they start
            // at +0 and never hold −0
            torque[j] += cf.torque;
            torque[i] -= cf.torque;
            for e in cf.energy {
                sums.elastic_energy += e;
            }
            ps.clear_until = 0.0;
            if both_spheres {
                set_sphere_pair::<ALL_SPHERES>(&mut next[k], ps.law);
                forget(reuse, reuse_next, k);
            } else {
                next[k] = ps;
            }
            sums.active += 1;
            if record {
                let k = &cf.stiffness;
                s.contacts.push(ContactRecord { i: i as u32, j: j as u32, delta: c.delta, normal: nrm, point: c.point, branch: pos[j] - pos[i], fn_: cf.fn_elastic, fs: cf.fs, kn_secant: k.kn_secant, ks: k.ks, sliding: cf.sliding });
            }
        }
        Ok(())
    }

    /// 3. Particle–wall contacts, in (particle, wall) order, into the walls of the next state
    /// (`walls`: their force, stiffness and contact count): geometry → law → forces and
    /// torques.
    #[inline(never)]
    fn wall_contacts_into(&mut self, walls: &mut [Wall; 6], h2: f64, record: bool, sums: &mut ContactSums) -> Result<(), StepError> {
        let n = self.len();
        let h = self.dt;
        let step = self.steps;
        let World { params: p, pos, vel, omega, orient, shape, is_sphere, radius, size, mass, wall_state, scratch: s, .. } = self;
        for w in walls.iter_mut() {
            w.force = 0.0;
            w.stiffness = 0.0;
            w.contacts = 0;
        }
        let law = p.interaction().walls();
        // the new states at the default; a contact's state carried from the last step's
        s.wall_state.begin_fresh(6 * n, &law);
        s.wall_contacts.clear();
        let dt_mass = &s.dt_mass[..];
        let (pos, radius, is_sphere) = (&pos[..n], &radius[..n], &is_sphere[..n]);
        // the six planes at the step's start (the loop below changes only the walls' loads)
        let planes = WallPlanes::of(walls);
        for i in 0..n {
            let (x, r, sphere) = (pos[i], radius[i], is_sphere[i]);
            // the walls the particle may touch, by the tests of the two paths below, before
            // any other work of its slots: the sphere's `contact_sphere_plane` (δ = r − dist
            // positive), the bounding sphere of another shape (not dist ≥ r; a NaN goes on to
            // its error). All six in one branch-free pass; most particles touch none.
            let dist = planes.distances(x);
            let near = if sphere { wall_mask(&dist, |d| r - d > 0.0) } else { wall_mask(&dist, |d| !(d >= r)) };
            if near == 0 {
                continue;
            }
            for (wk, w) in walls.iter_mut().enumerate() {
                if near & (1 << wk) == 0 {
                    continue;
                }
                let other = Some(Other::Wall(wk as u8));
                let slot = 6 * i + wk;
                // built only for a particle near the wall (not six times per particle)
                let pose = || Pose { position: pos[i], orientation: orient[i] };
                let c = if sphere {
                    contact_sphere_plane(x, r, &w.plane)
                } else {
                    crate::geom::contact_plane(&shape[i], &pose(), &w.plane).map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?
                };
                let Some(c) = c else {
                    continue;
                };
                check_overlap(c.delta, size[i], p.max_overlap_fraction).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
                let curvatures = if !is_sphere[i] && law.needs_curvatures() {
                    let fr = wall_curvature(&shape[i], &pose(), c.point_i, p.curvature).map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?;
                    Some([fr.rho1, fr.rho2])
                } else {
                    None
                };
                let nrm = w.plane.normal;
                let point = law.application_point(c.point, c.point_j);
                let arm = point - pos[i];
                let geometry = WallGeometry { delta: c.delta, normal: nrm, radius: radius[i], curvatures };
                let kinematics = WallKinematics { v_point: vel[i] + omega[i].cross(arm), omega: omega[i], wall_velocity: w.velocity, mass: mass[i], dt: h };
                let mut state = s.wall_state.carried(wall_state, slot);
                let cf = law.evaluate(&geometry, &kinematics, &mut state);
                s.wall_state.set(slot, state);
                let f = cf.force;
                s.force[i] += f;
                if law.has_moment(is_sphere[i]) {
                    s.torque[i] += arm.cross(f);
                }
                s.torque[i] += cf.torque;
                w.force += cf.fn_total;
                w.stiffness += cf.stiffness.kn;
                w.contacts += 1;
                for e in cf.energy {
                    sums.elastic_energy += e;
                }
                if let Some(k) = law.critical_stiffness(&cf.stiffness) {
                    sums.wall_kmax = sums.wall_kmax.max(k);
                }
                check_time_step(&cf.stiffness, h2, dt_mass[i]).map_err(|trip| StepError::Watchdog { step, trip, particle: i as u32, other })?;
                if record {
                    let k = &cf.stiffness;
                    s.wall_contacts.push(WallContactRecord { particle: i as u32, wall: wk as u8, delta: c.delta, point, fn_: cf.fn_total, fn_elastic: cf.fn_elastic, fs: cf.fs, kn_secant: k.kn_secant, ks: k.ks, sliding: cf.sliding });
                }
            }
        }
        Ok(())
    }

    /// 4. Cundall local damping, then leapfrog into the scratch state (slices of equal, known
    /// length: no bounds checks in the loop). Returns the new kinetic energy and the work of
    /// gravity, J.
    #[inline(never)]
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
    #[inline(never)]
    fn commit(&mut self, walls: [Wall; 6], sums: ContactSums, budget: f64, record: bool) {
        let s = &mut self.scratch;
        core::mem::swap(&mut self.pos, &mut s.pos);
        core::mem::swap(&mut self.vel, &mut s.vel);
        core::mem::swap(&mut self.omega, &mut s.omega);
        core::mem::swap(&mut self.orient, &mut s.orient);
        core::mem::swap(&mut self.angmom, &mut s.angmom);
        core::mem::swap(&mut self.motion, &mut s.motion);
        core::mem::swap(&mut self.hist, &mut s.hist);
        for (k, r) in s.reuse_changes.drain(..) {
            self.reuse[k as usize] = r;
        }
        core::mem::swap(&mut self.wall_state, &mut s.wall_state);
        self.walls = walls;
        if record {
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

/// The six wall planes of a step, for the particles' distances to them.
struct WallPlanes {
    planes: [Plane; 6],
    /// Every normal is its box axis exactly (`wall::wall_axis`, `+` for the minimum walls),
    /// as the box builds them: then `n·x − o` is `±x_a − o`.
    axis_box: bool,
}

impl WallPlanes {
    fn of(walls: &[Wall; 6]) -> Self {
        let planes: [Plane; 6] = core::array::from_fn(|k| walls[k].plane);
        let e = [Vec3::X, Vec3::Y, Vec3::Z];
        let axis_box = planes.iter().enumerate().all(|(k, p)| p.normal == if k % 2 == 0 { e[wall::wall_axis(k)] } else { -e[wall::wall_axis(k)] });
        WallPlanes { planes, axis_box }
    }

    /// The signed distances `n_k·x − o_k` of `x` to the six planes. With the box's axis
    /// normals and a finite `x`, `±x_a − o`: the dot product's value (its other two terms are
    /// zeros; only the sign of a zero distance can differ, which no test of the wall stage
    /// sees). Otherwise the dot products (a non-finite coordinate makes every distance NaN,
    /// as before).
    #[inline(always)]
    fn distances(&self, x: Vec3) -> [f64; 6] {
        let o = |k: usize| self.planes[k].offset;
        if self.axis_box && (x.x + x.y + x.z).is_finite() {
            [x.x - o(0), -x.x - o(1), x.y - o(2), -x.y - o(3), x.z - o(4), -x.z - o(5)]
        } else {
            core::array::from_fn(|k| self.planes[k].normal.dot(x) - o(k))
        }
    }
}

/// Bit `k` set where `test` holds for `dist[k]`.
#[inline(always)]
fn wall_mask(dist: &[f64; 6], test: impl Fn(f64) -> bool) -> u32 {
    let mut mask = 0u32;
    for (k, &d) in dist.iter().enumerate() {
        mask |= (test(d) as u32) << k;
    }
    mask
}

/// The contact of two prepared superellipsoids from their last solve `r` (see
/// [`reuse_rates`]): the support points carried with the bodies, the normal `normal_body_i`
/// turned with body `i`, the overlap `n·(p_i − p_j)`; `None` when that is not positive (the
/// pair is solved instead).
#[inline(always)]
fn reused_contact(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid, normal_body_i: Vec3, r: &ContactReuse) -> Option<Contact> {
    let normal = a.rot.mul_vec(normal_body_i);
    let point_i = a.pose.position + a.rot.mul_vec(r.point_i);
    let point_j = b.pose.position + b.rot.mul_vec(r.point_j);
    let delta = normal.dot(point_i - point_j);
    if !(delta > 0.0) {
        return None;
    }
    Some(Contact { delta, normal, point: (point_i + point_j) * 0.5, point_i, point_j, iterations: 0, status: ContactStatus::Converged })
}

/// A sphere pair's next state `next`: the law's part `law`, no warm start, certificate 0 — a
/// sphere pair never sets them (its contact is closed-form), so every sphere pair's entry has
/// them at the default (`World::validate_restored` holds restored states to that). In a world
/// of spheres only, every entry of both pair-state buffers is a sphere pair's, so only the law's
/// part is written (the other 72 of the 128 bytes are already the default); in another world
/// the entry may hold another pair's state from before a rebuild, so all of it is written.
#[inline(always)]
fn set_sphere_pair<const ALL_SPHERES: bool>(next: &mut PairState, law: ContactState) {
    if ALL_SPHERES {
        next.law = law;
    } else {
        *next = PairState { law, ..PairState::default() };
    }
}

/// Pair `k` keeps no contact for reuse: its kept contact (none when reuse is off) becomes the
/// default, "nothing to reuse" — a change only when it holds one (`shift > 0`; an entry with
/// `shift` 0 is the default, see [`ContactReuse::holds_nothing`]).
#[inline(always)]
fn forget(reuse: &[ContactReuse], changes: &mut Vec<(u32, ContactReuse)>, k: usize) {
    if reuse.get(k).is_some_and(|r| r.shift > 0.0) {
        changes.push((k as u32, ContactReuse::default()));
    }
}

/// Body `j`'s centre and orientation in body `i`'s frame: `(R_iᵀ (x_j − x_i), q_i⁻¹ q_j)`.
#[inline(always)]
fn relative_pose(a: &PreparedSuperellipsoid, b: &PreparedSuperellipsoid) -> (Vec3, Quat) {
    (a.rot.tr_mul_vec(b.pose.position - a.pose.position), a.pose.orientation.conj().mul(b.pose.orientation))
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

/// Principal curvatures of a curved body at its deepest point `p` against a wall, bounded by
/// the shape's curvature limits with the run's factors `r`.
#[inline]
fn wall_curvature(shape: &Shape, pose: &Pose, p: Vec3, r: CurvatureRegularisation) -> Result<CurvatureFrame, Error> {
    Ok(shape.curvature_limits_with(r).apply(crate::geom::curvature_frame(shape, pose, p)?))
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
