//! `tripsim.trip` and its `TripResult`: a whole trip of the scenario's `[trip]` table,
//! stand by stand, as `tripsim trip` runs it: the stands (a pandas DataFrame with the
//! columns of stands.csv), the trace (numpy arrays, the columns of trace.csv), the summary
//! (summary.json's `summary`) and the window verdict.

use crate::convert::{serde_to_py, trace_frame};
use crate::errors::{bounded, lib_err, ScenarioError};
use crate::scenario::PyScenario;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;
use tripsim::study::trip::table::{self, TraceValues};

/// How often the waiting thread looks at the trip's progress and at Ctrl-C.
const POLL: Duration = Duration::from_millis(50);

/// The unwinding payload that stops a trip between two stands (Ctrl-C, or an exception
/// of the progress callback).
struct Stopped;

/// The result of `tripsim.trip`: `stands` (pandas DataFrame, one row per stand, the
/// columns of stands.csv; units in `stands.attrs["units"]`), `trace` (dict of numpy
/// arrays, the columns of trace.csv), `units` (trace column -> SI unit), `summary` (dict,
/// summary.json's `summary`: trip time, ton-miles, the worst stands, violations, energy)
/// and `verdict` (`inside`, `below_pore_plus_margin`, `above_fracture_minus_margin` or
/// `both_edges`: the annulus pressure over the open hole against the window, all stands).
#[pyclass(module = "tripsim", name = "TripResult", frozen)]
pub(crate) struct PyTrip {
    #[pyo3(get)]
    stands: Py<PyAny>,
    #[pyo3(get)]
    trace: Py<PyDict>,
    #[pyo3(get)]
    units: Py<PyDict>,
    #[pyo3(get)]
    summary: Py<PyAny>,
    #[pyo3(get)]
    verdict: String,
}

#[pymethods]
impl PyTrip {
    /// The trace as a pandas DataFrame (units in `df.attrs["units"]`).
    fn trace_frame<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        trace_frame(py, &self.trace, &self.units)
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let stands = self.stands.bind(py).len().unwrap_or(0);
        format!("TripResult({stands} stands, verdict {})", self.verdict)
    }
}

/// Run the trip of a scenario's `[trip]` table, stand by stand, as `tripsim trip` does
/// (the same numbers). `progress(done, total)`, if given, is called after each stand.
/// Ctrl-C stops the trip after the stand being run with KeyboardInterrupt (the GIL is
/// released meanwhile). Work estimated past the command line's bounds is refused with
/// ValueError before it starts; `allow_long=True` lifts the time and output bounds, never
/// the memory bound. Needs pandas (the stands' DataFrame).
#[pyfunction]
#[pyo3(signature = (scenario, progress = None, allow_long = false))]
pub(crate) fn trip(
    py: Python<'_>,
    scenario: &PyScenario,
    progress: Option<Bound<'_, PyAny>>,
    allow_long: bool,
) -> PyResult<PyTrip> {
    let s = scenario.run_scenario(py)?;
    if s.trip.is_none() {
        let err = ScenarioError::new_err(
            "trip: missing: tripsim.trip needs the [trip] table (see examples/trip-out-4500m.toml)",
        );
        let value = err.value(py);
        let _ = value.setattr("key", "trip");
        let _ = value.setattr("reason", "missing: tripsim.trip needs the [trip] table");
        return Err(err);
    }
    // pandas before the trip runs: a missing pandas fails at once, not after the trip.
    py.import("pandas")?;
    let work = tripsim::study::trip::workload(&s).map_err(lib_err)?;
    bounded(&work.as_workload(), allow_long)?;
    let run = run_interruptibly(py, &s, progress.as_ref())?;

    let frame = crate::convert::table_frame(py, &table::stand_columns(&run), "stand")?;

    let trace = PyDict::new(py);
    let units = PyDict::new(py);
    for (info, values) in table::trace_columns(&run.trace) {
        match values {
            TraceValues::Number(v) => trace.set_item(info.name, v.to_vec().into_pyarray(py))?,
            TraceValues::Count(v) => trace.set_item(info.name, v.to_vec().into_pyarray(py))?,
            TraceValues::Flag(v) => trace.set_item(info.name, v.to_vec().into_pyarray(py))?,
        }
        units.set_item(info.name, info.unit)?;
    }
    Ok(PyTrip {
        stands: frame.unbind(),
        trace: trace.unbind(),
        units: units.unbind(),
        summary: serde_to_py(py, &run.summary)?.unbind(),
        verdict: table::trip_verdict(&run).to_string(),
    })
}

/// The trip on a thread of its own while this one, the GIL released between looks, reports
/// progress and watches for Ctrl-C; a stop (Ctrl-C, or the callback raising) ends the trip
/// after the stand being run.
fn run_interruptibly(
    py: Python<'_>,
    s: &tripsim::scenario::Scenario,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<tripsim::study::trip::TripRun> {
    let stop = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let total = s.trip.as_ref().map_or(0, |t| t.stands);
    std::thread::scope(|scope| {
        let (stop_ref, done_ref) = (&stop, &done);
        let worker = scope.spawn(move || {
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                tripsim::study::trip::run(s, &mut |k, _| {
                    done_ref.store(k, Ordering::Relaxed);
                    if stop_ref.load(Ordering::Relaxed) {
                        // Unwinds out of the library's stand loop; the panic hook is not
                        // called, so nothing is printed.
                        std::panic::resume_unwind(Box::new(Stopped));
                    }
                })
            }))
        });
        let mut reported = 0;
        let mut failure: Option<PyErr> = None;
        loop {
            let finished = worker.is_finished();
            let k = done.load(Ordering::Relaxed);
            if failure.is_none() && k > reported {
                reported = k;
                if let Some(cb) = progress {
                    if let Err(e) = cb.call1((k, total)) {
                        failure = Some(e);
                    }
                }
            }
            if failure.is_none() {
                if let Err(e) = py.check_signals() {
                    failure = Some(e);
                }
            }
            if failure.is_some() {
                stop.store(true, Ordering::Relaxed);
            }
            if finished {
                break;
            }
            py.detach(|| std::thread::sleep(POLL));
        }
        let outcome = worker.join();
        if let Some(e) = failure {
            return Err(e);
        }
        match outcome {
            Ok(Ok(result)) => result.map_err(lib_err),
            Ok(Err(payload)) | Err(payload) => std::panic::resume_unwind(payload),
        }
    })
}
