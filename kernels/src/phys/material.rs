//! Isotropic elastic material constants and the contact moduli built from them.

use crate::error::{check_closed, check_positive, Error};

/// An isotropic elastic solid: shear modulus `G` (Pa) and Poisson ratio `ν`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct ElasticMaterial {
    /// Shear modulus G, Pa, `0 < G < inf`.
    pub shear_modulus: f64,
    /// Poisson ratio ν, `0 <= ν <= 0.5` (the range over which the paper's bounds hold).
    pub poisson: f64,
}

impl ElasticMaterial {
    /// Quartz as in the paper's Table 2: G = 29 GPa, ν = 0.31.
    pub const QUARTZ: ElasticMaterial = ElasticMaterial { shear_modulus: 29e9, poisson: 0.31 };

    /// Validated constructor: `G` in (0, inf) (field `G`), `ν` in [0, 0.5] (field `nu`).
    pub fn new(shear_modulus: f64, poisson: f64) -> Result<Self, Error> {
        check_positive("G", shear_modulus)?;
        check_closed("nu", poisson, 0.0, 0.5, "0 <= nu <= 0.5")?;
        Ok(ElasticMaterial { shear_modulus, poisson })
    }
}

/// Mindlin's compliance sums of the paper's eq. 25: `μ1 = 1/Gi + 1/Gj`, `μ2 = νi/Gi + νj/Gj`.
#[inline]
pub fn mindlin_mu(i: &ElasticMaterial, j: &ElasticMaterial) -> (f64, f64) {
    let mu1 = 1.0 / i.shear_modulus + 1.0 / j.shear_modulus;
    let mu2 = i.poisson / i.shear_modulus + j.poisson / j.shear_modulus;
    (mu1, mu2)
}

/// The equivalent contact shear modulus of eq. 20, `1/G* = (1−νi)/Gi + (1−νj)/Gj`.
/// It equals E*/2 with Hertz's `1/E* = (1−νi²)/Ei + (1−νj²)/Ej`.
#[inline]
pub fn contact_shear_modulus(i: &ElasticMaterial, j: &ElasticMaterial) -> f64 {
    1.0 / ((1.0 - i.poisson) / i.shear_modulus + (1.0 - j.poisson) / j.shear_modulus)
}
