//! Mass properties the lab needs to size and place grains: volume and bounding radius.
//!
//! [`volume`] and [`bounding_radius`] call the kernel's `Superellipsoid::volume` and
//! `Superellipsoid::bounding_radius`; the routines below derive the same quantities by another
//! route (Γ closed form, grid search) and serve as cross-checks in `tests/lab_gsd_specimen.rs`.
//!
//! Superellipsoid volume (surface of `kernels::shape::superellipsoid`, normalised coordinates):
//! the cross-section at height z is the super-ellipse `|x|^(2/ε1) + |y|^(2/ε1) ≤ (1 − |z|^(2/ε2))^(ε2/ε1)`
//! of area `A1 (1 − |z|^(2/ε2))^ε2`, `A1 = 4 Γ(1+ε1/2)² / Γ(1+ε1)`; integrating over z,
//!
//! `V = rx ry rz · 8 Γ(1+ε1/2)² Γ(1+ε2/2) Γ(1+ε2) / (Γ(1+ε1) Γ(1+3ε2/2))`,
//!
//! which is `4π/3 rx ry rz` at ε1 = ε2 = 1 and `8 rx ry rz` as ε → 0 (a box). Γ is evaluated by
//! the Lanczos approximation (g = 7, 9 terms; relative error < 1e-14 on [1, 3]).
//!
//! The bounding radius is the largest `|R(θ, φ)|` over the parametric surface, found on a grid in
//! the first octant refined three times around the best point, then enlarged by
//! [`BOUNDING_SAFETY`] so that it is an upper bound.

use curvdem_kernels::shape::{Shape, Superellipsoid};

/// Relative enlargement of the searched bounding radius: the refined grid locates the maximum of
/// the smooth function |R|² to better than 1e-8 relative; 1e-6 keeps the bound conservative.
pub const BOUNDING_SAFETY: f64 = 1e-6;

/// Γ(x) for x > 0 by the Lanczos approximation (g = 7, n = 9 coefficients of Godfrey).
#[allow(clippy::excessive_precision)]
pub fn gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_93,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_13,
        -176.615_029_162_140_59,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_571_6e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, &c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

/// Volume of a shape, m³.
pub fn volume(shape: &Shape) -> f64 {
    shape.volume()
}

/// Superellipsoid volume by the closed form above.
pub fn superellipsoid_volume(s: &Superellipsoid) -> f64 {
    let (e1, e2) = (s.eps1, s.eps2);
    let g = gamma;
    s.rx * s.ry * s.rz * 8.0 * g(1.0 + 0.5 * e1).powi(2) * g(1.0 + 0.5 * e2) * g(1.0 + e2) / (g(1.0 + e1) * g(1.0 + 1.5 * e2))
}

/// Radius of the smallest origin-centred sphere containing the shape, m.
pub fn bounding_radius(shape: &Shape) -> f64 {
    shape.bounding_radius()
}

/// Squared distance from the centre of the surface point at (θ, φ) in the first octant.
fn r2(s: &Superellipsoid, th: f64, ph: f64) -> f64 {
    let (ct, st, cp, sp) = (th.cos().max(0.0), th.sin().max(0.0), ph.cos().max(0.0), ph.sin().max(0.0));
    let x = s.rx * ct.powf(s.eps1) * cp.powf(s.eps2);
    let y = s.ry * st.powf(s.eps1) * cp.powf(s.eps2);
    let z = s.rz * sp.powf(s.eps2);
    x * x + y * y + z * z
}

/// The bounding radius of a superellipsoid by grid search with refinement.
pub fn superellipsoid_bounding_radius(s: &Superellipsoid) -> f64 {
    const N: usize = 48;
    let half_pi = std::f64::consts::FRAC_PI_2;
    let (mut lo_t, mut hi_t, mut lo_p, mut hi_p) = (0.0, half_pi, 0.0, half_pi);
    let mut best = (0.0, 0.0, r2(s, 0.0, 0.0));
    for _round in 0..4 {
        for i in 0..=N {
            for j in 0..=N {
                let th = lo_t + (hi_t - lo_t) * i as f64 / N as f64;
                let ph = lo_p + (hi_p - lo_p) * j as f64 / N as f64;
                let v = r2(s, th, ph);
                if v > best.2 { best = (th, ph, v); }
            }
        }
        let (dt, dp) = (2.0 * (hi_t - lo_t) / N as f64, 2.0 * (hi_p - lo_p) / N as f64);
        lo_t = (best.0 - dt).max(0.0);
        hi_t = (best.0 + dt).min(half_pi);
        lo_p = (best.1 - dp).max(0.0);
        hi_p = (best.1 + dp).min(half_pi);
    }
    best.2.sqrt() * (1.0 + BOUNDING_SAFETY)
}
