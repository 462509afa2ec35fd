//! Stepping a model in time and what a run records: simulators, recorders, results.
//! May use: `units`, `numerics`, `well`, `mud`, `rig`, `string`, `model`.

pub mod annulus_map;
pub mod distributed_run;
pub mod event_driven;
pub mod explicit;
pub mod recorder;
pub mod results;
pub mod trapezoidal;
pub mod two_mass_run;
