//! The simulated system: particles (struct of arrays), walls, contact laws and contact list,
//! with its constructors and accessors. The step is in `step.rs`, the time step in
//! `timestep.rs`.

use alloc::vec::Vec;

use crate::error::{check_positive, Error};
use crate::law::WallStates;
use crate::linalg::{Quat, Vec3};
use crate::shape::Shape;

use super::error::StepError;
use super::neighbour::NeighbourList;
use super::params::Params;
use super::particle::ParticleSpec;
use super::records::{ContactRecord, ContactReuse, PairState, WallContactRecord};
use super::rotation;
use super::wall::{self, box_extent, wall_area, Wall, WallControl};

/// The simulated system.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct World {
    pub(super) params: Params,
    pub(super) dt: f64,
    /// The step was set above the critical-step estimate on purpose (`set_dt(.., force)`): the
    /// per-contact time-step check is off, the energy watchdog stays.
    #[cfg_attr(feature = "serde", serde(default))]
    pub(super) dt_forced: bool,
    pub(super) time: f64,
    pub(super) steps: u64,
    // particles (struct of arrays)
    pub(super) shape: Vec<Shape>,
    pub(super) is_sphere: Vec<bool>,
    pub(super) radius: Vec<f64>,
    pub(super) size: Vec<f64>,
    pub(super) mass: Vec<f64>,
    pub(super) inertia: Vec<Vec3>,
    pub(super) pos: Vec<Vec3>,
    pub(super) vel: Vec<Vec3>,
    pub(super) omega: Vec<Vec3>,
    pub(super) orient: Vec<Quat>,
    pub(super) angmom: Vec<Vec3>,
    pub(super) walls: [Wall; 6],
    /// Per particle, the sum over steps of a bound on the displacement of its points,
    /// `|Δx| + 2 r |Δq|` (m; spheres: `|Δx|`), for the separation certificates of
    /// [`PairState::clear_until`]. Empty in checkpoints written before it existed (read as 0).
    #[cfg_attr(feature = "serde", serde(default))]
    pub(super) motion: Vec<f64>,
    pub(super) nl: NeighbourList,
    pub(super) hist: Vec<PairState>,
    /// Per listed pair (parallel to `hist`), its solved contact kept for reuse
    /// ([`crate::geom::SolverSettings::reuse_angle`]); empty when reuse is off, and emptied when
    /// the list is rebuilt or particles move outside the step (left out of records when empty,
    /// so that they read and write as before it existed).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "Vec::is_empty"))]
    pub(super) reuse: Vec<ContactReuse>,
    /// The laws' state of particle `i` against wall `k` at `6 i + k`, owned by
    /// [`crate::law`]; its fields are the world's in the serialised form (see
    /// [`WallStates`]).
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub(super) wall_state: WallStates,
    /// Largest tangent stiffness (normal or tangential) of the last step's Hertz–Mindlin
    /// wall contacts, N/m (0 for linear walls), for the critical step.
    #[cfg_attr(feature = "serde", serde(default))]
    pub(super) wall_kmax: f64,
    pub(super) contacts: Vec<ContactRecord>,
    /// Active particle–wall contacts of the last step, in (particle, wall) order.
    #[cfg_attr(feature = "serde", serde(default))]
    pub(super) wall_contacts: Vec<WallContactRecord>,
    pub(super) energy_budget: f64,
    pub(super) budget_stale: bool,
    pub(super) elastic_energy: f64,
    pub(super) active: usize,
    #[cfg_attr(feature = "serde", serde(skip))]
    pub(super) scratch: Scratch,
}

#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    pub(super) force: Vec<Vec3>,
    pub(super) torque: Vec<Vec3>,
    pub(super) hist: Vec<PairState>,
    pub(super) hist_swap: Vec<PairState>,
    /// The step's changes to the kept contacts, `(pair, entry)` in pair order, applied at the
    /// commit: most entries carry over unchanged, so the kept contacts are not copied into a
    /// second buffer every step (see `particle_contacts`).
    pub(super) reuse_changes: Vec<(u32, ContactReuse)>,
    pub(super) wall_state: WallStates,
    pub(super) contacts: Vec<ContactRecord>,
    pub(super) wall_contacts: Vec<WallContactRecord>,
    /// `min(m, I_min/r²)` per particle, for the per-contact time-step check (masses and
    /// inertias never change after a particle is added: rebuilt when the count changes).
    pub(super) dt_mass: Vec<f64>,
    pub(super) pos: Vec<Vec3>,
    pub(super) vel: Vec<Vec3>,
    pub(super) omega: Vec<Vec3>,
    pub(super) orient: Vec<Quat>,
    pub(super) angmom: Vec<Vec3>,
    pub(super) motion: Vec<f64>,
    /// Per particle, its prepared superellipsoid of this step (see `particle_contacts`).
    pub(super) prepared: Vec<Option<crate::geom::PreparedSuperellipsoid>>,
    /// Per particle, its superellipsoid's constants at the identity pose, from which
    /// `prepared` is posed each step (built when the particle count changes).
    pub(super) prepared_shapes: Vec<Option<crate::geom::PreparedSuperellipsoid>>,
}

/// Scratch buffers carry no state between steps: they never make two worlds differ.
impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool { true }
}

/// Cost counters of [`World::step`] calls, for the ns per particle-step / contact-step report.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Particle-steps done.
    pub particle_steps: u64,
    /// Contact-steps done (active particle–particle contacts summed over steps).
    pub contact_steps: u64,
    /// Contacts found on the dispatcher's path (pairs not both spheres), step by step.
    pub solves: u64,
    /// Their Newton iterations (the fallback's included).
    pub solver_iterations: u64,
    /// Those of them the solver's fallback produced (the primary run did not converge within
    /// `Params::solver.max_iterations`).
    pub solver_fallbacks: u64,
    /// Contacts of non-spherical pairs taken from the pair's last solve instead of a solve
    /// ([`crate::geom::SolverSettings::reuse_angle`]; 0 when reuse is off).
    pub reused: u64,
}

impl World {
    /// An empty world in the box `[lo, hi]` with parameters `params` and time step `dt`
    /// (checked against the critical step when particles are present, see [`World::set_dt`]).
    pub fn new(params: Params, lo: Vec3, hi: Vec3) -> Result<Self, Error> {
        params.validate()?;
        for a in 0..3 {
            if !(hi[a] > lo[a]) || !lo[a].is_finite() || !hi[a].is_finite() {
                return Err(Error::invalid("box", hi[a] - lo[a], "finite lo < hi on every axis"));
            }
        }
        Ok(World {
            params,
            dt: 0.0,
            dt_forced: false,
            time: 0.0,
            steps: 0,
            shape: Vec::new(),
            is_sphere: Vec::new(),
            radius: Vec::new(),
            size: Vec::new(),
            mass: Vec::new(),
            inertia: Vec::new(),
            pos: Vec::new(),
            vel: Vec::new(),
            omega: Vec::new(),
            orient: Vec::new(),
            angmom: Vec::new(),
            walls: wall::box_walls(lo, hi),
            motion: Vec::new(),
            nl: NeighbourList::new(0.0),
            hist: Vec::new(),
            reuse: Vec::new(),
            wall_state: WallStates::default(),
            wall_kmax: 0.0,
            contacts: Vec::new(),
            wall_contacts: Vec::new(),
            energy_budget: 0.0,
            budget_stale: true,
            elastic_energy: 0.0,
            active: 0,
            scratch: Scratch::default(),
        })
    }

    /// Adds a particle; returns its index. Errors name `mass`, `inertia`, `position`,
    /// `velocity`, `angular_velocity` or `orientation`.
    pub fn add_particle(&mut self, p: ParticleSpec) -> Result<usize, Error> {
        check_positive("mass", p.mass)?;
        for k in 0..3 {
            check_positive("inertia", p.inertia[k])?;
        }
        if !p.position.is_finite() {
            return Err(Error::invalid("position", f64::NAN, "finite components"));
        }
        if !p.velocity.is_finite() {
            return Err(Error::invalid("velocity", f64::NAN, "finite components"));
        }
        if !p.angular_velocity.is_finite() {
            return Err(Error::invalid("angular_velocity", f64::NAN, "finite components"));
        }
        p.shape.validate()?;
        let (sphere, radius, size) = shape_arrays(&p.shape);
        let q = if sphere {
            Quat::IDENTITY
        } else {
            let n = p.orientation.norm();
            if !(n > 0.0 && n.is_finite()) {
                return Err(Error::invalid("orientation", n, "non-zero finite quaternion"));
            }
            p.orientation.try_normalize().unwrap_or(Quat::IDENTITY)
        };
        self.shape.push(p.shape);
        self.is_sphere.push(sphere);
        self.radius.push(radius);
        self.size.push(size);
        self.mass.push(p.mass);
        self.inertia.push(p.inertia);
        self.pos.push(p.position);
        self.vel.push(p.velocity);
        self.omega.push(p.angular_velocity);
        self.orient.push(q);
        self.angmom.push(if sphere { Vec3::ZERO } else { rotation::angular_momentum(q, p.angular_velocity, p.inertia) });
        self.invalidate();
        Ok(self.pos.len() - 1)
    }

    pub(super) fn invalidate(&mut self) {
        self.nl.ref_pos.clear();
        self.budget_stale = true;
        // particles may have moved or appeared outside the step: no certificate survives
        self.hist.iter_mut().for_each(|h| h.clear_until = 0.0);
        // nor a reusable contact
        self.reuse.clear();
    }

    // ---------------------------------------------------------------- parameters

    /// The parameters.
    pub fn params(&self) -> &Params { &self.params }

    /// Replaces the parameters (e.g. to switch LS → HM between stages). The contact histories
    /// are kept.
    pub fn set_params(&mut self, p: Params) -> Result<(), Error> {
        p.validate()?;
        self.params = p;
        self.invalidate();
        Ok(())
    }

    /// Sets the overlap watchdog limit ([`Params::max_overlap_fraction`]) alone. It is a check
    /// that no cached state depends on, so — unlike [`World::set_params`] — the neighbour list,
    /// the separation certificates and the energy budget are kept: a run continued with another
    /// limit is bit-identical to one that had it from the start, up to any trip. The error
    /// names `max_overlap_fraction` and its range (0, 1].
    pub fn set_max_overlap_fraction(&mut self, fraction: f64) -> Result<(), Error> {
        let p = Params { max_overlap_fraction: fraction, ..self.params };
        p.validate()?;
        self.params = p;
        Ok(())
    }

    /// The time step, s.
    pub fn dt(&self) -> f64 { self.dt }
    /// Simulated time, s.
    pub fn time(&self) -> f64 { self.time }
    /// Steps completed.
    pub fn steps(&self) -> u64 { self.steps }

    // ---------------------------------------------------------------- walls

    /// The six box walls (0 x-min, 1 x-max, 2 y-min, 3 y-max, 4 z-min, 5 z-max).
    pub fn walls(&self) -> &[Wall; 6] { &self.walls }

    /// Sets how wall `k` is driven. Errors name `wall` (0..=5) or `control` (finite).
    pub fn set_wall_control(&mut self, k: usize, control: WallControl) -> Result<(), Error> {
        if k >= 6 {
            return Err(Error::invalid("wall", k as f64, "0 <= wall <= 5"));
        }
        match control {
            WallControl::Velocity(v) | WallControl::StrainRate(v) if !v.is_finite() => {
                return Err(Error::invalid("control", v, "finite"));
            }
            WallControl::Stress(v) if !(v >= 0.0 && v.is_finite()) => {
                return Err(Error::invalid("control", v, "stress target 0 <= sigma < inf (compression positive)"));
            }
            _ => {}
        }
        self.walls[k].control = control;
        if let WallControl::Fixed = control {
            self.walls[k].velocity = 0.0;
        }
        Ok(())
    }

    /// Sets all six walls to the stress servo with target `sigma` (Pa).
    pub fn set_isotropic_stress(&mut self, sigma: f64) -> Result<(), Error> {
        for k in 0..6 {
            self.set_wall_control(k, WallControl::Stress(sigma))?;
        }
        Ok(())
    }

    /// Moves box wall `k` to coordinate `x` along its axis.
    pub fn set_wall_coordinate(&mut self, k: usize, x: f64) -> Result<(), Error> {
        if k >= 6 {
            return Err(Error::invalid("wall", k as f64, "0 <= wall <= 5"));
        }
        if !x.is_finite() {
            return Err(Error::invalid("coordinate", x, "finite"));
        }
        self.walls[k].plane.offset = if k % 2 == 0 { x } else { -x };
        self.budget_stale = true;
        Ok(())
    }

    /// The normal stress on wall `k` at the last step, Pa (compression positive).
    pub fn wall_stress(&self, k: usize) -> f64 { self.walls[k].force / wall_area(&self.walls, k) }

    /// The box's corners.
    pub fn box_extent(&self) -> (Vec3, Vec3) { box_extent(&self.walls) }

    /// The box volume, m³.
    pub fn box_volume(&self) -> f64 {
        let (lo, hi) = self.box_extent();
        let d = hi - lo;
        d.x * d.y * d.z
    }

    // ---------------------------------------------------------------- state access

    /// Number of particles.
    pub fn len(&self) -> usize { self.pos.len() }
    /// True when there are no particles.
    pub fn is_empty(&self) -> bool { self.pos.is_empty() }
    /// Positions, m.
    pub fn positions(&self) -> &[Vec3] { &self.pos }
    /// Velocities (at the last half step), m/s.
    pub fn velocities(&self) -> &[Vec3] { &self.vel }
    /// Angular velocities, world frame, rad/s.
    pub fn angular_velocities(&self) -> &[Vec3] { &self.omega }
    /// Orientations (body → world).
    pub fn orientations(&self) -> &[Quat] { &self.orient }
    /// Shapes.
    pub fn shapes(&self) -> &[Shape] { &self.shape }
    /// Masses, kg.
    pub fn masses(&self) -> &[f64] { &self.mass }
    /// Principal moments of inertia, kg m².
    pub fn inertias(&self) -> &[Vec3] { &self.inertia }
    /// Bounding radii, m.
    pub fn bounding_radii(&self) -> &[f64] { &self.radius }
    /// Particle sizes used by the overlap watchdog (radius, or smallest semi-axis), m.
    pub fn sizes(&self) -> &[f64] { &self.size }
    /// Active particle–particle contacts of the last step, in `(i, j)` order (empty unless
    /// `record_contacts`; see [`World::step`]).
    pub fn contacts(&self) -> &[ContactRecord] { &self.contacts }
    /// Active particle–wall contacts of the last step, in (particle, wall) order (empty unless
    /// `record_contacts`): the forces the step applied.
    pub fn wall_contacts(&self) -> &[WallContactRecord] { &self.wall_contacts }
    /// The laws' state of the particle–wall contacts, particle `i` against wall `k` at slot
    /// `6 i + k` (each part empty unless the wall law keeps it).
    pub fn wall_states(&self) -> &WallStates { &self.wall_state }
    /// Elastic energy stored in the contacts at the last step, J.
    pub fn elastic_energy(&self) -> f64 { self.elastic_energy }
    /// The neighbour list.
    pub fn neighbour_list(&self) -> &NeighbourList { &self.nl }
    /// The state of each listed pair, in the order of `neighbour_list().pairs`.
    pub fn pair_states(&self) -> &[PairState] { &self.hist }

    /// Per listed pair, its solved contact kept for kinematic reuse (empty when reuse is off or
    /// the list was just rebuilt; see [`crate::geom::SolverSettings::reuse_angle`]).
    pub fn reuse_states(&self) -> &[ContactReuse] { &self.reuse }
    /// Per particle, the accumulated displacement bound of its points, m (see
    /// [`separation_certificate`]; empty before the first step).
    pub fn motion(&self) -> &[f64] { &self.motion }

    /// Bytes of heap the world holds, from the vectors' capacities × their element sizes (no
    /// allocator hooks, so allocator overhead and padding between blocks are not counted):
    /// the per-particle arrays, the motion bounds, the neighbour list's pairs and reference
    /// positions, the pair states, the contact and wall-contact records, the step's scratch
    /// buffers (the prepared superellipsoids among them), and the wall states (by length:
    /// their vectors are the law module's). Not
    /// counted: the neighbour list's private build buffers (cell index, ordering, rows and the
    /// new pair list: 4–8 bytes per particle, cell and pair), and the `World` struct itself.
    pub fn heap_bytes(&self) -> usize {
        use core::mem::size_of;
        fn cap<T>(v: &Vec<T>) -> usize { v.capacity() * size_of::<T>() }
        fn ws(w: &WallStates) -> usize {
            core::mem::size_of_val(w.histories()) + core::mem::size_of_val(w.rolling_torques())
        }
        let s = &self.scratch;
        cap(&self.shape) + cap(&self.is_sphere) + cap(&self.radius) + cap(&self.size) + cap(&self.mass)
            + cap(&self.inertia) + cap(&self.pos) + cap(&self.vel) + cap(&self.omega) + cap(&self.orient)
            + cap(&self.angmom) + cap(&self.motion) + cap(&self.nl.pairs) + cap(&self.nl.ref_pos)
            + cap(&self.hist) + cap(&self.reuse) + ws(&self.wall_state) + cap(&self.contacts) + cap(&self.wall_contacts)
            + cap(&s.force) + cap(&s.torque) + cap(&s.hist) + cap(&s.hist_swap) + cap(&s.reuse_changes) + ws(&s.wall_state)
            + cap(&s.contacts) + cap(&s.wall_contacts) + cap(&s.dt_mass) + cap(&s.pos) + cap(&s.vel)
            + cap(&s.omega) + cap(&s.orient) + cap(&s.angmom) + cap(&s.motion) + cap(&s.prepared) + cap(&s.prepared_shapes)
    }

    /// Sets every particle's velocity and angular velocity to zero (the paper's energy
    /// dissipation during specimen generation).
    pub fn zero_velocities(&mut self) {
        self.vel.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.omega.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.angmom.iter_mut().for_each(|v| *v = Vec3::ZERO);
        self.budget_stale = true;
    }

    /// Scales the particle positions and the box homogeneously about the box centre by
    /// `factor` per axis (all in (0, inf)), e.g. to compress a loose specimen quickly; the
    /// velocities are kept.
    pub fn affine_scale(&mut self, factor: Vec3) -> Result<(), Error> {
        for a in 0..3 {
            check_positive("factor", factor[a])?;
        }
        let (lo, hi) = self.box_extent();
        let c = (lo + hi) * 0.5;
        for p in self.pos.iter_mut() {
            *p = c + (*p - c).mul_elem(factor);
        }
        let (lo, hi) = (c + (lo - c).mul_elem(factor), c + (hi - c).mul_elem(factor));
        for k in 0..6 {
            let a = wall::wall_axis(k);
            self.walls[k].plane.offset = if k % 2 == 0 { lo[a] } else { -hi[a] };
        }
        self.invalidate();
        Ok(())
    }

    /// Sets particle `i`'s velocity and angular velocity.
    pub fn set_velocity(&mut self, i: usize, v: Vec3, omega: Vec3) -> Result<(), Error> {
        if i >= self.len() {
            return Err(Error::invalid("particle", i as f64, "0 <= particle < len"));
        }
        if !v.is_finite() || !omega.is_finite() {
            return Err(Error::invalid("velocity", f64::NAN, "finite components"));
        }
        self.vel[i] = v;
        self.omega[i] = omega;
        if !self.is_sphere[i] {
            self.angmom[i] = rotation::angular_momentum(self.orient[i], omega, self.inertia[i]);
        }
        self.budget_stale = true;
        Ok(())
    }

    /// Translational + rotational kinetic energy, J.
    pub fn kinetic_energy(&self) -> f64 {
        let mut e = 0.0;
        for i in 0..self.len() {
            e += 0.5 * self.mass[i] * self.vel[i].norm2();
            e += if self.is_sphere[i] {
                0.5 * self.inertia[i].x * self.omega[i].norm2()
            } else {
                rotation::rotational_energy(self.orient[i], self.angmom[i], self.inertia[i])
            };
        }
        e
    }

    // ---------------------------------------------------------------- stepping

    /// Advances `n` steps, stopping at the first failure (the state before the failing step
    /// is kept). Returns the cost counters. With `record_contacts`, the contact records are
    /// written on the call's last step only, the one [`World::contacts`] shows after it (after
    /// a failure at a later step than the first, they are empty).
    pub fn step(&mut self, n: u64) -> Result<StepStats, StepError> {
        if !(self.dt > 0.0) {
            return Err(StepError::Kernel { step: self.steps, particle: 0, other: None, error: Error::invalid("dt", self.dt, "set a time step first: 0 < dt"), pair: None });
        }
        let mut st = StepStats::default();
        for k in 0..n {
            // the records of a step are read only after the call (each step replaces them):
            // only its last step writes them
            let record = self.params.record_contacts && k + 1 == n;
            let [solves, iterations, fallbacks, reused] = self.step_once(record)?;
            st.solves += solves;
            st.reused += reused;
            st.solver_iterations += iterations;
            st.solver_fallbacks += fallbacks;
            st.particle_steps += self.len() as u64;
            st.contact_steps += self.active as u64;
        }
        Ok(st)
    }
}

/// The per-particle arrays a shape determines, from its capabilities: whether it takes the
/// sphere paths, its bounding radius (broad phase, time step) and its length scale (the
/// overlap watchdog's size: the radius or smallest semi-axis).
pub(super) fn shape_arrays(shape: &Shape) -> (bool, f64, f64) {
    (shape.as_sphere().is_some(), shape.bounding_radius(), shape.length_scale())
}
