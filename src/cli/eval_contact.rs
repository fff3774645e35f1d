//! `curvdem eval contact`: contact detection between two posed bodies per row.
//!
//! Inputs, for each body with suffix `_i` or `_j`: `rx,ry,rz,eps1,eps2,x,y,z,qw,qx,qy,qz`
//! (a body with `rx = ry = rz` and `eps1 = eps2 = 1` is a sphere; the quaternion is
//! normalised, so it need not be unit). Outputs:
//! `touching` (1/0), `delta`, contact normal `nx,ny,nz` (from i to j), contact point
//! `cx,cy,cz`, principal curvatures `rho1_i,rho2_i,rho1_j,rho2_j`, the angle `omega`, the
//! solver `iterations` and `status` (0 converged, 1 fallback, 2 failed). Rows without contact
//! have `touching = 0` and zeros elsewhere; a failed solve has `status = 2`.

use crate::cli::csv_eval::RowKernel;
use crate::cli::error::{Error as CliError, Result};
use curvdem_kernels::geom::{contact, contact_curvatures, ContactStatus, Pose, WarmStart};
use curvdem_kernels::shape::{Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Error, Quat, Vec3};

/// The `contact` row kernel.
pub struct ContactKernel;

const INPUTS: &[&str] = &[
    "rx_i", "ry_i", "rz_i", "eps1_i", "eps2_i", "x_i", "y_i", "z_i", "qw_i", "qx_i", "qy_i", "qz_i",
    "rx_j", "ry_j", "rz_j", "eps1_j", "eps2_j", "x_j", "y_j", "z_j", "qw_j", "qx_j", "qy_j", "qz_j",
];
const OUTPUTS: &[&str] = &[
    "touching", "delta", "nx", "ny", "nz", "cx", "cy", "cz", "rho1_i", "rho2_i", "rho1_j", "rho2_j", "omega", "iterations", "status",
];

fn body(v: &[f64], suffix: &'static str) -> Result<(Shape, Pose)> {
    let named = |source: Error| CliError::Body { suffix, source };
    let shape = if v[0] == v[1] && v[1] == v[2] && v[3] == 1.0 && v[4] == 1.0 {
        Shape::Sphere(Sphere::new(v[0]).map_err(named)?)
    } else {
        Shape::Superellipsoid(Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).map_err(named)?)
    };
    let q = Quat::new(v[8], v[9], v[10], v[11])
        .try_normalize()
        .ok_or(CliError::Quaternion { suffix })?;
    Ok((shape, Pose { position: Vec3::new(v[5], v[6], v[7]), orientation: q }))
}

impl RowKernel for ContactKernel {
    fn inputs(&self) -> &'static [&'static str] { INPUTS }
    fn outputs(&self) -> &'static [&'static str] { OUTPUTS }
    fn eval(&self, x: &[f64], out: &mut Vec<f64>) -> Result<()> {
        let (si, pi) = body(&x[0..12], "_i")?;
        let (sj, pj) = body(&x[12..24], "_j")?;
        match contact(&si, &pi, &sj, &pj, &mut WarmStart::default()) {
            Ok(Some(c)) => {
                for (b, sfx) in [(&si, "_i"), (&sj, "_j")] {
                    if let Shape::Superellipsoid(s) = b {
                        crate::cli::eval_shape::check_curvature_sizes(&[s.rx, s.ry, s.rz], [&format!("rx{sfx}") as &str, &format!("ry{sfx}"), &format!("rz{sfx}")])?;
                    }
                }
                let k = contact_curvatures(&si, &pi, &sj, &pj, &c)?;
                let status = match c.status { ContactStatus::Converged => 0.0, ContactStatus::Fallback => 1.0, ContactStatus::Failed => 2.0 };
                out.extend_from_slice(&[
                    1.0, c.delta, c.normal.x, c.normal.y, c.normal.z, c.point.x, c.point.y, c.point.z,
                    k.rho1_i, k.rho2_i, k.rho1_j, k.rho2_j, k.omega, c.iterations as f64, status,
                ]);
            }
            Ok(None) => out.extend_from_slice(&[0.0; 15]),
            Err(Error::NotConverged { iterations, .. }) => {
                out.extend_from_slice(&[0.0; 13]);
                out.extend_from_slice(&[iterations as f64, 2.0]);
            }
            Err(e) => return Err(e.into()),
        }
        Ok(())
    }
}
