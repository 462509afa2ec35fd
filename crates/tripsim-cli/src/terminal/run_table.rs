//! The summary `run` prints: the headline results, the window check and the distributed
//! string's own numbers.

use super::text::{row, verdict_text};
use crate::shown::{pressure, Kind};
use std::fmt::Write;
use std::time::Duration;
use tripsim::sim::results::Summary;

/// Headline results of a run.
pub fn summary_table(name: &str, m: &Summary, elapsed: Duration, simulated_s: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "tripsim run: {name}");
    row(
        &mut s,
        "static stretch",
        format!(
            "{:.4} {}",
            Kind::Length.of(m.static_stretch_m),
            Kind::Length.unit()
        ),
    );
    row(
        &mut s,
        "hook load at rest",
        Kind::Force.show(m.static_hook_load_n),
    );
    row(
        &mut s,
        "peak hook load",
        format!(
            "{} at {:.3} s",
            Kind::Force.show(m.peak_hook_load_n),
            m.peak_hook_load_time_s
        ),
    );
    row(
        &mut s,
        "topdrive starts",
        m.top_breakaway_time_s
            .map_or("never".into(), |t| format!("{t:.4} s")),
    );
    row(
        &mut s,
        "BHA breakaway",
        m.bha_breakaway_time_s
            .map_or("never".into(), |t| format!("{t:.4} s")),
    );
    row(
        &mut s,
        "max swab pressure",
        pressure(m.max_swab_pressure_pa),
    );
    row(
        &mut s,
        "bottom-hole pressure min / max",
        format!(
            "{} / {} (EMW {} / {})",
            pressure(m.min_bottom_hole_pressure_pa),
            pressure(m.max_bottom_hole_pressure_pa),
            Kind::Density.show(m.min_equivalent_mud_weight_kg_m3),
            Kind::Density.show(m.max_equivalent_mud_weight_kg_m3)
        ),
    );
    row(
        &mut s,
        "max surge pressure",
        pressure(m.max_surge_pressure_pa),
    );
    window_rows(&mut s, m);
    row(
        &mut s,
        "peak acceleration top / BHA",
        format!(
            "{:.4} / {:.4} m/s2",
            m.peak_top_acceleration_m_s2, m.peak_bha_acceleration_m_s2
        ),
    );
    row(
        &mut s,
        "peak tension top / bottom of pipe",
        format!(
            "{} / {}",
            Kind::Force.show(m.peak_tension_top_n),
            Kind::Force.show(m.peak_tension_bottom_n)
        ),
    );
    row(
        &mut s,
        "final position top / BHA",
        format!("{:.4} / {:.4} m", m.final_x_m, m.final_y_m),
    );
    row(
        &mut s,
        "energy in / dissipated / balance error",
        format!(
            "{:.4e} / {:.4e} / {:.2e} J",
            m.energy_input_j, m.energy_dissipated_j, m.energy_balance_error_j
        ),
    );
    row(
        &mut s,
        "steps accepted / rejected, switching events",
        format!(
            "{} / {}, {}",
            m.steps_accepted, m.steps_rejected, m.switching_events
        ),
    );
    row(
        &mut s,
        "wall time",
        format!(
            "{:.3} ms for {simulated_s} s simulated",
            elapsed.as_secs_f64() * 1e3
        ),
    );
    s
}

/// The run's window rows: the least pore margin and the largest fracture excess over the
/// exposed open hole and the run, with when and where, and the verdict.
fn window_rows(s: &mut String, m: &Summary) {
    let Some(verdict) = m.window_verdict else {
        return;
    };
    let at =
        |v: Option<f64>, t: Option<f64>, md: Option<f64>, tvd: Option<f64>| match (v, t, md, tvd) {
            (Some(v), Some(t), Some(md), Some(tvd)) => format!(
                "{} at {t:.3} s, {} MD ({} TVD)",
                pressure(v),
                Kind::Length.show(md),
                Kind::Length.show(tvd)
            ),
            _ => "not given".to_string(),
        };
    row(
        s,
        "least pore margin (open hole)",
        at(
            m.min_pore_margin_pa,
            m.min_pore_margin_time_s,
            m.pore_critical_depth_m,
            m.pore_critical_tvd_m,
        ),
    );
    row(
        s,
        "largest fracture excess (open hole)",
        at(
            m.max_fracture_excess_pa,
            m.max_fracture_excess_time_s,
            m.fracture_critical_depth_m,
            m.fracture_critical_tvd_m,
        ),
    );
    // The hydrostatic alone is not checked apart here: the moving string's verdict.
    let text = verdict_text(verdict, tripsim::mud::envelope::Verdict::Inside);
    row(s, "window verdict", text);
}

/// The distributed run's own numbers: mesh, step, peak axial force.
pub fn distributed_table(d: &tripsim::sim::results::DistributedSummary) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "distributed string");
    row(
        &mut s,
        "elements / nodes, time step",
        format!("{} / {}, {:.4e} s", d.elements, d.nodes, d.time_step_s),
    );
    let f = &d.force;
    row(
        &mut s,
        "peak axial force",
        format!(
            "{} at {}, {:.3} s (static there {}, ratio {:.3})",
            Kind::Force.show(f.peak_force_n),
            Kind::Length.show(f.peak_depth_m),
            f.peak_time_s,
            Kind::Force.show(f.static_force_n),
            f.dynamic_to_static_ratio
        ),
    );
    row(
        &mut s,
        "least axial force",
        format!(
            "{} at {}, {:.3} s",
            Kind::Force.show(f.min_force_n),
            Kind::Length.show(f.min_depth_m),
            f.min_time_s
        ),
    );
    s
}
