//! The CLI's error: a refused row names its row, column and the valid range; errors of the
//! laboratory and the harness are carried as they are.

/// The result of the CLI's fallible operations.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// An error of a `curvdem` sub-command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An input column outside its valid range.
    #[error("column `{column}`: invalid {value}: valid range is {range}")]
    Column {
        /// The CSV column.
        column: String,
        /// The value given, as text.
        value: String,
        /// The valid range, in words.
        range: String,
    },
    /// A non-finite or saturated output: the row's inputs overflow the kernel together.
    #[error("column `{column}`: output {value} out of range: valid range is finite, |{column}| < 1.7976931348623157e308 (the row's inputs overflow the kernel)")]
    Output {
        /// The output column.
        column: &'static str,
        /// The value, as text (`inf`, `NaN`, 17 digits).
        value: String,
    },
    /// The shape of body `_i` or `_j` of `eval contact` refused by the kernel.
    #[error("body {suffix}: {source}")]
    Body {
        /// `_i` or `_j`.
        suffix: &'static str,
        /// The kernel's error.
        source: curvdem_kernels::Error,
    },
    /// A zero or non-finite quaternion of body `_i` or `_j`.
    #[error("columns qw{suffix},qx{suffix},qy{suffix},qz{suffix}: quaternion must be non-zero and finite")]
    Quaternion {
        /// `_i` or `_j`.
        suffix: &'static str,
    },
    /// A kernel refused an input.
    #[error(transparent)]
    Kernel(#[from] curvdem_kernels::Error),
    /// A field of the input CSV that is not a number.
    #[error("row {row}, column `{column}`: `{field}` is not a number")]
    NotANumber {
        /// 1-based data row.
        row: usize,
        /// The column.
        column: &'static str,
        /// The text found.
        field: String,
    },
    /// An input column the kernel needs is absent from the header.
    #[error("missing input column `{column}` (need: {})", need.join(","))]
    MissingColumn {
        /// The missing column.
        column: &'static str,
        /// Every input column of the kernel.
        need: &'static [&'static str],
    },
    /// The input CSV could not be read: where (`reading CSV header`, `row 3`) and why.
    #[error("{at}: {source}")]
    Csv {
        /// Where.
        at: String,
        /// The reader's error.
        source: csv::Error,
    },
    /// The output CSV could not be written.
    #[error("writing the output: {0}")]
    Write(#[source] csv::Error),
    /// The output could not be flushed.
    #[error("writing the output: {0}")]
    Flush(#[source] std::io::Error),
    /// A report line could not be written to standard output ([`crate::outln`]).
    #[error("writing to standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// An error of one row (1-based data row).
    #[error("row {row}: {source}")]
    Row {
        /// 1-based data row.
        row: usize,
        /// The error.
        source: Box<Error>,
    },
    /// An angle input that is not finite.
    #[error("invalid {name} = {value}: valid range is a finite angle in radians")]
    Angle {
        /// `theta` or `phi`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// `curvdem eval KERNEL` with a kernel it does not know.
    #[error("unknown kernel `{name}` (known: {}; see `curvdem eval --help`)", known.join(", "))]
    UnknownKernel {
        /// The name given.
        name: String,
        /// The kernels known.
        known: Vec<&'static str>,
    },
    /// A word a flag does not take (`--method`, `--group`).
    #[error("{flag} must be {valid}, got `{given}`")]
    Flag {
        /// The flag.
        flag: &'static str,
        /// The words it takes.
        valid: &'static str,
        /// The word given.
        given: String,
    },
    /// An error of the laboratory (scene, run, checkpoint, figures).
    #[error(transparent)]
    Lab(#[from] curvdem_lab::Error),
    /// An error of the cross-code harness (a missing program, a failed run).
    #[error(transparent)]
    Harness(#[from] curvdem_harness::Error),
    /// `curvdem crosscheck`: quantities outside their tolerance.
    #[error("{} failing:\n  {}", failures.len(), failures.join("\n  "))]
    Failing {
        /// Every failing quantity, missing program or failed run.
        failures: Vec<String>,
    },
}

impl Error {
    /// Whether the error is, or was caused by, a write into a pipe whose reader has gone
    /// (`curvdem … | head`): the reader chose to stop, so `main` ends quietly.
    pub fn is_broken_pipe(&self) -> bool {
        let mut e: Option<&(dyn std::error::Error + 'static)> = Some(self);
        while let Some(x) = e {
            if x.downcast_ref::<std::io::Error>().is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) {
                return true;
            }
            e = x.source();
        }
        false
    }

    /// `self` as the error of data row `row` (1-based).
    pub fn at_row(self, row: usize) -> Self { Error::Row { row, source: Box::new(self) } }
}
