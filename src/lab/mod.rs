//! The paper's true-triaxial laboratory: grain size distribution, specimen generation,
//! preparation and loading protocols, recorders, snapshots (CSV, VTK) and figures.
//!
//! The protocols drive a `Rig` — the DEM system behind a small interface of wall
//! motions, stresses and contact snapshots — so that the protocol logic is testable alone.

pub mod gsd;
pub mod rng;
pub mod shapes;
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
