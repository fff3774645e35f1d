//! Small-strain stiffness of a consolidated packing from its contact network: the bulk
//! modulus of an isotropic wall displacement and the Young modulus and Poisson ratio of the
//! start of a drained triaxial test, by a linear solve of the contact network (faer's sparse
//! Cholesky) instead of a DEM run.
//!
//! **Network** ([`network`]): every recorded contact of the world's last step is a linear
//! spring `K_c = kn nnᵀ + ks (I − nnᵀ)` on the relative displacement of the contact point,
//! `(u_j + θ_j × r_j) − (u_i + θ_i × r_i)`, 6 DOFs per particle (translation, rotation) and
//! one per wall (its inward displacement). `kn` is the *tangent* normal stiffness `dFn/dδ`:
//! LS `kn`; Hertz–Mindlin `3/2 Kn` with `Kn` the recorded secant (`Fn = Kn δ`, `Kn ∝ δ^½`,
//! for spheres eq. 3 and for the elliptical kernel eq. 22, whose `kn` is computed as
//! `3 Kn/2`). `ks` as recorded when the law has friction (0 for frictionless contacts, whose
//! tangential force is zero; [`StiffnessOptions::friction`] sets the loading's friction,
//! e.g. the shear's after a frictionless consolidation); the paper's linear walls are frictionless springs `kn`; a
//! Hertz–Mindlin wall takes `3/2 Kn` and, with friction, its `ks`. Sliding contacts keep
//! `ks` (the elastic unloading stiffness) unless [`StiffnessOptions::sliding_free`].
//!
//! **Neglected: the geometric stiffness.** The terms from the rotation of a contact force
//! with its branch vector, `~ fn/|branch|` per contact, are left out (first order in the
//! displacements about the current configuration, forces held). Their size relative to the
//! elastic terms is reported as [`Stiffness::geometric_ratio`] `= Σ fn/|branch| / Σ kn`:
//! ≈ δ/(3R) for Hertz–Mindlin (`fn/kn = 2δ/3`, `|branch| ≈ 2R`); measured 1.6e-4 (HM),
//! 2.2e-4 (LS1), 2.0e-3 (LS2) on the consolidated G1 specimens at 100 kPa. Likewise the change
//! of the wall areas (`σ ΔA/A`, relative size `σ/K`). Under a deviatoric strain the geometric
//! terms change the wall stresses by ≈ σ0 ε: the DEM comparison measures 4.5e-4 on M
//! (σ0/M = 3e-4).
//!
//! **Rattlers.** Particles with fewer than [`StiffnessOptions::min_contacts`] contacts
//! (default 2; particle and wall contacts count) are removed, again and again until none is
//! left (removing one can leave a neighbour short). A degree of freedom that no spring reaches
//! at all (the rotations of a sphere whose contacts are all frictionless) is dropped and
//! counted in [`Stiffness::decoupled_dofs`]. Every other zero-stiffness motion — e.g. a
//! particle held by exactly two frictional contacts can turn about the line through them — is
//! a free mode: the solve counts them ([`solve`]) and returns [`StiffnessError::Floppy`]
//! naming the count, unless [`StiffnessOptions::allow_free_modes`] and the loading leaves
//! them unexcited (then the forces are unique and the residual shows it).
//!
//! **Boundary value problems** (strains compression positive; `L_a` the box lengths):
//! * isotropic: all six walls move inward by `ε L_a/2`; `Δp` the mean over the six walls of
//!   `ΔF_k/A_k` (`A_k` the wall's area from the current box), `K = Δp/(3ε)`;
//! * triaxial start: walls 4, 5 (z) move inward by `ε_z L_z/2`, the four lateral walls are free
//!   (no added force); `E = Δσ_z/ε_z` with `Δσ_z` the mean of the z walls' `ΔF/A`,
//!   `ν_a = −Δε_a/ε_z`, `Δε_a = (w_lo + w_hi)/L_a` for a = x, y. With frictionless z walls the
//!   specimen and its lateral walls can translate sideways at no cost; walls 0 and 2 are then
//!   held (their reactions vanish by equilibrium: reported as [`Stiffness::gauge_reaction`]).
//!   `G = E/(2(1 + ν))` assumes isotropy;
//! * oedometric: the z walls as in the triaxial problem, the lateral walls held: the
//!   constrained modulus `M = Δσ_z/ε_z` and `Δσ_lat/Δσ_z` (every wall displacement-driven, so
//!   a DEM increment checks it without a servo's noise).
//!
//! Measured (`lab/tests/stiffness.rs`): a 4³ simple-cubic Hertz–Mindlin lattice against its
//! series-spring moduli, 6.2e-15 relative (its 12 gear modes counted); a consolidated
//! 150-sphere G1 packing (HM) against a DEM increment ε = 1e-7 relaxed over 40 000 steps:
//! K 6.2e-6, M 4.5e-4, Δσ_lat/Δσ_z 1.2e-3, E 0.76 % and ν 0.0065 (the DEM's lateral servo).
//! Cost: 5000 spheres (≈ 28 600 DOFs, factor 1.1e7–1.4e7 non-zeros), two factorisations
//! (isotropic and oedometric share one) in 37–119 s per specimen on a loaded 2-core machine
//! (simplicial factorisation, sequential: no rayon, so the output is bit-identical run to
//! run).

pub(crate) mod network;
pub(crate) mod solve;

use curvdem_kernels::dem::World;

/// Pivots of the unit-diagonal network stiffness at or below this are free modes. A true
/// zero pivot comes out at rounding level (≈ 1e-16 times the condition number); the smallest
/// genuine pivots measured on the laboratory's consolidated 5000-sphere G1 specimens are
/// 9.7e-7 (HM), 6.0e-5 (LS1), 3.0e-4 (LS2), and the 3n gear modes of an n³ lattice are all
/// found.
pub const FREE_MODE_PIVOT: f64 = 1e-10;

/// With free modes allowed, the solve must leave `max |K x − b| / max |b|` below this: a load
/// orthogonal to the null space is solved exactly (rounding, measured ≤ 1e-14 on the
/// lattice); one that excites a free mode leaves a residual of order 1.
pub const FREE_MODE_RESIDUAL: f64 = 1e-8;

/// Which normal stiffness the springs take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NormalStiffness {
    /// `dFn/dδ` (the small-strain stiffness; default).
    #[default]
    Tangent,
    /// The secant `Fn/δ` (wrong for Hertz–Mindlin by a factor 2/3 in kn; kept to compare).
    Secant,
}

/// Choices of the analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StiffnessOptions {
    /// Rattler rule: fewer contacts than this removes a particle (iterated), in [1, inf).
    pub min_contacts: usize,
    /// The normal stiffness.
    pub normal: NormalStiffness,
    /// Rotation DOFs (true, the default; false locks every particle's rotation, an upper
    /// bound on the stiffness).
    pub rotations: bool,
    /// Sliding contacts take no tangential stiffness (default false: elastic `ks`).
    pub sliding_free: bool,
    /// The interparticle friction of the loading (`None`: the world's). The laboratory
    /// consolidates without friction and shears with it: `Some(μ)` gives every particle pair
    /// its recorded `ks` when μ > 0 and treats none as sliding (the shear starts from zero
    /// tangential forces).
    pub friction: Option<f64>,
    /// Accept free modes that the imposed strains do not excite (default false: any free
    /// mode is an error). A simple-cubic lattice between frictionless walls has `3n` of them
    /// (per layer normal to each axis, its spheres counter-rotating like gears).
    pub allow_free_modes: bool,
}

impl Default for StiffnessOptions {
    fn default() -> Self { StiffnessOptions { min_contacts: 2, normal: NormalStiffness::Tangent, rotations: true, sliding_free: false, friction: None, allow_free_modes: false } }
}

/// The moduli and what they were computed on.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Stiffness {
    /// Particles of the world.
    pub particles: usize,
    /// Particles removed as rattlers.
    pub rattlers: usize,
    /// Springs (particle pairs and wall contacts) between kept bodies.
    pub springs: usize,
    /// Sliding contacts among them.
    pub sliding: usize,
    /// Free DOFs of the isotropic problem (particles, after dropping decoupled DOFs).
    pub dofs: usize,
    /// DOFs no spring reaches (dropped).
    pub decoupled_dofs: usize,
    /// Free modes (zero-stiffness motions) of the isotropic (and oedometric) and the triaxial
    /// problem, allowed
    /// by [`StiffnessOptions::allow_free_modes`] and not excited by the loading.
    pub free_modes: [usize; 2],
    /// Bulk modulus `K = Δp/Δε_v`, Pa.
    pub bulk_modulus: f64,
    /// Young modulus `E = Δσ_z/Δε_z` (lateral walls free), Pa.
    pub young_modulus: f64,
    /// Poisson ratio `−Δε_lat/Δε_z`, the mean of x and y.
    pub poisson: f64,
    /// `−Δε_x/Δε_z`.
    pub poisson_x: f64,
    /// `−Δε_y/Δε_z`.
    pub poisson_y: f64,
    /// `E/(2(1 + ν))` (isotropy assumed), Pa.
    pub shear_modulus: f64,
    /// Constrained (oedometric) modulus `M = Δσ_z/ε_z` with the lateral walls held, Pa.
    pub constrained_modulus: f64,
    /// Its lateral stress ratio `Δσ_lat/Δσ_z` (the mean of the four lateral walls).
    pub lateral_ratio: f64,
    /// Per axis, the isotropic problem's `Δσ_a/ε` (Pa): the anisotropy of the packing.
    pub iso_axis_moduli: [f64; 3],
    /// Largest reaction of the held lateral walls over the z walls' (0 if none is held).
    pub gauge_reaction: f64,
    /// Largest relative residual `max |K x − b|/max |b|` of the two solves.
    pub residual: f64,
    /// Smallest pivot of the unit-diagonal matrix over the two solves (≈ 1/condition).
    pub min_pivot: f64,
    /// Non-zeros of the larger Cholesky factor.
    pub factor_nnz: usize,
    /// `Σ fn/|branch| / Σ kn` over particle pairs: the neglected geometric stiffness's size.
    pub geometric_ratio: f64,
}

/// Why the stiffness could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum StiffnessError {
    /// An option out of range.
    Invalid { field: &'static str, value: f64, range: &'static str },
    /// No contacts were recorded (a world read before its first step, or `record_contacts`
    /// off), or every particle is a rattler.
    NoNetwork { particles: usize, contacts: usize },
    /// The stiffness matrix of a problem is singular: `free_modes` zero-stiffness motions
    /// among `dofs`; `loaded`: they were allowed but the imposed strain excites them.
    Floppy { problem: &'static str, free_modes: usize, dofs: usize, loaded: bool },
    /// The sparse solver failed.
    Solver(String),
}

impl std::fmt::Display for StiffnessError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StiffnessError::Invalid { field, value, range } => write!(f, "{field} = {value}: valid range {range}"),
            StiffnessError::NoNetwork { particles, contacts } => write!(f, "no contact network: {particles} particles, {contacts} recorded contacts after rattler removal (a world written after at least one step with record_contacts is needed)"),
            StiffnessError::Floppy { problem, free_modes, dofs, loaded: false } => write!(f, "{problem} problem: the contact network is floppy: {free_modes} free mode(s) among {dofs} DOFs (pivot <= {FREE_MODE_PIVOT:e} of the unit diagonal); allow free modes that carry no load, or raise the rattler rule (min_contacts)"),
            StiffnessError::Floppy { problem, free_modes, dofs, loaded: true } => write!(f, "{problem} problem: the imposed strain excites the contact network's {free_modes} free mode(s) among {dofs} DOFs (relative residual > {FREE_MODE_RESIDUAL:e}): no finite stiffness"),
            StiffnessError::Solver(s) => write!(f, "{s}"),
        }
    }
}

impl std::error::Error for StiffnessError {}

/// One problem's solution: the inward wall displacements and the increments of the wall
/// forces (N, compression positive) per unit of the imposed strain.
struct Bvp {
    w: [f64; 6],
    df: [f64; 6],
    residual: f64,
    min_pivot: f64,
    factor_nnz: usize,
    free_modes: usize,
}

/// Solves the problems `walls` (each: the prescribed inward displacement of every wall, or
/// `None` for a free wall) sharing the free DOFs `free`, with one factorisation.
fn solve_bvps(k: &solve::Csc, net: &network::Network, free: &[usize], walls: &[[Option<f64>; 6]], problem: &'static str, allow_free_modes: bool) -> Result<Vec<Bvp>, StiffnessError> {
    let us: Vec<Vec<f64>> = walls
        .iter()
        .map(|ws| {
            let mut u = vec![0.0; k.n];
            for (kk, w) in ws.iter().enumerate() {
                if let Some(w) = w {
                    u[net.wall_dof(kk)] = *w;
                }
            }
            u
        })
        .collect();
    let bs: Vec<Vec<f64>> = us
        .iter()
        .map(|u| {
            let ku = k.mul(u);
            free.iter().map(|&g| -ku[g]).collect()
        })
        .collect();
    let (xs, info) = solve::solve_free(k, free, &bs, FREE_MODE_PIVOT).map_err(StiffnessError::Solver)?;
    if info.free_modes > 0 && !(allow_free_modes && info.residual <= FREE_MODE_RESIDUAL) {
        return Err(StiffnessError::Floppy { problem, free_modes: info.free_modes, dofs: free.len(), loaded: allow_free_modes });
    }
    Ok(us
        .into_iter()
        .zip(xs)
        .map(|(mut u, x)| {
            for (l, &g) in free.iter().enumerate() {
                u[g] = x[l];
            }
            let f = k.mul(&u);
            Bvp {
                w: core::array::from_fn(|kk| u[net.wall_dof(kk)]),
                df: core::array::from_fn(|kk| f[net.wall_dof(kk)]),
                residual: info.residual,
                min_pivot: info.min_pivot,
                factor_nnz: info.factor_nnz,
                free_modes: info.free_modes,
            }
        })
        .collect())
}

/// The small-strain moduli of `world`'s contact network (see the module documentation).
pub fn stiffness(world: &World, opt: &StiffnessOptions) -> Result<Stiffness, StiffnessError> {
    if let Some(mu) = opt.friction {
        if !(mu >= 0.0 && mu.is_finite()) {
            return Err(StiffnessError::Invalid { field: "friction", value: mu, range: "0 <= friction < inf" });
        }
    }
    if opt.min_contacts < 1 {
        return Err(StiffnessError::Invalid { field: "min_contacts", value: opt.min_contacts as f64, range: "1 <= min_contacts" });
    }
    let net = network::build(world, opt);
    if net.kept == 0 || net.springs.is_empty() {
        return Err(StiffnessError::NoNetwork { particles: world.len(), contacts: net.springs.len() });
    }
    let k = network::assemble(&net, opt.rotations);
    let diag = k.diagonal();
    let particle_dofs = net.ndof - 6;
    let live: Vec<usize> = (0..particle_dofs).filter(|&g| diag[g] > 0.0).collect();
    let decoupled = particle_dofs - live.len();
    let (lo, hi) = world.box_extent();
    let len = [hi.x - lo.x, hi.y - lo.y, hi.z - lo.z];
    let area = |kk: usize| {
        let a = kk / 2;
        len[(a + 1) % 3] * len[(a + 2) % 3]
    };
    // (a) isotropic, unit strain
    // (c) oedometric: z walls moved, lateral walls held (the same free DOFs as (a))
    let mut held = [Some(0.0); 6];
    held[4] = Some(0.5 * len[2]);
    held[5] = Some(0.5 * len[2]);
    let mut both = solve_bvps(&k, &net, &live, &[core::array::from_fn(|kk| Some(0.5 * len[kk / 2])), held], "isotropic and oedometric", opt.allow_free_modes)?;
    let oed = both.pop().expect("two problems");
    let iso = both.pop().expect("two problems");
    let ds: [f64; 6] = core::array::from_fn(|kk| iso.df[kk] / area(kk));
    let axis: [f64; 3] = core::array::from_fn(|a| 0.5 * (ds[2 * a] + ds[2 * a + 1]));
    let bulk = (axis[0] + axis[1] + axis[2]) / 3.0 / 3.0;
    // (b) triaxial start, unit axial strain; lateral walls free, held at 0 and 2 when the
    // z walls cannot resist a sideways translation
    let z_frictionless = world.params().wall.friction() == 0.0;
    let mut walls = [None; 6];
    walls[4] = Some(0.5 * len[2]);
    walls[5] = Some(0.5 * len[2]);
    let mut free = live.clone();
    for kk in 0..4 {
        if z_frictionless && (kk == 0 || kk == 2) {
            walls[kk] = Some(0.0);
        } else if diag[net.wall_dof(kk)] > 0.0 {
            free.push(net.wall_dof(kk));
        } else {
            walls[kk] = Some(0.0); // a lateral wall without contacts carries nothing
        }
    }
    let tri = solve_bvps(&k, &net, &free, &[walls], "triaxial", opt.allow_free_modes)?.pop().expect("one problem");
    let oz = 0.5 * (oed.df[4] / area(4) + oed.df[5] / area(5));
    let olat = (0..4).map(|kk| oed.df[kk] / area(kk)).sum::<f64>() / 4.0;
    let sz = 0.5 * (tri.df[4] / area(4) + tri.df[5] / area(5));
    let ex = (tri.w[0] + tri.w[1]) / len[0];
    let ey = (tri.w[2] + tri.w[3]) / len[1];
    let (nx, ny) = (-ex, -ey);
    let nu = 0.5 * (nx + ny);
    let gauge = if z_frictionless { tri.df[0].abs().max(tri.df[2].abs()) / (0.5 * (tri.df[4].abs() + tri.df[5].abs())) } else { 0.0 };
    Ok(Stiffness {
        particles: world.len(),
        rattlers: net.rattlers,
        springs: net.springs.len(),
        sliding: net.sliding,
        dofs: live.len(),
        decoupled_dofs: decoupled,
        free_modes: [iso.free_modes, tri.free_modes],
        bulk_modulus: bulk,
        young_modulus: sz,
        poisson: nu,
        poisson_x: nx,
        poisson_y: ny,
        shear_modulus: sz / (2.0 * (1.0 + nu)),
        iso_axis_moduli: axis,
        constrained_modulus: oz,
        lateral_ratio: olat / oz,
        gauge_reaction: gauge,
        residual: iso.residual.max(tri.residual).max(oed.residual),
        min_pivot: iso.min_pivot.min(tri.min_pivot).min(oed.min_pivot),
        factor_nnz: iso.factor_nnz.max(tri.factor_nnz),
        geometric_ratio: net.geometric_ratio,
    })
}
