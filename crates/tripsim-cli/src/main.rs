//! `tripsim`: the command-line layer over the tripsim library. It reads a scenario, calls
//! the library and writes the results; no physics lives here.

// Results go through `out!`/`outln!` (module `stdout`), which return write errors.
#![deny(clippy::print_stdout, clippy::print_stderr)]

#[macro_use]
mod stdout;

mod heatmap;
mod outdir;
mod output;
mod parquet_out;
mod plot;
mod report;
mod sweep;
mod trip;
mod trip_plot;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use tripsim::scenario::{Scenario, ScenarioFile};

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
    /// Start work estimated past the time bound (10 min) or the output bound (2 GB) of
    /// `run`, `trip`, `sweep` and `envelope` instead of refusing it; the memory bound
    /// (4 GB) is never lifted.
    #[arg(long, global = true)]
    allow_long: bool,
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
    /// Steady surge or swab pressure of the string at one pipe speed, per annular section,
    /// against the pore-fracture window.
    Swab {
        #[command(flatten)]
        input: Input,
        /// Average pipe speed, a number in m/s or with a unit, e.g. "90 ft/min"; up
        /// positive: a negative speed ("-405 ft/min") runs in.
        #[arg(long, allow_hyphen_values = true)]
        speed: String,
        /// out: pulling out of the hole (swab); in: running in (surge). Default: the sign
        /// of --speed (positive out); with a negative --speed only `in` agrees.
        #[arg(long, value_enum)]
        direction: Option<Direction>,
        /// Peak pipe speed / average speed: the pressures are computed at the peak
        /// (textbooks take 1.5).
        #[arg(long, default_value_t = 1.0)]
        peak_factor: f64,
        /// Print the result as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Highest pulling and running speed at each bit depth inside the pore-fracture window.
    Envelope {
        #[command(flatten)]
        input: Input,
        /// Bit-depth step, a number in m or with a unit, e.g. "100 ft".
        #[arg(long, default_value = "30 m")]
        step: String,
        /// Output directory for envelope.csv, envelope.png and envelope.svg.
        #[arg(long, default_value = "out-envelope")]
        out: PathBuf,
        /// Print the envelope as JSON (the files are written as well).
        #[arg(long)]
        json: bool,
    },
    /// Axial natural frequencies and mode shapes of the finite-element string.
    Modes {
        #[command(flatten)]
        input: Input,
        /// Top of the string: fixed, held by the drilling line's stiffness, or free.
        #[arg(long, value_enum, default_value_t = Top::Line)]
        top: Top,
        /// Number of elements over the string (overrides the scenario's [model] mesh).
        #[arg(long, conflicts_with = "element_length")]
        elements: Option<usize>,
        /// Element length, a number in m or with a unit (overrides the scenario's [model]
        /// mesh; default: the scenario's, else "10 m").
        #[arg(long)]
        element_length: Option<String>,
        /// How many modes.
        #[arg(long, default_value_t = 10)]
        count: usize,
        /// Mass matrix (overrides the scenario's model.mass; default: the scenario's, else
        /// consistent).
        #[arg(long, value_enum, conflicts_with = "lumped")]
        mass: Option<MassFlag>,
        /// Lumped mass: the same as --mass lumped.
        #[arg(long)]
        lumped: bool,
        /// Output directory for modes.csv and the mode-shape figures.
        #[arg(long, default_value = "out-modes")]
        out: PathBuf,
        /// Print the frequencies and shapes as JSON (the files are written as well).
        #[arg(long)]
        json: bool,
    },
    /// A whole trip of the scenario's [trip] table, stand by stand: stands.csv, trace.csv,
    /// summary.json and the figures.
    Trip {
        #[command(flatten)]
        input: Input,
        /// Output directory (replaced as a whole when the trip succeeds).
        #[arg(long, default_value = "out-trip")]
        out: PathBuf,
        /// Trace as CSV, Parquet or both.
        #[arg(long, value_enum, default_value_t = parquet_out::Format::Csv)]
        format: parquet_out::Format,
    },
    /// Run a scenario and write trace.csv, summary.json and the plots.
    Run {
        #[command(flatten)]
        input: Input,
        /// Output folder: written whole when the run succeeds; an existing folder is
        /// replaced only when tripsim wrote it.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Trace (and force map) as CSV, Parquet or both.
        #[arg(long, value_enum, default_value_t = parquet_out::Format::Csv)]
        format: parquet_out::Format,
    },
    /// Run a set of cases over scenario key paths in parallel: sweep.csv, sweep.parquet and
    /// a tornado figure of each varied input's effect.
    Sweep {
        #[command(flatten)]
        input: Input,
        /// A varied key (repeatable): key.path=start:stop:count, key.path="a,b,c", or with
        /// --samples key.path=lo:hi. Bare numbers are in the key's SI unit.
        #[arg(long, value_name = "KEY.PATH=VALUES", required = true)]
        vary: Vec<String>,
        /// Latin-hypercube samples over the plain ranges (instead of the full grid).
        #[arg(long)]
        samples: Option<usize>,
        /// Seed of the Latin-hypercube samples.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Output directory (replaced as a whole when the sweep is written).
        #[arg(long, default_value = "out-sweep")]
        out: PathBuf,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Top {
    Fixed,
    Line,
    Free,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum MassFlag {
    Consistent,
    Lumped,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Direction {
    Out,
    In,
}

/// Parse a command-line quantity (`--speed`, `--step`): SI number or number with a unit.
fn quantity(flag: &str, text: &str, dim: tripsim::units::Dimension) -> Result<f64> {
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
struct Input {
    /// Scenario file (TOML); the built-in paper case when omitted.
    scenario: Option<PathBuf>,
    /// Override a scenario value, e.g. --set mud.density="11 ppg" (repeatable).
    #[arg(long = "set", value_name = "KEY.PATH=VALUE")]
    set: Vec<String>,
}

impl Input {
    /// The scenario's text as written (the built-in case when none is named).
    fn text(&self) -> Result<String> {
        match &self.scenario {
            Some(p) => std::fs::read_to_string(p)
                .with_context(|| format!("cannot read scenario {}", p.display())),
            None => Ok(DEFAULT_SCENARIO.to_string()),
        }
    }

    /// Read, override and validate a scenario with every table a run needs: bad input
    /// stops here, before any simulation.
    fn load(&self) -> Result<(Scenario, String)> {
        let (file, name) = self.load_file()?;
        let scenario = file
            .into_run()
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
        Ok((scenario, name))
    }

    /// Read, override and validate a scenario; the run tables may be absent.
    fn load_file(&self) -> Result<(ScenarioFile, String)> {
        let (text, name) = match &self.scenario {
            Some(p) => (
                std::fs::read_to_string(p)
                    .with_context(|| format!("cannot read scenario {}", p.display()))?,
                p.display().to_string(),
            ),
            None => (DEFAULT_SCENARIO.to_string(), DEFAULT_NAME.to_string()),
        };
        let scenario = ScenarioFile::from_toml_str_with_overrides(&text, &self.set)
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
        Ok((scenario, name))
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    outdir::install_signal_cleanup();
    let result = match cli.command {
        Command::Check { input, json } => check(&input, json),
        Command::Trip { input, out, format } => trip::trip(&input, &out, format, cli.allow_long),
        Command::Run { input, out, format } => run(&input, &out, format, cli.allow_long),
        Command::Sweep {
            input,
            vary,
            samples,
            seed,
            out,
        } => sweep::sweep(
            &input,
            &sweep::SweepSpec {
                vary: &vary,
                samples,
                seed,
            },
            &out,
            cli.allow_long,
        ),
        Command::Swab {
            input,
            speed,
            direction,
            peak_factor,
            json,
        } => swab(&input, &speed, direction, peak_factor, json),
        Command::Envelope {
            input,
            step,
            out,
            json,
        } => envelope(&input, &step, &out, json, cli.allow_long),
        Command::Modes {
            input,
            top,
            elements,
            element_length,
            count,
            mass,
            lumped,
            out,
            json,
        } => modes(
            &input,
            top,
            elements,
            element_length.as_deref(),
            count,
            if lumped { Some(MassFlag::Lumped) } else { mass },
            &out,
            json,
        ),
    };
    match result.and_then(|()| stdout::flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if stdout::is_closed_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            use std::io::Write;
            let _ = writeln!(std::io::stderr(), "error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn check(input: &Input, json: bool) -> Result<()> {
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
    let derived = run.as_ref().map(|sc| sc.two_mass().report(sc.system()));
    let gel = tripsim::trip_speeds::gel_breaking(file.wellbore());
    // A trip is planned (and its work estimated) as `trip` would: what it would refuse,
    // `check` refuses.
    let trip_plan = match run.as_ref().filter(|sc| sc.trip.is_some()) {
        Some(sc) => {
            let invalid =
                |e: &dyn std::fmt::Display| anyhow::anyhow!("invalid scenario {name}: {e}");
            let p = tripsim::trip::plan(sc).map_err(|e| invalid(&e))?;
            tripsim::trip::workload(sc).map_err(|e| invalid(&e))?;
            Some(p)
        }
        None => None,
    };
    if json {
        let doc = tripsim::check::document(&file)
            .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
        outln!("{}", serde_json::to_string_pretty(&output::unit_keys(doc))?);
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
        out!("{}", report::model_table(&file, derived.as_ref(), &gel));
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

/// Refuse work estimated past the bounds unless `--allow-long`, which lifts the time and
/// output bounds but never the memory bound (past it the process would abort allocating).
pub(crate) fn bounded(work: tripsim::workload::Workload, allow_long: bool) -> Result<()> {
    if let Some(why) = work.memory_excess() {
        anyhow::bail!("{why}; --allow-long lifts the time bound, never the memory bound");
    }
    match work.excess() {
        Some(why) if !allow_long => {
            anyhow::bail!("{why}; pass --allow-long to run it anyway")
        }
        _ => Ok(()),
    }
}

fn run(
    input: &Input,
    out: &std::path::Path,
    format: parquet_out::Format,
    allow_long: bool,
) -> Result<()> {
    let (scenario, name) = input.load()?;
    let work = tripsim::workload::run(&scenario)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    bounded(work, allow_long)?;
    let out = &output::Target::new(out, input.scenario.as_deref())?;
    let started = std::time::Instant::now();
    let bar = report::Progress::new(started);
    let derived = scenario.two_mass().report(scenario.system());
    let (trace_files, force_files) = match format {
        parquet_out::Format::Csv => ("trace.csv", "string_force.csv"),
        parquet_out::Format::Parquet => ("trace.parquet", "string_force.parquet"),
        parquet_out::Format::Both => (
            "trace.csv, trace.parquet",
            "string_force.csv, string_force.parquet",
        ),
    };
    let window = if output::draws_window_figure(&scenario) {
        ", window_margin"
    } else {
        ""
    };
    let files = format!(
        "{trace_files}, summary.json, displacement, velocity, acceleration, tension, pressure{window} .png/.svg"
    );
    let run = tripsim::run::run_with_progress(&scenario, &mut |f| bar.update(f))
        .map_err(|e| anyhow::anyhow!("simulation of {name} failed: {e}"))?;
    bar.finish();
    let elapsed = started.elapsed();
    match &run {
        tripsim::run::Run::TwoMass(sim) => {
            parquet_out::write_run(out, format, &scenario, &derived, &run)?;
            out!(
                "{}",
                report::summary_table(&name, &sim.summary, elapsed, scenario.solver.duration_s)
            );
            outln!("wrote {}/ ({files})", out.display());
        }
        tripsim::run::Run::Distributed(d) => {
            parquet_out::write_run(out, format, &scenario, &derived, &run)?;
            out!(
                "{}",
                report::summary_table(&name, &d.summary.run, elapsed, scenario.solver.duration_s)
            );
            out!("{}", report::distributed_table(&d.summary));
            outln!(
                "wrote {}/ ({files}, {force_files}, force_map.png, force_envelope .png/.svg)",
                out.display()
            );
        }
    }
    Ok(())
}

/// The signed pipe speed of `swab`: `--speed` as typed (up positive), with `--direction`
/// giving the direction explicitly; a direction that contradicts the sign is refused.
fn signed_speed(speed: &str, direction: Option<Direction>) -> Result<f64> {
    let v = match speed.trim().parse::<f64>() {
        Ok(v) => v,
        Err(_) => tripsim::units::parse_quantity(speed, tripsim::units::Dimension::Speed)
            .map_err(|e| anyhow::anyhow!("--speed: {e}"))?,
    };
    if !v.is_finite() {
        anyhow::bail!("--speed: must be a finite speed, got {speed}");
    }
    match direction {
        None => Ok(v),
        Some(Direction::In) => Ok(-v.abs()),
        Some(Direction::Out) if v < 0.0 => anyhow::bail!(
            "--speed {speed} is negative (running in) but --direction out says pulling out; \
             give a positive speed with --direction out, or drop --direction"
        ),
        Some(Direction::Out) => Ok(v),
    }
}

fn swab(
    input: &Input,
    speed: &str,
    direction: Option<Direction>,
    peak_factor: f64,
    json: bool,
) -> Result<()> {
    let signed = signed_speed(speed, direction)?;
    if !(peak_factor.is_finite() && peak_factor >= 1.0) {
        anyhow::bail!(
            "--peak-factor: peak / average pipe speed must be at least 1, got {peak_factor}"
        );
    }
    let (file, name) = input.load_file()?;
    let result = tripsim::trip_speeds::steady_swab(file.wellbore(), signed, peak_factor)
        .map_err(|e| anyhow::anyhow!("swab of {name}: {e}"))?;
    if json {
        let doc = output::unit_keys(serde_json::to_value(&result)?);
        outln!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        out!(
            "{}",
            report::swab_table(&name, &result, file.mud.flow_model)
        );
    }
    Ok(())
}

fn envelope(
    input: &Input,
    step: &str,
    out: &std::path::Path,
    json: bool,
    allow_long: bool,
) -> Result<()> {
    let step_m = quantity("--step", step, tripsim::units::Dimension::Length)?;
    let (file, name) = input.load_file()?;
    bounded(
        tripsim::workload::envelope(file.wellbore(), step_m),
        allow_long,
    )?;
    let out = &output::Target::new(out, input.scenario.as_deref())?;
    let env = tripsim::trip_speeds::envelope(file.wellbore(), step_m)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    output::write_envelope(out, &env)?;
    if json {
        let doc = output::unit_keys(serde_json::to_value(&env)?);
        outln!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        out!("{}", report::envelope_table(&name, &env));
        outln!(
            "wrote {}/ (envelope.csv, envelope.png, envelope.svg)",
            out.display()
        );
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn modes(
    input: &Input,
    top: Top,
    elements: Option<usize>,
    element_length: Option<&str>,
    count: usize,
    mass: Option<MassFlag>,
    out: &std::path::Path,
    json: bool,
) -> Result<()> {
    use tripsim::distributed::{MassModel, Mesh, TopBoundary};
    use tripsim::scenario::ModelKind;
    let flag_mesh = match (elements, element_length) {
        (Some(0), _) => anyhow::bail!("--elements: must be at least 1"),
        (Some(n), _) => Some(Mesh::Elements(n)),
        (None, Some(h)) => Some(Mesh::ElementLength(quantity(
            "--element-length",
            h,
            tripsim::units::Dimension::Length,
        )?)),
        (None, None) => None,
    };
    if count == 0 {
        anyhow::bail!("--count: must be at least 1");
    }
    let (scenario, name) = input.load()?;
    let out = &output::Target::new(out, input.scenario.as_deref())?;
    // Flags override the scenario's [model]; without either, 10 m consistent elements.
    let (scenario_mesh, scenario_mass) = match &scenario.model {
        ModelKind::Distributed { mesh, mass, .. } => (Some(*mesh), Some(*mass)),
        ModelKind::TwoMass => (None, None),
    };
    let (mesh, mesh_from) = match (flag_mesh, scenario_mesh) {
        (Some(m), _) => (m, "flag"),
        (None, Some(m)) => (m, "scenario [model]"),
        (None, None) => (Mesh::ElementLength(10.0), "default"),
    };
    let (mass, mass_from) = match (mass, scenario_mass) {
        (Some(MassFlag::Lumped), _) => (MassModel::Lumped, "flag"),
        (Some(MassFlag::Consistent), _) => (MassModel::Consistent, "flag"),
        (None, Some(m)) => (m, "scenario [model]"),
        (None, None) => (MassModel::Consistent, "default"),
    };
    let boundary = match top {
        Top::Fixed => TopBoundary::Fixed,
        Top::Free => TopBoundary::Free,
        Top::Line => match TopBoundary::hoist_at_rest(scenario.system()) {
            line @ TopBoundary::Line(_) => line,
            _ => anyhow::bail!("--top line: the hoist is a prescribed force, so there is no drilling line; use --top free or --top fixed"),
        },
    };
    // The tridiagonal solver: O(n) per mode, so any mesh the mesher accepts is solved
    // for the modes asked for.
    let modes =
        tripsim::distributed::modes_tridiagonal(scenario.system(), mesh, mass, boundary, count)
            .map_err(|e| anyhow::anyhow!("modes of {name}: {e}"))?;
    output::write_modes(out, &modes)?;
    if json {
        // Keys as the library names them: `frequencies_hz` ascending, `shapes`, `node_depths_m`.
        outln!("{}", serde_json::to_string_pretty(&modes)?);
    } else {
        out!(
            "{}",
            report::modes_table(
                &name,
                &modes,
                modes.node_depths_m.len() - 1,
                mesh_from,
                mass_from
            )
        );
        outln!(
            "wrote {}/ (modes.csv, mode shapes .png/.svg)",
            out.display()
        );
    }
    Ok(())
}
