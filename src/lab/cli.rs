//! The `triaxial`, `demo` and `plot` sub-commands.

use crate::lab::figures;
use crate::lab::protocol::Loading;
use crate::lab::specimen::Group;
use crate::lab::triaxial::{self, ModelName, RunOptions, Scene};
use std::path::{Path, PathBuf};

/// Flags of `curvdem triaxial`.
#[derive(clap::Args, Debug, Default)]
pub struct TriaxialArgs {
    /// TOML scene file (see reference/lab/paper.toml); flags override it.
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// Particle group: G1, G2 or G3.
    #[arg(long)]
    pub group: Option<String>,
    /// Contact model(s): HM, LS1, LS2 (comma-separated or repeated).
    #[arg(long, value_delimiter = ',')]
    pub model: Vec<String>,
    /// Loading path(s): compression, extension, constant-b.
    #[arg(long, value_delimiter = ',')]
    pub loading: Vec<String>,
    /// Number of particles.
    #[arg(long)]
    pub particles: Option<usize>,
    /// Final axial strain |εz|.
    #[arg(long)]
    pub strain: Option<f64>,
    /// Axial strain rate, 1/s.
    #[arg(long)]
    pub strain_rate: Option<f64>,
    /// Specimen seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Continue an interrupted run from the checkpoints in the output directory.
    #[arg(long)]
    pub resume: bool,
    /// Replace the results of an earlier run in the output directory (without it they are refused).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Stop after this many shear steps (checkpoint written), to test `--resume`.
    #[arg(long, hide = true)]
    pub stop_after: Option<u64>,
    /// Print the effective scene as TOML and exit.
    #[arg(long)]
    pub print_scene: bool,
}

impl TriaxialArgs {
    fn is_empty(&self) -> bool {
        self.scene.is_none() && self.group.is_none() && self.model.is_empty() && self.loading.is_empty() && self.particles.is_none() && self.strain.is_none() && self.strain_rate.is_none() && self.seed.is_none() && self.out.is_none() && !self.resume && !self.force && !self.print_scene && self.stop_after.is_none()
    }
}

/// Builds the scene from the flags.
pub fn scene_from_args(a: &TriaxialArgs) -> Result<Scene, String> {
    let mut s = match &a.scene {
        Some(p) => Scene::from_toml(&std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?)?,
        None => Scene::default(),
    };
    if let Some(g) = &a.group { s.group = Group::parse(g)?; }
    if !a.model.is_empty() { s.models = a.model.iter().map(|m| ModelName::parse(m)).collect::<Result<_, _>>()?; }
    if !a.loading.is_empty() { s.loadings = a.loading.iter().map(|m| Loading::parse(m)).collect::<Result<_, _>>()?; }
    if let Some(n) = a.particles { s.particles = n; }
    if let Some(x) = a.strain { s.protocol.final_strain = x; }
    if let Some(x) = a.strain_rate { s.protocol.strain_rate = x; }
    if let Some(x) = a.seed { s.seed = x; }
    s.validate()?;
    Ok(s)
}

fn run_and_report(scene: &Scene, opt: RunOptions) -> Result<(), String> {
    let t0 = std::time::Instant::now();
    let rows = triaxial::run(scene, &opt)?;
    if rows.is_empty() { return Ok(()); }
    println!("\n{}", triaxial::summary_table(&rows));
    let plots = opt.out.join("plots");
    let n = figures::write_all(&[opt.out.clone()], &plots)?;
    println!("{n} figures in {}; records, snapshots (CSV, VTK) and summary in {}", plots.display(), opt.out.display());
    println!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64());
    Ok(())
}

/// `curvdem triaxial`.
pub fn triaxial(a: TriaxialArgs) -> Result<(), String> {
    if a.is_empty() { return demo(PathBuf::from("curvdem-demo"), false); }
    let scene = scene_from_args(&a)?;
    if a.print_scene {
        print!("{}", scene.to_toml());
        return Ok(());
    }
    let out = a.out.clone().unwrap_or_else(|| PathBuf::from(format!("curvdem-{}", scene.group.name())));
    run_and_report(&scene, RunOptions { out, resume: a.resume, force: a.force, quiet: a.quiet, stop_after: a.stop_after })
}

/// `curvdem demo`; `force` replaces the results of an earlier demo in `out`.
pub fn demo(out: PathBuf, force: bool) -> Result<(), String> {
    eprintln!("curvdem demo: 500 spheres (G1), HM and LS1, axisymmetric compression to 10 % axial strain -> {}", out.display());
    run_and_report(&Scene::demo(), RunOptions { out, resume: false, force, quiet: false, stop_after: None })
}

/// `curvdem plot DIR...`.
pub fn plot(dirs: &[PathBuf], out: Option<PathBuf>) -> Result<(), String> {
    let out = out.unwrap_or_else(|| dirs[0].join("plots"));
    let n = figures::write_all(dirs, Path::new(&out))?;
    println!("{n} figures written to {}", out.display());
    Ok(())
}
