//! `tripsim sweep` of a scenario with `[trip]`: one row per trip, keys the command does not
//! read refused before any case runs, the work of the trips bounded, and an input that
//! does not change an output shown as no effect rather than a bar of round-off.

mod common;
use common::{ok, tripsim};
use std::path::Path;

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

/// The short trip of the tests: the first three stands off bottom on the coarse string
/// (one element per annular section; a trip in tens of milliseconds).
const SHORT: [&str; 6] = [
    "--set",
    "trip.to=4400 m",
    "--set",
    "model.kind=coarse",
    "--set",
    "damping.viscous_coefficient=0 N s/m",
];

/// A CSV file as (header, rows of texts).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

fn column(table: &(Vec<String>, Vec<Vec<String>>), name: &str) -> Vec<String> {
    let k = table
        .0
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", table.0));
    table.1.iter().map(|r| r[k].clone()).collect()
}

fn numbers(table: &(Vec<String>, Vec<Vec<String>>), name: &str) -> Vec<f64> {
    column(table, name)
        .iter()
        .map(|t| t.parse().unwrap_or_else(|_| panic!("{name}: {t}")))
        .collect()
}

/// The fast trip out's first three stands swept over three cruise speeds: one row per
/// trip, the trip time falling with the speed and the window crossed only at the fastest;
/// each row is the trip that `tripsim trip --set trip.speed=...` runs: its time and
/// violations are summary.json's, its peaks the largest of its stands.csv column (the
/// least for the pore margin) with that stand's number and critical depth, its ton-miles
/// the stands' sum.
#[test]
fn a_trip_sweep_has_one_row_per_trip() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let fast = example("trip-out-fast.toml");
    let mut args = vec!["sweep", fast.as_str()];
    args.extend(SHORT);
    args.extend(["--vary", "trip.speed=0.4:1.2:3", "--out", "sw"]);
    let stdout = ok(d, &args);
    assert!(stdout.contains("3 cases (whole trips)"), "{stdout}");
    assert!(stdout.contains("trip time: mean"), "{stdout}");
    let table = read_csv(&d.join("sw/sweep.csv"));
    assert_eq!(table.1.len(), 3);
    assert_eq!(column(&table, "trip.speed"), ["0.4", "0.8", "1.2"]);
    assert!(column(&table, "error").iter().all(String::is_empty));
    for name in [
        "stands",
        "total_time_s",
        "violations",
        "min_pore_margin_Pa",
        "min_pore_margin_stand",
        "pore_critical_depth_m",
        "pore_critical_tvd_m",
        "max_fracture_excess_Pa",
        "peak_hook_load_N",
        "peak_hook_load_stand",
        "max_swab_Pa",
        "max_surge_Pa",
        "ton_miles",
    ] {
        assert!(table.0.iter().any(|h| h == name), "{name}: {:?}", table.0);
    }
    assert_eq!(numbers(&table, "stands"), [3.0; 3]);
    let time = numbers(&table, "total_time_s");
    assert!(time[0] > time[1] && time[1] > time[2], "{time:?}");
    let violations = numbers(&table, "violations");
    assert_eq!(violations[0], 0.0, "{violations:?}");
    assert!(violations[2] > 0.0, "{violations:?}");

    for (row, speed) in [(1, "0.8"), (2, "1.2")] {
        let out = format!("t{row}");
        let speed_set = format!("trip.speed={speed}");
        let mut trip = vec!["trip", fast.as_str()];
        trip.extend(SHORT);
        trip.extend(["--set", speed_set.as_str(), "--out", out.as_str()]);
        ok(d, &trip);
        let summary: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(d.join(&out).join("summary.json")).unwrap(),
        )
        .unwrap();
        let s = &summary["summary"];
        let at = |name: &str| numbers(&table, name)[row];
        assert_eq!(at("total_time_s"), s["total_time_s"].as_f64().unwrap());
        assert_eq!(
            at("violations"),
            s["violations"].as_array().unwrap().len() as f64
        );
        let stands = read_csv(&d.join(&out).join("stands.csv"));
        let stand_numbers = numbers(&stands, "stand");
        // The largest (or least) of a stands.csv column, and the stand it is in.
        let extreme = |name: &str, largest: bool| {
            let v = numbers(&stands, name);
            let k = (0..v.len())
                .reduce(|a, b| {
                    let better = if largest { v[b] > v[a] } else { v[b] < v[a] };
                    if better {
                        b
                    } else {
                        a
                    }
                })
                .unwrap();
            (v[k], stand_numbers[k], k)
        };
        let (peak, stand, _) = extreme("peak_hook_load_N", true);
        assert_eq!(
            (at("peak_hook_load_N"), at("peak_hook_load_stand")),
            (peak, stand)
        );
        let (swab, stand, _) = extreme("max_swab_Pa", true);
        assert_eq!((at("max_swab_Pa"), at("max_swab_stand")), (swab, stand));
        let (surge, _, _) = extreme("max_surge_Pa", true);
        assert_eq!(at("max_surge_Pa"), surge);
        let (margin, stand, k) = extreme("min_pore_margin_Pa", false);
        assert_eq!(
            (at("min_pore_margin_Pa"), at("min_pore_margin_stand")),
            (margin, stand)
        );
        assert_eq!(
            at("pore_critical_depth_m"),
            numbers(&stands, "pore_critical_depth_m")[k]
        );
        let ton_miles: f64 = numbers(&stands, "ton_miles").iter().sum();
        assert!(
            (at("ton_miles") - ton_miles).abs() <= 1e-12 * ton_miles,
            "{} {ton_miles}",
            at("ton_miles")
        );
    }
    // The trips' tornado: trip time, hook load, swab and pore margin against the speed.
    let png = std::fs::read(d.join("sw/tornado.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let svg = std::fs::read_to_string(d.join("sw/tornado.svg")).unwrap();
    assert!(svg.contains("trip time"), "tornado.svg");
    assert!(d.join("sw/sweep.parquet").is_file());
}

/// `--command run` sweeps a trip scenario's single-stand pull (the run's columns, no trip
/// time).
#[test]
fn command_run_sweeps_the_pull_of_a_trip_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let trip_out = example("trip-out-4500m.toml");
    ok(
        d,
        &[
            "sweep",
            trip_out.as_str(),
            "--command",
            "run",
            "--set",
            "model.kind=two-mass",
            "--vary",
            "mud.density=1200 kg/m3,1260 kg/m3",
            "--out",
            "pull",
        ],
    );
    let table = read_csv(&d.join("pull/sweep.csv"));
    assert_eq!(table.1.len(), 2);
    assert!(table.0.iter().any(|h| h == "max_swab_pressure_Pa"));
    assert!(!table.0.iter().any(|h| h == "total_time_s"));
}

/// A varied key the command does not read is refused before any case runs, with the
/// reason: exit status 1, nothing printed on standard output, nothing written, in well
/// under a second's work.
#[test]
fn a_key_the_command_does_not_read_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let trip_out = example("trip-out-4500m.toml");
    let cases: [(Vec<&str>, &str); 5] = [
        (
            vec![trip_out.as_str(), "--vary", "hoist.speed=0.3:0.7:3"],
            "--vary hoist.speed=0.3:0.7:3: a trip does not read [hoist] keys",
        ),
        (
            vec![trip_out.as_str(), "--vary", "solver.duration=30,60"],
            "--vary solver.duration=30,60: a trip does not read [solver] keys",
        ),
        (
            vec![
                trip_out.as_str(),
                "--command",
                "run",
                "--vary",
                "trip.speed=0.3:0.7:3",
            ],
            "--vary trip.speed=0.3:0.7:3: a `run` sweep (a single-stand pull) does not read [trip] keys",
        ),
        (
            vec!["--vary", "trip.speed=0.3:0.7:3"],
            "--vary trip.speed=0.3:0.7:3: the scenario has no [trip] table: the sweep runs single-stand pulls (`run`), which do not read [trip] keys",
        ),
        (
            vec!["--command", "trip", "--vary", "mud.density=1200,1260"],
            "--command: trip: the scenario has no [trip] table to sweep",
        ),
    ];
    for (flags, message) in cases {
        let mut args = vec!["sweep"];
        args.extend(&flags);
        args.extend(["--out", "refused"]);
        let o = tripsim(d, &args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
        assert!(o.stdout.is_empty(), "{args:?}");
        assert_eq!(std::fs::read_dir(d).unwrap().count(), 0, "{args:?}");
    }
}

/// Each case's trip is estimated before any runs: 200 whole trips of the trip-out example
/// on the 10 m string are refused naming the sweep, the longest trip and the bound, and
/// run with --allow-long only (not run here). The estimate, 2.1e9 node steps of the
/// slowest trip (0.3 m/s), is the trip's own (`tripsim::study::trip::workload`).
#[test]
fn a_sweep_of_long_trips_is_refused_unless_asked() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let trip_out = example("trip-out-4500m.toml");
    let o = tripsim(
        d,
        &[
            "sweep",
            trip_out.as_str(),
            "--vary",
            "trip.speed=0.3:0.7:200",
            "--out",
            "long",
        ],
    );
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("--vary: 200 cases would take about 200 trips, the longest"),
        "{stderr}"
    );
    assert!(stderr.contains("past the bound of 10 min"), "{stderr}");
    assert!(stderr.contains("pass --allow-long"), "{stderr}");
    assert!(!d.join("long").exists());
}

/// An input that does not change an output is "no effect", not a bar: the fracture
/// pressure is read by the pull only for its window margin, so its peak hook load, swab
/// and BHA acceleration are the same number in every case (checked in sweep.csv), and
/// their effects (the mean at a level less the mean over all cases: round-off at most)
/// are reported and drawn as no effect.
#[test]
fn an_input_that_does_not_change_an_output_is_no_effect() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let stdout = ok(
        d,
        &[
            "sweep",
            "--vary",
            "mud.density=1200 kg/m3,1260 kg/m3",
            "--vary",
            "well.fracture_pressure=14 ppg:15 ppg:3",
            "--out",
            "noise",
        ],
    );
    let table = read_csv(&d.join("noise/sweep.csv"));
    let hook = numbers(&table, "peak_hook_load_N");
    // The density changes the hook load; the fracture pressure does not.
    assert_ne!(hook[0], hook[3]);
    assert_eq!((hook[0], hook[0]), (hook[1], hook[2]));
    assert_eq!((hook[3], hook[3]), (hook[4], hook[5]));
    let lines: Vec<&str> = stdout
        .lines()
        .filter(|l| l.trim_start().starts_with("well.fracture_pressure"))
        .collect();
    assert_eq!(lines.len(), 3, "{stdout}");
    for l in &lines {
        assert!(l.contains("no effect (within 1e-9 of the mean)"), "{l}");
        assert!(!l.contains('%'), "{l}");
    }
    let density: Vec<&str> = stdout
        .lines()
        .filter(|l| l.trim_start().starts_with("mud.density"))
        .collect();
    assert!(density[0].contains('%'), "{stdout}");
    let svg = std::fs::read_to_string(d.join("noise/tornado.svg")).unwrap();
    assert_eq!(
        svg.matches("no effect (within 1e-9 of the mean): well.fracture_pressure")
            .count(),
        3
    );
    assert!(
        !svg.contains("well.fracture_pressure (14 ppg"),
        "drawn as a bar"
    );
}
