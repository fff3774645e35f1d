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
    if is_run_scene(&text) {
        return Err(curvdem_lab::Error::input(
            a.scene.display().to_string(),
            "is a `curvdem run` scene (free particles in a box: [box], [particles], [run]); the recommendations are measured on the laboratory's triaxial tests of G1–G3, so give a `curvdem triaxial --scene` file (group, particles, dt_fraction, …) near your test — other shapes and loadings are outside the measured region",
        )
        .into());
    }
    let scene = TriaxialScene::from_toml(&text)?;
    let r = recommend(&Measurements::committed()?, &scene, q, a.tolerance)?;
    crate::out!("{r}")?;
    Ok(())
}

/// True for a `curvdem run` scene: its top-level tables are those of `lab::scene` (`[box]`,
/// `[particles]`, `[run]`), none of which a laboratory scene has.
fn is_run_scene(text: &str) -> bool {
    match text.parse::<toml::Table>() {
        Ok(t) => ["box", "particles", "run"].iter().any(|k| t.get(*k).is_some_and(|v| v.is_table())),
        Err(_) => false,
    }
}
