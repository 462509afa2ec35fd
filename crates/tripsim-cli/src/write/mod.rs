//! What goes to disk: CSV, JSON, Parquet, the output folder (temporary place, move, manifest).
//! May use no other folder of the crate; `crate::shown` gives the unit system of the outputs.

pub(crate) mod annulus_files;
pub(crate) mod csv;
pub(crate) mod folder;
pub(crate) mod json;
pub(crate) mod parquet;
pub(crate) mod report;
pub(crate) mod trip_files;
