//! `curvdem eval` kernels of the special functions and the Hertz–Mindlin stiffness:
//! `elliptic`, `ellipse-ratio`, `hm`, `hm-sphere`.

use crate::cli::csv_eval::RowKernel;
use crate::cli::error::{Error as CliError, Result};
use curvdem_kernels::phys::{hertz_mindlin_elliptic, hertz_mindlin_sphere, ContactCurvatures, ElasticMaterial};
use curvdem_kernels::special::{ellipse_ratio, elliptic_ke};
use curvdem_kernels::{Error, Method};

fn material(g: f64, nu: f64, gname: &str, nuname: &str) -> Result<ElasticMaterial> {
    ElasticMaterial::new(g, nu).map_err(|e| match e {
        Error::InvalidParameter { name: "G", value, range } => column(gname, value, range),
        Error::InvalidParameter { name: _, value, range } => column(nuname, value, range),
        other => other.into(),
    })
}

fn column(name: &str, value: f64, range: &str) -> CliError { CliError::Column { column: name.to_string(), value: value.to_string(), range: range.to_string() } }

/// A kernel error with the kernel's parameter name as the column.
fn col(e: Error) -> CliError {
    match e {
        Error::InvalidParameter { name, value, range } => column(name, value, range),
        other => other.into(),
    }
}

/// `elliptic`: in `m` → out `K,E,D1,D2`.
pub struct Elliptic(pub Method);
impl RowKernel for Elliptic {
    fn inputs(&self) -> &'static [&'static str] { &["m"] }
    fn outputs(&self) -> &'static [&'static str] { &["K", "E", "D1", "D2"] }
    fn eval(&self, i: &[f64], o: &mut Vec<f64>) -> Result<()> {
        let ke = elliptic_ke(i[0], self.0).map_err(col)?;
        o.extend([ke.k, ke.e, ke.d1, ke.d2]);
        Ok(())
    }
}

/// `ellipse-ratio`: in `beta` → out `alpha`.
pub struct EllipseRatio(pub Method);
impl RowKernel for EllipseRatio {
    fn inputs(&self) -> &'static [&'static str] { &["beta"] }
    fn outputs(&self) -> &'static [&'static str] { &["alpha"] }
    fn eval(&self, i: &[f64], o: &mut Vec<f64>) -> Result<()> {
        o.push(ellipse_ratio(i[0], self.0).map_err(col)?.alpha);
        Ok(())
    }
}

/// `hm`: elliptical Hertz–Mindlin.
pub struct Hm(pub Method);
impl RowKernel for Hm {
    fn inputs(&self) -> &'static [&'static str] { &["rho1_i", "rho2_i", "rho1_j", "rho2_j", "omega", "delta", "G_i", "nu_i", "G_j", "nu_j"] }
    fn outputs(&self) -> &'static [&'static str] { &["alpha", "a", "b", "Fn", "Kn", "kn", "kx", "ky", "ks"] }
    fn eval(&self, i: &[f64], o: &mut Vec<f64>) -> Result<()> {
        let c = ContactCurvatures { rho1_i: i[0], rho2_i: i[1], rho1_j: i[2], rho2_j: i[3], omega: i[4] };
        let mi = material(i[6], i[7], "G_i", "nu_i")?;
        let mj = material(i[8], i[9], "G_j", "nu_j")?;
        let h = hertz_mindlin_elliptic(&c, i[5], &mi, &mj, self.0).map_err(col)?;
        o.extend([h.alpha, h.a, h.b, h.fn_, h.kn_secant, h.kn, h.kx, h.ky, h.ks]);
        Ok(())
    }
}

/// `hm-sphere`: Hertz–Mindlin of two spheres (eq. 3–4; one method).
pub struct HmSphere;
impl RowKernel for HmSphere {
    fn inputs(&self) -> &'static [&'static str] { &["R_i", "R_j", "delta", "G_i", "nu_i", "G_j", "nu_j"] }
    fn outputs(&self) -> &'static [&'static str] { &["Fn", "Kn", "kn", "ks"] }
    fn eval(&self, i: &[f64], o: &mut Vec<f64>) -> Result<()> {
        let mi = material(i[3], i[4], "G_i", "nu_i")?;
        let mj = material(i[5], i[6], "G_j", "nu_j")?;
        let h = hertz_mindlin_sphere(i[0], i[1], i[2], &mi, &mj).map_err(col)?;
        o.extend([h.fn_, h.kn_secant, h.kn, h.ks]);
        Ok(())
    }
}
