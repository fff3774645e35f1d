//! Case 4, the description: the same dense packing — an FCC lattice of equal quartz spheres, every
//! nearest-neighbour pair overlapping by 5e-3 d (Hertz–Mindlin, μ = 0.5, no damping), held by
//! six plane walls that overlap the outer spheres by half that (without them the lattice
//! springs apart within a few tens of steps and the contacts are lost) — stepped a fixed
//! number of steps in the three codes, one core each, one after the other in one run. The walls
//! are the same in all three: Hertz–Mindlin half-spaces of the spheres' material with μ = 0.5
//! (curvdem `WallLaw::HertzMindlin`, YADE `Ig2_Wall_Sphere_ScGeom(hertzian=True)`, LIGGGHTS
//! `wall/gran model hertz`); they only hold the packing, and the contact count is checked at
//! the end.
//! Reported: ns per particle-step and per contact-step, and the ratios to curvdem.
//!
//! Timing excludes start-up: YADE is timed inside its script around `O.run(N, True)` after
//! warm-up steps; LIGGGHTS' own "Loop time" line of the measured `run`; curvdem around
//! `World::step`. A regular lattice is used because it is identical in all codes without an
//! exchange file and its contact count (12 per interior sphere) is known in closed form.

use curvdem_kernels::phys::ElasticMaterial;

/// Sphere diameter, m (the middle of the paper's 0.60–0.85 mm grading).
pub(super) const D: f64 = 0.7e-3;
/// Overlap of nearest neighbours as a fraction of d.
pub(super) const OVERLAP: f64 = 5e-3;
/// Density of the spheres, kg/m³.
pub(super) const DENSITY: f64 = 2650.0;

/// Lattice centres of `nx × ny × nz` FCC cells.
pub fn fcc(nx: usize, ny: usize, nz: usize) -> Vec<[f64; 3]> {
    let a = D * (1.0 - OVERLAP) * 2f64.sqrt();
    let basis = [[0.0, 0.0, 0.0], [0.5, 0.5, 0.0], [0.5, 0.0, 0.5], [0.0, 0.5, 0.5]];
    let mut v = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            for k in 0..nz {
                for b in &basis {
                    v.push([(i as f64 + b[0]) * a + D, (j as f64 + b[1]) * a + D, (k as f64 + b[2]) * a + D]);
                }
            }
        }
    }
    v
}

/// The box of the walls: the lattice's extent plus `d/2 − d·OVERLAP/2` on every side.
pub fn walls(p: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let g = D / 2.0 - 0.5 * OVERLAP * D;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for x in p {
        for k in 0..3 {
            lo[k] = lo[k].min(x[k] - g);
            hi[k] = hi[k].max(x[k] + g);
        }
    }
    (lo, hi)
}

/// Number of nearest-neighbour pairs of the FCC patch (counted directly).
pub fn fcc_pairs(p: &[[f64; 3]]) -> usize {
    let nn = D * (1.0 - OVERLAP);
    let mut n = 0;
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            let d2: f64 = (0..3).map(|k| (p[i][k] - p[j][k]).powi(2)).sum();
            if (d2.sqrt() - nn).abs() < 1e-3 * nn {
                n += 1;
            }
        }
    }
    n
}

/// One code's timing.
#[derive(Clone, Debug, PartialEq)]
pub struct Cost {
    /// Code.
    pub code: String,
    /// Particles.
    pub particles: usize,
    /// Contacts in the packing, as the code counts them.
    pub contacts: usize,
    /// Steps timed.
    pub steps: usize,
    /// Seconds for those steps.
    pub seconds: f64,
}

impl Cost {
    /// ns per particle-step.
    pub fn ns_particle_step(&self) -> f64 {
        self.seconds * 1e9 / (self.particles * self.steps) as f64
    }
    /// ns per contact-step.
    pub fn ns_contact_step(&self) -> f64 {
        self.seconds * 1e9 / (self.contacts.max(1) * self.steps) as f64
    }
}

/// The material of the spheres and the walls.
pub(super) fn material() -> ElasticMaterial {
    ElasticMaterial::QUARTZ
}

/// The packing must stay dense through the timed steps: the walls differ between the codes
/// (and may let a few edge contacts open), and a loss below 1 % changes the cost per
/// contact-step by less than 1 %.
pub const CONTACT_LOSS_REL: f64 = 0.01;
