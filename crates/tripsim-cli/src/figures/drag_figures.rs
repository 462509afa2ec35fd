//! The static torque and drag's broomstick (PNG and SVG): hook load against bit depth for
//! each pair of friction factors, pick-up and slack-off, and the rotating-off-bottom load,
//! with depth down the vertical axis as drilling engineers draw it.

use super::plot::{series, write, Panel, Plot, Series, Style};
use super::plot::{BLACKISH, BLUE, BROWN, GREEN, ORANGE, PURPLE, RED};
use crate::shown::Kind;
use anyhow::Result;
use std::path::Path;
use tripsim::study::drag::Drag;

const COLORS: [plotters::style::RGBColor; 6] = [BLUE, RED, GREEN, PURPLE, ORANGE, BROWN];

/// The lines: (hook load, bit depth) in the chosen units, depth positive down.
fn lines(d: &Drag) -> Vec<Series> {
    let mut out = Vec::new();
    let drag = if d.speed_m_s.is_some() {
        ", mud drag"
    } else {
        ""
    };
    let (f, l) = (Kind::Force, Kind::Length);
    for (k, fr) in d.friction.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        let rows: Vec<_> = d
            .rows
            .iter()
            .filter(|r| r.friction_cased == fr.cased && r.friction_open_hole == fr.open_hole)
            .collect();
        let name = if fr.cased == fr.open_hole {
            format!("friction {:.2}", fr.cased)
        } else {
            format!(
                "friction {:.2} cased, {:.2} open hole",
                fr.cased, fr.open_hole
            )
        };
        out.push(series(
            rows.iter()
                .map(|r| (f.of(r.pick_up_n), l.of(r.bit_depth_m)))
                .collect(),
            &format!("pick-up, {name}{drag}"),
            color,
            Style::Dashed,
        ));
        out.push(series(
            rows.iter()
                .map(|r| (f.of(r.slack_off_n), l.of(r.bit_depth_m)))
                .collect(),
            &format!("slack-off, {name}{drag}"),
            color,
            Style::Line,
        ));
    }
    let first = d.friction.first().copied();
    out.push(series(
        d.rows
            .iter()
            .filter(|r| {
                Some((r.friction_cased, r.friction_open_hole))
                    == first.map(|f| (f.cased, f.open_hole))
            })
            .map(|r| (f.of(r.rotating_n), l.of(r.bit_depth_m)))
            .collect(),
        "rotating off bottom (no axial friction)",
        BLACKISH,
        Style::Line,
    ));
    out
}

/// broomstick.png and broomstick.svg of a torque-and-drag result into `dir`.
pub(crate) fn write_broomstick(dir: &Path, d: &Drag) -> Result<()> {
    let title = match d.speed_m_s {
        Some(v) => format!(
            "Static hook load against bit depth (soft string, mud drag at {})",
            Kind::Speed.show(v)
        ),
        None => "Static hook load against bit depth (soft string)".to_string(),
    };
    let mut lines = lines(d);
    // The hook-load axis from zero, as the broomstick is read.
    lines.push(series(vec![(0.0, 0.0)], "", BLACKISH, Style::Thin));
    let lines: Vec<Series> = lines;
    write(
        dir,
        &Plot {
            stem: "broomstick".to_string(),
            title,
            x_label: Kind::Force.label("hook load"),
            panels: vec![Panel {
                y_label: Kind::Length.label("bit depth, measured"),
                series: lines,
                depth_down: true,
            }],
            bands: Vec::new(),
            band_label: "",
            clock_hours: false,
            x_range: None,
            size: (1400, 1100),
        },
    )
}
