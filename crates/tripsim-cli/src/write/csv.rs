//! CSV files: numbers in their shortest exact form, a run's trace.csv, the sweep table.

use anyhow::{Context, Result};
use std::path::Path;
use tripsim::sim::two_mass_run::Simulation;
use tripsim::study::sweep::{Cell, Column};

/// Shortest text that reads back to the same f64; exponent form for very small or very
/// large magnitudes (Rust's plain form would spell out every leading zero).
pub fn number(v: f64) -> String {
    let mut s = String::new();
    push_number(&mut s, v);
    s
}

/// [`number`] appended to `buf`, without allocating a string of its own.
pub fn push_number(buf: &mut String, v: f64) {
    use std::fmt::Write;
    let v = v + 0.0; // -0 -> 0
    let a = v.abs();
    // Writing into a String cannot fail.
    let _ = if a != 0.0 && !(1e-5..1e15).contains(&a) {
        write!(buf, "{v:e}")
    } else {
        write!(buf, "{v}")
    };
}

/// A table's header in the chosen unit system ([`crate::shown`]) and the SI value of one
/// unit of each column, to divide its numbers by.
pub(crate) fn header(names: &[&str]) -> (Vec<String>, Vec<f64>) {
    names.iter().map(|n| crate::shown::key(n)).unzip()
}

pub(crate) fn write_trace(path: &Path, sim: &Simulation) -> Result<()> {
    let tr = &sim.trace;
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let names: Vec<&str> = tripsim::study::run::TRACE_COLUMNS
        .iter()
        .map(|c| c.name)
        .collect();
    let (names, factors) = header(&names);
    w.write_record(&names)?;
    let flag = |b: bool| if b { "1" } else { "0" };
    for i in 0..tr.len() {
        let nums = [
            tr.t_s[i],
            tr.x_m[i],
            tr.y_m[i],
            tr.vx_m_s[i],
            tr.vy_m_s[i],
            tr.ax_m_s2[i],
            tr.ay_m_s2[i],
            tr.hook_load_n[i],
            tr.tension_top_n[i],
            tr.tension_bottom_n[i],
            tr.guide_friction_n[i],
            tr.bha_friction_n[i],
            tr.mud_force_n[i],
            tr.swab_pressure_pa[i],
            tr.inertial_pressure_pa[i],
            tr.bottom_hole_pressure_pa[i],
            tr.equivalent_mud_weight_kg_m3[i],
            tr.block_command_m[i],
        ];
        let mut rec: Vec<String> = nums
            .iter()
            .zip(&factors)
            .map(|(&v, f)| number(v / f))
            .collect();
        rec.push(flag(tr.top_stuck[i]).into());
        rec.push(flag(tr.bha_stuck[i]).into());
        rec.push(flag(tr.gel_broken[i]).into());
        // The transient mud model's columns: empty without it (NaN).
        for (v, f) in [
            tr.shoe_pressure_pa[i],
            tr.hole_bottom_pressure_pa[i],
            tr.flowline_flow_m3_s[i],
        ]
        .into_iter()
        .zip(&factors[nums.len() + 3..])
        {
            rec.push(if v.is_nan() {
                String::new()
            } else {
                number(v / f)
            });
        }
        w.write_record(&rec)?;
    }
    w.flush()?;
    Ok(())
}

/// sweep.csv and stands.csv: one row per case, numbers in their shortest exact form
/// (empty for NaN), in the chosen unit system.
pub(crate) fn write_csv(path: &Path, table: &[Column]) -> Result<()> {
    let table = &crate::shown::columns(table.to_vec());
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    w.write_record(table.iter().map(|c| c.name.as_str()))?;
    let rows = table.first().map_or(0, |c| c.cells.len());
    for i in 0..rows {
        w.write_record(table.iter().map(|c| match &c.cells[i] {
            Cell::Number(v) if v.is_nan() => String::new(),
            Cell::Number(v) => number(*v),
            Cell::Text(t) => t.clone(),
        }))?;
    }
    w.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_stay_short() {
        for v in [
            0.0,
            -0.0,
            1.5,
            -2.75e-8,
            1644663.525869586,
            3e20,
            f64::MIN_POSITIVE,
        ] {
            let t = number(v);
            assert_eq!(t.parse::<f64>().unwrap(), v, "{t}");
            assert!(t.len() < 26, "{t}");
        }
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(2.5e-8), "2.5e-8");
    }
}
