//! Specimen generation, the paper's step (a): particles with random positions and orientations
//! in a cubical box, without overlaps.
//!
//! A random packing without overlaps cannot be generated directly at the paper's initial void
//! ratio 0.6 (solid fraction 0.625): random sequential addition of spheres jams near a solid
//! fraction of 0.38 (void ratio ≈ 1.6), and bounding spheres of elongated grains fill even less.
//! We therefore generate a *gas*: bounding spheres placed by random sequential addition at a
//! bounding-sphere packing fraction `gas_fraction` (default 0.25, void ratio 3 for spheres), and
//! the preparation protocol ([`crate::protocol`]) then moves the six frictionless walls
//! in until the box void ratio is 0.6 before cycling to equilibrium.
//!
//! Groups (paper Table 1): G1 spheres; G2 ellipsoids with aspect ratio `η = rz/rx` uniform in
//! [1.0, 1.5], ε = 1; G3 superellipsoids with η uniform in [1.0, 1.5] and ε uniform in
//! [0.5, 1.4]. The paper gives the ranges, not the distributions inside them; uniform is our
//! choice. Sizes: each grain's volume-equivalent diameter is drawn from the [`Gsd`].

use crate::error::{Error, Result};
use crate::gsd::Gsd;
use crate::rng::Rng;
use crate::shapes;
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// A particle group of the paper's Table 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Group {
    /// Spheres.
    G1,
    /// Ellipsoids, η in [1.0, 1.5], ε = 1.
    G2,
    /// Superellipsoids, η in [1.0, 1.5], ε in [0.5, 1.4].
    G3,
}

impl Group {
    /// Parses `G1`, `G2`, `G3` (case-insensitive).
    pub fn parse(s: &str) -> Result<Group> {
        match s.to_ascii_uppercase().as_str() {
            "G1" => Ok(Group::G1),
            "G2" => Ok(Group::G2),
            "G3" => Ok(Group::G3),
            _ => Err(Error::input("group", format!("must be G1, G2 or G3, got `{s}`"))),
        }
    }
    /// `G1`, `G2`, `G3`.
    pub fn name(self) -> &'static str {
        match self {
            Group::G1 => "G1",
            Group::G2 => "G2",
            Group::G3 => "G3",
        }
    }
    /// The (η, ε) ranges of Table 1.
    pub fn shape_ranges(self) -> ((f64, f64), (f64, f64)) {
        match self {
            Group::G1 => ((1.0, 1.0), (1.0, 1.0)),
            Group::G2 => ((1.0, 1.5), (1.0, 1.0)),
            Group::G3 => ((1.0, 1.5), (0.5, 1.4)),
        }
    }
}

/// One generated particle.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Grain {
    /// Shape (body frame).
    pub shape: Shape,
    /// Centre, m.
    pub position: Vec3,
    /// Orientation, body → world.
    pub orientation: Quat,
    /// Volume, m³.
    pub volume: f64,
    /// Radius of the smallest centred sphere containing the shape, m.
    pub bounding_radius: f64,
}

impl Grain {
    /// Volume-equivalent diameter `(6V/π)^(1/3)`, m.
    pub fn equivalent_diameter(&self) -> f64 { (6.0 * self.volume / std::f64::consts::PI).cbrt() }
}

/// A generated specimen: grains inside the axis-aligned box `[lo, hi]`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Specimen {
    /// The grains.
    pub grains: Vec<Grain>,
    /// Box corner with the smallest coordinates (the inner faces of the walls), m.
    pub lo: Vec3,
    /// Box corner with the largest coordinates, m.
    pub hi: Vec3,
}

impl Specimen {
    /// Total solid volume, m³.
    pub fn solid_volume(&self) -> f64 { self.grains.iter().map(|g| g.volume).sum() }
    /// Box volume, m³.
    pub fn box_volume(&self) -> f64 {
        let e = self.hi - self.lo;
        e.x * e.y * e.z
    }
    /// Box void ratio `V_box / V_s − 1`.
    pub fn void_ratio(&self) -> f64 { self.box_volume() / self.solid_volume() - 1.0 }
    /// Number-mean radius r0 of the volume-equivalent spheres, m.
    pub fn mean_radius(&self) -> f64 {
        self.grains.iter().map(|g| 0.5 * g.equivalent_diameter()).sum::<f64>() / self.grains.len() as f64
    }
    /// The largest pair overlap of bounding spheres and wall overlap (≤ 0 when none), m.
    pub fn max_bounding_overlap(&self) -> f64 {
        let mut worst = f64::NEG_INFINITY;
        for (i, a) in self.grains.iter().enumerate() {
            for b in &self.grains[i + 1..] {
                let d = (a.position - b.position).norm();
                worst = worst.max(a.bounding_radius + b.bounding_radius - d);
            }
            for k in 0..3 {
                worst = worst.max(a.bounding_radius - (a.position[k] - self.lo[k]));
                worst = worst.max(a.bounding_radius - (self.hi[k] - a.position[k]));
            }
        }
        worst
    }
}

/// What to generate.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpecimenConfig {
    /// Particle group (Table 1).
    pub group: Group,
    /// Number of particles.
    pub particles: usize,
    /// Size distribution (volume-equivalent diameters).
    pub gsd: Gsd,
    /// Packing fraction of the bounding spheres in the generated gas, in (0, 0.3].
    pub gas_fraction: f64,
    /// RNG seed.
    pub seed: u64,
}

impl SpecimenConfig {
    /// The paper's defaults for a group: Ottawa 20–30, gas fraction 0.25, seed 1.
    pub fn paper(group: Group, particles: usize) -> Self {
        SpecimenConfig { group, particles, gsd: Gsd::ottawa_20_30(), gas_fraction: DEFAULT_GAS_FRACTION, seed: 1 }
    }
}

/// Default bounding-sphere packing fraction of the gas: well below the random-sequential-addition
/// jamming limit (≈ 0.38), so that placement needs few attempts per grain.
pub const DEFAULT_GAS_FRACTION: f64 = 0.25;
/// Largest accepted gas fraction: above it random sequential addition slows down sharply.
pub const MAX_GAS_FRACTION: f64 = 0.30;
/// Placement attempts per grain before generation gives up with an error.
pub const MAX_ATTEMPTS_PER_GRAIN: usize = 100_000;

/// Draws one grain shape of `group` with volume-equivalent diameter `d`.
pub fn draw_shape(group: Group, d: f64, rng: &mut Rng) -> Result<Shape> {
    let ((eta_lo, eta_hi), (eps_lo, eps_hi)) = group.shape_ranges();
    match group {
        Group::G1 => Ok(Shape::Sphere(Sphere::new(0.5 * d)?)),
        _ => {
            let eta = if eta_hi > eta_lo { rng.range(eta_lo, eta_hi) } else { eta_lo };
            let eps = if eps_hi > eps_lo { rng.range(eps_lo, eps_hi) } else { eps_lo };
            // Volume scales with r³ at fixed (η, ε): find r from the unit-r volume.
            let unit = Superellipsoid::paper_family(1.0, eta, eps)?;
            let v1 = shapes::volume(&Shape::Superellipsoid(unit));
            let v = std::f64::consts::PI * d * d * d / 6.0;
            let r = (v / v1).cbrt();
            Ok(Shape::Superellipsoid(Superellipsoid::paper_family(r, eta, eps)?))
        }
    }
}

/// Generates a specimen: shapes and sizes first, then random sequential addition of the
/// bounding spheres (largest first) in a cube sized for `gas_fraction`, random orientations.
pub fn generate(cfg: &SpecimenConfig) -> Result<Specimen> {
    cfg.gsd.validate()?;
    if cfg.particles == 0 {
        return Err(Error::range("particles", 0, "1 <= particles"));
    }
    if !(cfg.gas_fraction > 0.0 && cfg.gas_fraction <= MAX_GAS_FRACTION) {
        return Err(Error::range("gas_fraction", cfg.gas_fraction, format!("0 < gas_fraction <= {MAX_GAS_FRACTION}")));
    }
    let mut rng = Rng::new(cfg.seed);
    let mut grains: Vec<Grain> = Vec::with_capacity(cfg.particles);
    for _ in 0..cfg.particles {
        let d = cfg.gsd.sample(&mut rng);
        let shape = draw_shape(cfg.group, d, &mut rng)?;
        grains.push(Grain {
            shape,
            position: Vec3::ZERO,
            orientation: rng.rotation(),
            volume: shapes::volume(&shape),
            bounding_radius: shapes::bounding_radius(&shape),
        });
    }
    let vb: f64 = grains.iter().map(|g| 4.0 / 3.0 * std::f64::consts::PI * g.bounding_radius.powi(3)).sum();
    let rmax = grains.iter().map(|g| g.bounding_radius).fold(0.0, f64::max);
    let side = (vb / cfg.gas_fraction).cbrt().max(2.0 * rmax * 1.000_001);
    // Largest first: small grains fill the gaps that remain.
    let mut order: Vec<usize> = (0..grains.len()).collect();
    order.sort_by(|&a, &b| grains[b].bounding_radius.total_cmp(&grains[a].bounding_radius).then(a.cmp(&b)));
    let mut hash = SpatialHash::new(side, 2.0 * rmax);
    for &i in &order {
        let r = grains[i].bounding_radius;
        let mut placed = false;
        for _ in 0..MAX_ATTEMPTS_PER_GRAIN {
            let p = rng.in_box(Vec3::splat(r), Vec3::splat(side - r));
            if hash.free(p, r, &grains) {
                grains[i].position = p;
                hash.insert(i, p);
                placed = true;
                break;
            }
        }
        if !placed {
            return Err(Error::not_reached(
                "specimen",
                format!("could not place grain {i} without overlap after {MAX_ATTEMPTS_PER_GRAIN} attempts: lower gas_fraction (now {})", cfg.gas_fraction),
            ));
        }
    }
    Ok(Specimen { grains, lo: Vec3::ZERO, hi: Vec3::splat(side) })
}

/// A uniform grid of buckets for overlap queries during placement.
struct SpatialHash {
    cell: f64,
    n: usize,
    buckets: Vec<Vec<usize>>,
}

impl SpatialHash {
    fn new(side: f64, cell: f64) -> Self {
        let n = ((side / cell).floor() as usize).clamp(1, 256);
        let cell = side / n as f64;
        SpatialHash { cell, n, buckets: vec![Vec::new(); n * n * n] }
    }
    fn idx(&self, p: Vec3) -> [usize; 3] {
        let f = |x: f64| ((x / self.cell).floor().max(0.0) as usize).min(self.n - 1);
        [f(p.x), f(p.y), f(p.z)]
    }
    fn insert(&mut self, i: usize, p: Vec3) {
        let [a, b, c] = self.idx(p);
        self.buckets[(a * self.n + b) * self.n + c].push(i);
    }
    /// True when a sphere of radius `r` at `p` overlaps no placed bounding sphere. The cell is at
    /// least the largest bounding diameter, so neighbours lie in the 27 surrounding cells.
    fn free(&self, p: Vec3, r: f64, grains: &[Grain]) -> bool {
        let [a, b, c] = self.idx(p);
        let lo = |x: usize| x.saturating_sub(1);
        let hi = |x: usize| (x + 1).min(self.n - 1);
        for ia in lo(a)..=hi(a) {
            for ib in lo(b)..=hi(b) {
                for ic in lo(c)..=hi(c) {
                    for &j in &self.buckets[(ia * self.n + ib) * self.n + ic] {
                        let g = &grains[j];
                        let s = r + g.bounding_radius;
                        if (g.position - p).norm2() < s * s { return false; }
                    }
                }
            }
        }
        true
    }
}
