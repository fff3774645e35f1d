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
//! two radii; with it about half of that (the search volume an eighth).
//!
//! **Overlaps.** A surface point inside another grain (the DEM's contact overlaps) is left
//! out ([`grain_sites`]).
//!
//! **Accuracy** (tests below; `tol.rs`): on a simple-cubic lattice of equal spheres the cells
//! converge to the cube `a³` with an rms error falling as `n^(-1.6)` (measured from 50 to 200
//! points; 7.9e-4 at 100); on a random monodisperse packing to the Laguerre cells of
//! [`super::voronoi`] (1.3e-3 at 100); the cells tile the box to rounding and eq. 9 holds to
//! the same error on a superellipsoid packing, whose `e_i` distribution converges about as
//! `n^(-1)` (sd 3 % above its 200-point value at 50 points, 1 % at 100).
//!
//! On the laboratory's 5000-grain G2/G3 specimens the lognormal `m` of the `e_i` converges as
//! ≈ `1/n` and `s` more slowly (order 0.7–0.85; likely from the cells of a grain's points that
//! reach into its neighbour near each contact as thin spikes, widening the distribution): at 200 points
//! `s` is ≈ 0.03–0.06 above its extrapolated limit (README of `reference/lab/analyse/`).
//!
//! **Cost** (5000 grains, one core): ≈ 13 s at 50 points per grain, ≈ 32 s at 100, ≈ 180 s at
//! 200 (one cell per point; the cost grows as `n²`–`n^2.5`); memory ≈ 40 MB at 50 points.
//! Single-threaded, so the volumes are the same bits on every run.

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
    let (sites, owner) = grain_sites(grains, n)?;
    let cells = power_cell_volumes(&sites, &vec![0.0; sites.len()], lo, hi);
    let mut v = vec![0.0; grains.len()];
    for (c, &o) in cells.iter().zip(&owner) {
        v[o as usize] += c;
    }
    Some(v)
}

/// The sites of [`set_voronoi_volumes`], world frame, and the grain of each: per grain its
/// centre, then those of its `n` surface points (`centre + q.rotate(p)`) that lie outside every
/// other grain. A point inside another grain (the overlap lens of a contact, the DEM's
/// overlaps) is left out: kept, it would claim a cone of the other grain's interior down to
/// its centre (it is nearer to those points than the other grain's own surface), an artefact
/// that only shrinks once the spacing resolves the lens; without them the cells of two
/// overlapping grains meet through the lens' rim, as the radical plane of two overlapping
/// spheres does. `None` as in [`set_voronoi_volumes`].
pub fn grain_sites(grains: &[(Shape, Vec3, Quat)], n: usize) -> Option<(Vec<Vec3>, Vec<u32>)> {
    let shapes: Option<Vec<Superellipsoid>> = grains.iter().map(|g| as_superellipsoid(&g.0)).collect();
    let shapes = shapes?;
    // the grains binned by centre, bins of the largest bounding diameter
    let rmax = grains.iter().map(|g| g.0.bounding_radius()).fold(0.0, f64::max);
    let h = 2.0 * rmax;
    let key = |p: Vec3| ((p.x / h).floor() as i64, (p.y / h).floor() as i64, (p.z / h).floor() as i64);
    let mut bins: std::collections::BTreeMap<(i64, i64, i64), Vec<usize>> = std::collections::BTreeMap::new();
    for (j, g) in grains.iter().enumerate() {
        bins.entry(key(g.1)).or_default().push(j);
    }
    let mut sites = Vec::with_capacity(grains.len() * (n + 1));
    let mut owner = Vec::with_capacity(grains.len() * (n + 1));
    for (i, ((_, c, q), s)) in grains.iter().zip(&shapes).enumerate() {
        sites.push(*c);
        owner.push(i as u32);
        let (kx, ky, kz) = key(*c);
        let mut near: Vec<usize> = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(b) = bins.get(&(kx + dx, ky + dy, kz + dz)) {
                        near.extend(b.iter().copied().filter(|&j| j != i && (grains[j].1 - *c).norm() <= grains[j].0.bounding_radius() + grains[i].0.bounding_radius()));
                    }
                }
            }
        }
        for p in surface_points(s, n) {
            let x = *c + q.rotate(p);
            if near.iter().all(|&j| !grains[j].0.contains_world(grains[j].1, grains[j].2, x)) {
                sites.push(x);
                owner.push(i as u32);
            }
        }
    }
    Some((sites, owner))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sampling of a sphere is the spherical Fibonacci lattice: every point on the sphere
    /// (|p| = r to rounding), and `z_k = r (2(k + ½)/n − 1)` to the grid's piecewise-linear
    /// inversion of the exact marginal (`sin φ` uniform; measured 2.9e-4 r). Wrong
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

    use super::super::tol;
    use super::super::voronoi::{laguerre_volumes, power_cell_volumes_with};
    use crate::rng::SplitMix;
    use curvdem_kernels::shape::Sphere;

    fn sphere(r: f64) -> Shape { Shape::Sphere(Sphere::new(r).unwrap()) }

    /// 64 G3-like superellipsoids (η ∈ [1, 1.3], ε ∈ [0.5, 1.4], equivalent diameters 0.7–0.85) on
    /// a jittered 4³ lattice of spacing 0.9 with random orientations (a few overlap), and their box.
    fn superellipsoid_packing(seed: u64) -> (Vec<(Shape, Vec3, Quat)>, Vec3, Vec3) {
        let mut rng = SplitMix::new(seed);
        let mut g = Vec::new();
        for x in 0..4 {
            for y in 0..4 {
                for z in 0..4 {
                    let (eta, eps) = (1.0 + 0.3 * rng.next(), 0.5 + 0.9 * rng.next());
                    let s = Superellipsoid::paper_family_with_diameter(0.7 + 0.15 * rng.next(), eta, eps).unwrap();
                    let c = Vec3::new(x as f64, y as f64, z as f64) * 0.9 + Vec3::new(rng.next(), rng.next(), rng.next()) * 0.03;
                    g.push((Shape::Superellipsoid(s), c, rng.quat()));
                }
            }
        }
        (g, Vec3::splat(-0.5), Vec3::splat(3.2))
    }

    /// Every surface site lies on its grain's posed surface (`F(q⁻¹(p − c)) = 0` to rounding:
    /// measured 5e-15) and outside every other grain, and each grain's sites start with its
    /// centre. Wrong variant caught: the
    /// points posed with the inverse rotation (`q.inverse_rotate`): off the surface by O(1).
    #[test]
    fn posed_sites_lie_on_the_surfaces() {
        let (g, _, _) = superellipsoid_packing(4);
        let n = 40;
        let (sites, owner) = grain_sites(&g, n).unwrap();
        let (mut worst, mut wrong): (f64, f64) = (0.0, 0.0);
        let mut dropped = 0;
        for (k, (s, c, q)) in g.iter().enumerate() {
            let Shape::Superellipsoid(se) = s else { unreachable!() };
            let mine: Vec<Vec3> = sites.iter().zip(&owner).filter(|(_, &o)| o as usize == k).map(|(p, _)| *p).collect();
            assert_eq!(mine[0], *c);
            dropped += n + 1 - mine.len();
            for p in &mine[1..] {
                worst = worst.max(se.implicit(q.inverse_rotate(*p - *c)).abs());
                let body = q.inverse_rotate(*p - *c);
                wrong = wrong.max(se.implicit(q.inverse_rotate(q.inverse_rotate(body))).abs());
                for (j, (sj, cj, qj)) in g.iter().enumerate() {
                    assert!(j == k || !sj.contains_world(*cj, *qj, *p), "a site of grain {k} inside grain {j}");
                }
            }
        }
        eprintln!("posed sites: {dropped} of {} points inside other grains left out", n * g.len());
        eprintln!("posed sites: worst |F| {worst:e}; inverse rotation {wrong:e}");
        assert!(worst < tol::SURFACE_RESIDUAL, "{worst}");
        assert!(wrong > 0.1, "{wrong}");
    }

    /// A simple-cubic lattice of 3³ equal spheres (r = 0.49 a), the box half a spacing beyond
    /// the outer centres: the exact cells are cubes `a³`. The sampled cells converge to them as
    /// `n^(-p)`: measured rms relative error 2.1e-3, 7.9e-4, 2.2e-4 at n = 50, 100, 200 (p = 1.6;
    /// 1.7 from 25 to 400). Wrong variant caught: merging `n` sites per grain instead of
    /// `n + 1` (the centre forgotten in the bookkeeping): rms error 1.5e-2, 19× the right one.
    #[test]
    fn lattice_cells_converge_to_the_cube() {
        let mut rng = SplitMix::new(1);
        let mut g = Vec::new();
        for x in 0..3 {
            for y in 0..3 {
                for z in 0..3 {
                    g.push((sphere(0.49), Vec3::new(x as f64, y as f64, z as f64), rng.quat()));
                }
            }
        }
        let (lo, hi) = (Vec3::splat(-0.5), Vec3::splat(2.5));
        let rms = |v: &[f64]| (v.iter().map(|x| (x - 1.0) * (x - 1.0)).sum::<f64>() / v.len() as f64).sqrt();
        let e: Vec<f64> = [50, 100, 200].iter().map(|&n| rms(&set_voronoi_volumes(&g, n, lo, hi).unwrap())).collect();
        let order = (e[0] / e[2]).log2() / 2.0;
        eprintln!("SC lattice: rms error {e:?}, order {order:.2}");
        assert!(e[1] < tol::LATTICE_RMS_100, "{e:?}");
        assert!(order > tol::LATTICE_ORDER_MIN, "{order}");
        // wrong variant: chunks of n
        let n = 100;
        let (sites, _) = grain_sites(&g, n).unwrap();
        let cells = power_cell_volumes(&sites, &vec![0.0; sites.len()], lo, hi);
        let wrong: Vec<f64> = cells.chunks(n).take(g.len()).map(|c| c.iter().sum()).collect();
        eprintln!("SC lattice, wrong merging: rms error {:e}", rms(&wrong));
        assert!(rms(&wrong) > 10.0 * e[1]);
    }

    /// A random monodisperse packing (40 spheres of r = 0.4 by random sequential addition in a
    /// 4³ box): set-Voronoi cells are the ordinary Voronoi cells of the centres, i.e. the
    /// Laguerre cells of [`laguerre_volumes`]; at n = 100 the largest relative difference per
    /// grain is measured 1.3e-3. Wrong variant caught: a security distance of `R` instead of
    /// `2R` (stopping too early): cells overlap, off by up to 9.6 %.
    #[test]
    fn random_monodisperse_cells_converge_to_laguerre() {
        let mut rng = SplitMix::new(3);
        let (lo, hi, r) = (Vec3::ZERO, Vec3::splat(4.0), 0.4);
        let mut c: Vec<Vec3> = Vec::new();
        while c.len() < 40 {
            let p = Vec3::new(r + rng.next() * (4.0 - 2.0 * r), r + rng.next() * (4.0 - 2.0 * r), r + rng.next() * (4.0 - 2.0 * r));
            if c.iter().all(|q| (*q - p).norm() > 2.0 * r) {
                c.push(p);
            }
        }
        let lag = laguerre_volumes(&c, &vec![r; c.len()], lo, hi);
        let g: Vec<_> = c.iter().map(|&p| (sphere(r), p, rng.quat())).collect();
        let n = 100;
        let v = set_voronoi_volumes(&g, n, lo, hi).unwrap();
        let worst = v.iter().zip(&lag).map(|(a, b)| (a / b - 1.0).abs()).fold(0.0, f64::max);
        eprintln!("random monodisperse: worst |V/V_laguerre − 1| {worst:e}");
        assert!(worst < tol::LAGUERRE_LIMIT_100, "{worst}");
        let (sites, _) = grain_sites(&g, n).unwrap();
        let cells = power_cell_volumes_with(&sites, &vec![0.0; sites.len()], lo, hi, |r| r);
        let wrong: Vec<f64> = cells.chunks(n + 1).map(|c| c.iter().sum()).collect();
        let wworst = wrong.iter().zip(&lag).map(|(a, b)| (a / b - 1.0).abs()).fold(0.0, f64::max);
        eprintln!("random monodisperse, security R: worst {wworst:e}");
        assert!(wworst > 10.0 * tol::LAGUERRE_LIMIT_100, "{wworst}");
    }

    /// A superellipsoid packing (`superellipsoid_packing`): the cells tile the box (measured
    /// ≤ 3e-15 relative) and eq. 9 holds to the same error, the solid-weighted mean of
    /// `e_i = V_cell/V_s − 1` being the global void ratio. The distribution converges in the
    /// points per grain: the solid-weighted sd of `e_i` is 0.4264, 0.4173, 0.4132 at n = 50,
    /// 100, 200 (the mean is eq. 9's, fixed); per-grain rms Δe_i 7.5e-3 from 100 to 200.
    /// Wrong variants caught: the unweighted mean of `e_i` for eq. 9 (off by 3 %); the grains
    /// posed with the inverse rotation (rms Δe_i 4.7e-2, 6× the 100 → 200 difference).
    #[test]
    fn superellipsoid_cells_tile_the_box_eq9_and_converge() {
        let (g, lo, hi) = superellipsoid_packing(7);
        let vbox = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
        let vs: Vec<f64> = g.iter().map(|x| x.0.volume()).collect();
        let svs: f64 = vs.iter().sum();
        let e = vbox / svs - 1.0;
        let stats = |v: &[f64]| {
            let ei: Vec<f64> = v.iter().zip(&vs).map(|(c, s)| c / s - 1.0).collect();
            let mean = ei.iter().zip(&vs).map(|(x, s)| x * s).sum::<f64>() / svs;
            let sd = (ei.iter().zip(&vs).map(|(x, s)| s * (x - mean) * (x - mean)).sum::<f64>() / svs).sqrt();
            (mean, sd, ei)
        };
        let runs: Vec<Vec<f64>> = [50, 100, 200].iter().map(|&n| set_voronoi_volumes(&g, n, lo, hi).unwrap()).collect();
        for (k, v) in runs.iter().enumerate() {
            let tiling = v.iter().sum::<f64>() / vbox - 1.0;
            let (mean, sd, _) = stats(v);
            eprintln!("superellipsoids n {}: tiling {tiling:e}, eq. 9 {:e}, mean {mean:.6}, sd {sd:.6}", [50, 100, 200][k], mean / e - 1.0);
            assert!(tiling.abs() < tol::TILING && (mean / e - 1.0).abs() < tol::TILING, "{tiling} {mean} {e}");
        }
        let (m200, s200, e200) = stats(&runs[2]);
        let (m100, s100, e100) = stats(&runs[1]);
        let (_, s50, _) = stats(&runs[0]);
        let rms = |a: &[f64], b: &[f64]| (a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>() / a.len() as f64).sqrt();
        eprintln!("convergence: |Δsd| 50→200 {:e}, 100→200 {:e}; rms Δe_i 100→200 {:e}; Δmean 100→200 {:e}", (s50 - s200).abs(), (s100 - s200).abs(), rms(&e100, &e200), (m100 - m200).abs());
        assert!((s100 - s200).abs() < tol::SD_CONVERGENCE_100 && rms(&e100, &e200) < tol::EI_CONVERGENCE_100);
        // wrong variants: the unweighted mean; the inverse rotation
        let unweighted = e200.iter().sum::<f64>() / e200.len() as f64;
        eprintln!("unweighted mean {unweighted} vs e {e}");
        assert!((unweighted / e - 1.0).abs() > 1e-3);
        let inv: Vec<_> = g.iter().map(|(s, c, q)| (*s, *c, q.conj())).collect();
        let (_, _, ewrong) = stats(&set_voronoi_volumes(&inv, 100, lo, hi).unwrap());
        eprintln!("inverse rotation: rms Δe_i {:e}", rms(&ewrong, &e200));
        assert!(rms(&ewrong, &e200) > 4.0 * rms(&e100, &e200));
    }
}
