//! `tripsim trip`: a whole trip, stand by stand, and its files (stands.csv, trace.csv,
//! summary.json and the figures).

use super::input::Input;
use crate::figures::trip_figures;
use crate::terminal::progress::Counter;
use crate::terminal::trip_table::table;
use crate::write::annulus_files;
use crate::write::folder::{write_dir_atomically, Target};
use crate::write::parquet::Format;
use crate::write::trip_files::{trace_columns, write_stands, write_summary, write_trace};
use anyhow::Result;
use std::path::Path;

/// Run the trip of a scenario and write its files.
pub fn trip(
    input: &Input,
    out: Option<&Path>,
    format: Format,
    stands: Option<&str>,
    allow_long: bool,
) -> Result<()> {
    let (scenario, name) = input.load()?;
    let Some(t) = &scenario.trip else {
        anyhow::bail!(
            "invalid scenario {name}: trip: missing: `tripsim trip` needs the [trip] table \
             (see examples/trip-out-4500m.toml)"
        );
    };
    let asked = stands
        .map(|text| parse_stands(text, t.stands))
        .transpose()?;
    let out = &Target::new(
        &input.out_folder(out, "out-trip"),
        input.scenario.as_deref(),
    )?;
    let work = tripsim::study::trip::workload(&scenario)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    super::bounded(work.as_workload(), allow_long)?;
    let started = std::time::Instant::now();
    let bar = Counter::new(
        t.stands,
        "tripping: stand",
        "tripping [{bar:40}] stand {pos}/{len} ({elapsed})",
    );
    let run = tripsim::study::trip::run(&scenario, &mut |done, _| bar.set(done))
        .map_err(|e| anyhow::anyhow!("trip of {name} failed: {e}"));
    bar.finish();
    let run = run?;
    let elapsed = started.elapsed();
    let zooms = match &asked {
        Some(list) => list
            .iter()
            .map(|&n| trip_figures::Zoom {
                stand: n,
                why: "asked".into(),
            })
            .collect(),
        None => trip_figures::default_zooms(&run),
    };
    let zoom_files: Vec<String> = zooms.iter().map(trip_figures::Zoom::stem).collect();
    let written = write_dir_atomically(out, |dir| {
        // stands.csv in every format (one row per stand, small); the Parquet tables beside.
        write_stands(&dir.join("stands.csv"), &run)?;
        if format != Format::Parquet {
            write_trace(&dir.join("trace.csv"), &run.trace)?;
            if let Some(env) = &run.annulus {
                annulus_files::write_trip_csv(&dir.join("annulus_pressure.csv"), env)?;
            }
        }
        if format != Format::Csv {
            crate::write::parquet::write_table(
                &dir.join("stands.parquet"),
                &tripsim::study::trip::table::stand_columns(&run),
            )?;
            crate::write::parquet::write_table(
                &dir.join("trace.parquet"),
                &trace_columns(&run.trace),
            )?;
            if let Some(env) = &run.annulus {
                crate::write::parquet::write_table(
                    &dir.join("annulus_pressure.parquet"),
                    &annulus_files::trip_columns(env),
                )?;
            }
        }
        if let Some(env) = &run.annulus {
            crate::figures::pressure_map::write_trip_map(dir, env)?;
        }
        write_summary(&dir.join("summary.json"), &scenario, &run)?;
        crate::write::report::write_trip_report(dir, &name, &scenario, &run)?;
        trip_figures::write_figures(dir, &scenario, &run, &zooms)
    })?;
    out!("{}", table(&name, &run, elapsed));
    let tables = match format {
        Format::Csv => "stands.csv, trace.csv",
        Format::Parquet => "stands.csv, stands.parquet, trace.parquet",
        Format::Both => "stands.csv, trace.csv, stands.parquet, trace.parquet",
    };
    let annulus = match (&run.annulus, format) {
        (None, _) => "",
        (Some(_), Format::Csv) => ", annulus_pressure.csv, pressure_map.png",
        (Some(_), Format::Parquet) => ", annulus_pressure.parquet, pressure_map.png",
        (Some(_), Format::Both) => {
            ", annulus_pressure.csv, annulus_pressure.parquet, pressure_map.png"
        }
    };
    super::wrote(
        out,
        &format!(
            "{tables}, summary.json, hook_load, trip_schedule, broomstick, emw, trip_speed, {} .png/.svg{annulus}",
            zoom_files.join(", ")
        ),
        written,
        false,
    )
}

/// `--stands 1-3,7`: stand numbers and ranges of them, each between 1 and the trip's
/// number of stands, in the order given without repeats; refused before any run.
pub(crate) fn parse_stands(text: &str, stands: usize) -> Result<Vec<usize>> {
    let bad = |why: String| anyhow::anyhow!("--stands {text}: {why}");
    let mut out: Vec<usize> = Vec::new();
    for part in text.split(',').map(str::trim) {
        let number = |s: &str| -> Result<usize> {
            s.trim().parse::<usize>().map_err(|_| {
                bad(format!(
                    "\"{part}\" is not a stand number or a range of them; write e.g. --stands 1-3,7"
                ))
            })
        };
        let (a, b) = match part.split_once('-') {
            Some((a, b)) => (number(a)?, number(b)?),
            None => (number(part)?, number(part)?),
        };
        if a == 0 || b == 0 {
            return Err(bad("stands are numbered from 1".to_string()));
        }
        if a > b {
            return Err(bad(format!("the range {part} runs backwards")));
        }
        if b > stands {
            return Err(bad(format!(
                "the trip has {stands} stands; stand {b} is past the last"
            )));
        }
        for n in a..=b {
            if !out.contains(&n) {
                out.push(n);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::parse_stands;

    #[test]
    fn stand_lists_and_ranges() {
        assert_eq!(parse_stands("1-3,7", 155).unwrap(), [1, 2, 3, 7]);
        assert_eq!(parse_stands("5, 2-3,3", 5).unwrap(), [5, 2, 3]);
        for (text, why) in [
            ("0-2", "numbered from 1"),
            ("3-1", "runs backwards"),
            ("156", "the trip has 155 stands"),
            ("a", "is not a stand number"),
            ("", "is not a stand number"),
        ] {
            let e = parse_stands(text, 155).unwrap_err().to_string();
            assert!(e.contains(why) && e.starts_with("--stands"), "{text}: {e}");
        }
    }
}
