//! curvdem: the laboratory on top of `curvdem-kernels` — scenes, test protocols
//! (preparation, triaxial), analysis, output, and the command-line interface.

pub mod checkpoint;
pub mod cli;
pub mod crosscheck;
pub mod lab;
pub mod scene;

pub use curvdem_output::plot;

/// Atomic file output (re-exported from `curvdem-output`).
pub mod io_util {
    pub use curvdem_output::write_atomic;
}
