//! Command-line tests: run the real `tripsim` binary, each test in its own temporary
//! working directory, and check the files it writes and the errors it reports.

mod common;
use common::{json, ok, tripsim};
use serde_json::Value;
use std::path::Path;
use std::process::Output;

const EXAMPLE: &str = include_str!("../../../examples/paper-4500m.toml");
const FIGURES: [&str; 6] = [
    "displacement",
    "velocity",
    "acceleration",
    "tension",
    "pressure",
    "window_margin",
];

fn num(v: &Value, pointer: &str) -> f64 {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{pointer} is not a number"))
}

/// Sorted names of the entries of `dir`.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Every file a run writes.
fn output_files() -> Vec<String> {
    let mut files = vec![
        "summary.json".to_string(),
        "trace.csv".to_string(),
        "tripsim-manifest.txt".to_string(),
    ];
    for f in FIGURES {
        files.extend([format!("{f}.png"), format!("{f}.svg")]);
    }
    files.sort();
    files
}

fn check_json(dir: &Path, args: &[&str]) -> Value {
    json(&ok(dir, &[&["check", "--json"], args].concat()))
}

#[test]
fn run_writes_every_output_file() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = ok(dir.path(), &["run", "--out", "out"]);
    assert!(stdout.contains("BHA breakaway"), "{stdout}");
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
                .map(|f| f.parse().unwrap_or_else(|_| panic!("row {i}: {f:?}")))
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
fn run_replaces_the_output_directory_and_cleans_up() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results").join("out");
    ok(dir.path(), &["run", "--out", "results/out"]);
    let manifest = std::fs::read_to_string(out.join("tripsim-manifest.txt")).unwrap();
    assert!(manifest.lines().any(|l| l == "trace.csv"), "{manifest}");
    // A folder tripsim wrote is replaced, and nothing is left beside it.
    std::fs::write(out.join("trace.csv"), "old").unwrap();
    ok(dir.path(), &["run", "--out", "results/out"]);
    assert_ne!(std::fs::read(out.join("trace.csv")).unwrap(), b"old");
    assert_eq!(listing(&out), output_files());
    assert_eq!(listing(out.parent().unwrap()), ["out"]);

    // An existing file is not replaced, and `.` cannot be; neither leaves anything behind.
    std::fs::write(dir.path().join("file"), "mine").unwrap();
    for target in ["file", "."] {
        let o = tripsim(dir.path(), &["run", "--out", target]);
        assert!(!o.status.success(), "--out {target} succeeded");
        assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
    }
    assert_eq!(std::fs::read(dir.path().join("file")).unwrap(), b"mine");
    assert_eq!(listing(dir.path()), ["file", "results"]);
}

/// Run, insist on failure before any work, and return stderr.
fn refused(dir: &Path, args: &[&str]) -> String {
    let o = tripsim(dir, args);
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "tripsim {args:?}: {stderr}");
    assert!(o.stdout.is_empty(), "tripsim {args:?} printed results");
    assert!(stderr.contains("--out"), "{stderr}");
    stderr
}

#[test]
fn out_keeps_a_users_file_in_the_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    for cmd in [
        &["run", "--out", "results"][..],
        &["envelope", "--out", "results"],
        &["modes", "--out", "results"],
    ] {
        let e = refused(dir.path(), cmd);
        assert!(e.contains("did not write"), "{e}");
        assert_eq!(listing(&out), ["notes.txt"]);
        assert_eq!(listing(dir.path()), ["results"]);
    }
    // The same when tripsim wrote the folder and a file was added to it later.
    ok(dir.path(), &["run", "--out", "mine"]);
    std::fs::write(dir.path().join("mine/notes.txt"), "mine").unwrap();
    let e = refused(dir.path(), &["run", "--out", "mine"]);
    assert!(e.contains("notes.txt"), "{e}");
    assert_eq!(
        std::fs::read(dir.path().join("mine/notes.txt")).unwrap(),
        b"mine"
    );
    let mut expected = output_files();
    expected.push("notes.txt".into());
    expected.sort();
    assert_eq!(listing(&dir.path().join("mine")), expected);
    // A symbolic link is not replaced, even to a folder tripsim wrote.
    #[cfg(unix)]
    {
        ok(dir.path(), &["run", "--out", "clean"]);
        std::os::unix::fs::symlink("clean", dir.path().join("link")).unwrap();
        let e = refused(dir.path(), &["run", "--out", "link"]);
        assert!(e.contains("symbolic link"), "{e}");
        assert!(dir.path().join("link").is_symlink());
        assert_eq!(listing(&dir.path().join("clean")), output_files());
    }
}

#[test]
fn out_refuses_the_scenario_folder_and_the_working_folder() {
    let dir = tempfile::tempdir().unwrap();
    let inner = dir.path().join("a").join("b");
    std::fs::create_dir_all(&inner).unwrap();
    std::fs::write(inner.join("case.toml"), EXAMPLE).unwrap();
    // An empty folder is replaced without a manifest; these folders are still refused.
    std::fs::create_dir(dir.path().join("empty")).unwrap();
    let pwd = dir.path().to_str().unwrap().to_string();
    let cases: [(&Path, Vec<&str>, &str); 5] = [
        (
            dir.path(),
            vec!["run", "a/b/case.toml", "--out", "a/b"],
            "scenario",
        ),
        (
            dir.path(),
            vec!["envelope", "a/b/case.toml", "--out", "a"],
            "scenario",
        ),
        (dir.path(), vec!["run", "--out", &pwd], "working folder"),
        (
            &inner,
            vec!["run", "case.toml", "--out", "../b"],
            "working folder",
        ),
        (&inner, vec!["modes", "--out", "../../a"], "working folder"),
    ];
    for (cwd, args, what) in cases {
        let e = refused(cwd, &args);
        assert!(e.contains(what), "{args:?}: {e}");
        assert_eq!(listing(&inner), ["case.toml"], "{args:?}");
        assert_eq!(listing(dir.path()), ["a", "empty"], "{args:?}");
    }
    ok(dir.path(), &["run", "--out", "empty"]);
    assert_eq!(listing(&dir.path().join("empty")), output_files());
}

/// A spawned `tripsim` that is killed if the test fails before it ends.
#[cfg(unix)]
struct Spawned(std::process::Child);

#[cfg(unix)]
impl Spawned {
    fn new(dir: &Path, args: &[&str]) -> Self {
        let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("tripsim"))
            .current_dir(dir)
            .args(args)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        Self(child)
    }

    /// Send `signal` (e.g. "-INT") with kill(1).
    fn signal(&self, signal: &str) {
        let sent = std::process::Command::new("kill")
            .args([signal, &self.0.id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
    }
}

#[cfg(unix)]
impl Drop for Spawned {
    fn drop(&mut self) {
        if let Ok(None) = self.0.try_wait() {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

/// A run into `out` whose 300 001 rows take a few seconds to write: long enough to
/// interrupt or kill while its temporary folder exists.
#[cfg(unix)]
fn slow_writing_run(dir: &std::path::Path) -> Spawned {
    Spawned::new(
        dir,
        &[
            "run",
            "--set",
            "solver.duration=30 s",
            "--set",
            "solver.output_interval=0.0001 s",
            "--out",
            "out",
        ],
    )
}

/// An interrupted write removes its temporary folder: spawn a run whose files take a few
/// seconds to write, wait until the temporary folder appears, then send SIGINT.
#[cfg(unix)]
#[test]
fn an_interrupted_write_leaves_nothing_behind() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = slow_writing_run(dir.path());
    let started = std::time::Instant::now();
    let staging = || {
        listing(dir.path())
            .iter()
            .any(|n| n.starts_with(".tripsim-out-"))
    };
    while !staging() {
        assert!(
            started.elapsed() < std::time::Duration::from_secs(120),
            "no temporary folder appeared"
        );
        assert!(child.0.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.signal("-INT");
    let status = child.0.wait().unwrap();
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.0.stderr.take().unwrap(), &mut stderr).unwrap();
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted"), "{stderr}");
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

#[test]
fn check_prints_the_derived_model() {
    let dir = tempfile::tempdir().unwrap();
    let text = ok(dir.path(), &["check"]);
    for needle in [
        "valid",
        "k = EA/L",
        "static stretch",
        "hook load at rest",
        "BHA mass",
    ] {
        assert!(text.contains(needle), "no {needle:?} in:\n{text}");
    }
    let doc = check_json(dir.path(), &[]);
    assert!(doc["scenario"].is_object() && doc["derived"].is_object());
    ok(dir.path(), &["run", "--out", "out"]);
    let summary = json(&std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap());
    let (check, run) = (
        num(&doc, "/derived/static_stretch_m"),
        num(&summary, "/static_stretch_m"),
    );
    assert!((check - run).abs() <= 1e-9, "check {check} m, run {run} m");
}

#[test]
fn set_overrides_the_default_and_a_given_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("case.toml"), EXAMPLE).unwrap();
    let ppg_kg_m3 = 0.453_592_37 / 3.785_411_784e-3;
    let base = check_json(dir.path(), &[]);
    let heavy = check_json(dir.path(), &["--set", "mud.density=11 ppg"]);
    let density = num(&heavy, "/scenario/mud/density_kg_m3");
    assert!((density - 11.0 * ppg_kg_m3).abs() < 1e-9, "{density}");
    let hook = "/derived/hook_load_at_rest_N";
    assert!(num(&heavy, hook) < num(&base, hook));
    assert_eq!(
        check_json(dir.path(), &["case.toml", "--set", "mud.density=11 ppg"]),
        heavy
    );
    assert_eq!(check_json(dir.path(), &["case.toml"]), base);
}

#[test]
fn bad_input_is_one_line_naming_the_key_and_writes_nothing() {
    let set = |s: &'static str| vec!["--set", s];
    let file = |s: &'static str| vec![s];
    let example_with = |from: &str, to: &str| {
        assert!(EXAMPLE.contains(from));
        Some(EXAMPLE.replacen(from, to, 1))
    };
    let depth = "depth = \"4500 m\"";
    #[rustfmt::skip]
    let cases: Vec<(Vec<&str>, Option<String>, &str, &str)> = vec![
        (set("well.depth=abc"), None, "well.depth", "not a number"),
        (set("mud.density=10 ppgg"), None, "mud.density", "unknown unit \"ppgg\" for a density"),
        (set("well.depth=5 kg"), None, "well.depth", "\"kg\" is a unit of mass"),
        (set("well.depth=true"), None, "well.depth", "expected a number (SI) or a string with a unit"),
        (set("string.pipe_id=5 in"), None, "string.pipe_id", "must be smaller than pipe OD"),
        (set("well.hole_diameter=4 in"), None, "well.hole_diameter", "must exceed the largest string OD"),
        (set("string.bha[0].length=-10 m"), None, "string.bha[0].length", "must not be negative"),
        (set("rig.topdrive_mass=-1 t"), None, "rig.topdrive_mass", "must not be negative"),
        (set("mud.density=-1200"), None, "mud.density", "must be positive"),
        (set("friction.static=1.5"), None, "friction.static", "must lie in [0, 1]"),
        (set("rig.guide_kinetic_friction=-0.1"), None, "rig.guide_kinetic_friction", "must lie in [0, 1]"),
        (set("friction.static=0.1"), None, "friction.static", "below the kinetic coefficient 0.25"),
        (set("mud.yield_point=nan"), None, "mud.yield_point", "not finite"),
        (set("well.depth=NaN m"), None, "well.depth", "not finite"),
        (set("rig.lines_strung=ten"), None, "rig.lines_strung", "expected an integer"),
        (set("mud.colour=3"), None, "mud.colour", "unknown key `colour`"),
        (set("pump.rate=3"), None, "pump", "unknown key `pump`"),
        (set("mud.density"), None, "--set", "not of the form key.path=value"),
        (set("hoist.travel=60 m"), None, "hoist.travel", "run the block into the crown"),
        (set("mud.rheology=foo"), None, "mud.rheology", "unknown rheology \"foo\""),
        (set("mud.rheology=power-law"), None, "mud.plastic_viscosity", "not a parameter of the power-law rheology"),
        (set("mud.flow_model=turbulent"), None, "mud.flow_model", "unknown flow model"),
        (set("string.end=half"), None, "string.end", "unknown string end"),
        (set("mud.clinging_constant=auto"), None, "mud.clinging_constant", "or \"computed\""),
        (set("well.fracture_pressure=9 ppg"), None, "well.fracture_pressure", "must exceed the pore pressure"),
        (set("mud.fann.r600=50"), None, "mud.fann.r300", "missing"),
        (file("s.toml"), example_with(depth, "depht = 4500"), "well.depht", "unknown key `depht`"),
        (file("s.toml"), example_with(depth, ""), "well.depth", "missing"),
        (file("s.toml"), example_with("[mud]", "[mud]\ndensity = 1"), "s.toml", "duplicate key `density`"),
        (file("s.toml"), Some("this is [not toml\n".into()), "s.toml", "not valid TOML at line 1, column 6"),
        (file("nowhere.toml"), None, "nowhere.toml", "cannot read scenario"),
    ];
    for (input, scenario, key, reason) in cases {
        let dir = tempfile::tempdir().unwrap();
        if let Some(text) = &scenario {
            std::fs::write(dir.path().join("s.toml"), text).unwrap();
        }
        let before = listing(dir.path());
        let mut messages = Vec::new();
        for command in [&["run", "--out", "out"][..], &["check"]] {
            let o = tripsim(dir.path(), &[command, &input].concat());
            let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
            assert!(!o.status.success(), "{command:?} {input:?} succeeded");
            assert!(o.stdout.is_empty(), "{input:?}: stdout {:?}", o.stdout);
            let lines: Vec<&str> = stderr.lines().collect();
            assert!(
                lines.len() == 1 && lines[0].starts_with("error: "),
                "{input:?}: not one error line:\n{stderr}"
            );
            assert!(
                stderr.contains(&format!("{key}: ")) && stderr.contains(reason),
                "{input:?}: expected {key:?} and {reason:?} in {stderr}"
            );
            assert!(
                !stderr.contains("untagged") && !stderr.contains("Raw"),
                "{stderr}"
            );
            messages.push(stderr);
        }
        assert_eq!(messages[0], messages[1], "run and check disagree");
        assert_eq!(listing(dir.path()), before, "{input:?} left files behind");
    }
}

#[test]
fn help_works() {
    let dir = tempfile::tempdir().unwrap();
    for args in [&["--help"][..], &["run", "--help"], &["check", "--help"]] {
        let text = ok(dir.path(), args);
        assert!(text.contains("Usage"), "{text}");
    }
    assert!(ok(dir.path(), &["run", "--help"]).contains("--set"));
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
fn swab_calculator_gives_signed_pressures_per_section() {
    let dir = tempfile::tempdir().unwrap();
    let out = json(&ok(dir.path(), &["swab", "--speed", "90 ft/min", "--json"]));
    let dp = num(&out, "/pressure_change_Pa");
    assert!(dp < 0.0, "pulling out swabs: {dp}");
    let sections = out["sections"].as_array().expect("sections");
    assert_eq!(
        sections.len(),
        3,
        "drill pipe in casing, in open hole, collars"
    );
    let sum: f64 = sections
        .iter()
        .map(|s| s["pressure_change_Pa"].as_f64().unwrap())
        .sum();
    assert!((sum / dp - 1.0).abs() < 1e-12);
    assert!((num(&out, "/speed_m_s") - 90.0 * 0.3048 / 60.0).abs() < 1e-12);
    // Running in at the same speed surges; faster surges more.
    let inn = json(&ok(
        dir.path(),
        &["swab", "--speed", "0.4572", "--direction", "in", "--json"],
    ));
    assert!(num(&inn, "/pressure_change_Pa") > 0.0);
    let fast = json(&ok(
        dir.path(),
        &["swab", "--speed", "1.2", "--direction", "in", "--json"],
    ));
    assert!(num(&fast, "/pressure_change_Pa") > num(&inn, "/pressure_change_Pa"));
    let text = ok(dir.path(), &["swab", "--speed", "0.5"]);
    assert!(
        text.contains("bottom-hole pressure") && text.contains("laminar"),
        "{text}"
    );
    assert!(
        listing(dir.path()).is_empty(),
        "the calculator writes no files"
    );
    let bad = tripsim(dir.path(), &["swab", "--speed", "fast"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--speed"));
}

#[test]
fn envelope_writes_its_files_and_needs_the_window() {
    let dir = tempfile::tempdir().unwrap();
    let out = json(&ok(
        dir.path(),
        &["envelope", "--step", "250 m", "--json", "--out", "env"],
    ));
    let rows = out["rows"].as_array().expect("rows");
    assert_eq!(rows.last().unwrap()["bit_depth_m"].as_f64(), Some(4500.0));
    for r in rows {
        assert!(r["max_pull_speed_m_s"].as_f64().unwrap() > 0.0);
        assert!(
            r["max_run_speed_m_s"].as_f64().unwrap() > r["max_pull_speed_m_s"].as_f64().unwrap()
        );
    }
    assert_eq!(
        listing(&dir.path().join("env")),
        [
            "envelope.csv",
            "envelope.png",
            "envelope.svg",
            "tripsim-manifest.txt"
        ]
    );
    // Without a pore pressure the envelope cannot be drawn: one message naming the key.
    let file = dir.path().join("no-window.toml");
    std::fs::write(&file, EXAMPLE.replace("pore_pressure = \"9.6 ppg\"", "")).unwrap();
    let bad = tripsim(
        dir.path(),
        &["envelope", file.to_str().unwrap(), "--out", "env2"],
    );
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("well.pore_pressure"));
    assert!(!dir.path().join("env2").exists());
}

#[test]
fn modes_lists_ascending_frequencies_and_writes_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let out = json(&ok(
        dir.path(),
        &[
            "modes",
            "--element-length",
            "50 m",
            "--count",
            "5",
            "--json",
        ],
    ));
    let f: Vec<f64> = out["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(f.len(), 5);
    assert!(f.windows(2).all(|w| w[0] < w[1]), "{f:?}");
    assert!(
        f[0] > 0.2 && f[0] < 0.25,
        "first mode of the default case: {f:?}"
    );
    let free = json(&ok(
        dir.path(),
        &[
            "modes",
            "--elements",
            "20",
            "--top",
            "free",
            "--count",
            "2",
            "--json",
            "--out",
            "free",
        ],
    ));
    assert_eq!(
        free["frequencies_hz"][0].as_f64(),
        Some(0.0),
        "a free string has a rigid-body mode"
    );
    assert!(listing(&dir.path().join("out-modes")).contains(&"modes.csv".to_string()));
    let text = ok(
        dir.path(),
        &[
            "modes",
            "--elements",
            "10",
            "--count",
            "3",
            "--top",
            "fixed",
            "--out",
            "fixed",
        ],
    );
    assert!(
        text.contains("mode 3") && text.contains("top fixed"),
        "{text}"
    );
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
    assert!(header.starts_with("t_s,F_"), "{header}");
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

/// Run `tripsim ARGS` in `dir` with standard output sent to `stdout`.
#[cfg(unix)]
fn tripsim_to(dir: &Path, args: &[&str], stdout: std::process::Stdio) -> Output {
    std::process::Command::new(assert_cmd::cargo::cargo_bin("tripsim"))
        .current_dir(dir)
        .args(args)
        .stdout(stdout)
        .stderr(std::process::Stdio::piped())
        .output()
        .unwrap()
}

/// A reader that closes standard output early (`tripsim check | head -c 1`) ends the
/// command quietly with status 0: here the reader is gone before the first write.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    for args in [
        &["check"][..],
        &["check", "--json"],
        &["swab", "--speed", "1 m/s"],
        &["run", "--out", "out"],
    ] {
        let (write_end, read_end) = std::os::unix::net::UnixStream::pair().unwrap();
        drop(read_end);
        let o = tripsim_to(
            dir.path(),
            args,
            std::os::fd::OwnedFd::from(write_end).into(),
        );
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}

/// A full disk under standard output is an error naming it, not a panic.
#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_is_an_error_naming_the_path() {
    let dir = tempfile::tempdir().unwrap();
    for args in [&["check"][..], &["run", "--out", "out"]] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = tripsim_to(dir.path(), args, full.into());
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
        assert!(stderr.contains("/dev/full"), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

/// Work past the bounds is refused before it starts, naming the key and the estimate.
#[test]
fn work_past_the_bounds_is_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 3] = [
        (
            &[
                "run",
                "--set",
                "model.kind=distributed",
                "--set",
                "model.elements=1000000",
            ],
            "model.elements: 1000000 would take about",
        ),
        (
            &[
                "run",
                "--set",
                "model.kind=distributed",
                "--set",
                "model.time_step=1e-9 s",
            ],
            "model.time_step: 1e-9 s would take about 2.706e13 node steps",
        ),
        (
            &[
                "run",
                "--set",
                "solver.duration=1e9 s",
                "--set",
                "solver.output_interval=1000 s",
            ],
            "solver.duration: 1e9 s would take about 1e6 output rows",
        ),
    ];
    for (args, message) in cases {
        let o = tripsim(dir.path(), args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
        assert!(stderr.contains("pass --allow-long"), "{args:?}: {stderr}");
        assert!(listing(dir.path()).is_empty(), "{args:?} wrote files");
    }
}

/// Work past the memory bound (4 GB) is refused with and without `--allow-long`, which
/// lifts the time bound only (unchecked, an output interval of 1e-9 s with --allow-long
/// would abort allocating 480 GB). 6e10 + 1 rows of 170 bytes are 10 TB; 1e9 s at 0.01 s, 1e11 rows,
/// 17 TB; the envelope at 1e-9 m, 4.35e12 depths of 215 bytes, 940 TB.
#[test]
fn memory_past_the_bound_is_refused_even_with_allow_long() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 3] = [
        (
            &["run", "--set", "solver.output_interval=1e-9 s"],
            "solver.output_interval: 1e-9 s would need about 10 TB of memory for 6e10 output rows over 60 s simulated, past the bound of 4 GB",
        ),
        (
            &["run", "--set", "solver.duration=1e9 s"],
            "solver.duration: 1e9 s would need about 17 TB of memory for 1e11 output rows",
        ),
        (
            &["envelope", "--step", "1e-9 m"],
            "--step: 1e-9 m would need about 940 TB of memory for 4.35e12 bit depths",
        ),
    ];
    for (args, message) in cases {
        for allow in [false, true] {
            let mut args = args.to_vec();
            if allow {
                args.push("--allow-long");
            }
            let o = tripsim(dir.path(), &args);
            let stderr = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
            assert!(stderr.contains(message), "{args:?}: {stderr}");
            assert!(
                stderr.contains("--allow-long lifts the time bound, never the memory bound"),
                "{args:?}: {stderr}"
            );
            assert!(o.stdout.is_empty(), "{args:?} printed results");
            assert!(listing(dir.path()).is_empty(), "{args:?} wrote files");
        }
    }
}

/// `--allow-long` starts the work anyway, and a run shows its progress on a standard
/// error that is not a terminal; SIGTERM then ends it.
#[cfg(unix)]
#[test]
fn allow_long_starts_the_work_and_progress_shows_without_a_terminal() {
    use std::io::BufRead;
    let dir = tempfile::tempdir().unwrap();
    let mut child = Spawned::new(
        dir.path(),
        &[
            "run",
            "--allow-long",
            "--set",
            "solver.duration=1e9 s",
            "--set",
            "solver.output_interval=1000 s",
            "--out",
            "out",
        ],
    );
    let stderr = child.0.stderr.take().unwrap();
    let (send, lines) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stderr).lines() {
            if send.send(line.unwrap()).is_err() {
                break;
            }
        }
    });
    let first = lines
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("no progress line within 60 s");
    assert!(first.starts_with("simulating: "), "{first}");
    assert!(first.contains("% after "), "{first}");
    child.signal("-TERM");
    assert_eq!(child.0.wait().unwrap().code(), Some(130));
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

/// Run `check` with `sets` and return the one-line error.
fn check_error(dir: &Path, sets: &[&str]) -> String {
    let mut args = vec!["check"];
    for s in sets {
        args.extend(["--set", s]);
    }
    let o = tripsim(dir, &args);
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{sets:?}: {stderr}");
    assert!(o.stdout.is_empty(), "{sets:?}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    stderr
}

#[test]
fn messages_show_the_value_as_written_and_in_si() {
    let dir = tempfile::tempdir().unwrap();
    let e = check_error(dir.path(), &["mud.gel_strength=-20 lbf/100ft2"]);
    assert!(
        e.contains("mud.gel_strength: gel strength must not be negative, got \"-20 lbf/100ft2\" (-9.576 Pa)"),
        "{e}"
    );
    // A bare number is SI: shown with the SI unit.
    let e = check_error(dir.path(), &["mud.gel_strength=-3"]);
    assert!(e.contains("got -3 Pa"), "{e}");
    let e = check_error(dir.path(), &["string.pipe_od=-4.5 in"]);
    assert!(e.contains("got \"-4.5 in\" (-0.1143 m)"), "{e}");
}

#[test]
fn tiny_values_print_in_a_few_digits() {
    let dir = tempfile::tempdir().unwrap();
    let e = check_error(dir.path(), &["well.depth=1e-320 m"]);
    assert!(e.contains("1e-320 m"), "{e}");
    assert!(e.len() < 200, "{} characters: {e}", e.len());
    assert!(!e.contains("0000000"), "{e}");
}

#[test]
fn an_element_longer_than_the_string_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let e = check_error(
        dir.path(),
        &["model.kind=distributed", "model.element_length=10000 m"],
    );
    assert!(
        e.contains(
            "model.element_length: element length \"10000 m\" is longer than the string (4500 m)"
        ),
        "{e}"
    );
    let e = check_error(
        dir.path(),
        &["model.kind=distributed", "model.element_length=1e-9 m"],
    );
    assert!(
        e.contains("model.element_length: element length \"1e-9 m\" gives about 4.5e12 elements"),
        "{e}"
    );
    // The whole string as one element is still a mesh.
    ok(
        dir.path(),
        &[
            "check",
            "--set",
            "model.kind=distributed",
            "--set",
            "model.element_length=4500 m",
        ],
    );
}

#[test]
fn a_set_value_cannot_smuggle_in_another_key() {
    let dir = tempfile::tempdir().unwrap();
    for set in [
        "solver.tolerance=1e-6\nrig.lines_strung=99",
        "solver.tolerance=1e-6\r\n[rig]\nlines_strung = 99",
        "mud.density=1260 kg/m3\nmud.gel_strength=\"-20 Pa\"",
    ] {
        let e = check_error(dir.path(), &[set]);
        assert!(e.contains("--set: "), "{e}");
        assert!(e.contains("line break"), "{e}");
    }
}

/// `--out sub/.` is the folder `sub` for every command with `--out` (not normalised, it
/// would pass the up-front check and fail after all the work, moving the output to
/// `sub/.`).
#[test]
fn out_with_a_trailing_dot_is_the_folder_itself() {
    let dir = tempfile::tempdir().unwrap();
    let runs: [(&[&str], &str); 4] = [
        (&["run"], "summary.json"),
        (&["envelope"], "envelope.csv"),
        (&["modes", "--count", "2"], "modes.csv"),
        (
            &["sweep", "--vary", "damping.loss_factor=0.005:0.01:2"],
            "sweep.csv",
        ),
    ];
    for (k, (args, file)) in runs.iter().enumerate() {
        for out in [format!("sub{k}/."), format!("nest{k}/./deep/./.")] {
            let mut args = args.to_vec();
            args.extend(["--out", &out]);
            let stdout = ok(dir.path(), &args);
            let folder = out.trim_end_matches("/.").replace("/./", "/");
            assert!(dir.path().join(&folder).join(file).is_file(), "{args:?}");
            assert!(stdout.contains(&format!("wrote {folder}/")), "{stdout}");
            // Written again over itself: replaced, nothing left beside it.
            ok(dir.path(), &args);
            let parent = dir.path().join(&folder).parent().unwrap().to_path_buf();
            assert!(
                listing(&parent)
                    .iter()
                    .all(|n| !n.starts_with(".tripsim-out-")),
                "{args:?}: {:?}",
                listing(&parent)
            );
        }
    }
    // `.` and `sub/..` remain refused before any work.
    for out in ["./.", "sub0/.."] {
        let e = refused(dir.path(), &["run", "--out", out]);
        assert!(e.contains("not . or .."), "{e}");
    }
}

/// A temporary folder left by SIGKILL is removed by the next command writing into the
/// same parent folder, since its name and manifest name its writer and that process is
/// gone; folders tripsim cannot prove its own and stale are left alone.
#[cfg(unix)]
#[test]
fn a_folder_left_by_sigkill_is_removed_by_the_next_run() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = slow_writing_run(dir.path());
    let started = std::time::Instant::now();
    let staged = || {
        listing(dir.path())
            .into_iter()
            .filter(|n| n.starts_with(".tripsim-out-"))
            .collect::<Vec<_>>()
    };
    while staged().is_empty() {
        assert!(
            started.elapsed() < std::time::Duration::from_secs(120),
            "no temporary folder appeared"
        );
        assert!(child.0.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    // The manifest is written with the folder; give it a moment, then SIGKILL.
    std::thread::sleep(std::time::Duration::from_millis(50));
    child.signal("-KILL");
    child.0.wait().unwrap();
    let left = staged();
    assert_eq!(left.len(), 1, "{left:?}");
    let pid = child.0.id();
    assert!(
        left[0].starts_with(&format!(".tripsim-out-{pid}-")),
        "{left:?}"
    );
    let manifest =
        std::fs::read_to_string(dir.path().join(&left[0]).join("tripsim-manifest.txt")).unwrap();
    assert!(
        manifest
            .lines()
            .any(|l| l.starts_with(&format!("# writer pid {pid} start "))),
        "{manifest}"
    );

    // Look-alikes tripsim cannot prove its own and stale: no manifest; a manifest that
    // names another writer; a writer that is running (this test, with its start time);
    // a folder inside.
    let me = std::process::id();
    let stat = std::fs::read_to_string(format!("/proc/{me}/stat")).unwrap();
    let my_start: u64 = stat[stat.rfind(')').unwrap() + 1..]
        .split_whitespace()
        .nth(19)
        .unwrap()
        .parse()
        .unwrap();
    let fake = |name: &str, manifest: Option<String>, sub: bool| {
        let d = dir.path().join(name);
        std::fs::create_dir(&d).unwrap();
        std::fs::write(d.join("notes.txt"), "mine").unwrap();
        if let Some(m) = manifest {
            std::fs::write(d.join("tripsim-manifest.txt"), m).unwrap();
        }
        if sub {
            std::fs::create_dir(d.join("keep")).unwrap();
        }
    };
    let dead = "# Written by tripsim\n# writer pid 4194304 start 7\n".to_string();
    fake(".tripsim-out-4194304-7-nomanifest", None, false);
    fake(".tripsim-out-4194304-8-other", Some(dead.clone()), false);
    fake(
        &format!(".tripsim-out-{me}-{my_start}-running"),
        Some(format!(
            "# Written by tripsim\n# writer pid {me} start {my_start}\n"
        )),
        false,
    );
    fake(".tripsim-out-4194304-7-subfolder", Some(dead), true);
    let mut kept = listing(dir.path());
    kept.retain(|n| *n != left[0]);

    let o = tripsim(dir.path(), &["run", "--out", "out"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(
        stderr.contains(&format!("removed ./{}", left[0])),
        "{stderr}"
    );
    let mut expected = kept;
    expected.push("out".into());
    expected.sort();
    assert_eq!(listing(dir.path()), expected);
    assert_eq!(listing(&dir.path().join("out")), output_files());
}
