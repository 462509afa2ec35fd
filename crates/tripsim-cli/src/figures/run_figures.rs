//! A run's figures: displacement, velocity, acceleration, tension, the hook load, the
//! bottom-hole pressure and the margin to the pore-fracture window over time, in the
//! chosen unit system ([`crate::shown`]).

use super::chart::{write_figure, Figure, TIME_AXIS};
use crate::shown::Kind;
use anyhow::{Context, Result};
use std::path::Path;
use tripsim::scenario::Scenario;
use tripsim::sim::two_mass_run::Simulation;

pub(crate) fn write_figures(dir: &Path, sim: &Simulation) -> Result<()> {
    let tr = &sim.trace;
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    // Forces in kN (klbf), a drilling engineer's unit for loads; lengths in m (ft),
    // speeds in m/s (ft/min).
    let of = |k: Kind, v: &[f64]| v.iter().map(|&x| k.of(x)).collect::<Vec<f64>>();
    let (top_kn, bottom_kn) = (
        of(Kind::Force, &tr.tension_top_n),
        of(Kind::Force, &tr.tension_bottom_n),
    );
    let (x, y) = (of(Kind::Length, &tr.x_m), of(Kind::Length, &tr.y_m));
    let (vx, vy) = (of(Kind::Speed, &tr.vx_m_s), of(Kind::Speed, &tr.vy_m_s));
    // m/s2 or ft/s2: the length's unit per second squared.
    let a = |v: &[f64]| v.iter().map(|&x| Kind::Length.of(x)).collect::<Vec<f64>>();
    let (ax, ay) = (a(&tr.ax_m_s2), a(&tr.ay_m_s2));
    let labels = [
        Kind::Length.label("displacement"),
        Kind::Speed.label("velocity"),
        format!("acceleration [{}/s²]", Kind::Length.unit()),
        Kind::Force.label("tension"),
    ];
    let figures = [
        Figure {
            file_stem: "displacement",
            title: "Displacement from the static state: topdrive x(t) and BHA y(t)",
            y_label: &labels[0],
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &x,
            bottom: &y,
            top_label: "top: topdrive x",
            bottom_label: "bottom: BHA y",
            marker,
            level: None,
        },
        Figure {
            file_stem: "velocity",
            title: "Velocity: topdrive and BHA",
            y_label: &labels[1],
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &vx,
            bottom: &vy,
            top_label: "top: topdrive x'",
            bottom_label: "bottom: BHA y'",
            marker,
            level: None,
        },
        Figure {
            file_stem: "acceleration",
            title: "Acceleration: topdrive and BHA",
            y_label: &labels[2],
            x_label: TIME_AXIS,
            x: &tr.t_s,
            top: &ax,
            bottom: &ay,
            top_label: "top: topdrive x''",
            bottom_label: "bottom: BHA y''",
            marker,
            level: None,
        },
        Figure {
            file_stem: "tension",
            title: "Effective tension of the drill pipe at top and bottom",
            y_label: &labels[3],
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
    write_hook_load_figure(dir, sim).context("cannot draw hook_load")
}

/// The hook load over the run (the headline number's figure): the trace, the peak (tracked
/// at every solver step) marked, and the hook load at rest.
fn write_hook_load_figure(dir: &Path, sim: &Simulation) -> Result<()> {
    use super::plot::{series, Panel, Plot, Style, BLUE, GREY, RED};
    let (tr, m, f) = (&sim.trace, &sim.summary, Kind::Force);
    let load: Vec<(f64, f64)> = tr
        .t_s
        .iter()
        .zip(&tr.hook_load_n)
        .map(|(&t, &v)| (t, f.of(v)))
        .collect();
    let (t0, t1) = (
        tr.t_s.first().copied().unwrap_or(0.0),
        tr.t_s.last().copied().unwrap_or(0.0),
    );
    let rest = f.of(m.static_hook_load_n);
    let mut lines = vec![
        series(load, "hook load", BLUE, Style::Line),
        series(
            vec![(t0, rest), (t1, rest)],
            &format!("hook load at rest, {}", f.show(m.static_hook_load_n)),
            GREY,
            Style::Dashed,
        ),
        series(
            vec![(m.peak_hook_load_time_s, f.of(m.peak_hook_load_n))],
            &format!(
                "peak hook load, {} at {:.2} s (every solver step)",
                f.show(m.peak_hook_load_n),
                m.peak_hook_load_time_s
            ),
            RED,
            Style::Dots,
        ),
    ];
    if let Some(t) = m.bha_breakaway_time_s {
        let (lo, hi) = (f.of(m.min_hook_load_n), f.of(m.peak_hook_load_n));
        lines.push(series(
            vec![(t, lo), (t, hi)],
            &format!("BHA breakaway at {t:.2} s"),
            GREY,
            Style::Line,
        ));
    }
    super::plot::write(
        dir,
        &Plot {
            stem: "hook_load".to_string(),
            title: "Hook load over the run".to_string(),
            x_label: TIME_AXIS.to_string(),
            panels: vec![Panel {
                y_label: f.label("hook load"),
                series: lines,
                depth_down: false,
            }],
            bands: Vec::new(),
            band_label: "",
            clock_hours: false,
            x_range: None,
            size: (1500, 700),
        },
    )
}

/// A pressure axis's unit and the SI value of one: MPa, or psi in field units.
fn pressure_unit() -> (&'static str, f64) {
    if crate::shown::field() {
        ("psi", Kind::Pressure.of(1.0).recip())
    } else {
        ("MPa", 1e6)
    }
}

/// Bottom-hole pressure over the run against the pore pressure plus the trip margin at the
/// current bit depth (or the hydrostatic pressure when the scenario gives no pore pressure),
/// and the fracture pressure less the trip margin when the scenario gives it.
pub(crate) fn write_pressure_figure(
    dir: &Path,
    scenario: &Scenario,
    sim: &Simulation,
) -> Result<()> {
    let tr = &sim.trace;
    let well = &scenario.well;
    let (limit_emw, limit_label) = match well.pore_pressure_emw_kg_m3 {
        Some(p) => (p + well.trip_margin_kg_m3, "pore pressure + trip margin"),
        None => (
            scenario.mud.density_kg_m3,
            "hydrostatic (no pore pressure given)",
        ),
    };
    let (pu, pf) = pressure_unit();
    let mpa = |p: f64| p / pf;
    let y_label = format!("pressure at the bit [{pu}]");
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
    let extra: Vec<super::chart::Extra> = fracture
        .as_deref()
        .map(|f| (f, "fracture pressure - trip margin"))
        .into_iter()
        .collect();
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    super::chart::write_figure_with(
        dir,
        &Figure {
            file_stem: "pressure",
            title: "Bottom-hole pressure: hydrostatic + swab/surge + inertia",
            y_label: &y_label,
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

/// Whether `tripsim run` draws window_margin.png/.svg: the well gives both edges.
pub fn draws_window_figure(scenario: &Scenario) -> bool {
    let w = tripsim::mud::window::FormationWindow::of(&scenario.well);
    w.has_lower() && w.has_upper()
}

/// The least margin to each edge of the window over the exposed open hole at each row:
/// annulus pressure - (pore + margin) and (fracture - margin) - annulus pressure, least
/// over the open hole (the run's bit pressure change spread along the annulus as its
/// summary's window check spreads it), against zero, the edge. Drawn when the well gives
/// both edges.
pub(crate) fn write_window_figure(dir: &Path, scenario: &Scenario, sim: &Simulation) -> Result<()> {
    if !draws_window_figure(scenario) {
        return Ok(());
    }
    let w = tripsim::sim::results::window_tracker(scenario.system());
    let tr = &sim.trace;
    let (pu, pf) = pressure_unit();
    let (mut pore, mut fracture) = (Vec::with_capacity(tr.len()), Vec::with_capacity(tr.len()));
    for k in 0..tr.len() {
        let st = tripsim::mud::window::AnnulusState {
            pressure_change_pa: tr.swab_pressure_pa[k] + tr.inertial_pressure_pa[k],
            ..tripsim::mud::window::AnnulusState::at_rest(
                w.bit_depth_m - tr.y_m[k],
                w.gradient_pa_m,
            )
        };
        let m = w.window.margins(&w.share, &st);
        pore.push(m.pore.map_or(f64::NAN, |c| c.margin_pa / pf));
        fracture.push(m.fracture.map_or(f64::NAN, |c| c.margin_pa / pf));
    }
    let title = format!(
        "Margin to the window over the open hole, {:.0} {lu} to {:.0} {lu} MD",
        Kind::Length.of(w.window.top_m),
        Kind::Length.of(w.window.bottom_m),
        lu = Kind::Length.unit()
    );
    let y_label = format!("least margin over the open hole [{pu}]");
    let marker = sim
        .summary
        .bha_breakaway_time_s
        .map(|t| (t, "BHA breakaway"));
    super::chart::write_figure(
        dir,
        &Figure {
            file_stem: "window_margin",
            title: &title,
            y_label: &y_label,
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
