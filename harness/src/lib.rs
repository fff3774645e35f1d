//! curvdem-harness: drives YADE and LIGGGHTS on inputs generated from one case description,
//! parses their output, compares with the curvdem kernels and writes a report.
//!
//! Layout: [`cases`] holds one folder per case ([`cases::two_sphere`], [`cases::impact`],
//! [`cases::rolling`], [`cases::curved`], [`cases::packing`], [`cases::cost`]), each with its
//! description (`spec`), one runner per code (`yade`, `liggghts`, `curvdem`; case 6, the
//! curved chain, is curvdem against mpmath references only) and the orchestration (`mod`), and the suite that runs
//! them ([`cases::run_selected`]); [`codes`] finds and starts YADE and LIGGGHTS; shared:
//! [`compare`] (checks), [`report`] (markdown, CSV), [`svg`] (overlays), [`tol`] (named
//! tolerances), [`trace`] (contact samples), [`run`] (running a program); [`perturb`]: the
//! perturbation study (wrong variants of curvdem, which checks catch them).

pub mod cases;
pub mod error;
pub use error::{Error, Result};
pub mod codes;
pub mod compare;
pub mod perturb;
pub mod report;
pub mod run;
pub mod svg;
pub mod tol;
pub mod trace;
