//! The transient mud model's pressure everywhere through the real `tripsim`:
//! annulus_pressure.csv and .parquet, pressure_map.png, the shoe's and the hole bottom's
//! pressure and the flowline's flow in trace.csv of `run` and `trip`, and per stand in
//! stands.csv with the trip tank's volume change.

mod common;
use common::{ok, EXAMPLE};
use std::path::Path;

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");

fn csv_rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

fn value(row: &[String], k: usize) -> f64 {
    row[k]
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {:?}", row[k]))
}

fn is_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|_| panic!("{} missing", path.display()));
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
}

/// A distributed run with the transient mud, at rest (the hoist starts after the 1 s run)
/// with a stiff mud (`mud.sound_speed = 1e7 m/s`, K = 1.26e17 Pa: the column's compression
/// is 2e-10 of its pressure): annulus_pressure.csv has `t_s` and one column per annulus
/// cell (`pressure_at_<depth>m_Pa`, 421 cells of 4500/421 m) and one row per output time
/// (0 to 1 s every 0.1 s: 11, as trace.csv), the Parquet beside it and pressure_map.png;
/// trace.csv's shoe and hole-bottom pressures are rho g TVD (1260 x 9.80665 x 3000 cos
/// 5 deg = 36 928 077.7 Pa, x 4500 cos 5 deg = 55 392 116.6 Pa) to 1e-9 on every row, the
/// deepest cell's pressure in annulus_pressure.csv is rho g TVD at its centre
/// (4494.656 m), and the flowline carries nothing.
#[test]
fn run_writes_the_annulus_pressure_on_every_output_row() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("paper.toml"), EXAMPLE).unwrap();
    ok(
        dir.path(),
        &[
            "run",
            "paper.toml",
            "--set",
            "model.kind=distributed",
            "--set",
            "mud.transient=true",
            "--set",
            // 421 cells of 4500/421 m (ceil(4500/10.69)).
            "mud.cell_length=10.69 m",
            "--set",
            "mud.sound_speed=1e7 m/s",
            "--set",
            "hoist.start=5 s",
            "--set",
            "solver.duration=1 s",
            "--set",
            "solver.output_interval=0.1 s",
            "--format",
            "both",
            "--out",
            "out",
        ],
    );
    let out = dir.path().join("out");
    let (th, trows) = csv_rows(&out.join("trace.csv"));
    let (ah, arows) = csv_rows(&out.join("annulus_pressure.csv"));
    assert_eq!(trows.len(), 11);
    assert_eq!(arows.len(), trows.len(), "one row per output time");
    assert_eq!(ah.len(), 1 + 421);
    assert_eq!(ah[0], "t_s");
    let dz = 4500.0 / 421.0;
    for (i, name) in ah[1..].iter().enumerate() {
        let z: f64 = name
            .strip_prefix("pressure_at_")
            .and_then(|r| r.strip_suffix("m_Pa"))
            .unwrap_or_else(|| panic!("{name}"))
            .parse()
            .unwrap();
        assert!((z - (i as f64 + 0.5) * dz).abs() < 1e-9, "{name}");
    }
    assert!(out.join("annulus_pressure.parquet").exists());
    is_png(&out.join("pressure_map.png"));
    let cos_i = 5f64.to_radians().cos();
    let rho_g = 1260.0 * 9.80665;
    let (shoe, bottom, flow) = (
        column(&th, "shoe_pressure_Pa"),
        column(&th, "hole_bottom_pressure_Pa"),
        column(&th, "flowline_flow_m3_s"),
    );
    for (row, arow) in trows.iter().zip(&arows) {
        assert_eq!(row[0], arow[0], "the same times");
        let rel = |v: f64, by_hand: f64| (v / by_hand - 1.0).abs();
        assert!(
            rel(value(row, shoe), rho_g * 3000.0 * cos_i) < 1e-9,
            "{row:?}"
        );
        assert!(
            rel(value(row, bottom), rho_g * 4500.0 * cos_i) < 1e-9,
            "{row:?}"
        );
        assert!(value(row, flow).abs() < 1e-12, "{row:?}");
        let deepest = rho_g * 420.5 * dz * cos_i;
        assert!(rel(value(arow, 421), deepest) < 1e-9, "{}", arow[421]);
    }
}

/// Without the transient mud the run writes no annulus_pressure.csv and the trace's
/// transient columns are there but empty.
#[test]
fn run_without_the_transient_mud_has_empty_pressure_columns() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("paper.toml"), EXAMPLE).unwrap();
    ok(
        dir.path(),
        &[
            "run",
            "paper.toml",
            "--set",
            "solver.duration=1 s",
            "--out",
            "out",
        ],
    );
    let out = dir.path().join("out");
    assert!(!out.join("annulus_pressure.csv").exists());
    assert!(!out.join("pressure_map.png").exists());
    let (th, trows) = csv_rows(&out.join("trace.csv"));
    let k = column(&th, "shoe_pressure_Pa");
    assert!(trows.iter().all(|r| r[k].is_empty()));
}

/// Two stands pulled (closed end) from a 600 m hole (shoe 300 m) with the transient mud:
/// by continuity the well takes, at the surface, the steel that leaves it, and the trip
/// tank's change of a stand (the flowline's flow summed over its steps) is minus the
/// closed cross-section of the pipe, pi/4 x 0.1143^2 = 0.0102608 m2, times the stand's
/// travel (bit start less bit end, 28.01 m): -0.2874 m3, within 1 %. (The mud that fills
/// the space the string leaves is compressed by its column, p/K_e about 0.5 % at the
/// 600 m bit: the tank gives that much more.) trace.csv has the shoe's and the bottom's
/// pressures and the flowline's flow on every row; stands.csv the stand's largest and
/// least pressure at the shoe and the bottom; annulus_pressure.csv two rows per stand
/// (the least and the largest pressure of each cell over the stand), with a column per
/// cell (57 cells of 600/57 m), its largest row above its least at every depth; the
/// pressure map.
#[test]
fn trip_tank_change_of_a_stand_is_the_steel_pulled() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("out.toml"), TRIP_OUT).unwrap();
    let stdout = ok(
        dir.path(),
        &[
            "trip",
            "out.toml",
            "--set",
            "well.depth=600 m",
            "--set",
            "well.casing_shoe_depth=300 m",
            "--set",
            "trip.to=544 m",
            "--set",
            "mud.transient=true",
            "--set",
            // 57 cells of 600/57 m (ceil(600/10.53)).
            "mud.cell_length=10.53 m",
            "--format",
            "both",
            "--out",
            "out-trip",
        ],
    );
    assert!(stdout.contains("2 stands"), "{stdout}");
    let out = dir.path().join("out-trip");
    let (sh, srows) = csv_rows(&out.join("stands.csv"));
    assert_eq!(srows.len(), 2);
    let area = std::f64::consts::PI / 4.0 * 0.1143f64.powi(2);
    let (start, end, tank) = (
        column(&sh, "bit_start_m"),
        column(&sh, "bit_end_m"),
        column(&sh, "trip_tank_change_m3"),
    );
    for r in &srows {
        let steel = area * (value(r, start) - value(r, end));
        let change = value(r, tank);
        eprintln!(
            "stand {}: trip tank {change:.5} m3, steel pulled {steel:.5} m3 (ratio {:.5})",
            r[0],
            -change / steel
        );
        assert!((-change / steel - 1.0).abs() < 0.01, "{r:?}");
        for (hi, lo) in [
            ("max_shoe_pressure_Pa", "min_shoe_pressure_Pa"),
            ("max_hole_bottom_pressure_Pa", "min_hole_bottom_pressure_Pa"),
        ] {
            let (hi, lo) = (value(r, column(&sh, hi)), value(r, column(&sh, lo)));
            assert!(hi > lo && lo > 0.0, "{hi} {lo}");
        }
    }
    let (th, trows) = csv_rows(&out.join("trace.csv"));
    for name in [
        "shoe_pressure_Pa",
        "hole_bottom_pressure_Pa",
        "flowline_flow_m3_s",
    ] {
        let k = column(&th, name);
        assert!(trows.iter().all(|r| r[k].parse::<f64>().is_ok()), "{name}");
    }
    let (ah, arows) = csv_rows(&out.join("annulus_pressure.csv"));
    assert_eq!(&ah[..4], ["stand", "envelope", "start_s", "end_s"]);
    assert_eq!(ah.len(), 4 + 57);
    assert_eq!(arows.len(), 4);
    for pair in arows.chunks(2) {
        assert_eq!((pair[0][1].as_str(), pair[1][1].as_str()), ("min", "max"));
        for (k, name) in ah.iter().enumerate().skip(4) {
            assert!(value(&pair[1], k) > value(&pair[0], k), "{name}");
        }
    }
    assert!(out.join("annulus_pressure.parquet").exists());
    is_png(&out.join("pressure_map.png"));
}
