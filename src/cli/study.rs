//! `curvdem study …`: accuracy against cost over a whole triaxial test (curvdem-lab's
//! `study` module does the work; this is its front).

use std::path::PathBuf;

use curvdem_lab::specimen::Group;
use curvdem_lab::study::dt::{self, DtStudy};
use curvdem_lab::study::method::{self, MethodStudy};
use curvdem_lab::study::models::{self, ModelsStudy};
use curvdem_lab::study::scaling::{self, ScalingStudy};
use curvdem_lab::study::solver::{self, SolverStudy};
use curvdem_lab::study::stability::{self, StabilityStudy};
use curvdem_lab::triaxial::ModelName;

use crate::cli::error::Result;

/// The studies.
#[derive(clap::Subcommand, Debug)]
pub enum StudyCommand {
    /// The time step from 0.05 to 1 of the critical step (and beyond, forced): each
    /// triaxial curve's error against a small-step reference run, against CPU time; where the
    /// loop stops and what its watchdog reports; and HM, LS1, LS2 at one step (cost per 1 %
    /// of shear against their deviation from HM). Writes dt_study.csv, dt_models.csv and
    /// dt_*.svg into --out.
    Dt(DtArgs),
    /// The common-normal contact solver: a grid of stopping angle × iteration cap × warm
    /// start on a short shear of the consolidated specimen, each run's overlaps and normal
    /// forces against a tight-tolerance reference (and the round-off rerun's divergence), the
    /// fallbacks and iterations per contact, and the CPU time per step. Writes
    /// solver_study.csv and solver_*.svg into --out.
    Solver(SolverArgs),
    /// The HM elliptical kernels, Paper against Accurate, over a whole triaxial curve from
    /// one consolidated state: the deviation of q/p, εv, Z and ⟨fn⟩ between the two, beside
    /// the Accurate run's own round-off divergence (centres × (1 ± 1e-12)), and the CPU time
    /// per 1 % of axial strain of each. Writes method_study.csv, method_curves.csv and
    /// method_*.svg into --out.
    Method(MethodArgs),
    /// Cost and memory against the number of particles: a dense lattice state built directly
    /// (no preparation) for each N, stepped with each model; CPU per step, per particle-step
    /// and per contact-step, contacts and neighbour pairs, the world's heap bytes and the
    /// resident-set change per particle, and the fitted exponent of the cost in N. Writes
    /// scaling_study.csv, scaling_fit.csv and scaling_*.svg into --out.
    Scaling(ScalingArgs),
    /// HM, LS1 and LS2 from the same specimens, several seeds per group, sheared to a small
    /// strain at one common step and at each model's own fraction of its critical step: each
    /// model's deviation of q/p, εv, Z and ⟨fn⟩ from the same seed's HM against its CPU per 1 %
    /// and per contact-step, with HM's seed-to-seed spread for scale; and the same deviations
    /// from the committed 5000-grain G1 campaign. Writes models_study.csv,
    /// models_campaign_g1_5000.csv and models_*.svg into --out.
    Models(ModelsArgs),
    /// Stability maps: where each method is accurate, degrades and fails, each failure named
    /// as the code reports it: the lateral servo's gains (G1-HM), LS2's overlaps against the
    /// confining stress (G3), the curvature floor on flat faces, the rotation step of a free
    /// elongated body, and the committed D1/D2 and contact-convergence maps read back. Writes
    /// stability_map.csv, stability_*.csv and stability_*.svg into --out.
    Stability(StabilityArgs),
}

/// Flags of `curvdem study models`.
#[derive(clap::Args, Debug)]
pub struct ModelsArgs {
    /// Particle groups (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "G1,G2,G3")]
    pub groups: Vec<String>,
    /// Grains per specimen.
    #[arg(long, default_value_t = 300)]
    pub particles: usize,
    /// Specimens per group (seeds 1..=K).
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// Axial strain of each shear.
    #[arg(long, default_value_t = 0.005)]
    pub strain: f64,
    /// Time step over the critical step (the smallest of the three, or each model's own).
    #[arg(long, default_value_t = 0.2)]
    pub dt_fraction: f64,
    /// The campaign folder whose g1-5000-s1..s3 runs are read (no runs are made).
    #[arg(long, default_value = "reference/lab/campaign")]
    pub campaign: PathBuf,
    /// Leave out the campaign table.
    #[arg(long)]
    pub no_campaign: bool,
    /// Where the specimens are prepared, WORK/s<seed>/G* (reused when present).
    #[arg(long, default_value = "study-work")]
    pub work: PathBuf,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads (each shear's cost is its own thread's CPU time).
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

/// Flags of `curvdem study stability` (the defaults are the committed maps').
#[derive(clap::Args, Debug)]
pub struct StabilityArgs {
    /// Grains per specimen.
    #[arg(long, default_value_t = 300)]
    pub particles: usize,
    /// Specimen seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Servo relaxation factors α (comma-separated; above 1 the kernel refuses, as mapped).
    #[arg(long, value_delimiter = ',', default_value = "0.1,0.25,0.5,1,1.5")]
    pub servo_alphas: Vec<f64>,
    /// Servo integral gains γ per step (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "0,0.002,0.02,0.1,0.3,1")]
    pub servo_integrals: Vec<f64>,
    /// Axial strain of each servo run.
    #[arg(long, default_value_t = 0.002)]
    pub servo_strain: f64,
    /// Confining stresses of the overlap map, Pa (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "1e5,2e5,3e5,5e5,7e5,1e6,2e6,4e6,8e6")]
    pub overlap_stresses: Vec<f64>,
    /// Steps of each overlap run.
    #[arg(long, default_value_t = 20000)]
    pub overlap_steps: u64,
    /// Where the specimens are prepared (reused when present).
    #[arg(long, default_value = "study-work")]
    pub work: PathBuf,
    /// Where the committed special_naive_d.csv and contact_convergence.csv are read.
    #[arg(long, default_value = "reference/charts")]
    pub charts: PathBuf,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads for the DEM runs.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

/// Flags of `curvdem study scaling`.
#[derive(clap::Args, Debug)]
pub struct ScalingArgs {
    /// Particle groups (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "G1,G3")]
    pub groups: Vec<String>,
    /// Contact models (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "HM,LS1")]
    pub models: Vec<String>,
    /// Particle counts (comma-separated, each in [8, 200000]).
    #[arg(long, value_delimiter = ',', default_value = "500,1000,2000,5000,10000,20000,50000")]
    pub sizes: Vec<usize>,
    /// Timed steps of one repeat (the same at every N).
    #[arg(long, default_value_t = 20)]
    pub steps: u64,
    /// Particle-steps timed per N (repeats = particle_steps / (N steps), at least 1).
    #[arg(long, default_value_t = 2_000_000)]
    pub particle_steps: u64,
    /// Most repeats per N.
    #[arg(long, default_value_t = 1000)]
    pub max_repeats: u64,
    /// Untimed steps before the timed ones.
    #[arg(long, default_value_t = 3)]
    pub warmup: u64,
    /// Seed of the shapes, orientations and jitter.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
}

/// Flags of `curvdem study method`.
#[derive(clap::Args, Debug)]
pub struct MethodArgs {
    /// Particle groups (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "G3,G2")]
    pub groups: Vec<String>,
    /// Grains per specimen.
    #[arg(long, default_value_t = 300)]
    pub particles: usize,
    /// Specimen seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Axial strain of each shear.
    #[arg(long, default_value_t = 0.03)]
    pub strain: f64,
    /// Time step over the critical step.
    #[arg(long, default_value_t = 0.2)]
    pub dt_fraction: f64,
    /// Kinematic contact reuse angles, rad (comma-separated, each in (0, 1e-4]): one more
    /// Accurate shear per angle.
    #[arg(long, value_delimiter = ',', default_value = "1e-5,1e-4")]
    pub reuse: Vec<f64>,
    /// Where the specimens are prepared (reused when present).
    #[arg(long, default_value = "study-work")]
    pub work: PathBuf,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads (each shear's cost is its own thread's CPU time).
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

/// Flags of `curvdem study solver`.
#[derive(clap::Args, Debug)]
pub struct SolverArgs {
    /// Particle group.
    #[arg(long, default_value = "G3")]
    pub group: String,
    /// Grains.
    #[arg(long, default_value_t = 300)]
    pub particles: usize,
    /// Specimen seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Steps of the shear segment.
    #[arg(long, default_value_t = 300)]
    pub steps: u64,
    /// Time step over the critical step.
    #[arg(long, default_value_t = 0.2)]
    pub dt_fraction: f64,
    /// Stopping angles, rad (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "1e-3,1e-4,1e-5,1e-6,1e-7,1e-9")]
    pub tolerances: Vec<f64>,
    /// Iteration caps (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,5,40")]
    pub caps: Vec<u32>,
    /// Warm start settings (comma-separated true/false).
    #[arg(long, value_delimiter = ',', default_value = "true,false")]
    pub warm: Vec<bool>,
    /// Kinematic reuse angles, rad (comma-separated, each in (0, 1e-4]), each with the default
    /// solver otherwise.
    #[arg(long, value_delimiter = ',', default_value = "1e-6,1e-5,1e-4")]
    pub reuse: Vec<f64>,
    /// The reference run's stopping angle, rad.
    #[arg(long, default_value_t = 1e-12)]
    pub reference_tolerance: f64,
    /// Where the specimen is prepared (reused when present).
    #[arg(long, default_value = "study-work")]
    pub work: PathBuf,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads (each segment's cost is its own thread's CPU time).
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

/// Flags of `curvdem study dt`.
#[derive(clap::Args, Debug)]
pub struct DtArgs {
    /// Particle groups (comma-separated).
    #[arg(long, value_delimiter = ',', default_value = "G1,G3")]
    pub groups: Vec<String>,
    /// Grains per specimen.
    #[arg(long, default_value_t = 300)]
    pub particles: usize,
    /// Specimen seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Axial strain of each shear.
    #[arg(long, default_value_t = 0.005)]
    pub strain: f64,
    /// Time-step fractions of the critical step (comma-separated; above 1 forced).
    #[arg(long, value_delimiter = ',', default_value = "0.05,0.1,0.2,0.35,0.5,0.7,0.85,1,1.25,1.5,2,3,4")]
    pub fractions: Vec<f64>,
    /// The reference run's fraction (below every studied one).
    #[arg(long, default_value_t = 0.025)]
    pub reference: f64,
    /// Leave out the HM / LS1 / LS2 comparison.
    #[arg(long)]
    pub no_models: bool,
    /// The comparison's common step, as a fraction of the smallest critical step of the models.
    #[arg(long, default_value_t = 0.2)]
    pub model_fraction: f64,
    /// Where the specimens are prepared (reused when present).
    #[arg(long, default_value = "study-work")]
    pub work: PathBuf,
    /// Where the CSV and SVG files go.
    #[arg(long, default_value = "reference/charts")]
    pub out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Worker threads for the shears of a group (each shear's cost is its own thread's CPU time).
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
}

/// `curvdem study`.
pub fn run(c: StudyCommand) -> Result<()> {
    match c {
        StudyCommand::Dt(a) => {
            let s = DtStudy {
                groups: a.groups.iter().map(|g| Group::parse(g)).collect::<Result<_, _>>()?,
                particles: a.particles,
                seed: a.seed,
                strain: a.strain,
                fractions: a.fractions,
                reference: a.reference,
                models: !a.no_models,
                model_fraction: a.model_fraction,
                work: a.work,
                quiet: a.quiet,
                threads: a.threads,
            };
            let t0 = std::time::Instant::now();
            let rep = dt::run(&s)?;
            for p in dt::write(&rep, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
        StudyCommand::Solver(a) => {
            let s = SolverStudy {
                group: Group::parse(&a.group)?,
                particles: a.particles,
                seed: a.seed,
                steps: a.steps,
                dt_fraction: a.dt_fraction,
                tolerances: a.tolerances,
                caps: a.caps,
                warm: a.warm,
                reuse: a.reuse,
                reference_tolerance: a.reference_tolerance,
                work: a.work,
                quiet: a.quiet,
                threads: a.threads,
            };
            let t0 = std::time::Instant::now();
            let rows = solver::run(&s)?;
            for p in solver::write(&rows, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
        StudyCommand::Method(a) => {
            let s = MethodStudy {
                groups: a.groups.iter().map(|g| Group::parse(g)).collect::<Result<_, _>>()?,
                particles: a.particles,
                seed: a.seed,
                strain: a.strain,
                dt_fraction: a.dt_fraction,
                reuse: a.reuse,
                work: a.work,
                quiet: a.quiet,
                threads: a.threads,
            };
            let t0 = std::time::Instant::now();
            let rep = method::run(&s)?;
            for p in method::write(&rep, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
        StudyCommand::Models(a) => {
            let s = ModelsStudy {
                groups: a.groups.iter().map(|g| Group::parse(g)).collect::<Result<_, _>>()?,
                particles: a.particles,
                seeds: a.seeds,
                strain: a.strain,
                dt_fraction: a.dt_fraction,
                work: a.work,
                quiet: a.quiet,
                threads: a.threads,
            };
            let t0 = std::time::Instant::now();
            let mut rep = models::run(&s)?;
            if !a.no_campaign {
                rep.campaign = models::campaign_g1(&a.campaign, s.strain)?;
            }
            for p in models::write(&rep, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
        StudyCommand::Stability(a) => {
            let s = StabilityStudy {
                particles: a.particles,
                seed: a.seed,
                work: a.work,
                charts: a.charts,
                servo_alphas: a.servo_alphas,
                servo_integrals: a.servo_integrals,
                servo_strain: a.servo_strain,
                overlap_stresses: a.overlap_stresses,
                overlap_steps: a.overlap_steps,
                quiet: a.quiet,
                threads: a.threads,
                ..StabilityStudy::default()
            };
            let t0 = std::time::Instant::now();
            let rep = stability::run(&s)?;
            for r in &rep.map {
                crate::outln!("{}: failed at {}", r.failure, r.failed)?;
            }
            for p in stability::write(&rep, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
        StudyCommand::Scaling(a) => {
            let s = ScalingStudy {
                groups: a.groups.iter().map(|g| Group::parse(g)).collect::<Result<_, _>>()?,
                models: a.models.iter().map(|m| ModelName::parse(m)).collect::<Result<_, _>>()?,
                sizes: a.sizes,
                steps: a.steps,
                particle_steps: a.particle_steps,
                max_repeats: a.max_repeats,
                warmup: a.warmup,
                seed: a.seed,
                quiet: a.quiet,
            };
            let t0 = std::time::Instant::now();
            let rep = scaling::run(&s)?;
            for f in &rep.fits {
                crate::outln!("{} {}: CPU per step ∝ N^{:.3} (least squares on log–log, {} points)", f.group, f.model, f.timing_exponent_step, f.points)?;
            }
            for p in scaling::write(&rep, &a.out)? {
                crate::outln!("wrote {}", p.display())?;
            }
            crate::outln!("wall-clock time {:.1} s", t0.elapsed().as_secs_f64())?;
            Ok(())
        }
    }
}
