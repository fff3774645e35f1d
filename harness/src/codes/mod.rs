//! The external codes: how each is found and started, and the material conversion both share.
//! Nothing here knows a case; the decks and their outputs live with the cases
//! (`cases/<case>/yade.rs`, `cases/<case>/liggghts.rs`).

pub mod liggghts;
pub mod yade;

use curvdem_kernels::phys::ElasticMaterial;

/// Young's modulus and Poisson ratio that YADE and LIGGGHTS take for a material given as
/// (G, ν): `E = 2 G (1 + ν)`.
pub fn young(mat: &ElasticMaterial) -> f64 {
    2.0 * mat.shear_modulus * (1.0 + mat.poisson)
}
