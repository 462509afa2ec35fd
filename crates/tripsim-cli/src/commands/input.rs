//! The scenario a command reads: the file named on the command line or the built-in
//! default case, with its `--set` overrides; the command line's quantities.

use anyhow::{Context, Result};
use clap::Args;
use std::path::{Path, PathBuf};
use tripsim::scenario::{Scenario, ScenarioFile};
use tripsim::units::UnitSystem;

/// The built-in default case: the paper's 4500 m pull.
const DEFAULT_SCENARIO: &str = include_str!("../../../../examples/paper-4500m.toml");
const DEFAULT_NAME: &str = "examples/paper-4500m.toml (built in)";

/// Parse a command-line quantity (`--speed`, `--step`): SI number or number with a unit.
pub(crate) fn quantity(flag: &str, text: &str, dim: tripsim::units::Dimension) -> Result<f64> {
    let v = match text.trim().parse::<f64>() {
        Ok(v) => v,
        Err(_) => {
            tripsim::units::parse_quantity(text, dim).map_err(|e| anyhow::anyhow!("{flag}: {e}"))?
        }
    };
    if !(v.is_finite() && v > 0.0) {
        anyhow::bail!("{flag}: must be a positive {}, got {text}", dim.name());
    }
    Ok(v)
}

#[derive(Args)]
pub(crate) struct Input {
    /// Scenario file (TOML); the built-in paper case when omitted.
    pub(crate) scenario: Option<PathBuf>,
    /// Override a scenario value, e.g. --set mud.density="11 ppg" (repeatable).
    #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
    pub(crate) set: Vec<String>,
    /// Units of the terminal tables, the CSV and Parquet tables and the figures: si, or
    /// field (klbf, ft, psi, ppg, ft/min, bbl) [default: the scenario's [output] units,
    /// else si]. summary.json and --json stay SI.
    #[arg(long, value_enum)]
    pub(crate) units: Option<Units>,
}

/// `--units`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Units {
    Si,
    Field,
}

impl Input {
    /// The output folder of a command: `--out` as given, else `<base>/<scenario>/`, named
    /// after the scenario file's stem (`out-trip/trip-out-4500m/`), `<base>/default/` for
    /// the built-in default case; so that runs of different scenarios keep their outputs.
    pub(crate) fn out_folder(&self, out: Option<&Path>, base: &str) -> PathBuf {
        if let Some(out) = out {
            return out.to_path_buf();
        }
        let stem = match &self.scenario {
            None => "default".to_string(),
            Some(p) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.is_empty() && !s.starts_with('.'))
                .unwrap_or_else(|| "scenario".to_string()),
        };
        Path::new(base).join(stem)
    }

    /// The scenario's text as written (the built-in case when none is named).
    pub(crate) fn text(&self) -> Result<String> {
        match &self.scenario {
            Some(p) => std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario {}", p.display())),
            None => Ok(DEFAULT_SCENARIO.to_string()),
        }
    }

    /// Read, override and validate a scenario with every table a run needs: bad input
    /// stops here, before any simulation.
    pub(crate) fn load(&self) -> Result<(Scenario, String)> {
        let (file, name, hints) = self.read()?;
        let scenario = file
            .into_run()
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}{}", hinted(&hints)))?;
        warn(&hints);
        Ok((scenario, name))
    }

    /// Read, override and validate a scenario; the run tables may be absent.
    pub(crate) fn load_file(&self) -> Result<(ScenarioFile, String)> {
        let (file, name, hints) = self.read()?;
        warn(&hints);
        Ok((file, name))
    }

    /// The validated scenario, its name, and the warnings of its implausible bare numbers
    /// (carried by the error when the scenario is invalid); chooses the output's unit
    /// system (`--units`, else `[output] units`, else SI).
    fn read(&self) -> Result<(ScenarioFile, String, Vec<String>)> {
        let (text, name) = match &self.scenario {
            Some(p) => (
                std::fs::read_to_string(p)
                    .with_context(|| format!("cannot read scenario {}", p.display()))?,
                p.display().to_string(),
            ),
            None => (DEFAULT_SCENARIO.to_string(), DEFAULT_NAME.to_string()),
        };
        // A file the scenario names (`well.survey = "survey.csv"`) is read from the
        // scenario's folder (the working folder for the built-in case).
        let folder = self
            .scenario
            .as_ref()
            .and_then(|p| p.parent().map(std::path::Path::to_path_buf))
            .unwrap_or_default();
        let read = |named: &str| {
            let path = folder.join(named);
            Some(std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display())))
        };
        let table = self.overridden(&text);
        let hints = self.implausible(table.as_ref());
        let scenario = ScenarioFile::from_toml_str_with_files(&text, &self.set, &read)
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}{}", hinted(&hints)))?;
        let from_file = table
            .and_then(|t| tripsim::scenario::raw::RawScenario::from_table(t).ok())
            .map(|raw| tripsim::scenario::output_units(&raw))
            .transpose()
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?
            .flatten();
        crate::shown::set(match self.units {
            Some(Units::Si) => UnitSystem::Si,
            Some(Units::Field) => UnitSystem::Field,
            None => from_file.unwrap_or_default(),
        });
        Ok((scenario, name, hints))
    }

    /// The scenario's TOML with the `--set` overrides applied (`None` when it does not
    /// parse: the validation says why).
    fn overridden(&self, text: &str) -> Option<toml::Table> {
        let mut table: toml::Table = text.parse().ok()?;
        for o in &self.set {
            tripsim::scenario::apply_override(&mut table, o).ok()?;
        }
        Some(table)
    }

    /// The warnings of the implausible bare numbers, with the `--set` spelling for a
    /// value set on the command line.
    fn implausible(&self, table: Option<&toml::Table>) -> Vec<String> {
        let Some(table) = table else {
            return Vec::new();
        };
        let set_keys: Vec<&str> = self
            .set
            .iter()
            .filter_map(|s| s.split_once('=').map(|(k, _)| k.trim()))
            .collect();
        tripsim::scenario::plausible::implausible_values(table)
            .iter()
            .map(|i| i.message(set_keys.contains(&i.key.as_str())))
            .collect()
    }
}

/// The warnings added to an error: "; mud.density = 11 kg/m3 is implausible; ...".
fn hinted(hints: &[String]) -> String {
    hints.iter().map(|h| format!("\n  note: {h}")).collect()
}

/// The warnings on standard error.
fn warn(hints: &[String]) {
    use std::io::Write;
    for h in hints {
        let _ = writeln!(std::io::stderr(), "warning: {h}");
    }
}
