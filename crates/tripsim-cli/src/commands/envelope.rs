//! `tripsim envelope`: the highest pulling and running speed at each bit depth, and its
//! folder (envelope.csv and the figure).

use super::bounded;
use super::input::{quantity, Input};
use crate::figures::chart::{write_figure, Figure};
use crate::terminal::envelope_table;
use crate::write::csv::number;
use crate::write::folder::{self, write_dir_atomically, Target};
use crate::write::json;
use anyhow::{Context, Result};

pub(crate) fn envelope(
    input: &Input,
    step: &str,
    out: Option<&std::path::Path>,
    json: bool,
    allow_long: bool,
) -> Result<()> {
    let step_m = quantity("--step", step, tripsim::units::Dimension::Length)?;
    let (file, name) = input.load_file()?;
    bounded(
        tripsim::study::workload::envelope(file.wellbore(), step_m),
        allow_long,
    )?;
    let out = &folder::Target::new(
        &input.out_folder(out, "out-envelope"),
        input.scenario.as_deref(),
    )?;
    let env = tripsim::mud::envelope::envelope(file.wellbore(), step_m)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    let written = write_envelope(out, &env)?;
    if json {
        let doc = json::unit_keys(serde_json::to_value(&env)?);
        outln!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        out!("{}", envelope_table::envelope_table(&name, &env));
    }
    super::wrote(
        out,
        "envelope.csv, envelope.png, envelope.svg",
        written,
        json,
    )
}

/// envelope.csv, envelope.png and envelope.svg of a trip-speed envelope.
fn write_envelope(out: &Target, env: &tripsim::mud::envelope::Envelope) -> Result<folder::Written> {
    write_dir_atomically(out, |dir| {
        let path = dir.join("envelope.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        let (names, f) = crate::write::csv::header(&[
            "bit_depth_m",
            "tvd_m",
            "swab_allowance_Pa",
            "surge_allowance_Pa",
            "max_pull_speed_m_s",
            "pull_limit",
            "max_run_speed_m_s",
            "run_limit",
            "pull_critical_depth_m",
            "run_critical_depth_m",
        ]);
        w.write_record(&names)?;
        let limit = |l: tripsim::mud::envelope::Limit| crate::terminal::text::serde_name(&l);
        for r in &env.rows {
            w.write_record([
                number(r.bit_depth_m / f[0]),
                number(r.true_vertical_depth_m / f[1]),
                number(r.swab_allowance_pa / f[2]),
                number(r.surge_allowance_pa / f[3]),
                number(r.max_pull_speed_m_s / f[4]),
                limit(r.pull_limit),
                number(r.max_run_speed_m_s / f[6]),
                limit(r.run_limit),
                number(r.pull_critical_depth_m / f[8]),
                number(r.run_critical_depth_m / f[9]),
            ])?;
        }
        w.flush()?;
        let depth: Vec<f64> = env.rows.iter().map(|r| r.bit_depth_m).collect();
        let pull: Vec<f64> = env.rows.iter().map(|r| r.max_pull_speed_m_s).collect();
        let run: Vec<f64> = env.rows.iter().map(|r| r.max_run_speed_m_s).collect();
        write_figure(
            dir,
            &Figure {
                file_stem: "envelope",
                title: "Highest steady trip speed inside the pore-fracture window",
                y_label: "pipe speed [m/s]",
                x_label: "bit depth [m]",
                x: &depth,
                top: &pull,
                bottom: &run,
                top_label: "pulling out (swab vs pore pressure + margin)",
                bottom_label: "running in (surge vs fracture pressure - margin)",
                marker: None,
                level: None,
            },
        )
    })
}
