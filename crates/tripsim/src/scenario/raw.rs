//! The scenario file as written: every dimensional value is a bare SI number or a string
//! with a unit ("4.5 in", "10.5 ppg"). Unknown keys are errors.

use super::ScenarioError;
use serde::Deserialize;

/// A dimensional value as written: a bare SI number or "number unit".
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Quantity {
    Number(f64),
    Text(String),
}

/// A loss factor: a number, or a material name of the paper's Table 1.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum LossFactor {
    Number(f64),
    Material(String),
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScenario {
    pub well: RawWell,
    pub string: RawString,
    pub mud: RawMud,
    pub rig: RawRig,
    pub friction: RawFriction,
    pub damping: RawDamping,
    pub hoist: RawHoist,
    pub solver: RawSolver,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWell {
    pub depth: Quantity,
    pub hole_diameter: Quantity,
    pub casing_inner_diameter: Option<Quantity>,
    pub casing_shoe_depth: Option<Quantity>,
    pub inclination: Option<Quantity>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawString {
    pub pipe_od: Quantity,
    pub pipe_id: Quantity,
    pub steel_density: Quantity,
    pub youngs_modulus: Quantity,
    /// Adjusted (tool-joint) mass per length; excludes `tool_joint_factor`.
    pub adjusted_weight: Option<Quantity>,
    /// Adjusted mass / plain-body mass; excludes `adjusted_weight`.
    pub tool_joint_factor: Option<f64>,
    #[serde(default)]
    pub bha: Vec<RawBhaSection>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBhaSection {
    pub name: Option<String>,
    pub od: Quantity,
    pub id: Quantity,
    pub length: Quantity,
    pub mass: Option<Quantity>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMud {
    pub density: Quantity,
    pub plastic_viscosity: Quantity,
    pub yield_point: Quantity,
    pub gel_strength: Quantity,
    pub clinging_constant: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRig {
    pub topdrive_mass: Quantity,
    pub block_mass: Quantity,
    pub hook_mass: Quantity,
    pub guide_normal_force: Quantity,
    pub guide_static_friction: f64,
    pub guide_kinetic_friction: f64,
    pub lines_strung: i64,
    pub line_diameter: Quantity,
    pub line_modulus: Quantity,
    pub line_metallic_area_factor: f64,
    pub crown_to_block: Quantity,
    pub dead_and_fast_line: Quantity,
    pub line_damping_ratio: f64,
    pub sheave_efficiency: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFriction {
    #[serde(rename = "static")]
    pub static_coefficient: f64,
    #[serde(rename = "kinetic")]
    pub kinetic_coefficient: f64,
    /// "inclination" or "drag_factor".
    pub normal_force: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDamping {
    pub viscous_coefficient: Quantity,
    pub loss_factor: LossFactor,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHoist {
    /// "block_speed" or "force".
    pub mode: String,
    pub start: Option<Quantity>,
    pub speed: Option<Quantity>,
    pub ramp_up: Option<Quantity>,
    pub ramp_down: Option<Quantity>,
    pub travel: Option<Quantity>,
    /// Rows of [time, force] for mode = "force".
    pub force_table: Option<Vec<(Quantity, Quantity)>>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSolver {
    pub duration: Quantity,
    pub output_interval: Quantity,
    pub tolerance: f64,
}

impl RawScenario {
    /// Deserialize from a parsed TOML table; errors name the key path.
    pub fn from_table(table: toml::Table) -> Result<Self, ScenarioError> {
        let de = toml::Value::Table(table);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let key = if path == "." { String::new() } else { path };
            let inner = e.into_inner().to_string();
            // toml's messages can span lines; keep the first.
            let reason = inner
                .lines()
                .next()
                .unwrap_or("invalid value")
                .trim()
                .to_string();
            ScenarioError::new(key, reason)
        })
    }
}
