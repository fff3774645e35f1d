//! Output helpers shared by the curvdem laboratory (crate `curvdem`) and the cross-code
//! harness (crate `curvdem-harness`): dependency-free SVG charts ([`plot`]) and atomic file
//! writes ([`write_atomic`]).

pub mod atomic;
pub mod plot;

pub use atomic::write_atomic;
