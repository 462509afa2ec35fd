//! `tripsim check`: validate a scenario and print the model it becomes.

use super::input::Input;
use crate::terminal::check_table;
use crate::write::json;
use anyhow::{Context, Result};

pub(crate) fn check(input: &Input, json: bool) -> Result<()> {
    let (file, name) = input.load_file()?;
    // The two-mass model's derived quantities need the run tables; the string and mud
    // part does not.
    let run = match file.clone().into_run() {
        Ok(s) => Some(s),
        // A fixed step above the stable one is refused here as by `run`.
        Err(e) if e.key == "model.time_step" => {
            return Err(anyhow::anyhow!("invalid scenario {name}: {e}"))
        }
        Err(_) => None,
    };
    // The two-mass model's quantities are those of a straight hole: left out along a
    // survey (as in `check --json`).
    let derived = run
        .as_ref()
        .filter(|sc| sc.well.survey.is_none())
        .map(|sc| sc.two_mass().report(sc.system()));
    let gel = tripsim::mud::envelope::gel_breaking(file.wellbore());
    // A trip is planned (and its work estimated) as `trip` would: what it would refuse,
    // `check` refuses.
    let trip_plan = match run.as_ref().filter(|sc| sc.trip.is_some()) {
        Some(sc) => {
            let invalid =
                |e: &dyn std::fmt::Display| anyhow::anyhow!("invalid scenario {name}: {e}");
            let p = tripsim::study::trip::plan(sc).map_err(|e| invalid(&e))?;
            tripsim::study::trip::workload(sc).map_err(|e| invalid(&e))?;
            Some(p)
        }
        None => None,
    };
    if json {
        let doc = tripsim::study::check::document(&file)
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
        outln!("{}", serde_json::to_string_pretty(&json::unit_keys(doc))?);
    } else {
        outln!("scenario {name}: valid");
        let missing = file.missing_run_tables();
        if !missing.is_empty() {
            outln!(
                "tables {} not given: enough for swab, envelope and check; run and modes need them",
                missing
                    .iter()
                    .map(|t| format!("[{t}]"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        outln!("validated scenario, SI units (key suffixes name the unit)");
        let si = toml::to_string_pretty(&file).context("cannot print the scenario")?;
        for line in si.lines() {
            if line.is_empty() {
                outln!();
            } else {
                outln!("  {line}");
            }
        }
        out!(
            "{}",
            check_table::model_table(&file, derived.as_ref(), &gel)
        );
        if let Some(p) = &trip_plan {
            let fills: Vec<String> = p
                .stands
                .iter()
                .filter(|st| st.fill_volume_m3 > 0.0)
                .map(|st| st.number.to_string())
                .collect();
            let last = p.stands.last().map_or(p.trip.from_m, |st| st.bit_end_m);
            outln!(
                "trip plan: {} stands, bit {} m -> {} m at rest; hole filled after stands: {}",
                p.stands.len(),
                tripsim::units::format_number(p.trip.from_m),
                tripsim::units::format_number(last),
                if fills.is_empty() {
                    "none".to_string()
                } else {
                    fills.join(", ")
                }
            );
        }
    }
    Ok(())
}
