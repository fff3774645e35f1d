//! curvdem: the laboratory on top of `curvdem-kernels` — scenes, test protocols
//! (preparation, triaxial), analysis, output, and the command-line interface.

pub mod checkpoint;
pub mod cli;
pub mod crosscheck;
pub mod io_util;
pub mod lab;
pub mod plot;
pub mod scene;
