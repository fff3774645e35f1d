//! The `curvdem` command-line tool.

use clap::{Parser, Subcommand};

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
        /// Evaluation method.
        #[arg(long, default_value = "accurate")]
        method: String,
    },
}

fn main() {
    let cli = Cli::parse();
    let result: Result<(), String> = match cli.command {
        Command::Eval { kernel, method } => Err(format!("unknown kernel `{kernel}` (method {method})")),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
