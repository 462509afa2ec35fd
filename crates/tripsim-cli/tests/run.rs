//! Runs through the real binary: every file a run writes, byte-for-byte reproducible
//! runs, every example scenario, and the distributed string's force files.

mod common;
use common::{json, listing, num, ok, output_files, tripsim};
use std::path::Path;

#[test]
fn run_writes_every_output_file() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = ok(dir.path(), &["run", "--out", "out"]);
    assert!(stdout.contains("BHA breakaway"), "{stdout}");
    // Every pressure of the table in kPa or MPa and psi.
    for label in [
        "max swab pressure",
        "bottom-hole pressure min / max",
        "max surge pressure",
    ] {
        let row = stdout.lines().find(|l| l.contains(label)).unwrap();
        assert!(row.contains("Pa (") && row.contains(" psi)"), "{row}");
    }
    let out = dir.path().join("out");
    assert_eq!(listing(dir.path()), ["out"]);
    assert_eq!(listing(&out), output_files());

    let trace = std::fs::read_to_string(out.join("trace.csv")).unwrap();
    let mut lines = trace.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[..7],
        ["t_s", "x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2"]
    );
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("trace.csv has no column {name}"))
    };
    for name in [
        "hook_load_N",
        "tension_top_N",
        "tension_bottom_N",
        "guide_friction_N",
        "bha_friction_N",
        "mud_force_N",
        "swab_pressure_Pa",
        "top_stuck",
    ] {
        col(name);
    }
    let rows: Vec<Vec<f64>> = lines
        .enumerate()
        .map(|(i, line)| {
            let row: Vec<f64> = line
                .split(',')
                // Empty: a value the run does not have (the transient mud model's
                // columns without the model).
                .map(|f| match f {
                    "" => f64::NAN,
                    f => f.parse().unwrap_or_else(|_| panic!("row {i}: {f:?}")),
                })
                .collect();
            assert_eq!(row.len(), header.len(), "row {i}: {line}");
            row
        })
        .collect();
    assert!(rows.len() > 100, "only {} rows", rows.len());

    let summary = json(&std::fs::read_to_string(out.join("summary.json")).unwrap());
    for key in [
        "static_stretch_m",
        "peak_hook_load_N",
        "max_swab_pressure_Pa",
        "peak_top_acceleration_m_s2",
        "peak_bha_acceleration_m_s2",
    ] {
        assert!(num(&summary, &format!("/{key}")).is_finite(), "{key}");
    }
    assert_eq!(num(&summary, "/scenario/well/bit_depth_m"), 4500.0);
    // The BHA is stuck until its breakaway and moving at the first row at or after it.
    let breakaway = num(&summary, "/bha_breakaway_time_s");
    let (t, stuck) = (col("t_s"), col("bha_stuck"));
    let first = rows.iter().position(|r| r[t] >= breakaway).unwrap();
    assert!(first > 0, "breakaway {breakaway} s at the first row");
    assert!(rows[..first].iter().all(|r| r[stuck] == 1.0));
    assert_eq!(rows[first][stuck], 0.0, "at t = {} s", rows[first][t]);
}

#[test]
fn runs_are_reproducible_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["run", "--out", "a"]);
    ok(dir.path(), &["run", "--out", "b"]);
    for file in output_files() {
        let read = |d: &str| std::fs::read(dir.path().join(d).join(&file)).unwrap();
        assert!(read("a") == read("b"), "{file} differs between two runs");
    }
}

#[test]
fn every_example_scenario_runs() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let mut count = 0;
    for entry in std::fs::read_dir(&examples).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let dir = tempfile::tempdir().unwrap();
            let p = path.to_str().unwrap();
            // A calculator scenario (well, string and mud only) is checked, not run.
            if !std::fs::read_to_string(&path)
                .unwrap()
                .contains("\n[hoist]")
            {
                ok(dir.path(), &["check", p]);
                continue;
            }
            ok(dir.path(), &["run", p, "--out", "out"]);
            let summary =
                json(&std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap());
            assert!(
                num(&summary, "/bha_breakaway_time_s") > 0.0,
                "{p}: the BHA should break free"
            );
            count += 1;
        }
    }
    assert!(count >= 2, "examples found: {count}");
}

#[test]
fn distributed_run_writes_the_force_along_the_string() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "run",
        "--set",
        "model.kind=distributed",
        "--set",
        "model.element_length=150 m",
        "--set",
        "solver.duration=8 s",
        "--out",
        "out",
    ];
    let text = ok(dir.path(), &args);
    assert!(text.contains("peak axial force"), "{text}");
    let files = listing(&dir.path().join("out"));
    for f in [
        "string_force.csv",
        "force_map.png",
        "force_envelope.png",
        "force_envelope.svg",
        "trace.csv",
    ] {
        assert!(files.contains(&f.to_string()), "{f} missing: {files:?}");
    }
    let summary = json(&std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap());
    let peak = num(&summary, "/distributed/force/peak_force_N");
    let static_at = num(&summary, "/distributed/force/static_force_N");
    assert!(peak > static_at && static_at > 0.0, "{peak} {static_at}");
    assert_eq!(summary["scenario"]["model"]["kind"], "distributed");
    let csv = std::fs::read_to_string(dir.path().join("out/string_force.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.starts_with("t_s,force_at_75m_N,"), "{header}");
    assert_eq!(
        header.split(',').count(),
        31,
        "30 elements of 150 m: {header}"
    );
    // A distributed-only key with the two-mass model is an error naming it.
    let bad = tripsim(
        dir.path(),
        &[
            "check",
            "--set",
            "model.kind=two-mass",
            "--set",
            "model.elements=10",
        ],
    );
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("model.elements"));
}
