//! A trapezoidal run: its time grid (the step divides the output interval) and the loop
//! that steps, records the rows and stores the element forces.

use super::envelope::ForceEnvelope;
use super::scheme::{Trapezoidal, TrapezoidalState};
use super::static_loads::StaticLoads;
use crate::mud::swab::SpeedWindow;
use crate::numerics::ode::SolverSettings;
use crate::sim::distributed_run::courant_time_step_s;
use crate::sim::distributed_run::MAX_FORCE_VALUES;
use crate::sim::event_driven::row::{check_validity, record_row};
use crate::sim::results::DistributedRunError;
use crate::sim::results::DistributedSettings;
use crate::sim::results::{DistributedRun, DistributedSummary};
use crate::sim::results::{Summary, Trace};
use crate::string::mesh::StringMesh;
use crate::string::system::DrillingSystem;
use crate::string::two_mass::TwoMass;

/// The trapezoidal-rule integration of this module's documentation (consistent or lumped
/// mass, the lumped dashpot spread as C = (c/k) K, active-set contacts): the reference
/// that one element with consistent mass is the two-mass model.
pub fn simulate_distributed_trapezoidal(
    s: DrillingSystem<'_>,
    solver: &SolverSettings,
    settings: &DistributedSettings,
    progress: &mut dyn FnMut(f64),
) -> Result<DistributedRun, DistributedRunError> {
    let model = TwoMass::new(s);
    let mesh = StringMesh::new(s, settings.mesh, settings.mass_model)?;
    let grid = TimeGrid::new(solver, settings, &mesh)?;
    let tr = Trapezoidal::new(s, &model, &mesh, grid.dt);
    let mut st = TrapezoidalState::new(&tr);
    let (n, ne, last, dt) = (tr.n, tr.ne, tr.n - 1, grid.dt);
    let mut envelope = ForceEnvelope::new(&tr.loads.static_mid);

    let mut summary = Summary::before_run(&model);
    let mut trace = Trace::default();
    let mut force_times_s = Vec::with_capacity(grid.n_out / grid.rows_per_force + 1);
    let mut element_force_n: Vec<Vec<f64>> =
        Vec::with_capacity(grid.n_out / grid.rows_per_force + 1);
    // The bit's speed over the last mud round trip, for the water-hammer bound.
    let mut window = SpeedWindow::new(model.mud_round_trip_s());
    window.push(0.0, 0.0);

    // Initial row.
    record_row(
        &model,
        Some(&mut summary),
        Some(&mut trace),
        &tr.initial_row(&st),
    );
    force_times_s.push(0.0);
    element_force_n.push(tr.loads.static_mid.clone());

    let (mut e_input, mut e_diss) = (0.0, 0.0);
    let mut max_iter = 0usize;
    let mut last_progress = 0.0;
    let mut out_row = 0usize;
    for step in 1..=grid.n_steps {
        let t0 = (step - 1) as f64 * dt;
        let tm = t0 + 0.5 * dt;
        let t1 = step as f64 * dt;
        let inputs = tr.assemble(&mut st, tm);
        let iter = tr.solve_contacts(&mut st, t0)?;
        max_iter = max_iter.max(iter);
        let outcome = tr.advance(&mut st, &inputs, tm);
        e_input += outcome.energy_input_j;
        e_diss += outcome.energy_dissipated_j;
        tr.record_transitions(&mut st, &mut summary, t0);
        envelope.update(&tr, &st, t1);

        // Every step end is a sample of the summary's extremes; every output step a row.
        let is_row = step % grid.steps_per_out == 0;
        window.push(t1, st.v[last]);
        let row = tr.step_row(&st, &outcome, t1, &window);
        check_validity(&model, &row)?;
        record_row(
            &model,
            Some(&mut summary),
            is_row.then_some(&mut trace),
            &row,
        );
        if is_row {
            out_row += 1;
            if out_row % grid.rows_per_force == 0 {
                force_times_s.push(t1);
                element_force_n.push(envelope.force_n.clone());
            }
        }
        let frac = t1 / grid.t_end;
        if frac - last_progress >= 0.01 {
            last_progress = frac;
            progress(frac);
        }
    }
    progress(1.0);

    summary.steps_accepted = grid.n_steps;
    summary.final_x_m = st.u[0];
    summary.final_y_m = st.u[last];
    summary.energy_input_j = e_input;
    summary.energy_dissipated_j = e_diss;
    let e_end = 0.5 * mesh.mass.quadratic_form(&st.v)
        + 0.5 * mesh.stiffness.quadratic_form(&st.u)
        + tr.w_static * st.u[0];
    summary.energy_balance_error_j = e_end - (e_input - e_diss);
    let force = envelope.peak(&tr.loads);
    let StaticLoads {
        static_mid,
        element_depths_m,
        ..
    } = tr.loads;
    Ok(DistributedRun {
        trace,
        summary: DistributedSummary {
            run: summary,
            force,
            time_step_s: dt,
            nodes: n,
            elements: ne,
            force_interval_s: grid.dt_out * grid.rows_per_force as f64,
            max_contact_iterations: max_iter,
        },
        node_depths_m: mesh.node_depths_m.clone(),
        element_depths_m,
        element_static_force_n: static_mid,
        force_times_s,
        element_force_n,
        force_min_n: envelope.force_min_n,
        force_max_n: envelope.force_max_n,
        annulus: None,
    })
}

/// The time grid of a trapezoidal run: the step divides the output interval.
struct TimeGrid {
    t_end: f64,
    dt_out: f64,
    dt: f64,
    steps_per_out: usize,
    n_out: usize,
    n_steps: usize,
    /// Output rows per stored row of element forces.
    rows_per_force: usize,
}

impl TimeGrid {
    /// The grid for the solver's duration and output interval and the requested (or the
    /// Courant) time step.
    fn new(
        solver: &SolverSettings,
        settings: &DistributedSettings,
        mesh: &StringMesh,
    ) -> Result<Self, DistributedRunError> {
        let ne = mesh.element_count();
        let t_end = solver.duration_s;
        let dt_out = solver.output_interval_s;
        let dt_req = settings
            .time_step_s
            .unwrap_or_else(|| courant_time_step_s(mesh));
        if !(dt_req > 0.0 && dt_req.is_finite()) {
            return Err(DistributedRunError::InvalidTimeStep(dt_req));
        }
        let steps_per_out = ((dt_out / dt_req) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let dt = dt_out / steps_per_out as f64;
        let n_out = (t_end / dt_out * (1.0 + 1e-12)).floor() as usize;
        let n_steps = n_out * steps_per_out;
        let rows_per_force = ((n_out + 1) * ne).div_ceil(MAX_FORCE_VALUES).max(1);
        Ok(Self {
            t_end,
            dt_out,
            dt,
            steps_per_out,
            n_out,
            n_steps,
            rows_per_force,
        })
    }
}
