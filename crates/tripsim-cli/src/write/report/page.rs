//! The page: its file name, the embedded assets, the units shown, escapes, the verdict box
//! and headline rows, and the page's rendering.

use anyhow::{Context, Result};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;
use tripsim::units::{FOOT_M, POUND_FORCE_N, PPG_KG_M3, PSI_PA};

/// The file's name in the output folder.
pub const REPORT_FILE: &str = "report.html";

pub(super) const UPLOT_JS: &str = include_str!("../../../assets/uplot/uPlot.iife.min.js");

pub(super) const UPLOT_CSS: &str = include_str!("../../../assets/uplot/uPlot.min.css");

pub(super) const REPORT_JS: &str = include_str!("../../../assets/report/report.js");

pub(super) const REPORT_CSS: &str = include_str!("../../../assets/report/report.css");

/// A quantity's dimension as the report shows it: its SI and field display units, each a
/// symbol and the SI value of one of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Dim {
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
    pub(super) fn units(self) -> (&'static str, f64, &'static str, f64, usize, usize) {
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

    pub(super) fn key(self) -> &'static str {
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
    pub(super) fn of_unit(unit: &str) -> Self {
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
    pub(super) fn si(self, v: f64) -> String {
        let (u, f, _, _, d, _) = self.units();
        format!("{:.d$} {u}", v / f)
    }

    /// `v` (SI) in the field display unit, with its symbol.
    pub(super) fn field(self, v: f64) -> String {
        let (_, _, u, f, _, d) = self.units();
        format!("{:.d$} {u}", v / f)
    }
}

/// The display units for the page's script: `{force: {si: ["kN", 1000, 1], field:
/// ["klbf", 4448.2, 1]}, ...}` (symbol, SI value of one, decimals).
pub(super) fn units_json() -> Value {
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

/// Escape text for HTML content and attribute values.
pub(super) fn esc(text: &str) -> String {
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
pub(super) fn script_json(v: &Value) -> String {
    v.to_string().replace('<', "\\u003c")
}

/// A headline row: label, the value in SI and in field units, and where or when.
pub(super) struct Headline {
    pub(super) label: String,
    pub(super) si: String,
    pub(super) field: String,
    pub(super) note: String,
}

pub(super) fn headline(label: &str, dim: Dim, v: f64, note: String) -> Headline {
    Headline {
        label: label.to_string(),
        si: dim.si(v),
        field: dim.field(v),
        note,
    }
}

/// The verdict box: its class (inside, outside, none), heading and lines.
pub(super) struct VerdictBox {
    pub(super) class: &'static str,
    pub(super) heading: String,
    pub(super) lines: Vec<String>,
}

/// A margin in both unit systems, e.g. "-35.2 kPa (-5.1 psi)".
pub(super) fn margin_text(v: f64) -> String {
    format!("{} ({})", Dim::Pressure.si(v), Dim::Pressure.field(v))
}

pub(super) fn depth_text(md: f64, tvd: f64) -> String {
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
pub(super) struct Page<'a> {
    pub(super) kind: &'static str,
    pub(super) title: String,
    pub(super) subtitle: String,
    pub(super) verdict: VerdictBox,
    pub(super) headlines: Vec<Headline>,
    pub(super) chart_heading: &'static str,
    pub(super) chart_note: String,
    pub(super) stand_options: Vec<(usize, String)>,
    pub(super) stands_table: Option<String>,
    pub(super) data: &'a Value,
}

pub(super) fn render(page: &Page) -> String {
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

pub(super) fn thousands(n: usize) -> String {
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

pub(super) fn write_page(dir: &Path, page: &Page) -> Result<()> {
    let path = dir.join(REPORT_FILE);
    std::fs::write(&path, render(page)).with_context(|| format!("cannot write {}", path.display()))
}
