//! The command-line interface: one module per sub-command.

pub mod csv_eval;
pub mod error;
pub mod lab;
pub mod recommend;
pub mod stiffness;
pub mod study;
pub mod analyse;
pub mod eval_special;
pub mod eval_shape;
pub mod eval_contact;

use crate::cli::csv_eval::RowKernel;

/// `println!` for the CLI's reports that returns the write's error ([`Error::Stdout`]) instead
/// of panicking, so that a closed pipe (`curvdem … | head`) ends the command cleanly.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => { $crate::cli::write_stdout(format_args!("{}\n", format_args!($($arg)*))) };
}

/// [`outln`] without the line end (`print!`).
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => { $crate::cli::write_stdout(format_args!($($arg)*)) };
}

/// Writes `text` to standard output ([`outln`], [`out`]).
pub fn write_stdout(text: std::fmt::Arguments<'_>) -> Result<()> {
    use std::io::Write as _;
    std::io::stdout().lock().write_fmt(text).map_err(Error::Stdout)
}
pub use crate::cli::error::{Error, Result};
use curvdem_kernels::Method;

/// Parses `--method`.
pub fn parse_method(s: &str) -> Result<Method> {
    match s {
        "accurate" => Ok(Method::Accurate),
        "paper" => Ok(Method::Paper),
        _ => Err(Error::Flag { flag: "--method", valid: "`accurate` or `paper`", given: s.to_string() }),
    }
}

/// The names of the kernels `curvdem eval` knows, in the order `eval --help` lists them, with
/// a one-line description each.
pub const EVAL_KERNELS: &[(&str, &str)] = &[
    ("elliptic", "complete elliptic integrals K, E and D1 = (K-E)/m, D2 = ((1-m)K-E)/m; 0 <= m < 1 (--method)"),
    ("ellipse-ratio", "contact-ellipse semi-axis ratio alpha = a/b from beta = A/B, 1 <= beta <= 1e8 (--method)"),
    ("hm", "elliptical Hertz-Mindlin stiffness from the contact curvatures, paper eq. 13-25 (--method)"),
    ("hm-sphere", "Hertz-Mindlin stiffness of two spheres, paper eq. 3-4"),
    ("curvature", "superellipsoid surface point, normal and principal curvatures at (theta, phi), body frame"),
    ("contact", "contact detection between two posed bodies (sphere if rx = ry = rz, eps1 = eps2 = 1)"),
];

/// The text `curvdem eval --help` prints after the options: every kernel with its input and
/// output columns, taken from the kernels themselves so that it cannot go stale.
pub fn eval_help() -> String {
    let mut o = String::from("Kernels (input columns must be present in the header; extra columns pass through):
");
    for (name, what) in EVAL_KERNELS {
        let Ok(k) = eval_kernel(name, Method::Accurate) else { continue };
        o.push_str(&format!("\n  {name}: {what}\n    in:  {}\n    out: {}\n", k.inputs().join(","), k.outputs().join(",")));
    }
    o.push_str("\nA row whose inputs are out of range, or whose outputs are not finite, is an error naming the\nrow, the column and the valid range (exit status 2); rows before it have been written.\nExample: printf 'm\\n0.5\\n' | curvdem eval elliptic");
    o
}

/// The kernels `curvdem eval` knows, by name. Each entry lives in its own module.
pub fn eval_kernel(name: &str, method: Method) -> Result<Box<dyn RowKernel>> {
    let _ = method;
    match name {
        "contact" => Ok(Box::new(eval_contact::ContactKernel)),
        // one arm per kernel, e.g. "elliptic" => Ok(Box::new(eval_special::Elliptic(method))),
        "elliptic" => Ok(Box::new(eval_special::Elliptic(method))),
        "ellipse-ratio" => Ok(Box::new(eval_special::EllipseRatio(method))),
        "hm" => Ok(Box::new(eval_special::Hm(method))),
        "hm-sphere" => Ok(Box::new(eval_special::HmSphere)),
        "curvature" => Ok(Box::new(eval_shape::Curvature)),
        _ => Err(Error::UnknownKernel { name: name.to_string(), known: EVAL_KERNELS.iter().map(|k| k.0).collect() }),
    }
}
