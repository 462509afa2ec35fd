//! The trip tests' fixtures: the trip examples, a straight inclined hole with a BHA and
//! thin mud, a `[trip]` table, and the scenario and run of a text.

use tripsim::scenario::Scenario;
use tripsim::study::trip::{run, TripRun};

pub const TRIP_OUT: &str = include_str!("../../../../examples/trip-out-4500m.toml");
pub const TRIP_IN: &str = include_str!("../../../../examples/trip-in-4500m.toml");

pub const G: f64 = 9.80665;
pub const PI: f64 = std::f64::consts::PI;

/// A straight inclined 1500 m hole, a 100 m BHA, Newtonian water-thin mud without gel or
/// yield stress on the steady tables (`mud.transient = false`), no guide friction: the hook load is the weight along the hole and the
/// wall friction, and little else. `[trip]` and any other table are appended by `extra`.
pub fn base(inclination_deg: f64, extra: &str) -> String {
    format!(
        r#"
[well]
depth = "1500 m"
hole_diameter = "8.5 in"
inclination = "{inclination_deg} deg"
pore_pressure = "8.6 ppg"
fracture_pressure = "14 ppg"

[string]
pipe_od = "4.5 in"
pipe_id = "3.64 in"
adjusted_weight = "33 kg/m"
end = "closed"

[[string.bha]]
od = "6.5 in"
id = "2.8125 in"
length = "100 m"
mass = "13 t"

[mud]
density = "1200 kg/m3"
rheology = "newtonian"
viscosity = "1 cP"
clinging_constant = 0.45
# The trip's mechanics against hand formulas of the steady, thin mud; the transient mud
# (the default) is checked on trips in tests/transient_trip.rs and tests/examples.rs.
transient = false

[rig]
topdrive_mass = "20 t"
block_mass = "8 t"
hook_mass = "2 t"
guide_normal_force = "0 N"
guide_static_friction = 0.0
guide_kinetic_friction = 0.0
lines_strung = 10
line_diameter = "1 3/8 in"
line_modulus = "100 GPa"
line_metallic_area_factor = 0.40
crown_to_block = "40 m"
dead_and_fast_line = "60 m"
line_damping_ratio = 0.05
sheave_efficiency = 0.9615

[friction]
static = 0.30
kinetic = 0.25
normal_force = "inclination"

[damping]
viscous_coefficient = "0 N s/m"
loss_factor = 0.0

[hoist]
mode = "block_speed"
speed = "0.5 m/s"
ramp_up = "2 s"
ramp_down = "2 s"
travel = "28 m"

[solver]
duration = "60 s"
output_interval = "0.01 s"
tolerance = 1e-8

{extra}
"#
    )
}

pub fn trip_table(direction: &str, from: &str, stands: usize, speed: &str, more: &str) -> String {
    format!(
        r#"
[trip]
direction = "{direction}"
from = "{from}"
stands = {stands}
stand_length = "28 m"
speed = "{speed}"
ramp_up = "4 s"
ramp_down = "4 s"
connection_time = "60 s"
empty_block_speed = "1 m/s"
{more}
"#
    )
}

/// The scenario of `text`; without a `[model]` table, the coarse trip model.
pub fn scenario(text: &str) -> Scenario {
    let text = if text.contains("[model]") {
        text.to_string()
    } else {
        format!("{text}\n[model]\nkind = \"coarse\"\n")
    };
    Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"))
}

pub fn trip(s: &Scenario) -> TripRun {
    run(s, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}
