//! Values between Python and the library: JSON and serialisable values as Python
//! objects, a quantity argument (a number in SI or a text with a unit) as SI.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList};
use tripsim::units::{parse_quantity, Dimension};

/// A JSON value as Python objects (objects become dicts, integers ints, null None), every
/// key spelt as in the command line's files ([`tripsim::units::output_key`]).
pub(crate) fn to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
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
                d.set_item(tripsim::units::output_key(k), to_py(py, v)?)?;
            }
            d.into_any()
        }
    })
}

pub(crate) fn serde_to_py<'py, T: serde::Serialize>(
    py: Python<'py>,
    v: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let value = serde_json::to_value(v).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    to_py(py, &value)
}

/// A quantity argument: a number in SI, or a text with a unit ("90 ft/min").
pub(crate) fn quantity(name: &str, value: &Bound<'_, PyAny>, dim: Dimension) -> PyResult<f64> {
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

/// A trace (a dict of columns) as a pandas DataFrame with its units in
/// `df.attrs["units"]`. Needs pandas.
pub(crate) fn trace_frame<'py>(
    py: Python<'py>,
    trace: &Py<PyDict>,
    units: &Py<PyDict>,
) -> PyResult<Bound<'py, PyAny>> {
    let df = py
        .import("pandas")?
        .call_method1("DataFrame", (trace.bind(py),))?;
    df.getattr("attrs")?
        .set_item("units", units.bind(py).copy()?)?;
    Ok(df)
}

/// A table of the library's columns (stands.csv, sweep.csv) as a pandas DataFrame: text
/// columns as strings, the `integer` column (`"stand"`, `"case"`) as integers, the rest as
/// floats (an absent value NaN), the units in `df.attrs["units"]`. Needs pandas.
pub(crate) fn table_frame<'py>(
    py: Python<'py>,
    table: &[tripsim::study::sweep::Column],
    integer: &str,
) -> PyResult<Bound<'py, PyAny>> {
    use numpy::IntoPyArray;
    use tripsim::study::sweep::Cell;
    let columns = PyDict::new(py);
    let units = PyDict::new(py);
    for column in table {
        let numbers = || -> Vec<f64> {
            column
                .cells
                .iter()
                .map(|c| match c {
                    Cell::Number(v) => *v,
                    Cell::Text(_) => f64::NAN,
                })
                .collect()
        };
        if column.name == integer {
            let k: Vec<i64> = numbers().into_iter().map(|v| v as i64).collect();
            columns.set_item(&column.name, k.into_pyarray(py))?;
        } else if matches!(column.cells.first(), Some(Cell::Text(_))) {
            let texts: Vec<String> = column
                .cells
                .iter()
                .map(|c| match c {
                    Cell::Text(t) => t.clone(),
                    Cell::Number(v) => v.to_string(),
                })
                .collect();
            columns.set_item(&column.name, texts)?;
        } else {
            columns.set_item(&column.name, numbers().into_pyarray(py))?;
        }
        units.set_item(&column.name, &column.unit)?;
    }
    let frame = py.import("pandas")?.call_method1("DataFrame", (columns,))?;
    frame.getattr("attrs")?.set_item("units", units)?;
    Ok(frame)
}
