//! `curvdem recommend SCENE.toml --tolerance T`: the cheapest measured contact model, HM kernel
//! method and time-step fraction within a tolerance for a laboratory scene
//! (`curvdem_lab::recommend`, from the committed measurement tables).

use std::path::PathBuf;

use curvdem_lab::recommend::{recommend, Measurements, Quantity};
use curvdem_lab::triaxial::TriaxialScene;

use crate::cli::error::Result;

/// Flags of `curvdem recommend`.
#[derive(clap::Args, Debug)]
pub struct RecommendArgs {
    /// A laboratory scene (`curvdem triaxial --scene` format: group, particles, dt_fraction, …).
    pub scene: PathBuf,
    /// The largest deviation from HM (accurate kernels, 0.2 of the critical step) accepted
    /// over the test, in the quantity's units (q/p and εv: absolute; Z: contacts per grain;
    /// fn: relative); 0 < tolerance < inf.
    #[arg(long)]
    pub tolerance: f64,
    /// The quantity held to the tolerance: qp, ev, z or fn.
    #[arg(long, default_value = "qp")]
    pub quantity: String,
}

/// `curvdem recommend`.
pub fn run(a: RecommendArgs) -> Result<()> {
    let q = Quantity::parse(&a.quantity)?;
    curvdem_lab::recommend::check_tolerance(a.tolerance)?;
    let text = std::fs::read_to_string(&a.scene).map_err(|e| curvdem_lab::Error::io("reading", &a.scene, e))?;
    let scene = TriaxialScene::from_toml(&text)?;
    let r = recommend(&Measurements::committed()?, &scene, q, a.tolerance)?;
    print!("{r}");
    Ok(())
}
