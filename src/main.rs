//! The `curvdem` command-line tool.

use clap::{Parser, Subcommand};
use curvdem::cli;

#[derive(Parser)]
#[command(name = "curvdem", version, about = "DEM with curvature-related (Hertz–Mindlin) contact models")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate a kernel row by row: CSV with a header on stdin, same rows with outputs appended on stdout.
    Eval {
        /// Kernel name.
        kernel: String,
        /// Evaluation method: accurate or paper.
        #[arg(long, default_value = "accurate")]
        method: String,
    },
    /// The paper's true-triaxial laboratory. With no arguments: the embedded demo (500 spheres,
    /// HM and LS1, compression to 10 % axial strain). Otherwise the paper's defaults, overridden
    /// by a TOML scene file and then by the flags.
    Triaxial(curvdem::lab::cli::TriaxialArgs),
    /// The embedded demo (same as `curvdem triaxial` with no arguments).
    Demo {
        /// Output directory.
        #[arg(long, default_value = "curvdem-demo")]
        out: std::path::PathBuf,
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
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Eval { kernel, method } => {
            let k = cli::eval_kernel(&kernel, cli::parse_method(&method)?)?;
            cli::csv_eval::run_csv(k.as_ref(), std::io::stdin().lock(), std::io::stdout().lock())
        }
        Command::Triaxial(a) => curvdem::lab::cli::triaxial(a),
        Command::Demo { out } => curvdem::lab::cli::demo(out),
        Command::Plot { dirs, out } => curvdem::lab::cli::plot(&dirs, out),
    }
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
