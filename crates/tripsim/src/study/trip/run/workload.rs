//! The estimated work of a trip before it runs: steps, node steps, wall time and trace.

use super::driver::MAX_STOP_WAIT_S;
use super::model::{build, TripError, TripModel};
use super::planner::{grid_below, most_tries};
use crate::scenario::trip::TripSpeed;
use crate::scenario::trip::MAX_TRACE_ROWS;
use crate::scenario::{Scenario, ScenarioError};
use crate::string::mesh::Mesh;
use crate::study::trip::plan::plan;
use serde::Serialize;

/// Wall time per node and step of a trip and per step (the instant, the recorder), release
/// build, s: measured on the trip-out example, 9.2e8 node steps over 3.8e6 steps in 16.9 s
/// with 10 m elements, 1.56e6 steps of 2-4 nodes in 0.37 s with the coarse model
/// (2-core x86-64 virtual machine, quiet).
pub const SECONDS_PER_NODE_STEP: f64 = 1.8e-8;
pub const SECONDS_PER_STEP: f64 = 2.2e-7;
/// Bytes of trace.csv and of memory per trace row (16 columns: 198 bytes a row on the
/// trip-out example with 15 columns, 12 more for the weight indicator's; memory 8 more for
/// its f64).
pub const TRACE_BYTES_PER_ROW: f64 = 250.0;
pub const MEMORY_BYTES_PER_ROW: f64 = 138.0;

/// The estimated work of a trip before it runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TripWorkload {
    pub node_steps: f64,
    pub steps: f64,
    pub estimated_seconds: f64,
    pub trace_rows: f64,
    /// The scenario key that sets the size of the work most, and its value.
    pub key: String,
    pub value: String,
}

impl TripWorkload {
    /// As the command-line's work bound reads it ([`crate::study::workload::Workload`]).
    pub fn as_workload(&self) -> crate::study::workload::Workload {
        use crate::units::format_number;
        crate::study::workload::Workload {
            key: self.key.clone(),
            value: self.value.clone(),
            work: format!(
                "{} node steps over {} steps",
                format_number(self.node_steps),
                format_number(self.steps)
            ),
            seconds: self.estimated_seconds,
            output_bytes: self.trace_rows * TRACE_BYTES_PER_ROW,
            memory_bytes: self.trace_rows * MEMORY_BYTES_PER_ROW,
        }
    }
}

/// Simulated time of a stand's motion (take-up, lift, trapezoid, slack-off) and the most
/// the wait for the stop may add.
fn motion_time_s(v: f64, s: &Scenario) -> f64 {
    let t = s.trip.as_ref().expect("a trip");
    let travel = t.stand_length_m + t.pickup_height_m;
    let trapezoid = travel / v + 0.5 * (t.ramp_up_s + t.ramp_down_s);
    let lift = if t.pickup_height_m > 0.0 {
        t.take_up_time_s
    } else {
        0.0
    };
    2.0 * t.take_up_time_s + lift + trapezoid + 0.5 * MAX_STOP_WAIT_S
}

/// Settling counted per connection of a string that comes to rest, s: the bounce on the
/// line and the string's ringing after the slips are set decay within a few seconds when
/// the wall's static friction can hold every node (the rest is then stepped over).
pub const SETTLE_S: f64 = 10.0;

/// Whether the string can come to rest in the slips, so that its rests are stepped over:
/// every node needs the wall's static friction to hold it (a static coefficient and a
/// normal force: an inclined hole, or a drag factor). Without it (a vertical hole) nothing
/// but the mud holds the string below the slips: its ringing decays but need not stop, and
/// a rest may be stepped through to its end.
fn comes_to_rest(s: &Scenario) -> bool {
    let normal = crate::string::friction::wellbore_normal_force(
        s.friction.normal_force,
        1.0,
        s.well.inclination_rad,
    );
    s.friction.static_coefficient > 0.0 && normal > 1e-9
}

/// The work of a trip, estimated from the plan: motion and slack-off are stepped; of each
/// connection, a string that comes to rest ([`comes_to_rest`]) steps [`SETTLE_S`] (or the
/// connection, if shorter) and the rest is stepped over, while a string that cannot be
/// held steps the whole connection. With `trip.speed = "plan"` every stand is run as often
/// as the planner may try it: once at its cap, then the bisection's most tries
/// ([`super::planner::most_tries`]) and the uniform trip's stand, each counted at half the
/// cap (the bisection's first speed; at least the grid's step).
///
/// # Errors
///
/// What the plan refuses; a trace longer than [`MAX_TRACE_ROWS`] (`trip.output_interval`).
pub fn workload(s: &Scenario) -> Result<TripWorkload, TripError> {
    let p = plan(s)?;
    let tm = TripModel::of(s)?;
    let first = p.stands.first().map(|st| st.moving_string_m).unwrap_or(0.0);
    let model = build(s, tm.mesh, first, s.mud.gel_strength_pa, 1, None)?;
    let dt = tm.step_for(&model);
    let nodes_per_m = model.node_count() as f64 / first;
    let held = comes_to_rest(s);
    let (mut node_steps, mut steps, mut time) = (0.0, 0.0, 0.0);
    for st in &p.stands {
        let resting = if held {
            SETTLE_S.min(st.connection_s)
        } else {
            st.connection_s
        };
        let cap = st.cruise_speed_m_s;
        let motion = motion_time_s(cap, s);
        let t = match p.trip.speed {
            TripSpeed::Plan { resolution_m_s, .. } => {
                let slower = motion_time_s((0.5 * cap).max(resolution_m_s.min(cap)), s);
                // The bisection's tries after the cap's, and the uniform trip's stand.
                let more = most_tries(grid_below(cap, resolution_m_s));
                motion + resting + f64::from(more) * (slower + resting)
            }
            _ => motion + resting,
        };
        let n = (nodes_per_m * st.moving_string_m).max(2.0);
        steps += t / dt;
        node_steps += n * t / dt;
        time += motion + st.connection_s;
    }
    let (key, value) = match tm.mesh {
        Mesh::Elements(1) => ("trip.stands", p.stands.len().to_string()),
        Mesh::ElementLength(h) => (
            "model.element_length",
            crate::units::format_si(h, crate::units::Dimension::Length),
        ),
        Mesh::Elements(n) => ("model.elements", n.to_string()),
    };
    let interval_s = p.trip.output_interval_s;
    let trace_rows = time / interval_s;
    if trace_rows > MAX_TRACE_ROWS {
        use crate::units::format_number as num;
        return Err(ScenarioError::new(
            "trip.output_interval",
            format!(
                "{} s over a trip of about {} s gives {} trace rows, more than the {} rows a \
                 trip holds in memory until it is written (a memory bound: --allow-long lifts \
                 the time bound, never this one); lengthen the interval",
                num(interval_s),
                num(time),
                num(trace_rows),
                num(MAX_TRACE_ROWS)
            ),
        )
        .into());
    }
    Ok(TripWorkload {
        node_steps,
        steps,
        estimated_seconds: node_steps * SECONDS_PER_NODE_STEP + steps * SECONDS_PER_STEP,
        trace_rows,
        key: key.to_string(),
        value,
    })
}
