//! `tripsim sweep`: the cases of a parameter sweep run in parallel, written as sweep.csv,
//! sweep.parquet and a tornado figure of each varied input's effect. The cases, the table
//! and the effects come from the library ([`tripsim::sweep`]); this file does the I/O.

use crate::output::{number, write_dir_atomically};
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;
use plotters::style::{FontStyle, TextStyle};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;
use tripsim::sweep::{self, Case, CaseResult, Cell, Column, Effect, Plan, Sampling, Vary};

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

pub struct SweepSpec<'a> {
    pub vary: &'a [String],
    pub samples: Option<usize>,
    pub seed: u64,
}

/// The plan of a sweep from its flags.
pub fn plan(spec: &SweepSpec) -> Result<Plan> {
    let varies = spec
        .vary
        .iter()
        .map(|v| Vary::parse(v))
        .collect::<Result<Vec<_>, _>>()?;
    let sampling = match spec.samples {
        Some(samples) => Sampling::LatinHypercube {
            samples,
            seed: spec.seed,
        },
        None => Sampling::Grid,
    };
    let plan = Plan { varies, sampling };
    // The number of cases is checked here, before any case is made.
    plan.case_count()?;
    Ok(plan)
}

pub fn sweep(input: &crate::Input, spec: &SweepSpec, out: &Path, allow_long: bool) -> Result<()> {
    let plan = plan(spec)?;
    let (base, name) = input.load()?;
    let text = input.text()?;
    let cases = plan.cases()?;
    let one = tripsim::workload::run(&base)
        .map_err(|e| anyhow::anyhow!("invalid scenario {name}: {e}"))?;
    crate::bounded(
        tripsim::workload::sweep(&one, cases.len(), rayon::current_num_threads()),
        allow_long,
    )?;
    let out = &crate::output::Target::new(out, input.scenario.as_deref())?;
    // Every case is validated before any runs: a bad value stops the sweep here.
    cases
        .par_iter()
        .try_for_each(|case| {
            sweep::case_scenario(&text, &input.set, case)
                .map(drop)
                .map_err(|e| describe(case, &e.to_string()))
        })
        .map_err(|e| anyhow::anyhow!("invalid case of {name}: {e}"))?;

    let started = Instant::now();
    let bar = ProgressBar::new(cases.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("sweep [{bar:40}] {pos}/{len} cases ({elapsed}, {eta} left)")
            .expect("static template")
            .progress_chars("=> "),
    );
    // Each worker keeps only its case's inputs and summary; rayon's indexed collect keeps
    // the case order.
    let results: Vec<CaseResult> = cases
        .par_iter()
        .map(|case| {
            let r = sweep::run_case(&text, &input.set, case);
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    let elapsed = started.elapsed();

    let table = sweep::table(&results);
    let effects: Vec<Vec<Effect>> = TORNADO_OUTPUTS
        .iter()
        .map(|(field, ..)| sweep::sensitivity(&plan, &results, field))
        .collect();
    write_dir_atomically(out, |dir| {
        write_csv(&dir.join("sweep.csv"), &table)?;
        crate::parquet_out::write_table(&dir.join("sweep.parquet"), &table)?;
        write_tornado(dir, &effects)
    })?;

    let failed: Vec<&CaseResult> = results.iter().filter(|r| r.outcome.is_err()).collect();
    outln!(
        "sweep of {name}: {} cases in {:.2} s ({:.2} ms per case, {} threads)",
        results.len(),
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e3 / results.len().max(1) as f64,
        rayon::current_num_threads()
    );
    out!("{}", effects_table(&effects));
    outln!(
        "wrote {}/ (sweep.csv, sweep.parquet, tornado.png, tornado.svg)",
        out.display()
    );
    if let Some(first) = failed.first() {
        anyhow::bail!(
            "{} of {} cases failed (their rows have an error and no outputs); first: {}",
            failed.len(),
            results.len(),
            describe(&first.case, first.outcome.as_ref().err().map_or("", |e| e))
        );
    }
    Ok(())
}

fn describe(case: &Case, reason: &str) -> String {
    format!(
        "case {} ({}): {reason}",
        case.index,
        case.overrides().join(" ")
    )
}

/// sweep.csv: one row per case, numbers in their shortest exact form (empty for NaN).
fn write_csv(path: &Path, table: &[Column]) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    w.write_record(table.iter().map(|c| c.name.as_str()))?;
    let rows = table.first().map_or(0, |c| c.cells.len());
    for i in 0..rows {
        w.write_record(table.iter().map(|c| match &c.cells[i] {
            Cell::Number(v) if v.is_nan() => String::new(),
            Cell::Number(v) => number(*v),
            Cell::Text(t) => t.clone(),
        }))?;
    }
    w.flush()?;
    Ok(())
}

/// The effects as a table: per output, each input's low and high end.
pub fn effects_table(effects: &[Vec<Effect>]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    for ((_, label, unit, scale), list) in TORNADO_OUTPUTS.iter().zip(effects) {
        let Some(first) = list.first() else { continue };
        let _ = writeln!(
            s,
            "{label}: mean {} {unit} over the cases",
            tripsim::units::format_number(first.baseline * scale)
        );
        for e in list {
            let pct = |v: f64| 100.0 * (v - e.baseline) / e.baseline;
            let _ = writeln!(
                s,
                "  {:<34} {:>14} -> {:<14} {:>10.4} -> {:<10.4} {unit} ({:+.2} % -> {:+.2} %)",
                e.input,
                e.low_label,
                e.high_label,
                e.low * scale,
                e.high * scale,
                pct(e.low),
                pct(e.high)
            );
        }
    }
    s
}

const WIDTH: u32 = 1200;
const PANEL_HEIGHT: u32 = 300;
const LOW_COLOR: RGBColor = RGBColor(31, 119, 180); // blue
const HIGH_COLOR: RGBColor = RGBColor(214, 39, 40); // red

/// tornado.png and tornado.svg: one panel per output, one bar per varied input from its
/// low end's effect to its high end's, in percent of the mean over all cases, largest
/// swing on top.
fn write_tornado(dir: &Path, effects: &[Vec<Effect>]) -> Result<()> {
    crate::plot::register_fonts()?;
    let height = PANEL_HEIGHT * TORNADO_OUTPUTS.len() as u32;
    let png = dir.join("tornado.png");
    draw_tornado(
        BitMapBackend::new(&png, (WIDTH, height)).into_drawing_area(),
        effects,
    )
    .with_context(|| format!("cannot write {}", png.display()))?;
    let svg = dir.join("tornado.svg");
    draw_tornado(
        SVGBackend::new(&svg, (WIDTH, height)).into_drawing_area(),
        effects,
    )
    .with_context(|| format!("cannot write {}", svg.display()))
}

fn draw_tornado<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    effects: &[Vec<Effect>],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let draw = || -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
        root.fill(&WHITE)?;
        let font = |size: f64| TextStyle::from(("sans-serif", size).into_font());
        let panels = root.split_evenly((TORNADO_OUTPUTS.len(), 1));
        for (((_, label, unit, scale), list), panel) in
            TORNADO_OUTPUTS.iter().zip(effects).zip(panels)
        {
            let mut list: Vec<&Effect> = list
                .iter()
                .filter(|e| e.low.is_finite() && e.high.is_finite() && e.baseline != 0.0)
                .collect();
            list.sort_by(|a, b| (b.high - b.low).abs().total_cmp(&(a.high - a.low).abs()));
            let pct = |e: &Effect, v: f64| 100.0 * (v - e.baseline) / e.baseline;
            let reach = list
                .iter()
                .flat_map(|e| [pct(e, e.low).abs(), pct(e, e.high).abs()])
                .fold(0.0f64, f64::max);
            let reach = if reach > 0.0 { reach * 1.15 } else { 1.0 };
            let baseline = list.first().map_or(f64::NAN, |e| e.baseline * scale);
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
