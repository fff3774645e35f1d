//! Box walls: six rigid planes, fixed, velocity-driven, strain-rate-driven or
//! stress-controlled (servo). This is the only wall controller of the project: the laboratory
//! and the cross-code harness drive walls through [`WallControl`].
//!
//! Wall `k` of a box: `0` x-min, `1` x-max, `2` y-min, `3` y-max, `4` z-min, `5` z-max. Each
//! plane's normal points into the box. A wall moves along its normal with the *inward* speed
//! `velocity` (m/s, positive towards the particles).
//!
//! **Strain rate.** [`WallControl::StrainRate`]`(ε̇)` moves the wall inward at `½ ε̇ H`, `H`
//! the distance to the opposite wall at the start of the step: with both walls of an axis so
//! driven, `−d ln H/dt = ε̇` (true strain rate, compression positive), to first order in `ε̇ Δt`.
//!
//! **Stress servo** (Zhao et al. 2015's numerical servo, as in PFC, with an integral term):
//! with the wall's measured stress `σ = F/A` (`F` the total normal force the particles exert
//! on it, `A` its current area from the other walls), the target `σ₀`, the sum `k_w` of the
//! wall's contact normal stiffnesses and the time step `Δt`,
//!
//! `v_P = G (σ₀ − σ)`, `G = α A / (k_w Δt)`;  `v_I ← clamp(v_I + γ v_P, ±v_max)`;
//! `v = clamp(v_P + v_I, ±v_max)`.
//!
//! `α ∈ (0, 1]` is the relaxation factor (default 0.5): with `α = 1` one step would remove the
//! whole stress error if the contacts were linear springs. With `γ = 0` (the default) this is
//! the proportional servo of the paper's reference, which must hold a stress error
//! `σ − σ₀ = v k_w Δt/(α A)` to move the wall at speed `v`: when a lateral wall follows a
//! dilating specimen at the speed the imposed strain rate causes, that is a bias of a few
//! per cent (measured 2.2 % on 216 spheres, 6.5–9.1 % on 1000 at 0.02/s, 4.6–6.8 % on 5000 at
//! 0.01/s with the former laboratory servo). The integral term `v_I`
//! learns that speed — the role of YADE's velocity memory in `TriaxialStressController` — so
//! that the mean error vanishes for a steady wall speed; `γ` is its gain per step
//! (`1/(α γ)` steps is its time constant on a stiff linear wall). With no contact (`k_w = 0`)
//! the wall approaches at `v_max` and `v_I` is held.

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
    /// Servo-controlled to the given normal stress, Pa (compression positive), in [0, inf).
    Stress(f64),
    /// Driven at the given true strain rate of its axis, 1/s (positive compresses): inward
    /// speed `½ ε̇ H`, `H` the current distance to the opposite wall.
    StrainRate(f64),
}

/// Servo constants (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ServoParams {
    /// Relaxation factor α, in (0, 1].
    pub alpha: f64,
    /// Largest wall speed, m/s, in (0, inf).
    pub max_velocity: f64,
    /// Integral gain γ per step, in [0, 1] (0: proportional servo).
    #[cfg_attr(feature = "serde", serde(default))]
    pub integral: f64,
}

/// Defaults: α = 0.5; `v_max` = 0.01 m/s, which moves a wall ≈ 1e-6 m per step at the paper's
/// scaled density (Δt ≈ 1e-4 s), well below the overlap watchdog's limit for 0.3 mm grains;
/// γ = 0 (proportional).
impl Default for ServoParams {
    fn default() -> Self { ServoParams { alpha: 0.5, max_velocity: 0.01, integral: 0.0 } }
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
    /// The stress servo's integral term `v_I`, m/s (0 unless [`ServoParams::integral`] > 0).
    #[cfg_attr(feature = "serde", serde(default))]
    pub servo_integral: f64,
}

impl Wall {
    /// A fixed wall on `plane`.
    pub fn new(plane: Plane) -> Self {
        Wall { plane, control: WallControl::Fixed, velocity: 0.0, force: 0.0, stiffness: 0.0, contacts: 0, displacement: 0.0, servo_integral: 0.0 }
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
/// contact stiffness `kw`, step `dt`; updates the integral term `integral` (module docs).
#[inline]
pub fn servo_velocity(p: &ServoParams, target: f64, sigma: f64, area: f64, kw: f64, dt: f64, integral: &mut f64) -> f64 {
    let vmax = p.max_velocity;
    if !(kw > 0.0) {
        return if target > sigma { vmax } else { 0.0 };
    }
    let vp = p.alpha * area / (kw * dt) * (target - sigma);
    if p.integral > 0.0 {
        *integral = (*integral + p.integral * vp).clamp(-vmax, vmax);
    }
    (vp + *integral).clamp(-vmax, vmax)
}

/// The inward speed of a wall driven at true strain rate `rate` (1/s) whose axis is `height`
/// long: `½ rate · height`.
#[inline]
pub fn strain_rate_velocity(rate: f64, height: f64) -> f64 { 0.5 * rate * height }
