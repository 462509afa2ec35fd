//! From the raw scenario to the validated SI model, one file per scenario table; `--set`
//! overrides ([`apply_override`]).
//!
//! Every check names the key path and says what is wrong, before any simulation runs.

mod damping;
mod friction;
mod hoist;
pub(super) mod model;
mod mud;
mod overrides;
mod rig;
mod solver;
mod string;
mod values;
mod well;

pub use overrides::apply_override;

use super::raw::RawScenario;
use super::{ScenarioError, ScenarioFile};

/// Validate the raw scenario, table by table, into the SI model.
pub(super) fn validate(raw: &RawScenario) -> Result<ScenarioFile, ScenarioError> {
    let well = well::validate_well(&raw.well)?;
    let string = string::validate_string(&raw.string, &well)?;
    let mud = mud::validate_mud_table(&raw.mud, string.steel_density_kg_m3)?;
    let rig = raw.rig.as_ref().map(rig::validate_rig).transpose()?;
    let friction = raw
        .friction
        .as_ref()
        .map(friction::validate_friction)
        .transpose()?;
    let damping = raw
        .damping
        .as_ref()
        .map(damping::validate_damping)
        .transpose()?;
    let hoist = raw
        .hoist
        .as_ref()
        .map(|h| hoist::validate_hoist(h, &well, rig.as_ref()))
        .transpose()?;
    let solver = raw
        .solver
        .as_ref()
        .map(solver::validate_solver)
        .transpose()?;
    let model = model::validate_model(raw.model.as_ref(), well.bit_depth_m, raw.damping.as_ref())?;
    let mut file = ScenarioFile {
        well,
        string,
        mud,
        rig,
        friction,
        damping,
        hoist,
        solver,
        model,
        trip: None,
    };
    super::trip::complete(raw, &mut file)?;
    Ok(file)
}

/// The value checks of this module, for the tables validated in their own files
/// (`scenario/trip.rs`): the messages show the value as written and in SI, as everywhere
/// else.
pub(super) mod checks {
    use super::values::{non_negative, opt_si, positive, si};
    use crate::scenario::raw::Quantity;
    use crate::scenario::ScenarioError;
    use crate::units::Dimension;

    pub(in crate::scenario) fn finite(key: &str, v: f64) -> Result<f64, ScenarioError> {
        super::values::finite(key, v)
    }

    /// A quantity in SI, positive.
    pub(in crate::scenario) fn positive_si(
        key: &str,
        q: &Quantity,
        dim: Dimension,
        what: &str,
    ) -> Result<f64, ScenarioError> {
        positive(key, si(key, q, dim)?, what)
    }

    /// An optional quantity in SI (`default` when absent), positive.
    pub(in crate::scenario) fn opt_positive_si(
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        default: f64,
        what: &str,
    ) -> Result<f64, ScenarioError> {
        positive(key, opt_si(key, q, dim, default)?, what)
    }

    /// A quantity in SI, not negative.
    pub(in crate::scenario) fn non_negative_si(
        key: &str,
        q: &Quantity,
        dim: Dimension,
        what: &str,
    ) -> Result<f64, ScenarioError> {
        non_negative(key, si(key, q, dim)?, what)
    }

    /// An optional quantity in SI (`default` when absent), not negative.
    pub(in crate::scenario) fn opt_non_negative_si(
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        default: f64,
        what: &str,
    ) -> Result<f64, ScenarioError> {
        non_negative(key, opt_si(key, q, dim, default)?, what)
    }
}
