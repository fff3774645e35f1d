//! The `triaxial`, `demo` and `plot` sub-commands.

use curvdem_lab::figures;
use curvdem_lab::protocol::Loading;
use curvdem_lab::specimen::Group;
use curvdem_lab::triaxial::{self, ModelName, RunOptions, TriaxialScene};
use std::path::{Path, PathBuf};

use crate::cli::error::Result;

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
    /// Step limit of one shear run (protocol.max_shear_steps, default 1e8): a scene whose
    /// projected shear is longer is refused before it starts.
    #[arg(long)]
    pub max_steps: Option<u64>,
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
    /// Run only this model's part of the run (HM: the preparation and HM's shears; LS1, LS2:
    /// their consolidation and shears, once the earlier parts have consolidated), so that the
    /// models of one run can go on at once in the same directory. Then run once more without
    /// it for the summary.
    #[arg(long)]
    pub only_model: Option<String>,
    /// Print the effective scene as TOML and exit.
    #[arg(long)]
    pub print_scene: bool,
}

impl TriaxialArgs {
    fn is_empty(&self) -> bool {
        self.scene.is_none() && self.group.is_none() && self.model.is_empty() && self.loading.is_empty() && self.particles.is_none() && self.strain.is_none() && self.strain_rate.is_none() && self.seed.is_none() && self.max_steps.is_none() && self.out.is_none() && !self.resume && !self.force && !self.print_scene && self.stop_after.is_none() && self.only_model.is_none()
    }
}

/// Builds the scene from the flags.
pub fn scene_from_args(a: &TriaxialArgs) -> curvdem_lab::Result<TriaxialScene> {
    let mut s = match &a.scene {
        Some(p) => TriaxialScene::from_toml(&std::fs::read_to_string(p).map_err(|e| curvdem_lab::Error::io("reading", p, e))?)?,
        None => TriaxialScene::default(),
    };
    if let Some(g) = &a.group { s.group = Group::parse(g)?; }
    if !a.model.is_empty() { s.models = a.model.iter().map(|m| ModelName::parse(m)).collect::<Result<_, _>>()?; }
    if !a.loading.is_empty() { s.loadings = a.loading.iter().map(|m| Loading::parse(m)).collect::<Result<_, _>>()?; }
    if let Some(n) = a.particles { s.particles = n; }
    if let Some(x) = a.strain { s.protocol.final_strain = x; }
    if let Some(x) = a.strain_rate { s.protocol.strain_rate = x; }
    if let Some(x) = a.seed { s.seed = x; }
    if let Some(x) = a.max_steps { s.protocol.max_shear_steps = x; }
    s.validate()?;
    Ok(s)
}

/// Indicative cost of one particle-step, ns, for the projected wall time: spheres 464 ns
/// (HM, 1008-sphere FCC packing, `curvdem crosscheck --case cost`), superellipsoids ≈ 8 µs
/// (2.6 µs per HM contact-step, `cargo bench --bench dem`, times ≈ 3 contacts per grain). A
/// loaded machine is slower; the figure is for an order of magnitude.
fn indicative_ns_per_particle_step(group: Group) -> f64 { if group == Group::G1 { 464.0 } else { 8000.0 } }

/// The projected shear of a scene, in words, printed before the first step.
pub fn projection_message(scene: &TriaxialScene) -> String {
    let pr = scene.shear_projection();
    let runs = scene.models.len() * scene.loadings.len();
    let seconds = pr.steps * runs as f64 * scene.particles as f64 * indicative_ns_per_particle_step(scene.group) * 1e-9;
    format!(
        "projected shear: ≈ {:.2e} steps per specimen and loading (dt ≈ {:.2e} s, limit {}), {runs} run(s); ≈ {} of shear at an indicative {:.0} ns per particle-step",
        pr.steps, pr.dt, scene.protocol.max_shear_steps, if seconds < 3600.0 { format!("{seconds:.0} s") } else { format!("{:.1} h", seconds / 3600.0) }, indicative_ns_per_particle_step(scene.group)
    )
}

fn run_and_report(scene: &TriaxialScene, opt: RunOptions) -> Result<()> {
    let t0 = std::time::Instant::now();
    let rows = triaxial::run(scene, &opt)?;
    if rows.is_empty() { return Ok(()); }
    crate::outln!("\n{}", triaxial::summary_table(&rows))?;
    let plots = opt.out.join("plots");
    let n = figures::write_all(&[opt.out.clone()], &plots)?;
    crate::outln!("{n} figures in {}; records, snapshots (CSV, VTK) and summary in {}", plots.display(), opt.out.display())?;
    crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
    Ok(())
}

/// `curvdem triaxial`.
pub fn triaxial(a: TriaxialArgs) -> Result<()> {
    if a.is_empty() { return demo(PathBuf::from("curvdem-demo"), false); }
    let scene = scene_from_args(&a)?;
    let only_model = a.only_model.as_deref().map(|m| ModelName::parse(m).map_err(|_| curvdem_lab::Error::input("--only-model", format!("`{m}`: valid is HM, LS1 or LS2")))).transpose()?;
    if a.print_scene {
        crate::out!("{}", scene.to_toml())?;
        return Ok(());
    }
    let out = a.out.clone().unwrap_or_else(|| PathBuf::from(format!("curvdem-{}", scene.group.name())));
    eprintln!("{}", projection_message(&scene));
    run_and_report(&scene, RunOptions { out, resume: a.resume, force: a.force, quiet: a.quiet, stop_after: a.stop_after, only_model })
}

/// `curvdem demo`; `force` replaces the results of an earlier demo in `out`.
pub fn demo(out: PathBuf, force: bool) -> Result<()> {
    eprintln!("curvdem demo: 500 spheres (G1), HM and LS1, axisymmetric compression to 10 % axial strain -> {}", out.display());
    eprintln!("{}", projection_message(&TriaxialScene::demo()));
    run_and_report(&TriaxialScene::demo(), RunOptions { out, resume: false, force, quiet: false, stop_after: None, only_model: None })
}

/// `curvdem plot DIR...`.
pub fn plot(dirs: &[PathBuf], out: Option<PathBuf>) -> Result<()> {
    let out = out.unwrap_or_else(|| dirs[0].join("plots"));
    let n = figures::write_all(dirs, Path::new(&out))?;
    crate::outln!("{n} figures written to {}", out.display())?;
    Ok(())
}
