//! Running the two-mass model: its event-driven integration with stick-slip switching,
//! sampled onto the output times.

use crate::formation::{FormationWindow, PressureShare, WindowTracker};
use crate::geometry::annular_sections;
use crate::hoisting::HoistInput;
use crate::integration::SolverSettings;
use crate::sim::recorder::push_row;
use crate::sim::two_mass::{StandardTwoMassRecorder, TwoMassSimulator};
use crate::sim::{ContactForces, Extremes, Instant};
use crate::system::DrillingSystem;
use crate::trip_speeds::{model_at, Verdict};
use crate::two_mass::{Contact, State, TwoMass};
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
    /// run ([`crate::formation::WindowTracker`]): null where the run does not check it.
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
/// trip's stand at its cruise speed: [`crate::formation`]'s rigid-column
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

/// A run's result.
#[derive(Clone, Debug)]
pub struct Simulation {
    pub trace: Trace,
    pub summary: Summary,
}

/// Options of a run beyond the scenario (for studies and tests).
#[derive(Clone, Copy, Debug, Default)]
pub struct RunOptions {
    /// Initial displacement and velocity from the static state (default: at rest).
    pub initial: State,
    /// Start with the gel already broken.
    pub gel_broken: bool,
}

/// Run the two-mass model of a drilling system from rest for `solver`'s duration and output
/// interval. `progress` receives the simulated fraction (0..1).
pub fn simulate(
    system: DrillingSystem<'_>,
    solver: &SolverSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimulationError> {
    let model = TwoMass::new(system);
    run_model(
        &model,
        solver,
        RunOptions::default(),
        Some(window_tracker(system)),
        progress,
    )
}

/// Run a model from the given options: one [`TwoMassSimulator`] advanced to the duration
/// (in steps of 1 % for `progress`; pausing does not change the steps taken).
pub fn simulate_model(
    model: &TwoMass,
    settings: &SolverSettings,
    options: RunOptions,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimulationError> {
    run_model(model, settings, options, None, progress)
}

/// [`simulate_model`], with the window tracked at every instant when `window` is given.
fn run_model(
    model: &TwoMass,
    settings: &SolverSettings,
    options: RunOptions,
    window: Option<WindowTracker>,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimulationError> {
    let mut sim = TwoMassSimulator::new(model.clone(), settings, options)?;
    let t_end = settings.duration_s;
    let n_out = (t_end / settings.output_interval_s * (1.0 + 1e-12)).floor() as usize;
    let mut rec = StandardTwoMassRecorder::new(n_out + 1);
    rec.extremes.window = window;
    const CHUNKS: usize = 100;
    for k in 1..=CHUNKS {
        let until = if k == CHUNKS {
            t_end
        } else {
            t_end * k as f64 / CHUNKS as f64
        };
        sim.advance(until, &mut rec)?;
        progress(k as f64 / CHUNKS as f64);
    }
    sim.finish_rows(&mut rec);
    Ok(finish(&sim, rec))
}

/// The result of a simulator advanced to its end, with its recorder's extremes and trace.
pub fn finish(sim: &TwoMassSimulator, rec: StandardTwoMassRecorder) -> Simulation {
    let mut summary = Summary::before_run(sim.model());
    rec.extremes.write_summary(&mut summary);
    let ev = sim.events();
    summary.bha_breakaway_time_s = ev.bha_breakaway_time_s;
    summary.top_breakaway_time_s = ev.top_breakaway_time_s;
    summary.bha_stick_slip_transitions = ev.bha_stick_slip_transitions;
    summary.switching_events = ev.switching_events;
    summary.steps_accepted = ev.steps_accepted;
    summary.steps_rejected = ev.steps_rejected;
    let s = sim.state();
    summary.final_x_m = s.x;
    summary.final_y_m = s.y;
    let (input, dissipated) = sim.energy_j();
    summary.energy_input_j = input;
    summary.energy_dissipated_j = dissipated;
    summary.energy_balance_error_j = sim.energy_balance_error_j();
    Simulation {
        trace: rec.trace,
        summary,
    }
}

/// The pressures at the bit of one instant: frictional and inertial change, bottom-hole
/// pressure and its equivalent mud weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Derived {
    pub(crate) p: f64,
    pub(crate) p_inertia: f64,
    pub(crate) bhp: f64,
    pub(crate) emw: f64,
}

impl Derived {
    pub(crate) fn of(
        model: &TwoMass,
        y: f64,
        vy: f64,
        ay: f64,
        bha: Contact,
        speed_change: f64,
    ) -> Self {
        let (p, p_inertia, bhp) = model.bottom_hole_pressure_pa(y, vy, ay, bha, speed_change);
        let emw = model.equivalent_mud_weight(bhp, y);
        Self {
            p,
            p_inertia,
            bhp,
            emw,
        }
    }

    pub(crate) fn of_row(model: &TwoMass, r: &Row) -> Self {
        Self::of(model, r.y, r.vy, r.ay, r.bha, r.speed_change)
    }
}

/// Values of one instant of the two-mass model.
pub(crate) struct Row {
    pub(crate) t: f64,
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) vx: f64,
    pub(crate) vy: f64,
    pub(crate) ax: f64,
    pub(crate) ay: f64,
    pub(crate) hook: f64,
    pub(crate) tension_top: f64,
    pub(crate) tension_bottom: f64,
    pub(crate) guide: f64,
    pub(crate) wall: f64,
    pub(crate) mud: f64,
    pub(crate) command: f64,
    pub(crate) top_stuck: bool,
    pub(crate) bha: Contact,
    /// Largest change of the BHA speed within the mud's round-trip time.
    pub(crate) speed_change: f64,
    pub(crate) gel_broken: bool,
}

impl Row {
    /// The instant with its pressures `d` at the bit ([`crate::sim::Instant`]: x is the
    /// platform, y the BHA, `swab_force_n` the mud's whole force on the BHA).
    pub(crate) fn instant(&self, d: &Derived) -> Instant {
        Instant {
            step: 0,
            t_s: self.t,
            hook_load_n: self.hook,
            x_m: self.x,
            y_m: self.y,
            vx_m_s: self.vx,
            vy_m_s: self.vy,
            ax_m_s2: self.ax,
            ay_m_s2: self.ay,
            tension_top_n: self.tension_top,
            tension_bottom_n: self.tension_bottom,
            swab_force_n: self.mud,
            friction_pressure_pa: d.p,
            inertial_pressure_pa: d.p_inertia,
            bottom_hole_pressure_pa: d.bhp,
            equivalent_mud_weight_kg_m3: d.emw,
            top_stuck: self.top_stuck,
            bit_stuck: self.bha.is_stuck(),
            bit_gel_broken: self.gel_broken,
            command_m: self.command,
            contacts: Some(ContactForces {
                guide_n: self.guide,
                wall_n: self.wall,
                mud_n: self.mud,
            }),
        }
    }
}

/// How far below the hole depth a bit on bottom may move before the run stops, m.
pub const BIT_DEPTH_ALLOWANCE_M: f64 = 1e-6;

/// Stop the run when the state leaves the model's validity: the bit at the hole depth,
/// the block at the crown, or the pressure at the bit below zero.
pub(crate) fn check_validity(model: &TwoMass, r: &Row) -> Result<(), SimulationError> {
    check_validity_with(model, r, Derived::of_row(model, r).bhp)
}

/// [`check_validity`] with the bottom-hole pressure `bhp` of the instant given.
pub(crate) fn check_validity_with(
    model: &TwoMass,
    r: &Row,
    bhp: f64,
) -> Result<(), SimulationError> {
    let bit_depth_m = model.bit_depth_m - r.y;
    // A bit on bottom may move down by round-off (or the consistent mass's small reverse
    // motion as the top is pulled away): a micrometre is allowed.
    if bit_depth_m > model.hole_depth_m + BIT_DEPTH_ALLOWANCE_M {
        return Err(SimulationError::BitAtHoleDepth {
            t_s: r.t,
            bit_depth_m,
            hole_depth_m: model.hole_depth_m,
        });
    }
    if r.x >= model.crown_to_block_m {
        return Err(SimulationError::BlockAtCrown {
            t_s: r.t,
            block_travel_m: r.x,
            crown_to_block_m: model.crown_to_block_m,
        });
    }
    if bhp < 0.0 {
        return Err(SimulationError::NegativeBottomHolePressure {
            t_s: r.t,
            pressure_pa: bhp,
        });
    }
    Ok(())
}

/// Given a summary, update its extremes with one instant (a solver sample); given a trace,
/// append the instant as a row.
pub(crate) fn record_row(
    model: &TwoMass,
    summary: Option<&mut Summary>,
    trace: Option<&mut Trace>,
    r: &Row,
) {
    let i = r.instant(&Derived::of_row(model, r));
    if let Some(ps) = summary {
        let mut x = Extremes::of_summary(ps);
        x.update(&i);
        x.write_summary(ps);
    }
    if let Some(tr) = trace {
        push_row(tr, &i, &i.contacts.unwrap_or_default());
    }
}
