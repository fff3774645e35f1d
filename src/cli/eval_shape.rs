//! `curvdem eval curvature`: superellipsoid surface point, outward normal and principal
//! curvatures at parametric angles.
//!
//! In: `rx,ry,rz,eps1,eps2,theta,phi` (m, m, m, –, –, rad, rad).
//! Out: `x,y,z,nx,ny,nz,rho1,rho2,d1x,d1y,d1z`, all in the body frame: the point `R(θ, φ)`,
//! the outward unit normal, the principal curvatures ρI ≥ ρII (1/m, ≥ 0) and the unit
//! direction of ρI. Default route of `Superellipsoid::curvature` (implicit Hessian; spheres and
//! ellipsoids in closed form), not regularised. NaN-free: at umbilic points (every point of a
//! sphere, poles of a spheroid) any unit tangent is a principal direction and a deterministic
//! one is returned; at tips of ε > 1 shapes the diverging curvature is returned as a large
//! finite number (the coordinate is floored at 1e-12 relative). Semi-axes must lie in
//! [1e-50, 1e50] m (`tol::CURVATURE_SIZE_MIN`, `MAX`: beyond 1e±80 the result is wrong).

use crate::cli::csv_eval::RowKernel;
use crate::cli::error::{Error, Result};
use curvdem_kernels::shape::Superellipsoid;
use curvdem_kernels::tol::{CURVATURE_SIZE_MAX, CURVATURE_SIZE_MIN};

/// Semi-axes in the range where the curvature is accurate
/// ([`curvdem_kernels::tol::CURVATURE_SIZE_MIN`] … `MAX`); the error names the column.
pub fn check_curvature_sizes(axes: &[f64], names: [&str; 3]) -> Result<()> {
    for (&r, name) in axes.iter().zip(names) {
        if !(r >= CURVATURE_SIZE_MIN && r <= CURVATURE_SIZE_MAX) {
            return Err(Error::Column { column: name.to_string(), value: format!("{r:e}"), range: format!("1e-50 <= {name} <= 1e50 m (outside, the curvature loses all accuracy)") });
        }
    }
    Ok(())
}

/// The `curvature` kernel.
pub struct Curvature;

impl RowKernel for Curvature {
    fn inputs(&self) -> &'static [&'static str] { &["rx", "ry", "rz", "eps1", "eps2", "theta", "phi"] }
    fn outputs(&self) -> &'static [&'static str] { &["x", "y", "z", "nx", "ny", "nz", "rho1", "rho2", "d1x", "d1y", "d1z"] }
    fn eval(&self, v: &[f64], out: &mut Vec<f64>) -> Result<()> {
        let s = Superellipsoid::new(v[0], v[1], v[2], v[3], v[4])?;
        check_curvature_sizes(&v[0..3], ["rx", "ry", "rz"])?;
        for (name, x) in [("theta", v[5]), ("phi", v[6])] {
            if !x.is_finite() {
                return Err(Error::Angle { name, value: x });
            }
        }
        let p = s.point(v[5], v[6]);
        let n = s.outward_normal(p);
        let c = s.curvature(p);
        out.extend_from_slice(&[p.x, p.y, p.z, n.x, n.y, n.z, c.rho1, c.rho2, c.dir1.x, c.dir1.y, c.dir1.z]);
        Ok(())
    }
}
