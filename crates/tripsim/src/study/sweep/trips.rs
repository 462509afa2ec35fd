//! Sweeps of trips: which command a sweep runs on each case (`run`, a single-stand pull,
//! or `trip`, the scenario's whole `[trip]` stand by stand), which varied keys that command
//! reads, a case's estimated work, and a trip's row of the sweep table.
//!
//! A scenario with a `[trip]` table sweeps the trip unless asked otherwise. A varied key
//! the command does not read would give a sweep of identical cases; it is refused before
//! any case runs:
//! - `run` reads every table but `[trip]` (the pull's command is `[hoist]`, its output
//!   `[solver]`);
//! - `trip` reads every table but `[hoist]` and `[solver]`: a trip sets its own
//!   block-speed command for each stand from `[trip]` (speed, ramps, take-up), its time
//!   step is its model's (`model.*`) and its trace interval `trip.output_interval`.

use super::{case_scenario, Case, CaseResult, Plan, SweepError};
use crate::scenario::Scenario;
use crate::study::trip::TripSummary;
use crate::study::workload::Workload;

/// Why a case's work cannot be estimated: the run's mesh, or what the trip's plan refuses.
#[derive(Debug, thiserror::Error)]
pub enum CaseWorkError {
    #[error(transparent)]
    Run(#[from] crate::string::mesh::DistributedError),
    #[error(transparent)]
    Trip(#[from] crate::study::trip::TripError),
}

/// What a sweep runs on each case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// `tripsim run`: the scenario's single-stand pull (`[hoist]`, `[solver]`).
    Run,
    /// `tripsim trip`: the scenario's whole trip, stand by stand (`[trip]`).
    Trip,
}

impl Command {
    /// The command's name as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            Command::Run => "run",
            Command::Trip => "trip",
        }
    }

    /// The command a sweep of `s` runs: the one asked for, or `trip` when the scenario has
    /// a `[trip]` table and `run` when it has none.
    ///
    /// # Errors
    ///
    /// `trip` asked for a scenario without `[trip]`.
    pub fn choose(s: &Scenario, asked: Option<Command>) -> Result<Command, SweepError> {
        match asked {
            Some(Command::Trip) if s.trip.is_none() => Err(SweepError::new(
                "--command",
                "trip: the scenario has no [trip] table to sweep (see examples/trip-out-4500m.toml)",
            )),
            Some(c) => Ok(c),
            None if s.trip.is_some() => Ok(Command::Trip),
            None => Ok(Command::Run),
        }
    }

    /// Refuse a varied key the command does not read (its cases would all be one case),
    /// with the reason; `has_trip`: whether the scenario has a `[trip]` table.
    ///
    /// # Errors
    ///
    /// The first varied key the command does not read.
    pub fn check_keys(self, plan: &Plan, has_trip: bool) -> Result<(), SweepError> {
        plan.varies
            .iter()
            .try_for_each(|v| self.check_key(&v.key, &v.spec, has_trip))
    }

    /// Refuse one key path (`spec`: the argument it came in, for the message) if the
    /// command does not read it, as [`Command::check_keys`].
    ///
    /// # Errors
    ///
    /// A key of a table the command does not read.
    pub fn check_key(self, key: &str, spec: &str, has_trip: bool) -> Result<(), SweepError> {
        let table = key.trim().split(['.', '[']).next().unwrap_or("");
        let reason = match (self, table) {
            (Command::Run, "trip") if !has_trip => {
                "the scenario has no [trip] table: the sweep runs single-stand pulls \
                 (`run`), which do not read [trip] keys"
            }
            (Command::Run, "trip") => {
                "a `run` sweep (a single-stand pull) does not read [trip] keys: sweep the \
                 trip (--command trip) or vary a key the pull reads"
            }
            (Command::Trip, "hoist") => {
                "a trip does not read [hoist] keys (it sets each stand's block-speed command \
                 from [trip]): vary trip.speed, trip.ramp_up, ... or sweep the single-stand \
                 pull (--command run)"
            }
            (Command::Trip, "solver") => {
                "a trip does not read [solver] keys (its time step is its model's, model.*; \
                 its trace interval trip.output_interval): or sweep the single-stand pull \
                 (--command run)"
            }
            _ => return Ok(()),
        };
        Err(SweepError::new(spec, reason))
    }

    /// The estimated work of one case of this command (validated beforehand).
    ///
    /// # Errors
    ///
    /// What the run's or the trip's estimate refuses (a mesh that cannot be built, a
    /// trace past the memory bound).
    pub fn workload(self, s: &Scenario) -> Result<Workload, CaseWorkError> {
        Ok(match self {
            Command::Run => crate::study::workload::run(s)?,
            Command::Trip => crate::study::trip::workload(s)?.as_workload(),
        })
    }

    /// Run one case (validated beforehand) with this command and keep only its row's
    /// values: the run's summary ([`super::summary_values`]) or the trip's ([`trip_values`]).
    pub fn run_case(self, base_toml: &str, fixed: &[String], case: &Case) -> CaseResult {
        match self {
            Command::Run => super::run_case(base_toml, fixed, case),
            Command::Trip => run_trip_case(base_toml, fixed, case),
        }
    }
}

/// A trip's row of the sweep table, from its summary: stands and bit depths; trip time
/// (and in motion, in slips); window violations (one per stand and edge crossed); the
/// least margin to pore + margin over the open hole with its stand and critical depth
/// (measured and vertical), and the largest excess over fracture - margin likewise (NaN
/// without that edge); the peak hook load, largest swab and surge at the bit, least and
/// largest EMW at the bit, each with its stand; peak fast-line tension and derrick load;
/// drilling-line work. The names are the stands table's for the same quantity
/// (`peak_hook_load_n`, `max_swab_pa`, `pore_critical_depth_m`), the summary's for the
/// trip's totals (`total_time_s`, `ton_miles`); a worst stand's number is `<value>_stand`.
pub fn trip_values(s: &TripSummary) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = Vec::with_capacity(32);
    let mut put = |name: &str, v: f64| out.push((name.to_string(), v));
    put("stands", s.stands as f64);
    put("bit_start_m", s.bit_start_m);
    put("bit_end_m", s.bit_end_m);
    put("total_time_s", s.total_time_s);
    put("time_in_motion_s", s.time_in_motion_s);
    put("time_in_slips_s", s.time_in_slips_s);
    put("violations", s.violations.len() as f64);
    let margin = |m: Option<crate::study::trip::run::WorstMargin>| match m {
        Some(m) => [m.value_pa, m.stand as f64, m.depth_m, m.tvd_m],
        None => [f64::NAN; 4],
    };
    for (name, m) in [
        ("min_pore_margin", s.min_pore_margin),
        ("max_fracture_excess", s.max_fracture_excess),
    ] {
        let edge = if name == "min_pore_margin" {
            "pore"
        } else {
            "fracture"
        };
        let [value, stand, depth, tvd] = margin(m);
        put(&format!("{name}_pa"), value);
        put(&format!("{name}_stand"), stand);
        put(&format!("{edge}_critical_depth_m"), depth);
        put(&format!("{edge}_critical_tvd_m"), tvd);
    }
    for (name, w) in [
        ("peak_hook_load_n", s.peak_hook_load),
        ("max_swab_pa", s.max_swab),
        ("max_surge_pa", s.max_surge),
        ("min_emw_kg_m3", s.min_emw),
        ("max_emw_kg_m3", s.max_emw),
    ] {
        put(name, w.value);
        let stem = name.rsplit_once('_').map_or(name, |(a, _)| a);
        let stem = stem.strip_suffix("_kg").unwrap_or(stem);
        put(&format!("{stem}_stand"), w.stand as f64);
    }
    put("peak_fast_line_tension_n", s.peak_fast_line_tension_n);
    put(
        "peak_max_equivalent_derrick_load_n",
        s.peak_max_equivalent_derrick_load_n,
    );
    put("ton_miles", s.ton_miles);
    out
}

/// Run one case's trip (validated beforehand) and keep only its row ([`trip_values`]).
pub fn run_trip_case(base_toml: &str, fixed: &[String], case: &Case) -> CaseResult {
    let outcome = case_scenario(base_toml, fixed, case)
        .map_err(|e| e.to_string())
        .and_then(|s| {
            crate::study::trip::run(&s, &mut |_, _| {})
                .map(|r| trip_values(&r.summary))
                .map_err(|e| e.to_string())
        });
    CaseResult {
        case: case.clone(),
        outcome,
    }
}
