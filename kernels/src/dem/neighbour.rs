//! Neighbour search: a cell grid with a skin (Verlet list).
//!
//! Pairs `(i, j)`, `i < j`, whose bounding spheres come within `skin` of each other are listed
//! in increasing `(i, j)` order, a stable order that fixes the summation order of contact
//! forces. The list is rebuilt when some particle has moved more than `skin / 2` since the
//! last build, so no pair can come into contact unlisted. A build bins the particles into
//! cubic cells of edge `≥ 2 r_max + skin` by a counting sort (O(N)) and tests the 27
//! surrounding cells of each particle; the whole build is O(N) for bounded density.

use alloc::vec::Vec;

use crate::linalg::Vec3;

/// The Verlet list and what its rebuild test needs.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NeighbourList {
    /// Listed pairs, sorted by `(i, j)`, `i < j`.
    pub pairs: Vec<[u32; 2]>,
    /// Positions at the last build.
    pub ref_pos: Vec<Vec3>,
    /// Skin distance, m.
    pub skin: f64,
    /// Number of builds so far.
    pub builds: u64,
    #[cfg_attr(feature = "serde", serde(skip))]
    scratch: Scratch,
}

#[derive(Clone, Debug, Default)]
struct Scratch {
    cell_of: Vec<u32>,
    start: Vec<u32>,
    order: Vec<u32>,
    row: Vec<u32>,
    new_pairs: Vec<[u32; 2]>,
}

impl NeighbourList {
    /// An empty list with the given skin (m).
    pub fn new(skin: f64) -> Self { NeighbourList { skin, ..Default::default() } }

    /// True when the list must be rebuilt for positions `pos`.
    pub fn needs_rebuild(&self, pos: &[Vec3]) -> bool {
        if self.ref_pos.len() != pos.len() {
            return true;
        }
        let lim = 0.25 * self.skin * self.skin;
        pos.iter().zip(&self.ref_pos).any(|(p, r)| (*p - *r).norm2() > lim)
    }

    /// Rebuilds the list for positions `pos` and bounding radii `radius`, carrying each
    /// surviving pair's entry of `hist` (parallel to `pairs`) over to the new list; new pairs
    /// get `T::default()`. `scratch` is a reusable buffer.
    pub fn build<T: Copy + Default>(&mut self, pos: &[Vec3], radius: &[f64], hist: &mut Vec<T>, scratch: &mut Vec<T>) {
        let n = pos.len();
        self.builds += 1;
        self.ref_pos.clear();
        self.ref_pos.extend_from_slice(pos);
        let s = &mut self.scratch;
        s.new_pairs.clear();
        if n >= 2 {
            let mut lo = pos[0];
            let mut hi = pos[0];
            let mut rmax = 0.0f64;
            for (p, &r) in pos.iter().zip(radius) {
                lo = lo.min(*p);
                hi = hi.max(*p);
                rmax = rmax.max(r);
            }
            let mut cell = 2.0 * rmax + self.skin;
            let ext = hi - lo;
            // Cap the cell count at ~2 per particle (dilute sets get bigger cells).
            let dims = |c: f64| -> [usize; 3] {
                [(ext.x / c) as usize + 1, (ext.y / c) as usize + 1, (ext.z / c) as usize + 1]
            };
            let mut d = dims(cell);
            while d[0] * d[1] * d[2] > 2 * n + 27 {
                cell *= 1.26;
                d = dims(cell);
            }
            let inv = 1.0 / cell;
            let ncell = d[0] * d[1] * d[2];
            s.cell_of.clear();
            s.start.clear();
            s.start.resize(ncell + 1, 0);
            for p in pos {
                let q = (*p - lo) * inv;
                let c = cidx(q.x as usize, q.y as usize, q.z as usize, d);
                s.cell_of.push(c as u32);
                s.start[c + 1] += 1;
            }
            for c in 0..ncell {
                s.start[c + 1] += s.start[c];
            }
            s.order.clear();
            s.order.resize(n, 0);
            {
                let mut fill: Vec<u32> = s.start[..ncell].to_vec();
                for (i, &c) in s.cell_of.iter().enumerate() {
                    s.order[fill[c as usize] as usize] = i as u32;
                    fill[c as usize] += 1;
                }
            }
            for i in 0..n {
                let c = s.cell_of[i] as usize;
                let (cx, cy, cz) = (c % d[0], (c / d[0]) % d[1], c / (d[0] * d[1]));
                s.row.clear();
                for zz in cz.saturating_sub(1)..=(cz + 1).min(d[2] - 1) {
                    for yy in cy.saturating_sub(1)..=(cy + 1).min(d[1] - 1) {
                        for xx in cx.saturating_sub(1)..=(cx + 1).min(d[0] - 1) {
                            let cc = cidx(xx, yy, zz, d);
                            for &j in &s.order[s.start[cc] as usize..s.start[cc + 1] as usize] {
                                if j as usize > i {
                                    let cut = radius[i] + radius[j as usize] + self.skin;
                                    if (pos[j as usize] - pos[i]).norm2() < cut * cut {
                                        s.row.push(j);
                                    }
                                }
                            }
                        }
                    }
                }
                s.row.sort_unstable();
                s.new_pairs.extend(s.row.iter().map(|&j| [i as u32, j]));
            }
        }
        // carry the history over: both lists are sorted
        scratch.clear();
        let mut k = 0;
        for p in &s.new_pairs {
            while k < self.pairs.len() && self.pairs[k] < *p {
                k += 1;
            }
            if k < self.pairs.len() && self.pairs[k] == *p {
                scratch.push(hist[k]);
            } else {
                scratch.push(T::default());
            }
        }
        core::mem::swap(&mut self.pairs, &mut s.new_pairs);
        core::mem::swap(hist, scratch);
    }
}

/// Scratch buffers carry no state: they never make two lists differ.
impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool { true }
}

#[inline(always)]
fn cidx(x: usize, y: usize, z: usize, d: [usize; 3]) -> usize { x.min(d[0] - 1) + d[0] * (y.min(d[1] - 1) + d[1] * z.min(d[2] - 1)) }
