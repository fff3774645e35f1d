//! The `curvdem` command-line tool.

use clap::{Parser, Subcommand};
use curvdem::cli;

#[derive(Parser)]
#[command(name = "curvdem", version = curvdem_lab::checkpoint::CODE_VERSION, about = "DEM with curvature-related (Hertz–Mindlin) contact models")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate a kernel row by row: CSV with a header on stdin, same rows with outputs appended on stdout.
    #[command(after_help = cli::eval_help())]
    Eval {
        /// Kernel name.
        kernel: String,
        /// Evaluation method: accurate or paper.
        #[arg(long, default_value = "accurate")]
        method: String,
    },
    /// Cross-code regression suite against YADE and LIGGGHTS; writes a report under --out and
    /// exits non-zero listing every failing quantity.
    Crosscheck {
        /// Output directory of the report.
        #[arg(long, default_value = "crosscheck-report")]
        out: std::path::PathBuf,
        /// The CI variant (shorter paths, fewer points).
        #[arg(long)]
        quick: bool,
        /// Run only these case groups (repeatable): two-sphere, impact, rolling, curved, cost, packing. Default: all.
        #[arg(long = "case")]
        cases: Vec<String>,
        /// The perturbation study: run curvdem deliberately wrong (a variant name, a
        /// comma-separated list or `all`; YADE and LIGGGHTS run once) and write which checks
        /// catch each variant to OUT/perturbation.md and .csv.
        #[arg(long)]
        perturb: Option<String>,
    },
    /// Run a DEM scene (TOML); prints the cost in ns per particle-step and per contact-step.
    Run {
        /// Scene file.
        scene: std::path::PathBuf,
        /// Continue the run from the scene's checkpoint (refused if the scene differs from the
        /// run's; starts from step 0 if there is no checkpoint yet).
        #[arg(long)]
        resume: bool,
        /// Replace the outputs of an earlier run (without it, existing outputs are refused).
        #[arg(long, conflicts_with = "resume")]
        force: bool,
        /// No progress line.
        #[arg(long)]
        quiet: bool,
    },
    /// The paper's true-triaxial laboratory. With no arguments: the embedded demo (500 spheres,
    /// HM and LS1, compression to 10 % axial strain). Otherwise the paper's defaults, overridden
    /// by a TOML scene file and then by the flags.
    Triaxial(curvdem::cli::lab::TriaxialArgs),
    /// The embedded demo (same as `curvdem triaxial` with no arguments).
    Demo {
        /// Output directory.
        #[arg(long, default_value = "curvdem-demo")]
        out: std::path::PathBuf,
        /// Replace the results of an earlier demo in the output directory.
        #[arg(long)]
        force: bool,
    },
    /// Figures (SVG) from the CSV output of one or more `curvdem triaxial` directories.
    Plot {
        /// Run directories.
        #[arg(required = true)]
        dirs: Vec<std::path::PathBuf>,
        /// Where to write the SVG files (default: DIR/plots of the first directory).
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// Small-strain moduli (K, E, ν) of consolidated packings from their contact networks.
    Stiffness(curvdem::cli::stiffness::StiffnessArgs),
    /// Accuracy against cost over a whole triaxial test (charts and their CSV).
    #[command(subcommand)]
    Study(curvdem::cli::study::StudyCommand),
    /// Micro-structure figures from snapshots: Fig. 6 (Kn, ks histograms with Gaussian and
    /// Weibull fits), Fig. 7 (local void ratio of spheres, radical Voronoi) and Fig. 8 (PDF of
    /// fn/⟨fn⟩ with the eq. 10 fits), SVG and CSV.
    Analyse(curvdem::cli::analyse::AnalyseArgs),
    /// The cheapest contact model, HM kernel method and time-step fraction whose measured
    /// deviation from HM stays within a tolerance for a laboratory scene, from the committed
    /// study tables, with a warning for every way the scene lies outside them.
    Recommend(curvdem::cli::recommend::RecommendArgs),
}

fn run(cli: Cli) -> Result<(), curvdem::cli::Error> {
    match cli.command {
        Command::Eval { kernel, method } => {
            let k = cli::eval_kernel(&kernel, cli::parse_method(&method)?)?;
            cli::csv_eval::run_csv(k.as_ref(), std::io::stdin().lock(), std::io::stdout().lock())
        }
        Command::Crosscheck { out, quick, cases, perturb: Some(v) } => curvdem::crosscheck::perturb(&out, quick, &cases, &v),
        Command::Crosscheck { out, quick, cases, perturb: None } => curvdem::crosscheck::run(&out, quick, &cases),
        Command::Run { scene, resume, force, quiet } => {
            let (w, r) = curvdem_lab::scene::run_with(&scene, curvdem_lab::scene::RunFlags { resume, force, quiet })?;
            let m = curvdem_kernels::measure::stress_from_walls(&w);
            curvdem::outln!("steps {} (this run {}), time {:.6e} s, dt {:.6e} s = {:.3} of critical", r.steps, r.steps_here, w.time(), r.dt, r.dt_fraction)?;
            curvdem::outln!("particles {}, contacts {}, Z {:.3}, wall stress [{:.6e}, {:.6e}, {:.6e}] Pa", w.len(), w.contacts().len(), curvdem_kernels::measure::coordination_number(&w), m.x, m.y, m.z)?;
            curvdem::outln!("cost {:.1} ns per particle-step, {:.1} ns per contact-step", r.ns_per_particle_step, r.ns_per_contact_step)?;
            Ok(())
        }
        Command::Triaxial(a) => curvdem::cli::lab::triaxial(a),
        Command::Demo { out, force } => curvdem::cli::lab::demo(out, force),
        Command::Plot { dirs, out } => curvdem::cli::lab::plot(&dirs, out),
        Command::Stiffness(a) => curvdem::cli::stiffness::run(a),
        Command::Study(c) => curvdem::cli::study::run(c),
        Command::Analyse(a) => curvdem::cli::analyse::run(a),
        Command::Recommend(a) => curvdem::cli::recommend::run(a),
    }
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        if e.is_broken_pipe() {
            // the reader of standard output has gone (`curvdem … | head`): it chose to stop
            return;
        }
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
