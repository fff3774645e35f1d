//! The sequential DEM loop: state, neighbour search, integration, walls and servo.
//!
//! [`World`] holds the particles (struct of arrays), six box walls, the contact model and
//! the contact list, and advances them with [`World::step`]. One step, at time `t`:
//!
//! 1. rebuild the Verlet list if a particle moved more than half the skin ([`neighbour`]);
//! 2. for each listed pair in `(i, j)` order: geometry ([`crate::geom`]) → law
//!    ([`crate::law::Interaction`], built from [`Params`] and prepared once per step: the
//!    stiffness from [`crate::phys`], `Fn = Kn δ` (+ optional viscous normal damping),
//!    tangential force with history and Coulomb slip, the law's own moments, updating the
//!    pair's [`crate::law::ContactState`]) → accumulate, forces applied at the contact point
//!    (torques); then each particle against the six walls ([`crate::law::WallLaw`]: the
//!    paper's linear frictionless spring `Kn_wall`, or Hertz–Mindlin with Coulomb friction,
//!    the wall an elastic half-space);
//! 3. the watchdog (overlap limit, non-finite force);
//! 4. Cundall local damping per degree of freedom, then leapfrog (second order):
//!    `v(t+h/2) = v(t−h/2) + h F/m`, `x(t+h) = x(t) + h v(t+h/2)`; spheres: `ω += h T/I`;
//!    non-spherical bodies: kick of the world angular momentum `L += h T`, then the free
//!    rotation by the DLM splitting ([`rotation`]);
//! 5. walls move (velocity or servo, [`wall`]); the watchdog checks non-finite states and
//!    energy blow-up; only then is the new state committed, so a tripped step leaves the last
//!    good state in place.
//!
//! Deterministic: no hashing, fixed summation order, no dependence on the rebuild schedule
//! (pairs not in contact contribute nothing, and the history is carried by pair).
//!
//! Contact forces use the velocities of the last half step (leapfrog), so `Δu = v_t Δt` and
//! the viscous damping lag by half a step: an O(β ω Δt) error in the restitution (below).
//! Spheres skip all orientation work (their orientation stays the identity); superellipsoids
//! go through [`crate::geom::contact`] (per-pair warm start kept with the history) and, for
//! HM, [`crate::geom::contact_curvatures`] → the shape's curvature bounds →
//! [`crate::phys::hertz_mindlin_elliptic`].
//!
//! Verified (kernels/tests/dem_*.rs), measured:
//!
//! | check | known answer | measured |
//! |---|---|---|
//! | undamped sphere collision, HM / LS | energy conserved | 3.0e-7 / 2.9e-6 relative |
//! | damped LS sphere–wall impact | `e = exp(−πβ/√(1−β²))` | ≤ 1.7e-2·β relative (β ≤ 0.5) |
//! | simple-cubic lattice, servo 0.1–1 MPa | analytic Hertz / linear lattice law | ≤ 1.2e-9 (HM), 4.4e-8 (LS) of the compression |
//! | free asymmetric top, 10⁶ steps | `L`, `E` conserved | 2.3e-16, 6.9e-7 |
//! | servo on 216 random spheres, 100 kPa | holds target | overshoot 0.17 %, ±2 % after 3 760 steps |
//! | superellipsoid with equal axes, ε = 1 | sphere path | positions within 1e-7 R |
//! | tumbling superellipsoids, LS / HM | LS conserves energy; HM is not conservative | 4.3e-6 / +5.06e-3 (step-independent) |
//! | neighbour list | brute force | identical contact sets (proptest) |
//! | checkpoint, killed process | uninterrupted run | bit-identical output |
//! | HM sphere–wall impact, tc/200 → tc/400 (`dem_wall.rs`) | Hertz theory, R* = r | Fmax 4.4e-6, δmax 2.9e-6, tc 3.2e-6, e 2.3e-9 (second order) |
//! | damped HM sphere–wall impact, β = 0.05 / 0.2 / 0.5 | RK4 of the damped Hertz impact | e within 2.7e-5 / 3.9e-5 / 4.0e-4 at tc/400 |
//! | oblique impact on a frictional HM wall, 70°, μ = 0.092 | gross-sliding impulse solution | et 1.3e-16, ω r 7.1e-11 relative |
//! | sphere sliding on a frictional HM wall | `|Fs| = μ Fn`; `m (r−δ) v − I ω` conserved; stick time | 1e-14; 1.5e-13; within 0.6 step |
//! | unit superellipsoid on a frictional HM wall | sphere path | 3.6e-14 (elliptical kernel, curvatures) |
//! | ellipsoid tip (ρ = 4000, 1000 /m) on an HM wall, δ = 1 µm | `hm_elliptic.csv` (quadrature) | Fn 1.1e-12, kn 3.7e-13, ks 3.7e-13 |

mod error;
pub mod neighbour;
mod params;
mod particle;
mod records;
pub mod restore;
pub mod rotation;
mod step;
mod timestep;
pub mod wall;
mod world;

pub use error::{FailedPair, Other, StepError, Trip};
pub use neighbour::NeighbourList;
pub use params::Params;
pub use particle::ParticleSpec;
pub use records::{reuse_rates, separation_certificate, ContactRecord, ContactReuse, PairState, WallContactRecord};
pub use wall::{box_extent, wall_area, wall_coordinate, ServoParams, Wall, WallControl};
pub use world::{StepStats, World};

/// The paper's scaled density of quartz: ρ = 2650 · 10⁶ kg/m³ (density scaling, §"DEM
/// simulations").
pub const PAPER_DENSITY: f64 = 2650e6;
