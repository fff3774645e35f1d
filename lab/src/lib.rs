//! curvdem-lab: the paper's true-triaxial laboratory on the kernels' DEM loop — grain size
//! distribution, specimen generation, preparation and loading protocols, recorders, snapshots
//! (CSV, VTK) and figures — with the scenes of `curvdem run` and the exact JSON checkpoints.
//! Beneath the CLI (crate `curvdem`) and usable by the harness.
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
//! | [`triaxial`], [`progress`] | the triaxial scene (TOML), orchestration with checkpoints, progress bar |
//! | [`scene`], [`checkpoint`] | `curvdem run` scenes (one DEM world); checkpoints and run manifests |
//! | [`error`] | the crate's [`Error`]: the field, file or checkpoint refused, and the valid range |
//! | [`stiffness`] | small-strain moduli of a packing from its contact network (faer sparse Cholesky) |
//! | [`study`], [`recommend`] | accuracy against cost over a triaxial test (`curvdem study`); the cheapest model, method and step within a tolerance from the committed study tables |
//! | [`analyse`] | the micro-structure figures (Fig. 6 stiffness, Fig. 7 local void ratio of spheres, Fig. 8 contact-force PDF) with their fits, from snapshots |

pub mod error;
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
pub mod figures;
pub mod scene;
pub mod checkpoint;
pub mod stiffness;
pub mod study;
pub mod recommend;
pub mod analyse;

pub use curvdem_output::plot;
pub use error::{Error, Result};

/// Atomic file writes (curvdem-output's) and reading text files, gzip-compressed or not.
pub mod io_util {
    use std::io::Read;
    use std::path::Path;

    use crate::error::{Error, Result};
    pub use curvdem_output::write_atomic;

    /// A file's text, gunzipped when its name ends in `.gz`; errors name the path.
    pub fn read_text(path: &Path) -> Result<String> {
        let bytes = std::fs::read(path).map_err(|e| Error::io("reading", path, e))?;
        if path.extension().is_some_and(|e| e == "gz") {
            let mut s = String::new();
            flate2::read::GzDecoder::new(&bytes[..]).read_to_string(&mut s).map_err(|e| Error::io("decompressing (gzip)", path, e))?;
            Ok(s)
        } else {
            String::from_utf8(bytes).map_err(|e| Error::parse_file(path, e))
        }
    }
}

/// Formats a float with 17 significant digits (round-trip exact); NaN and inf as words.
pub fn fmt17(x: f64) -> String {
    if x.is_finite() { format!("{:.16e}", x) } else if x.is_nan() { "NaN".into() } else if x > 0.0 { "inf".into() } else { "-inf".into() }
}
