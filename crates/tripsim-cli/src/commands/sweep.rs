//! `tripsim sweep`: the cases of a parameter sweep run in parallel, written as sweep.csv,
//! sweep.parquet and a tornado figure of each varied input's effect. Each case is a
//! single-stand pull (`run`) or, for a scenario with `[trip]` (or `--command trip`), the
//! whole trip. The cases, the table and the effects come from the library
//! ([`tripsim::study::sweep`]); this file does the I/O.

use super::input::Input;
use crate::figures::tornado::{write_tornado, TORNADO_OUTPUTS, TRIP_TORNADO_OUTPUTS};
use crate::terminal::sweep_table::effects_table;
use crate::write::csv::write_csv;
use crate::write::folder::write_dir_atomically;
use anyhow::Result;
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;
use tripsim::study::sweep::trips::Command;
use tripsim::study::sweep::{self, Case, CaseResult, Effect, Plan, Sampling, Vary};
use tripsim::study::workload::Workload;

/// What each case of a sweep runs (`--command`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SweepCommand {
    /// The scenario's single-stand pull (`tripsim run`).
    Run,
    /// The scenario's whole trip, stand by stand (`tripsim trip`).
    Trip,
}

/// Cases validated and estimated at a time before a sweep starts.
const ESTIMATE_BLOCK: usize = 256;

pub struct SweepSpec<'a> {
    pub vary: &'a [String],
    pub samples: Option<usize>,
    pub seed: u64,
    /// The command asked for; without it, `trip` for a scenario with `[trip]`, else `run`.
    pub command: Option<SweepCommand>,
}

/// The plan of a sweep from its flags.
pub fn plan(spec: &SweepSpec) -> Result<Plan> {
    let varies = spec
        .vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()?;
    let sampling = match spec.samples {
        Some(samples) => Sampling::LatinHypercube {
            samples,
            seed: spec.seed,
        },
        None => Sampling::Grid,
    };
    let plan = Plan { varies, sampling };
    // The number of cases is checked here, before any case is made.
    plan.case_count()?;
    Ok(plan)
}

pub fn sweep(input: &Input, spec: &SweepSpec, out: Option<&Path>, allow_long: bool) -> Result<()> {
    let plan = plan(spec)?;
    let (base, name) = input.load()?;
    let asked = spec.command.map(|c| match c {
        SweepCommand::Run => Command::Run,
        SweepCommand::Trip => Command::Trip,
    });
    let command = Command::choose(&base, asked)?;
    // A varied key the command does not read is refused before any case is made.
    command.check_keys(&plan, base.trip.is_some())?;
    let text = inline_survey(&input.text()?, &base)?;
    let cases = plan.cases()?;
    let threads = rayon::current_num_threads();
    // Every case is validated before any runs: a bad value stops the sweep here. A run's
    // work is the base case's times the cases; a trip's grows with its stands and speed,
    // so each case's trip is estimated (in blocks: once the first cases alone are past the
    // time bound, the rest need not be estimated to refuse the sweep).
    let check = |case: &Case| -> Result<Option<Workload>, String> {
        let s = sweep::case_scenario(&text, &input.set, case)
            .map_err(|e| describe(case, &e.to_string()))?;
        match command {
            Command::Run => Ok(None),
            Command::Trip => command
                .workload(&s)
                .map(Some)
                .map_err(|e| describe(case, &e.to_string())),
        }
    };
    let mut each: Vec<Workload> = Vec::new();
    for block in cases.chunks(ESTIMATE_BLOCK) {
        let part = block
            .par_iter()
            .map(check)
            .collect::<Result<Vec<_>, String>>()
            .map_err(|e| anyhow::anyhow!("invalid case of {name}: {e}"))?;
        each.extend(part.into_iter().flatten());
        if command == Command::Trip
            && !allow_long
            && tripsim::study::workload::sweep_is_past_time(&each, threads)
        {
            break;
        }
    }
    let work = match command {
        Command::Run => {
            let one = tripsim::study::workload::run(&base)
                .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
            tripsim::study::workload::sweep(&one, cases.len(), threads)
        }
        Command::Trip => tripsim::study::workload::sweep_of(&each, cases.len(), "trips", threads),
    };
    super::bounded(work, allow_long)?;
    let out = &crate::write::folder::Target::new(
        &input.out_folder(out, "out-sweep"),
        input.scenario.as_deref(),
    )?;

    let started = Instant::now();
    let bar = crate::terminal::progress::Counter::new(
        cases.len(),
        "sweep: case",
        "sweep [{bar:40}] {pos}/{len} cases ({elapsed}, {eta} left)",
    );
    // Each worker keeps only its case's inputs and summary; rayon's indexed collect keeps
    // the case order.
    let results: Vec<CaseResult> = cases
        .par_iter()
        .map(|case| {
            let r = command.run_case(&text, &input.set, case);
            bar.inc();
            r
        })
        .collect();
    bar.finish();
    let elapsed = started.elapsed();

    let table = sweep::table(&results);
    let outputs: &[_] = match command {
        Command::Run => &TORNADO_OUTPUTS,
        Command::Trip => &TRIP_TORNADO_OUTPUTS,
    };
    let effects: Vec<Vec<Effect>> = outputs
        .iter()
        .map(|(field, ..)| sweep::sensitivity(&plan, &results, field))
        .collect();
    let written = write_dir_atomically(out, |dir| {
        write_csv(&dir.join("sweep.csv"), &table)?;
        crate::write::parquet::write_table(&dir.join("sweep.parquet"), &table)?;
        write_tornado(dir, outputs, &effects)
    })?;

    let failed: Vec<&CaseResult> = results.iter().filter(|r| r.outcome.is_err()).collect();
    let what = match command {
        Command::Run => "cases (single-stand pulls)",
        Command::Trip => "cases (whole trips)",
    };
    outln!(
        "sweep of {name}: {} {what} in {:.2} s ({:.2} ms per case, {} threads)",
        results.len(),
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e3 / results.len().max(1) as f64,
        threads
    );
    out!("{}", effects_table(outputs, &effects));
    super::wrote(
        out,
        "sweep.csv, sweep.parquet, tornado.png, tornado.svg",
        written,
        false,
    )?;
    if let Some(first) = failed.first() {
        anyhow::bail!(
            "{} of {} cases failed (their rows have an error and no outputs); first: {}",
            failed.len(),
            results.len(),
            describe(&first.case, first.outcome.as_ref().err().map_or("", |e| e))
        );
    }
    Ok(())
}

/// The scenario's text with a survey file (`well.survey = "survey.csv"`, read beside the
/// scenario) written in as `[[well.survey]]` rows in SI (the cases are built from the
/// text, with no folder to read the file from); the text itself without one.
fn inline_survey(text: &str, base: &tripsim::scenario::Scenario) -> Result<String> {
    let Some(survey) = &base.well.survey else {
        return Ok(text.to_string());
    };
    let mut doc: toml::Table = toml::from_str(text)?;
    let Some(toml::Value::Table(well)) = doc.get_mut("well") else {
        return Ok(text.to_string());
    };
    if !matches!(well.get("survey"), Some(toml::Value::String(_))) {
        return Ok(text.to_string());
    }
    let rows = survey
        .stations
        .iter()
        .map(|st| {
            let mut row = toml::Table::new();
            row.insert("md".into(), format!("{:e} m", st.md_m).into());
            row.insert(
                "inclination".into(),
                format!("{:e} rad", st.inclination_rad).into(),
            );
            row.insert("azimuth".into(), format!("{:e} rad", st.azimuth_rad).into());
            toml::Value::Table(row)
        })
        .collect();
    well.insert("survey".into(), toml::Value::Array(rows));
    Ok(toml::to_string(&doc)?)
}

fn describe(case: &Case, reason: &str) -> String {
    format!(
        "case {} ({}): {reason}",
        case.index,
        case.overrides().join(" ")
    )
}
