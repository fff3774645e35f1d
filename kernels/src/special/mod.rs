//! Special functions: complete elliptic integrals and the contact-ellipse semi-axis ratio.

pub mod ellipse_ratio;
pub mod elliptic;

pub use ellipse_ratio::{ellipse_ratio, EllipseRatio};
pub use elliptic::{elliptic_ke, EllipticKE};
pub mod poly;
