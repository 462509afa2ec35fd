//! `tripsim`: the command-line layer over the tripsim library. It reads a scenario, calls
//! the library and writes the results; no physics lives here.

mod output;
mod plot;
mod report;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use tripsim::scenario::Scenario;

/// The built-in default case: the paper's 4500 m pull.
const DEFAULT_SCENARIO: &str = include_str!("../../../examples/paper-4500m.toml");
const DEFAULT_NAME: &str = "examples/paper-4500m.toml (built in)";

#[derive(Parser)]
#[command(
    name = "tripsim",
    version,
    about = "Axial dynamics of a topdrive and drill string while tripping",
    long_about = "Simulates the topdrive (platform), drill string and BHA while the string is \
                  tripped out of or into a well: hook load, stick-slip of the BHA, gel breaking, \
                  swab and surge pressure."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a scenario and print the model it becomes, in SI.
    Check {
        #[command(flatten)]
        input: Input,
        /// Print the validated scenario and derived quantities as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Run a scenario and write trace.csv, summary.json and the plots.
    Run {
        #[command(flatten)]
        input: Input,
        /// Output directory (replaced as a whole when the run succeeds).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
}

#[derive(Args)]
struct Input {
    /// Scenario file (TOML); the built-in paper case when omitted.
    scenario: Option<PathBuf>,
    /// Override a scenario value, e.g. --set mud.density="11 ppg" (repeatable).
    #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
    set: Vec<String>,
}

impl Input {
    /// Read, override and validate: bad input stops here, before any simulation.
    fn load(&self) -> Result<(Scenario, String)> {
        let (text, name) = match &self.scenario {
            Some(p) => (
                std::fs::read_to_string(p)
                    .with_context(|| format!("cannot read scenario {}", p.display()))?,
                p.display().to_string(),
            ),
            None => (DEFAULT_SCENARIO.to_string(), DEFAULT_NAME.to_string()),
        };
        let scenario = Scenario::from_toml_str_with_overrides(&text, &self.set)
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
        Ok((scenario, name))
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check { input, json } => check(&input, json),
        Command::Run { input, out } => run(&input, &out),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn check(input: &Input, json: bool) -> Result<()> {
    let (scenario, name) = input.load()?;
    let model = tripsim::two_mass::TwoMass::new(&scenario);
    let derived = model.report(&scenario);
    if json {
        let doc =
            output::unit_keys(serde_json::json!({ "scenario": scenario, "derived": derived }));
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!("scenario {name}: valid");
        println!("validated scenario, SI units (key suffixes name the unit)");
        let si = toml::to_string_pretty(&scenario).context("cannot print the scenario")?;
        for line in si.lines() {
            if line.is_empty() {
                println!();
            } else {
                println!("  {line}");
            }
        }
        print!("{}", report::model_table(&scenario, &derived));
    }
    Ok(())
}

fn run(input: &Input, out: &std::path::Path) -> Result<()> {
    let (scenario, name) = input.load()?;
    output::check_target(out)?;
    let started = std::time::Instant::now();
    let bar = report::Progress::new(started);
    let sim = tripsim::simulation::simulate(&scenario, &mut |f| bar.update(f))
        .map_err(|e| anyhow::anyhow!("simulation of {name} failed: {e}"))?;
    bar.finish();
    let elapsed = started.elapsed();
    let model = tripsim::two_mass::TwoMass::new(&scenario);
    let derived = model.report(&scenario);
    output::write_run(out, &scenario, &derived, &sim)?;
    print!(
        "{}",
        report::summary_table(&name, &sim.summary, elapsed, scenario.solver.duration_s)
    );
    println!(
        "wrote {}/ (trace.csv, summary.json, displacement, velocity, acceleration, tension .png/.svg)",
        out.display()
    );
    Ok(())
}
