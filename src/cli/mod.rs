//! The command-line interface: one module per sub-command.

pub mod csv_eval;
