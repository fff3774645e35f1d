//! `curvdem analyse DIR… [--out DIR] [--points-per-particle N]`: the paper's Fig. 6 (contact
//! stiffness histograms with Gaussian and Weibull fits), Fig. 7 (local void ratios of the
//! Laguerre cells of spheres, the set-Voronoi cells of superellipsoids, with lognormal fits)
//! and Fig. 8 (PDF of fn/⟨fn⟩ with the eq. 10 fits) from the laboratory's snapshots
//! (`curvdem_lab::analyse`): SVG figures and CSV values.

use curvdem_lab::analyse::{analyse, AnalyseOptions, DEFAULT_POINTS};
use std::path::PathBuf;

/// Flags of `curvdem analyse`.
#[derive(clap::Args, Debug)]
pub struct AnalyseArgs {
    /// Run directories of `curvdem triaxial`, or the campaign's packed runs
    /// (`reference/lab/campaign/g1-5000-s1`): consolidated worlds `G?-MODEL.world.json[.gz]`,
    /// snapshots `G?-MODEL-compression_{start,end}_{contacts,particles}.csv[.gz]`.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Where to write the SVG and CSV files.
    #[arg(long, default_value = "analyse")]
    pub out: PathBuf,
    /// Histogram bins (2..=10000).
    #[arg(long, default_value_t = 40)]
    pub bins: usize,
    /// Surface points per grain of the set-Voronoi cells of non-spherical grains (Fig. 7),
    /// 10..=2000; spheres take their exact Laguerre cells.
    #[arg(long, default_value_t = DEFAULT_POINTS)]
    pub points_per_particle: usize,
}

/// Runs the command.
pub fn run(a: AnalyseArgs) -> Result<(), super::Error> {
    let r = analyse(&a.dirs, &a.out, &AnalyseOptions { bins: a.bins, points_per_particle: a.points_per_particle })?;
    for i in &r.inputs {
        crate::outln!("{i}")?;
    }
    for s in &r.stiffness {
        let better = if s.weibull.ks_distance < s.gauss.ks_distance { "Weibull" } else { "Gaussian" };
        crate::outln!(
            "fig6 {}/{}-{} {} {}: n {}, mean {:.4e} N/m, sd {:.4e}; Gaussian μ {:.4e} σ {:.4e} D {:.4}; Weibull λ {:.4e} k {:.3} D {:.4} ({better} closer)",
            s.dir, s.group, s.model, s.when.name(), s.quantity, s.n, s.mean, s.sd, s.gauss.mu, s.gauss.sigma, s.gauss.ks_distance, s.weibull.scale, s.weibull.shape, s.weibull.ks_distance
        )?;
    }
    for f in &r.forces {
        crate::outln!(
            "fig8 {}/{}-{} {}: n {}, ⟨fn⟩ {:.4e} N; β1 {:.3} (D {:.4}), α1 {:.3} (D {:.4}); within 0.5–2⟨fn⟩ {:.1} %, below 0.1⟨fn⟩ {:.1} %, below ⟨fn⟩ {:.1} %",
            f.dir, f.group, f.model, f.when.name(), f.n, f.mean_fn, f.eq10.beta1, f.eq10.ks_below, f.eq10.alpha1, f.eq10.ks_above, 100.0 * f.share_05_2, 100.0 * f.share_below_01, 100.0 * f.share_below_1
        )?;
    }
    for v in &r.voids {
        crate::outln!(
            "fig7 {}/{}-{} {}: {} {} cells{} (box: {}), e {:.4}, eq. 9 e_ms/e − 1 = {:.1e}, cells/box − 1 = {:.1e}; lognormal m {:.4} s {:.4}",
            v.dir, v.group, v.model, v.when.name(), v.n, v.method, if v.points_per_particle > 0 { format!(", {} points per grain", v.points_per_particle) } else { String::new() }, v.box_source, v.e_global, v.e_ms / v.e_global - 1.0, v.tiling_error, v.lognormal_m, v.lognormal_s
        )?;
    }
    crate::outln!("wrote {} files to {}", r.written.len(), a.out.display())?;
    Ok(())
}
