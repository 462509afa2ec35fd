//! The report of a `trip`: the stands table and the chart per stand.

use super::page::*;
use super::thinning::*;
use crate::write::csv::number;
use anyhow::Result;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;
use tripsim::study::sweep::Cell;
use tripsim::study::trip::table::{stand_columns, trip_verdict};
use tripsim::study::trip::TripRun;
use tripsim::units::FOOT_M;

/// The stands table's columns: the library's stands-table name and the header; the unit
/// and its decimals follow from the column's SI unit ([`Dim::of_unit`]).
pub(super) const STAND_COLUMNS: [(&str, &str); 17] = [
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
pub(super) fn stands_table(run: &TripRun) -> String {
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
pub(super) fn trip_verdict_box(run: &TripRun) -> VerdictBox {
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
