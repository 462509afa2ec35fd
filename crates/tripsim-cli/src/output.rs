//! Writing a command's files: trace.csv, summary.json, the figures, and so on.
//!
//! Every output folder goes through [`crate::outdir`]: the files are written into a
//! temporary folder beside the target that then takes its place, and a folder is replaced
//! only when tripsim wrote it.

pub use crate::outdir::{write_dir_atomically, Target};
use crate::plot::{write_figure, Figure, TIME_AXIS};
use anyhow::{Context, Result};
use std::path::Path;
use tripsim::scenario::Scenario;
use tripsim::simulation::Simulation;
use tripsim::two_mass::ModelReport;

/// A two-mass run's files (trace.csv, summary.json, figures) into `dir`, a folder being
/// filled by [`write_dir_atomically`].
pub fn write_run_into(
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
    write_figures(dir, sim)?;
    write_pressure_figure(dir, scenario, sim)?;
    write_window_figure(dir, scenario, sim)
}

/// Whether `tripsim run` draws window_margin.png/.svg: the well gives both edges.
pub fn draws_window_figure(scenario: &Scenario) -> bool {
    let w = tripsim::formation::FormationWindow::of(&scenario.well);
    w.has_lower() && w.has_upper()
}

/// The least margin to each edge of the window over the exposed open hole at each row:
/// annulus pressure - (pore + margin) and (fracture - margin) - annulus pressure, least
/// over the open hole (the run's bit pressure change spread along the annulus as its
/// summary's window check spreads it), against zero, the edge. Drawn when the well gives
/// both edges.
fn write_window_figure(dir: &Path, scenario: &Scenario, sim: &Simulation) -> Result<()> {
    if !draws_window_figure(scenario) {
        return Ok(());
    }
    let w = tripsim::simulation::window_tracker(scenario.system());
    let tr = &sim.trace;
    let (mut pore, mut fracture) = (Vec::with_capacity(tr.len()), Vec::with_capacity(tr.len()));
    for k in 0..tr.len() {
        let st = tripsim::formation::AnnulusState {
            pressure_change_pa: tr.swab_pressure_pa[k] + tr.inertial_pressure_pa[k],
            ..tripsim::formation::AnnulusState::at_rest(w.bit_depth_m - tr.y_m[k], w.gradient_pa_m)
        };
        let m = w.window.margins(&w.share, &st);
        pore.push(m.pore.map_or(f64::NAN, |c| c.margin_pa / 1e6));
        fracture.push(m.fracture.map_or(f64::NAN, |c| c.margin_pa / 1e6));
    }
    let title = format!(
        "Margin to the window over the open hole, {:.0} m to {:.0} m MD",
        w.window.top_m, w.window.bottom_m
    );
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    crate::plot::write_figure(
        dir,
        &Figure {
            file_stem: "window_margin",
            title: &title,
            y_label: "least margin over the open hole [MPa]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &pore,
            bottom: &fracture,
            top_label: "pressure - (pore pressure + trip margin)",
            bottom_label: "(fracture pressure - trip margin) - pressure",
            marker,
            level: Some((0.0, "window edge (below zero: outside)")),
        },
    )
    .context("cannot draw window_margin")
}

/// A distributed run: the two-mass files for the top and bottom nodes, plus
/// string_force.csv (element forces over time), force_map.png (the dynamic force over
/// depth and time) and force_envelope.png/.svg (the least and largest force by depth).
pub fn write_distributed_run_into(
    dir: &Path,
    scenario: &Scenario,
    model: &ModelReport,
    run: &tripsim::distributed_dynamics::DistributedRun,
) -> Result<()> {
    let sim = Simulation {
        trace: run.trace.clone(),
        summary: run.summary.run.clone(),
    };
    let extra = serde_json::to_value(tripsim::run::DistributedDetails::of(&run.summary))?;
    {
        write_run_files(dir, scenario, model, &sim, Some(("distributed", extra)))?;
        // Element forces: one row per sampled time, one column per element midpoint.
        let path = dir.join("string_force.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        let mut header = vec!["t_s".to_string()];
        header.extend(
            run.element_depths_m
                .iter()
                .map(|z| format!("F_{}m_N", number(*z))),
        );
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
                push_number(&mut line, *f);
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
        crate::heatmap::write_depth_time_map(
            dir,
            &crate::heatmap::DepthTimeMap {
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
            let cap = tripsim::geometry::pipe_body_tensile_capacity_n(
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

/// modes.csv (frequencies and shapes by node) and figures of the first mode shapes, two per
/// figure, scaled to unit largest displacement.
pub fn write_modes(out: &Target, modes: &tripsim::distributed::Modes) -> Result<()> {
    write_dir_atomically(out, |dir| {
        let path = dir.join("modes.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        let mut header = vec!["depth_m".to_string()];
        header.extend(
            modes
                .frequencies_hz
                .iter()
                .enumerate()
                .map(|(j, f)| format!("mode_{}_{}_Hz", j + 1, number(*f))),
        );
        w.write_record(&header)?;
        for (i, depth) in modes.node_depths_m.iter().enumerate() {
            let mut rec = vec![number(*depth)];
            rec.extend(modes.shapes.iter().map(|shape| number(shape[i])));
            w.write_record(&rec)?;
        }
        w.flush()?;
        let unit = |shape: &[f64]| {
            let m = shape.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            shape
                .iter()
                .map(|v| if m > 0.0 { v / m } else { 0.0 })
                .collect::<Vec<f64>>()
        };
        let shapes: Vec<Vec<f64>> = modes.shapes.iter().map(|s| unit(s)).collect();
        for pair in 0..shapes.len().min(4).div_ceil(2) {
            let (a, b) = (2 * pair, (2 * pair + 1).min(shapes.len() - 1));
            let label = |j: usize| format!("mode {}: {:.4} Hz", j + 1, modes.frequencies_hz[j]);
            let (la, lb) = (label(a), label(b));
            let stem = format!("mode_shapes_{}_{}", a + 1, b + 1);
            write_figure(
                dir,
                &Figure {
                    file_stem: &stem,
                    title: "Axial mode shapes of the string (largest displacement = 1)",
                    y_label: "axial displacement [-]",
                    x_label: "depth [m]",
                    x: &modes.node_depths_m,
                    top: &shapes[a],
                    bottom: &shapes[b],
                    top_label: &la,
                    bottom_label: &lb,
                    marker: None,
                    level: None,
                },
            )?;
        }
        Ok(())
    })
}

/// envelope.csv, envelope.png and envelope.svg of a trip-speed envelope.
pub fn write_envelope(out: &Target, env: &tripsim::trip_speeds::Envelope) -> Result<()> {
    write_dir_atomically(out, |dir| {
        let path = dir.join("envelope.csv");
        let mut w = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        w.write_record([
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
        ])?;
        let limit = |l: tripsim::trip_speeds::Limit| crate::report::serde_name(&l);
        for r in &env.rows {
            w.write_record([
                number(r.bit_depth_m),
                number(r.true_vertical_depth_m),
                number(r.swab_allowance_pa),
                number(r.surge_allowance_pa),
                number(r.max_pull_speed_m_s),
                limit(r.pull_limit),
                number(r.max_run_speed_m_s),
                limit(r.run_limit),
                number(r.pull_critical_depth_m),
                number(r.run_critical_depth_m),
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

fn write_trace(path: &Path, sim: &Simulation) -> Result<()> {
    let tr = &sim.trace;
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    w.write_record(tripsim::run::TRACE_COLUMNS.iter().map(|c| c.name))?;
    let flag = |b: bool| if b { "1" } else { "0" };
    for i in 0..tr.len() {
        let nums = [
            tr.t_s[i],
            tr.x_m[i],
            tr.y_m[i],
            tr.vx_m_s[i],
            tr.vy_m_s[i],
            tr.ax_m_s2[i],
            tr.ay_m_s2[i],
            tr.hook_load_n[i],
            tr.tension_top_n[i],
            tr.tension_bottom_n[i],
            tr.guide_friction_n[i],
            tr.bha_friction_n[i],
            tr.mud_force_n[i],
            tr.swab_pressure_pa[i],
            tr.inertial_pressure_pa[i],
            tr.bottom_hole_pressure_pa[i],
            tr.equivalent_mud_weight_kg_m3[i],
            tr.block_command_m[i],
        ];
        let mut rec: Vec<String> = nums.iter().map(|&v| number(v)).collect();
        rec.push(flag(tr.top_stuck[i]).into());
        rec.push(flag(tr.bha_stuck[i]).into());
        rec.push(flag(tr.gel_broken[i]).into());
        w.write_record(&rec)?;
    }
    w.flush()?;
    Ok(())
}

/// Shortest text that reads back to the same f64; exponent form for very small or very
/// large magnitudes (Rust's plain form would spell out every leading zero).
pub fn number(v: f64) -> String {
    let mut s = String::new();
    push_number(&mut s, v);
    s
}

/// [`number`] appended to `buf`, without allocating a string of its own.
pub fn push_number(buf: &mut String, v: f64) {
    use std::fmt::Write;
    let v = v + 0.0; // -0 -> 0
    let a = v.abs();
    // Writing into a String cannot fail.
    let _ = if a != 0.0 && !(1e-5..1e15).contains(&a) {
        write!(buf, "{v:e}")
    } else {
        write!(buf, "{v}")
    };
}

/// Spell SI unit suffixes as the units are written: `_n` -> `_N`, `_pa` -> `_Pa`, ...
/// (the library names fields in snake case; the files use the units' own spelling).
fn unit_case(key: &str) -> String {
    const SUFFIXES: [(&str, &str); 7] = [
        ("_n_s_m", "_N_s_m"),
        ("_n_m", "_N_m"),
        ("_pa_s", "_Pa_s"),
        ("_n", "_N"),
        ("_pa", "_Pa"),
        ("_j", "_J"),
        ("_hz", "_Hz"),
    ];
    for (from, to) in SUFFIXES {
        if let Some(stem) = key.strip_suffix(from) {
            return format!("{stem}{to}");
        }
    }
    key.to_string()
}

pub fn unit_keys(v: serde_json::Value) -> serde_json::Value {
    match v {
        serde_json::Value::Object(map) => serde_json::Value::Object(
            map.into_iter()
                .map(|(k, v)| (unit_case(&k), unit_keys(v)))
                .collect(),
        ),
        serde_json::Value::Array(a) => {
            serde_json::Value::Array(a.into_iter().map(unit_keys).collect())
        }
        other => other,
    }
}

fn write_summary(
    path: &Path,
    scenario: &Scenario,
    model: &ModelReport,
    sim: &Simulation,
    extra: Option<(&str, serde_json::Value)>,
) -> Result<()> {
    let mut doc = serde_json::to_value(&sim.summary)?;
    let obj = doc
        .as_object_mut()
        .expect("the summary serialises to an object");
    if let Some((key, value)) = extra {
        obj.insert(key.into(), value);
    }
    obj.insert("model".into(), serde_json::to_value(model)?);
    obj.insert("scenario".into(), serde_json::to_value(scenario)?);
    let text = serde_json::to_string_pretty(&unit_keys(doc))?;
    std::fs::write(path, text + "\n")
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Bottom-hole pressure over the run against the pore pressure plus the trip margin at the
/// current bit depth (or the hydrostatic pressure when the scenario gives no pore pressure),
/// and the fracture pressure less the trip margin when the scenario gives it.
fn write_pressure_figure(dir: &Path, scenario: &Scenario, sim: &Simulation) -> Result<()> {
    let tr = &sim.trace;
    let well = &scenario.well;
    let (limit_emw, limit_label) = match well.pore_pressure_emw_kg_m3 {
        Some(p) => (p + well.trip_margin_kg_m3, "pore pressure + trip margin"),
        None => (
            scenario.mud.density_kg_m3,
            "hydrostatic (no pore pressure given)",
        ),
    };
    let mpa = |p: f64| p / 1e6;
    let at_bit = |emw: f64| -> Vec<f64> {
        tr.y_m
            .iter()
            .map(|&y| mpa(well.pressure_of_emw_pa(emw, well.bit_depth_m - y)))
            .collect()
    };
    let bhp: Vec<f64> = tr.bottom_hole_pressure_pa.iter().map(|&p| mpa(p)).collect();
    let limit = at_bit(limit_emw);
    let fracture = well
        .fracture_pressure_emw_kg_m3
        .map(|f| at_bit(f - well.trip_margin_kg_m3));
    let extra: Vec<crate::plot::Extra> = fracture
        .as_deref()
        .map(|f| (f, "fracture pressure - trip margin"))
        .into_iter()
        .collect();
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    crate::plot::write_figure_with(
        dir,
        &Figure {
            file_stem: "pressure",
            title: "Bottom-hole pressure: hydrostatic + swab/surge + inertia",
            y_label: "pressure at the bit [MPa]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &bhp,
            bottom: &limit,
            top_label: "bottom-hole pressure",
            bottom_label: limit_label,
            marker,
            level: None,
        },
        &extra,
    )
    .context("cannot draw pressure")
}

fn write_figures(dir: &Path, sim: &Simulation) -> Result<()> {
    let tr = &sim.trace;
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    // Forces are plotted in kN, a drilling engineer's unit for loads.
    let kn = |v: &[f64]| v.iter().map(|f| f / 1e3).collect::<Vec<f64>>();
    let (top_kn, bottom_kn) = (kn(&tr.tension_top_n), kn(&tr.tension_bottom_n));
    let figures = [
        Figure {
            file_stem: "displacement",
            title: "Displacement from the static state: topdrive x(t) and BHA y(t)",
            y_label: "displacement [m]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &tr.x_m,
            bottom: &tr.y_m,
            top_label: "top: topdrive x",
            bottom_label: "bottom: BHA y",
            marker,
            level: None,
        },
        Figure {
            file_stem: "velocity",
            title: "Velocity: topdrive and BHA",
            y_label: "velocity [m/s]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &tr.vx_m_s,
            bottom: &tr.vy_m_s,
            top_label: "top: topdrive x'",
            bottom_label: "bottom: BHA y'",
            marker,
            level: None,
        },
        Figure {
            file_stem: "acceleration",
            title: "Acceleration: topdrive and BHA",
            y_label: "acceleration [m/s²]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &tr.ax_m_s2,
            bottom: &tr.ay_m_s2,
            top_label: "top: topdrive x''",
            bottom_label: "bottom: BHA y''",
            marker,
            level: None,
        },
        Figure {
            file_stem: "tension",
            title: "Effective tension of the drill pipe at top and bottom",
            y_label: "tension [kN]",
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &top_kn,
            bottom: &bottom_kn,
            top_label: "top of the pipe (below the topdrive)",
            bottom_label: "bottom of the pipe (on the BHA)",
            marker,
            level: None,
        },
    ];
    for f in &figures {
        write_figure(dir, f).with_context(|| format!("cannot draw {}", f.file_stem))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_stay_short() {
        for v in [
            0.0,
            -0.0,
            1.5,
            -2.75e-8,
            1644663.525869586,
            3e20,
            f64::MIN_POSITIVE,
        ] {
            let t = number(v);
            assert_eq!(t.parse::<f64>().unwrap(), v, "{t}");
            assert!(t.len() < 26, "{t}");
        }
        assert_eq!(number(-0.0), "0");
        assert_eq!(number(2.5e-8), "2.5e-8");
    }

    #[test]
    fn unit_suffixes() {
        assert_eq!(unit_case("peak_hook_load_n"), "peak_hook_load_N");
        assert_eq!(unit_case("max_swab_pressure_pa"), "max_swab_pressure_Pa");
        assert_eq!(unit_case("damping_n_s_m"), "damping_N_s_m");
        assert_eq!(unit_case("stiffness_n_m"), "stiffness_N_m");
        assert_eq!(
            unit_case("plastic_viscosity_pa_s"),
            "plastic_viscosity_Pa_s"
        );
        assert_eq!(unit_case("static_stretch_m"), "static_stretch_m");
        assert_eq!(unit_case("lines_strung"), "lines_strung");
    }
}
