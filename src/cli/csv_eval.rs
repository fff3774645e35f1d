//! `curvdem eval KERNEL`: read CSV rows with a header on stdin, append output columns, write
//! CSV on stdout. Extra input columns pass through. Numbers are written with 17 significant
//! digits so that they round-trip.

use std::io::{Read, Write};

use crate::cli::error::{Error, Result};

/// A kernel evaluable row by row from named input columns.
pub trait RowKernel {
    /// Input column names, in the order `eval` receives them.
    fn inputs(&self) -> &'static [&'static str];
    /// Output column names, in the order `eval` returns them.
    fn outputs(&self) -> &'static [&'static str];
    /// Evaluates one row; the error message names the offending column.
    fn eval(&self, inputs: &[f64], outputs: &mut Vec<f64>) -> Result<()>;
}

pub use curvdem_lab::fmt17;

/// The output guard of every kernel: a value that is not finite, or that sits at ±f64::MAX
/// (where a kernel saturates an overflow, e.g. a curvature of 1.8e308), is an error naming the
/// output column. Such a value means the row's inputs, each in its own range, overflow f64
/// together; no row with one is written.
pub fn check_outputs(kernel: &dyn RowKernel, outputs: &[f64]) -> Result<()> {
    for (name, &v) in kernel.outputs().iter().zip(outputs) {
        if !(v.is_finite() && v.abs() < f64::MAX) {
            return Err(Error::Output { column: name, value: fmt17(v) });
        }
    }
    Ok(())
}

/// Runs `kernel` over the CSV on `input`, writing to `output`. Errors name row (1-based data
/// row) and column, for inputs and for outputs ([`check_outputs`]); rows before the failing
/// one have been written.
pub fn run_csv(kernel: &dyn RowKernel, input: impl Read, output: impl Write) -> Result<()> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(input);
    let headers = rdr.headers().map_err(|source| Error::Csv { at: "reading CSV header".into(), source })?.clone();
    let mut idx = Vec::new();
    for name in kernel.inputs() {
        match headers.iter().position(|h| h == *name) {
            Some(i) => idx.push(i),
            None => return Err(Error::MissingColumn { column: name, need: kernel.inputs() }),
        }
    }
    let mut wtr = csv::Writer::from_writer(output);
    let mut out_header: Vec<String> = headers.iter().map(String::from).collect();
    out_header.extend(kernel.outputs().iter().map(|s| s.to_string()));
    wtr.write_record(&out_header).map_err(Error::Write)?;
    let mut inputs = vec![0.0; idx.len()];
    let mut outputs = Vec::with_capacity(kernel.outputs().len());
    for (row, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|source| Error::Csv { at: format!("row {}", row + 1), source })?;
        for (k, &i) in idx.iter().enumerate() {
            let field = rec.get(i).unwrap_or("");
            inputs[k] = field.parse::<f64>().map_err(|_| Error::NotANumber { row: row + 1, column: kernel.inputs()[k], field: field.to_string() })?;
        }
        outputs.clear();
        kernel.eval(&inputs, &mut outputs).map_err(|e| e.at_row(row + 1))?;
        check_outputs(kernel, &outputs).map_err(|e| e.at_row(row + 1))?;
        let mut out: Vec<String> = rec.iter().map(String::from).collect();
        out.extend(outputs.iter().map(|&v| fmt17(v)));
        wtr.write_record(&out).map_err(Error::Write)?;
    }
    wtr.flush().map_err(Error::Flush)?;
    Ok(())
}
