//! `tripsim run`: one run of a scenario, and its folder (trace, summary.json, the figures;
//! for a distributed run the string's force map as well).

use super::bounded;
use super::input::Input;
use crate::figures::chart::{write_figure, Figure};
use crate::figures::{heatmap, pressure_map, run_figures};
use crate::terminal::{progress, run_table};
use crate::write::annulus_files;
use crate::write::csv::{number, push_number, write_trace};
use crate::write::folder::{self, write_dir_atomically, Target};
use crate::write::json::write_summary;
use crate::write::parquet::{self, Format};
use anyhow::{Context, Result};
use std::path::Path;
use tripsim::scenario::Scenario;
use tripsim::sim::two_mass_run::Simulation;
use tripsim::string::two_mass::ModelReport;
use tripsim::study::run::Run;

pub(crate) fn run(
    input: &Input,
    out: Option<&std::path::Path>,
    format: Format,
    allow_long: bool,
) -> Result<()> {
    let (scenario, name) = input.load()?;
    let work = tripsim::study::workload::run(&scenario)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    bounded(work, allow_long)?;
    let out = &folder::Target::new(&input.out_folder(out, "out"), input.scenario.as_deref())?;
    let started = std::time::Instant::now();
    let bar = progress::Progress::new(started);
    let derived = scenario.two_mass().report(scenario.system());
    let (trace_files, force_files) = match format {
        Format::Csv => ("trace.csv", "string_force.csv"),
        Format::Parquet => ("trace.parquet", "string_force.parquet"),
        Format::Both => (
            "trace.csv, trace.parquet",
            "string_force.csv, string_force.parquet",
        ),
    };
    let window = if run_figures::draws_window_figure(&scenario) {
        ", window_margin"
    } else {
        ""
    };
    let files = format!(
        "{trace_files}, summary.json, displacement, velocity, acceleration, tension, hook_load, pressure{window} .png/.svg"
    );
    let run = tripsim::study::run::run_with_progress(&scenario, &mut |f| bar.update(f))
        .map_err(|e| anyhow::anyhow!("simulation of {name} failed: {e}"))?;
    bar.finish();
    let elapsed = started.elapsed();
    match &run {
        tripsim::study::run::Run::TwoMass(sim) => {
            let written = write_run(out, format, &scenario, &derived, &run, &name)?;
            out!(
                "{}",
                run_table::summary_table(&name, &sim.summary, elapsed, scenario.solver.duration_s)
            );
            super::wrote(out, &files, written, false)?;
        }
        tripsim::study::run::Run::Distributed(d) => {
            let written = write_run(out, format, &scenario, &derived, &run, &name)?;
            out!(
                "{}",
                run_table::summary_table(
                    &name,
                    &d.summary.run,
                    elapsed,
                    scenario.solver.duration_s
                )
            );
            out!("{}", run_table::distributed_table(&d.summary));
            let annulus = match (&d.annulus, format) {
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
                    "{files}, {force_files}, force_map.png, force_envelope .png/.svg{annulus}"
                ),
                written,
                false,
            )?;
        }
    }
    Ok(())
}

/// A run's directory in the chosen format: CSV as [`write_run_into`] writes it, Parquet for the
/// trace (and the force map) instead of or beside the CSV files. The summary and the
/// figures are the same in every format.
fn write_run(
    out: &Target,
    format: Format,
    scenario: &Scenario,
    derived: &ModelReport,
    run: &Run,
    name: &str,
) -> Result<folder::Written> {
    write_dir_atomically(out, |dir| {
        match run {
            Run::TwoMass(sim) => write_run_into(dir, scenario, derived, sim)?,
            Run::Distributed(d) => write_distributed_run_into(dir, scenario, derived, d)?,
        }
        crate::write::report::write_run_report(dir, name, scenario, run)?;
        if format == Format::Csv {
            return Ok(());
        }
        if format == Format::Parquet {
            for table in ["trace.csv", "string_force.csv", "annulus_pressure.csv"] {
                let path = dir.join(table);
                if path.exists() {
                    std::fs::remove_file(&path)
                        .with_context(|| format!("cannot remove {}", path.display()))?;
                }
            }
        }
        parquet::write_trace(&dir.join("trace.parquet"), run.trace())?;
        if let Some(map) = run.force_map() {
            parquet::write_force_map(&dir.join("string_force.parquet"), &map)?;
        }
        if let Run::Distributed(d) = run {
            if let Some(map) = &d.annulus {
                parquet::write_table(
                    &dir.join("annulus_pressure.parquet"),
                    &annulus_files::run_columns(map),
                )?;
            }
        }
        Ok(())
    })
}

/// A two-mass run's files (trace.csv, summary.json, figures) into `dir`, a folder being
/// filled by [`write_dir_atomically`].
fn write_run_into(
    dir: &Path,
    scenario: &Scenario,
    model: &ModelReport,
    sim: &Simulation,
) -> Result<()> {
    write_run_files(dir, scenario, model, sim, None)
}

/// The files of a run, into `dir`; `extra` adds entries to summary.json.
fn write_run_files(
    dir: &Path,
    scenario: &Scenario,
    model: &ModelReport,
    sim: &Simulation,
    extra: Option<(&str, serde_json::Value)>,
) -> Result<()> {
    write_trace(&dir.join("trace.csv"), sim)?;
    write_summary(&dir.join("summary.json"), scenario, model, sim, extra)?;
    run_figures::write_figures(dir, sim)?;
    run_figures::write_pressure_figure(dir, scenario, sim)?;
    run_figures::write_window_figure(dir, scenario, sim)
}

/// A distributed run: the two-mass files for the top and bottom nodes, plus
/// string_force.csv (element forces over time), force_map.png (the dynamic force over
/// depth and time) and force_envelope.png/.svg (the least and largest force by depth).
fn write_distributed_run_into(
    dir: &Path,
    scenario: &Scenario,
    model: &ModelReport,
    run: &tripsim::sim::results::DistributedRun,
) -> Result<()> {
    let sim = Simulation {
        trace: run.trace.clone(),
        summary: run.summary.run.clone(),
    };
    let extra = serde_json::to_value(tripsim::study::run::DistributedDetails::of(&run.summary))?;
    {
        write_run_files(dir, scenario, model, &sim, Some(("distributed", extra)))?;
        if let Some(map) = &run.annulus {
            annulus_files::write_run_csv(&dir.join("annulus_pressure.csv"), map)?;
            pressure_map::write_run_map(dir, map)?;
        }
        // Element forces: one row per sampled time, one column per element midpoint.
        let path = dir.join("string_force.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        // `force_at_<depth>m_N`, in field units `force_at_<depth>ft_klbf`.
        let (depth_unit, length) = match crate::shown::key("x_m") {
            (k, f) if k.ends_with("_ft") => ("ft", f),
            (_, f) => ("m", f),
        };
        let (force_key, force) = crate::shown::key("x_N");
        let force_suffix = force_key.trim_start_matches("x_").to_string();
        let mut header = vec!["t_s".to_string()];
        header.extend(run.element_depths_m.iter().map(|z| {
            format!(
                "force_at_{}{depth_unit}_{force_suffix}",
                number(*z / length)
            )
        }));
        w.write_record(&header)?;
        w.flush()?;
        // The body by hand through one reused line buffer: millions of numbers, none of
        // which needs CSV quoting, and one allocation per number was a third of the run.
        let mut out = std::io::BufWriter::new(w.into_inner().map_err(|e| e.into_error())?);
        let mut line = String::new();
        for (t, row) in run.force_times_s.iter().zip(&run.element_force_n) {
            line.clear();
            push_number(&mut line, *t);
            for f in row {
                line.push(',');
                push_number(&mut line, *f / force);
            }
            line.push('\n');
            std::io::Write::write_all(&mut out, line.as_bytes())
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        std::io::Write::flush(&mut out)
            .with_context(|| format!("cannot write {}", path.display()))?;
        let dynamic_kn: Vec<Vec<f64>> = run
            .element_force_n
            .iter()
            .map(|row| {
                row.iter()
                    .zip(&run.element_static_force_n)
                    .map(|(f, f0)| (f - f0) / 1e3)
                    .collect()
            })
            .collect();
        heatmap::write_depth_time_map(
            dir,
            &heatmap::DepthTimeMap {
                file_stem: "force_map",
                title: "Dynamic axial force along the string (force - static)",
                value_label: "dynamic axial force [kN]",
                times_s: &run.force_times_s,
                depths_m: &run.element_depths_m,
                values: &dynamic_kn,
            },
        )?;
        let kn = |v: &[f64]| v.iter().map(|f| f / 1e3).collect::<Vec<f64>>();
        let (max_kn, min_kn) = (kn(&run.force_max_n), kn(&run.force_min_n));
        let st = &scenario.string;
        let capacity = st.yield_strength_pa.map(|y| {
            let cap = tripsim::well::geometry::pipe_body_tensile_capacity_n(
                y,
                st.pipe_outer_diameter_m,
                st.pipe_inner_diameter_m,
            );
            (
                cap / 1e3,
                format!(
                    "drill-pipe body tensile capacity ({:.0} kN, new pipe)",
                    cap / 1e3
                ),
            )
        });
        write_figure(
            dir,
            &Figure {
                file_stem: "force_envelope",
                title: "Axial force envelope along the string over the run",
                y_label: "axial force [kN] (tension positive)",
                x_label: "depth [m]",
                x: &run.element_depths_m,
                top: &max_kn,
                bottom: &min_kn,
                top_label: "largest force",
                bottom_label: "least force",
                marker: None,
                level: capacity.as_ref().map(|(v, label)| (*v, label.as_str())),
            },
        )
    }
}
