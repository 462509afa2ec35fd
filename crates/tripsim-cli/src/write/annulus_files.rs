//! annulus_pressure.csv and .parquet: the transient mud model's annulus pressure over
//! depth and time. A run's has one row per output row (`t_s`, then the pressure of each
//! annulus cell, `pressure_at_<depth>m_Pa`, its centre's measured depth); a trip's has two
//! rows per stand, the least and the largest pressure of each cell over the stand, tracked
//! at every step (`stand`, `envelope` = min or max, the stand's `start_s` and `end_s`).

use super::csv::{number, push_number};
use anyhow::{Context, Result};
use std::path::Path;
use tripsim::sim::annulus_map::{AnnulusPressureMap, TripAnnulusEnvelope};
use tripsim::study::sweep::{Cell, Column};

/// The name of the column of the cell at `depth_m` ([`tripsim::units::output_key`]):
/// `pressure_at_<depth>m_Pa`, in field units `pressure_at_<depth>ft_psi` (as
/// string_force.csv's `force_at_<depth>ft_klbf`), and the SI value of one unit of it.
pub(crate) fn cell_column(depth_m: f64) -> (String, f64) {
    let (depth_unit, length) = match crate::shown::key("x_m") {
        (k, f) if k.ends_with("_ft") => ("ft", f),
        (_, f) => ("m", f),
    };
    let (pressure_key, pressure) = crate::shown::key("x_Pa");
    let suffix = pressure_key.trim_start_matches("x_");
    (
        tripsim::units::output_key(&format!(
            "pressure_at_{}{depth_unit}_{}",
            number(depth_m / length),
            suffix.to_lowercase()
        )),
        pressure,
    )
}

fn depth_columns(depths_m: &[f64], value: impl Fn(usize) -> Vec<Cell>) -> Vec<Column> {
    depths_m
        .iter()
        .enumerate()
        .map(|(i, z)| {
            let (name, factor) = cell_column(*z);
            Column {
                name,
                unit: if factor == 1.0 { "Pa" } else { "psi" }.into(),
                cells: value(i)
                    .into_iter()
                    .map(|c| match c {
                        Cell::Number(v) => Cell::Number(v / factor),
                        t => t,
                    })
                    .collect(),
            }
        })
        .collect()
}

/// A run's table: `t_s` and a column per cell.
pub(crate) fn run_columns(map: &AnnulusPressureMap) -> Vec<Column> {
    let mut out = vec![Column {
        name: "t_s".into(),
        unit: "s".into(),
        cells: map.times_s.iter().map(|&t| Cell::Number(t)).collect(),
    }];
    out.extend(depth_columns(&map.depths_m, |i| {
        map.pressure_pa
            .iter()
            .map(|row| Cell::Number(row[i]))
            .collect()
    }));
    out
}

/// A trip's table: per stand its min row then its max row.
pub(crate) fn trip_columns(env: &TripAnnulusEnvelope) -> Vec<Column> {
    let rows = || env.stands.iter().flat_map(|s| [(s, false), (s, true)]);
    let num = |f: &dyn Fn(&tripsim::sim::annulus_map::StandEnvelope, bool) -> f64| {
        rows().map(|(s, hi)| Cell::Number(f(s, hi))).collect()
    };
    let mut out = vec![
        Column {
            name: "stand".into(),
            unit: String::new(),
            cells: num(&|s, _| f64::from(s.stand)),
        },
        Column {
            name: "envelope".into(),
            unit: String::new(),
            cells: rows()
                .map(|(_, hi)| Cell::Text(if hi { "max" } else { "min" }.into()))
                .collect(),
        },
        Column {
            name: "start_s".into(),
            unit: "s".into(),
            cells: num(&|s, _| s.start_s),
        },
        Column {
            name: "end_s".into(),
            unit: "s".into(),
            cells: num(&|s, _| s.end_s),
        },
    ];
    out.extend(depth_columns(&env.depths_m, |i| {
        rows()
            .map(|(s, hi)| Cell::Number(if hi { s.max_pa[i] } else { s.min_pa[i] }))
            .collect()
    }));
    out
}

/// annulus_pressure.csv of a run: written by hand through one line buffer (rows x cells
/// numbers, none needing quoting).
pub(crate) fn write_run_csv(path: &Path, map: &AnnulusPressureMap) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut out = std::io::BufWriter::new(file);
    let mut line = String::from("t_s");
    let mut factor = 1.0;
    for z in &map.depths_m {
        line.push(',');
        let (name, f) = cell_column(*z);
        line.push_str(&name);
        factor = f;
    }
    line.push('\n');
    let io = |e| anyhow::anyhow!("cannot write {}: {e}", path.display());
    std::io::Write::write_all(&mut out, line.as_bytes()).map_err(io)?;
    for (t, row) in map.times_s.iter().zip(&map.pressure_pa) {
        line.clear();
        push_number(&mut line, *t);
        for p in row {
            line.push(',');
            push_number(&mut line, *p / factor);
        }
        line.push('\n');
        std::io::Write::write_all(&mut out, line.as_bytes()).map_err(io)?;
    }
    std::io::Write::flush(&mut out).map_err(io)
}

/// annulus_pressure.csv of a trip.
pub(crate) fn write_trip_csv(path: &Path, env: &TripAnnulusEnvelope) -> Result<()> {
    super::csv::write_csv(path, &trip_columns(env))
}
