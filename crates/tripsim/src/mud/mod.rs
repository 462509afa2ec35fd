//! The mud and its flow: rheology, gel, steady surge and swab, envelope, hole fill, window.
//! May use: `units`, `numerics`, `well`.
//!
//! [`Mud`] is the mud as a run sees it: density, rheology, gel strength and the settings
//! of the swab/surge model.

pub mod envelope;
pub mod gel;
pub mod hole_fill;
pub mod plastic_flow;
pub mod rheology;
pub mod swab;
pub mod transient;
pub mod wellbore;
pub mod window;
pub mod window_cells;

use crate::mud::rheology::{FannReadings, FlowModel, Rheology};
use crate::well::geometry::PipeEnd;

use crate::mud::swab::{Clinging, SwabSettings};

use serde::Serialize;

/// Drilling mud: density, rheology, gel strength and how surge/swab is computed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mud {
    pub density_kg_m3: f64,
    pub rheology: Rheology,
    /// The Fann 35 readings the rheology was fitted to, if it was.
    pub fann: Option<FannReadings>,
    /// Gel strength the mud has built while the string was at rest.
    pub gel_strength_pa: f64,
    /// The gel's build-up with rest time, from the 10-second and 10-minute gels (trips).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gel_ageing: Option<crate::mud::gel::GelAgeing>,
    /// Mud clinging constant K_c of the swab/surge velocity (Burkhardt 1961).
    pub clinging: Clinging,
    /// Friction-factor model of the annular and pipe flow.
    pub flow_model: FlowModel,
    /// Speed of sound in the mud.
    pub sound_speed_m_s: f64,
    /// The explicit string's mud is the transient model ([`transient`]: compressible
    /// flow along the annulus and bore, coupled both ways) instead of the steady tables
    /// and the rigid column's inertia (`mud.transient`, default true; the two-mass model
    /// keeps its steady closed forms whatever the key).
    pub transient: bool,
    /// Longest cell of the transient model's annulus and bore (`mud.cell_length`, default
    /// [`transient::DEFAULT_CELL_LENGTH_M`]), m: its own grid, not tied to the string's
    /// elements, so that the coarse string (hundreds of metres per element) runs it too.
    pub transient_cell_length_m: f64,
}

impl Mud {
    /// The settings of the swab/surge model for this mud and a string end.
    pub fn swab_settings(&self, end: PipeEnd) -> SwabSettings {
        SwabSettings {
            rheology: self.rheology,
            density_kg_m3: self.density_kg_m3,
            gel_strength_pa: self.gel_strength_pa,
            end,
            clinging: self.clinging,
            flow_model: self.flow_model,
            sound_speed_m_s: self.sound_speed_m_s,
        }
    }
}
