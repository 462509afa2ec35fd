//! The tornado figure of a sweep: each varied input's effect on the outputs.

use anyhow::{Context, Result};
use plotters::prelude::*;
use plotters::style::{FontStyle, TextStyle};
use std::path::Path;
use tripsim::study::sweep::Effect;

/// The outputs of the tornado figure: (summary field, label, unit for printing, scale).
pub const TORNADO_OUTPUTS: [(&str, &str, &str, f64); 3] = [
    ("peak_hook_load_n", "peak hook load", "kN", 1e-3),
    ("max_swab_pressure_pa", "max swab pressure", "kPa", 1e-3),
    (
        "peak_bha_acceleration_m_s2",
        "BHA peak acceleration",
        "m/s2",
        1.0,
    ),
];

/// The outputs of a trip sweep's tornado figure, as [`TORNADO_OUTPUTS`].
pub const TRIP_TORNADO_OUTPUTS: [(&str, &str, &str, f64); 4] = [
    ("total_time_s", "trip time", "min", 1.0 / 60.0),
    ("peak_hook_load_n", "peak hook load", "kN", 1e-3),
    ("max_swab_pa", "max swab at the bit", "kPa", 1e-3),
    (
        "min_pore_margin_pa",
        "least margin to pore + margin",
        "kPa",
        1e-3,
    ),
];

/// An output of the tornado figure: (summary field, label, unit for printing, scale).
pub type Output = (&'static str, &'static str, &'static str, f64);

const WIDTH: u32 = 1200;

const PANEL_HEIGHT: u32 = 300;

const LOW_COLOR: RGBColor = RGBColor(31, 119, 180); // blue

const HIGH_COLOR: RGBColor = RGBColor(214, 39, 40); // red

/// tornado.png and tornado.svg: one panel per output, one bar per varied input from its
/// low end's effect to its high end's, in percent of the mean over all cases, largest
/// swing on top; an effect within the results' numerical noise
/// ([`tripsim::study::sweep::NOISE_RELATIVE`] of the mean) is written "no effect" below
/// the bars, never drawn (a bar of round-off would fill the axis).
pub(crate) fn write_tornado(dir: &Path, outputs: &[Output], effects: &[Vec<Effect>]) -> Result<()> {
    super::chart::register_fonts()?;
    let height = PANEL_HEIGHT * outputs.len() as u32;
    let png = dir.join("tornado.png");
    draw_tornado(
        BitMapBackend::new(&png, (WIDTH, height)).into_drawing_area(),
        outputs,
        effects,
    )
    .with_context(|| format!("cannot write {}", png.display()))?;
    let svg = dir.join("tornado.svg");
    draw_tornado(
        SVGBackend::new(&svg, (WIDTH, height)).into_drawing_area(),
        outputs,
        effects,
    )
    .with_context(|| format!("cannot write {}", svg.display()))
}

fn draw_tornado<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    outputs: &[Output],
    effects: &[Vec<Effect>],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let draw = || -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
        root.fill(&WHITE)?;
        let font = |size: f64| TextStyle::from(("sans-serif", size).into_font());
        let panels = root.split_evenly((outputs.len(), 1));
        for (((_, label, unit, scale), all), panel) in outputs.iter().zip(effects).zip(panels) {
            let finite = |e: &&Effect| e.low.is_finite() && e.high.is_finite() && e.baseline != 0.0;
            let mut list: Vec<&Effect> = all
                .iter()
                .filter(finite)
                .filter(|e| !e.is_noise())
                .collect();
            let none: Vec<&str> = all
                .iter()
                .filter(finite)
                .filter(|e| e.is_noise())
                .map(|e| e.input.as_str())
                .collect();
            list.sort_by(|a, b| (b.high - b.low).abs().total_cmp(&(a.high - a.low).abs()));
            let pct = |e: &Effect, v: f64| 100.0 * (v - e.baseline) / e.baseline;
            let reach = list
                .iter()
                .flat_map(|e| [pct(e, e.low).abs(), pct(e, e.high).abs()])
                .fold(0.0f64, f64::max);
            let reach = if reach > 0.0 { reach * 1.15 } else { 1.0 };
            let baseline = all.first().map_or(f64::NAN, |e| e.baseline * scale);
            let title = format!(
                "{label} (mean {} {unit})",
                tripsim::units::format_number(baseline)
            );
            let n = list.len().max(1);
            let mut chart = ChartBuilder::on(&panel)
                .caption(title, ("sans-serif", 24.0, FontStyle::Bold).into_font())
                .margin(10)
                .x_label_area_size(45)
                .y_label_area_size(330)
                .build_cartesian_2d(-reach..reach, 0.0..n as f64)?;
            let names: Vec<String> = list
                .iter()
                .map(|e| format!("{} ({} .. {})", e.input, e.low_label, e.high_label))
                .collect();
            chart
                .configure_mesh()
                .disable_y_mesh()
                .y_labels(0)
                .x_desc("change from the mean over the cases [%]")
                .label_style(font(15.0))
                .axis_desc_style(font(17.0))
                .draw()?;
            for (i, e) in list.iter().enumerate() {
                // Input names left of the axis, right-aligned at the bar's centre.
                let (px, py) = chart.backend_coord(&(-reach, n as f64 - i as f64 - 0.5));
                let style = font(15.0).pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Right,
                    plotters::style::text_anchor::VPos::Center,
                ));
                let (ox, oy) = panel.get_base_pixel();
                panel.draw(&Text::new(names[i].clone(), (px - ox - 8, py - oy), style))?;
                let top = n as f64 - i as f64 - 0.15;
                let bottom = n as f64 - i as f64 - 0.85;
                for (v, color) in [(e.low, LOW_COLOR), (e.high, HIGH_COLOR)] {
                    let x = pct(e, v);
                    chart.draw_series(std::iter::once(Rectangle::new(
                        [(0.0, bottom), (x, top)],
                        color.mix(0.8).filled(),
                    )))?;
                }
            }
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, 0.0), (0.0, n as f64)],
                BLACK.stroke_width(1),
            )))?;
            if !none.is_empty() {
                let (ox, oy) = panel.get_base_pixel();
                let (px, py) =
                    chart.backend_coord(&(-reach, if list.is_empty() { 0.5 } else { 0.0 }));
                let text = format!(
                    "no effect (within {:e} of the mean): {}",
                    tripsim::study::sweep::NOISE_RELATIVE,
                    none.join(", ")
                );
                let style = font(15.0).pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Bottom,
                ));
                panel.draw(&Text::new(text, (px - ox + 8, py - oy - 4), style))?;
            }
        }
        // Legend, top right of the first panel.
        let legend = [("low end", LOW_COLOR), ("high end", HIGH_COLOR)];
        for (k, (text, color)) in legend.iter().enumerate() {
            let y = 12 + 22 * k as i32;
            root.draw(&Rectangle::new(
                [(WIDTH as i32 - 150, y), (WIDTH as i32 - 130, y + 14)],
                color.mix(0.8).filled(),
            ))?;
            root.draw(&Text::new(*text, (WIDTH as i32 - 122, y - 2), font(15.0)))?;
        }
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| anyhow::anyhow!("{e}"))
}
