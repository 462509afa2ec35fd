//! report.html: written by `run` and `trip` into their folders, self-contained (nothing
//! loaded from a network), with the verdict, the headline numbers in SI and field units,
//! the stands table and the charts' data, thinned without losing a peak; a failed run
//! leaves no report behind.

mod common;
use common::{listing, ok, tripsim};
use serde_json::Value;
use std::path::Path;

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The JSON block the report embeds for its charts.
fn embedded(html: &str) -> Value {
    let open = "<script type=\"application/json\" id=\"tripsim-data\">";
    let start = html.find(open).expect("a tripsim-data block") + open.len();
    let end = start + html[start..].find("</script>").expect("the block's end");
    serde_json::from_str(&html[start..end]).expect("the block is JSON")
}

/// Nothing to load: no `src` or `href` with a scheme or a path (every script and style
/// is inline), no `<link>`, no `url(` with a network address, no `@import`.
fn assert_self_contained(html: &str) {
    let lower = html.to_ascii_lowercase();
    for attr in ["src=", "href="] {
        let mut from = 0;
        while let Some(i) = lower[from..].find(attr) {
            let at = from + i;
            let value = lower[at + attr.len()..].trim_start_matches(['"', '\'']);
            assert!(
                !value.starts_with("http:")
                    && !value.starts_with("https:")
                    && !value.starts_with("//"),
                "loads {}",
                &html[at..(at + 80).min(html.len())]
            );
            from = at + attr.len();
        }
    }
    assert!(!lower.contains("<link"), "a <link> element");
    assert!(!lower.contains("<script src"), "an external script");
    assert!(
        !lower.contains("url(http"),
        "a style loading from a network"
    );
    assert!(!lower.contains("@import"), "a style import");
}

fn csv_column(path: &Path, name: &str) -> Vec<f64> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let i = r
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    r.records()
        .map(|x| x.unwrap()[i].parse::<f64>().unwrap_or(f64::NAN))
        .collect()
}

fn max(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(f64::NEG_INFINITY, f64::max)
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// The default run: report.html beside the trace, self-contained, with the window verdict
/// of summary.json, the peak hook load in kN and klbf, and the chart's thinned trace whose
/// largest and least hook load are the trace's own (the min/max per bucket keeps them; a
/// stride over 6 000 rows to 2 400 would not be bound to).
#[test]
fn run_writes_a_self_contained_report_with_its_verdict_and_peaks() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = ok(dir.path(), &["run", "--out", "out"]);
    let out = dir.path().join("out");
    assert!(
        stdout.contains("open out/report.html in a browser"),
        "{stdout}"
    );
    let html = read(&out.join("report.html"));
    assert_self_contained(&html);
    let summary: Value = serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    let s = &summary;
    let verdict = s["window_verdict"]
        .as_str()
        .expect("the default case checks the window");
    let heading = match verdict {
        "inside" => "Window: inside",
        "below_pore_plus_margin" => "Window: OUTSIDE, below pore pressure",
        "above_fracture_minus_margin" => "Window: OUTSIDE, above fracture pressure",
        other => panic!("verdict {other}"),
    };
    assert!(html.contains(heading), "no {heading:?}");
    // The least pore margin in kPa and psi (6894.757 Pa) and its depth.
    let margin = s["min_pore_margin_Pa"].as_f64().unwrap();
    let text = format!(
        "{:.1} kPa ({:.1} psi)",
        margin / 1e3,
        margin / 6894.757293168361
    );
    assert!(html.contains(&text), "no pore margin {text}");
    let depth = s["pore_critical_depth_m"].as_f64().unwrap();
    assert!(
        html.contains(&format!("{depth:.1} m MD")),
        "no depth {depth}"
    );
    // Peak hook load in kN and klbf (1000 lbf = 0.45359237 kg x 9.80665 m/s2 x 1000 =
    // 4448.2216 N).
    let peak = s["peak_hook_load_N"].as_f64().unwrap();
    for text in [
        format!("{:.1} kN", peak / 1e3),
        format!("{:.1} klbf", peak / 4448.2216152605),
    ] {
        assert!(html.contains(&text), "no peak hook load {text}");
    }

    let data = embedded(&html);
    let trace = out.join("trace.csv");
    let hook = csv_column(&trace, "hook_load_N");
    assert_eq!(data["rows"].as_u64(), Some(hook.len() as u64));
    let shown = numbers(&data["overview"]["hook_load_N"]);
    let buckets = data["buckets"].as_u64().unwrap() as usize;
    assert!(
        shown.len() <= 2 * buckets + 2 && shown.len() < hook.len(),
        "{} points of {} rows in {buckets} buckets",
        shown.len(),
        hook.len()
    );
    assert_eq!(numbers(&data["overview"]["t_s"]).len(), shown.len());
    // Rounded to 1 N in the report.
    assert!((max(shown.iter().copied()) - max(hook.iter().copied())).abs() <= 0.5);
    let least = |v: &[f64]| -max(v.iter().map(|x| -x));
    assert!((least(&shown) - least(&hook)).abs() <= 0.5);
}

/// A three-stand trip: the stands table with one row per row of stands.csv, a chart
/// segment per stand holding that stand's trace rows' extremes, the selector's options,
/// and the verdict and worst margin of summary.json with its stand.
#[test]
fn trip_report_holds_every_stand_and_the_verdict() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    ok(
        dir.path(),
        &[
            "trip",
            "out.toml",
            "--set",
            "trip.to=4416 m",
            "--out",
            "out-trip",
        ],
    );
    let out = dir.path().join("out-trip");
    let html = read(&out.join("report.html"));
    assert_self_contained(&html);
    let stands = csv_column(&out.join("stands.csv"), "stand");
    assert_eq!(stands.len(), 3);
    let body = &html[html.find("<table id=\"stands\"").expect("a stands table")..];
    let body = &body[body.find("<tbody>").unwrap()..body.find("</tbody>").unwrap()];
    assert_eq!(body.matches("<tr").count(), stands.len());
    assert_eq!(html.matches("<option value=\"").count(), stands.len() + 1);

    let summary: Value = serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    let s = &summary["summary"];
    assert!(html.contains("3 stands"));
    let inside = s["violations"].as_array().unwrap().is_empty();
    assert!(inside, "the short trip-out stays inside the window");
    assert!(html.contains("Window: inside, every stand"));
    let w = &s["min_pore_margin"];
    let text = format!(
        "{:.1} kPa ({:.1} psi) in stand {}, at {:.1} m MD",
        w["value_Pa"].as_f64().unwrap() / 1e3,
        w["value_Pa"].as_f64().unwrap() / 6894.757293168361,
        w["stand"],
        w["depth_m"].as_f64().unwrap()
    );
    assert!(html.contains(&text), "no worst margin {text}");

    let data = embedded(&html);
    let segments = data["segments"].as_array().unwrap();
    assert_eq!(segments.len(), 3);
    let trace = out.join("trace.csv");
    let (t_stand, hook) = (
        csv_column(&trace, "stand"),
        csv_column(&trace, "hook_load_N"),
    );
    for (k, seg) in segments.iter().enumerate() {
        let n = (k + 1) as f64;
        assert_eq!(seg["stand"].as_f64(), Some(n));
        let rows: Vec<f64> = t_stand
            .iter()
            .zip(&hook)
            .filter(|(s, _)| **s == n)
            .map(|(_, h)| *h)
            .collect();
        let shown = numbers(&seg["hook_load_N"]);
        assert!(!shown.is_empty() && shown.len() <= rows.len());
        assert!((max(shown) - max(rows)).abs() <= 0.5, "stand {n}'s peak");
    }
    let depth = numbers(&data["overview"]["bit_depth_m"]);
    assert!((depth[0] - 4500.0).abs() < 1e-6);
}

/// A run that fails in its simulation writes no folder and leaves no temporary folder;
/// over an earlier output it leaves that output, report.html included, as it was.
#[test]
fn failed_run_leaves_no_report_debris() {
    let dir = tempfile::tempdir().unwrap();
    // 11 kg/m3 of mud: the swab exceeds the hydrostatic and the run stops.
    let bad = ["run", "--set", "mud.density=11", "--out", "out"];
    let o = tripsim(dir.path(), &bad);
    assert!(!o.status.success());
    assert_eq!(listing(dir.path()), Vec::<String>::new());

    ok(dir.path(), &["run", "--out", "out"]);
    let out = dir.path().join("out");
    let before = (listing(&out), read(&out.join("report.html")));
    let o = tripsim(dir.path(), &bad);
    assert!(!o.status.success());
    assert_eq!(listing(dir.path()), vec!["out".to_string()]);
    assert_eq!((listing(&out), read(&out.join("report.html"))), before);
}

/// The same run twice writes the same report, byte for byte (no clock, no output path in
/// it), titled by the scenario.
#[test]
fn report_is_the_same_for_the_same_run() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["run", "--out", "a"]);
    ok(dir.path(), &["run", "--out", "b"]);
    let a = read(&dir.path().join("a/report.html"));
    let b = read(&dir.path().join("b/report.html"));
    assert!(a == b, "the reports differ");
    assert!(a.contains("<title>tripsim run: examples/paper-4500m.toml (built in)</title>"));
}

/// A scenario whose name holds markup: escaped in the page, and the data block cannot be
/// closed by it.
#[test]
fn a_name_with_markup_is_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let name = "x<script>alert(1)<!--.toml";
    std::fs::write(dir.path().join(name), TRIP_OUT).unwrap();
    ok(
        dir.path(),
        &["trip", name, "--set", "trip.to=4472 m", "--out", "o"],
    );
    let html = read(&dir.path().join("o/report.html"));
    assert!(html.contains("x&lt;script&gt;alert(1)&lt;!--.toml"));
    assert!(!html.contains("x<script>"));
    assert_eq!(html.matches("<script").count(), 3);
}
