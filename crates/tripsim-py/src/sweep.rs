//! Sweeps from Python: the cases of a sweep, one case run as its row of the sweep table,
//! and a whole sweep as a DataFrame. A scenario with `[trip]` sweeps the trip (one row per
//! trip) unless `command="run"`, as `tripsim sweep` does.

use crate::errors::{bounded, lib_err, ScenarioError};
use crate::scenario::PyScenario;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use tripsim::study::sweep::trips::{CaseWorkError, Command};
use tripsim::study::sweep::{Case, CaseResult, Cell, Plan, Sampling, Vary};
use tripsim::study::workload::Workload;

/// How often the waiting thread looks at Ctrl-C while the cases run.
const POLL: std::time::Duration = std::time::Duration::from_millis(50);

/// `command` as given (`"run"`, `"trip"` or None).
fn command_arg(command: Option<&str>) -> PyResult<Option<Command>> {
    match command {
        None => Ok(None),
        Some("run") => Ok(Some(Command::Run)),
        Some("trip") => Ok(Some(Command::Trip)),
        Some(other) => Err(PyValueError::new_err(format!(
            "command: must be \"run\" or \"trip\", got {other:?}"
        ))),
    }
}

/// The plan of a sweep from its arguments, checked and counted.
fn make_plan(vary: &[String], samples: Option<usize>, seed: u64) -> PyResult<Plan> {
    let varies = vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(lib_err)?;
    let sampling = match samples {
        Some(samples) => Sampling::LatinHypercube { samples, seed },
        None => Sampling::Grid,
    };
    let plan = Plan { varies, sampling };
    plan.case_count().map_err(lib_err)?;
    Ok(plan)
}

/// A case that is not valid: ScenarioError naming the case, its overrides and the key.
fn case_error(case: &Case, e: &tripsim::scenario::ScenarioError) -> PyErr {
    let err = ScenarioError::new_err(format!(
        "case {} ({}): {e}",
        case.index,
        case.overrides().join(" ")
    ));
    Python::attach(|py| {
        let value = err.value(py);
        let _ = value.setattr("key", e.key.clone());
        let _ = value.setattr("reason", e.reason.clone());
    });
    err
}

/// The cases of a sweep, as `tripsim sweep` makes them: `vary` is a list of
/// `key.path=start:stop:count`, `key.path=a,b,c` or (with `samples`) `key.path=lo:hi`.
/// Each case is `{"case": index, "overrides": ["key.path=value", ...]}`, in table order.
#[pyfunction]
#[pyo3(signature = (vary, samples = None, seed = 0))]
pub(crate) fn sweep_cases<'py>(
    py: Python<'py>,
    vary: Vec<String>,
    samples: Option<usize>,
    seed: u64,
) -> PyResult<Bound<'py, PyList>> {
    use tripsim::study::sweep::{Plan, Sampling, Vary};
    let varies = vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(lib_err)?;
    let sampling = match samples {
        Some(samples) => Sampling::LatinHypercube { samples, seed },
        None => Sampling::Grid,
    };
    let cases = Plan { varies, sampling }.cases().map_err(lib_err)?;
    let items = cases
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("case", c.index)?;
            d.set_item("overrides", c.overrides())?;
            Ok(d)
        })
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, items)
}

/// Run one sweep case on a scenario (its own overrides first, then the case's) and return
/// its row of the sweep table: `case`, each varied key's value as passed and its SI value
/// (`<key>_si`), the outputs, and `error` (empty when the case ran). The case is the
/// scenario's trip when it has `[trip]` (the trip's row), else its single-stand pull;
/// `command="run"` or `"trip"` chooses, and a key of the case the command does not read
/// is refused with ValueError. The GIL is released while it runs. A case estimated past
/// the bounds is refused with ValueError as by `run` (`allow_long` as there).
#[pyfunction]
#[pyo3(signature = (scenario, case, allow_long = false, command = None))]
pub(crate) fn run_case<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    case: &Bound<'py, PyDict>,
    allow_long: bool,
    command: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let index: usize = case
        .get_item("case")?
        .ok_or_else(|| PyValueError::new_err("case: missing \"case\""))?
        .extract()?;
    let overrides: Vec<String> = case
        .get_item("overrides")?
        .ok_or_else(|| PyValueError::new_err("case: missing \"overrides\""))?
        .extract()?;
    let c = Case::from_overrides(index, &overrides).map_err(lib_err)?;
    let base = scenario.run_scenario(py)?;
    let command = Command::choose(&base, command_arg(command.as_deref())?).map_err(lib_err)?;
    for v in &c.values {
        let spec = format!("{}={}", v.key, v.text);
        command
            .check_key(&v.key, &spec, base.trip.is_some())
            .map_err(lib_err)?;
    }
    let (text, fixed) = (scenario.text.clone(), scenario.overrides.clone());
    // A case that is not valid is the row's error; one that is, is bounded as its command.
    if let Ok(work) = tripsim::study::sweep::case_scenario(&text, &fixed, &c)
        .map_err(drop)
        .and_then(|s| command.workload(&s).map_err(drop))
    {
        bounded(&work, allow_long)?;
    }
    let result = py.detach(move || command.run_case(&text, &fixed, &c));
    let row = PyDict::new(py);
    for column in tripsim::study::sweep::table(std::slice::from_ref(&result)) {
        match &column.cells[0] {
            Cell::Number(v) if column.name == "case" => row.set_item(&column.name, *v as i64)?,
            Cell::Number(v) => row.set_item(&column.name, *v)?,
            Cell::Text(t) => row.set_item(&column.name, t)?,
        }
    }
    Ok(row)
}

/// Run a whole sweep, as `tripsim sweep` does, and return its table as a pandas DataFrame
/// (the columns of sweep.csv, one row per case in case order; SI units in
/// `df.attrs["units"]`). `vary`, `samples` and `seed` as for `sweep_cases`; each case is
/// the scenario's trip when it has `[trip]` (one row per trip: trip time, violations, the
/// worst margins with their stand and depth, peaks, ton-miles), else its single-stand pull;
/// `command="run"` or `"trip"` chooses. A varied key the command does not read, and a case
/// that is not valid, are refused before any case runs (ValueError, ScenarioError); work
/// estimated past the bounds as by `run` (`allow_long` as there). The cases run on
/// `threads` threads (default: the machine's) with the GIL released; Ctrl-C stops them
/// after the cases being run with KeyboardInterrupt. A case that fails has its reason in
/// the `error` column. Needs pandas.
#[pyfunction]
#[pyo3(signature = (scenario, vary, samples = None, seed = 0, command = None, allow_long = false, threads = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    vary: Vec<String>,
    samples: Option<usize>,
    seed: u64,
    command: Option<String>,
    allow_long: bool,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let plan = make_plan(&vary, samples, seed)?;
    let base = scenario.run_scenario(py)?;
    let command = Command::choose(&base, command_arg(command.as_deref())?).map_err(lib_err)?;
    command
        .check_keys(&plan, base.trip.is_some())
        .map_err(lib_err)?;
    // pandas before any case runs: a missing pandas fails at once, not after the sweep.
    py.import("pandas")?;
    let cases = plan.cases().map_err(lib_err)?;
    let threads = threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, cases.len().max(1));
    let (text, fixed) = (scenario.text.clone(), scenario.overrides.clone());
    // Every case validated, and a trip's work estimated case by case (until the first
    // cases alone are past the time bound), before any runs.
    let estimate = py.detach(|| -> Result<Vec<Workload>, (Case, tripsim::error::Error)> {
        let mut each = Vec::new();
        for case in &cases {
            let s = tripsim::study::sweep::case_scenario(&text, &fixed, case)
                .map_err(|e| (case.clone(), e.into()))?;
            if command == Command::Trip {
                each.push(command.workload(&s).map_err(|e| {
                    let e: tripsim::error::Error = match e {
                        CaseWorkError::Run(e) => e.into(),
                        CaseWorkError::Trip(e) => e.into(),
                    };
                    (case.clone(), e)
                })?);
                if !allow_long && tripsim::study::workload::sweep_is_past_time(&each, threads) {
                    break;
                }
            }
        }
        Ok(each)
    });
    let each = match estimate {
        Ok(each) => each,
        Err((case, tripsim::error::Error::Scenario(e))) => return Err(case_error(&case, &e)),
        Err((case, e)) => {
            return Err(PyValueError::new_err(format!(
                "case {} ({}): {e}",
                case.index,
                case.overrides().join(" ")
            )))
        }
    };
    let work = match command {
        Command::Run => tripsim::study::workload::sweep(
            &tripsim::study::workload::run(&base).map_err(lib_err)?,
            cases.len(),
            threads,
        ),
        Command::Trip => tripsim::study::workload::sweep_of(&each, cases.len(), "trips", threads),
    };
    bounded(&work, allow_long)?;
    let results = run_cases(py, command, &text, &fixed, &cases, threads)?;

    crate::convert::table_frame(py, &tripsim::study::sweep::table(&results), "case")
}

/// The cases on `threads` threads of their own, each taking the next case, while this
/// one, the GIL released between looks, watches for Ctrl-C; a stop ends the sweep after
/// the cases being run. Results in case order.
fn run_cases(
    py: Python<'_>,
    command: Command,
    text: &str,
    fixed: &[String],
    cases: &[Case],
    threads: usize,
) -> PyResult<Vec<CaseResult>> {
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let done: Mutex<Vec<Option<CaseResult>>> = Mutex::new(vec![None; cases.len()]);
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| loop {
                    if stop.load(Ordering::Relaxed) {
                        break;
                    }
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(case) = cases.get(k) else { break };
                    let r = command.run_case(text, fixed, case);
                    done.lock().expect("a worker panicked")[k] = Some(r);
                })
            })
            .collect();
        let mut failure: Option<PyErr> = None;
        loop {
            if workers.iter().all(|w| w.is_finished()) {
                break;
            }
            if failure.is_none() {
                if let Err(e) = py.check_signals() {
                    failure = Some(e);
                    stop.store(true, Ordering::Relaxed);
                }
            }
            py.detach(|| std::thread::sleep(POLL));
        }
        for w in workers {
            if let Err(payload) = w.join() {
                std::panic::resume_unwind(payload);
            }
        }
        match failure {
            Some(e) => Err(e),
            None => Ok(()),
        }
    })?;
    Ok(done
        .into_inner()
        .expect("a worker panicked")
        .into_iter()
        .map(|r| r.expect("every case ran"))
        .collect())
}
