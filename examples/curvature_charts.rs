//! Writes reference/charts/curvature_*.svg: the principal curvatures of paper-family
//! superellipsoids (rx = ry = 1, rz = η) along the latitude φ = 30° (θ from 0 to 90°) and along
//! the meridian θ = 45° (φ from 0 to 90°), on a log axis, with the regularisation bounds
//! (`curvature_limits`: floor 0.01/r_max, ceiling 100/r_min) drawn as dotted lines: where a
//! curve leaves the band the HM stiffness uses the bound instead. Curvature values below 1e-4
//! or above 1e4 (face centres of ε < 1, tips of ε > 1) are off the chart.
//!
//! Run: `cargo run --release --example curvature_charts` (from the repository root).

use curvdem::plot::{Axis, Chart, Series, Style};
use curvdem_kernels::shape::Superellipsoid;
use std::path::Path;

fn main() -> std::io::Result<()> {
    let n = 361;
    let deg = std::f64::consts::PI / 180.0;
    for &(eta, eps) in &[(1.0, 0.5), (1.5, 0.5), (1.25, 0.8), (1.0, 1.0), (1.5, 1.0), (1.0, 1.4), (1.5, 1.4)] {
        let s = Superellipsoid::paper_family(1.0, eta, eps).expect("valid paper shape");
        let lim = s.curvature_limits();
        let (mut e1, mut e2, mut m1, mut m2) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for i in 0..n {
            let a = 90.0 * i as f64 / (n - 1) as f64;
            let ce = s.curvature_at(a * deg, 30.0 * deg);
            e1.push((a, ce.rho1));
            e2.push((a, ce.rho2));
            let cm = s.curvature_at(45.0 * deg, a * deg);
            m1.push((a, cm.rho1));
            m2.push((a, cm.rho2));
        }
        let mut c = Chart::new(
            format!("Principal curvatures, eta = {eta}, eps = {eps} (rx = ry = 1)"),
            Axis::linear("angle (deg): theta on the latitude phi = 30; phi on the meridian theta = 45"),
            Axis::log("principal curvature (1/m)").with_range(1e-4, 1e4),
        )
        .with(Series::new("rho_I, latitude", e1, Style::Line))
        .with(Series::new("rho_II, latitude", e2, Style::Dashed))
        .with(Series::new("rho_I, meridian", m1, Style::Line))
        .with(Series::new("rho_II, meridian", m2, Style::Dashed));
        c.hlines.push((lim.rho_max, format!("ceiling {} (regularised above)", lim.rho_max)));
        c.hlines.push((lim.rho_min, format!("floor {:.4} (regularised below)", lim.rho_min)));
        let name = format!("curvature_eta{}_eps{}.svg", eta, eps).replace('.', "p").replace("psvg", ".svg");
        let path = Path::new("reference/charts").join(&name);
        c.write(&path)?;
        println!("{}", path.display());
    }
    Ok(())
}
