//! Figures of a trip (PNG and SVG): the true hook load and the weight indicator's reading
//! over the trip, hook load against bit depth with the static pick-up and slack-off lines
//! with the mud's drag at each stand's cruise speed and without it (the "broomstick"), the equivalent mud weight at the bit against bit depth inside the
//! pore-fracture window, and the trip speed against bit depth with the envelope.
//!
//! The axes here are x-y charts whose x may go back and forth (bit depth over a trip), so
//! they are drawn by this module rather than the time-series figure of `chart.rs`; the
//! fonts and sizes are the same.

use anyhow::{anyhow, Context, Result};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use tripsim::scenario::trip::TripDirection;
use tripsim::scenario::Scenario;
use tripsim::study::trip::plan::static_loads;
use tripsim::study::trip::run::steady_mud_drag_n;
use tripsim::study::trip::TripRun;
use tripsim::GRAVITY_M_S2;

const WIDTH: u32 = 1200;
const HEIGHT: u32 = 700;
const BLUE: RGBColor = RGBColor(31, 119, 180);
const RED: RGBColor = RGBColor(214, 39, 40);
const GREEN: RGBColor = RGBColor(44, 160, 44);
const PURPLE: RGBColor = RGBColor(148, 103, 189);
const ORANGE: RGBColor = RGBColor(230, 120, 0);
const GREY: RGBColor = RGBColor(120, 120, 120);
/// Most points of a drawn line: a longer series is thinned to the least and largest value
/// of each of this many slices, which keeps every peak.
const MAX_POINTS: usize = 4000;

/// How a series is drawn.
#[derive(Clone, Copy, PartialEq)]
enum Style {
    Line,
    Dashed,
    Dots,
}

struct Series {
    points: Vec<(f64, f64)>,
    label: String,
    color: RGBColor,
    style: Style,
}

struct Chart<'a> {
    stem: &'a str,
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    series: Vec<Series>,
}

/// The least and largest point of each slice of a long series, in order.
fn thin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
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

fn range(values: impl Iterator<Item = f64>) -> Result<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return Err(anyhow!("no finite value to plot"));
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1.0) * 0.05
    };
    Ok((lo - pad, hi + pad))
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, c: &Chart) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |err: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing failed: {err:?}");
    root.fill(&WHITE).map_err(e)?;
    let (x0, x1) = range(c.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)))?;
    let (y0, y1) = range(c.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)))?;
    // Room above the data for the legend.
    let legend_rows = c.series.len() as f64;
    let y1 = y1 + (y1 - y0) * (0.045 * legend_rows).min(0.6);
    let title = FontDesc::new(FontFamily::SansSerif, 30.0, FontStyle::Bold).color(&BLACK);
    let mut chart = ChartBuilder::on(&root)
        .margin(14)
        .caption(c.title, title)
        .x_label_area_size(60)
        .y_label_area_size(110)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(c.x_label)
        .y_desc(c.y_label)
        .x_labels(12)
        .y_labels(10)
        .label_style(("sans-serif", 20).into_font())
        .axis_desc_style(("sans-serif", 22).into_font())
        .bold_line_style(BLACK.mix(0.12))
        .light_line_style(BLACK.mix(0.04))
        .max_light_lines(4)
        .draw()
        .map_err(e)?;
    for s in &c.series {
        let color = s.color;
        let style = ShapeStyle::from(&color).stroke_width(2);
        let pts = thin(&s.points);
        let anno = match s.style {
            Style::Line => chart
                .draw_series(
                    pts.windows(2)
                        .map(|w| PathElement::new(vec![w[0], w[1]], style)),
                )
                .map_err(e)?,
            Style::Dashed => chart
                .draw_series(DashedLineSeries::new(pts.iter().copied(), 12, 7, style))
                .map_err(e)?,
            Style::Dots => chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
                .map_err(e)?,
        };
        let st = s.style;
        anno.label(s.label.as_str()).legend(move |(x, y)| {
            let path: DynElement<DB, (i32, i32)> = match st {
                Style::Dots => Circle::new((x + 19, y), 4, color.filled()).into_dyn(),
                Style::Dashed => {
                    DashedPathElement::new(vec![(x, y), (x + 38, y)], 9, 5, style).into_dyn()
                }
                Style::Line => PathElement::new(vec![(x, y), (x + 38, y)], style).into_dyn(),
            };
            path
        });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .margin(10)
        .legend_area_size(48)
        .label_font(("sans-serif", 20).into_font())
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

fn write(dir: &Path, c: &Chart) -> Result<()> {
    super::chart::register_fonts()?;
    let png = dir.join(format!("{}.png", c.stem));
    draw(
        BitMapBackend::new(&png, (WIDTH, HEIGHT)).into_drawing_area(),
        c,
    )
    .with_context(|| format!("cannot write {}", png.display()))?;
    let svg = dir.join(format!("{}.svg", c.stem));
    draw(
        SVGBackend::new(&svg, (WIDTH, HEIGHT)).into_drawing_area(),
        c,
    )
    .with_context(|| format!("cannot write {}", svg.display()))?;
    Ok(())
}

/// The trip's four figures into `dir`.
pub fn write_figures(dir: &Path, s: &Scenario, run: &TripRun) -> Result<()> {
    let (d_lo, d_hi) = (
        run.plan.trip.from_m.min(run.plan.trip.to_m),
        run.plan.trip.from_m.max(run.plan.trip.to_m),
    );
    write(dir, &hook_load_chart(run))?;
    write(dir, &broomstick_chart(s, run, d_lo, d_hi))?;
    write(dir, &emw_chart(s, run, d_lo, d_hi))?;
    write(dir, &trip_speed_chart(s, run, d_lo, d_hi)?)
}

/// A series of the figures.
fn series(points: Vec<(f64, f64)>, label: &str, color: RGBColor, style: Style) -> Series {
    Series {
        points,
        label: label.to_string(),
        color,
        style,
    }
}

const KN: f64 = 1e-3;

/// The true hook load and the weight indicator's reading over the whole trip.
fn hook_load_chart(run: &TripRun) -> Chart<'static> {
    let tr = &run.trace;
    let kn = KN;
    let over_time = |values: &[f64]| -> Vec<(f64, f64)> {
        tr.t_s
            .iter()
            .zip(values)
            .map(|(&t, &f)| (t / 3600.0, f * kn))
            .collect()
    };
    Chart {
        stem: "hook_load",
        title: "Hook load over the trip (in the slips the block alone)",
        x_label: "trip time [h]",
        y_label: "hook load [kN]",
        series: vec![
            series(
                over_time(&tr.weight_indicator_n),
                "weight indicator (dead line x n)",
                ORANGE,
                Style::Line,
            ),
            series(
                over_time(&tr.hook_load_n),
                "hook load (true)",
                BLUE,
                Style::Line,
            ),
        ],
    }
}

/// The cruise speed of the stand whose bit depths are nearest `depth_m`, m/s.
fn cruise_speed_near(run: &TripRun, depth_m: f64) -> f64 {
    run.stands
        .iter()
        .min_by(|a, b| {
            let d = |r: &tripsim::study::trip::StandResult| {
                let (lo, hi) = (
                    r.bit_start_m.min(r.bit_end_m),
                    r.bit_start_m.max(r.bit_end_m),
                );
                (lo - depth_m).max(depth_m - hi).max(0.0)
            };
            d(a).total_cmp(&d(b))
        })
        .map_or(0.0, |r| r.cruise_speed_m_s)
}

/// The broomstick: the true hook load against bit depth between `d_lo` and `d_hi`, static
/// pick-up and slack-off lines for three friction factors with the mud's steady drag at
/// the cruise speed of the stand at each depth ([`steady_mud_drag_n`]), and the
/// scenario's friction factor without it.
fn broomstick_chart(s: &Scenario, run: &TripRun, d_lo: f64, d_hi: f64) -> Chart<'static> {
    let tr = &run.trace;
    let kn = KN;
    let moving: Vec<(f64, f64)> = (0..tr.len())
        .filter(|&i| !tr.slips[i])
        .map(|i| (tr.bit_depth_m[i], tr.hook_load_n[i] * kn))
        .collect();
    let cruise: Vec<(f64, f64)> = run
        .stands
        .iter()
        .filter_map(|r| {
            r.cruise_hook_load_n
                .map(|f| (0.5 * (r.bit_start_m + r.bit_end_m), f * kn))
        })
        .collect();
    let indicator: Vec<(f64, f64)> = run
        .stands
        .iter()
        .filter_map(|r| {
            r.cruise_weight_indicator_n
                .map(|f| (0.5 * (r.bit_start_m + r.bit_end_m), f * kn))
        })
        .collect();
    let depths: Vec<f64> = (0..=50)
        .map(|k| d_lo + (d_hi - d_lo) * k as f64 / 50.0)
        .collect();
    let mu = s.friction.kinetic_coefficient;
    let mut broom = vec![
        series(moving, "hook load (true) while moving", GREY, Style::Line),
        series(
            cruise,
            "mean hook load (true) at cruise, per stand",
            BLUE,
            Style::Dots,
        ),
        series(
            indicator,
            "weight indicator (dead line x n) at cruise, per stand",
            ORANGE,
            Style::Dots,
        ),
    ];
    let drag: Vec<f64> = depths
        .iter()
        .map(|&d| steady_mud_drag_n(s, d, cruise_speed_near(run, d)))
        .collect();
    let factors = [(mu - 0.1).max(0.0), mu, mu + 0.1];
    let colors = [GREEN, RED, PURPLE];
    for (f, color) in factors.iter().zip(colors) {
        let pu: Vec<(f64, f64)> = depths
            .iter()
            .zip(&drag)
            .map(|(&d, &m)| (d, (static_loads(s, d, *f).pick_up_n + m) * kn))
            .collect();
        let so: Vec<(f64, f64)> = depths
            .iter()
            .zip(&drag)
            .map(|(&d, &m)| (d, (static_loads(s, d, *f).slack_off_n - m) * kn))
            .collect();
        let f_name = friction_name(s, *f);
        broom.push(series(
            pu,
            &format!("pick-up, friction {f_name}, mud drag at cruise"),
            color,
            Style::Dashed,
        ));
        broom.push(series(
            so,
            &format!("slack-off, friction {f_name}, mud drag at cruise"),
            color,
            Style::Line,
        ));
    }
    let no_drag = |pick_up: bool| -> Vec<(f64, f64)> {
        depths
            .iter()
            .map(|&d| {
                let l = static_loads(s, d, mu);
                (d, if pick_up { l.pick_up_n } else { l.slack_off_n } * kn)
            })
            .collect()
    };
    broom.push(series(
        no_drag(true),
        &format!(
            "static pick-up, friction {}, no mud drag",
            friction_name(s, mu)
        ),
        GREY,
        Style::Dashed,
    ));
    broom.push(series(
        no_drag(false),
        &format!(
            "static slack-off, friction {}, no mud drag",
            friction_name(s, mu)
        ),
        GREY,
        Style::Dots,
    ));
    let hanging: Vec<(f64, f64)> = depths
        .iter()
        .map(|&d| (d, static_loads(s, d, 0.0).hanging_n * kn))
        .collect();
    broom.push(series(
        hanging,
        "hanging, no friction",
        ORANGE,
        Style::Dashed,
    ));
    Chart {
        stem: "broomstick",
        title: "Hook load (true) against bit depth, pick-up and slack-off lines",
        x_label: "bit depth [m]",
        y_label: "hook load [kN]",
        series: broom,
    }
}

/// The broomstick's name of the friction `f` of [`static_loads`]: the factor itself in a
/// straight hole, along a survey the cased/open-hole pair it scales (`friction.cased`,
/// `friction.open_hole` times f / `friction.kinetic`).
fn friction_name(s: &Scenario, f: f64) -> String {
    let k = s.friction.kinetic_coefficient;
    match &s.well.survey {
        Some(_) if k > 0.0 => format!(
            "cased/open {:.2}/{:.2}",
            s.friction.cased_coefficient * f / k,
            s.friction.open_hole_coefficient * f / k
        ),
        _ => format!("{f:.2}"),
    }
}

/// EMW at the bit against bit depth, inside the window.
fn emw_chart(s: &Scenario, run: &TripRun, d_lo: f64, d_hi: f64) -> Chart<'static> {
    let tr = &run.trace;
    let emw: Vec<(f64, f64)> = (0..tr.len())
        .map(|i| (tr.bit_depth_m[i], tr.emw_kg_m3[i]))
        .collect();
    let (e_lo, e_hi) = emw
        .iter()
        .fold((s.mud.density_kg_m3, s.mud.density_kg_m3), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    let mut window = vec![series(emw, "EMW at the bit", BLUE, Style::Line)];
    // The window is the formation's: drawn only over the exposed open hole (shoe to hole
    // depth), where the verdict checks it, as EMWs of the edges the library computes (a
    // pressure profile's edges are linear in pressure, not in EMW: sampled finely).
    let well = &s.well;
    let w = tripsim::mud::window::FormationWindow::of(well);
    let (top, bottom) = (w.top_m, w.bottom_m);
    let cos_i = well.inclination_rad.cos();
    let margin = well.trip_margin_kg_m3;
    let n = 200;
    let depths: Vec<f64> = (0..=n)
        .map(|k| top + (bottom - top) * k as f64 / n as f64)
        .filter(|&md| md > 0.0)
        .collect();
    // The lower (pore + margin) or upper (fracture - margin) edge as EMWs, shifted by
    // `shift` (the margin put back for the pore and fracture pressures themselves).
    let edge = |lower: bool, shift: f64| {
        depths
            .iter()
            .filter_map(|&md| {
                let (lo, hi) = w.edges_at(md);
                let pa = if lower { lo } else { hi };
                pa.map(|pa| (md, pa / (GRAVITY_M_S2 * md * cos_i) + shift))
            })
            .collect::<Vec<_>>()
    };
    if w.has_lower() {
        window.push(series(
            edge(true, -margin),
            "pore pressure (open hole)",
            RED,
            Style::Line,
        ));
        window.push(series(
            edge(true, 0.0),
            "pore + trip margin (open hole)",
            RED,
            Style::Dashed,
        ));
    }
    if w.has_upper() {
        window.push(series(
            edge(false, margin),
            "fracture pressure (open hole)",
            PURPLE,
            Style::Line,
        ));
        window.push(series(
            edge(false, 0.0),
            "fracture - trip margin (open hole)",
            PURPLE,
            Style::Dashed,
        ));
    }
    if well.casing_shoe_depth_m > 0.0 {
        let shoe = well.casing_shoe_depth_m;
        window.push(series(
            vec![(shoe, e_lo), (shoe, e_hi)],
            "casing shoe: no formation exposed above it",
            GREY,
            Style::Line,
        ));
    }
    window.push(series(
        vec![(d_lo, s.mud.density_kg_m3), (d_hi, s.mud.density_kg_m3)],
        "mud density",
        GREY,
        Style::Dashed,
    ));
    Chart {
        stem: "emw",
        title: "EMW at the bit against bit depth; the window over the open hole",
        x_label: "bit depth [m]",
        y_label: "EMW [kg/m3]",
        series: window,
    }
}

/// Trip speed against bit depth with the envelope.
fn trip_speed_chart(s: &Scenario, run: &TripRun, d_lo: f64, d_hi: f64) -> Result<Chart<'static>> {
    let tr = &run.trace;
    let well = &s.well;
    let sign = run.plan.trip.direction.sign();
    let speed: Vec<(f64, f64)> = (0..tr.len())
        .filter(|&i| !tr.slips[i])
        .map(|i| (tr.bit_depth_m[i], sign * tr.bit_speed_m_s[i]))
        .collect();
    let cruise_speed: Vec<(f64, f64)> = run
        .stands
        .iter()
        .flat_map(|r| {
            [
                (r.bit_start_m, r.cruise_speed_m_s),
                (r.bit_end_m, r.cruise_speed_m_s),
            ]
        })
        .collect();
    let mut sp = vec![
        series(
            speed,
            "bit speed (in the trip's direction)",
            BLUE,
            Style::Line,
        ),
        series(
            cruise_speed,
            "cruise block speed of each stand",
            GREEN,
            Style::Line,
        ),
    ];
    if well.has_pore_pressure() && well.has_fracture_pressure() {
        let env = tripsim::mud::envelope::envelope(s.wellbore(), 30.0)
            .map_err(|e| anyhow!("envelope: {e}"))?;
        let pts: Vec<(f64, f64)> = env
            .rows
            .iter()
            .filter(|r| r.bit_depth_m >= d_lo - 30.0 && r.bit_depth_m <= d_hi + 30.0)
            .map(|r| {
                (
                    r.bit_depth_m,
                    match run.plan.trip.direction {
                        TripDirection::Out => r.max_pull_speed_m_s,
                        TripDirection::In => r.max_run_speed_m_s,
                    },
                )
            })
            .collect();
        sp.push(series(
            pts,
            "trip-speed envelope (steady, window edge)",
            RED,
            Style::Dashed,
        ));
    }
    Ok(Chart {
        stem: "trip_speed",
        title: "Trip speed against bit depth",
        x_label: "bit depth [m]",
        y_label: "speed [m/s]",
        series: sp,
    })
}
