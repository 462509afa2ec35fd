//! The `tripsim` Python package: the library's scenarios, runs, whole trips, steady
//! swab/surge, the trip-speed envelope, axial modes and sweeps (of runs and of trips), with
//! numpy arrays for the trace.
//!
//! Values are SI throughout, as in the library; every key is spelt as in the command
//! line's files ([`tripsim::units::output_key`]: `peak_hook_load_N`, `hook_load_N`).
//! Simulations run with the GIL released, so Python threads run cases in parallel.

mod calculators;
mod convert;
mod errors;
mod result;
mod scenario;
mod simulator;
mod sweep;
mod trip;

use pyo3::prelude::*;

use calculators::{envelope, modes, swab};
use errors::{ScenarioError, SimulationError};
use result::{run, trace_units, PyRun};
use scenario::{_scenario_from_parts, PyScenario};
use simulator::PySimulator;
use sweep::{run_case, sweep_cases};
use trip::PyTrip;

#[pymodule]
fn _tripsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PyRun>()?;
    m.add_class::<PySimulator>()?;
    m.add_class::<PyTrip>()?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add_function(wrap_pyfunction!(_scenario_from_parts, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(trip::trip, m)?)?;
    m.add_function(wrap_pyfunction!(swab, m)?)?;
    m.add_function(wrap_pyfunction!(envelope, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_cases, m)?)?;
    m.add_function(wrap_pyfunction!(run_case, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(trace_units, m)?)?;
    Ok(())
}
