//! What goes to the terminal: each command's table, the progress line, standard output.
//! May use `figures/tornado` (its outputs are the rows of the sweep's effects table) and
//! `crate::shown` (the unit system of the outputs), nothing else.

#[macro_use]
pub(crate) mod stdout;

pub(crate) mod check_table;
pub(crate) mod envelope_table;
pub(crate) mod modes_table;
pub(crate) mod progress;
pub(crate) mod run_table;
pub(crate) mod swab_table;
pub(crate) mod sweep_table;
pub(crate) mod text;
pub(crate) mod trip_table;
