//! The report of a `run`.

use super::page::*;
use super::thinning::*;
use anyhow::Result;
use serde_json::json;
use std::path::Path;
use tripsim::mud::envelope::Verdict;
use tripsim::sim::results::Summary;
use tripsim::units::FOOT_M;

/// The verdict of a run from its window fields.
pub(super) fn run_verdict(m: &Summary) -> VerdictBox {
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
