//! Running the two-mass model: its event-driven integration with stick-slip switching,
//! sampled onto the output times.

use crate::mud::envelope::{model_at, Verdict};
use crate::mud::window::{FormationWindow, PressureShare, WindowTracker};
use crate::rig::hoisting::HoistInput;
use crate::string::mesh::DistributedError;
use crate::string::mesh::MassModel;
use crate::string::mesh::Mesh;
use crate::string::system::DrillingSystem;
use crate::string::two_mass::TwoMass;
use crate::well::geometry::annular_sections;
use crate::GRAVITY_M_S2;
use serde::Serialize;

/// Numerical trouble during a run: never silent.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimulationError {
    /// The step size fell below what double precision can resolve at this time.
    #[error("integration failed at t = {t_s:.6} s: {reason}")]
    StepFailed { t_s: f64, reason: String },
    /// No combination of stick and slip satisfies the contact laws.
    #[error("no consistent stick/slip state at t = {t_s:.6} s")]
    NoConsistentContact { t_s: f64 },
    /// Switching events without end (chattering).
    #[error("{events} stick/slip switching events by t = {t_s:.6} s: the contacts chatter")]
    TooManyEvents { t_s: f64, events: usize },
    /// The bit went below the bottom of the hole: the model has no contact with the rock.
    #[error(
        "the bit reached the bottom of the hole at t = {t_s:.6} s: bit at {bit_depth_m:.3} m, \
         hole depth {hole_depth_m:.3} m (`well.depth`); the run stops there"
    )]
    BitAtHoleDepth {
        t_s: f64,
        bit_depth_m: f64,
        hole_depth_m: f64,
    },
    /// The travelling block rose by the whole distance to the crown block.
    #[error(
        "the travelling block reached the crown at t = {t_s:.6} s: it rose {block_travel_m:.3} m, \
         {crown_to_block_m:.3} m below the crown at the start (`rig.crown_to_block`); the run \
         stops there"
    )]
    BlockAtCrown {
        t_s: f64,
        block_travel_m: f64,
        crown_to_block_m: f64,
    },
    /// The pressure at the bit fell below zero: the mud column would part, which the
    /// model of an incompressible, continuous mud column cannot describe.
    #[error(
        "the bottom-hole pressure fell below zero at t = {t_s:.6} s: {pressure_pa:.3e} Pa; \
         the mud column would part, outside the model; the run stops there"
    )]
    NegativeBottomHolePressure { t_s: f64, pressure_pa: f64 },
}

/// A column whose value is NaN where a run has none (the transient mud model's columns
/// without the model): equal to another when its values are, NaN to NaN, so that two
/// identical traces compare equal.
#[derive(Clone, Debug, Default, Serialize)]
#[serde(transparent)]
pub struct NanColumn(pub Vec<f64>);

impl PartialEq for NanColumn {
    fn eq(&self, other: &Self) -> bool {
        self.0.len() == other.0.len()
            && self
                .0
                .iter()
                .zip(&other.0)
                .all(|(a, b)| a == b || (a.is_nan() && b.is_nan()))
    }
}

impl std::ops::Deref for NanColumn {
    type Target = Vec<f64>;
    fn deref(&self) -> &Vec<f64> {
        &self.0
    }
}

impl std::ops::DerefMut for NanColumn {
    fn deref_mut(&mut self) -> &mut Vec<f64> {
        &mut self.0
    }
}

/// Time series at the output times, one vector per column (SI units).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    pub t_s: Vec<f64>,
    pub x_m: Vec<f64>,
    pub y_m: Vec<f64>,
    pub vx_m_s: Vec<f64>,
    pub vy_m_s: Vec<f64>,
    pub ax_m_s2: Vec<f64>,
    pub ay_m_s2: Vec<f64>,
    /// Force of the drilling line on the travelling equipment (what the weight indicator reads).
    pub hook_load_n: Vec<f64>,
    /// Effective tension at the top of the drill pipe (below the topdrive).
    pub tension_top_n: Vec<f64>,
    /// Effective tension at the bottom of the drill pipe (on top of the BHA).
    pub tension_bottom_n: Vec<f64>,
    /// Guide-rail friction on the platform, up positive.
    pub guide_friction_n: Vec<f64>,
    /// Wellbore (wall) friction on the BHA, up positive.
    pub bha_friction_n: Vec<f64>,
    /// Mud resistance on the string (gel or yield stress plus swab/surge drag), up positive.
    pub mud_force_n: Vec<f64>,
    /// Frictional swab (negative) or surge (positive) pressure change at the bit.
    pub swab_pressure_pa: Vec<f64>,
    /// Pressure change at the bit from accelerating the mud (Burkhardt; water-hammer bound).
    pub inertial_pressure_pa: Vec<f64>,
    /// Hydrostatic plus swab/surge plus inertial pressure at the bit.
    pub bottom_hole_pressure_pa: Vec<f64>,
    /// The bottom-hole pressure as an equivalent mud weight.
    pub equivalent_mud_weight_kg_m3: Vec<f64>,
    /// Commanded block travel (zero under a prescribed force).
    pub block_command_m: Vec<f64>,
    /// The transient mud model's annulus pressure at the casing shoe and at the hole
    /// bottom, and its flow out of the well at the surface (NaN without the model).
    pub shoe_pressure_pa: NanColumn,
    pub hole_bottom_pressure_pa: NanColumn,
    pub flowline_flow_m3_s: NanColumn,
    pub top_stuck: Vec<bool>,
    pub bha_stuck: Vec<bool>,
    pub gel_broken: Vec<bool>,
}

impl Trace {
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }
}

/// Headline numbers of a run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub static_stretch_m: f64,
    pub static_hook_load_n: f64,
    pub peak_hook_load_n: f64,
    pub peak_hook_load_time_s: f64,
    pub min_hook_load_n: f64,
    /// First time the BHA's contact leaves the stuck state (null if it never does, or if
    /// the BHA is never held: no friction, gel or yield stress).
    pub bha_breakaway_time_s: Option<f64>,
    /// First time the platform's contact leaves the stuck state (null likewise).
    pub top_breakaway_time_s: Option<f64>,
    /// Largest pressure reduction at the bit, friction plus inertia (positive number).
    pub max_swab_pressure_pa: f64,
    /// Largest pressure increase at the bit, friction plus inertia.
    pub max_surge_pressure_pa: f64,
    pub min_bottom_hole_pressure_pa: f64,
    pub max_bottom_hole_pressure_pa: f64,
    pub min_equivalent_mud_weight_kg_m3: f64,
    pub max_equivalent_mud_weight_kg_m3: f64,
    pub peak_top_acceleration_m_s2: f64,
    pub peak_bha_acceleration_m_s2: f64,
    pub peak_top_speed_m_s: f64,
    pub peak_bha_speed_m_s: f64,
    pub peak_tension_top_n: f64,
    pub peak_tension_bottom_n: f64,
    pub min_tension_bottom_n: f64,
    /// The annulus pressure against the window pore + margin .. fracture - margin at every
    /// depth of the exposed open hole (casing shoe to hole depth), at every instant of the
    /// run ([`crate::mud::window::WindowTracker`]): null where the run does not check it.
    pub window_verdict: Option<Verdict>,
    /// Least of annulus pressure - (pore pressure + trip margin) over the open hole and the
    /// run (negative: below the edge), Pa; when, and where (measured and true vertical).
    pub min_pore_margin_pa: Option<f64>,
    pub min_pore_margin_time_s: Option<f64>,
    pub pore_critical_depth_m: Option<f64>,
    pub pore_critical_tvd_m: Option<f64>,
    /// Largest of annulus pressure - (fracture pressure - trip margin) (positive: above the
    /// edge), Pa; when, and where.
    pub max_fracture_excess_pa: Option<f64>,
    pub max_fracture_excess_time_s: Option<f64>,
    pub fracture_critical_depth_m: Option<f64>,
    pub fracture_critical_tvd_m: Option<f64>,
    /// Pipe speed of the steady model whose section drops spread the bit's pressure change
    /// along the annulus (the commanded block speed, up positive); null with a prescribed
    /// hook force (the gel-breaking drops' share).
    pub window_share_speed_m_s: Option<f64>,
    pub final_x_m: f64,
    pub final_y_m: f64,
    /// Work done by the hook on the platform.
    pub energy_input_j: f64,
    /// Energy dissipated by damping, friction and the mud.
    pub energy_dissipated_j: f64,
    /// (kinetic + potential change) - (input - dissipated): zero up to integration error.
    pub energy_balance_error_j: f64,
    pub bha_stick_slip_transitions: usize,
    pub switching_events: usize,
    pub steps_accepted: usize,
    pub steps_rejected: usize,
}

impl Summary {
    /// The summary before a run of `model`: static values set, extremes empty, counters
    /// zero.
    pub fn before_run(model: &TwoMass) -> Self {
        Summary {
            static_stretch_m: model.static_stretch_m(),
            static_hook_load_n: model.static_hook_load_n(),
            peak_hook_load_n: f64::NEG_INFINITY,
            peak_hook_load_time_s: 0.0,
            min_hook_load_n: f64::INFINITY,
            bha_breakaway_time_s: None,
            top_breakaway_time_s: None,
            max_swab_pressure_pa: 0.0,
            max_surge_pressure_pa: 0.0,
            min_bottom_hole_pressure_pa: f64::INFINITY,
            max_bottom_hole_pressure_pa: f64::NEG_INFINITY,
            min_equivalent_mud_weight_kg_m3: f64::INFINITY,
            max_equivalent_mud_weight_kg_m3: f64::NEG_INFINITY,
            peak_top_acceleration_m_s2: 0.0,
            peak_bha_acceleration_m_s2: 0.0,
            peak_top_speed_m_s: 0.0,
            peak_bha_speed_m_s: 0.0,
            peak_tension_top_n: f64::NEG_INFINITY,
            peak_tension_bottom_n: f64::NEG_INFINITY,
            min_tension_bottom_n: f64::INFINITY,
            window_verdict: None,
            min_pore_margin_pa: None,
            min_pore_margin_time_s: None,
            pore_critical_depth_m: None,
            pore_critical_tvd_m: None,
            max_fracture_excess_pa: None,
            max_fracture_excess_time_s: None,
            fracture_critical_depth_m: None,
            fracture_critical_tvd_m: None,
            window_share_speed_m_s: None,
            final_x_m: 0.0,
            final_y_m: 0.0,
            energy_input_j: 0.0,
            energy_dissipated_j: 0.0,
            energy_balance_error_j: 0.0,
            bha_stick_slip_transitions: 0,
            switching_events: 0,
            steps_accepted: 0,
            steps_rejected: 0,
        }
    }

    /// Set the window's fields from a run's tracker.
    pub fn set_window(&mut self, w: &WindowTracker) {
        self.window_verdict = Some(Verdict::of(&w.margins()));
        let pore = w.least_pore;
        self.min_pore_margin_pa = pore.map(|c| c.critical.margin_pa);
        self.min_pore_margin_time_s = pore.map(|c| c.t_s);
        self.pore_critical_depth_m = pore.map(|c| c.critical.depth_m);
        self.pore_critical_tvd_m = pore.map(|c| c.critical.tvd_m);
        let frac = w.least_fracture;
        self.max_fracture_excess_pa = frac.map(|c| -c.critical.margin_pa);
        self.max_fracture_excess_time_s = frac.map(|c| c.t_s);
        self.fracture_critical_depth_m = frac.map(|c| c.critical.depth_m);
        self.fracture_critical_tvd_m = frac.map(|c| c.critical.tvd_m);
        self.window_share_speed_m_s = w.share_speed_m_s;
    }
}

/// The window tracker of a single pull of `system`: the window over its exposed open hole,
/// the bit at `well.bit_depth` at zero displacement, the mud level at the surface, and the
/// bit's pressure change spread along the annulus by the steady model's cumulative
/// section drops at the hoist's commanded block speed (`hoist.speed`; built once, as a
/// trip's stand at its cruise speed: [`crate::mud::window`]'s rigid-column
/// approximation). A prescribed hook force commands no speed: its largest pressure change
/// is the gel's breaking as the string starts, and the share is that of the gel-breaking
/// drops 4 tau_g L / (D_h - D_p) ([`PressureShare::of_gel_breaking`]).
pub fn window_tracker(system: DrillingSystem<'_>) -> WindowTracker {
    let well = system.well;
    let bit = well.bit_depth_m;
    let speed = match system.hoist {
        HoistInput::BlockSpeed { speed_m_s, .. } => Some(*speed_m_s),
        HoistInput::Force { .. } => None,
    };
    let share = match speed {
        Some(v) => {
            PressureShare::of_sections(bit, &model_at(system.wellbore(), bit).sections_report(v))
        }
        None => PressureShare::of_gel_breaking(bit, &annular_sections(well, system.string)),
    };
    let gradient = system.mud.density_kg_m3 * GRAVITY_M_S2 * well.inclination_rad.cos();
    WindowTracker::new(FormationWindow::of(well), share, bit, gradient, speed)
}

/// How the string is discretised in space and time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DistributedSettings {
    pub mesh: Mesh,
    pub mass_model: MassModel,
    /// Time step, s; default (None) the Courant step min h / c. Reduced, if needed, so that
    /// the output interval is a whole number of steps.
    pub time_step_s: Option<f64>,
}

impl Default for DistributedSettings {
    /// 10 m elements, consistent mass, the Courant step.
    fn default() -> Self {
        Self {
            mesh: Mesh::ElementLength(10.0),
            mass_model: MassModel::Consistent,
            time_step_s: None,
        }
    }
}

/// Why a distributed run could not be done.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DistributedRunError {
    #[error(transparent)]
    Mesh(#[from] DistributedError),
    #[error("time step must be positive and finite, got {0} s")]
    InvalidTimeStep(f64),
    #[error(
        "model.time_step: {dt_s} s is above the stable step of the explicit scheme on this \
         mesh, {stable_s:.4e} s (the Courant step of its elements); give at most that, or \
         leave model.time_step out for the simulator's own step"
    )]
    TimeStepAboveStable { dt_s: f64, stable_s: f64 },
    #[error("{0}")]
    Simulation(SimulationError),
}

impl From<SimulationError> for DistributedRunError {
    fn from(e: SimulationError) -> Self {
        Self::Simulation(e)
    }
}

/// The largest axial force of the run and where it occurred.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ForcePeak {
    /// Largest element force over all elements and steps, N.
    pub peak_force_n: f64,
    /// Depth of the element midpoint where it occurred.
    pub peak_depth_m: f64,
    pub peak_time_s: f64,
    /// Static force at that depth (buoyed weight below).
    pub static_force_n: f64,
    /// peak_force_n / static_force_n (the dynamic amplification; infinite if the static
    /// force there is zero).
    pub dynamic_to_static_ratio: f64,
    /// Smallest element force (negative: compression), where and when.
    pub min_force_n: f64,
    pub min_depth_m: f64,
    pub min_time_s: f64,
}

/// Headline numbers of a distributed run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DistributedSummary {
    /// The two-mass summary's fields for the top and bottom nodes. `steps_accepted` counts
    /// the fixed steps, `steps_rejected` is 0, `switching_events` counts stick/slip changes
    /// of all contact nodes, `bha_stick_slip_transitions` those of the last node.
    pub run: Summary,
    pub force: ForcePeak,
    pub time_step_s: f64,
    pub nodes: usize,
    pub elements: usize,
    /// Interval of the element-force table, s.
    pub force_interval_s: f64,
    /// Most active-set iterations any step needed.
    pub max_contact_iterations: usize,
}

/// A distributed run's result (SI units).
#[derive(Clone, Debug, Serialize)]
pub struct DistributedRun {
    /// The two-mass trace columns: x = node 0 (platform), y = the last node (bit). Tensions
    /// at the top and bottom of the pipe are the static tension at the pipe's ends plus the
    /// dynamic force of its first and last element; `bha_friction_n` is the wall friction
    /// summed over all nodes; `mud_force_n` the gel/yield force on the last node plus the
    /// swab/surge force summed over the string (mid-step values).
    #[serde(skip)]
    pub trace: Trace,
    pub summary: DistributedSummary,
    pub node_depths_m: Vec<f64>,
    /// Depth of each element's midpoint.
    pub element_depths_m: Vec<f64>,
    /// Static force at each element midpoint: the buoyed weight below it.
    pub element_static_force_n: Vec<f64>,
    /// Times of the rows of `element_force_n`.
    pub force_times_s: Vec<f64>,
    /// `element_force_n[row][element]`: static plus elastic plus damping force, tension
    /// positive.
    pub element_force_n: Vec<Vec<f64>>,
    /// Envelopes over every step of the run.
    pub force_min_n: Vec<f64>,
    pub force_max_n: Vec<f64>,
    /// The transient mud model's annulus pressure over depth and time, on the trace's
    /// rows (None without `mud.transient`).
    #[serde(skip)]
    pub annulus: Option<crate::sim::annulus_map::AnnulusPressureMap>,
}
