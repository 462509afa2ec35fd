//! Input: the scenario as written (raw) and validated into SI values, one file per table.
//! May use: `units`, `numerics`, `well`, `mud`, `rig`, `string`, `model`, `sim`.
//!
//! Scenarios: the raw file as written ([`raw`]) and the validated SI model ([`Scenario`]).
//!
//! Everything downstream of [`Scenario::from_toml_str`] sees SI values that have already
//! been checked; nothing re-validates them.

pub mod error;
pub mod plausible;
pub mod raw;
mod read;
pub mod trip;
mod validate;
pub mod validated;

pub use crate::mud::wellbore::Wellbore;
pub use crate::mud::Mud;
pub use crate::numerics::ode::SolverSettings;
pub use crate::rig::hoisting::{DrillingLine, HoistInput, Rig};
pub use crate::string::damping::Damping;
pub use crate::string::friction::{NormalForceModel, WellboreFriction};
pub use crate::string::system::DrillingSystem;
pub use crate::well::geometry::{BhaSection, DrillString, Well};

pub use error::ScenarioError;
pub use validate::{apply_override, output_units};
pub use validated::{ModelKind, Scenario, ScenarioFile, RUN_TABLES};

#[cfg(test)]
mod tests;
