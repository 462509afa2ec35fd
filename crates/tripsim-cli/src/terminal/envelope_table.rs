//! The table `envelope` prints: the highest pulling and running speed by bit depth.

use std::fmt::Write;

/// The trip-speed envelope as a table.
pub fn envelope_table(name: &str, e: &tripsim::mud::envelope::Envelope) -> String {
    use tripsim::mud::envelope::Limit;
    use tripsim::units::{from_si, Dimension};
    let ppg = |d: f64| from_si(d, "ppg", Dimension::Density).unwrap_or(f64::NAN);
    let speed = |v: f64, l: Limit| match l {
        Limit::Found => format!(
            "{v:.3} m/s ({:.0} ft/min)",
            from_si(v, "ft/min", Dimension::Speed).unwrap_or(f64::NAN)
        ),
        Limit::NoSafeSpeed => "no safe speed".to_string(),
        Limit::WindowBrokenAtRest => "none: broken at rest".to_string(),
        Limit::Capped => format!(">= {v:.1} m/s"),
    };
    use crate::shown::Kind::Length;
    let (len, lu) = (|m: f64| Length.of(m), Length.unit());
    let mut s = String::new();
    let edge = |emw: Option<f64>| match emw {
        Some(d) => format!("{d:.1} kg/m3 ({:.2} ppg)", ppg(d)),
        None => "by the pressure profile".to_string(),
    };
    let _ = writeln!(
        s,
        "tripsim envelope: {name}\npore {}, fracture {}, trip margin {:.1} kg/m3 ({:.2} ppg) EMW\nwindow checked over the open hole from {:.1} {lu} to {:.1} {lu} MD; at: where the limit speed reaches the window's edge",
        edge(e.pore_pressure_emw_kg_m3),
        edge(e.fracture_pressure_emw_kg_m3),
        e.trip_margin_kg_m3,
        ppg(e.trip_margin_kg_m3),
        len(e.open_hole_top_m),
        len(e.open_hole_bottom_m),
    );
    let _ = writeln!(
        s,
        "  {:>12} {:>10} {:>26} {:>10} {:>26} {:>10}",
        format!("bit depth [{lu}]"),
        format!("TVD [{lu}]"),
        "max pulling speed",
        format!("at [{lu} MD]"),
        "max running speed",
        format!("at [{lu} MD]")
    );
    for r in &e.rows {
        let _ = writeln!(
            s,
            "  {:>12.1} {:>10.1} {:>26} {:>10.1} {:>26} {:>10.1}",
            len(r.bit_depth_m),
            len(r.true_vertical_depth_m),
            speed(r.max_pull_speed_m_s, r.pull_limit),
            len(r.pull_critical_depth_m),
            speed(r.max_run_speed_m_s, r.run_limit),
            len(r.run_critical_depth_m)
        );
    }
    s
}
