//! Contact stiffness: Hertz–Mindlin (sphere, elliptical) and linear spring.
//!
//! Pure formulas of the contact geometry and the materials: no history, no forces applied.

pub mod hertz_mindlin_sphere;
pub mod linear_spring;
pub mod material;

pub use hertz_mindlin_sphere::{hertz_mindlin_sphere, HmSphere};
pub use linear_spring::LinearSpring;
pub use material::ElasticMaterial;
pub mod hertz_mindlin_elliptic;
pub use hertz_mindlin_elliptic::{hertz_mindlin_elliptic, hertz_mindlin_elliptic_unchecked, relative_curvatures, ContactCurvatures, HmElliptic};
