//! The harness's error: a program that is missing or failed (with its exit status and the
//! tail of its log), a file that cannot be read or written (its path), an output that does not
//! parse (where, and what was expected), and the laboratory's and kernels' errors carried as
//! they are.

use std::path::{Path, PathBuf};

/// The result of the harness's fallible operations.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// An error of the cross-code harness.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A required program is not on PATH.
    #[error("required program `{program}` not found on PATH (Debian package `{program}`)")]
    CodeMissing {
        /// The program's name.
        program: String,
    },
    /// A program could not be started.
    #[error("cannot start `{program}`: {source}")]
    CodeStart {
        /// The program's name.
        program: String,
        /// The system's error.
        source: std::io::Error,
    },
    /// A program exited with a failure status.
    #[error("`{program}` failed ({status}) in {}; log tail:\n{log_tail}", dir.display())]
    CodeFailed {
        /// The program's name.
        program: String,
        /// Its exit status.
        status: std::process::ExitStatus,
        /// The directory it ran in.
        dir: PathBuf,
        /// The last lines of its log.
        log_tail: String,
    },
    /// A file that could not be read, written or created.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The system's error.
        source: std::io::Error,
    },
    /// An output (a dump, a table, a packing file) that does not have the expected form:
    /// where (`dump row `…``, `rows line 3`) and what was expected.
    #[error("{at}: {problem}")]
    Parse {
        /// Where.
        at: String,
        /// What was found, and what was expected.
        problem: String,
    },
    /// A number in an output that does not parse.
    #[error("{at}: {source}")]
    Number {
        /// Where.
        at: String,
        /// The parser's error.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A quantity that cannot be measured from a run's samples (no contact, too few samples).
    #[error("{problem}")]
    Measure {
        /// What is missing.
        problem: String,
    },
    /// An input of a case out of the range of its reference (a closed form, a replay).
    #[error("{what}: {problem}")]
    Input {
        /// The computation.
        what: String,
        /// What is out of range.
        problem: String,
    },
    /// `--case` with a name the suite does not know.
    #[error("unknown case `{case}`; known: {}", known.join(", "))]
    UnknownCase {
        /// The name given.
        case: String,
        /// The cases known.
        known: &'static [&'static str],
    },
    /// An error of the laboratory (a scene, a checkpoint, a run of the DEM loop).
    #[error(transparent)]
    Lab(#[from] curvdem_lab::Error),
    /// A kernel refused an input.
    #[error(transparent)]
    Kernel(#[from] curvdem_kernels::Error),
    /// A step of the DEM loop could not be completed.
    #[error(transparent)]
    Step(#[from] curvdem_kernels::dem::StepError),
    /// An error in a context (a run's stem, a file): `context: source`.
    #[error("{context}: {source}")]
    Context {
        /// The context.
        context: String,
        /// The error.
        source: Box<Error>,
    },
}

impl Error {
    /// [`Error::Io`].
    pub fn io(path: &Path, source: std::io::Error) -> Self { Error::Io { path: path.to_path_buf(), source } }
    /// [`Error::Parse`].
    pub fn parse(at: impl Into<String>, problem: impl Into<String>) -> Self { Error::Parse { at: at.into(), problem: problem.into() } }
    /// [`Error::Number`].
    pub fn number(at: impl Into<String>, source: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self { Error::Number { at: at.into(), source: source.into() } }
    /// [`Error::Measure`].
    pub fn measure(problem: impl Into<String>) -> Self { Error::Measure { problem: problem.into() } }
    /// [`Error::Input`].
    pub fn input(what: impl Into<String>, problem: impl Into<String>) -> Self { Error::Input { what: what.into(), problem: problem.into() } }
    /// [`Error::Context`]: `self` in the context `context`.
    pub fn context(self, context: impl Into<String>) -> Self { Error::Context { context: context.into(), source: Box::new(self) } }
}
