//! Figures as planners read them (PNG and SVG): one or more panels stacked over a shared
//! horizontal axis, each with its legend in a column to the right of the data (never over
//! it), shaded intervals (the connections of a trip, the string in the slips), and depth
//! down the vertical axis where the vertical axis is a depth (the industry's convention
//! for broomsticks, EMW and pressure profiles).

use anyhow::{anyhow, Context, Result};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;

pub const BLUE: RGBColor = RGBColor(31, 119, 180);
pub const RED: RGBColor = RGBColor(214, 39, 40);
pub const GREEN: RGBColor = RGBColor(44, 160, 44);
pub const PURPLE: RGBColor = RGBColor(148, 103, 189);
pub const ORANGE: RGBColor = RGBColor(230, 120, 0);
pub const GREY: RGBColor = RGBColor(120, 120, 120);
pub const BROWN: RGBColor = RGBColor(140, 86, 75);
pub const BLACKISH: RGBColor = RGBColor(30, 30, 30);
/// The shading of intervals (connections: the string in the slips).
const BAND: RGBColor = RGBColor(225, 225, 225);

/// Width of the legend column right of the data, pixels.
const LEGEND_W: u32 = 400;
/// Characters of a legend line before it wraps.
const LEGEND_CHARS: usize = 40;
/// Most points of a drawn line: a longer series is thinned to the least and largest value
/// of each of this many slices (in order), which keeps every peak.
const MAX_POINTS: usize = 6000;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    /// A thin line (1 px): a chart recorder's pen.
    Thin,
    Dashed,
    Dots,
}

pub struct Series {
    /// (horizontal, vertical) in the units of the axes; with [`Panel::depth_down`], the
    /// vertical value is the depth (positive down).
    pub points: Vec<(f64, f64)>,
    pub label: String,
    pub color: RGBColor,
    pub style: Style,
}

pub fn series(points: Vec<(f64, f64)>, label: &str, color: RGBColor, style: Style) -> Series {
    Series {
        points,
        label: label.to_string(),
        color,
        style,
    }
}

/// One panel: its vertical axis and series.
pub struct Panel {
    pub y_label: String,
    pub series: Vec<Series>,
    /// Depth down: the vertical axis grows downwards from its least value at the top.
    pub depth_down: bool,
}

pub struct Plot<'a> {
    pub stem: String,
    pub title: String,
    pub x_label: String,
    pub panels: Vec<Panel>,
    /// Horizontal intervals shaded in every panel, with the legend text of the shading.
    pub bands: Vec<(f64, f64)>,
    pub band_label: &'a str,
    /// Tick labels of the horizontal axis as clock time (h:mm) of a value in hours.
    pub clock_hours: bool,
    /// Fixed horizontal range (else the data's).
    pub x_range: Option<(f64, f64)>,
    pub size: (u32, u32),
}

/// The least and largest point of each slice of a long series, in order.
pub fn thin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= MAX_POINTS {
        return points.to_vec();
    }
    let slices = MAX_POINTS / 2;
    let per = points.len().div_ceil(slices);
    let mut out = Vec::with_capacity(2 * slices + 1);
    for chunk in points.chunks(per) {
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[lo].1 {
                lo = i;
            }
            if p.1 > chunk[hi].1 {
                hi = i;
            }
        }
        let (a, b) = (lo.min(hi), lo.max(hi));
        out.push(chunk[a]);
        if b != a {
            out.push(chunk[b]);
        }
    }
    out
}

/// Padded range of the finite values.
fn range(values: impl Iterator<Item = f64>, pad: f64) -> Result<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return Err(anyhow!("no finite value to plot"));
    }
    let p = if hi > lo {
        pad * (hi - lo)
    } else {
        lo.abs().max(1.0) * 0.05
    };
    Ok((lo - p, hi + p))
}

/// A legend text broken into lines of at most [`LEGEND_CHARS`] characters at spaces.
fn wrap(text: &str) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > LEGEND_CHARS {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// "h:mm" of a time in hours, "h:mm:ss" when it is not a whole minute (a tick is labelled
/// with its own time, never a rounded one).
fn clock(h: f64) -> String {
    let seconds = (h * 3600.0).round() as i64;
    let sign = if seconds < 0 { "-" } else { "" };
    let s = seconds.abs();
    if s % 60 == 0 {
        format!("{sign}{}:{:02}", s / 3600, s / 60 % 60)
    } else {
        format!("{sign}{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    }
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, p: &Plot) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing failed: {err:?}");
    root.fill(&WHITE).map_err(e)?;
    let title = FontDesc::new(FontFamily::SansSerif, 28.0, FontStyle::Bold).color(&BLACK);
    let body = root
        .margin(10, 0, 0, 0)
        .titled(&p.title, title)
        .map_err(e)?;
    let (w, _) = body.dim_in_pixel();
    let (data, legend) = body.split_horizontally(w.saturating_sub(LEGEND_W));
    let (x0, x1) = match p.x_range {
        Some(r) => r,
        None => range(
            p.panels
                .iter()
                .flat_map(|pa| pa.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))),
            0.02,
        )?,
    };
    let n = p.panels.len().max(1);
    let panels = data.split_evenly((n, 1));
    let legends = legend.split_evenly((n, 1));
    for (k, (area, pa)) in panels.iter().zip(&p.panels).enumerate() {
        let last = k + 1 == n;
        let (mut y0, y1) = range(
            pa.series.iter().flat_map(|s| s.points.iter().map(|q| q.1)),
            0.05,
        )?;
        // A depth axis starts at the surface when the data do not go above it.
        let shallowest = pa
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|q| q.1))
            .fold(f64::INFINITY, f64::min);
        if pa.depth_down && shallowest >= 0.0 {
            y0 = y0.max(0.0);
        }
        // Depth down: the vertical coordinate is -depth, labelled as the depth.
        let (c0, c1) = if pa.depth_down { (-y1, -y0) } else { (y0, y1) };
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(24)
            .x_label_area_size(if last { 60 } else { 30 })
            .y_label_area_size(100)
            .build_cartesian_2d(x0..x1, c0..c1)
            .map_err(e)?;
        let x_fmt = |v: &f64| {
            if p.clock_hours {
                clock(*v)
            } else {
                tick(*v, x1 - x0)
            }
        };
        let y_fmt = |v: &f64| {
            if pa.depth_down {
                tick(-*v, c1 - c0)
            } else {
                tick(*v, c1 - c0)
            }
        };
        let mut mesh = chart.configure_mesh();
        mesh.y_desc(pa.y_label.as_str())
            .x_labels(12)
            .y_labels(if n > 2 { 6 } else { 10 })
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style(("sans-serif", 18).into_font())
            .axis_desc_style(("sans-serif", 20).into_font())
            .bold_line_style(BLACK.mix(0.12))
            .light_line_style(BLACK.mix(0.04))
            .max_light_lines(4);
        if last {
            mesh.x_desc(p.x_label.as_str());
        }
        mesh.draw().map_err(e)?;
        for &(a, b) in &p.bands {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a.max(x0), c0), (b.min(x1), c1)],
                    BAND.filled(),
                )))
                .map_err(e)?;
        }
        for s in &pa.series {
            let pts: Vec<(f64, f64)> = thin(&s.points)
                .into_iter()
                .map(|(x, y)| (x, if pa.depth_down { -y } else { y }))
                .collect();
            let style = ShapeStyle::from(&s.color).stroke_width(match s.style {
                Style::Thin => 1,
                _ => 2,
            });
            match s.style {
                Style::Line | Style::Thin => chart
                    .draw_series(
                        pts.windows(2)
                            .map(|q| PathElement::new(vec![q[0], q[1]], style)),
                    )
                    .map_err(e)?,
                Style::Dashed => chart
                    .draw_series(DashedLineSeries::new(pts.iter().copied(), 12, 7, style))
                    .map_err(e)?,
                Style::Dots => chart
                    .draw_series(pts.iter().map(|&q| Circle::new(q, 3, s.color.filled())))
                    .map_err(e)?,
            };
        }
        let mut entries: Vec<(Option<(RGBColor, Style)>, &str)> = pa
            .series
            .iter()
            .filter(|s| !s.label.is_empty())
            .map(|s| (Some((s.color, s.style)), s.label.as_str()))
            .collect();
        if !p.bands.is_empty() && k == 0 {
            entries.push((None, p.band_label));
        }
        draw_legend(&legends[k], &entries).map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// A tick label with the decimals its axis span needs.
fn tick(v: f64, span: f64) -> String {
    let d = if span >= 50.0 {
        0
    } else if span >= 5.0 {
        1
    } else if span >= 0.5 {
        2
    } else {
        3
    };
    let v = if v.abs() < span * 1e-9 { 0.0 } else { v };
    format!("{v:.d$}")
}

/// The legend of a panel in its column: a line sample (or a shaded box) and the text.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(Option<(RGBColor, Style)>, &str)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 17).into_font().color(&BLACK);
    let mut y = 18;
    for (sample, text) in entries {
        let (x0, x1) = (8, 48);
        match sample {
            Some((color, style)) => {
                let st =
                    ShapeStyle::from(color).stroke_width(if *style == Style::Thin { 1 } else { 2 });
                match style {
                    Style::Dots => area.draw(&Circle::new((28, y), 4, color.filled()))?,
                    Style::Dashed => {
                        area.draw(&DashedPathElement::new(vec![(x0, y), (x1, y)], 9, 5, st))?
                    }
                    _ => area.draw(&PathElement::new(vec![(x0, y), (x1, y)], st))?,
                }
            }
            None => area.draw(&Rectangle::new([(x0, y - 7), (x1, y + 7)], BAND.filled()))?,
        }
        let lines = wrap(text);
        for (i, line) in lines.iter().enumerate() {
            area.draw(&Text::new(
                line.clone(),
                (x1 + 8, y - 9 + 20 * i as i32),
                font.clone(),
            ))?;
        }
        y += 26 + 20 * (lines.len().max(1) as i32 - 1);
    }
    Ok(())
}

/// Write DIR/<stem>.png and DIR/<stem>.svg.
pub fn write(dir: &Path, p: &Plot) -> Result<()> {
    super::chart::register_fonts()?;
    let png = dir.join(format!("{}.png", p.stem));
    draw(BitMapBackend::new(&png, p.size).into_drawing_area(), p)
        .with_context(|| format!("cannot write {}", png.display()))?;
    let svg = dir.join(format!("{}.svg", p.stem));
    draw(SVGBackend::new(&svg, p.size).into_drawing_area(), p)
        .with_context(|| format!("cannot write {}", svg.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legend_lines_wrap_at_spaces() {
        let lines = wrap("weight indicator (dead line x n) at cruise, per stand");
        assert_eq!(
            lines,
            ["weight indicator (dead line x n) at", "cruise, per stand"]
        );
        assert!(wrap("").is_empty());
    }

    #[test]
    fn clock_time_of_hours() {
        assert_eq!(clock(0.0), "0:00");
        assert_eq!(clock(1.5), "1:30");
        assert_eq!(clock(10.0 + 59.6 / 60.0), "10:59:36");
        // A tick 0.02 h apart is 72 s: labelled as such, not as 0:01.
        assert_eq!(clock(0.02), "0:01:12");
        assert_eq!(clock(0.5), "0:30");
    }
}
