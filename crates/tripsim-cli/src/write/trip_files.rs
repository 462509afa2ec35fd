//! A trip's files: stands.csv, trace.csv (and its Parquet columns) and summary.json.

use super::csv::number;
use super::json::unit_keys;
use anyhow::{Context, Result};
use std::path::Path;
use tripsim::study::sweep::{Cell, Column};
use tripsim::study::trip::table::{self, stand_columns, TraceValues, TRACE_COLUMNS};
use tripsim::study::trip::{TripRun, TripTrace};

/// stands.csv: the library's stands table ([`tripsim::study::trip::table::stand_columns`]),
/// an absent value empty.
pub(crate) fn write_stands(path: &Path, run: &TripRun) -> Result<()> {
    super::csv::write_csv(path, &stand_columns(run))
}

pub(crate) fn write_trace(path: &Path, tr: &TripTrace) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let names: Vec<&str> = TRACE_COLUMNS.iter().map(|c| c.name).collect();
    let (names, f) = super::csv::header(&names);
    w.write_record(&names)?;
    for i in 0..tr.len() {
        w.write_record([
            number(tr.t_s[i] / f[0]),
            tr.stand[i].to_string(),
            u8::from(tr.slips[i]).to_string(),
            number(tr.bit_depth_m[i] / f[3]),
            number(tr.hook_load_n[i] / f[4]),
            number(tr.weight_indicator_n[i] / f[5]),
            number(tr.fast_line_tension_n[i] / f[6]),
            number(tr.dead_line_tension_n[i] / f[7]),
            number(tr.derrick_load_n[i] / f[8]),
            number(tr.max_equivalent_derrick_load_n[i] / f[9]),
            number(tr.top_speed_m_s[i] / f[10]),
            number(tr.bit_speed_m_s[i] / f[11]),
            number(tr.pressure_change_pa[i] / f[12]),
            number(tr.bottom_hole_pressure_pa[i] / f[13]),
            number(tr.emw_kg_m3[i] / f[14]),
            number(tr.level_drop_m[i] / f[15]),
            blank_nan(tr.shoe_pressure_pa[i] / f[16]),
            blank_nan(tr.hole_bottom_pressure_pa[i] / f[17]),
            blank_nan(tr.flowline_flow_m3_s[i] / f[18]),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// A number, empty for NaN (a value the run does not have: the transient mud model's
/// columns without it).
fn blank_nan(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        number(v)
    }
}

/// The trip trace as Parquet columns, named as trace.csv's, with the SI unit of each in
/// the field metadata.
pub(crate) fn trace_columns(tr: &TripTrace) -> Vec<Column> {
    table::trace_columns(tr)
        .into_iter()
        .map(|(info, values)| Column {
            name: info.name.to_string(),
            unit: info.unit.to_string(),
            cells: match values {
                TraceValues::Number(v) => v.iter().map(|&x| Cell::Number(x)).collect(),
                TraceValues::Count(v) => v.iter().map(|&k| Cell::Number(f64::from(k))).collect(),
                TraceValues::Flag(v) => v
                    .iter()
                    .map(|&b| Cell::Number(f64::from(u8::from(b))))
                    .collect(),
            },
        })
        .collect()
}

pub(crate) fn write_summary(
    path: &Path,
    scenario: &tripsim::scenario::Scenario,
    run: &TripRun,
) -> Result<()> {
    let p = &run.plan;
    let doc = serde_json::json!({
        "summary": run.summary,
        "textbook": p.textbook,
        "hoisting_at_rest": p.hoisting_at_rest,
        "block_weight_n": p.block_weight_n,
        "buoyed_pipe_weight_n_m": p.buoyed_pipe_weight_n_m,
        "collar_excess_weight_n": p.collar_excess_weight_n,
        "scenario": scenario,
    });
    let text = serde_json::to_string_pretty(&unit_keys(doc))?;
    std::fs::write(path, text + "\n").with_context(|| format!("cannot write {}", path.display()))
}
