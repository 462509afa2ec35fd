//! `tripsim`: the command-line layer over the tripsim library. It reads a scenario, calls
//! the library and writes the results; no physics lives here.

// Results go through `out!`/`outln!` (module `terminal::stdout`), which return write errors.
#![deny(clippy::print_stdout, clippy::print_stderr)]

#[macro_use]
mod terminal;

mod commands;
mod figures;
mod shown;
mod write;

use clap::{Parser, Subcommand};
use commands::input::Input;
use commands::modes::{MassFlag, Top};
use commands::swab::Direction;
use std::path::PathBuf;
use std::process::ExitCode;
use write::parquet;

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
        /// Output directory for envelope.csv, envelope.png and envelope.svg [default:
        /// out-envelope/<scenario>/, out-envelope/default/ for the built-in case].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the envelope as JSON (the files are written as well).
        #[arg(long)]
        json: bool,
    },
    /// Static torque and drag along the well's path (soft string): pick-up, slack-off
    /// and rotating hook loads against bit depth for a set of friction factors, and the
    /// tension along the string: drag.csv, drag_tension.csv and the broomstick figure.
    Drag {
        #[command(flatten)]
        input: Input,
        /// Friction factors, each used in the casing and the open hole, e.g. 0.2,0.3
        /// (default: the scenario's friction.cased and friction.open_hole).
        #[arg(long, value_delimiter = ',')]
        friction: Option<Vec<f64>>,
        /// Pipe speed of the mud's steady drag, a number in m/s or with a unit, e.g.
        /// "90 ft/min" (default: none).
        #[arg(long)]
        speed: Option<String>,
        /// Bit-depth step, a number in m or with a unit.
        #[arg(long, default_value = "30 m")]
        step: String,
        /// Output directory for drag.csv, drag_tension.csv, broomstick.png and .svg
        /// [default: out-drag/<scenario>/, out-drag/default/ for the built-in case].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the result as JSON (the files are written as well).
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
        /// Output directory for modes.csv and the mode-shape figures [default:
        /// out-modes/<scenario>/, out-modes/default/ for the built-in case].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the frequencies and shapes as JSON (the files are written as well).
        #[arg(long)]
        json: bool,
    },
    /// A whole trip of the scenario's [trip] table, stand by stand: stands.csv, trace.csv,
    /// summary.json and the figures.
    Trip {
        #[command(flatten)]
        input: Input,
        /// Output directory, replaced as a whole when the trip succeeds [default:
        /// out-trip/<scenario>/, named after the scenario file's stem].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Trace as CSV, Parquet or both; Parquet (or both) also writes stands.parquet
        /// beside stands.csv.
        #[arg(long, value_enum, default_value_t = parquet::Format::Csv)]
        format: parquet::Format,
        /// Stands to zoom into (stand_<n>.png/.svg: hook load, block and bit speed,
        /// pressure at the bit), e.g. 1-3,7 [default: the first, the worst (least margin
        /// to the window's edge, else largest peak hook load) and the last].
        #[arg(long, value_name = "LIST")]
        stands: Option<String>,
    },
    /// Run a scenario and write trace.csv, summary.json and the plots.
    Run {
        #[command(flatten)]
        input: Input,
        /// Output folder: written whole when the run succeeds; an existing folder is
        /// replaced only when tripsim wrote it [default: out/<scenario>/, named after the
        /// scenario file's stem, out/default/ for the built-in case].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Trace (and force map) as CSV, Parquet or both.
        #[arg(long, value_enum, default_value_t = parquet::Format::Csv)]
        format: parquet::Format,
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
        /// What each case runs: `run` (the single-stand pull) or `trip` (the whole
        /// [trip], one row per trip) [default: trip for a scenario with [trip], else run].
        #[arg(long, value_enum)]
        command: Option<commands::sweep::SweepCommand>,
        /// Output directory, replaced as a whole when the sweep is written [default:
        /// out-sweep/<scenario>/, out-sweep/default/ for the built-in case].
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    write::folder::install_signal_cleanup();
    let result = match cli.command {
        Command::Check { input, json } => commands::check::check(&input, json),
        Command::Trip {
            input,
            out,
            format,
            stands,
        } => commands::trip::trip(
            &input,
            out.as_deref(),
            format,
            stands.as_deref(),
            cli.allow_long,
        ),
        Command::Run { input, out, format } => {
            commands::run::run(&input, out.as_deref(), format, cli.allow_long)
        }
        Command::Sweep {
            input,
            vary,
            samples,
            seed,
            command,
            out,
        } => commands::sweep::sweep(
            &input,
            &commands::sweep::SweepSpec {
                vary: &vary,
                samples,
                seed,
                command,
            },
            out.as_deref(),
            cli.allow_long,
        ),
        Command::Swab {
            input,
            speed,
            direction,
            peak_factor,
            json,
        } => commands::swab::swab(&input, &speed, direction, peak_factor, json),
        Command::Envelope {
            input,
            step,
            out,
            json,
        } => commands::envelope::envelope(&input, &step, out.as_deref(), json, cli.allow_long),
        Command::Drag {
            input,
            friction,
            speed,
            step,
            out,
            json,
        } => commands::drag::drag(
            &input,
            &commands::drag::DragArgs {
                friction,
                speed: speed.as_deref(),
                step: &step,
            },
            out.as_deref(),
            json,
        ),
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
        } => commands::modes::modes(
            &input,
            top,
            elements,
            element_length.as_deref(),
            count,
            if lumped { Some(MassFlag::Lumped) } else { mass },
            out.as_deref(),
            json,
        ),
    };
    match result.and_then(|()| terminal::stdout::flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if terminal::stdout::is_closed_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            use std::io::Write;
            let _ = writeln!(std::io::stderr(), "error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
