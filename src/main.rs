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
    /// Cross-code regression suite against YADE and LIGGGHTS; writes a report under --out and
    /// exits non-zero listing every failing quantity.
    Crosscheck {
        /// Output directory of the report.
        #[arg(long, default_value = "crosscheck-report")]
        out: std::path::PathBuf,
        /// The CI variant (shorter paths, fewer points).
        #[arg(long)]
        quick: bool,
        /// Run only these case groups (repeatable): two-sphere, impact. Default: all.
        #[arg(long = "case")]
        cases: Vec<String>,
    },
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Eval { kernel, method } => {
            let k = cli::eval_kernel(&kernel, cli::parse_method(&method)?)?;
            cli::csv_eval::run_csv(k.as_ref(), std::io::stdin().lock(), std::io::stdout().lock())
        }
        Command::Crosscheck { out, quick, cases } => curvdem::crosscheck::run(&out, quick, &cases),
    }
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
