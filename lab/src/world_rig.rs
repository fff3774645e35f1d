//! The [`Rig`] of the protocols on top of the kernel's DEM loop (`curvdem_kernels::dem::World`).
//!
//! Walls are driven by the kernel's wall controls (servo, strain rate, velocity), which the
//! step evaluates; the snapshots carry the step's own contact records, particle–particle and
//! particle–wall: nothing here recomputes a force.

use crate::error::Result;
use crate::protocol::Rig;
use curvdem_kernels::law::ContactLaw;
use crate::shapes;
use crate::snapshot::{ContactState, ParticleState, Snapshot, WallContactState};
use crate::specimen::Specimen;
use curvdem_kernels::dem::{ParticleSpec, Params, ServoParams, WallControl, World};
use curvdem_kernels::shape::Shape;
use curvdem_kernels::Vec3;

/// The DEM world plus the time-step rule.
#[derive(Clone, Debug)]
pub struct DemRig {
    /// The simulated system.
    pub world: World,
    /// Time step as a fraction of the critical step, re-applied when the contact model changes.
    pub dt_fraction: f64,
    /// Particle volumes, m³ (constant).
    volumes: Vec<f64>,
}

/// Mass and principal inertia of a grain of density `rho`.
pub fn mass_properties(shape: &Shape, rho: f64) -> Result<(f64, Vec3)> {
    Ok(shape.mass_properties(rho)?)
}

impl DemRig {
    /// Builds the world from a generated specimen.
    pub fn new(specimen: &Specimen, params: Params, density: f64, dt_fraction: f64) -> Result<Self> {
        let mut world = World::new(params, specimen.lo, specimen.hi)?;
        let mut volumes = Vec::with_capacity(specimen.grains.len());
        for g in &specimen.grains {
            let (mass, inertia) = mass_properties(&g.shape, density)?;
            world.add_particle(ParticleSpec { shape: g.shape, position: g.position, orientation: g.orientation, velocity: Vec3::ZERO, angular_velocity: Vec3::ZERO, mass, inertia })?;
            volumes.push(g.volume);
        }
        world.set_dt_fraction(dt_fraction)?;
        Ok(DemRig { world, dt_fraction, volumes })
    }

    /// Rebuilds the rig around a restored world (volumes recomputed from the shapes).
    pub fn from_world(world: World, dt_fraction: f64) -> Self {
        let volumes = world.shapes().iter().map(shapes::volume).collect();
        DemRig { world, dt_fraction, volumes }
    }
}

impl Rig for DemRig {
    fn dt(&self) -> f64 { self.world.dt() }
    fn step(&mut self, n: u64) -> Result<()> { Ok(self.world.step(n).map(|_| ())?) }
    fn set_wall_controls(&mut self, c: [WallControl; 6]) {
        for (k, &ck) in c.iter().enumerate() {
            // The protocols build finite controls for walls 0..=5: the only error cases.
            let _ = self.world.set_wall_control(k, ck);
        }
    }
    fn set_servo(&mut self, servo: ServoParams) {
        let mut p = *self.world.params();
        if p.servo != servo {
            p.servo = servo;
            // Validated with the scene (ProtocolConfig::validate).
            let _ = self.world.set_params(p);
        }
    }
    fn walls(&self) -> (Vec3, Vec3) { self.world.box_extent() }
    fn wall_forces(&self) -> [f64; 6] { core::array::from_fn(|k| self.world.walls()[k].force) }
    fn kinetic_energy(&self) -> f64 { self.world.kinetic_energy() }
    fn zero_velocities(&mut self) { self.world.zero_velocities(); }
    fn set_contact_model(&mut self, m: ContactLaw) {
        let mut p = *self.world.params();
        p.model = m;
        // Valid by construction (the protocol's models are validated when the scene is read).
        let _ = self.world.set_params(p);
        let _ = self.world.set_dt_fraction(self.dt_fraction);
    }
    fn set_friction(&mut self, mu: f64) {
        let mut p = *self.world.params();
        p.friction = mu;
        // Valid by construction (validated with the scene).
        let _ = self.world.set_params(p);
    }
    fn set_overlap_limit(&mut self, fraction: f64) {
        let mut p = *self.world.params();
        p.max_overlap_fraction = fraction;
        // Validated with the scene (0 < fraction <= 1).
        let _ = self.world.set_params(p);
    }
    fn snapshot(&self) -> Snapshot {
        let w = &self.world;
        let particles = (0..w.len())
            .map(|i| ParticleState { shape: w.shapes()[i], position: w.positions()[i], orientation: w.orientations()[i], velocity: w.velocities()[i], volume: self.volumes[i] })
            .collect();
        let contacts = w
            .contacts()
            .iter()
            .map(|c| ContactState { i: c.i as usize, j: c.j as usize, point: c.point, normal: c.normal, delta: c.delta, fn_: c.fn_, ft: c.fs, kn: c.kn_secant, ks: c.ks, sliding: c.sliding })
            .collect();
        let (lo, hi) = w.box_extent();
        let wall_contacts = w
            .wall_contacts()
            .iter()
            .map(|c| {
                let n = w.walls()[c.wall as usize].plane.normal;
                WallContactState { particle: c.particle as usize, wall: c.wall as usize, point: c.point, delta: c.delta, force: n * c.fn_ + c.fs, kn: c.kn_secant, ks: c.ks }
            })
            .collect();
        Snapshot { time: w.time(), particles, contacts, wall_contacts, lo, hi, wall_forces: self.wall_forces() }
    }
}
