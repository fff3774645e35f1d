//! The radical (Laguerre) tessellation of spheres in a box, for the local void ratio of Fig. 7,
//! and the power-cell clipping it is built on, which [`super::set_voronoi`] runs with zero
//! weights (the ordinary Voronoi diagram of the surface points of non-spherical grains).
//!
//! The cell of sphere `i` (centre `c_i`, radius `r_i`) is the set of points whose power
//! distance `|x − c_i|² − r_i²` is the smallest, inside the box `[lo, hi]` (the walls: a cell
//! next to a wall ends on it, so the void between the grains and the walls is given to the
//! nearest grains and the cells tile the box exactly). Against sphere `j` at distance `d` the
//! cell is the half-space `2 x·(c_j − c_i) ≤ |c_j|² − |c_i|² + r_i² − r_j²`, whose plane lies at
//! `t = (d² + r_i² − r_j²)/(2d)` from `c_i` along `c_j − c_i` (Aurenhammer 1987).
//!
//! **Construction** ([`power_cell_volumes`]). The box, as a polyhedron of outward-oriented
//! polygons, is clipped by the half-space of the other spheres in order of distance (a
//! polygon clip per face, the new cap face ordered by angle about the plane normal; a plane
//! that misses every vertex leaves the cell as it is). Security: a sphere at distance `d`
//! cannot cut a cell whose vertices all lie within `R` of `c_i` once `t ≥ R`, which holds for
//! every `d ≥ R + sqrt(R² + r_max² − r_min²)`; the clipping stops at the first sphere that far
//! (`R` only shrinks as the cell is clipped), and the candidates are gathered from a grid of
//! about four sites per bin in shells of growing radius until one covers that bound. The
//! volume is `Σ_faces Σ_fan v_0·(v_k × v_{k+1})/6`. Stopping at the bound skips only planes
//! that would leave the cell unchanged, so the volumes are the same bits as clipping by every
//! sphere within it (checked: the committed G1-5000 Fig. 7 values, 16 states, unchanged).
//!
//! **Checks** (`tests` below): a simple-cubic lattice (every cell `a³`), the interior cells of a
//! body-centred cubic lattice (`a³/2`, truncated octahedra), two spheres of different radii
//! (the radical plane at `t`), and a random polydisperse packing whose cells sum to the box
//! (measured relative error 7.8e-16) — which makes eq. 9 of the paper (the solid-weighted mean
//! of the local void ratios equals the global void ratio) hold to the same error.

use curvdem_kernels::Vec3;

/// The method's name in the Fig. 7 outputs.
pub const METHOD: &str = "laguerre";

/// Points within this fraction of the box diagonal from a clipping plane count as on it.
const ON_PLANE: f64 = 1e-12;

type Poly = Vec<Vec<Vec3>>;

fn cross(a: Vec3, b: Vec3) -> Vec3 { Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x) }

/// The box as six outward-oriented quadrilaterals.
fn box_poly(lo: Vec3, hi: Vec3) -> Poly {
    let v = |x: bool, y: bool, z: bool| Vec3::new(if x { hi.x } else { lo.x }, if y { hi.y } else { lo.y }, if z { hi.z } else { lo.z });
    let (f, t) = (false, true);
    vec![
        vec![v(f, f, f), v(f, f, t), v(f, t, t), v(f, t, f)], // x = lo, normal −x
        vec![v(t, f, f), v(t, t, f), v(t, t, t), v(t, f, t)], // x = hi
        vec![v(f, f, f), v(t, f, f), v(t, f, t), v(f, f, t)], // y = lo
        vec![v(f, t, f), v(f, t, t), v(t, t, t), v(t, t, f)], // y = hi
        vec![v(f, f, f), v(f, t, f), v(t, t, f), v(t, f, f)], // z = lo
        vec![v(f, f, t), v(t, f, t), v(t, t, t), v(f, t, t)], // z = hi
    ]
}

/// Clips `p` to `{x : n·x ≤ b}` (`n` unit) in place; `eps` is the on-plane tolerance. Returns
/// whether anything changed (a plane with every vertex within `eps` of its inside leaves `p`
/// as it is).
fn clip(p: &mut Poly, n: Vec3, b: f64, eps: f64) -> bool {
    let d = |x: Vec3| n.dot(x) - b;
    if p.iter().all(|f| f.iter().all(|&x| d(x) <= eps)) {
        return false;
    }
    let mut out: Poly = Vec::with_capacity(p.len() + 1);
    let mut cap: Vec<Vec3> = Vec::new();
    for f in p.iter() {
        let mut g = Vec::with_capacity(f.len() + 2);
        for k in 0..f.len() {
            let (a, c) = (f[k], f[(k + 1) % f.len()]);
            let (da, dc) = (d(a), d(c));
            if da <= eps {
                g.push(a);
                if da >= -eps {
                    cap.push(a);
                }
            }
            if (da > eps && dc < -eps) || (da < -eps && dc > eps) {
                let x = a + (c - a) * (da / (da - dc));
                g.push(x);
                cap.push(x);
            }
        }
        if g.len() >= 3 {
            out.push(g);
        }
    }
    // the cap: the points on the plane, ordered counter-clockwise about n (none when a face
    // already lies on the plane)
    let face_on_plane = p.iter().any(|f| f.iter().all(|&x| d(x).abs() <= eps));
    if cap.len() >= 3 && !face_on_plane {
        let centre = cap.iter().fold(Vec3::ZERO, |s, &x| s + x) * (1.0 / cap.len() as f64);
        let u0 = if n.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
        let u = cross(n, u0);
        let u = u * (1.0 / u.norm());
        let w = cross(n, u);
        let mut pts: Vec<(f64, Vec3)> = cap.iter().map(|&x| ((x - centre).dot(w).atan2((x - centre).dot(u)), x)).collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut ring: Vec<Vec3> = Vec::with_capacity(pts.len());
        for (_, x) in pts {
            if ring.last().is_none_or(|&l: &Vec3| (x - l).norm() > eps) {
                ring.push(x);
            }
        }
        while ring.len() > 1 && (ring[0] - ring[ring.len() - 1]).norm() <= eps {
            ring.pop();
        }
        if ring.len() >= 3 {
            out.push(ring);
        }
    }
    *p = out;
    true
}

/// Volume of an outward-oriented closed polyhedron.
fn volume(p: &Poly) -> f64 {
    p.iter().map(|f| (1..f.len() - 1).map(|k| f[0].dot(cross(f[k], f[k + 1]))).sum::<f64>()).sum::<f64>() / 6.0
}

/// The largest distance from `c` to a vertex of `p`.
fn reach(p: &Poly, c: Vec3) -> f64 { p.iter().flatten().map(|&x| (x - c).norm()).fold(0.0, f64::max) }

/// The sites binned on a uniform grid of spacing `h` over the box (compressed rows: the sites
/// of bin `k` are `order[start[k]..start[k + 1]]`, in index order). A site outside the box
/// falls in the nearest bin; the clamp only brings sites closer, so a scan of the bins within
/// `⌈D/h⌉` of a site still finds every site within `D` of it.
struct Grid {
    lo: Vec3,
    h: f64,
    dims: [usize; 3],
    start: Vec<usize>,
    order: Vec<u32>,
}

impl Grid {
    fn new(sites: &[Vec3], lo: Vec3, ext: Vec3, h: f64) -> Grid {
        let dims = [((ext.x / h) as usize + 1).max(1), ((ext.y / h) as usize + 1).max(1), ((ext.z / h) as usize + 1).max(1)];
        let mut g = Grid { lo, h, dims, start: vec![0; dims[0] * dims[1] * dims[2] + 1], order: vec![0; sites.len()] };
        let keys: Vec<usize> = sites.iter().map(|&p| g.key(g.bin(p))).collect();
        for &k in &keys {
            g.start[k + 1] += 1;
        }
        for k in 0..g.start.len() - 1 {
            g.start[k + 1] += g.start[k];
        }
        let mut fill = g.start.clone();
        for (i, &k) in keys.iter().enumerate() {
            g.order[fill[k]] = i as u32;
            fill[k] += 1;
        }
        g
    }
    fn bin(&self, p: Vec3) -> [usize; 3] {
        let f = |x: f64, l: f64, d: usize| (((x - l) / self.h).max(0.0) as usize).min(d - 1);
        [f(p.x, self.lo.x, self.dims[0]), f(p.y, self.lo.y, self.dims[1]), f(p.z, self.lo.z, self.dims[2])]
    }
    fn key(&self, k: [usize; 3]) -> usize { (k[2] * self.dims[1] + k[1]) * self.dims[0] + k[0] }
}

/// The power (Laguerre) cell volumes of weighted sites in the box `[lo, hi]`, m³: the cell of
/// site `i` is the set of points of the box whose power distance `|x − c_i|² − w_i` is the
/// smallest (`w = r²` for spheres; `w = 0` everywhere gives the ordinary Voronoi diagram of
/// points). The cells tile the box; a site outside the box gets its cell's part inside it
/// (possibly empty).
///
/// Construction (module documentation): the box clipped by the half-space of every other site
/// in order of distance `d` (ties by index), stopping at the first site with
/// `d ≥ R + sqrt(R² + w_max − w_min)`, `R` the cell's current reach: no site at or beyond that
/// distance can cut the cell, and `R` only shrinks as clipping proceeds. The candidates come
/// from a grid of about four sites per bin, gathered in shells of growing radius.
pub(crate) fn power_cell_volumes(sites: &[Vec3], weights: &[f64], lo: Vec3, hi: Vec3) -> Vec<f64> {
    let wmax = weights.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let wmin = weights.iter().cloned().fold(f64::INFINITY, f64::min);
    power_cell_volumes_with(sites, weights, lo, hi, |r: f64| r + (r * r + wmax - wmin).sqrt())
}

/// [`power_cell_volumes`] with the security distance `need(R)` beyond which no site can cut a
/// cell of reach `R` given by the caller (the tests run wrong bounds through it).
pub(crate) fn power_cell_volumes_with(sites: &[Vec3], weights: &[f64], lo: Vec3, hi: Vec3, need: impl Fn(f64) -> f64) -> Vec<f64> {
    let n = sites.len();
    if n == 0 {
        return Vec::new();
    }
    let ext = hi - lo;
    let eps = ON_PLANE * ext.norm();
    let h = (4.0 * ext.x * ext.y * ext.z / n as f64).cbrt().max(ext.max_elem() / 1024.0);
    let grid = Grid::new(sites, lo, ext, h);
    let base = box_poly(lo, hi);
    let mut out = Vec::with_capacity(n);
    let mut cand: Vec<(f64, u32)> = Vec::new();
    let mut flat: Vec<Vec3> = Vec::new(); // the cell's vertices, face by face
    for i in 0..n {
        let ci = sites[i];
        let k = grid.bin(ci);
        let mut poly = base.clone();
        flat.clear();
        flat.extend(poly.iter().flatten());
        let mut r = reach(&poly, ci);
        let mut done = 0.0_f64; // sites within `done` have been taken
        let mut want = 2.0 * h;
        'shells: loop {
            let span = (want / h).ceil() as i64;
            let want2 = want * want * (1.0 + 1e-9); // a superset of d <= want, refined below
            cand.clear();
            let range = |a: usize| ((k[a] as i64 - span).max(0) as usize, ((k[a] as i64 + span).min(grid.dims[a] as i64 - 1)) as usize);
            let ((x0, x1), (y0, y1), (z0, z1)) = (range(0), range(1), range(2));
            for qz in z0..=z1 {
                for qy in y0..=y1 {
                    let row = (qz * grid.dims[1] + qy) * grid.dims[0];
                    for &j in &grid.order[grid.start[row + x0]..grid.start[row + x1 + 1]] {
                        let d2 = (sites[j as usize] - ci).norm2();
                        if d2 > want2 || j as usize == i {
                            continue;
                        }
                        let d = d2.sqrt();
                        if d > done && d <= want {
                            cand.push((d, j));
                        }
                    }
                }
            }
            cand.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            for &(d, j) in &cand {
                if d >= need(r) {
                    break 'shells;
                }
                if d == 0.0 {
                    continue; // coincident sites: no plane (the laboratory never has them)
                }
                let cj = sites[j as usize];
                let nrm = (cj - ci) * (1.0 / d);
                let t = (d * d + weights[i] - weights[j as usize]) / (2.0 * d);
                let b = nrm.dot(ci) + t;
                // the test of `clip` on the contiguous vertex list first: most planes miss
                if flat.iter().all(|&x| nrm.dot(x) - b <= eps) {
                    continue;
                }
                if clip(&mut poly, nrm, b, eps) {
                    if poly.is_empty() {
                        break 'shells;
                    }
                    flat.clear();
                    flat.extend(poly.iter().flatten());
                    r = reach(&poly, ci);
                }
            }
            if need(r) <= want {
                break;
            }
            done = want;
            want = need(r);
        }
        out.push(if poly.is_empty() { 0.0 } else { volume(&poly) });
    }
    out
}

/// The Laguerre cell volumes of spheres `(centres, radii)` in the box `[lo, hi]`, m³ (weights
/// `r²` in [`power_cell_volumes`]). Centres must lie in the box (a grain of the laboratory's
/// specimens always does).
pub fn laguerre_volumes(centres: &[Vec3], radii: &[f64], lo: Vec3, hi: Vec3) -> Vec<f64> {
    let w: Vec<f64> = radii.iter().map(|r| r * r).collect();
    power_cell_volumes(centres, &w, lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix;

    /// A simple-cubic lattice of equal spheres, the box at half a spacing beyond the outer
    /// centres: every cell is the cube `a³` (measured: exact; bound 1e-15). Wrong variant caught:
    /// no security enlargement with a search radius below the spacing (cells = the box).
    #[test]
    fn simple_cubic_cells_are_cubes() {
        let (m, a) = (4usize, 1.0);
        let mut c = Vec::new();
        for x in 0..m {
            for y in 0..m {
                for z in 0..m {
                    c.push(Vec3::new(x as f64, y as f64, z as f64) * a);
                }
            }
        }
        let r = vec![0.45; c.len()];
        let v = laguerre_volumes(&c, &r, Vec3::splat(-0.5 * a), Vec3::splat((m as f64 - 0.5) * a));
        let worst = v.iter().map(|x| (x - a * a * a).abs()).fold(0.0, f64::max);
        eprintln!("SC: worst |V − a³| {worst:e}");
        assert!(worst < 1e-15, "{worst}");
        // wrong variant: clipping by no neighbour leaves the whole box
        let whole = volume(&box_poly(Vec3::splat(-0.5), Vec3::splat(3.5)));
        assert!((whole - 64.0).abs() < 1e-12 && (whole - v[0]).abs() > 1.0);
    }

    /// Body-centred cubic: the interior cells are truncated octahedra of volume `a³/2`, both
    /// kinds of site (corner and centre): measured 3.1e-15 (bound 1e-14). Wrong variant caught: a power plane with the radius
    /// term's sign flipped changes nothing for equal radii, so the next test covers it.
    #[test]
    fn bcc_interior_cells_are_half_the_cube() {
        let m = 5usize;
        let mut c = Vec::new();
        for x in 0..m {
            for y in 0..m {
                for z in 0..m {
                    let p = Vec3::new(x as f64, y as f64, z as f64);
                    c.push(p);
                    c.push(p + Vec3::splat(0.5));
                }
            }
        }
        let r = vec![0.4; c.len()];
        let v = laguerre_volumes(&c, &r, Vec3::splat(-0.5), Vec3::splat(m as f64));
        let interior = |p: Vec3| [p.x, p.y, p.z].iter().all(|&q| q >= 1.5 && q <= m as f64 - 2.0);
        let mut k = 0;
        for (p, vol) in c.iter().zip(&v) {
            if interior(*p) {
                assert!((vol - 0.5).abs() < 1e-14, "{p:?}: {vol}");
                k += 1;
            }
        }
        let worst = c.iter().zip(&v).filter(|(p, _)| interior(**p)).map(|(_, v)| (v - 0.5).abs()).fold(0.0, f64::max);
        eprintln!("BCC: {k} interior cells, worst |V − a³/2| {worst:e}");
        assert!(k >= 16, "{k} interior cells");
    }

    /// Two spheres of radii 0.3 and 0.1 on the x axis, 1 apart, in a unit-section box: the
    /// radical plane at `t = (1 + 0.09 − 0.01)/2 = 0.54` from the first. Wrong variants caught:
    /// the ordinary Voronoi plane (t = 0.5) and the radius term with the wrong sign (0.46).
    #[test]
    fn radical_plane_of_two_spheres() {
        let c = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0)];
        let v = laguerre_volumes(&c, &[0.3, 0.1], Vec3::new(-0.5, -0.5, -0.5), Vec3::new(1.5, 0.5, 0.5));
        assert!((v[0] - 1.04).abs() < 1e-14 && (v[1] - 0.96).abs() < 1e-14, "{v:?}");
        assert!((v[0] - 1.0).abs() > 0.03 && (v[0] - 0.96).abs() > 0.03);
    }

    /// A random polydisperse packing (300 spheres, radii 0.5–1, centres uniform in the box):
    /// the cells sum to the box (measured −7.8e-16 relative, bound 5e-15) and so eq. 9 holds
    /// (measured −8.9e-16): the
    /// solid-weighted mean local void ratio `Σ V_s e_i / Σ V_s` with `e_i = V_cell/V_s − 1`
    /// equals the global `V_box/V_s − 1`. Wrong variant caught: stopping at the first search
    /// radius (no security enlargement) with a radius of one mean spacing gives overlapping
    /// cells (measured: the sum is 112 boxes).
    #[test]
    fn random_cells_tile_the_box_and_eq9_holds() {
        let mut rng = SplitMix::new(3);
        let (lo, hi) = (Vec3::ZERO, Vec3::new(8.0, 7.0, 9.0));
        let n = 300;
        let c: Vec<Vec3> = (0..n).map(|_| Vec3::new(rng.next() * 8.0, rng.next() * 7.0, rng.next() * 9.0)).collect();
        let r: Vec<f64> = (0..n).map(|_| 0.5 + 0.5 * rng.next()).collect();
        let v = laguerre_volumes(&c, &r, lo, hi);
        let total: f64 = v.iter().sum();
        let vbox = 8.0 * 7.0 * 9.0;
        eprintln!("random: sum/box − 1 = {:e}, empty cells {}", total / vbox - 1.0, v.iter().filter(|&&x| x == 0.0).count());
        assert!(((total - vbox) / vbox).abs() < 5e-15, "sum {total} vs {vbox}");
        let vs: Vec<f64> = r.iter().map(|r| 4.0 / 3.0 * core::f64::consts::PI * r * r * r).collect();
        let svs: f64 = vs.iter().sum();
        let ems = vs.iter().zip(&v).map(|(s, cell)| s * (cell / s - 1.0)).sum::<f64>() / svs;
        let e = vbox / svs - 1.0;
        assert!(((ems - e) / e).abs() < 5e-15, "e_ms {ems} vs e {e}");
        // wrong variant: one clip pass with a short search radius
        let mut wrong = 0.0;
        for i in 0..n {
            let mut p = box_poly(lo, hi);
            for j in 0..n {
                let d = (c[j] - c[i]).norm();
                if j != i && d < 1.0 {
                    let nrm = (c[j] - c[i]) * (1.0 / d);
                    clip(&mut p, nrm, nrm.dot(c[i]) + (d * d + r[i] * r[i] - r[j] * r[j]) / (2.0 * d), 1e-12);
                }
            }
            wrong += if p.is_empty() { 0.0 } else { volume(&p) };
        }
        eprintln!("random: e_ms/e − 1 = {:e}; wrong variant sum/box {}", ems / e - 1.0, wrong / vbox);
        assert!(wrong > 1.01 * vbox, "{wrong}");
    }
}
