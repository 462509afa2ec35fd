//! The `tripsim` Python package: the library's scenarios, runs, steady swab/surge, the
//! trip-speed envelope, axial modes and sweep cases, with numpy arrays for the trace.
//!
//! Values are SI throughout, as in the library; keys name their unit (`peak_hook_load_n`,
//! `hook_load_N`). Simulations run with the GIL released, so Python threads run cases in
//! parallel.

use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::exceptions::{
    PyFileNotFoundError, PyOSError, PyPermissionError, PyRuntimeError, PyValueError,
};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList};
use tripsim::run::{into_trace_columns, OwnedColumnValues, TRACE_COLUMNS};
use tripsim::scenario::{Scenario, ScenarioFile};
use tripsim::units::{parse_quantity, Dimension};

/// The built-in default case: the paper's 4500 m pull (the CLI's default too).
const DEFAULT_SCENARIO: &str = include_str!("../../../examples/paper-4500m.toml");

pyo3::create_exception!(
    tripsim,
    ScenarioError,
    PyValueError,
    "A scenario value is wrong. `key` is the dotted key path (e.g. `mud.density`), `reason` \
     why; str() reads `key: reason`, as the command line reports it."
);
pyo3::create_exception!(
    tripsim,
    SimulationError,
    PyRuntimeError,
    "A run stopped: the model left its validity or the integration failed."
);

fn scenario_error(py: Python<'_>, e: &tripsim::scenario::ScenarioError) -> PyErr {
    let err = ScenarioError::new_err(e.to_string());
    let value = err.value(py);
    // Attributes on a fresh exception instance cannot fail; ignore if they ever do.
    let _ = value.setattr("key", e.key.clone());
    let _ = value.setattr("reason", e.reason.clone());
    err
}

/// A library error as the Python exception for it: input refused before a run is a
/// `ScenarioError` (with `key` and `reason`) when a scenario key is at fault, a
/// `ValueError` otherwise; a run that started and stopped is a `SimulationError`.
fn lib_err(e: impl Into<tripsim::error::Error>) -> PyErr {
    let e = e.into();
    if let Some(s) = e.scenario() {
        return Python::attach(|py| scenario_error(py, s));
    }
    if e.is_run_stop() {
        SimulationError::new_err(e.to_string())
    } else {
        PyValueError::new_err(e.to_string())
    }
}

/// A JSON value as Python objects (objects become dicts, integers ints, null None).
fn to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match n.as_i64() {
            Some(i) => i.into_pyobject(py)?.into_any(),
            None => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, v) in m {
                d.set_item(k, to_py(py, v)?)?;
            }
            d.into_any()
        }
    })
}

fn serde_to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(v).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    to_py(py, &value)
}

/// A quantity argument: a number in SI, or a text with a unit ("90 ft/min").
fn quantity(name: &str, value: &Bound<'_, PyAny>, dim: Dimension) -> PyResult<f64> {
    let v = if let Ok(x) = value.extract::<f64>() {
        x
    } else {
        let text: String = value.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "{name}: a number in {} or a text with a unit",
                dim.si_unit()
            ))
        })?;
        match text.trim().parse::<f64>() {
            Ok(x) => x,
            Err(_) => parse_quantity(&text, dim)
                .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?,
        }
    };
    if !(v.is_finite() && v > 0.0) {
        return Err(PyValueError::new_err(format!(
            "{name}: must be a positive {}, got {value}",
            dim.name()
        )));
    }
    Ok(v)
}

/// Refuse work estimated past the command line's bounds: the memory bound always, the
/// time and output bounds unless `allow_long` (the `--allow-long` of the command line).
/// Raised as ValueError before anything is allocated or run.
fn bounded(work: &tripsim::workload::Workload, allow_long: bool) -> PyResult<()> {
    if let Some(why) = work.memory_excess() {
        return Err(PyValueError::new_err(format!(
            "{why}; allow_long=True lifts the time bound, never the memory bound"
        )));
    }
    match work.excess() {
        Some(why) if !allow_long => Err(PyValueError::new_err(format!(
            "{why}; pass allow_long=True to run it anyway"
        ))),
        _ => Ok(()),
    }
}

/// A scenario file that cannot be read, as the OSError for its cause (FileNotFoundError,
/// PermissionError), with `filename` set to the path.
fn read_error(path: &std::path::Path, e: &std::io::Error) -> PyErr {
    let errno = e.raw_os_error().unwrap_or(0);
    let text = e.to_string();
    let reason = text.split(" (os error").next().unwrap_or(&text);
    let args = (
        errno,
        format!("cannot read scenario: {reason}"),
        path.display().to_string(),
    );
    match e.kind() {
        std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(args),
        std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(args),
        _ => PyOSError::new_err(args),
    }
}

/// Whether a str given to `Scenario.from_toml` is meant as a path: one line that ends in
/// `.toml` or has no `=` (a scenario's text has a `key = value` on its lines).
fn looks_like_a_path(s: &str) -> bool {
    !s.contains('\n') && (s.trim_end().ends_with(".toml") || !s.contains('='))
}

/// A drilling scenario: the TOML text as written, the overrides applied to it, and the
/// validated model (SI).
///
/// Build one with `Scenario.from_toml(path_or_text)` or `Scenario.default()`; change
/// values with `scenario.set("mud.density", "11 ppg")` (the same key paths, unit strings
/// and errors as the command line's `--set`).
#[pyclass(module = "tripsim", name = "Scenario", from_py_object)]
#[derive(Clone)]
struct PyScenario {
    text: String,
    overrides: Vec<String>,
    /// The validated file: well, string and mud, and the run tables when given.
    file: ScenarioFile,
}

impl PyScenario {
    fn build(py: Python<'_>, text: String, overrides: Vec<String>) -> PyResult<Self> {
        let file = ScenarioFile::from_toml_str_with_overrides(&text, &overrides)
            .map_err(|e| scenario_error(py, &e))?;
        Ok(Self {
            text,
            overrides,
            file,
        })
    }

    /// The run-ready scenario; an error naming the first missing run table.
    fn run_scenario(&self, py: Python<'_>) -> PyResult<Scenario> {
        self.file
            .clone()
            .into_run()
            .map_err(|e| scenario_error(py, &e))
    }
}

#[pymethods]
impl PyScenario {
    /// Read a scenario: a path (str or os.PathLike) of a TOML file, or the TOML text.
    /// A str that names an existing file is read as a path; one line that ends in `.toml`
    /// or has no `=` is a path too, so a missing file raises FileNotFoundError naming it.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path_or_text: &Bound<'_, PyAny>) -> PyResult<Self> {
        let os = py.import("os")?;
        let is_pathlike = path_or_text.is_instance(&os.getattr("PathLike")?)?;
        let text = if is_pathlike {
            let path: std::path::PathBuf = path_or_text.extract()?;
            std::fs::read_to_string(&path).map_err(|e| read_error(&path, &e))?
        } else {
            let s: String = path_or_text.extract()?;
            let path = std::path::Path::new(&s);
            if (!s.contains('\n') && path.is_file()) || looks_like_a_path(&s) {
                std::fs::read_to_string(path).map_err(|e| read_error(path, &e))?
            } else {
                s
            }
        };
        Self::build(py, text, Vec::new())
    }

    /// The built-in default case: the paper's 4500 m pull (examples/paper-4500m.toml).
    #[staticmethod]
    fn default(py: Python<'_>) -> PyResult<Self> {
        Self::build(py, DEFAULT_SCENARIO.to_string(), Vec::new())
    }

    /// Set a value by its key path, e.g. `set("mud.density", "11 ppg")` or
    /// `set("damping.loss_factor", 0.008)`: a number is in the key's SI unit, a text may
    /// carry a unit. Raises ScenarioError naming the key; the scenario is then unchanged.
    /// Returns the scenario, so calls chain.
    fn set<'py>(
        mut slf: PyRefMut<'py, Self>,
        key: &str,
        value: &Bound<'py, PyAny>,
    ) -> PyResult<PyRefMut<'py, Self>> {
        let py = slf.py();
        let text = if value.is_instance_of::<PyBool>() {
            value.extract::<bool>()?.to_string()
        } else if let Ok(i) = value.extract::<i64>() {
            i.to_string()
        } else if let Ok(x) = value.extract::<f64>() {
            format!("{x:?}")
        } else {
            value.extract::<String>().map_err(|_| {
                ScenarioError::new_err(format!("{key}: value must be a number or a text"))
            })?
        };
        let mut overrides = slf.overrides.clone();
        overrides.push(format!("{key}={text}"));
        let next = Self::build(py, slf.text.clone(), overrides)?;
        *slf = next;
        Ok(slf)
    }

    /// What `tripsim check --json` prints: the validated scenario (SI, keys name the
    /// unit), `gel_breaking`, and with the run tables `derived` (the two-mass model) and
    /// `hoisting`; with a `[trip]` table `trip_plan` and `trip_workload`.
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let doc = tripsim::check::document(&self.file).map_err(lib_err)?;
        to_py(py, &doc)
    }

    /// The scenario's TOML text as read (before the overrides).
    #[getter]
    fn text(&self) -> String {
        self.text.clone()
    }

    /// The `key.path=value` overrides applied, in order.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.overrides.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(bit depth {} m, {} model, {} override(s))",
            self.file.well.bit_depth_m,
            match self.file.model {
                tripsim::scenario::ModelKind::TwoMass => "two-mass",
                tripsim::scenario::ModelKind::Distributed { .. } => "distributed",
            },
            self.overrides.len()
        )
    }

    /// Pickling (for multiprocessing and Dask): the text and the overrides.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        let ctor = py
            .import("tripsim._tripsim")?
            .getattr("_scenario_from_parts")?;
        Ok((ctor, (self.text.clone(), self.overrides.clone())))
    }
}

/// What `__reduce__` gives pickle: the constructor and its arguments (text, overrides).
type Reduced<'py> = (Bound<'py, PyAny>, (String, Vec<String>));

#[pyfunction]
fn _scenario_from_parts(
    py: Python<'_>,
    text: String,
    overrides: Vec<String>,
) -> PyResult<PyScenario> {
    PyScenario::build(py, text, overrides)
}

/// The result of `tripsim.run`: `summary` (dict, SI), `trace` (dict of numpy arrays, the
/// columns of trace.csv), `units` (column -> SI unit) and, for the finite-element string,
/// `force_map` (2-D array, N, rows `force_times_s`, columns `element_depths_m`).
#[pyclass(module = "tripsim", name = "Result", frozen)]
struct PyRun {
    /// "two-mass" or "distributed".
    #[pyo3(get)]
    model: String,
    #[pyo3(get)]
    summary: Py<PyAny>,
    #[pyo3(get)]
    trace: Py<PyDict>,
    #[pyo3(get)]
    units: Py<PyDict>,
    #[pyo3(get)]
    force_map: Option<Py<PyAny>>,
    #[pyo3(get)]
    force_times_s: Option<Py<PyAny>>,
    #[pyo3(get)]
    element_depths_m: Option<Py<PyAny>>,
    #[pyo3(get)]
    element_static_force_n: Option<Py<PyAny>>,
}

#[pymethods]
impl PyRun {
    /// The trace as a pandas DataFrame (units in `df.attrs["units"]`). Needs pandas.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let df = py
            .import("pandas")?
            .call_method1("DataFrame", (self.trace.bind(py),))?;
        df.getattr("attrs")?
            .set_item("units", self.units.bind(py).copy()?)?;
        Ok(df)
    }

    /// The trace as a polars DataFrame. Needs polars.
    fn to_polars<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("polars")?
            .call_method1("DataFrame", (self.trace.bind(py),))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let rows = self
            .trace
            .bind(py)
            .get_item("t_s")
            .ok()
            .flatten()
            .and_then(|a| a.len().ok())
            .unwrap_or(0);
        format!("Result({} model, {rows} trace rows)", self.model)
    }
}

/// Run a scenario with the model it names (the GIL is released while it runs). Work
/// estimated past the command line's bounds is refused with ValueError before it starts;
/// `allow_long=True` lifts the time and output bounds, never the memory bound.
#[pyfunction]
#[pyo3(signature = (scenario, allow_long = false))]
fn run(py: Python<'_>, scenario: &PyScenario, allow_long: bool) -> PyResult<PyRun> {
    let s = scenario.run_scenario(py)?;
    bounded(&tripsim::workload::run(&s).map_err(lib_err)?, allow_long)?;
    let result = py.detach(move || tripsim::run::run(&s)).map_err(lib_err)?;
    let model = result.model_name().to_string();
    let summary = serde_to_py(py, &result.summary_record())?.unbind();
    let (force_map, times, depths, statics) = match result.force_map() {
        Some(map) => {
            let rows = map.force_n.len();
            let cols = map.element_depths_m.len();
            let flat: Vec<f64> = map.force_n.iter().flatten().copied().collect();
            let grid = flat.into_pyarray(py).reshape([rows, cols])?;
            (
                Some(grid.into_any().unbind()),
                Some(map.times_s.to_vec().into_pyarray(py).into_any().unbind()),
                Some(
                    map.element_depths_m
                        .to_vec()
                        .into_pyarray(py)
                        .into_any()
                        .unbind(),
                ),
                Some(
                    map.static_force_n
                        .to_vec()
                        .into_pyarray(py)
                        .into_any()
                        .unbind(),
                ),
            )
        }
        None => (None, None, None, None),
    };
    let trace = PyDict::new(py);
    let units = PyDict::new(py);
    // The columns move into numpy arrays without a copy.
    for (info, values) in into_trace_columns(result.into_trace()) {
        match values {
            OwnedColumnValues::Number(v) => trace.set_item(info.name, v.into_pyarray(py))?,
            OwnedColumnValues::Flag(v) => trace.set_item(info.name, v.into_pyarray(py))?,
        }
        units.set_item(info.name, info.unit)?;
    }
    Ok(PyRun {
        model,
        summary,
        trace: trace.unbind(),
        units: units.unbind(),
        force_map,
        force_times_s: times,
        element_depths_m: depths,
        element_static_force_n: statics,
    })
}

/// Steady surge or swab pressure of the string at one pipe speed (m/s, or a text with a
/// unit such as "90 ft/min"), per annular section. `direction`: "out" (pulling: swab) or
/// "in" (running in: surge).
#[pyfunction]
#[pyo3(signature = (scenario, speed, direction = "out", peak_factor = 1.0))]
fn swab<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    speed: &Bound<'py, PyAny>,
    direction: &str,
    peak_factor: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let v = quantity("speed", speed, Dimension::Speed)?;
    let signed = match direction {
        "out" => v,
        "in" => -v,
        other => {
            return Err(PyValueError::new_err(format!(
                "direction: \"out\" or \"in\", got \"{other}\""
            )))
        }
    };
    let s = scenario.file.clone();
    let result = py
        .detach(move || tripsim::trip_speeds::steady_swab(s.wellbore(), signed, peak_factor))
        .map_err(lib_err)?;
    serde_to_py(py, &result)
}

/// The highest pulling and running speed at each bit depth inside the pore-fracture
/// window, at bit-depth steps of `step` (m, or a text with a unit).
/// Steps estimated past the bounds are refused as by `run`.
#[pyfunction]
#[pyo3(signature = (scenario, step = None, allow_long = false))]
fn envelope<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    step: Option<&Bound<'py, PyAny>>,
    allow_long: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let step_m = match step {
        Some(s) => quantity("step", s, Dimension::Length)?,
        None => 30.0,
    };
    let mut work = tripsim::workload::envelope(scenario.file.wellbore(), step_m);
    work.key = "step".to_string();
    bounded(&work, allow_long)?;
    let s = scenario.file.clone();
    let env = py
        .detach(move || tripsim::trip_speeds::envelope(s.wellbore(), step_m))
        .map_err(|e| lib_err(tripsim::scenario::ScenarioError::from(e)))?;
    serde_to_py(py, &env)
}

/// Axial natural frequencies (Hz) and mode shapes of the finite-element string.
/// `top`: "fixed", "line" (held by the drilling line) or "free"; the mesh is `elements`
/// elements over the string, or elements of `element_length` (m or a text with a unit).
#[pyfunction]
#[pyo3(signature = (scenario, top = "line", elements = None, element_length = None, count = 10, lumped = false))]
fn modes<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    top: &str,
    elements: Option<usize>,
    element_length: Option<&Bound<'py, PyAny>>,
    count: usize,
    lumped: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use tripsim::distributed::{MassModel, Mesh, TopBoundary};
    let mesh = match (elements, element_length) {
        (Some(0), _) => return Err(PyValueError::new_err("elements: must be at least 1")),
        (Some(n), None) => Mesh::Elements(n),
        (Some(_), Some(_)) => {
            return Err(PyValueError::new_err(
                "give elements or element_length, not both",
            ))
        }
        (None, Some(l)) => Mesh::ElementLength(quantity("element_length", l, Dimension::Length)?),
        (None, None) => Mesh::ElementLength(10.0),
    };
    if count == 0 {
        return Err(PyValueError::new_err("count: must be at least 1"));
    }
    let s = &scenario.run_scenario(py)?;
    let boundary = match top {
        "fixed" => TopBoundary::Fixed,
        "free" => TopBoundary::Free,
        "line" => match TopBoundary::hoist_at_rest(s.system()) {
            line @ TopBoundary::Line(_) => line,
            _ => {
                return Err(PyValueError::new_err(
                    "top=\"line\": the hoist is a prescribed force, so there is no drilling line; use \"free\" or \"fixed\"",
                ))
            }
        },
        other => {
            return Err(PyValueError::new_err(format!(
                "top: \"fixed\", \"line\" or \"free\", got \"{other}\""
            )))
        }
    };
    let mass = if lumped {
        MassModel::Lumped
    } else {
        MassModel::Consistent
    };
    let s = s.clone();
    let modes = py
        .detach(move || {
            tripsim::distributed::modes_tridiagonal(s.system(), mesh, mass, boundary, count)
        })
        .map_err(lib_err)?;
    serde_to_py(py, &modes)
}

/// The cases of a sweep, as `tripsim sweep` makes them: `vary` is a list of
/// `key.path=start:stop:count`, `key.path=a,b,c` or (with `samples`) `key.path=lo:hi`.
/// Each case is `{"case": index, "overrides": ["key.path=value", ...]}`, in table order.
#[pyfunction]
#[pyo3(signature = (vary, samples = None, seed = 0))]
fn sweep_cases<'py>(
    py: Python<'py>,
    vary: Vec<String>,
    samples: Option<usize>,
    seed: u64,
) -> PyResult<Bound<'py, PyList>> {
    use tripsim::sweep::{Plan, Sampling, Vary};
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
/// (`<key>_si`), the summary outputs, and `error` (empty when the case ran). The GIL is
/// released while it runs. A case estimated past the bounds is refused with ValueError as
/// by `run` (`allow_long` as there).
#[pyfunction]
#[pyo3(signature = (scenario, case, allow_long = false))]
fn run_case<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    case: &Bound<'py, PyDict>,
    allow_long: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let index: usize = case
        .get_item("case")?
        .ok_or_else(|| PyValueError::new_err("case: missing \"case\""))?
        .extract()?;
    let overrides: Vec<String> = case
        .get_item("overrides")?
        .ok_or_else(|| PyValueError::new_err("case: missing \"overrides\""))?
        .extract()?;
    let c = tripsim::sweep::Case::from_overrides(index, &overrides).map_err(lib_err)?;
    let (text, fixed) = (scenario.text.clone(), scenario.overrides.clone());
    // A case that is not valid is the row's error; one that is, is bounded as a run.
    if let Ok(work) = tripsim::sweep::case_scenario(&text, &fixed, &c)
        .map_err(drop)
        .and_then(|s| tripsim::workload::run(&s).map_err(drop))
    {
        bounded(&work, allow_long)?;
    }
    let result = py.detach(move || tripsim::sweep::run_case(&text, &fixed, &c));
    let row = PyDict::new(py);
    for column in tripsim::sweep::table(std::slice::from_ref(&result)) {
        match &column.cells[0] {
            tripsim::sweep::Cell::Number(v) if column.name == "case" => {
                row.set_item(&column.name, *v as i64)?
            }
            tripsim::sweep::Cell::Number(v) => row.set_item(&column.name, *v)?,
            tripsim::sweep::Cell::Text(t) => row.set_item(&column.name, t)?,
        }
    }
    Ok(row)
}

/// The SI unit of each trace column (as in trace.csv's header and trace.parquet's schema).
#[pyfunction]
fn trace_units<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for c in TRACE_COLUMNS {
        d.set_item(c.name, c.unit)?;
    }
    Ok(d)
}

#[pymodule]
fn _tripsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PyRun>()?;
    m.add_class::<PySimulator>()?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add_function(wrap_pyfunction!(_scenario_from_parts, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(swab, m)?)?;
    m.add_function(wrap_pyfunction!(envelope, m)?)?;
    m.add_function(wrap_pyfunction!(modes, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_cases, m)?)?;
    m.add_function(wrap_pyfunction!(run_case, m)?)?;
    m.add_function(wrap_pyfunction!(trace_units, m)?)?;
    Ok(())
}

/// The engine behind a [`PySimulator`]: the scenario's model, resumable.
enum Engine {
    TwoMass {
        sim: Box<tripsim::sim::two_mass::TwoMassSimulator>,
        last: Option<tripsim::sim::Instant>,
    },
    Distributed(Box<tripsim::sim::Simulator>),
}

/// Keeps the latest instant a two-mass advance resolved.
struct LastInstant<'a>(&'a mut Option<tripsim::sim::Instant>);

impl tripsim::sim::Recorder<tripsim::sim::two_mass::TwoMassSimulator> for LastInstant<'_> {
    fn record(&mut self, _: &tripsim::sim::two_mass::TwoMassSimulator, i: &tripsim::sim::Instant) {
        if self.0.as_ref().is_none_or(|l| i.t_s >= l.t_s) {
            *self.0 = Some(*i);
        }
    }
}

/// A resumable simulation of a scenario, for co-simulation: advance it to a time, read
/// its state, change the hoist command, advance again (a controller written in Python).
///
/// The model is the scenario's (`[model]`): the paper's two-mass model (event-driven
/// integration) or the distributed string (explicit, at its time step). It starts from
/// the static state at rest, under the scenario's `[hoist]` command. Times in s, lengths
/// in m, forces in N, pressures in Pa, all from the static state, up positive.
///
/// It may be used from any thread (one call at a time: a call while another thread's
/// `advance` runs raises RuntimeError). `advance` runs in chunks of about
/// [`CHUNK_WALL_S`] with the GIL released, and checks for Ctrl-C between them.
#[pyclass(module = "tripsim", name = "Simulator")]
struct PySimulator {
    /// Behind a mutex only so that the class is `Sync` (the simulators are `Send`); the
    /// Python object's own borrow flag keeps calls one at a time.
    engine: std::sync::Mutex<Engine>,
    /// The estimate of the scenario's whole run and its duration: the cost of advancing
    /// per simulated second ([`tripsim::workload::advance`]).
    run_work: tripsim::workload::Workload,
    duration_s: f64,
}

/// Estimated wall time of one chunk of `Simulator.advance`, s: short enough that Ctrl-C
/// answers at once, long enough that the checks between chunks cost nothing.
const CHUNK_WALL_S: f64 = 0.05;

#[pymethods]
impl PySimulator {
    #[new]
    fn new(py: Python<'_>, scenario: &PyScenario) -> PyResult<Self> {
        use tripsim::scenario::ModelKind;
        let s = scenario.run_scenario(py)?;
        let engine = match &s.model {
            ModelKind::TwoMass => {
                let model = s.two_mass();
                let sim = tripsim::sim::two_mass::TwoMassSimulator::new(
                    model,
                    &s.solver,
                    tripsim::simulation::RunOptions::default(),
                )
                .map_err(lib_err)?;
                Engine::TwoMass {
                    sim: Box::new(sim),
                    last: None,
                }
            }
            ModelKind::Distributed {
                mesh,
                mass,
                time_step_s,
            } => {
                let settings = tripsim::distributed_dynamics::DistributedSettings {
                    mesh: *mesh,
                    mass_model: *mass,
                    time_step_s: *time_step_s,
                };
                let (sim, _) =
                    tripsim::sim::run::simulator(s.system(), &settings, s.solver.output_interval_s)
                        .map_err(lib_err)?;
                Engine::Distributed(Box::new(sim))
            }
        };
        let run_work = tripsim::workload::run(&s).map_err(lib_err)?;
        Ok(Self {
            engine: std::sync::Mutex::new(engine),
            run_work,
            duration_s: s.solver.duration_s,
        })
    }

    /// Advance to `until_s` (s), forward only: a time before the time reached, or one that
    /// is not finite, raises ValueError. Work estimated past the command line's time bound
    /// (10 min) is refused with ValueError unless `allow_long=True`. Ctrl-C stops it with
    /// KeyboardInterrupt at the time reached so far (from there it can be advanced again).
    #[pyo3(signature = (until_s, allow_long = false))]
    fn advance(&mut self, py: Python<'_>, until_s: f64, allow_long: bool) -> PyResult<()> {
        if !until_s.is_finite() {
            return Err(PyValueError::new_err(format!(
                "until_s: must be a finite time in s, got {until_s}"
            )));
        }
        let now = self.time_s();
        // The distributed string resolves whole steps: the time reached may be up to half
        // a step past the time asked for.
        let slack = match &*self.engine_ref() {
            Engine::TwoMass { .. } => 0.0,
            Engine::Distributed(sim) => 0.5 * sim.time_step_s() * (1.0 + 1e-9),
        };
        if until_s + slack < now {
            return Err(PyValueError::new_err(format!(
                "until_s: {until_s} s is before the time reached, {now} s; a simulation only goes forward (make a new Simulator to start again)"
            )));
        }
        let work = tripsim::workload::advance(&self.run_work, self.duration_s, now, until_s);
        bounded(&work, allow_long)?;
        // Simulated seconds per chunk, from the run's cost per simulated second.
        let per_s = self.run_work.seconds / self.duration_s;
        let chunk_s = if per_s > 0.0 {
            CHUNK_WALL_S / per_s
        } else {
            f64::INFINITY
        };
        let mut t = now;
        while t < until_s {
            let next = if t + chunk_s < until_s {
                t + chunk_s
            } else {
                until_s
            };
            let engine = self.engine_mut();
            py.detach(move || match engine {
                Engine::TwoMass { sim, last } => sim
                    .advance(next, &mut LastInstant(last))
                    .map_err(tripsim::error::Error::from),
                Engine::Distributed(sim) => sim
                    .advance(next, &mut ())
                    .map_err(tripsim::error::Error::from),
            })
            .map_err(lib_err)?;
            py.check_signals()?;
            t = next;
        }
        Ok(())
    }

    /// Time reached, s.
    #[getter]
    fn time_s(&self) -> f64 {
        match &*self.engine_ref() {
            Engine::TwoMass { sim, .. } => sim.time_s(),
            Engine::Distributed(sim) => sim.time_s(),
        }
    }

    /// The state at the time reached: `t_s`, `hook_load_N`, `x_m`, `y_m` (platform and
    /// bit displacement), `vx_m_s`, `vy_m_s`, `ax_m_s2`, `ay_m_s2`, `tension_top_N`,
    /// `tension_bottom_N`, `swab_pressure_Pa`, `inertial_pressure_Pa`,
    /// `bottom_hole_pressure_Pa`, `emw_kg_m3`, `top_stuck`, `bha_stuck`, `gel_broken`,
    /// `block_command_m`; for the distributed string also `displacements_m` and
    /// `velocities_m_s` of every node (numpy arrays, top to bit). None before the first
    /// advance of a two-mass model.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let engine = self.engine_ref();
        let i = match &*engine {
            Engine::TwoMass { last, .. } => match last {
                Some(i) => *i,
                None => return Ok(None),
            },
            Engine::Distributed(sim) => *sim.last_instant(),
        };
        let d = PyDict::new(py);
        for (k, v) in [
            ("t_s", i.t_s),
            ("hook_load_N", i.hook_load_n),
            ("x_m", i.x_m),
            ("y_m", i.y_m),
            ("vx_m_s", i.vx_m_s),
            ("vy_m_s", i.vy_m_s),
            ("ax_m_s2", i.ax_m_s2),
            ("ay_m_s2", i.ay_m_s2),
            ("tension_top_N", i.tension_top_n),
            ("tension_bottom_N", i.tension_bottom_n),
            ("swab_pressure_Pa", i.friction_pressure_pa),
            ("inertial_pressure_Pa", i.inertial_pressure_pa),
            ("bottom_hole_pressure_Pa", i.bottom_hole_pressure_pa),
            ("emw_kg_m3", i.equivalent_mud_weight_kg_m3),
            ("block_command_m", i.command_m),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("top_stuck", i.top_stuck)?;
        d.set_item("bha_stuck", i.bit_stuck)?;
        d.set_item("gel_broken", i.bit_gel_broken)?;
        if let Engine::Distributed(sim) = &*engine {
            d.set_item(
                "displacements_m",
                sim.displacements_m().to_vec().into_pyarray(py),
            )?;
            d.set_item(
                "velocities_m_s",
                sim.velocities_m_s().to_vec().into_pyarray(py),
            )?;
        }
        Ok(Some(d))
    }

    /// From the time reached on, a prescribed hook force `force_N` (N, or a text with a
    /// unit), held: the drilling line no longer acts.
    fn set_hook_force(&mut self, force_n: &Bound<'_, PyAny>) -> PyResult<()> {
        let f = quantity("force_N", force_n, Dimension::Force)?;
        let t = self.time_s();
        let hoist =
            tripsim::hoisting::Hoist::Force(tripsim::hoisting::ForceTable { rows: vec![(t, f)] });
        self.set_hoist(hoist)
    }

    /// From the time reached on, a new block-speed command through the drilling line:
    /// ramp up over `ramp_up` to `speed` (positive pulls out of the hole), cruise, ramp
    /// down over `ramp_down`, having moved the block `travel` (numbers in SI or texts
    /// with units). The drum keeps the line it has reeled in; the block command must be
    /// at rest (the previous command finished), since a new command starts from zero
    /// speed.
    #[pyo3(signature = (speed, travel, ramp_up = None, ramp_down = None))]
    fn set_block_speed(
        &mut self,
        speed: &Bound<'_, PyAny>,
        travel: &Bound<'_, PyAny>,
        ramp_up: Option<&Bound<'_, PyAny>>,
        ramp_down: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let v = quantity("speed", speed, Dimension::Speed)?;
        let travel_m = quantity("travel", travel, Dimension::Length)?;
        let ramp = |name: &str, q: Option<&Bound<'_, PyAny>>| match q {
            Some(q) => quantity(name, q, Dimension::Time),
            None => Ok(4.0),
        };
        let (up, down) = (ramp("ramp_up", ramp_up)?, ramp("ramp_down", ramp_down)?);
        if !(v.is_finite() && v != 0.0 && travel_m > 0.0 && up >= 0.0 && down >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "speed must be non-zero and travel positive, got speed {v} m/s, travel {travel_m} m"
            )));
        }
        let t = self.time_s();
        let current = match &*self.engine_ref() {
            Engine::TwoMass { sim, .. } => sim.model().hoist.clone(),
            Engine::Distributed(sim) => sim.model().hoist.clone(),
        };
        let drive =
            match &current {
                tripsim::hoisting::Hoist::Line { drive, profile } => {
                    let (xd, vd, _) = profile.command(t);
                    if vd != 0.0 {
                        return Err(PyValueError::new_err(format!(
                            "the block is still moving under its command ({vd} m/s at {t} s): \
                         advance until the command has stopped"
                        )));
                    }
                    // The line reeled in so far stays on the drum: the new command counts
                    // from zero on the shortened unstretched line.
                    let mut d = drive.clone();
                    d.unstretched0_m -= d.lines as f64 * xd;
                    d
                }
                tripsim::hoisting::Hoist::Force(_) => return Err(PyValueError::new_err(
                    "the hoist is a prescribed force: a block-speed command needs the drilling \
                     line of a scenario whose [hoist] mode is \"block_speed\"",
                )),
            };
        let profile = tripsim::hoisting::SpeedProfile::new(t, v, up, down, travel_m);
        self.set_hoist(tripsim::hoisting::Hoist::Line { drive, profile })
    }
}

impl PySimulator {
    /// The engine, for a call that changes it (the borrow flag makes it exclusive).
    fn engine_mut(&mut self) -> &mut Engine {
        self.engine
            .get_mut()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// The engine, for a call that reads it.
    fn engine_ref(&self) -> std::sync::MutexGuard<'_, Engine> {
        self.engine
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn set_hoist(&mut self, hoist: tripsim::hoisting::Hoist) -> PyResult<()> {
        match self.engine_mut() {
            Engine::TwoMass { sim, last } => sim
                .set_hoist(hoist, &mut LastInstant(last))
                .map_err(lib_err),
            Engine::Distributed(sim) => {
                sim.set_hoist(hoist);
                Ok(())
            }
        }
    }
}
