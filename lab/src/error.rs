//! The laboratory's error: every refusal names what was refused — the scene field
//! (`section.key`), the file with its row and column, the checkpoint — and, for a value out of
//! range, the value and the valid range. The kernels' own errors are carried, not restated.

use std::path::{Path, PathBuf};

use curvdem_kernels::dem::restore::RestoreError;
use curvdem_kernels::dem::StepError;

/// The result of the laboratory's fallible operations.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A boxed parser error (TOML, JSON, CSV, a number).
pub type ParseSource = Box<dyn std::error::Error + Send + Sync>;

/// An error of the laboratory.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An input outside its valid range: `field = value: valid range is range`.
    #[error("{field} = {value}: valid range is {range}")]
    Range {
        /// The field, as the user spells it (`particles.grid.r0`, `material.poisson`).
        field: String,
        /// The value given, as text.
        value: String,
        /// The valid range, in words (`0 < r0 < inf`).
        range: String,
    },
    /// A value refused for a reason other than a range (an order, a consistency):
    /// `field = value: problem`.
    #[error("{field} = {value}: {problem}")]
    Value {
        /// The field.
        field: String,
        /// The value given, as text.
        value: String,
        /// What is wrong with it, and what would be accepted.
        problem: String,
    },
    /// An input refused as a whole (an unknown word, a missing field, a field that does not
    /// apply with the other choices): `field: problem`.
    #[error("{field}: {problem}")]
    Input {
        /// The field (or fields, or file column).
        field: String,
        /// What is wrong, and what would be accepted.
        problem: String,
    },
    /// A file that could not be read, created, removed or truncated: `op path: source`.
    #[error("{op} {}: {source}", path.display())]
    Io {
        /// What was being done (`reading`, `creating`, `truncating`).
        op: &'static str,
        /// The file or directory.
        path: PathBuf,
        /// The system's error.
        source: std::io::Error,
    },
    /// A write whose error already names its path (the atomic write of curvdem-output, the
    /// recorder's appends).
    #[error(transparent)]
    Write(std::io::Error),
    /// Text that does not parse: where (a file, `scene`, a CSV row) and the parser's message.
    #[error("{at}: {source}")]
    Parse {
        /// The file or input, with its row if known.
        at: String,
        /// The parser's error.
        source: ParseSource,
    },
    /// A kernel refused an input.
    #[error(transparent)]
    Kernel(#[from] curvdem_kernels::Error),
    /// A kernel refused an input that came from `at` (a CSV row, a scene section).
    #[error("{at}: {source}")]
    KernelAt {
        /// Where the input came from.
        at: String,
        /// The kernel's error.
        source: curvdem_kernels::Error,
    },
    /// A step of the DEM loop could not be completed (the watchdog, a failed contact solve).
    #[error(transparent)]
    Step(#[from] StepError),
    /// A world read back from a checkpoint fails validation: `at` names the file and the
    /// field's prefix (`run.ckpt.json: field world.`).
    #[error("{at}{source}")]
    Restore {
        /// The file and the prefix of the field.
        at: String,
        /// The field and what is wrong with it.
        source: RestoreError,
    },
    /// Resuming refused: the inputs differ from those of the run in `file`.
    #[error("{}: the inputs differ from the run's, refusing to resume (start afresh with --force):\n  {}", file.display(), differences.join("\n  "))]
    InputsDiffer {
        /// The manifest or checkpoint of the run.
        file: PathBuf,
        /// Every differing input, `key: A in the run, B now`.
        differences: Vec<String>,
    },
    /// Resuming refused: `file` (a checkpoint, manifest or output) does not fit the run.
    #[error("{}: {problem}", file.display())]
    Resume {
        /// The file.
        file: PathBuf,
        /// What does not fit, and what to do.
        problem: String,
    },
    /// A protocol phase that did not reach its target within its budget of steps or attempts.
    #[error("{phase}: {problem}")]
    NotReached {
        /// The phase (`gas compression`, `HM-consolidation`, `specimen`).
        phase: String,
        /// The budget exceeded and the state reached.
        problem: String,
    },
    /// No run records (`G?-MODEL-LOADING.csv`) in the directories searched for figures.
    #[error("no run records (G?-MODEL-LOADING.csv) in {dirs:?}")]
    NoRuns {
        /// The directories searched.
        dirs: Vec<PathBuf>,
    },
    /// An error in a context (`run stopped`, `scene.toml`): `context: source`.
    #[error("{context}: {source}")]
    Context {
        /// The context.
        context: String,
        /// The error.
        source: Box<Error>,
    },
    /// An error found before the first step: `source; nothing was run`.
    #[error("{0}; nothing was run")]
    NothingRun(Box<Error>),
}

impl Error {
    /// [`Error::Range`].
    pub fn range(field: impl Into<String>, value: impl std::fmt::Display, range: impl Into<String>) -> Self {
        Error::Range { field: field.into(), value: value.to_string(), range: range.into() }
    }
    /// [`Error::Value`].
    pub fn value(field: impl Into<String>, value: impl std::fmt::Display, problem: impl Into<String>) -> Self {
        Error::Value { field: field.into(), value: value.to_string(), problem: problem.into() }
    }
    /// [`Error::Input`].
    pub fn input(field: impl Into<String>, problem: impl Into<String>) -> Self { Error::Input { field: field.into(), problem: problem.into() } }
    /// [`Error::Io`].
    pub fn io(op: &'static str, path: &Path, source: std::io::Error) -> Self { Error::Io { op, path: path.to_path_buf(), source } }
    /// [`Error::Parse`].
    pub fn parse(at: impl Into<String>, source: impl Into<ParseSource>) -> Self { Error::Parse { at: at.into(), source: source.into() } }
    /// [`Error::Parse`] at a file.
    pub fn parse_file(path: &Path, source: impl Into<ParseSource>) -> Self { Error::parse(path.display().to_string(), source) }
    /// [`Error::KernelAt`].
    pub fn kernel_at(at: impl Into<String>, source: curvdem_kernels::Error) -> Self { Error::KernelAt { at: at.into(), source } }
    /// [`Error::Resume`].
    pub fn resume(file: &Path, problem: impl Into<String>) -> Self { Error::Resume { file: file.to_path_buf(), problem: problem.into() } }
    /// [`Error::NotReached`].
    pub fn not_reached(phase: impl Into<String>, problem: impl Into<String>) -> Self { Error::NotReached { phase: phase.into(), problem: problem.into() } }
    /// [`Error::Context`]: `self` in the context `context`.
    pub fn context(self, context: impl Into<String>) -> Self { Error::Context { context: context.into(), source: Box::new(self) } }
}
