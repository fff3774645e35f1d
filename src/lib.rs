//! curvdem: the command-line interface over `curvdem-kernels` (`curvdem eval KERNEL`) and
//! `curvdem-lab` (`curvdem run`, `triaxial`, `demo`, `plot`), and the front of the cross-code
//! harness (`curvdem crosscheck`).

pub mod cli;
pub mod crosscheck;
