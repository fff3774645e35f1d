//! The contact network of a world as linear springs on rigid-body degrees of freedom, and its
//! assembled stiffness matrix.
//!
//! Degrees of freedom: per kept particle three translations `u` (m) and three rotations
//! stored as `ρ θ` (m; `ρ` the particle's bounding radius, so that every DOF is a length);
//! then one inward displacement `w_k` (m) per box wall `k`. A contact at point `c` with unit
//! normal `n` relates the displacement of `c` on its second body to that on its first,
//! `Δ = (u_j + θ_j × r_j) − (u_i + θ_i × r_i)` (`r = c − x`; a wall's point moves by
//! `w_k n_k`, `n_k` its inward normal), through the spring `K_c = kn nnᵀ + ks (I − nnᵀ)`:
//! elastic energy `½ Δᵀ K_c Δ`, element stiffness `Bᵀ K_c B` with `Δ = B q`.

use curvdem_kernels::dem::World;
use curvdem_kernels::law::{ContactLaw, WallLaw};
use curvdem_kernels::Vec3;

use super::solve::Csc;
use super::{NormalStiffness, StiffnessOptions};

/// One linear contact spring.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Spring {
    /// First body: a particle.
    pub i: usize,
    /// Second body: a particle, or `None` for wall `wall`.
    pub j: Option<usize>,
    pub wall: usize,
    pub n: Vec3,
    pub kn: f64,
    pub ks: f64,
    pub ri: Vec3,
    pub rj: Vec3,
}

/// The springs of a world after rattler removal, and the DOF numbering.
#[derive(Clone, Debug)]
pub(crate) struct Network {
    pub springs: Vec<Spring>,
    /// Per particle: its first DOF (6 per kept particle), or `None` for a rattler.
    pub slot: Vec<Option<usize>>,
    /// Total DOFs: 6 per kept particle plus the 6 walls.
    pub ndof: usize,
    pub rattlers: usize,
    /// Particles kept.
    pub kept: usize,
    /// Sliding contacts among the kept springs.
    pub sliding: usize,
    /// `Σ fn/|branch|` over the kept particle pairs over `Σ kn`: the size of the geometric
    /// (force-rotation) stiffness relative to the elastic one.
    pub geometric_ratio: f64,
    pub radius: Vec<f64>,
    /// Spheres: a normal spring (ks = 0) has no lever about their centre.
    pub sphere: Vec<bool>,
}

impl Network {
    /// The DOF of wall `k`.
    pub fn wall_dof(&self, k: usize) -> usize { self.ndof - 6 + k }
}

/// Builds the network of `w`'s recorded contacts (the last step's) with the options' rules.
pub(crate) fn build(w: &World, opt: &StiffnessOptions) -> Network {
    let p = w.params();
    let hm = matches!(p.model, ContactLaw::HertzMindlin { .. });
    let tangent = |secant: f64, hertz: bool| match (opt.normal, hertz) {
        // Fn = Kn(δ) δ with Kn ∝ δ^½: dFn/dδ = 3/2 Kn (eq. 22; the elliptical kernel's kn is 3 Kn/2)
        (NormalStiffness::Tangent, true) => 1.5 * secant,
        _ => secant,
    };
    // the loading's friction: the world's, or the override (a frictionless consolidation
    // followed by a frictional shear starts every tangential spring from zero: none slides)
    let (pair_friction, slide) = match opt.friction {
        Some(mu) => (mu > 0.0, false),
        None => (p.friction > 0.0, true),
    };
    let (wall_hm, wall_friction) = match p.wall {
        WallLaw::LinearSpring { .. } => (false, false),
        WallLaw::HertzMindlin { friction, .. } => (true, friction > 0.0),
    };
    let n = w.len();
    let pos = w.positions();
    // candidate springs
    let mut all: Vec<(Spring, bool, f64)> = Vec::with_capacity(w.contacts().len() + w.wall_contacts().len());
    for c in w.contacts() {
        let (i, j) = (c.i as usize, c.j as usize);
        let ri = c.point - pos[i];
        let sliding = slide && c.sliding;
        let ks = if pair_friction && !(sliding && opt.sliding_free) { c.ks } else { 0.0 };
        let s = Spring { i, j: Some(j), wall: 0, n: c.normal, kn: tangent(c.kn_secant, hm), ks, ri, rj: ri - c.branch };
        let geo = if c.branch.norm() > 0.0 { c.fn_ / c.branch.norm() } else { 0.0 };
        all.push((s, sliding, geo));
    }
    for c in w.wall_contacts() {
        let k = c.wall as usize;
        let i = c.particle as usize;
        let ks = if wall_friction && !(c.sliding && opt.sliding_free) { c.ks } else { 0.0 };
        let s = Spring { i, j: None, wall: k, n: w.walls()[k].plane.normal, kn: tangent(c.kn_secant, wall_hm), ks, ri: c.point - pos[i], rj: Vec3::ZERO };
        all.push((s, c.sliding, -1.0));
    }
    // rattlers: iteratively remove particles with fewer than `min_contacts` contacts
    let mut alive = vec![true; n];
    loop {
        let mut count = vec![0usize; n];
        for (s, _, _) in &all {
            match s.j {
                Some(j) if alive[s.i] && alive[j] => {
                    count[s.i] += 1;
                    count[j] += 1;
                }
                None if alive[s.i] => count[s.i] += 1,
                _ => {}
            }
        }
        let mut changed = false;
        for q in 0..n {
            if alive[q] && count[q] < opt.min_contacts {
                alive[q] = false;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    let mut slot = vec![None; n];
    let mut next = 0;
    for q in 0..n {
        if alive[q] {
            slot[q] = Some(next);
            next += 6;
        }
    }
    let kept = n - alive.iter().filter(|a| !**a).count();
    let mut springs = Vec::new();
    let (mut sliding, mut geo, mut kn_sum) = (0usize, 0.0, 0.0);
    for (s, sl, g) in all {
        let ok = alive[s.i] && s.j.is_none_or(|j| alive[j]);
        if ok {
            if sl {
                sliding += 1;
            }
            if g >= 0.0 {
                geo += g;
                kn_sum += s.kn;
            }
            springs.push(s);
        }
    }
    Network {
        springs,
        slot,
        ndof: next + 6,
        rattlers: n - kept,
        kept,
        sliding,
        geometric_ratio: if kn_sum > 0.0 { geo / kn_sum } else { 0.0 },
        radius: w.bounding_radii().to_vec(),
        sphere: w.shapes().iter().map(|s| s.as_sphere().is_some()).collect(),
    }
}

/// `a × b`.
fn cross(a: Vec3, b: Vec3) -> Vec3 { Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x) }

/// Assembles the network's stiffness matrix (both triangles). `rotations = false` leaves the
/// rotation DOFs out of every contact (they then have a zero diagonal and are dropped).
pub(crate) fn assemble(net: &Network, rotations: bool) -> Csc {
    let e = [Vec3::X, Vec3::Y, Vec3::Z];
    let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(net.springs.len() * 144);
    let mut cols: Vec<(usize, Vec3)> = Vec::with_capacity(12);
    for s in &net.springs {
        cols.clear();
        // Δ = (second body's motion of c) − (first body's)
        let body = |cols: &mut Vec<(usize, Vec3)>, q: usize, r: Vec3, sign: f64| {
            let base = net.slot[q].expect("springs join kept particles");
            let rho = net.radius[q];
            for a in 0..3 {
                cols.push((base + a, e[a] * sign));
            }
            // a sphere's normal force passes through its centre: no rotation column (exactly,
            // not at rounding level, so that the rotations of frictionless spheres drop out)
            if rotations && !(s.ks == 0.0 && net.sphere[q]) {
                for a in 0..3 {
                    // θ = e_a φ/ρ moves c by (e_a × r)/ρ per unit φ
                    cols.push((base + 3 + a, cross(e[a], r) * (sign / rho)));
                }
            }
        };
        body(&mut cols, s.i, s.ri, -1.0);
        match s.j {
            Some(j) => body(&mut cols, j, s.rj, 1.0),
            // the particle is body 2 of the wall contact: Δ = motion(c on particle) − w n
            None => {
                for c in cols.iter_mut() {
                    c.1 = -c.1;
                }
                cols.push((net.wall_dof(s.wall), -s.n));
            }
        }
        // K_c v = kn (n·v) n + ks (v − (n·v) n)
        let kc = |v: Vec3| {
            let vn = s.n.dot(v);
            s.n * (s.kn * vn) + (v - s.n * vn) * s.ks
        };
        for &(dq, bq) in cols.iter() {
            let kb = kc(bq);
            for &(dp, bp) in cols.iter() {
                let v = bp.dot(kb);
                if v != 0.0 {
                    entries.push((dp, dq, v));
                }
            }
        }
    }
    Csc::from_entries(net.ndof, entries)
}
