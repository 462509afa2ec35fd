//! `--units field|si` and `[output] units`: the tables' column names carry the field unit
//! and their values are converted by hand-checked factors, summary.json stays SI; the
//! implausible bare numbers' warnings; the trip's per-stand zoom figures (`--stands`).

mod common;
use common::{ok, tripsim};
use std::path::Path;

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");

/// 1 klbf = 1000 lbf x 0.453 592 37 kg x 9.806 65 m/s2 = 4448.221 615 260 5 N.
const KLBF_N: f64 = 4_448.221_615_260_5;
/// 1 psi = 4.448 221 615 260 5 N / 0.0254^2 m2 = 6894.757 293 168 Pa.
const PSI_PA: f64 = 6_894.757_293_168;
/// 1 ppg = 0.453 592 37 kg / 3.785 411 784e-3 m3 = 119.826 427 317 kg/m3.
const PPG_KG_M3: f64 = 119.826_427_317;
/// 1 ft = 0.3048 m; 1 ft/min = 0.00508 m/s.
const FT_M: f64 = 0.3048;

fn table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn value(t: &(Vec<String>, Vec<Vec<String>>), column: &str, row: usize) -> f64 {
    let i =
        t.0.iter()
            .position(|c| c == column)
            .unwrap_or_else(|| panic!("no column {column} in {:?}", t.0));
    t.1[row][i].parse().unwrap()
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-9 * b.abs().max(1.0),
        "{what}: {a} against {b}"
    );
}

/// One stand of the trip-out example (`trip.to` one 28 m stand up), in SI and in field
/// units: the same numbers, converted by the hand factors above, under names carrying the
/// field unit; summary.json stays SI; the terminal speaks klbf, ft and psi.
#[test]
fn field_units_name_the_columns_and_convert_the_values() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("out.toml"), TRIP_OUT).unwrap();
    let base = ["trip", "out.toml", "--set", "trip.to=4472 m"];
    let si = ok(d, &[&base[..], &["--out", "si"]].concat());
    let field = ok(
        d,
        &[&base[..], &["--out", "field", "--units", "field"]].concat(),
    );
    assert!(si.contains("kN") && !si.contains("klbf"), "{si}");
    for unit in ["klbf", " ft ", "ft MD", "psi (", "ppg"] {
        assert!(field.contains(unit), "{unit} not in: {field}");
    }
    let (s, f) = (
        table(&d.join("si/stands.csv")),
        table(&d.join("field/stands.csv")),
    );
    for name in [
        "bit_start_ft",
        "peak_hook_load_klbf",
        "max_swab_psi",
        "min_emw_ppg",
        "cruise_speed_ft_min",
        "trip_tank_bbl",
        "gel_strength_lbf_100ft2",
        "stand",
        "window",
        "time_in_motion_s",
    ] {
        assert!(f.0.contains(&name.to_string()), "{name} not in {:?}", f.0);
    }
    assert!(!f.0.iter().any(|c| c.ends_with("_N") || c.ends_with("_Pa")));
    close(
        value(&f, "peak_hook_load_klbf", 0) * KLBF_N,
        value(&s, "peak_hook_load_N", 0),
        "peak hook load",
    );
    close(
        value(&f, "max_swab_psi", 0) * PSI_PA,
        value(&s, "max_swab_Pa", 0),
        "max swab",
    );
    close(
        value(&f, "min_emw_ppg", 0) * PPG_KG_M3,
        value(&s, "min_emw_kg_m3", 0),
        "least EMW",
    );
    // The bit starts on bottom: 4500 m / 0.3048 = 14 763.779 527 559 055 ft.
    close(
        value(&f, "bit_start_ft", 0),
        14_763.779_527_559_055,
        "bit start",
    );
    close(
        value(&f, "cruise_speed_ft_min", 0) * FT_M / 60.0,
        value(&s, "cruise_speed_m_s", 0),
        "cruise speed",
    );
    let (ts, tf) = (
        table(&d.join("si/trace.csv")),
        table(&d.join("field/trace.csv")),
    );
    assert_eq!(
        &tf.0[..5],
        ["t_s", "stand", "slips", "bit_depth_ft", "hook_load_klbf"]
    );
    let last = ts.1.len() - 1;
    close(
        value(&tf, "hook_load_klbf", last) * KLBF_N,
        value(&ts, "hook_load_N", last),
        "trace hook load",
    );
    // summary.json is SI in every unit system.
    let summary = |p: &str| std::fs::read_to_string(d.join(p).join("summary.json")).unwrap();
    assert_eq!(summary("si"), summary("field"));
    // The figures' axes in field units.
    let svg = std::fs::read_to_string(d.join("field/broomstick.svg")).unwrap();
    assert!(svg.contains("hook load [klbf]") && svg.contains("bit depth, measured [ft]"));
    let svg = std::fs::read_to_string(d.join("si/broomstick.svg")).unwrap();
    assert!(svg.contains("hook load [kN]") && svg.contains("bit depth, measured [m]"));
}

/// `[output] units = "field"` in the scenario writes field units, `--units si` wins over
/// it, and a bad value is refused naming the key, before anything is written.
#[test]
fn output_units_in_the_scenario_and_the_flag_wins() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let field = format!("{TRIP_OUT}\n[output]\nunits = \"field\"\n");
    std::fs::write(d.join("f.toml"), &field).unwrap();
    let env = ["envelope", "f.toml", "--step", "1000 m"];
    let stdout = ok(d, &[&env[..], &["--out", "a"]].concat());
    assert!(stdout.contains("bit depth [ft]"), "{stdout}");
    let (header, _) = table(&d.join("a/envelope.csv"));
    assert_eq!(
        &header[..3],
        ["bit_depth_ft", "tvd_ft", "swab_allowance_psi"]
    );
    ok(d, &[&env[..], &["--out", "b", "--units", "si"]].concat());
    let (header, _) = table(&d.join("b/envelope.csv"));
    assert_eq!(&header[..3], ["bit_depth_m", "tvd_m", "swab_allowance_Pa"]);

    std::fs::write(d.join("bad.toml"), field.replace("\"field\"", "\"metric\"")).unwrap();
    let o = tripsim(d, &["envelope", "bad.toml", "--out", "c"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("output.units: unknown unit system \"metric\"; expected \"si\" or \"field\""),
        "{err}"
    );
    assert!(!d.join("c").exists());
    let o = tripsim(
        d,
        &["envelope", "f.toml", "--units", "metric", "--out", "c"],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("--units"), "{err}");
    assert!(!d.join("c").exists());
}

/// A bare `--set mud.density=11` (meant as ppg) warns on standard error, naming the unit
/// likely meant and how to write it, and the command still runs (exit 0); the same value
/// in a scenario file gets the file's spelling; an invalid value's error carries the hint.
#[test]
fn implausible_bare_numbers_warn_with_the_unit_meant() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = tripsim(d, &["check", "--set", "mud.density=11"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    // 11 ppg = 11 x 119.826 kg/m3 = 1318 kg/m3.
    assert!(
        err.contains(
            "warning: mud.density = 11 kg/m3 is implausible; did you mean 11 ppg (1318 \
             kg/m3)? write it with its unit: --set mud.density=\"11 ppg\""
        ),
        "{err}"
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("valid"));
    // A diameter written in inches: 8.5 in = 0.2159 m.
    let text = TRIP_OUT.replace("hole_diameter = \"8 1/2 in\"", "hole_diameter = 8.5");
    std::fs::write(d.join("in.toml"), text).unwrap();
    let o = tripsim(d, &["check", "in.toml"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(
            "warning: well.hole_diameter = 8.5 m is implausible; did you mean 8.5 in (0.2159 \
             m)? write it with its unit: hole_diameter = \"8.5 in\" in the scenario file"
        ),
        "{err}"
    );
    // Plausible values say nothing.
    let o = tripsim(d, &["check", "--set", "mud.density=1260"]);
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // Invalid as well: the error carries the hint.
    let o = tripsim(d, &["check", "--set", "mud.density=-11"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("mud.density: mud density must be positive"),
        "{err}"
    );
    assert!(
        err.contains("note: mud.density = -11 kg/m3 is implausible"),
        "{err}"
    );
}

/// `--stands` draws a zoom of each stand asked for; by default the first, the worst and
/// the last; a bad list is refused before any run, naming the flag.
#[test]
fn stand_zooms_and_bad_stand_lists() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("out.toml"), TRIP_OUT).unwrap();
    // Two stands: 4500 m to 4444 m.
    let base = ["trip", "out.toml", "--set", "trip.to=4444 m"];
    let stdout = ok(d, &[&base[..], &["--out", "a", "--stands", "2"]].concat());
    assert!(stdout.contains("stand_2"), "{stdout}");
    for f in ["stand_2", "hook_load", "trip_schedule", "broomstick", "emw"] {
        for ext in ["png", "svg"] {
            assert!(d.join(format!("a/{f}.{ext}")).is_file(), "{f}.{ext}");
        }
    }
    assert!(!d.join("a/stand_1.png").exists());
    let svg = std::fs::read_to_string(d.join("a/stand_2.svg")).unwrap();
    assert!(svg.contains("Stand 2 (asked)"), "title");
    ok(d, &[&base[..], &["--out", "b"]].concat());
    assert!(d.join("b/stand_1.png").is_file() && d.join("b/stand_2.png").is_file());
    for (list, why) in [
        ("0-1", "--stands 0-1: stands are numbered from 1"),
        ("2-1", "--stands 2-1: the range 2-1 runs backwards"),
        (
            "3",
            "--stands 3: the trip has 2 stands; stand 3 is past the last",
        ),
        (
            "one",
            "--stands one: \"one\" is not a stand number or a range of them",
        ),
    ] {
        let o = tripsim(d, &[&base[..], &["--out", "c", "--stands", list]].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{list}: {err}");
        assert!(err.contains(why), "{list}: {err}");
        assert!(
            !err.contains("tripping"),
            "{list}: ran before refusing: {err}"
        );
        assert!(!d.join("c").exists(), "{list}: wrote an output");
    }
}
