//! Box walls: six rigid frictionless planes, velocity-driven or stress-controlled (servo).
//!
//! Wall `k` of a box: `0` x-min, `1` x-max, `2` y-min, `3` y-max, `4` z-min, `5` z-max. Each
//! plane's normal points into the box. A wall moves along its normal with the *inward* speed
//! `velocity` (m/s, positive towards the particles).
//!
//! The stress servo (Zhao et al. 2015's numerical servo, as in PFC): with the wall's measured
//! stress `σ = F/A` (`F` the total normal force the particles exert on it, `A` its current
//! area from the other walls), the target `σ₀`, the sum `k_w` of the wall's contact normal
//! stiffnesses and the time step `Δt`,
//!
//! `v = G (σ₀ − σ)`, `G = α A / (k_w Δt)`,
//!
//! clamped to `|v| ≤ v_max`. `α ∈ (0, 1]` is the relaxation factor (default 0.5): with
//! `α = 1` one step would remove the whole stress error if the contacts were linear springs.
//! With no contact (`k_w = 0`) the wall approaches at `v_max`.

use crate::geom::Plane;
use crate::linalg::Vec3;

/// How a wall is driven.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum WallControl {
    /// Held in place.
    #[default]
    Fixed,
    /// Moves inward at the given speed, m/s (negative: outward).
    Velocity(f64),
    /// Servo-controlled to the given normal stress, Pa (compression positive).
    Stress(f64),
}

/// Servo constants (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ServoParams {
    /// Relaxation factor α, in (0, 1].
    pub alpha: f64,
    /// Largest wall speed, m/s, in (0, inf).
    pub max_velocity: f64,
}

/// Defaults: α = 0.5; `v_max` = 0.01 m/s, which moves a wall ≈ 1e-6 m per step at the paper's
/// scaled density (Δt ≈ 1e-4 s), well below the overlap watchdog's limit for 0.3 mm grains.
impl Default for ServoParams {
    fn default() -> Self { ServoParams { alpha: 0.5, max_velocity: 0.01 } }
}

/// One wall and its last measured load.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Wall {
    /// The plane; normal into the box.
    pub plane: Plane,
    /// How it is driven.
    pub control: WallControl,
    /// Current inward speed, m/s.
    pub velocity: f64,
    /// Total normal force of the particles on the wall at the last step, N (≥ 0).
    pub force: f64,
    /// Sum of its contacts' normal stiffnesses at the last step, N/m.
    pub stiffness: f64,
    /// Number of particle contacts at the last step.
    pub contacts: u32,
    /// Accumulated inward displacement, m.
    pub displacement: f64,
}

impl Wall {
    /// A fixed wall on `plane`.
    pub fn new(plane: Plane) -> Self {
        Wall { plane, control: WallControl::Fixed, velocity: 0.0, force: 0.0, stiffness: 0.0, contacts: 0, displacement: 0.0 }
    }
}

/// Axis (0, 1, 2) of box wall `k`.
#[inline(always)]
pub const fn wall_axis(k: usize) -> usize { k / 2 }

/// The six walls of the box `[lo, hi]`.
pub fn box_walls(lo: Vec3, hi: Vec3) -> [Wall; 6] {
    let e = [Vec3::X, Vec3::Y, Vec3::Z];
    core::array::from_fn(|k| {
        let a = wall_axis(k);
        if k % 2 == 0 {
            Wall::new(Plane { normal: e[a], offset: lo[a] })
        } else {
            Wall::new(Plane { normal: -e[a], offset: -hi[a] })
        }
    })
}

/// The coordinate along its axis of box wall `k` (lower walls: `offset`, upper: `−offset`).
#[inline(always)]
pub fn wall_coordinate(walls: &[Wall; 6], k: usize) -> f64 {
    if k % 2 == 0 { walls[k].plane.offset } else { -walls[k].plane.offset }
}

/// The box's lower and upper corners from its walls.
pub fn box_extent(walls: &[Wall; 6]) -> (Vec3, Vec3) {
    (
        Vec3::new(wall_coordinate(walls, 0), wall_coordinate(walls, 2), wall_coordinate(walls, 4)),
        Vec3::new(wall_coordinate(walls, 1), wall_coordinate(walls, 3), wall_coordinate(walls, 5)),
    )
}

/// The current area of box wall `k`, from the positions of the four walls across it.
pub fn wall_area(walls: &[Wall; 6], k: usize) -> f64 {
    let (lo, hi) = box_extent(walls);
    let d = hi - lo;
    match wall_axis(k) {
        0 => d.y * d.z,
        1 => d.x * d.z,
        _ => d.x * d.y,
    }
}

/// The servo's inward speed for a wall at stress `sigma` with target `target`, area `area`,
/// contact stiffness `kw`, step `dt`.
#[inline]
pub fn servo_velocity(p: &ServoParams, target: f64, sigma: f64, area: f64, kw: f64, dt: f64) -> f64 {
    let v = if kw > 0.0 { p.alpha * area / (kw * dt) * (target - sigma) } else if target > sigma { p.max_velocity } else { 0.0 };
    v.clamp(-p.max_velocity, p.max_velocity)
}
