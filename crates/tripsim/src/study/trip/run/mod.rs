//! A whole trip on the string simulator, stand by stand.
//!
//! Each stand runs on the [`StringModel`] of the string that moves (built by
//! [`crate::model::builder::build`] for that string length, the mud's gel at its rest
//! age, the drilling line at the block's height), and the state carries over from one
//! model to the next by material point. The sequence of a stand:
//!
//! - **Take-up.** The slips hold the top node; the drawworks reels in until the line
//!   carries the string's hanging load W (the command's travel is what stretches the line
//!   from the block's weight to W, exactly); the slips are then pulled. Up to that
//!   moment the line carries less than W, so the string presses on the slips: the hold
//!   is one-sided in effect.
//! - **Motion.** The block-speed trapezoid (ramp up, cruise, ramp down) over the stand;
//!   running in, a lift of `trip.pickup_height` first (it frees the slips), then the
//!   lowering. The cruise speed is the plan's.
//! - **Slips.** When the top of the string has stopped (its speed has fallen below
//!   [`STOPPED_M_S`], at most [`MAX_STOP_WAIT_S`] after the command), the
//!   slips are set on the top node and the line gives the string's weight back to them
//!   (the command lowers until the line carries the block alone).
//! - **Connection.** Break-out and racking (out) or make-up (in), during which the empty
//!   block travels one stand (kinematic: its weight times its travel is drilling-line
//!   work). The string rests: as soon as every node is at rest it is stepped over
//!   ([`Simulator::rest_until`]). The gel re-forms by [`crate::mud::gel::GelAgeing`] with the
//!   time since the slips were set.
//!
//! **Re-deriving the model.** Pulling out, the stand above the rotary table leaves the
//! model when the slips are set (the string below them is the new model; the stand
//! between slips and block is taken as rigid while the line gives its load to the slips);
//! running in, the new stand joins it when the slips are pulled (rigid during the
//! take-up, its weight in air added to the hook). A stand is 28 m of pipe as measured,
//! unstretched; in the hanging string it is longer by its static stretch (the plan's
//! [`super::plan::hanging_stand_m`]), which is what the model loses or gains: the plan's
//! bit depths are the run's models, one stand sequence for both, so that over a trip the
//! bit recovers (out) or takes on (in) the string's static stretch. Material point by
//! material point, the displacement from the new model's static state is the old one less
//! that length (out) or plus it (in); velocities carry over, memory variables keep their strain,
//! the gel its state. Within a stand the string's weights, friction and mud sections are
//! those of the model's rest position: the stand's 28 m shift changes them by less than
//! one stand's buoyed weight and friction.

#[cfg(doc)]
use crate::model::StringModel;
#[cfg(doc)]
use crate::sim::explicit::Simulator;

pub mod driver;
pub mod entry;
pub mod model;
pub mod planner;
pub mod results;
pub mod stand;
pub mod summary;
pub mod workload;

pub use driver::{MAX_STOP_WAIT_S, STOPPED_M_S};
pub use entry::run;
pub use model::{
    steady_mud_drag_n, TripError, TripModel, COARSE_MESH, COARSE_TIME_STEP_S, COURANT_FRACTION,
};
pub use results::{
    PlanSummary, StandResult, StandSearch, TripEnergy, TripMud, TripRun, TripSummary, Violation,
    Worst, WorstMargin,
};
pub use workload::{
    workload, TripWorkload, MEMORY_BYTES_PER_ROW, SECONDS_PER_NODE_STEP, SECONDS_PER_STEP,
    SETTLE_S, TRACE_BYTES_PER_ROW,
};
