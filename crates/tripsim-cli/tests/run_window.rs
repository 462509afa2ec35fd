//! `tripsim run`'s window verdict over the exposed open hole: summary.json, the terminal
//! table and the margin figure.

mod common;
use common::{json, ok};
use serde_json::Value;

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number: {}", v[key]))
}

/// The bit at 2900 m inside the casing, shoe at 3000 m, for both models: the least pore
/// margin is the shoe's hydrostatic overbalance less the run's largest swab. By hand
/// (1 ppg = 119.826427 kg/m3, g = 9.80665 m/s2): (1260 - 9.9 ppg) x g x 3000 cos 5 deg =
/// 73.7184 x 9.80665 x 2988.584 = 2 160 537.8 Pa; fracture - margin (14.2 ppg) lies
/// 12 940 514.8 Pa above the shoe's hydrostatic. The table prints both in kPa and psi
/// (1 psi = 6894.757 Pa), with the time and the depths, and the verdict.
#[test]
fn run_reports_the_window_over_the_open_hole() {
    let dir = tempfile::tempdir().unwrap();
    for kind in ["two-mass", "distributed"] {
        let stdout = ok(
            dir.path(),
            &[
                "run",
                "--set",
                "well.bit_depth=\"2900 m\"",
                "--set",
                "solver.duration=\"10 s\"",
                "--set",
                &format!("model.kind=\"{kind}\""),
                // The steady tables (the transient verdict: tests/annulus_pressure.rs).
                "--set",
                "mud.transient=false",
                "--out",
                kind,
            ],
        );
        let out = dir.path().join(kind);
        let s = json(&std::fs::read_to_string(out.join("summary.json")).unwrap());
        let swab = num(&s, "max_swab_pressure_Pa");
        let margin = num(&s, "min_pore_margin_Pa");
        assert!(
            (margin - (2_160_537.8 - swab)).abs() < 0.5,
            "{kind}: {margin} {swab}"
        );
        assert_eq!(num(&s, "pore_critical_depth_m"), 3000.0);
        assert!((num(&s, "pore_critical_tvd_m") - 2988.584).abs() < 1e-3);
        let surge = num(&s, "max_surge_pressure_Pa");
        let excess = num(&s, "max_fracture_excess_Pa");
        assert!(
            (excess - (surge - 12_940_514.8)).abs() < 0.5,
            "{kind}: {excess}"
        );
        assert_eq!(num(&s, "fracture_critical_depth_m"), 3000.0);
        assert!(num(&s, "min_pore_margin_time_s") > 1.0);
        assert!(num(&s, "max_fracture_excess_time_s") >= 0.0);
        assert_eq!(s["window_verdict"], "inside", "{kind}");
        assert_eq!(num(&s, "window_share_speed_m_s"), 0.7);
        let row = stdout
            .lines()
            .find(|l| l.contains("least pore margin (open hole)"))
            .unwrap_or_else(|| panic!("{stdout}"));
        let kpa = format!("{:.1} kPa ({:.1} psi)", margin / 1e3, margin / 6894.757);
        assert!(row.contains(&kpa), "{row} lacks {kpa}");
        assert!(row.contains("3000.0 m MD (2988.6 m TVD)"), "{row}");
        let row = stdout
            .lines()
            .find(|l| l.contains("largest fracture excess (open hole)"))
            .unwrap();
        // Pressures from 10 MPa on print in MPa (and psi): the excess is -12.94 MPa.
        let mpa = format!("{:.2} MPa ({:.1} psi)", excess / 1e6, excess / 6894.757);
        assert!(row.contains(&mpa), "{row} lacks {mpa}");
        assert!(
            stdout
                .lines()
                .any(|l| l.contains("window verdict") && l.contains("inside the window")),
            "{stdout}"
        );
        assert!(stdout.contains("window_margin"), "{stdout}");
        for ext in ["png", "svg"] {
            assert!(out.join(format!("window_margin.{ext}")).is_file(), "{kind}");
        }
    }
}

/// A swab that breaks the window is reported outside: the pore pressure raised to
/// 10.4 ppg leaves 1260 kg/m3 - 10.7 ppg = -22.143 kg/m3 of overbalance, below the edge
/// at every depth at rest already.
#[test]
fn run_reports_a_broken_window() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = ok(
        dir.path(),
        &[
            "run",
            "--set",
            "well.pore_pressure=\"10.4 ppg\"",
            "--set",
            "solver.duration=\"5 s\"",
            "--out",
            "out",
        ],
    );
    let s = json(&std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap());
    assert_eq!(s["window_verdict"], "below_pore_plus_margin");
    // At rest (t = 0) the margin is -22.1428 x g x TVD, least at the hole depth
    // (4482.876 m TVD): -22.1428 x 9.80665 x 4482.876 = -973 440.5 Pa (the shoe's is
    // -648 960.3); the hole depth lies below the bit and takes the whole swab, which
    // lowers it further.
    assert!(num(&s, "min_pore_margin_Pa") < -973_440.5);
    assert_eq!(num(&s, "pore_critical_depth_m"), 4500.0);
    assert!(
        stdout.contains("OUTSIDE: below pore pressure + trip margin"),
        "{stdout}"
    );
}
