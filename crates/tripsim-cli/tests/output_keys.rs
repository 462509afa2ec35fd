//! One spelling per quantity: every key the command line writes (CSV headers, JSON keys,
//! Parquet columns) follows the outputs' one convention (docs/guide.md, "Outputs";
//! `tripsim::units::output_key`): lowercase snake-case words, a quantity with a unit
//! ending in its SI unit's symbol as the unit is written (`_m`, `_m_s`, `_kg_m3`, `_N`,
//! `_Pa`, `_J`, `_W`, `_Hz`), so capitals appear only in unit symbols. The Python
//! package's keys are checked against the same rule by its pytest suite.

mod common;
use common::ok;
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::Path;

const SYMBOLS: [&str; 5] = ["N", "Pa", "J", "W", "Hz"];

/// Why `key` breaks the convention, or `None`; a key path (`mud.density`) part by part.
fn breaks_the_convention(key: &str) -> Option<String> {
    for token in key.split('.').flat_map(|part| part.split('_')) {
        if SYMBOLS.contains(&token) {
            continue;
        }
        if SYMBOLS.iter().any(|s| s.eq_ignore_ascii_case(token)) {
            return Some(format!("unit {token:?} spelt in lower case"));
        }
        let word = !token.is_empty()
            && token
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit());
        if !word {
            return Some(format!("word {token:?} not lower-case snake case"));
        }
    }
    None
}

fn json_keys(v: &Value, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                out.insert(k.clone());
                json_keys(x, out);
            }
        }
        Value::Array(a) => a.iter().for_each(|x| json_keys(x, out)),
        _ => {}
    }
}

fn csv_header(path: &Path) -> BTreeSet<String> {
    let mut r = csv::Reader::from_path(path).unwrap();
    r.headers().unwrap().iter().map(str::to_string).collect()
}

fn parquet_names(path: &Path) -> BTreeSet<String> {
    let file = std::fs::File::open(path).unwrap();
    let builder =
        parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file).unwrap();
    builder
        .schema()
        .fields()
        .iter()
        .map(|f| f.name().clone())
        .collect()
}

#[test]
fn the_rule_itself() {
    for good in [
        "peak_hook_load_N",
        "max_swab_Pa",
        "emw_kg_m3",
        "mud.density_si",
        "damping_N_s_m",
        "drawworks_power_W",
        "force_at_75m_N",
    ] {
        assert_eq!(breaks_the_convention(good), None, "{good}");
    }
    for bad in [
        "peak_hook_load_n",
        "max_swab_pressure_pa",
        "energy_input_j",
        "drawworks_power_w",
        "F_75m_N",
        "natural_frequencies_hz",
    ] {
        assert!(breaks_the_convention(bad).is_some(), "{bad}");
    }
}

/// Run, trip (two stands on the coarse string), sweep (of the pull and of the trip),
/// envelope and modes in CSV and Parquet: every key of every file and of `--json` follows
/// the rule, and a quantity has one name everywhere (sweep.csv's `peak_hook_load_N` is
/// summary.json's, a trip sweep's `max_swab_Pa` is stands.csv's).
#[test]
fn every_output_key_follows_the_convention() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let trip_out = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/trip-out-4500m.toml");
    let trip_out = trip_out.to_str().unwrap();
    ok(d, &["run", "--format", "both", "--out", "run"]);
    ok(
        d,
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
            "drun",
        ],
    );
    ok(
        d,
        &[
            "trip",
            trip_out,
            "--set",
            "trip.to=4444 m",
            "--set",
            "model.kind=coarse",
            "--set",
            "damping.viscous_coefficient=0 N s/m",
            "--format",
            "both",
            "--out",
            "trip",
        ],
    );
    ok(
        d,
        &[
            "sweep",
            "--vary",
            "damping.loss_factor=0.005:0.01:2",
            "--out",
            "sweep",
        ],
    );
    ok(
        d,
        &[
            "sweep",
            trip_out,
            "--set",
            "trip.to=4444 m",
            "--set",
            "model.kind=coarse",
            "--set",
            "damping.viscous_coefficient=0 N s/m",
            "--vary",
            "trip.speed=0.5,0.7",
            "--out",
            "sweep-trip",
        ],
    );
    let mut found: Vec<(String, BTreeSet<String>)> = Vec::new();
    for folder in ["run", "drun", "trip"] {
        let path = d.join(folder).join("summary.json");
        let mut keys = BTreeSet::new();
        json_keys(
            &serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap(),
            &mut keys,
        );
        found.push((format!("{folder}/summary.json"), keys));
    }
    for f in [
        "run/trace.csv",
        "drun/trace.csv",
        "drun/string_force.csv",
        "trip/trace.csv",
        "trip/stands.csv",
        "sweep/sweep.csv",
        "sweep-trip/sweep.csv",
    ] {
        found.push((f.to_string(), csv_header(&d.join(f))));
    }
    for f in [
        "run/trace.parquet",
        "drun/string_force.parquet",
        "trip/trace.parquet",
        "trip/stands.parquet",
        "sweep/sweep.parquet",
        "sweep-trip/sweep.parquet",
    ] {
        found.push((f.to_string(), parquet_names(&d.join(f))));
    }
    for args in [
        &["check", "--json"][..],
        &["check", trip_out, "--json"],
        &["swab", "--speed", "0.5", "--json"],
        &["envelope", "--json", "--out", "env"],
        &["modes", "--count", "2", "--json", "--out", "modes"],
    ] {
        let mut keys = BTreeSet::new();
        json_keys(&serde_json::from_str(&ok(d, args)).unwrap(), &mut keys);
        found.push((args.join(" "), keys));
    }
    for f in ["env/envelope.csv", "modes/modes.csv"] {
        found.push((f.to_string(), csv_header(&d.join(f))));
    }
    let mut broken = Vec::new();
    for (where_, keys) in &found {
        assert!(!keys.is_empty(), "{where_} has no keys");
        for key in keys {
            if let Some(why) = breaks_the_convention(key) {
                broken.push(format!("{where_}: {key} ({why})"));
            }
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
    let keys = |name: &str| &found.iter().find(|(w, _)| w == name).unwrap().1;
    for quantity in ["peak_hook_load_N", "max_swab_pressure_Pa", "energy_input_J"] {
        assert!(keys("sweep/sweep.csv").contains(quantity), "{quantity}");
        assert!(keys("run/summary.json").contains(quantity), "{quantity}");
    }
    // A trip sweep's row names a quantity as the trip's stands.csv or summary.json does.
    for quantity in [
        "peak_hook_load_N",
        "max_swab_Pa",
        "max_surge_Pa",
        "min_pore_margin_Pa",
    ] {
        assert!(
            keys("sweep-trip/sweep.csv").contains(quantity),
            "{quantity}"
        );
        assert!(keys("trip/stands.csv").contains(quantity), "{quantity}");
    }
    for quantity in ["total_time_s", "ton_miles", "time_in_motion_s"] {
        assert!(
            keys("sweep-trip/sweep.csv").contains(quantity),
            "{quantity}"
        );
        assert!(keys("trip/summary.json").contains(quantity), "{quantity}");
    }
    assert_eq!(
        keys("sweep-trip/sweep.csv"),
        keys("sweep-trip/sweep.parquet")
    );
    assert_eq!(keys("trip/stands.csv"), keys("trip/stands.parquet"));
    assert_eq!(keys("trip/trace.csv"), keys("trip/trace.parquet"));
}
