//! The paper's true-triaxial laboratory: grain size distribution, specimen generation,
//! preparation and loading protocols, recorders, snapshots (CSV, VTK) and figures.
//!
//! The protocols drive a `Rig` — the DEM system behind a small interface of wall
//! motions, stresses and contact snapshots — so that the protocol logic is testable alone.
//!
//! | module | role |
//! |---|---|
//! | [`gsd`], [`rng`], [`shapes`], [`specimen`] | sizes (Ottawa 20–30 analogue), seeded RNG, volumes and bounding radii, gas generation (step a) |
//! | [`protocol`] | the `Rig` trait, the wall servo, gas compression, cycling, consolidation (b–d), the three loading paths |
//! | [`world_rig`] | `Rig` for the kernel's `dem::World` |
//! | [`snapshot`], [`measures`], [`record`] | plain-data state, the paper's measures (eq. 6–12), the CSV recorder |
//! | [`vtk`], [`figures`] | snapshots (CSV, VTK legacy) and the SVG figures |
//! | [`triaxial`], [`progress`], [`cli`] | scene (TOML), orchestration with checkpoints, progress bar, sub-commands |

pub mod gsd;
pub mod rng;
pub mod shapes;
pub mod curvature_error;
pub mod specimen;
pub mod measures;
pub mod record;
pub mod snapshot;
pub mod vtk;
pub mod protocol;
pub mod world_rig;
pub mod progress;
pub mod triaxial;
pub mod cli;
pub mod figures;
