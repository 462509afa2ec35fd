//! report.html: one self-contained page per `run` and `trip` folder, to open in a browser
//! and share. It holds the window verdict, the headline numbers in SI and field units, for
//! a trip the stands table (sortable), and interactive charts drawn by uPlot (MIT licence,
//! vendored in `assets/uplot/` and embedded here, so the page loads nothing from a
//! network).
//!
//! The charts' data are embedded as JSON in a `<script type="application/json">` block,
//! every `<` written `\u003c` so that no text in it (a scenario name holding
//! `</script>`) can end the block. The trace is thinned for the charts by
//! [`decimate`]: in each of a fixed number of time buckets (one per pixel of a chart as
//! wide as [`CHART_BUCKETS`]) it keeps the rows holding the least and the largest value of
//! every series, so that no peak of the trace is lost. A trip embeds the whole trip so
//! thinned, and each stand's rows thinned the same way on their own (at most
//! [`STAND_ROW_BUDGET`] rows over all stands), which the chart shows when zoomed into a
//! stand.
//!
//! Values are embedded in SI; the page converts them for display with the factors of
//! [`tripsim::units`], which it is given in the JSON (`units`), so that every conversion
//! factor has one source.

use super::csv::number;
use anyhow::{Context, Result};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;
use tripsim::mud::envelope::Verdict;
use tripsim::sim::results::Summary;
use tripsim::study::sweep::Cell;
use tripsim::study::trip::table::{stand_columns, trip_verdict};
use tripsim::study::trip::TripRun;
use tripsim::units::{FOOT_M, POUND_FORCE_N, PPG_KG_M3, PSI_PA};

/// The file's name in the output folder.
pub const REPORT_FILE: &str = "report.html";

/// Time buckets of the overview charts: one per pixel of a chart 1200 pixels wide.
pub const CHART_BUCKETS: usize = 1200;

/// Rows of a run's trace kept for its zoomed chart (the whole trace when it is shorter).
pub const DETAIL_BUCKETS: usize = 20_000;

/// Rows of the stands' own thinned series together: each stand gets
/// `STAND_ROW_BUDGET / stands` buckets (at least [`MIN_STAND_BUCKETS`], at most
/// [`CHART_BUCKETS`]).
pub const STAND_ROW_BUDGET: usize = 60_000;
pub const MIN_STAND_BUCKETS: usize = 200;

const UPLOT_JS: &str = include_str!("../../assets/uplot/uPlot.iife.min.js");
const UPLOT_CSS: &str = include_str!("../../assets/uplot/uPlot.min.css");
const REPORT_JS: &str = include_str!("../../assets/report/report.js");
const REPORT_CSS: &str = include_str!("../../assets/report/report.css");

/// A quantity's dimension as the report shows it: its SI and field display units, each a
/// symbol and the SI value of one of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dim {
    Force,
    Pressure,
    Length,
    Density,
    Speed,
    Time,
    /// A count or a text: no unit.
    None,
}

impl Dim {
    /// (SI symbol, factor, field symbol, factor, decimals SI, decimals field).
    fn units(self) -> (&'static str, f64, &'static str, f64, usize, usize) {
        match self {
            Dim::Force => ("kN", 1e3, "klbf", 1e3 * POUND_FORCE_N, 1, 1),
            Dim::Pressure => ("kPa", 1e3, "psi", PSI_PA, 1, 1),
            Dim::Length => ("m", 1.0, "ft", FOOT_M, 1, 1),
            Dim::Density => ("kg/m3", 1.0, "ppg", PPG_KG_M3, 1, 2),
            Dim::Speed => ("m/s", 1.0, "ft/min", FOOT_M / 60.0, 3, 1),
            Dim::Time => ("s", 1.0, "s", 1.0, 1, 1),
            Dim::None => ("", 1.0, "", 1.0, 0, 0),
        }
    }

    fn key(self) -> &'static str {
        match self {
            Dim::Force => "force",
            Dim::Pressure => "pressure",
            Dim::Length => "length",
            Dim::Density => "density",
            Dim::Speed => "speed",
            Dim::Time => "time",
            Dim::None => "none",
        }
    }

    /// The dimension of a column from its SI unit as the library's tables give it.
    fn of_unit(unit: &str) -> Self {
        match unit {
            "N" => Dim::Force,
            "Pa" => Dim::Pressure,
            "m" => Dim::Length,
            "kg/m3" => Dim::Density,
            "m/s" => Dim::Speed,
            "s" => Dim::Time,
            _ => Dim::None,
        }
    }

    /// `v` (SI) in the SI display unit, with its symbol.
    fn si(self, v: f64) -> String {
        let (u, f, _, _, d, _) = self.units();
        format!("{:.d$} {u}", v / f)
    }

    /// `v` (SI) in the field display unit, with its symbol.
    fn field(self, v: f64) -> String {
        let (_, _, u, f, _, d) = self.units();
        format!("{:.d$} {u}", v / f)
    }
}

/// The display units for the page's script: `{force: {si: ["kN", 1000, 1], field:
/// ["klbf", 4448.2, 1]}, ...}` (symbol, SI value of one, decimals).
fn units_json() -> Value {
    let mut map = serde_json::Map::new();
    for d in [
        Dim::Force,
        Dim::Pressure,
        Dim::Length,
        Dim::Density,
        Dim::Speed,
        Dim::Time,
        Dim::None,
    ] {
        let (su, sf, fu, ff, sd, fd) = d.units();
        map.insert(
            d.key().to_string(),
            json!({"si": [su, sf, sd], "field": [fu, ff, fd]}),
        );
    }
    Value::Object(map)
}

/// The rows of `t[range]` kept for a chart `buckets` pixels wide: `range` cut into
/// `buckets` equal spans of time, and in each the rows of the least and the largest value
/// of every series, plus the first and last row; in time order, each row once. A range of
/// at most `buckets` rows is kept whole. Every series' least and largest value over the
/// range is therefore among the rows kept, whatever the bucket count.
pub fn decimate(
    t: &[f64],
    series: &[&[f64]],
    range: std::ops::Range<usize>,
    buckets: usize,
) -> Vec<usize> {
    let (start, end) = (range.start, range.end.min(t.len()));
    if end <= start {
        return Vec::new();
    }
    if end - start <= buckets.max(1) {
        return (start..end).collect();
    }
    let (t0, t1) = (t[start], t[end - 1]);
    let span = (t1 - t0).max(f64::MIN_POSITIVE);
    let bucket_of = |i: usize| (((t[i] - t0) / span * buckets as f64) as usize).min(buckets - 1);
    let mut kept = vec![start, end - 1];
    let mut i = start;
    while i < end {
        let b = bucket_of(i);
        let mut j = i;
        while j < end && bucket_of(j) == b {
            j += 1;
        }
        for s in series {
            let (mut lo, mut hi) = (i, i);
            for k in i..j {
                if s[k] < s[lo] {
                    lo = k;
                }
                if s[k] > s[hi] {
                    hi = k;
                }
            }
            kept.extend([lo, hi]);
        }
        i = j;
    }
    kept.sort_unstable();
    kept.dedup();
    kept
}

/// A number for the JSON, rounded to `decimals` (1 ms, 1 N, 1 mm are far below a pixel).
fn rounded(v: f64, decimals: i32) -> Value {
    if !v.is_finite() {
        return Value::Null;
    }
    let p = 10f64.powi(decimals);
    let r = (v * p).round() / p;
    if decimals <= 0 {
        json!(r as i64)
    } else {
        json!(r)
    }
}

/// One series of a chart: its key in the data, label, dimension and JSON rounding.
struct Series<'a> {
    key: &'static str,
    label: &'static str,
    dim: Dim,
    decimals: i32,
    values: &'a [f64],
}

/// The rows `rows` of time `t` and `series` as a JSON object of arrays keyed as the
/// series (time as `t_s`).
fn columns(t: &[f64], series: &[Series], rows: &[usize]) -> Value {
    let mut map = serde_json::Map::new();
    map.insert(
        "t_s".into(),
        Value::Array(rows.iter().map(|&i| rounded(t[i], 3)).collect()),
    );
    for s in series {
        map.insert(
            s.key.into(),
            Value::Array(
                rows.iter()
                    .map(|&i| rounded(s.values[i], s.decimals))
                    .collect(),
            ),
        );
    }
    Value::Object(map)
}

fn series_json(series: &[Series]) -> Value {
    Value::Array(
        series
            .iter()
            .map(|s| json!({"key": s.key, "label": s.label, "dim": s.dim.key()}))
            .collect(),
    )
}

/// Escape text for HTML content and attribute values.
fn esc(text: &str) -> String {
    let mut o = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

/// JSON for a `<script type="application/json">` block: every `<` as `\u003c` (valid JSON
/// only inside strings, where `<` can only be), so that nothing in it closes the block.
fn script_json(v: &Value) -> String {
    v.to_string().replace('<', "\\u003c")
}

/// A headline row: label, the value in SI and in field units, and where or when.
struct Headline {
    label: String,
    si: String,
    field: String,
    note: String,
}

fn headline(label: &str, dim: Dim, v: f64, note: String) -> Headline {
    Headline {
        label: label.to_string(),
        si: dim.si(v),
        field: dim.field(v),
        note,
    }
}

/// The verdict box: its class (inside, outside, none), heading and lines.
struct VerdictBox {
    class: &'static str,
    heading: String,
    lines: Vec<String>,
}

/// A margin in both unit systems, e.g. "-35.2 kPa (-5.1 psi)".
fn margin_text(v: f64) -> String {
    format!("{} ({})", Dim::Pressure.si(v), Dim::Pressure.field(v))
}

fn depth_text(md: f64, tvd: f64) -> String {
    format!(
        "{:.1} m MD ({:.1} ft), {:.1} m TVD ({:.1} ft)",
        md,
        md / FOOT_M,
        tvd,
        tvd / FOOT_M
    )
}

/// The page around the parts: title, verdict, headline numbers, the charts' section, the
/// stands table, the data block and the scripts.
struct Page<'a> {
    kind: &'static str,
    title: String,
    subtitle: String,
    verdict: VerdictBox,
    headlines: Vec<Headline>,
    chart_heading: &'static str,
    chart_note: String,
    stand_options: Vec<(usize, String)>,
    stands_table: Option<String>,
    data: &'a Value,
}

fn render(page: &Page) -> String {
    let mut o = String::with_capacity(256 * 1024);
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<style>\n{UPLOT_CSS}\n{REPORT_CSS}</style>\n</head>\n\
         <body data-kind=\"{}\">\n<header>\n<h1>{}</h1>\n<p class=\"sub\">{}</p>\n\
         <div class=\"units\">units of the charts and the table: \
         <button type=\"button\" data-system=\"si\" class=\"on\">SI</button>\
         <button type=\"button\" data-system=\"field\">field</button></div>\n</header>\n",
        esc(&page.title),
        page.kind,
        esc(&page.title),
        esc(&page.subtitle),
    );
    let v = &page.verdict;
    let _ = writeln!(
        o,
        "<section id=\"verdict\" class=\"verdict {}\">\n<h2>{}</h2>",
        v.class,
        esc(&v.heading)
    );
    for l in &v.lines {
        let _ = writeln!(o, "<p>{}</p>", esc(l));
    }
    o.push_str("</section>\n<section>\n<h2>Headline numbers</h2>\n<table id=\"headline\">\n");
    o.push_str(
        "<thead><tr><th></th><th>SI</th><th>field</th><th>where, when</th></tr></thead>\n<tbody>\n",
    );
    for h in &page.headlines {
        let _ = writeln!(
            o,
            "<tr><th>{}</th><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&h.label),
            esc(&h.si),
            esc(&h.field),
            esc(&h.note)
        );
    }
    o.push_str("</tbody>\n</table>\n</section>\n");
    let _ = writeln!(
        o,
        "<section>\n<h2>{}</h2>\n<div class=\"controls\">",
        page.chart_heading
    );
    if !page.stand_options.is_empty() {
        o.push_str(
            "<label>zoom into stand <select id=\"stand-select\">\
             <option value=\"\">whole trip</option>",
        );
        for (n, text) in &page.stand_options {
            let _ = write!(o, "<option value=\"{n}\">{}</option>", esc(text));
        }
        o.push_str("</select></label> ");
    }
    o.push_str(
        "<button type=\"button\" id=\"reset-zoom\">whole range</button> \
         <span class=\"hint\">drag across the chart to zoom in; double-click to zoom out</span>\
         </div>\n<div id=\"chart-main\" class=\"chart\"></div>\n",
    );
    let _ = writeln!(
        o,
        "<p class=\"note\">{}</p>\n</section>",
        esc(&page.chart_note)
    );
    if let Some(t) = &page.stands_table {
        o.push_str(t);
    }
    let _ = write!(
        o,
        "<footer>Written by tripsim {}. Charts drawn with uPlot (MIT licence), embedded.</footer>\n\
         <script type=\"application/json\" id=\"tripsim-data\">{}</script>\n\
         <script>\n{UPLOT_JS}\n</script>\n<script>\n{REPORT_JS}</script>\n</body>\n</html>\n",
        env!("CARGO_PKG_VERSION"),
        script_json(page.data)
    );
    o
}

fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut o = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            o.push(',');
        }
        o.push(c);
    }
    o
}

fn write_page(dir: &Path, page: &Page) -> Result<()> {
    let path = dir.join(REPORT_FILE);
    std::fs::write(&path, render(page)).with_context(|| format!("cannot write {}", path.display()))
}

/// The verdict of a run from its window fields.
fn run_verdict(m: &Summary) -> VerdictBox {
    let Some(verdict) = m.window_verdict else {
        return VerdictBox {
            class: "none",
            heading: "Window: not checked".into(),
            lines: vec!["The scenario gives no pore or fracture pressure.".into()],
        };
    };
    let (class, heading) = match verdict {
        Verdict::Inside => ("inside", "Window: inside".to_string()),
        Verdict::BelowPorePlusMargin => (
            "outside",
            "Window: OUTSIDE, below pore pressure + trip margin (the well may flow)".into(),
        ),
        Verdict::AboveFractureMinusMargin => (
            "outside",
            "Window: OUTSIDE, above fracture pressure - trip margin (mud may be lost)".into(),
        ),
        Verdict::NoWindow => (
            "none",
            "Window: not checked (no pore or fracture pressure)".into(),
        ),
    };
    let mut lines = Vec::new();
    let at = |label: &str,
              v: Option<f64>,
              t: Option<f64>,
              md: Option<f64>,
              tvd: Option<f64>|
     -> Option<String> {
        Some(format!(
            "{label}: {} at {:.3} s, {}",
            margin_text(v?),
            t?,
            depth_text(md?, tvd?)
        ))
    };
    lines.extend(at(
        "least margin to pore pressure + trip margin (open hole)",
        m.min_pore_margin_pa,
        m.min_pore_margin_time_s,
        m.pore_critical_depth_m,
        m.pore_critical_tvd_m,
    ));
    lines.extend(at(
        "least margin to fracture pressure - trip margin (open hole)",
        m.max_fracture_excess_pa.map(|e| -e),
        m.max_fracture_excess_time_s,
        m.fracture_critical_depth_m,
        m.fracture_critical_tvd_m,
    ));
    VerdictBox {
        class,
        heading,
        lines,
    }
}

fn decimation_note(kept: usize, rows: usize, buckets: usize, extra: &str) -> String {
    format!(
        "The chart shows {} of the trace's {} rows: in each of {} equal spans of time (one per \
         pixel of a {}-pixel-wide chart) the rows holding the least and the largest value of \
         each curve are kept, so no peak is lost.{extra} The full trace is in the folder's \
         trace file.",
        thousands(kept),
        thousands(rows),
        thousands(buckets),
        buckets
    )
}

/// report.html of a run (`name`: the scenario).
pub(crate) fn write_run_report(
    dir: &Path,
    name: &str,
    scenario: &tripsim::scenario::Scenario,
    run: &tripsim::study::run::Run,
) -> Result<()> {
    use tripsim::study::run::Run;
    let m = match run {
        Run::TwoMass(sim) => &sim.summary,
        Run::Distributed(d) => &d.summary.run,
    };
    let tr = run.trace();
    let series = [Series {
        key: "hook_load_N",
        label: "hook load",
        dim: Dim::Force,
        decimals: 0,
        values: &tr.hook_load_n,
    }];
    let values: Vec<&[f64]> = series.iter().map(|s| s.values).collect();
    let overview = decimate(&tr.t_s, &values, 0..tr.len(), CHART_BUCKETS);
    let detail = decimate(&tr.t_s, &values, 0..tr.len(), DETAIL_BUCKETS);
    let data = json!({
        "kind": "run",
        "units": units_json(),
        "series": series_json(&series),
        "buckets": CHART_BUCKETS,
        "rows": tr.len(),
        "overview": columns(&tr.t_s, &series, &overview),
        "segments": [columns(&tr.t_s, &series, &detail)],
    });
    let t_note = |t: f64| format!("at {t:.3} s");
    let mut headlines = vec![
        headline(
            "hook load at rest",
            Dim::Force,
            m.static_hook_load_n,
            String::new(),
        ),
        headline(
            "peak hook load",
            Dim::Force,
            m.peak_hook_load_n,
            t_note(m.peak_hook_load_time_s),
        ),
        headline(
            "least hook load",
            Dim::Force,
            m.min_hook_load_n,
            String::new(),
        ),
        headline(
            "max swab pressure at the bit",
            Dim::Pressure,
            m.max_swab_pressure_pa,
            String::new(),
        ),
        headline(
            "max surge pressure at the bit",
            Dim::Pressure,
            m.max_surge_pressure_pa,
            String::new(),
        ),
        headline(
            "bottom-hole pressure, least",
            Dim::Pressure,
            m.min_bottom_hole_pressure_pa,
            String::new(),
        ),
        headline(
            "bottom-hole pressure, largest",
            Dim::Pressure,
            m.max_bottom_hole_pressure_pa,
            String::new(),
        ),
        headline(
            "EMW at the bit, least",
            Dim::Density,
            m.min_equivalent_mud_weight_kg_m3,
            String::new(),
        ),
        headline(
            "EMW at the bit, largest",
            Dim::Density,
            m.max_equivalent_mud_weight_kg_m3,
            String::new(),
        ),
        headline(
            "peak speed, top / BHA",
            Dim::Speed,
            m.peak_top_speed_m_s,
            String::new(),
        ),
        Headline {
            label: "static stretch of the string".into(),
            si: format!("{:.3} m", m.static_stretch_m),
            field: format!("{:.2} ft", m.static_stretch_m / FOOT_M),
            note: String::new(),
        },
    ];
    // The BHA's speed beside the top's in one row.
    if let Some(h) = headlines
        .iter_mut()
        .find(|h| h.label.starts_with("peak speed"))
    {
        h.si = format!("{} / {}", h.si, Dim::Speed.si(m.peak_bha_speed_m_s));
        h.field = format!("{} / {}", h.field, Dim::Speed.field(m.peak_bha_speed_m_s));
    }
    let page = Page {
        kind: "run",
        title: format!("tripsim run: {name}"),
        subtitle: format!(
            "{:.1} s simulated; {} model; bit at {:.0} m MD, hole {:.0} m; trace rows {}",
            scenario.solver.duration_s,
            match run {
                Run::TwoMass(_) => "two-mass",
                Run::Distributed(_) => "distributed",
            },
            scenario.well.bit_depth_m,
            scenario.well.hole_depth_m,
            thousands(tr.len())
        ),
        verdict: run_verdict(m),
        headlines,
        chart_heading: "Hook load against time",
        chart_note: decimation_note(
            overview.len(),
            tr.len(),
            CHART_BUCKETS,
            &format!(
                " Zoomed in, the chart draws up to {} buckets over the run.",
                thousands(DETAIL_BUCKETS)
            ),
        ),
        stand_options: Vec::new(),
        stands_table: None,
        data: &data,
    };
    write_page(dir, &page)
}

/// The stands table's columns: the library's stands-table name and the header; the unit
/// and its decimals follow from the column's SI unit ([`Dim::of_unit`]).
const STAND_COLUMNS: [(&str, &str); 17] = [
    ("stand", "stand"),
    ("bit_start_m", "bit from"),
    ("bit_end_m", "bit to"),
    ("stand_time_s", "stand time"),
    ("cruise_speed_m_s", "cruise speed"),
    ("speed_limit", "speed set by"),
    ("peak_hook_load_N", "peak hook load"),
    ("min_hook_load_N", "least hook load"),
    ("peak_weight_indicator_N", "peak weight indicator"),
    ("max_swab_Pa", "max swab"),
    ("max_surge_Pa", "max surge"),
    ("min_emw_kg_m3", "least EMW"),
    ("max_emw_kg_m3", "largest EMW"),
    ("window", "window"),
    ("min_pore_margin_Pa", "least margin to pore edge"),
    ("pore_critical_depth_m", "at depth"),
    ("max_fracture_excess_Pa", "excess over fracture edge"),
];

/// The stands table: one row per stand, the columns of [`STAND_COLUMNS`] from the
/// library's stands table (stands.csv's), each number cell with its SI value in `data-v`.
fn stands_table(run: &TripRun) -> String {
    let all = stand_columns(run);
    let cols: Vec<_> = STAND_COLUMNS
        .iter()
        .filter_map(|(name, header)| {
            all.iter()
                .find(|c| c.name == *name)
                .map(|c| (c, *header, Dim::of_unit(&c.unit)))
        })
        .collect();
    let mut o = String::from(
        "<section>\n<h2>Stands</h2>\n<p class=\"hint\">click a column's header to sort by it \
         (again to reverse)</p>\n<div class=\"scroll\"><table id=\"stands\" class=\"sortable\">\n<thead><tr>",
    );
    for (c, header, dim) in &cols {
        let unit = dim.units().0;
        let numeric = c.cells.iter().all(|x| matches!(x, Cell::Number(_)));
        let _ = write!(
            o,
            "<th data-col=\"{}\" data-dim=\"{}\" data-type=\"{}\">{}{}</th>",
            c.name,
            dim.key(),
            if numeric { "number" } else { "text" },
            esc(header),
            if unit.is_empty() {
                String::new()
            } else {
                format!(" <span class=\"unit\">[{}]</span>", esc(unit))
            }
        );
    }
    o.push_str("</tr></thead>\n<tbody>\n");
    for i in 0..run.stands.len() {
        let window = run.stands[i].below_pore_margin || run.stands[i].above_fracture_margin;
        o.push_str(if window {
            "<tr class=\"outside\">"
        } else {
            "<tr>"
        });
        for (c, _, dim) in &cols {
            match &c.cells[i] {
                Cell::Number(v) if v.is_finite() => {
                    let (_, f, _, _, d, _) = dim.units();
                    let _ = write!(o, "<td data-v=\"{}\">{:.d$}</td>", number(*v), v / f);
                }
                Cell::Number(_) => o.push_str("<td data-v=\"\"></td>"),
                Cell::Text(s) => {
                    let _ = write!(o, "<td>{}</td>", esc(s));
                }
            }
        }
        o.push_str("</tr>\n");
    }
    o.push_str("</tbody>\n</table></div>\n</section>\n");
    o
}

/// The verdict of a trip: inside or outside the window, the worst margins, their depth and
/// stand, and the stands outside.
fn trip_verdict_box(run: &TripRun) -> VerdictBox {
    let s = &run.summary;
    let (class, heading) = match trip_verdict(run) {
        "inside" if s.min_pore_margin.is_none() && s.max_fracture_excess.is_none() => (
            "none",
            "Window: not checked (no pore or fracture pressure)".to_string(),
        ),
        "inside" => ("inside", "Window: inside, every stand".to_string()),
        "below_pore_plus_margin" => (
            "outside",
            "Window: OUTSIDE, below pore pressure + trip margin (the well may flow)".into(),
        ),
        "above_fracture_minus_margin" => (
            "outside",
            "Window: OUTSIDE, above fracture pressure - trip margin (mud may be lost)".into(),
        ),
        _ => (
            "outside",
            "Window: OUTSIDE, below pore + margin and above fracture - margin".into(),
        ),
    };
    let mut lines = Vec::new();
    // The fracture side as a margin below the edge (the summary's excess, negated), so
    // that both read alike: positive inside the window, negative outside.
    let worst = |label: &str, w: &Option<tripsim::study::trip::run::WorstMargin>, sign: f64| {
        w.as_ref().map(|w| {
            format!(
                "{label}: {} in stand {}, at {}",
                margin_text(sign * w.value_pa),
                w.stand,
                depth_text(w.depth_m, w.tvd_m)
            )
        })
    };
    lines.extend(worst(
        "least margin to pore pressure + trip margin",
        &s.min_pore_margin,
        1.0,
    ));
    lines.extend(worst(
        "least margin to fracture pressure - trip margin",
        &s.max_fracture_excess,
        -1.0,
    ));
    let outside = run
        .stands
        .iter()
        .filter(|r| r.below_pore_margin || r.above_fracture_margin)
        .count();
    if outside > 0 {
        lines.push(format!(
            "{outside} of {} stands outside the window (their rows are marked in the table)",
            run.stands.len()
        ));
    }
    VerdictBox {
        class,
        heading,
        lines,
    }
}

/// The stands' row ranges in the trace: (stand number, first row, one past the last).
fn stand_ranges(stand: &[u32]) -> Vec<(u32, usize, usize)> {
    let mut out: Vec<(u32, usize, usize)> = Vec::new();
    for (i, &k) in stand.iter().enumerate() {
        match out.last_mut() {
            Some(last) if last.0 == k => last.2 = i + 1,
            _ => out.push((k, i, i + 1)),
        }
    }
    out
}

/// Buckets of each stand's own series for a trip of `stands` stands.
pub fn stand_buckets(stands: usize) -> usize {
    (STAND_ROW_BUDGET / stands.max(1)).clamp(MIN_STAND_BUCKETS, CHART_BUCKETS)
}

/// report.html of a trip (`name`: the scenario).
pub(crate) fn write_trip_report(
    dir: &Path,
    name: &str,
    scenario: &tripsim::scenario::Scenario,
    run: &TripRun,
) -> Result<()> {
    let tr = &run.trace;
    let s = &run.summary;
    let series = [
        Series {
            key: "hook_load_N",
            label: "hook load",
            dim: Dim::Force,
            decimals: 0,
            values: &tr.hook_load_n,
        },
        Series {
            key: "bit_depth_m",
            label: "bit depth",
            dim: Dim::Length,
            decimals: 3,
            values: &tr.bit_depth_m,
        },
    ];
    let values: Vec<&[f64]> = series.iter().map(|s| s.values).collect();
    let overview = decimate(&tr.t_s, &values, 0..tr.len(), CHART_BUCKETS);
    let buckets = stand_buckets(s.stands);
    let ranges = stand_ranges(&tr.stand);
    let mut kept_in_stands = 0;
    let segments: Vec<Value> = ranges
        .iter()
        .map(|&(k, a, b)| {
            let rows = decimate(&tr.t_s, &values, a..b, buckets);
            kept_in_stands += rows.len();
            let mut seg = columns(&tr.t_s, &series, &rows);
            seg["stand"] = json!(k);
            seg
        })
        .collect();
    let data = json!({
        "kind": "trip",
        "units": units_json(),
        "series": series_json(&series),
        "buckets": CHART_BUCKETS,
        "stand_buckets": buckets,
        "rows": tr.len(),
        "overview": columns(&tr.t_s, &series, &overview),
        "segments": segments,
    });
    let stand_note = |k: usize| format!("stand {k}");
    let mut headlines = vec![
        Headline {
            label: "trip time".into(),
            si: format!("{:.0} s", s.total_time_s),
            field: format!("{:.2} h", s.total_time_s / 3600.0),
            note: format!(
                "in motion {:.2} h, in slips {:.2} h",
                s.time_in_motion_s / 3600.0,
                s.time_in_slips_s / 3600.0
            ),
        },
        headline(
            "peak hook load (true)",
            Dim::Force,
            s.peak_hook_load.value,
            stand_note(s.peak_hook_load.stand),
        ),
    ];
    if let Some(r) = run.stands.iter().max_by(|a, b| {
        a.peak_weight_indicator_n
            .total_cmp(&b.peak_weight_indicator_n)
    }) {
        headlines.push(headline(
            "peak weight indicator",
            Dim::Force,
            r.peak_weight_indicator_n,
            stand_note(r.number),
        ));
    }
    headlines.extend([
        headline(
            "peak fast-line tension",
            Dim::Force,
            s.peak_fast_line_tension_n,
            String::new(),
        ),
        headline(
            "peak max. equivalent derrick load",
            Dim::Force,
            s.peak_max_equivalent_derrick_load_n,
            String::new(),
        ),
        headline(
            "max swab at the bit",
            Dim::Pressure,
            s.max_swab.value,
            stand_note(s.max_swab.stand),
        ),
        headline(
            "max surge at the bit",
            Dim::Pressure,
            s.max_surge.value,
            stand_note(s.max_surge.stand),
        ),
        headline(
            "EMW at the bit, least",
            Dim::Density,
            s.min_emw.value,
            stand_note(s.min_emw.stand),
        ),
        headline(
            "EMW at the bit, largest",
            Dim::Density,
            s.max_emw.value,
            stand_note(s.max_emw.stand),
        ),
        headline(
            "bit depth, start",
            Dim::Length,
            s.bit_start_m,
            String::new(),
        ),
        headline("bit depth, end", Dim::Length, s.bit_end_m, String::new()),
        Headline {
            label: "drilling-line work".into(),
            si: format!("{:.2} ton-miles", s.ton_miles),
            field: format!("{:.2} ton-miles", s.ton_miles),
            note: format!(
                "textbook, this trip's depths: {:.2} ton-miles",
                s.textbook_this_trip_ton_miles
            ),
        },
    ]);
    let options = ranges
        .iter()
        .map(|&(k, a, b)| {
            (
                k as usize,
                format!(
                    "stand {k}: bit {:.1} m to {:.1} m",
                    tr.bit_depth_m[a],
                    tr.bit_depth_m[b - 1]
                ),
            )
        })
        .collect();
    let direction = match s.direction {
        tripsim::scenario::trip::TripDirection::Out => "out",
        tripsim::scenario::trip::TripDirection::In => "in",
    };
    let page = Page {
        kind: "trip",
        title: format!("tripsim trip: {name}"),
        subtitle: format!(
            "trip {direction}: {} stands, bit {:.1} m to {:.1} m ({:.0} ft to {:.0} ft), {} model; hole {:.0} m",
            s.stands,
            s.bit_start_m,
            s.bit_end_m,
            s.bit_start_m / FOOT_M,
            s.bit_end_m / FOOT_M,
            s.model.kind,
            scenario.well.hole_depth_m
        ),
        verdict: trip_verdict_box(run),
        headlines,
        chart_heading: "Hook load and bit depth against clock time",
        chart_note: decimation_note(
            overview.len(),
            tr.len(),
            CHART_BUCKETS,
            &format!(
                " Zoomed into a stand, the chart draws that stand's own rows, thinned the same \
                 way into {buckets} spans ({} rows over all stands).",
                thousands(kept_in_stands)
            ),
        ),
        stand_options: options,
        stands_table: Some(stands_table(run)),
        data: &data,
    };
    write_page(dir, &page)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A spike of one sample in 10 000 survives 100 buckets, and at most two rows a
    /// bucket (one series) plus the ends are kept.
    #[test]
    fn decimate_keeps_the_peak_and_the_trough() {
        let n = 10_000;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.01).collect();
        let mut v: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        v[4321] = 50.0;
        v[777] = -20.0;
        let rows = decimate(&t, &[&v], 0..n, 100);
        assert!(rows.contains(&4321) && rows.contains(&777));
        assert!(rows.len() <= 2 * 100 + 2, "{} rows", rows.len());
        assert!(rows.len() >= 100, "{} rows", rows.len());
        assert_eq!((rows[0], *rows.last().unwrap()), (0, n - 1));
        assert!(rows.windows(2).all(|w| w[0] < w[1]));
        // A stride of the same count (every 50th row) misses the spike: the bucket's
        // extremes are what keeps it.
        assert!(!(0..n).step_by(n / 200).any(|i| i == 4321));
    }

    #[test]
    fn decimate_keeps_a_short_range_whole() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(decimate(&t, &[&v], 1..4, 10), vec![1, 2, 3]);
        assert!(decimate(&t, &[&v], 3..3, 10).is_empty());
    }

    /// Two series: the extremes of each are kept, at most four rows a bucket.
    #[test]
    fn decimate_keeps_every_series_extremes() {
        let n = 5_000;
        let t: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let mut a = vec![0.0; n];
        let mut b = vec![0.0; n];
        a[100] = 1.0;
        b[101] = -1.0;
        let rows = decimate(&t, &[&a, &b], 0..n, 50);
        assert!(rows.contains(&100) && rows.contains(&101));
        assert!(rows.len() <= 4 * 50 + 2);
    }

    #[test]
    fn script_json_cannot_close_the_block() {
        let v = json!({"name": "a</script><script>alert(1)</script>"});
        let text = script_json(&v);
        assert!(!text.to_ascii_lowercase().contains("</script"));
        let back: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back, v);
    }

    #[test]
    fn vendored_scripts_cannot_close_their_block() {
        for s in [UPLOT_JS, REPORT_JS] {
            assert!(!s.to_ascii_lowercase().contains("</script"));
        }
    }

    /// Field units from the exact definitions: 1000 lbf = 4448.2216 N (0.45359237 kg x
    /// 9.80665 m/s2 x 1000), 1 psi = 6894.757 Pa, 1 ppg = 119.826 kg/m3, 1 ft/min =
    /// 0.00508 m/s.
    #[test]
    fn field_units_of_the_headline_numbers() {
        assert_eq!(Dim::Force.field(4448.2216152605), "1.0 klbf");
        assert_eq!(Dim::Force.si(1_500_000.0), "1500.0 kN");
        assert_eq!(Dim::Pressure.field(68_947.57), "10.0 psi");
        assert_eq!(Dim::Density.field(1260.0), "10.52 ppg");
        assert_eq!(Dim::Speed.field(0.508), "100.0 ft/min");
        assert_eq!(Dim::Length.field(4500.0), "14763.8 ft");
    }

    #[test]
    fn stand_ranges_split_the_trace_by_stand() {
        assert_eq!(
            stand_ranges(&[1, 1, 2, 2, 2, 3]),
            vec![(1, 0, 2), (2, 2, 5), (3, 5, 6)]
        );
    }
}
