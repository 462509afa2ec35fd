//! A whole distributed run of a drilling system on the [`Simulator`]: model, step,
//! recorder, and the [`DistributedRun`] the rest of the crate reports.

use crate::model::builder;
use crate::numerics::ode::SolverSettings;
use crate::sim::explicit::record::StandardRecorder;
use crate::sim::explicit::{SimError, Simulator};
use crate::sim::results::{
    DistributedRun, DistributedRunError, DistributedSettings, DistributedSummary, ForcePeak,
};
use crate::sim::results::{SimulationError, Summary};
use crate::string::mesh::StringMesh;
use crate::string::system::DrillingSystem;
use crate::string::two_mass::TwoMass;

/// The default step as a fraction of the stable step: the Courant step itself (where a
/// uniform bar's waves travel one element per step without dispersion), short of it by a
/// margin for rounding only. The elements' bound is strict for a finite string (its
/// largest eigenvalue lies below the largest element's), and the mud's drag, taken at
/// each element's mean velocity, does not act on the mode at that bound (neighbouring
/// nodes in opposition). Any shortfall costs sharpness: below the Courant step the
/// lumped-mass front disperses into an Airy-like ringing (on 10 m elements at 2250 m,
/// 0.995 of it overshoots the impedance force by 17 % undamped, 0.9999 by 4 %, this
/// fraction by 0.06 %).
pub const COURANT_FRACTION: f64 = 0.999999;

/// Chunks of a run between progress reports.
const PROGRESS_CHUNKS: usize = 100;

impl From<SimError> for DistributedRunError {
    fn from(e: SimError) -> Self {
        let t_s = match e {
            SimError::LeftValidity(e) => return DistributedRunError::Simulation(e),
            SimError::SpeedOutOfRange { t_s, .. }
            | SimError::NotFinite { t_s }
            | SimError::TransientMud { t_s, .. } => t_s,
            SimError::UnstableTimeStep { .. } => 0.0,
        };
        DistributedRunError::Simulation(SimulationError::StepFailed {
            t_s,
            reason: e.to_string(),
        })
    }
}

/// The simulator of a drilling system on `settings.mesh` with its step:
/// `settings.time_step_s` (refused above the stable step, naming `model.time_step`), or
/// [`COURANT_FRACTION`] of the stable step, whatever the output interval (the rows are
/// interpolated between the instants, [`StandardRecorder::at_interval`]: a step shortened
/// to divide the interval would lower the Courant number, and a wave front on the
/// lumped-mass mesh disperses below the Courant step). Returns the simulator and the
/// output interval in steps (not necessarily whole). The mass is lumped (the explicit
/// scheme's, whose Courant step h / c is the largest the scheme allows: a consistent
/// mass's is h / (c sqrt 3)); `settings.mass_model` applies to modal analysis only.
pub fn simulator(
    s: DrillingSystem<'_>,
    settings: &DistributedSettings,
    output_interval_s: f64,
) -> Result<(Simulator, f64), DistributedRunError> {
    let model = builder::build(s, settings.mesh)?;
    let limit = model.stable_time_step_s();
    let dt = settings.time_step_s.unwrap_or(COURANT_FRACTION * limit);
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(DistributedRunError::InvalidTimeStep(dt));
    }
    if dt > limit * (1.0 + 1e-12) {
        return Err(DistributedRunError::TimeStepAboveStable {
            dt_s: dt,
            stable_s: limit,
        });
    }
    Ok((Simulator::new(model, dt)?, output_interval_s / dt))
}

/// Run a drilling system on the distributed string from rest for `solver`'s duration and
/// output interval. `progress` receives the simulated fraction (0..1).
pub fn distributed(
    s: DrillingSystem<'_>,
    solver: &SolverSettings,
    settings: &DistributedSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<DistributedRun, DistributedRunError> {
    let dt_out = solver.output_interval_s;
    let (mut sim, _) = simulator(s, settings, dt_out)?;
    let n_out = (solver.duration_s / dt_out * (1.0 + 1e-12)).floor() as usize;
    let ne = sim.model().element_count();
    let rows_per_force = ((n_out + 1) * ne).div_ceil(MAX_FORCE_VALUES).max(1);
    let mut rec =
        StandardRecorder::at_interval(dt_out, rows_per_force, &sim.model().element_static_force_n);
    rec.track_window(crate::sim::results::window_tracker(s));
    let t_end = n_out as f64 * dt_out;
    // The last row's time is an instant or lies before one: the run ends at the first
    // instant at or after it.
    let dt = sim.time_step_s();
    let last_instant = (t_end / dt * (1.0 - 1e-12)).ceil() * dt;
    for k in 1..=PROGRESS_CHUNKS {
        let until = last_instant * k as f64 / PROGRESS_CHUNKS as f64;
        sim.advance(until, &mut rec)?;
        progress(k as f64 / PROGRESS_CHUNKS as f64);
    }
    Ok(assemble(s, &sim, rec, dt_out * rows_per_force as f64))
}

/// The [`DistributedRun`] of a finished simulator and its recorder.
fn assemble(
    s: DrillingSystem<'_>,
    sim: &Simulator,
    rec: StandardRecorder,
    force_interval_s: f64,
) -> DistributedRun {
    let m = sim.model();
    let rec = rec.into_record();
    let mut summary = Summary::before_run(&TwoMass::new(s));
    summary.static_hook_load_n = m.static_hook_load_n;
    rec.extremes.write_summary(&mut summary);
    let ev = sim.events();
    summary.bha_breakaway_time_s = ev.bit_breakaway_s;
    summary.top_breakaway_time_s = ev.top_breakaway_s;
    let last = sim.last_instant();
    summary.final_x_m = last.x_m;
    summary.final_y_m = last.y_m;
    let energy = sim.energy();
    summary.energy_input_j = energy.input_j;
    summary.energy_dissipated_j = energy.dissipated_j;
    summary.energy_balance_error_j = energy.balance_error_j;
    summary.bha_stick_slip_transitions = ev.bit_transitions;
    summary.switching_events = ev.switching;
    summary.steps_accepted = sim.steps() as usize;
    summary.steps_rejected = 0;

    let depths = m.element_depths_m();
    let ne = m.element_count();
    let (mut hi, mut lo) = (0usize, 0usize);
    for e in 1..ne {
        if rec.force_max_n[e] > rec.force_max_n[hi] {
            hi = e;
        }
        if rec.force_min_n[e] < rec.force_min_n[lo] {
            lo = e;
        }
    }
    let static_at_peak = m.element_static_force_n[hi];
    let force = ForcePeak {
        peak_force_n: rec.force_max_n[hi],
        peak_depth_m: depths[hi],
        peak_time_s: rec.force_max_time_s[hi],
        static_force_n: static_at_peak,
        dynamic_to_static_ratio: rec.force_max_n[hi] / static_at_peak,
        min_force_n: rec.force_min_n[lo],
        min_depth_m: depths[lo],
        min_time_s: rec.force_min_time_s[lo],
    };
    DistributedRun {
        trace: rec.trace,
        summary: DistributedSummary {
            run: summary,
            force,
            time_step_s: sim.time_step_s(),
            nodes: m.node_count(),
            elements: ne,
            force_interval_s,
            // One projection per node and step: the explicit scheme does not iterate.
            max_contact_iterations: 1,
        },
        node_depths_m: m.node_depth_m.clone(),
        element_depths_m: depths,
        element_static_force_n: m.element_static_force_n.clone(),
        force_times_s: rec.force_times_s,
        element_force_n: rec.element_force_n,
        force_min_n: rec.force_min_n,
        force_max_n: rec.force_max_n,
        annulus: rec.annulus,
    }
}

/// Most values (rows x elements) kept in [`DistributedRun::element_force_n`]: the force
/// table's interval is the smallest multiple of the output interval that stays below it.
pub const MAX_FORCE_VALUES: usize = 2_000_000;

/// The default step: min over elements of h / c, c = sqrt(EA / m).
pub fn courant_time_step_s(mesh: &StringMesh) -> f64 {
    (0..mesh.element_count())
        .map(|e| {
            let c = (mesh.element_ea_n[e] / mesh.element_mass_per_length_kg_m[e]).sqrt();
            mesh.element_lengths_m[e] / c
        })
        .fold(f64::INFINITY, f64::min)
}

/// Run a drilling system on the finite-element string from rest for `solver`'s duration
/// and output interval: the explicit scheme on the lumped-mass string ([`crate::sim`],
/// [`crate::sim::distributed_run::distributed`]). `progress` receives the simulated fraction (0..1).
pub fn simulate_distributed(
    s: DrillingSystem<'_>,
    solver: &SolverSettings,
    settings: &DistributedSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<DistributedRun, DistributedRunError> {
    crate::sim::distributed_run::distributed(s, solver, settings, progress)
}
