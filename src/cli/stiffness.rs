//! `curvdem stiffness WORLD.json…`: the small-strain moduli of consolidated packings from their
//! contact networks (`curvdem_lab::stiffness`), printed and written as CSV.

use curvdem_lab::stiffness::{stiffness, NormalStiffness, Stiffness, StiffnessOptions};
use curvdem_lab::{checkpoint, fmt17};
use std::path::PathBuf;

/// Flags of `curvdem stiffness`.
#[derive(clap::Args, Debug)]
pub struct StiffnessArgs {
    /// World files written by the laboratory (`DIR/G1-HM.world.json`, checkpoints, bare worlds).
    #[arg(required = true)]
    pub worlds: Vec<PathBuf>,
    /// CSV of the results, one row per world.
    #[arg(long, default_value = "stiffness.csv")]
    pub csv: PathBuf,
    /// Rattler rule: particles with fewer contacts are removed, iteratively (>= 1).
    #[arg(long, default_value_t = 2)]
    pub min_contacts: usize,
    /// Accept free modes that the imposed strains leave unexcited (default: an error).
    #[arg(long)]
    pub allow_free_modes: bool,
    /// Secant normal stiffness Fn/δ instead of the tangent dFn/dδ (for comparison only).
    #[arg(long)]
    pub secant: bool,
    /// Lock the particle rotations (an upper bound).
    #[arg(long)]
    pub no_rotations: bool,
    /// Interparticle friction of the loading (default: the world's). The laboratory's
    /// consolidated specimens are frictionless; their shear uses the scene's (0.3 for G1):
    /// pass it to get the shear's initial stiffness.
    #[arg(long)]
    pub friction: Option<f64>,
    /// No tangential stiffness at sliding contacts.
    #[arg(long)]
    pub sliding_free: bool,
}

const HEADER: &str = "file,model,particles,rattlers,springs,sliding,dofs,decoupled_dofs,free_modes_iso,free_modes_triax,p_wall,bulk_modulus,young_modulus,poisson,poisson_x,poisson_y,shear_modulus,iso_axis_x,iso_axis_y,iso_axis_z,constrained_modulus,lateral_ratio,gauge_reaction,residual,min_pivot,factor_nnz,geometric_ratio";

fn row(file: &str, model: &str, p: f64, s: &Stiffness) -> String {
    let f = [p, s.bulk_modulus, s.young_modulus, s.poisson, s.poisson_x, s.poisson_y, s.shear_modulus, s.iso_axis_moduli[0], s.iso_axis_moduli[1], s.iso_axis_moduli[2], s.constrained_modulus, s.lateral_ratio, s.gauge_reaction, s.residual, s.min_pivot];
    let f: Vec<String> = f.iter().map(|&x| fmt17(x)).collect();
    format!(
        "{file},{model},{},{},{},{},{},{},{},{},{},{},{}\n",
        s.particles, s.rattlers, s.springs, s.sliding, s.dofs, s.decoupled_dofs, s.free_modes[0], s.free_modes[1],
        f.join(","), s.factor_nnz, fmt17(s.geometric_ratio)
    )
}

/// Runs the command.
pub fn run(a: StiffnessArgs) -> Result<(), super::Error> {
    let opt = StiffnessOptions {
        min_contacts: a.min_contacts,
        normal: if a.secant { NormalStiffness::Secant } else { NormalStiffness::Tangent },
        rotations: !a.no_rotations,
        sliding_free: a.sliding_free,
        allow_free_modes: a.allow_free_modes,
        friction: a.friction,
    };
    let mut csv = String::from(HEADER);
    csv.push('\n');
    let mut failed = Vec::new();
    for path in &a.worlds {
        let w = checkpoint::load(path)?;
        let t = std::time::Instant::now();
        let s = match stiffness(&w, &opt) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: {}: {e}", path.display());
                failed.push(path.display().to_string());
                continue;
            }
        };
        let secs = t.elapsed().as_secs_f64();
        let p = (0..6).map(|k| w.wall_stress(k)).sum::<f64>() / 6.0;
        let model = w.params().model.family();
        let name = path.display().to_string();
        crate::outln!("{name} ({model}): {} particles, {} rattlers, {} springs ({} sliding), {} DOFs ({} decoupled), free modes {}/{}, p_wall {:.1} kPa", s.particles, s.rattlers, s.springs, s.sliding, s.dofs, s.decoupled_dofs, s.free_modes[0], s.free_modes[1], p / 1e3)?;
        crate::outln!("  K = {:.4e} Pa, E = {:.4e} Pa, ν = {:.4} (x {:.4}, y {:.4}), G = E/(2(1+ν)) = {:.4e} Pa", s.bulk_modulus, s.young_modulus, s.poisson, s.poisson_x, s.poisson_y, s.shear_modulus)?;
        crate::outln!("  oedometric M = {:.4e} Pa, Δσ_lat/Δσ_z = {:.4}", s.constrained_modulus, s.lateral_ratio)?;
        crate::outln!("  isotropic Δσ/ε per axis [{:.4e}, {:.4e}, {:.4e}] Pa; residual {:.1e}, min pivot {:.1e}, factor nnz {}, geometric/elastic {:.1e}, gauge reaction {:.1e}; {:.2} s", s.iso_axis_moduli[0], s.iso_axis_moduli[1], s.iso_axis_moduli[2], s.residual, s.min_pivot, s.factor_nnz, s.geometric_ratio, s.gauge_reaction, secs)?;
        csv.push_str(&row(&name, model, p, &s));
    }
    curvdem_lab::io_util::write_atomic(&a.csv, csv.as_bytes()).map_err(curvdem_lab::Error::Write)?;
    crate::outln!("wrote {}", a.csv.display())?;
    if failed.is_empty() { Ok(()) } else { Err(super::Error::Failing { failures: failed }) }
}
