//! `tripsim run --format` and `tripsim sweep`: run the real binary in a temporary working
//! directory and read back what it writes (CSV, Parquet, figures).

mod common;
use common::{ok, tripsim};
use parquet::file::reader::{FileReader, SerializedFileReader};
use std::path::Path;

/// A Parquet file's columns as f64 (booleans as 0/1), with their `unit` metadata.
fn parquet_columns(path: &Path) -> Vec<(String, String, Vec<f64>)> {
    use arrow_array::{Array, BooleanArray, Float64Array};
    let file = std::fs::File::open(path).unwrap();
    let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
        .unwrap()
        .build()
        .unwrap();
    let mut out: Vec<(String, String, Vec<f64>)> = Vec::new();
    for batch in reader {
        let batch = batch.unwrap();
        let schema = batch.schema();
        for (i, field) in schema.fields().iter().enumerate() {
            let col = batch.column(i);
            let values: Vec<f64> = if let Some(a) = col.as_any().downcast_ref::<Float64Array>() {
                a.values().to_vec()
            } else if let Some(a) = col.as_any().downcast_ref::<BooleanArray>() {
                (0..a.len())
                    .map(|k| f64::from(u8::from(a.value(k))))
                    .collect()
            } else {
                continue;
            };
            let unit = field.metadata().get("unit").cloned().unwrap_or_default();
            match out.iter_mut().find(|(n, ..)| n == field.name()) {
                Some(c) => c.2.extend(values),
                None => out.push((field.name().clone(), unit, values)),
            }
        }
    }
    out
}

/// A Parquet table's columns equal a CSV table's, name by name and number by number to the
/// last bit; returns the Parquet columns (name, unit, values).
fn parquet_equals_csv(parquet: &Path, csv: &Path) -> Vec<(String, String, Vec<f64>)> {
    let pq = parquet_columns(parquet);
    let csv = csv_columns(csv);
    assert_eq!(pq.len(), csv.len());
    for ((name, _, values), (header, texts)) in pq.iter().zip(&csv) {
        assert_eq!(name, header);
        // An empty CSV field is a value the run does not have: NaN in Parquet.
        let from_csv: Vec<f64> = texts
            .iter()
            .map(|t| {
                if t.is_empty() {
                    f64::NAN
                } else {
                    t.parse().unwrap()
                }
            })
            .collect();
        let same = |a: &f64, b: &f64| a == b || (a.is_nan() && b.is_nan());
        assert!(
            values.len() == from_csv.len() && values.iter().zip(&from_csv).all(|(a, b)| same(a, b)),
            "{name}"
        );
    }
    pq
}

fn csv_columns(path: &Path) -> Vec<(String, Vec<String>)> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let headers: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let mut cols: Vec<(String, Vec<String>)> =
        headers.into_iter().map(|h| (h, Vec::new())).collect();
    for rec in r.records() {
        for (c, v) in cols.iter_mut().zip(rec.unwrap().iter()) {
            c.1.push(v.to_string());
        }
    }
    cols
}

/// trace.parquet holds the numbers of trace.csv exactly, with units in the schema.
#[test]
fn run_writes_the_trace_as_parquet_with_units() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["run", "--format", "both", "--out", "both"]);
    let both = dir.path().join("both");
    let pq = parquet_equals_csv(&both.join("trace.parquet"), &both.join("trace.csv"));
    let unit = |n: &str| pq.iter().find(|c| c.0 == n).unwrap().1.clone();
    assert_eq!(unit("hook_load_N"), "N");
    assert_eq!(unit("swab_pressure_Pa"), "Pa");
    assert_eq!(unit("ay_m_s2"), "m/s2");
    assert!(both.join("summary.json").is_file());

    ok(dir.path(), &["run", "--format", "parquet", "--out", "pq"]);
    let pq_dir = dir.path().join("pq");
    assert!(pq_dir.join("trace.parquet").is_file());
    assert!(!pq_dir.join("trace.csv").exists());
    assert!(pq_dir.join("summary.json").is_file());
    assert!(pq_dir.join("displacement.png").is_file());
    let names: Vec<String> = std::fs::read_dir(&pq_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.starts_with('.') && n != "csv-run"),
        "{names:?}"
    );
}

/// A trip's trace as Parquet: the numbers of its trace.csv, the units in the metadata.
#[test]
fn trip_writes_its_trace_as_parquet() {
    let dir = tempfile::tempdir().unwrap();
    let example = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/trip-out-4500m.toml"
    );
    ok(
        dir.path(),
        &[
            "trip",
            example,
            "--set",
            "trip.to=4444 m",
            "--format",
            "both",
            "--out",
            "t",
        ],
    );
    let t = dir.path().join("t");
    let pq = parquet_equals_csv(&t.join("trace.parquet"), &t.join("trace.csv"));
    let unit = |n: &str| pq.iter().find(|c| c.0 == n).unwrap().1.clone();
    assert_eq!(unit("hook_load_N"), "N");
    assert_eq!(unit("emw_kg_m3"), "kg/m3");
}

/// The finite-element string's force map as Parquet: one column per element, the same
/// numbers as string_force.csv.
#[test]
fn distributed_force_map_as_parquet() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &[
            "run",
            "--set",
            "model.kind=distributed",
            "--set",
            "model.element_length=500 m",
            "--set",
            "solver.duration=2 s",
            "--format",
            "both",
            "--out",
            "d",
        ],
    );
    let d = dir.path().join("d");
    let pq = parquet_columns(&d.join("string_force.parquet"));
    let csv = csv_columns(&d.join("string_force.csv"));
    assert_eq!(pq.len(), csv.len());
    assert!(
        pq.len() > 9,
        "t_s and the elements of 4500 m at 500 m or less"
    );
    for ((name, _, values), (header, texts)) in pq.iter().zip(&csv) {
        assert_eq!(name, header);
        // An empty CSV field is a value the run does not have: NaN in Parquet.
        let from_csv: Vec<f64> = texts
            .iter()
            .map(|t| {
                if t.is_empty() {
                    f64::NAN
                } else {
                    t.parse().unwrap()
                }
            })
            .collect();
        let same = |a: &f64, b: &f64| a == b || (a.is_nan() && b.is_nan());
        assert!(
            values.len() == from_csv.len() && values.iter().zip(&from_csv).all(|(a, b)| same(a, b)),
            "{name}"
        );
    }
}

/// A grid sweep: one row per case in grid order, the varied values as passed, the same
/// numbers as `run --set` of the case, the same file every time, and the tornado figure.
#[test]
fn grid_sweep_writes_its_table_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "sweep",
        "--vary",
        "mud.density=1200 kg/m3,1260 kg/m3",
        "--vary",
        "damping.loss_factor=0.005:0.010:3",
        "--out",
        "s1",
    ];
    let stdout = ok(dir.path(), &args);
    assert!(stdout.contains("6 cases"), "{stdout}");
    assert!(stdout.contains("peak hook load"), "{stdout}");
    let s1 = dir.path().join("s1");
    let table = csv_columns(&s1.join("sweep.csv"));
    let col = |n: &str| table.iter().find(|c| c.0 == n).unwrap().1.clone();
    assert_eq!(col("case"), ["0", "1", "2", "3", "4", "5"]);
    assert_eq!(
        col("mud.density"),
        [
            "1200 kg/m3",
            "1200 kg/m3",
            "1200 kg/m3",
            "1260 kg/m3",
            "1260 kg/m3",
            "1260 kg/m3"
        ]
    );
    assert_eq!(
        col("damping.loss_factor"),
        ["0.005", "0.0075", "0.01", "0.005", "0.0075", "0.01"]
    );
    assert!(col("error").iter().all(String::is_empty));
    // Case 4 is `run --set mud.density="1260 kg/m3" --set damping.loss_factor=0.0075`.
    ok(
        dir.path(),
        &[
            "run",
            "--set",
            "mud.density=1260 kg/m3",
            "--set",
            "damping.loss_factor=0.0075",
            "--out",
            "case4",
        ],
    );
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("case4/summary.json")).unwrap(),
    )
    .unwrap();
    for (sweep_name, json_name) in [
        ("peak_hook_load_N", "peak_hook_load_N"),
        ("max_swab_pressure_Pa", "max_swab_pressure_Pa"),
        ("peak_bha_acceleration_m_s2", "peak_bha_acceleration_m_s2"),
    ] {
        let v: f64 = col(sweep_name)[4].parse().unwrap();
        assert_eq!(v, summary[json_name].as_f64().unwrap(), "{sweep_name}");
    }
    // Parquet holds the same numbers, units in the schema.
    let pq = parquet_columns(&s1.join("sweep.parquet"));
    let hook = pq.iter().find(|c| c.0 == "peak_hook_load_N").unwrap();
    assert_eq!(hook.1, "N");
    let from_csv: Vec<f64> = col("peak_hook_load_N")
        .iter()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(hook.2, from_csv);
    let density_si = pq.iter().find(|c| c.0 == "mud.density_si").unwrap();
    assert_eq!(density_si.1, "kg/m3");
    assert_eq!(density_si.2[3], 1260.0);
    let png = std::fs::read(s1.join("tornado.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(s1.join("tornado.svg").is_file());
    // Deterministic: the same sweep writes the same files.
    let mut again = args;
    again[6] = "s2";
    ok(dir.path(), &again);
    let s2 = dir.path().join("s2");
    for f in ["sweep.csv", "sweep.parquet"] {
        assert_eq!(
            std::fs::read(s1.join(f)).unwrap(),
            std::fs::read(s2.join(f)).unwrap(),
            "{f}"
        );
    }
    let meta = SerializedFileReader::new(std::fs::File::open(s1.join("sweep.parquet")).unwrap())
        .unwrap()
        .metadata()
        .file_metadata()
        .num_rows();
    assert_eq!(meta, 6);
}

/// Latin-hypercube samples: the same seed gives the same file, another seed other values,
/// and every value lies inside its range.
#[test]
fn latin_hypercube_sweep_is_seeded() {
    let dir = tempfile::tempdir().unwrap();
    let run = |seed: &str, out: &str| {
        ok(
            dir.path(),
            &[
                "sweep",
                "--vary",
                "mud.density=1200:1320",
                "--vary",
                "rig.guide_kinetic_friction=0.08:0.10",
                "--samples",
                "8",
                "--seed",
                seed,
                "--out",
                out,
            ],
        );
        std::fs::read(dir.path().join(out).join("sweep.csv")).unwrap()
    };
    let (a, b, c) = (run("1", "a"), run("1", "b"), run("2", "c"));
    assert_eq!(a, b);
    assert_ne!(a, c);
    let table = csv_columns(&dir.path().join("a/sweep.csv"));
    let density = &table.iter().find(|c| c.0 == "mud.density_si").unwrap().1;
    assert_eq!(density.len(), 8);
    let mut strata: Vec<usize> = density
        .iter()
        .map(|t| ((t.parse::<f64>().unwrap() - 1200.0) / 15.0).floor() as usize)
        .collect();
    strata.sort();
    assert_eq!(strata, (0..8).collect::<Vec<_>>());
}

/// A bad value stops the sweep before any case runs: the error names the key and the value
/// as written, exit status non-zero, nothing written.
#[test]
fn bad_sweep_value_names_the_key_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let o = tripsim(
        dir.path(),
        &[
            "sweep",
            "--vary",
            "mud.density=1200 kg/m3,12 furlongs",
            "--out",
            "bad",
        ],
    );
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("mud.density"), "{stderr}");
    assert!(stderr.contains("furlongs"), "{stderr}");
    assert!(stderr.contains("case 1"), "{stderr}");
    assert!(!dir.path().join("bad").exists());
    let o = tripsim(
        dir.path(),
        &["sweep", "--vary", "mud.density=1200:1300", "--out", "bad"],
    );
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("--samples"), "{stderr}");
    assert!(!dir.path().join("bad").exists());
}

/// Counts, grids and samples past the limit of 1 000 000 cases are refused while the flags
/// are parsed, naming the `--vary` argument and the limit, in milliseconds and a few MB
/// (made before they are counted, a count of 1e9 would abort allocating 24 GB,
/// 18446744073709551615 panic, and 1e7 be refused only after 3.9 s and 540 MB). A list
/// that long does not fit in one argument; the library's unit test has it.
#[test]
fn sweeps_past_the_case_limit_are_refused_while_parsing() {
    let dir = tempfile::tempdir().unwrap();
    let key = "damping.loss_factor=0.005:0.01";
    let cases: Vec<(Vec<String>, String)> = vec![
        (
            vec!["--vary".into(), format!("{key}:1000000000")],
            format!("--vary {key}:1000000000: count 1000000000 is past the limit of 1000000 cases of a sweep"),
        ),
        (
            vec!["--vary".into(), format!("{key}:18446744073709551615")],
            format!("--vary {key}:18446744073709551615: count 18446744073709551615 is past the limit of 1000000 cases"),
        ),
        (
            vec!["--vary".into(), format!("{key}:10000000")],
            format!("--vary {key}:10000000: count 10000000 is past the limit"),
        ),
        (
            vec![
                "--vary".into(),
                format!("{key}:1000"),
                "--vary".into(),
                "mud.density=1200:1300:1001".into(),
            ],
            format!("--vary {key}:1000 --vary mud.density=1200:1300:1001: the grid has 1000 x 1001 cases, past the limit of 1000000 cases"),
        ),
        (
            vec![
                "--vary".into(),
                "mud.density=1200,1250,1300".into(),
                "--vary".into(),
                format!("{key}:400000"),
            ],
            format!("--vary mud.density=1200,1250,1300 --vary {key}:400000: the grid has 3 x 400000 cases, past the limit"),
        ),
        (
            vec![
                "--vary".into(),
                "damping.loss_factor=0.005:0.01".into(),
                "--samples".into(),
                "1000000000".into(),
            ],
            "--samples: must be 1 to 1000000 (the limit of cases of a sweep), got 1000000000"
                .into(),
        ),
    ];
    for (flags, message) in cases {
        let mut args: Vec<&str> = vec!["sweep"];
        args.extend(flags.iter().map(String::as_str));
        args.extend(["--out", "big"]);
        let started = std::time::Instant::now();
        let o = tripsim(dir.path(), &args);
        let elapsed = started.elapsed();
        let stderr = String::from_utf8_lossy(&o.stderr);
        let shown = &flags.last().unwrap()[..flags.last().unwrap().len().min(60)];
        assert_eq!(o.status.code(), Some(1), "{shown}: {stderr}");
        assert!(stderr.contains(&message), "{shown}: {stderr}");
        assert!(
            elapsed < std::time::Duration::from_secs(2),
            "{shown}: refused after {elapsed:?}"
        );
        assert!(o.stdout.is_empty());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
