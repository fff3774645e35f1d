//! The command-line interface: one module per sub-command.

pub mod csv_eval;
pub mod eval_special;
pub mod eval_shape;
pub mod eval_contact;

use crate::cli::csv_eval::RowKernel;
use curvdem_kernels::Method;

/// Parses `--method`.
pub fn parse_method(s: &str) -> Result<Method, String> {
    match s {
        "accurate" => Ok(Method::Accurate),
        "paper" => Ok(Method::Paper),
        _ => Err(format!("--method must be `accurate` or `paper`, got `{s}`")),
    }
}

/// The kernels `curvdem eval` knows, by name. Each entry lives in its own module.
pub fn eval_kernel(name: &str, method: Method) -> Result<Box<dyn RowKernel>, String> {
    let _ = method;
    match name {
        "contact" => Ok(Box::new(eval_contact::ContactKernel)),
        // one arm per kernel, e.g. "elliptic" => Ok(Box::new(eval_special::Elliptic(method))),
        "elliptic" => Ok(Box::new(eval_special::Elliptic(method))),
        "ellipse-ratio" => Ok(Box::new(eval_special::EllipseRatio(method))),
        "hm" => Ok(Box::new(eval_special::Hm(method))),
        "hm-sphere" => Ok(Box::new(eval_special::HmSphere)),
        "curvature" => Ok(Box::new(eval_shape::Curvature)),
        _ => Err(format!("unknown kernel `{name}`")),
    }
}
