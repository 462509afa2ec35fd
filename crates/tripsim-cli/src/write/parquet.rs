//! Parquet files: the trace, the finite-element string's force map and the sweep table,
//! with each column's SI unit in its field metadata (`unit`, and `description` where the
//! library gives one). The Arrow schema is stored in the file, so pyarrow and pandas read
//! the metadata back; polars and DuckDB read the columns as they are.

use anyhow::{Context, Result};

use arrow_array::{ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray};

use arrow_schema::{DataType, Field, Schema};

use parquet::arrow::ArrowWriter;

use parquet::basic::Compression;

use parquet::file::properties::WriterProperties;

use std::collections::HashMap;

use std::path::Path;

use std::sync::Arc;

use tripsim::study::run::{trace_columns, ColumnValues, ForceMap};

use tripsim::sim::results::Trace;

use tripsim::study::sweep::{Cell, Column};

/// Which files `run` writes for the trace and the force map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Csv,
    Parquet,
    Both,
}

fn field(name: &str, data_type: DataType, unit: &str, description: &str) -> Field {
    let mut meta = HashMap::new();
    if !unit.is_empty() {
        meta.insert("unit".to_string(), unit.to_string());
    }
    if !description.is_empty() {
        meta.insert("description".to_string(), description.to_string());
    }
    Field::new(name, data_type, false).with_metadata(meta)
}

/// Write one record batch as a Parquet file (Snappy-compressed columns).
fn write_batch(path: &Path, fields: Vec<Field>, arrays: Vec<ArrayRef>) -> Result<()> {
    let schema = Arc::new(Schema::new(fields));
    let batch = RecordBatch::try_new(schema.clone(), arrays)
        .with_context(|| format!("cannot assemble {}", path.display()))?;
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    let props = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_created_by(format!("tripsim {}", env!("CARGO_PKG_VERSION")))
        .build();
    let mut w = ArrowWriter::try_new(file, schema, Some(props))
        .with_context(|| format!("cannot write {}", path.display()))?;
    w.write(&batch)
        .with_context(|| format!("cannot write {}", path.display()))?;
    w.close()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// trace.parquet: the columns of trace.csv, flags as booleans.
pub fn write_trace(path: &Path, trace: &Trace) -> Result<()> {
    let mut fields = Vec::new();
    let mut arrays: Vec<ArrayRef> = Vec::new();
    for (info, values) in trace_columns(trace) {
        match values {
            ColumnValues::Number(v) => {
                // In the chosen unit system, as trace.csv.
                let shown = crate::shown::columns(vec![Column {
                    name: info.name.to_string(),
                    unit: info.unit.to_string(),
                    cells: Vec::new(),
                }]);
                let (name, factor) = crate::shown::key(info.name);
                fields.push(field(
                    &name,
                    DataType::Float64,
                    &shown[0].unit,
                    info.description,
                ));
                arrays.push(Arc::new(Float64Array::from_iter_values(
                    v.iter().map(|x| x / factor),
                )));
            }
            ColumnValues::Flag(v) => {
                fields.push(field(info.name, DataType::Boolean, "", info.description));
                arrays.push(Arc::new(BooleanArray::from(v.to_vec())));
            }
        }
    }
    write_batch(path, fields, arrays)
}

/// string_force.parquet: the columns of string_force.csv (`t_s`, then the axial force at
/// each element midpoint, `F_<depth>m_N`, with `depth_m` and `static_force_N` in the
/// field's metadata).
pub fn write_force_map(path: &Path, map: &ForceMap) -> Result<()> {
    let mut fields = vec![field("t_s", DataType::Float64, "s", "time")];
    let mut arrays: Vec<ArrayRef> = vec![Arc::new(Float64Array::from(map.times_s.to_vec()))];
    // As string_force.csv: `force_at_<depth>m_N`, in field units `force_at_<depth>ft_klbf`.
    let (length_key, length) = crate::shown::key("x_m");
    let depth_unit = length_key.trim_start_matches("x_").to_string();
    let (force_key, force) = crate::shown::key("x_N");
    let force_unit = force_key.trim_start_matches("x_").to_string();
    for (e, depth) in map.element_depths_m.iter().enumerate() {
        let name = format!(
            "force_at_{}{depth_unit}_{force_unit}",
            super::csv::number(*depth / length)
        );
        let mut f = field(
            &name,
            DataType::Float64,
            &force_unit,
            "axial force at the element midpoint (static + elastic + damping), tension positive",
        );
        let mut meta = f.metadata().clone();
        meta.insert("depth_m".into(), super::csv::number(*depth));
        meta.insert(
            "static_force_N".into(),
            super::csv::number(map.static_force_n[e]),
        );
        f = f.with_metadata(meta);
        fields.push(f);
        arrays.push(Arc::new(Float64Array::from_iter_values(
            map.force_n.iter().map(|row| row[e] / force),
        )));
    }
    write_batch(path, fields, arrays)
}

/// A sweep table: numbers as float64 (NaN where a case has none), texts as strings; in
/// the chosen unit system, as the CSV tables.
pub fn write_table(path: &Path, columns: &[Column]) -> Result<()> {
    let columns = &crate::shown::columns(columns.to_vec());
    let mut fields = Vec::new();
    let mut arrays: Vec<ArrayRef> = Vec::new();
    for c in columns {
        match c.cells.first() {
            Some(Cell::Text(_)) => {
                fields.push(field(&c.name, DataType::Utf8, &c.unit, ""));
                arrays.push(Arc::new(StringArray::from_iter_values(c.cells.iter().map(
                    |cell| match cell {
                        Cell::Text(t) => t.clone(),
                        Cell::Number(v) => super::csv::number(*v),
                    },
                ))));
            }
            _ => {
                fields.push(field(&c.name, DataType::Float64, &c.unit, ""));
                arrays.push(Arc::new(Float64Array::from_iter_values(
                    c.cells.iter().map(|cell| match cell {
                        Cell::Number(v) => *v,
                        Cell::Text(_) => f64::NAN,
                    }),
                )));
            }
        }
    }
    write_batch(path, fields, arrays)
}
