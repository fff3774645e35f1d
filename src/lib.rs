//! curvdem: the laboratory on top of `curvdem-kernels` — scenes, test protocols
//! (preparation, triaxial), analysis, output, and the command-line interface.

pub mod cli;
pub mod io_util;
pub mod plot;
pub mod lab;
pub mod checkpoint;
