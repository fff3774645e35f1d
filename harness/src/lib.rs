//! curvdem-harness: drives YADE and LIGGGHTS on inputs generated from one case description,
//! parses their output, compares with the curvdem kernels and writes a report.
//!
//! Layout: [`case`] (descriptions shared by all codes), [`yade`] and [`liggghts`] (deck, run,
//! parse), [`reference`] (closed form and documented history rules), [`compare`] (checks),
//! [`report`] (markdown, CSV, SVG), one module per case ([`two_sphere`], [`impact`],
//! [`packing`], [`cost`]).

pub mod case;
pub mod compare;
pub mod cost;
pub mod curvdem_run;
pub mod impact;
pub mod liggghts;
pub mod packing;
pub mod reference;
pub mod report;
pub mod run;
pub mod svg;
pub mod tol;
pub mod trace;
pub mod two_sphere;
pub mod yade;
