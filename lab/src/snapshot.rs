//! A plain-data picture of the DEM system at one instant: particles, particle–particle
//! contacts and the six walls. The recorders, the VTK writer and the measures read only this.

use curvdem_kernels::shape::Shape;
use curvdem_kernels::{Quat, Vec3};

/// One particle.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ParticleState {
    /// Shape (body frame).
    pub shape: Shape,
    /// Centre, m.
    pub position: Vec3,
    /// Orientation, body → world.
    pub orientation: Quat,
    /// Velocity, m/s.
    pub velocity: Vec3,
    /// Volume, m³.
    pub volume: f64,
}

/// One particle–particle contact (wall contacts are not listed).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactState {
    /// First particle (index into `Snapshot::particles`).
    pub i: usize,
    /// Second particle.
    pub j: usize,
    /// Contact point, m.
    pub point: Vec3,
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Penetration depth, m.
    pub delta: f64,
    /// Normal force magnitude (compressive positive), N.
    pub fn_: f64,
    /// Tangential force on `j`, N (perpendicular to `normal`).
    pub ft: Vec3,
    /// Normal-secant stiffness `Kn = Fn/δ`, N/m.
    pub kn: f64,
    /// Tangential stiffness `ks`, N/m.
    pub ks: f64,
    /// True when the tangential force is at the Coulomb limit.
    pub sliding: bool,
}

impl ContactState {
    /// Total contact force on `j` from `i`, N: `fn n + ft`.
    pub fn force(&self) -> Vec3 { self.normal * self.fn_ + self.ft }
}

/// One particle–wall contact, as the step recorded it (`curvdem_kernels::dem::WallContactRecord`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallContactState {
    /// The particle.
    pub particle: usize,
    /// The wall (0 x_lo … 5 z_hi).
    pub wall: usize,
    /// Where the force acts (on the plane for Hertz–Mindlin walls, midway through the overlap
    /// for linear walls), m.
    pub point: Vec3,
    /// Overlap, m.
    #[serde(default)]
    pub delta: f64,
    /// Force of the wall on the particle (normal and tangential), N.
    pub force: Vec3,
    /// Normal-secant stiffness, N/m.
    #[serde(default)]
    pub kn: f64,
    /// Tangential stiffness, N/m (0 for a frictionless linear wall).
    #[serde(default)]
    pub ks: f64,
}

/// Everything the recorders need at one instant.
#[derive(Clone, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Snapshot {
    /// Simulated time, s.
    pub time: f64,
    /// Particles.
    pub particles: Vec<ParticleState>,
    /// Particle–particle contacts.
    pub contacts: Vec<ContactState>,
    /// Particle–wall contacts (empty when the rig does not report them).
    #[serde(default)]
    pub wall_contacts: Vec<WallContactState>,
    /// Inner faces of the walls: smallest coordinates, m.
    pub lo: Vec3,
    /// Inner faces of the walls: largest coordinates, m.
    pub hi: Vec3,
    /// Normal force of the walls on the particles, compressive positive, N:
    /// `[x_lo, x_hi, y_lo, y_hi, z_lo, z_hi]`.
    pub wall_forces: [f64; 6],
}

impl Snapshot {
    /// Box extents `hi − lo`, m.
    pub fn extents(&self) -> Vec3 { self.hi - self.lo }
    /// Box volume, m³.
    pub fn box_volume(&self) -> f64 {
        let e = self.extents();
        e.x * e.y * e.z
    }
    /// Solid volume, m³.
    pub fn solid_volume(&self) -> f64 { self.particles.iter().map(|p| p.volume).sum() }
    /// Stress on each wall, Pa: its normal force over its current face area.
    pub fn each_wall_stress(&self) -> [f64; 6] {
        let e = self.extents();
        let area = [e.y * e.z, e.x * e.z, e.x * e.y];
        core::array::from_fn(|k| self.wall_forces[k] / area[k / 2])
    }
    /// Wall stress per axis, Pa: mean of the two opposite wall forces over the face area.
    pub fn wall_stress(&self) -> [f64; 3] {
        let e = self.extents();
        let area = [e.y * e.z, e.x * e.z, e.x * e.y];
        let mut s = [0.0; 3];
        for k in 0..3 {
            s[k] = 0.5 * (self.wall_forces[2 * k] + self.wall_forces[2 * k + 1]) / area[k];
        }
        s
    }
}
