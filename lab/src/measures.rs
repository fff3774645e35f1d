//! The measures of a packing evaluated on a [`Snapshot`]: the snapshot supplies the plain
//! data ([`contact_samples`], the (force, lever) pairs of eq. 6) and the formulas are those of
//! `curvdem_kernels::measure`, the project's one home of the paper's stress (eq. 6–7), strains
//! (eq. 8), coordination, sliding and weak contact proportions and fabric anisotropies
//! (eq. 11–12). What needs the grains' shapes in a sub-box (the interior void ratio) lives
//! here.
//!
//! Conventions: stresses compressive positive. Strains: `εz = ln(H0/H)` compression positive
//! (as the paper's figures plot it; its eq. 8a prints `−ln(H0/H)`, see reference/ERRATA.md),
//! `εv = ln(V/V0)` dilation positive (eq. 8b).

use crate::snapshot::Snapshot;
use curvdem_kernels::measure::{self as kmeasure, stress_from_pairs, symmetric_part, ContactSample, Micro};
use curvdem_kernels::{Mat3, Vec3};

/// The kernel measures the protocols call through this module.
pub use curvdem_kernels::measure::{inertial_number, p_q};

/// The snapshot's particle–particle contacts as the kernel measures read them; the branch
/// vector is `xj − xi` from the snapshot's positions.
pub fn contact_samples(s: &Snapshot) -> Vec<ContactSample> {
    s.contacts
        .iter()
        .map(|c| ContactSample { normal: c.normal, branch: branch(s, c.i, c.j), force: c.force(), fn_: c.fn_, kn: c.kn, ks: c.ks, sliding: c.sliding })
        .collect()
}

/// The paper's eq. 6: `σij = (1/V) Σc fi lj`, with `f` the force on `j` and `l = xj − xi` the
/// branch vector, V the box volume (`curvdem_kernels::measure::stress_from_pairs`).
/// Symmetrised (the antisymmetric part is zero at equilibrium).
pub fn contact_stress(s: &Snapshot) -> Mat3 {
    symmetric_part(&stress_from_pairs(s.contacts.iter().map(|c| (c.force(), branch(s, c.i, c.j))), s.box_volume()))
}

/// Eq. 6 completed by the particle–wall contacts, `σ = (1/V) [Σpp f ⊗ l + Σpw f ⊗ (xp − xc)]`
/// (force on the particle, lever from the contact point to the centre). In static equilibrium
/// this equals the wall stress exactly (Love–Weber: the average stress is fixed by the boundary
/// tractions), whereas eq. 6 alone misses the boundary layer and falls short by roughly
/// `d/L` per axis — 17 % in a box of 6 diameters, 7 % at the paper's 5000 particles.
pub fn full_stress(s: &Snapshot) -> Mat3 {
    let particle_pairs = s.contacts.iter().map(|c| (c.force(), branch(s, c.i, c.j)));
    let wall_pairs = s.wall_contacts.iter().map(|w| (w.force, s.particles[w.particle].position - w.point));
    symmetric_part(&stress_from_pairs(particle_pairs.chain(wall_pairs), s.box_volume()))
}

fn branch(s: &Snapshot, i: usize, j: usize) -> Vec3 { s.particles[j].position - s.particles[i].position }

/// The micro-measures of the snapshot (`curvdem_kernels::measure::micro`; zero when there are
/// no contacts).
pub fn micro(s: &Snapshot) -> Micro { kmeasure::micro(&contact_samples(s), s.particles.len()) }

/// Margin of the interior sub-box from every wall, in units of the mass-median diameter d50
/// of the packing: the ordered layer that a flat wall induces decays within about one to two
/// diameters, so the sub-box one d50 in from each wall excludes its densest deficit.
pub const INTERIOR_MARGIN_D50: f64 = 1.0;

/// Lattice points per volume-equivalent diameter used to integrate the part of a grain that
/// straddles the sub-box boundary (midpoint rule on a cubic lattice). At 16 per diameter a
/// grain cut by one to three planes is integrated within 0.51 % of its volume (worst measured
/// case: a sphere cut 0.2 r off its centre; tests/lab_measures.rs, `interior_*`); grains
/// wholly inside or outside are exact, and the errors of the straddling grains largely
/// cancel in a packing (see [`interior_void_ratio`]).
pub const INTERIOR_LATTICE_PER_DIAMETER: f64 = 16.0;

/// Mass-median (d50 by solid volume) volume-equivalent diameter of the packing, m; 0 when empty.
pub fn mass_median_diameter(s: &Snapshot) -> f64 {
    let mut d: Vec<(f64, f64)> = s.particles.iter().map(|p| ((6.0 * p.volume / std::f64::consts::PI).cbrt(), p.volume)).collect();
    if d.is_empty() { return 0.0; }
    d.sort_by(|a, b| a.0.total_cmp(&b.0));
    let half = 0.5 * d.iter().map(|x| x.1).sum::<f64>();
    let mut acc = 0.0;
    for (di, vi) in &d {
        acc += vi;
        if acc >= half { return *di; }
    }
    d[d.len() - 1].0
}

/// True when the world point `x` lies inside particle `p`.
fn contains(p: &crate::snapshot::ParticleState, x: Vec3) -> bool {
    p.shape.contains_world(p.position, p.orientation, x)
}

/// Midpoint-rule volume of particle `p` inside the box `[a, b]` on a lattice of spacing about
/// `step`, m³.
fn lattice_volume(p: &crate::snapshot::ParticleState, a: Vec3, b: Vec3, step: f64) -> f64 {
    let n: [usize; 3] = core::array::from_fn(|k| ((b[k] - a[k]) / step).ceil().max(1.0) as usize);
    let cell: [f64; 3] = core::array::from_fn(|k| (b[k] - a[k]) / n[k] as f64);
    let mut count = 0usize;
    for i in 0..n[0] {
        let x = a.x + (i as f64 + 0.5) * cell[0];
        for j in 0..n[1] {
            let y = a.y + (j as f64 + 0.5) * cell[1];
            for k in 0..n[2] {
                if contains(p, Vec3::new(x, y, a.z + (k as f64 + 0.5) * cell[2])) { count += 1; }
            }
        }
    }
    count as f64 * cell[0] * cell[1] * cell[2]
}

/// Solid volume of the particles inside the axis-aligned box `[lo, hi]`, m³.
///
/// A grain whose bounding box lies inside (outside) `[lo, hi]` counts fully (not at all); a
/// grain that straddles a face is integrated by the midpoint rule on a lattice of about
/// [`INTERIOR_LATTICE_PER_DIAMETER`] points per its volume-equivalent diameter, over the part
/// of its bounding box inside `[lo, hi]` (cells ending on the faces), and the result is scaled
/// by the ratio of its exact volume to the same rule over its whole bounding box.
pub fn solid_volume_in_box(s: &Snapshot, lo: Vec3, hi: Vec3) -> f64 {
    let mut v = 0.0;
    for p in &s.particles {
        let h = p.shape.aabb_half_extents(p.orientation);
        let (a, b) = (p.position - h, p.position + h);
        let inside = (0..3).all(|k| a[k] >= lo[k] && b[k] <= hi[k]);
        if inside {
            v += p.volume;
            continue;
        }
        if (0..3).any(|k| b[k] <= lo[k] || a[k] >= hi[k]) { continue; }
        let d = (6.0 * p.volume / std::f64::consts::PI).cbrt();
        let step = d / INTERIOR_LATTICE_PER_DIAMETER;
        // Two midpoint-rule estimates on lattices of the same spacing: the whole grain (its
        // bounding box) and its part inside [lo, hi] (a lattice whose cells end on the faces).
        let whole = lattice_volume(p, a, b, step);
        let part = lattice_volume(p, Vec3::new(a.x.max(lo.x), a.y.max(lo.y), a.z.max(lo.z)), Vec3::new(b.x.min(hi.x), b.y.min(hi.y), b.z.min(hi.z)), step);
        if whole > 0.0 { v += p.volume * (part / whole).min(1.0); }
    }
    v
}

/// Void ratio of the interior sub-box `margin` in from every wall: `V_sub / V_s,sub − 1`, with
/// `V_s,sub` from [`solid_volume_in_box`]. `None` when the sub-box is empty or holds no solid.
/// The paper's void ratio is the whole-box one (`Record::e`); this one leaves out the
/// loosely packed layer next to the walls. Measured accuracy: within 5e-4 in e of an
/// independent Gauss–Legendre quadrature of the sphere–box intersections
/// (`reference/lab/void-ratio/check_interior.py`) on 1000- and 5000-sphere packings.
pub fn interior_void_ratio(s: &Snapshot, margin: f64) -> Option<f64> {
    let lo = s.lo + Vec3::splat(margin);
    let hi = s.hi - Vec3::splat(margin);
    let e = hi - lo;
    if !(e.x > 0.0 && e.y > 0.0 && e.z > 0.0) { return None; }
    let vs = solid_volume_in_box(s, lo, hi);
    if vs > 0.0 { Some(e.x * e.y * e.z / vs - 1.0) } else { None }
}

/// [`interior_void_ratio`] with the margin [`INTERIOR_MARGIN_D50`] × d50 (the record column
/// `e_interior`, left empty when `None`).
pub fn interior_void_ratio_d50(s: &Snapshot) -> Option<f64> { interior_void_ratio(s, INTERIOR_MARGIN_D50 * mass_median_diameter(s)) }
