//! `tripsim trip`: the real binary on the trip examples, its files, and the set-ups it
//! refuses before running.

mod common;
use common::{ok, tripsim};
use serde_json::Value;
use std::path::Path;

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");
const TRIP_IN: &str = include_str!("../../../examples/trip-in-4500m.toml");
const FIGURES: [&str; 5] = [
    "hook_load",
    "trip_schedule",
    "broomstick",
    "emw",
    "trip_speed",
];

/// Refused: non-zero exit, the key in the message, nothing written.
fn refused(dir: &Path, args: &[&str], key: &str) {
    let o = tripsim(dir, args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "tripsim {args:?} should fail");
    assert!(err.contains(key), "{key} not named in: {err}");
    assert!(!dir.join("out-trip").exists(), "an output was written");
}

fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// The trip-out example over three stands (`--set trip.to`): stands.csv with one row per
/// stand and every column, a trace with the stand and slips columns whose hook load in
/// the slips is the block's weight alone, summary.json with the totals, and the figures.
#[test]
fn trip_out_writes_stands_trace_summary_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    let stdout = ok(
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
    assert!(stdout.contains("3 stands"), "{stdout}");
    let out = dir.path().join("out-trip");
    // The terminal gives the largest swab in kPa and psi (6894.757 Pa), as summary.json's
    // value in Pa.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let swab = summary["summary"]["max_swab"]["value"]
        .as_f64()
        .expect("max swab in summary.json");
    let row = stdout
        .lines()
        .find(|l| l.contains("max swab at the bit"))
        .expect("a max swab row");
    let field = format!("{:.1} kPa ({:.1} psi)", swab / 1e3, swab / 6894.757);
    assert!(row.contains(&field), "{row} lacks {field}");
    let (header, rows) = csv_rows(&out.join("stands.csv"));
    assert_eq!(rows.len(), 3);
    for col in [
        "stand",
        "bit_start_m",
        "bit_end_m",
        "time_in_motion_s",
        "time_in_slips_s",
        "static_pick_up_N",
        "peak_hook_load_N",
        "cruise_weight_indicator_N",
        "peak_weight_indicator_N",
        "breakaway_time_s",
        "peak_fast_line_tension_N",
        "max_swab_Pa",
        "max_surge_Pa",
        "min_bottom_hole_pressure_Pa",
        "max_emw_kg_m3",
        "trip_tank_m3",
        "speed_limit",
    ] {
        assert!(header.iter().any(|h| h == col), "stands.csv lacks {col}");
    }
    // Deep stands pulling out are capped by the drawworks (E P / W < 0.7 m/s).
    let limit = header.iter().position(|h| h == "speed_limit").unwrap();
    assert_eq!(rows[0][limit], "drawworks");
    let (th, trace) = csv_rows(&out.join("trace.csv"));
    let col = |name: &str| th.iter().position(|h| h == name).unwrap();
    let (slips, hook) = (col("slips"), col("hook_load_N"));
    let indicator = col("weight_indicator_N");
    let block_weight = 30_000.0 * 9.80665;
    let resting: Vec<f64> = trace
        .iter()
        .filter(|r| r[slips] == "1" && r[col("stand")] == "2")
        .map(|r| r[hook].parse().unwrap())
        .collect();
    assert!(resting
        .iter()
        .any(|&f: &f64| (f - block_weight).abs() < 1e-6 * block_weight));
    // Pulling out at cruise the weight indicator reads the true hook load times
    // e^n / E = 0.832749 (10 lines, sheave efficiency 0.9615; drawworks.rs).
    let ratio: f64 = {
        let r = rows
            .iter()
            .map(|r| {
                let c = |n: &str| r[header.iter().position(|h| h == n).unwrap()].parse::<f64>();
                c("cruise_weight_indicator_N").unwrap() / c("cruise_hook_load_N").unwrap()
            })
            .next()
            .unwrap();
        r
    };
    assert!((ratio - 0.832_749).abs() < 1e-6, "{ratio}");
    assert!(trace.iter().all(|r| r[indicator].parse::<f64>().is_ok()));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["summary"]["stands"], 3);
    assert!(summary["summary"]["ton_miles"].as_f64().unwrap() > 0.0);
    assert!(
        summary["textbook"]["round_trip_ton_miles"]
            .as_f64()
            .unwrap()
            > 800.0
    );
    for f in FIGURES {
        for ext in ["png", "svg"] {
            assert!(out.join(format!("{f}.{ext}")).is_file(), "{f}.{ext}");
        }
    }
}

/// The trip-in example over two stands, with the envelope's speeds capped by
/// trip.max_speed.
#[test]
fn trip_in_runs_with_envelope_speeds() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.toml"), TRIP_IN).unwrap();
    ok(
        dir.path(),
        &[
            "trip",
            "in.toml",
            "--set",
            "trip.to=220 m",
            "--out",
            "out-trip",
        ],
    );
    let (header, rows) = csv_rows(&dir.path().join("out-trip/stands.csv"));
    assert_eq!(rows.len(), 2);
    let limit = header.iter().position(|h| h == "speed_limit").unwrap();
    assert!(rows
        .iter()
        .all(|r| r[limit] == "command" || r[limit] == "envelope"));
}

/// Impossible trips are refused before running, with the key, nothing written.
#[test]
fn impossible_trips_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("out.toml"), TRIP_OUT).unwrap();
    std::fs::write(d.join("in.toml"), TRIP_IN).unwrap();
    refused(
        d,
        &["trip", "in.toml", "--set", "trip.to=4600 m"],
        "trip.to",
    );
    refused(d, &["trip", "out.toml", "--set", "trip.to=10 m"], "trip.to");
    refused(
        d,
        &["trip", "out.toml", "--set", "trip.stand_length=41 m"],
        "trip.stand_length",
    );
    refused(
        d,
        &["trip", "out.toml", "--set", "trip.output_interval=1e-4 s"],
        "trip.output_interval",
    );
    // A scenario without [trip].
    std::fs::write(
        d.join("paper.toml"),
        include_str!("../../../examples/paper-4500m.toml"),
    )
    .unwrap();
    refused(d, &["trip", "paper.toml"], "[trip]");
}

/// The paper's two-mass model is refused on a trip, naming model.kind, nothing written;
/// "coarse" runs (with no lumped dashpot) and the summary names it.
#[test]
fn two_mass_is_refused_on_a_trip_and_coarse_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("out.toml"), TRIP_OUT).unwrap();
    refused(
        d,
        &["trip", "out.toml", "--set", "model.kind=two-mass"],
        "model.kind",
    );
    refused(
        d,
        &["trip", "out.toml", "--set", "model.kind=coarse"],
        "damping.viscous_coefficient",
    );
    let stdout = ok(
        d,
        &[
            "trip",
            "out.toml",
            "--set",
            "model.kind=coarse",
            "--set",
            "damping.viscous_coefficient=0 N s/m",
            "--set",
            "trip.to=4472 m",
            "--out",
            "out-trip",
        ],
    );
    assert!(stdout.contains("(coarse model)"), "{stdout}");
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("out-trip/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["summary"]["model"]["kind"], "coarse");
}

/// A trip whose estimated work is hours long is refused unless --allow-long.
#[test]
fn long_trips_need_allow_long() {
    let dir = tempfile::tempdir().unwrap();
    let text = TRIP_OUT.replace(
        "kind = \"distributed\"",
        "kind = \"distributed\"\nelement_length = \"0.5 m\"",
    );
    std::fs::write(dir.path().join("fine.toml"), text).unwrap();
    refused(dir.path(), &["trip", "fine.toml"], "--allow-long");
}

/// `check --json` reports the hoisting system at rest and, with [trip], the trip's plan.
#[test]
fn check_json_reports_hoisting_and_the_plan() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    let doc: Value =
        serde_json::from_str(&ok(dir.path(), &["check", "out.toml", "--json"])).unwrap();
    let h = &doc["hoisting"]["at_rest"];
    let w = h["loads"]["hook_load_N"].as_f64().unwrap();
    let fast = h["loads"]["fast_line_tension_N"].as_f64().unwrap();
    let e = h["block_efficiency"].as_f64().unwrap();
    assert!((fast - w / (e * 10.0)).abs() < 1e-6 * w);
    let mx = h["loads"]["max_equivalent_derrick_load_N"]
        .as_f64()
        .unwrap();
    assert!((mx - w * 14.0 / 10.0).abs() < 1e-6 * w);
    assert_eq!(doc["trip_plan"]["stands"].as_array().unwrap().len(), 155);
}

/// `check` plans the trip as `trip` runs it: a trip that the string's recovered stretch
/// takes into the BHA, a fill that would empty the annulus above the bit, and a trace past
/// the rows a trip holds in memory are refused by `check` and by `trip` alike, before
/// anything runs, naming the key (and the stand), with readable numbers; `trip` writes
/// nothing.
#[test]
fn check_refuses_what_trip_would_refuse() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("out.toml"), TRIP_OUT).unwrap();
    for (sets, key, detail) in [
        (
            &["well.bit_depth=4494 m", "trip.to=154 m"][..],
            "trip.to",
            "stand 155 of 155",
        ),
        (
            &["trip.fill_every=1000"][..],
            "trip.fill_every",
            "stand 116",
        ),
        (
            &["trip.connection_time=1e30 s"][..],
            "trip.connection_time",
            "--allow-long lifts the time bound, never this one",
        ),
    ] {
        for command in ["check", "trip"] {
            let mut args = vec![command, "out.toml"];
            for s in sets {
                args.extend(["--set", s]);
            }
            if command == "trip" {
                args.extend(["--out", "out-trip"]);
            }
            let o = tripsim(d, &args);
            let err = String::from_utf8_lossy(&o.stderr);
            assert!(!o.status.success(), "tripsim {args:?} should fail");
            assert!(err.contains(key) && err.contains(detail), "{args:?}: {err}");
            assert!(!err.contains("0000000"), "a long number in: {err}");
            assert!(!d.join("out-trip").exists(), "an output was written");
        }
    }
}

/// `check` prints the plan's stands and where the hole is filled: by the rule, after
/// every 4th stand and stand 154 (the hand numbers are in the library's tests).
#[test]
fn check_names_the_stands_where_the_rule_fills() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    let out = ok(dir.path(), &["check", "out.toml"]);
    let mut stands: Vec<String> = (1..=38).map(|i| (4 * i).to_string()).collect();
    stands.push("154".to_string());
    let line = format!("hole filled after stands: {}", stands.join(", "));
    assert!(out.contains(&line), "{out}");
    assert!(
        out.contains("trip plan: 155 stands, bit 4500 m -> 155.5 m"),
        "{out}"
    );
}

/// The banner names the direction as the scenario does ("out", "in"; it printed "Out"),
/// and with standard error not a terminal (here a pipe, as a log file) the progress comes
/// as plain lines, one per tenth of the stands (it drew nothing there): with two stands a
/// line at each.
#[test]
fn banner_direction_and_progress_lines_in_a_log() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    std::fs::write(dir.path().join("in.toml"), TRIP_IN).unwrap();
    let coarse = [
        "--set",
        "model.kind=coarse",
        "--set",
        "damping.viscous_coefficient=0 N s/m",
    ];
    for (file, to, direction) in [
        ("out.toml", "trip.to=4444 m", "out"),
        ("in.toml", "trip.to=220 m", "in"),
    ] {
        let mut args = vec!["trip", file, "--set", to, "--out", direction];
        args.extend(coarse);
        let o = tripsim(dir.path(), &args);
        assert!(o.status.success());
        let stdout = String::from_utf8_lossy(&o.stdout);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(
            stdout.contains(&format!(": 2 stands, {direction}, bit ")),
            "{stdout}"
        );
        let lines: Vec<&str> = stderr
            .lines()
            .filter(|l| l.starts_with("tripping: stand "))
            .collect();
        assert_eq!(lines.len(), 2, "{stderr}");
        assert!(
            lines[0].starts_with("tripping: stand 1/2 (50%) after "),
            "{stderr}"
        );
        assert!(
            lines[1].starts_with("tripping: stand 2/2 (100%) after "),
            "{stderr}"
        );
    }
    let o = tripsim(
        dir.path(),
        &[
            "sweep",
            "--vary",
            "damping.loss_factor=0.005:0.01:2",
            "--out",
            "sw",
        ],
    );
    assert!(o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("sweep: case 2/2 (100%) after "), "{stderr}");
}
