//! The set-Voronoi tessellation of convex grains in a box (Schaller et al. 2013, Phil. Mag. 93,
//! 3993–4017), for the local void ratio of Fig. 7 with superellipsoids.
//!
//! The set-Voronoi cell of grain `i` is the set of points closer to the surface of grain `i`
//! than to the surface of any other grain. As Schaller et al. do, it is approximated by
//! sampling: `n` points on each grain's surface, the ordinary Voronoi diagram of all the
//! points (of the same and of other grains) clipped to the box — the world's walls, as for the
//! spheres ([`super::voronoi`]): a cell next to a wall ends on it, the void between grains and
//! walls goes to the nearest grain and the cells tile the box — and the cells of each grain's
//! points merged. The Voronoi cells are the power cells of [`super::voronoi`] with zero weights
//! (the same clipping, neighbour grid and security radius: a point at distance `d ≥ 2R` cannot
//! cut a cell of reach `R`).
//!
//! **Surface sampling** ([`surface_points`]): a Fibonacci lattice of the unit square
//! `((k + ½)/n, frac(k g))`, `g = (√5 − 1)/2`, mapped to `(φ, θ)` by the inverse of the
//! surface-area distribution of the parametrisation `R(θ, φ)` (`Superellipsoid::point`):
//! the area element `|R_θ × R_φ|` tabulated at the midpoints of a `2·GRID × 4·GRID` grid (the
//! octant symmetry of the surface: one octant evaluated), `φ` drawn from its marginal and `θ`
//! from its row, both piecewise linear. For a sphere this is the spherical Fibonacci lattice
//! (`sin φ` uniform, `θ` uniform); for other shapes the points are area-uniform up to the
//! midpoint rule of the grid (near the edges of ε < 1 shapes, where the area element has an
//! integrable singularity, the outermost strip of cells gets up to 30 % fewer points).
//! Deterministic: the same shape and `n` give the same points. Posed in the world frame by the
//! grain's orientation (body → world) and centre.
//!
//! **The centre as a site.** Each grain's centre is added as one more point of the grain.
//! Its cell lies inside the grain (a point on or outside the surface is within half a sample
//! spacing of a surface point, and the centre is an inradius away), so it only takes space
//! the grain's own points would have had, except for the tips of the cells of other grains'
//! points that the sampling lets reach into a grain at a contact, which it shortens (the exact
//! set-Voronoi cell contains the grain). Its reason is cost: without it the cell of each
//! surface point is a cone to the centre, of reach one grain radius, and the security radius
//! two radii; with it half of that (measured: see [`super::tol`], the convergence checks).
//!
//! **Accuracy** (tests below; `tol.rs`): on a simple-cubic lattice of equal spheres the cells
//! converge to the cube `a³` with an error falling as `n^(-1)` (the square of the sample
//! spacing); on a random monodisperse packing to the Laguerre cells of [`super::voronoi`]; the
//! cells tile the box to rounding and eq. 9 holds to the same error on a superellipsoid packing.
//!
//! **Cost**: one cell per sample point, ≈ 30 µs each at `n = 200` on the laboratory's packings
//! (see the README of `reference/lab/analyse/` for the 5000-grain timings); single-threaded, so
//! the volumes are the same bits on every machine with the same floating point.

use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

use super::voronoi::power_cell_volumes;

/// The method's name in the Fig. 7 outputs.
pub const METHOD: &str = "set-voronoi";

/// Cells per octant and angle of the area-element table (32 × 32 evaluations per grain).
const GRID: usize = 32;

/// `frac(k g)` step of the Fibonacci lattice: the golden ratio's fractional part.
const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// The surface of a grain as a superellipsoid, or `None` for a shape that is not one (a
/// capsule). A sphere is the superellipsoid with equal axes and ε1 = ε2 = 1.
pub fn as_superellipsoid(s: &Shape) -> Option<Superellipsoid> {
    match s {
        Shape::Sphere(sp) => Some(Superellipsoid { rx: sp.radius, ry: sp.radius, rz: sp.radius, eps1: 1.0, eps2: 1.0 }),
        Shape::Superellipsoid(se) => Some(*se),
        _ => None,
    }
}

/// Inverts a piecewise-linear CDF given by its cell masses `m` (on cells `[a0 + k Δ, a0 + (k+1) Δ]`)
/// at the fraction `u ∈ [0, 1)` of the total: `(value, cell)`.
fn invert(m: &[f64], total: f64, a0: f64, delta: f64, u: f64) -> (f64, usize) {
    let target = u * total;
    let mut acc = 0.0;
    for (k, &mk) in m.iter().enumerate() {
        if acc + mk > target || k == m.len() - 1 {
            let f = if mk > 0.0 { ((target - acc) / mk).clamp(0.0, 1.0) } else { 0.5 };
            return (a0 + (k as f64 + f) * delta, k);
        }
        acc += mk;
    }
    unreachable!("m is not empty")
}

/// `n` points on the surface of `s`, body frame, roughly area-uniform (module documentation).
pub fn surface_points(s: &Superellipsoid, n: usize) -> Vec<Vec3> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (dp, dt) = (FRAC_PI_2 / GRID as f64, FRAC_PI_2 / GRID as f64);
    // the area element on one octant, θ, φ ∈ (0, π/2)
    let mut oct = vec![0.0; GRID * GRID]; // [p][t]
    for p in 0..GRID {
        for t in 0..GRID {
            let d = s.param_derivatives((t as f64 + 0.5) * dt, (p as f64 + 0.5) * dp);
            oct[p * GRID + t] = d.r_t.cross(d.r_p).norm() * dt * dp;
        }
    }
    // mirrored: φ cells k = 0..2G over (−π/2, π/2), θ cells over (−π, π)
    let row = |k: usize| if k < GRID { GRID - 1 - k } else { k - GRID };
    let col = |k: usize| match k / GRID {
        0 => k,                    // θ ∈ (−π, −π/2): π + θ
        1 => 2 * GRID - 1 - k,     // (−π/2, 0): −θ
        2 => k - 2 * GRID,         // (0, π/2)
        _ => 4 * GRID - 1 - k,     // (π/2, π): π − θ
    };
    let theta_row = |p: usize| -> Vec<f64> { (0..4 * GRID).map(|k| oct[row(p) * GRID + col(k)]).collect() };
    let marg: Vec<f64> = (0..2 * GRID).map(|p| (0..GRID).map(|t| oct[row(p) * GRID + t]).sum::<f64>()).collect();
    let total: f64 = marg.iter().sum();
    let rows: Vec<Vec<f64>> = (0..2 * GRID).map(theta_row).collect();
    let sums: Vec<f64> = rows.iter().map(|r| r.iter().sum()).collect();
    (0..n)
        .map(|k| {
            let u = (k as f64 + 0.5) / n as f64;
            let v = (k as f64 * GOLDEN).fract();
            let (phi, p) = invert(&marg, total, -FRAC_PI_2, dp, u);
            let (theta, _) = invert(&rows[p], sums[p], -PI, dt, v);
            s.point(theta, phi)
        })
        .collect()
}

/// The set-Voronoi cell volume of every grain `(shape, centre, orientation)` in the box
/// `[lo, hi]` with `n` surface points per grain, m³; `None` when a grain is not a
/// superellipsoid or sphere ([`as_superellipsoid`]). The volumes sum to the box.
pub fn set_voronoi_volumes(grains: &[(Shape, Vec3, Quat)], n: usize, lo: Vec3, hi: Vec3) -> Option<Vec<f64>> {
    let shapes: Option<Vec<Superellipsoid>> = grains.iter().map(|g| as_superellipsoid(&g.0)).collect();
    let shapes = shapes?;
    let mut sites = Vec::with_capacity(grains.len() * (n + 1));
    for ((_, c, q), s) in grains.iter().zip(&shapes) {
        sites.push(*c);
        sites.extend(surface_points(s, n).into_iter().map(|p| *c + q.rotate(p)));
    }
    let cells = power_cell_volumes(&sites, &vec![0.0; sites.len()], lo, hi);
    Some(cells.chunks(n + 1).map(|c| c.iter().sum()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sampling of a sphere is the spherical Fibonacci lattice: every point on the sphere
    /// (|p| = r to rounding), and `z_k = r (1 − 2(k + ½)/n)` to the grid's piecewise-linear
    /// inversion of the exact marginal (`sin φ` uniform; measured 4e-16 relative). Wrong
    /// variant caught: `φ` uniform (the parametric grid without the area element) puts z_k
    /// 0.2 r away near the equator.
    #[test]
    fn sphere_sampling_is_the_fibonacci_lattice() {
        let r = 0.7;
        let s = Superellipsoid { rx: r, ry: r, rz: r, eps1: 1.0, eps2: 1.0 };
        let n = 300;
        let p = surface_points(&s, n);
        let mut worst: f64 = 0.0;
        for (k, x) in p.iter().enumerate() {
            assert!((x.norm() / r - 1.0).abs() < 1e-15, "{x:?}");
            worst = worst.max((x.z / r + (1.0 - 2.0 * (k as f64 + 0.5) / n as f64)).abs());
        }
        eprintln!("Fibonacci z: worst deviation {worst:e} r");
        assert!(worst < super::super::tol::FIBONACCI_Z, "{worst}");
        let wrong = (0..n).map(|k| (-std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * (k as f64 + 0.5) / n as f64).sin()).zip(0..n).map(|(z, k)| (z + (1.0 - 2.0 * (k as f64 + 0.5) / n as f64)).abs()).fold(0.0, f64::max);
        assert!(wrong > 0.1, "{wrong}");
    }
}
