//! One step of [`World`]: forces, watchdog, integration, walls, commit.

use super::*;

impl World {
    pub(super) fn step_once(&mut self) -> Result<(), StepError> {
        let n = self.len();
        let h = self.dt;
        let step = self.steps;
        // 1. neighbour list
        if self.nl.ref_pos.is_empty() && n > 0 {
            let rmax = self.radius.iter().cloned().fold(0.0, f64::max);
            self.nl.skin = self.params.skin_fraction * rmax;
        }
        if self.nl.needs_rebuild(&self.pos) {
            self.nl.build(&self.pos, &self.radius, &mut self.hist, &mut self.scratch.hist_swap);
        }
        let self_dt_forced = self.dt_forced;
        let World { params, pos, vel, omega, orient, angmom, shape, is_sphere, radius, size, mass, inertia, walls, motion, nl, hist, wall_hist, scratch: s, .. } = self;
        if motion.len() != n {
            motion.resize(n, 0.0);
        }
        if s.dt_mass.len() != n {
            s.dt_mass.clear();
            s.dt_mass.extend((0..n).map(|i| timestep_mass(mass[i], inertia[i], radius[i])));
        }
        let dt_mass = &s.dt_mass[..];
        // per-contact time-step check: `k h² > m'` trips (never, when the step was forced)
        let h2 = if self_dt_forced { 0.0 } else { h * h };
        let p = *params;
        let stiff = Stiff::from_model(&p.model);
        let maxfrac = p.max_overlap_fraction;
        s.force.clear();
        s.force.extend(mass.iter().map(|&m| p.gravity * m));
        s.torque.clear();
        s.torque.resize(n, Vec3::ZERO);
        s.hist.clear();
        s.hist.resize(nl.pairs.len(), PairState::default());
        s.contacts.clear();
        let mut eel = 0.0;
        let mut active = 0usize;

        // 2. particle–particle contacts, in pair order
        for (k, pr) in nl.pairs.iter().enumerate() {
            let (i, j) = (pr[0] as usize, pr[1] as usize);
            let (ri, rj) = (radius[i], radius[j]);
            let mut ps = hist[k];
            let other = Some(Other::Particle { j: j as u32, pair: k as u32 });
            let (c, kn_sec, kn_tan, ks) = if is_sphere[i] && is_sphere[j] {
                let c = match contact_sphere_sphere(pos[i], ri, pos[j], rj) {
                    Ok(Some(c)) => c,
                    Ok(None) => continue,
                    Err(error) => return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: None }),
                };
                let (kn_sec, kn_tan, ks) = match stiff {
                    Stiff::Ls { kn, ks } => (kn, kn, ks),
                    Stiff::Hm { cn, cs } => {
                        let a = math::sqrt(ri * rj / (ri + rj) * c.delta);
                        (2.0 / 3.0 * cn * a, cn * a, cs * a)
                    }
                };
                (c, kn_sec, kn_tan, ks)
            } else {
                // bounding spheres apart: no contact (skips the dispatcher's support-function
                // broad phase, which costs powf calls)
                let rs = ri + rj;
                if (pos[j] - pos[i]).norm2() >= rs * rs {
                    s.hist[k] = PairState { hist: ContactHistory::default(), ..ps };
                    continue;
                }
                // apart at the last solve by more than both have moved since: still apart
                let moved = motion[i] + motion[j];
                if ps.clear_until > moved {
                    s.hist[k] = PairState { hist: ContactHistory::default(), ..ps };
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
                        s.hist[k] = PairState { hist: ContactHistory::default(), warm: ps.warm, clear_until };
                        continue;
                    }
                    Err(error) => {
                        let pair = crate::dem::FailedPair { shape_i: shape[i], pose_i: pi, shape_j: shape[j], pose_j: pj, warm: warm_before };
                        return Err(StepError::Kernel { step, particle: i as u32, other, error, pair: Some(alloc::boxed::Box::new(pair)) });
                    }
                };
                let (kn_sec, kn_tan, ks) = match &p.model {
                    ContactModel::LinearSpring(ls) => (ls.kn, ls.kn, ls.ks),
                    ContactModel::HertzMindlin(mat) => {
                        let cc = crate::geom::contact_curvatures(&shape[i], &pi, &shape[j], &pj, &c)
                            .map_err(|error| StepError::Kernel { step, particle: i as u32, other, error, pair: None })?;
                        let curv = cc.regularised(&shape[i], &shape[j]);
                        let hm = crate::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked(&curv, c.delta, mat, mat, crate::Method::Accurate);
                        (hm.kn_secant, hm.kn, hm.ks)
                    }
                };
                (c, kn_sec, kn_tan, ks)
            };
            let frac = c.delta / size[i].min(size[j]);
            if frac > maxfrac {
                return Err(StepError::Watchdog { step, trip: Trip::Overlap { delta: c.delta, fraction: frac }, particle: i as u32, other });
            }
            let kc = kn_tan.max(ks);
            if kc * h2 > dt_mass[i].min(dt_mass[j]) {
                let m = dt_mass[i].min(dt_mass[j]);
                return Err(StepError::Watchdog { step, trip: Trip::TimeStep { stiffness: kc, critical: math::sqrt(m / kc) }, particle: i as u32, other });
            }
            let nrm = c.normal;
            let fn_el = kn_sec * c.delta;
            let ai = c.point - pos[i];
            let aj = c.point - pos[j];
            let vrel = (vel[j] + omega[j].cross(aj)) - (vel[i] + omega[i].cross(ai));
            let vn = nrm.dot(vrel);
            let vt = vrel - nrm * vn;
            let mut fn_tot = fn_el;
            if p.normal_damping > 0.0 {
                let m_eff = mass[i] * mass[j] / (mass[i] + mass[j]);
                fn_tot -= viscous_normal_coefficient(p.normal_damping, m_eff, kn_tan) * vn;
            }
            let fs = tangential_update(p.history, &mut ps.hist, nrm, vt * h, ks, fn_el, p.friction);
            let hk = ps.hist;
            let f = nrm * fn_tot + fs;
            s.force[j] += f;
            s.force[i] -= f;
            s.torque[j] += aj.cross(f);
            s.torque[i] -= ai.cross(f);
            eel += elastic_normal_energy(&stiff, fn_el, c.delta);
            if ks > 0.0 {
                eel += 0.5 * fs.norm2() / ks;
            }
            ps.clear_until = 0.0;
            s.hist[k] = ps;
            active += 1;
            if p.record_contacts {
                s.contacts.push(ContactRecord { i: i as u32, j: j as u32, delta: c.delta, normal: nrm, point: c.point, branch: pos[j] - pos[i], fn_: fn_el, fs, kn_secant: kn_sec, ks, sliding: hk.sliding });
            }
        }

        // particle–wall contacts
        let mut nw = *walls;
        for w in nw.iter_mut() {
            w.force = 0.0;
            w.stiffness = 0.0;
            w.contacts = 0;
        }
        let wstiff = WallStiff::from_params(&p);
        let wall_friction = p.wall.friction();
        let wall_fric = wall_friction > 0.0;
        if wall_fric {
            s.wall_hist.clear();
            s.wall_hist.extend_from_slice(wall_hist);
            s.wall_hist.resize(6 * n, ContactHistory::default());
        }
        let mut wall_kmax = 0.0f64;
        s.wall_contacts.clear();
        let wall_beta = p.wall_normal_damping.unwrap_or(p.normal_damping);
        for i in 0..n {
            for (wk, w) in nw.iter_mut().enumerate() {
                let pose = Pose { position: pos[i], orientation: orient[i] };
                let c = if is_sphere[i] {
                    contact_sphere_plane(pos[i], radius[i], &w.plane)
                } else if w.plane.normal.dot(pos[i]) - w.plane.offset >= radius[i] {
                    // bounding sphere clear of the wall
                    None
                } else {
                    crate::geom::contact_plane(&shape[i], &pose, &w.plane)
                        .map_err(|error| StepError::Kernel { step, particle: i as u32, other: Some(Other::Wall(wk as u8)), error, pair: None })?
                };
                let Some(c) = c else {
                    if wall_fric {
                        s.wall_hist[6 * i + wk] = ContactHistory::default();
                    }
                    continue;
                };
                let frac = c.delta / size[i];
                if frac > maxfrac {
                    return Err(StepError::Watchdog { step, trip: Trip::Overlap { delta: c.delta, fraction: frac }, particle: i as u32, other: Some(Other::Wall(wk as u8)) });
                }
                match wstiff {
                    WallStiff::Ls { kn: kw } => {
                        let fn_el = kw * c.delta;
                        let mut fmag = fn_el;
                        if wall_beta > 0.0 {
                            let arm = c.point - pos[i];
                            let vp = vel[i] + omega[i].cross(arm);
                            let rate = w.velocity - vp.dot(w.plane.normal);
                            fmag += viscous_normal_coefficient(wall_beta, mass[i], kw) * rate;
                        }
                        let f = w.plane.normal * fmag;
                        s.force[i] += f;
                        if !is_sphere[i] {
                            s.torque[i] += (c.point - pos[i]).cross(f);
                        }
                        w.force += fmag;
                        w.stiffness += kw;
                        w.contacts += 1;
                        eel += 0.5 * kw * c.delta * c.delta;
                        if kw * h2 > dt_mass[i] {
                            return Err(StepError::Watchdog { step, trip: Trip::TimeStep { stiffness: kw, critical: math::sqrt(dt_mass[i] / kw) }, particle: i as u32, other: Some(Other::Wall(wk as u8)) });
                        }
                        if p.record_contacts {
                            s.wall_contacts.push(WallContactRecord { particle: i as u32, wall: wk as u8, delta: c.delta, point: c.point, fn_: fmag, fn_elastic: fn_el, fs: Vec3::ZERO, kn_secant: kw, ks: 0.0, sliding: false });
                        }
                    }
                    WallStiff::Hm { cn, cs, particle, wall, .. } => {
                        let (kn_sec, kn_tan, ks) = if is_sphere[i] {
                            let a = math::sqrt(radius[i] * c.delta);
                            (2.0 / 3.0 * cn * a, cn * a, cs * a)
                        } else {
                            let fr = match &shape[i] {
                                Shape::Superellipsoid(se) => crate::geom::superellipsoid_curvature_frame(se, &pose, c.point_i),
                                #[allow(unreachable_patterns)]
                                _ => Err(Error::Unsupported("no curvature routine for this shape")),
                            }
                            .map_err(|error| StepError::Kernel { step, particle: i as u32, other: Some(Other::Wall(wk as u8)), error, pair: None })?;
                            let fr = regularised(&shape[i], fr);
                            let curv = crate::phys::hertz_mindlin_elliptic::ContactCurvatures { rho1_i: fr.rho1, rho2_i: fr.rho2, rho1_j: 0.0, rho2_j: 0.0, omega: 0.0 };
                            let hm = crate::phys::hertz_mindlin_elliptic::hertz_mindlin_elliptic_unchecked(&curv, c.delta, &particle, &wall, crate::Method::Accurate);
                            (hm.kn_secant, hm.kn, hm.ks)
                        };
                        let nrm = w.plane.normal;
                        let fn_el = kn_sec * c.delta;
                        // the force acts at the contact point on the plane
                        let arm = c.point_j - pos[i];
                        let vrel = vel[i] + omega[i].cross(arm) - nrm * w.velocity;
                        let vn = nrm.dot(vrel);
                        let mut fmag = fn_el;
                        if wall_beta > 0.0 {
                            fmag -= viscous_normal_coefficient(wall_beta, mass[i], kn_tan) * vn;
                        }
                        let mut f = nrm * fmag;
                        let mut fs = Vec3::ZERO;
                        let mut sliding = false;
                        if wall_fric {
                            let vt = vrel - nrm * vn;
                            let hw = &mut s.wall_hist[6 * i + wk];
                            fs = tangential_update(p.history, hw, nrm, vt * h, ks, fn_el, wall_friction);
                            sliding = hw.sliding;
                            if ks > 0.0 {
                                eel += 0.5 * fs.norm2() / ks;
                            }
                            f += fs;
                        }
                        s.force[i] += f;
                        s.torque[i] += arm.cross(f);
                        w.force += fmag;
                        w.stiffness += kn_tan;
                        w.contacts += 1;
                        eel += 0.4 * fn_el * c.delta;
                        let kc = kn_tan.max(ks);
                        wall_kmax = wall_kmax.max(kc);
                        if kc * h2 > dt_mass[i] {
                            return Err(StepError::Watchdog { step, trip: Trip::TimeStep { stiffness: kc, critical: math::sqrt(dt_mass[i] / kc) }, particle: i as u32, other: Some(Other::Wall(wk as u8)) });
                        }
                        if p.record_contacts {
                            s.wall_contacts.push(WallContactRecord { particle: i as u32, wall: wk as u8, delta: c.delta, point: c.point_j, fn_: fmag, fn_elastic: fn_el, fs, kn_secant: kn_sec, ks, sliding });
                        }
                    }
                }
            }
        }

        // 4. integration into the scratch state (slices of equal, known length: no bounds
        // checks in the loop)
        s.pos.resize(n, Vec3::ZERO);
        s.vel.resize(n, Vec3::ZERO);
        s.omega.resize(n, Vec3::ZERO);
        s.orient.resize(n, Quat::IDENTITY);
        s.angmom.resize(n, Vec3::ZERO);
        s.motion.resize(n, 0.0);
        let alpha = p.local_damping;
        let mut ke = 0.0;
        let mut work = 0.0;
        {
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
                    let (q, w) = rotation::dlm_step(orient[i], l, inertia[i], h);
                    wo[i] = w;
                    qo[i] = q;
                    lo[i] = l;
                    all_finite &= q.is_finite();
                    rotation::rotational_energy(q, l, inertia[i])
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
        }

        // 5. walls
        let (box_lo, box_hi) = box_extent(walls);
        for (k, w) in nw.iter_mut().enumerate() {
            let v = match w.control {
                WallControl::Fixed => 0.0,
                WallControl::Velocity(v) => v,
                WallControl::Stress(target) => {
                    let area = wall_area(walls, k);
                    wall::servo_velocity(&p.servo, target, w.force / area, area, w.stiffness, h, &mut w.servo_integral)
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
        if !nw.iter().all(|w| w.plane.offset.is_finite()) {
            return Err(StepError::Watchdog { step, trip: Trip::NonFinite("wall position"), particle: 0, other: None });
        }

        // energy watchdog
        let mut budget = self.energy_budget;
        if self.budget_stale {
            budget = kinetic_energy_of(mass, inertia, is_sphere, vel, omega, orient, angmom) + eel;
        }
        budget += work.max(0.0);
        let energy = ke + eel;
        if energy > p.energy_blowup_factor * budget && energy > 0.0 {
            let ek = |i: usize| 0.5 * mass[i] * s.vel[i].norm2();
            let worst = (0..n).max_by(|&a, &b| ek(a).total_cmp(&ek(b))).unwrap_or(0);
            return Err(StepError::Watchdog { step, trip: Trip::EnergyBlowUp { energy, budget }, particle: worst as u32, other: None });
        }

        // commit
        core::mem::swap(pos, &mut s.pos);
        core::mem::swap(vel, &mut s.vel);
        core::mem::swap(omega, &mut s.omega);
        core::mem::swap(orient, &mut s.orient);
        core::mem::swap(angmom, &mut s.angmom);
        core::mem::swap(motion, &mut s.motion);
        core::mem::swap(hist, &mut s.hist);
        if wall_fric {
            core::mem::swap(wall_hist, &mut s.wall_hist);
        } else {
            wall_hist.clear();
        }
        *walls = nw;
        if p.record_contacts {
            core::mem::swap(&mut self.contacts, &mut s.contacts);
            core::mem::swap(&mut self.wall_contacts, &mut s.wall_contacts);
        } else {
            self.contacts.clear();
            self.wall_contacts.clear();
        }
        self.wall_kmax = wall_kmax;
        self.energy_budget = budget;
        self.budget_stale = false;
        self.elastic_energy = eel;
        self.active = active;
        self.steps += 1;
        self.time += h;
        Ok(())
    }
}

/// Elastic energy of the normal spring: LS `½ Fn δ`; HM `∫ Fn dδ = ⅖ Fn δ` (`Fn ∝ δ^{3/2}`).
#[inline(always)]
fn elastic_normal_energy(s: &Stiff, fn_: f64, delta: f64) -> f64 {
    match s {
        Stiff::Ls { .. } => 0.5 * fn_ * delta,
        Stiff::Hm { .. } => 0.4 * fn_ * delta,
    }
}

/// The shape module's curvature bounds applied to a superellipsoid's curvatures (tips and
/// flat faces, see `CURVATURE_CEILING_FACTOR`); spheres unchanged.
#[inline]
fn regularised(shape: &Shape, f: crate::geom::CurvatureFrame) -> crate::geom::CurvatureFrame {
    match shape {
        Shape::Superellipsoid(s) => s.curvature_limits().apply(f),
        _ => f,
    }
}

/// Kinetic energy (translation + rotation) of a state, J.
fn kinetic_energy_of(mass: &[f64], inertia: &[Vec3], is_sphere: &[bool], vel: &[Vec3], omega: &[Vec3], orient: &[Quat], angmom: &[Vec3]) -> f64 {
    let mut e = 0.0;
    for i in 0..mass.len() {
        e += 0.5 * mass[i] * vel[i].norm2();
        e += if is_sphere[i] { 0.5 * inertia[i].x * omega[i].norm2() } else { rotation::rotational_energy(orient[i], angmom[i], inertia[i]) };
    }
    e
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
