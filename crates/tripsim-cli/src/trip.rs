//! `tripsim trip`: a whole trip, stand by stand, and its files (stands.csv, trace.csv,
//! summary.json and the figures).

use crate::output::{number, unit_keys, write_dir_atomically, Target};
use crate::{trip_plot, Input};
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use std::fmt::Write as _;
use std::path::Path;
use tripsim::trip::{TripRun, TripTrace};

/// Columns of stands.csv, in order. `*hook_load_N` is the true hook load (the line's
/// force on the travelling equipment); `*weight_indicator_N` what the driller's weight
/// indicator shows (the dead line's tension x lines strung, with the sheaves' friction).
pub const STAND_COLUMNS: [&str; 39] = [
    "stand",
    "bit_start_m",
    "bit_end_m",
    "time_in_motion_s",
    "time_in_slips_s",
    "static_pick_up_N",
    "static_slack_off_N",
    "cruise_hook_load_N",
    "peak_hook_load_N",
    "min_hook_load_N",
    "cruise_weight_indicator_N",
    "peak_weight_indicator_N",
    "rest_s",
    "gel_strength_Pa",
    "breakaway_time_s",
    "breakaway_hook_load_N",
    "peak_fast_line_tension_N",
    "peak_derrick_load_N",
    "peak_max_equivalent_derrick_load_N",
    "max_swab_Pa",
    "max_surge_Pa",
    "min_bottom_hole_pressure_Pa",
    "max_bottom_hole_pressure_Pa",
    "min_emw_kg_m3",
    "max_emw_kg_m3",
    "peak_bit_speed_m_s",
    "trip_tank_m3",
    "fill_m3",
    "level_drop_m",
    "cruise_speed_m_s",
    "speed_limit",
    "ton_miles",
    "window",
    "min_pore_margin_Pa",
    "pore_critical_depth_m",
    "pore_critical_tvd_m",
    "max_fracture_excess_Pa",
    "fracture_critical_depth_m",
    "fracture_critical_tvd_m",
];

/// Columns of a trip's trace.csv, in order (`hook_load_N` true, `weight_indicator_N` as the
/// rig's weight indicator reads it).
pub const TRACE_COLUMNS: [&str; 16] = [
    "t_s",
    "stand",
    "slips",
    "bit_depth_m",
    "hook_load_N",
    "weight_indicator_N",
    "fast_line_tension_N",
    "dead_line_tension_N",
    "derrick_load_N",
    "max_equivalent_derrick_load_N",
    "top_speed_m_s",
    "bit_speed_m_s",
    "pressure_change_Pa",
    "bottom_hole_pressure_Pa",
    "emw_kg_m3",
    "level_drop_m",
];

fn opt(v: Option<f64>) -> String {
    v.map(number).unwrap_or_default()
}

/// Run the trip of a scenario and write its files.
pub fn trip(
    input: &Input,
    out: &Path,
    format: crate::parquet_out::Format,
    allow_long: bool,
) -> Result<()> {
    let (scenario, name) = input.load()?;
    let Some(t) = &scenario.trip else {
        anyhow::bail!(
            "invalid scenario {name}: trip: missing: `tripsim trip` needs the [trip] table \
             (see examples/trip-out-4500m.toml)"
        );
    };
    let out = &Target::new(out, input.scenario.as_deref())?;
    let work = tripsim::trip::workload(&scenario)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    crate::bounded(work.as_workload(), allow_long)?;
    let started = std::time::Instant::now();
    let bar = ProgressBar::new(t.stands as u64);
    bar.set_style(
        ProgressStyle::with_template("tripping [{bar:40}] stand {pos}/{len} ({elapsed})")
            .expect("static template")
            .progress_chars("=> "),
    );
    let run = tripsim::trip::run(&scenario, &mut |done, _| bar.set_position(done as u64))
        .map_err(|e| anyhow::anyhow!("trip of {name} failed: {e}"));
    bar.finish_and_clear();
    let run = run?;
    let elapsed = started.elapsed();
    write_dir_atomically(out, |dir| {
        write_stands(&dir.join("stands.csv"), &run)?;
        if format != crate::parquet_out::Format::Parquet {
            write_trace(&dir.join("trace.csv"), &run.trace)?;
        }
        if format != crate::parquet_out::Format::Csv {
            crate::parquet_out::write_table(
                &dir.join("trace.parquet"),
                &trace_columns(&run.trace),
            )?;
        }
        write_summary(&dir.join("summary.json"), &scenario, &run)?;
        trip_plot::write_figures(dir, &scenario, &run)
    })?;
    out!("{}", table(&name, &run, elapsed));
    outln!(
        "wrote {}/ (stands.csv, {}, summary.json, hook_load, broomstick, emw, trip_speed .png/.svg)",
        out.display(),
        match format {
            crate::parquet_out::Format::Csv => "trace.csv",
            crate::parquet_out::Format::Parquet => "trace.parquet",
            crate::parquet_out::Format::Both => "trace.csv, trace.parquet",
        }
    );
    Ok(())
}

fn write_stands(path: &Path, run: &TripRun) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    w.write_record(STAND_COLUMNS)?;
    for r in &run.stands {
        let window = match (r.below_pore_margin, r.above_fracture_margin) {
            (false, false) => "inside",
            (true, false) => "below pore + margin",
            (false, true) => "above fracture - margin",
            (true, true) => "both edges",
        };
        w.write_record([
            r.number.to_string(),
            number(r.bit_start_m),
            number(r.bit_end_m),
            number(r.time_in_motion_s),
            number(r.time_in_slips_s),
            number(r.static_pick_up_n),
            number(r.static_slack_off_n),
            opt(r.cruise_hook_load_n),
            number(r.peak_hook_load_n),
            number(r.min_hook_load_n),
            opt(r.cruise_weight_indicator_n),
            number(r.peak_weight_indicator_n),
            opt(r.rest_s),
            number(r.gel_strength_pa),
            opt(r.breakaway_time_s),
            opt(r.breakaway_hook_load_n),
            number(r.peak_fast_line_tension_n),
            number(r.peak_derrick_load_n),
            number(r.peak_max_equivalent_derrick_load_n),
            number(r.max_swab_pa),
            number(r.max_surge_pa),
            number(r.min_bottom_hole_pressure_pa),
            number(r.max_bottom_hole_pressure_pa),
            number(r.min_emw_kg_m3),
            number(r.max_emw_kg_m3),
            number(r.peak_bit_speed_m_s),
            number(r.trip_tank_m3),
            number(r.fill_m3),
            number(r.level_drop_m),
            number(r.cruise_speed_m_s),
            r.speed_limit.to_string(),
            number(r.ton_miles),
            window.to_string(),
            opt(r.min_pore_margin_pa),
            opt(r.pore_critical_depth_m),
            opt(r.pore_critical_tvd_m),
            opt(r.max_fracture_excess_pa),
            opt(r.fracture_critical_depth_m),
            opt(r.fracture_critical_tvd_m),
        ])?;
    }
    w.flush()?;
    Ok(())
}

fn write_trace(path: &Path, tr: &TripTrace) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    w.write_record(TRACE_COLUMNS)?;
    for i in 0..tr.len() {
        w.write_record([
            number(tr.t_s[i]),
            tr.stand[i].to_string(),
            u8::from(tr.slips[i]).to_string(),
            number(tr.bit_depth_m[i]),
            number(tr.hook_load_n[i]),
            number(tr.weight_indicator_n[i]),
            number(tr.fast_line_tension_n[i]),
            number(tr.dead_line_tension_n[i]),
            number(tr.derrick_load_n[i]),
            number(tr.max_equivalent_derrick_load_n[i]),
            number(tr.top_speed_m_s[i]),
            number(tr.bit_speed_m_s[i]),
            number(tr.pressure_change_pa[i]),
            number(tr.bottom_hole_pressure_pa[i]),
            number(tr.emw_kg_m3[i]),
            number(tr.level_drop_m[i]),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// The trip trace as Parquet columns, named as trace.csv's, with the SI unit of each
/// (the name's suffix) in the field metadata.
fn trace_columns(tr: &TripTrace) -> Vec<tripsim::sweep::Column> {
    use tripsim::sweep::{Cell, Column};
    let numbers = |v: &[f64]| v.iter().map(|&x| Cell::Number(x)).collect::<Vec<_>>();
    let series: [(&str, &str, Vec<Cell>); 16] = [
        ("t_s", "s", numbers(&tr.t_s)),
        (
            "stand",
            "",
            tr.stand.iter().map(|&k| Cell::Number(k as f64)).collect(),
        ),
        (
            "slips",
            "",
            tr.slips
                .iter()
                .map(|&b| Cell::Number(f64::from(u8::from(b))))
                .collect(),
        ),
        ("bit_depth_m", "m", numbers(&tr.bit_depth_m)),
        ("hook_load_N", "N", numbers(&tr.hook_load_n)),
        ("weight_indicator_N", "N", numbers(&tr.weight_indicator_n)),
        ("fast_line_tension_N", "N", numbers(&tr.fast_line_tension_n)),
        ("dead_line_tension_N", "N", numbers(&tr.dead_line_tension_n)),
        ("derrick_load_N", "N", numbers(&tr.derrick_load_n)),
        (
            "max_equivalent_derrick_load_N",
            "N",
            numbers(&tr.max_equivalent_derrick_load_n),
        ),
        ("top_speed_m_s", "m/s", numbers(&tr.top_speed_m_s)),
        ("bit_speed_m_s", "m/s", numbers(&tr.bit_speed_m_s)),
        ("pressure_change_Pa", "Pa", numbers(&tr.pressure_change_pa)),
        (
            "bottom_hole_pressure_Pa",
            "Pa",
            numbers(&tr.bottom_hole_pressure_pa),
        ),
        ("emw_kg_m3", "kg/m3", numbers(&tr.emw_kg_m3)),
        ("level_drop_m", "m", numbers(&tr.level_drop_m)),
    ];
    series
        .into_iter()
        .map(|(name, unit, cells)| Column {
            name: name.to_string(),
            unit: unit.to_string(),
            cells,
        })
        .collect()
}

fn write_summary(path: &Path, scenario: &tripsim::scenario::Scenario, run: &TripRun) -> Result<()> {
    let p = &run.plan;
    let doc = serde_json::json!({
        "summary": run.summary,
        "textbook": p.textbook,
        "hoisting_at_rest": p.hoisting_at_rest,
        "block_weight_n": p.block_weight_n,
        "buoyed_pipe_weight_n_m": p.buoyed_pipe_weight_n_m,
        "collar_excess_weight_n": p.collar_excess_weight_n,
        "scenario": scenario,
    });
    let text = serde_json::to_string_pretty(&unit_keys(doc))?;
    std::fs::write(path, text + "\n").with_context(|| format!("cannot write {}", path.display()))
}

/// The terminal summary of a trip.
fn table(name: &str, run: &TripRun, elapsed: std::time::Duration) -> String {
    let s = &run.summary;
    let mut o = String::new();
    let h = |t: f64| format!("{:.0} s ({:.2} h)", t, t / 3600.0);
    let kn = |f: f64| format!("{:.1} kN", f / 1e3);
    let _ = writeln!(
        o,
        "trip of {name}: {} stands, {:?}, bit {:.1} m -> {:.1} m ({} model)",
        s.stands, s.direction, s.bit_start_m, s.bit_end_m, s.model.kind
    );
    let mut row = |label: &str, value: String| {
        let _ = writeln!(o, "  {label:<46} {value}");
    };
    row("trip time", h(s.total_time_s));
    row(
        "  in motion / in slips",
        format!("{} / {}", h(s.time_in_motion_s), h(s.time_in_slips_s)),
    );
    row(
        "drilling-line work (simulated)",
        format!("{:.2} ton-miles", s.ton_miles),
    );
    row(
        "  textbook, this trip's depths (ADE eq. 1.16)",
        format!("{:.2} ton-miles", s.textbook_this_trip_ton_miles),
    );
    row(
        "  textbook, round trip from the deepest depth",
        format!("{:.2} ton-miles", s.textbook_round_trip_ton_miles),
    );
    row(
        "peak hook load (true)",
        format!(
            "{} (stand {})",
            kn(s.peak_hook_load.value),
            s.peak_hook_load.stand
        ),
    );
    if let Some(r) = run.stands.iter().max_by(|a, b| {
        a.peak_weight_indicator_n
            .total_cmp(&b.peak_weight_indicator_n)
    }) {
        row(
            "peak weight indicator (dead line x n)",
            format!("{} (stand {})", kn(r.peak_weight_indicator_n), r.number),
        );
    }
    row("peak fast-line tension", kn(s.peak_fast_line_tension_n));
    row(
        "peak max. equivalent derrick load",
        kn(s.peak_max_equivalent_derrick_load_n),
    );
    row(
        "max swab at the bit",
        format!("{:.0} Pa (stand {})", s.max_swab.value, s.max_swab.stand),
    );
    row(
        "max surge at the bit",
        format!("{:.0} Pa (stand {})", s.max_surge.value, s.max_surge.stand),
    );
    row(
        "EMW at the bit, least / largest",
        format!(
            "{:.1} / {:.1} kg/m3 (stands {} / {})",
            s.min_emw.value, s.max_emw.value, s.min_emw.stand, s.max_emw.stand
        ),
    );
    let worst = |w: &Option<tripsim::trip::run::WorstMargin>| match w {
        Some(w) => format!(
            "{:.0} kPa at {:.1} m MD ({:.1} m TVD), stand {}",
            w.value_pa / 1e3,
            w.depth_m,
            w.tvd_m,
            w.stand
        ),
        None => "no edge given".to_string(),
    };
    row(
        "least margin to pore + margin (open hole)",
        worst(&s.min_pore_margin),
    );
    row(
        "largest excess over fracture - margin",
        worst(&s.max_fracture_excess),
    );
    row(
        "window violations (stands)",
        if s.violations.is_empty() {
            "none".into()
        } else {
            violations_line(&s.violations)
        },
    );
    row(
        "energy balance error / hook work",
        format!(
            "{:.2e}",
            s.energy.balance_error_j / s.energy.input_j.abs().max(1.0)
        ),
    );
    row(
        "steps / node steps",
        format!(
            "{} / {:.3e} (time step {:.3e}..{:.3e} s)",
            s.steps, s.node_steps, s.smallest_time_step_s, s.largest_time_step_s
        ),
    );
    row("rest stepped over", h(s.rest_skipped_s));
    row("wall time", format!("{:.2} s", elapsed.as_secs_f64()));
    o
}

/// The stands outside the window, by kind, as runs of consecutive stands:
/// "96: below pore + margin in stands 60-155; above fracture - margin in stand 3".
fn violations_line(violations: &[tripsim::trip::run::Violation]) -> String {
    let mut kinds: Vec<&str> = violations.iter().map(|v| v.kind).collect();
    kinds.dedup();
    kinds.sort_unstable();
    kinds.dedup();
    let parts: Vec<String> = kinds
        .iter()
        .map(|kind| {
            let mut stands: Vec<usize> = violations
                .iter()
                .filter(|v| v.kind == *kind)
                .map(|v| v.stand)
                .collect();
            stands.sort_unstable();
            stands.dedup();
            let mut runs: Vec<String> = Vec::new();
            let mut i = 0;
            while i < stands.len() {
                let mut j = i;
                while j + 1 < stands.len() && stands[j + 1] == stands[j] + 1 {
                    j += 1;
                }
                runs.push(if j > i {
                    format!("{}-{}", stands[i], stands[j])
                } else {
                    stands[i].to_string()
                });
                i = j + 1;
            }
            let word = if stands.len() == 1 { "stand" } else { "stands" };
            format!("{kind} in {word} {}", runs.join(", "))
        })
        .collect();
    format!("{}: {}", violations.len(), parts.join("; "))
}
