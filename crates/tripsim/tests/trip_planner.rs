//! The trip planner (`trip.speed = "plan"`) and the speed table (`speed = "table"`): every
//! planned stand passes and the next grid speed up, run on its own, fails it; the
//! bisection against the downward search; the trip time as the sum of its stands; a
//! constant table as the uniform trip; bad keys refused at validation; the planned
//! schedule of examples/trip-out-plan.toml pinned.

use tripsim::scenario::trip::TripSpeed;
use tripsim::scenario::Scenario;
use tripsim::study::trip::run::planner::{grid_below, most_tries};
use tripsim::study::trip::{run, workload, TripError, TripRun};

const FAST: &str = include_str!("../../../examples/trip-out-fast.toml");
const PLAN: &str = include_str!("../../../examples/trip-out-plan.toml");

/// The planner's logic on the steady tables (`mud.transient = false`): each planned stand
/// costs several tries, and on the transient mud (the default) a try of a deep stand costs
/// ten times the string's own step; the transient mud's planned schedule is pinned on the
/// plan example's first stands in tests/examples.rs.
fn scenario(text: &str, sets: &[&str]) -> Scenario {
    let sets: Vec<String> = std::iter::once("mud.transient=false")
        .chain(sets.iter().copied())
        .map(|s| s.to_string())
        .collect();
    Scenario::from_toml_str_with_overrides(text, &sets).unwrap_or_else(|e| panic!("{e}"))
}

fn trip(s: &Scenario) -> TripRun {
    run(s, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// The fast trip out's first `stands` stands, planned up to 1.2 m/s.
fn fast_plan(stands: usize, resolution: &str) -> Scenario {
    let to = format!("trip.to=\"{} m\"", 4500 - 28 * stands);
    let res = format!("trip.speed_resolution=\"{resolution}\"");
    scenario(
        FAST,
        &[
            "trip.speed=\"plan\"",
            "trip.max_speed=\"1.2 m/s\"",
            &res,
            &to,
        ],
    )
}

/// `s` with the schedule `speeds` by stand (a speed table with a row at each stand's
/// start depth, which the table reads exactly there) over its first `stands` stands.
fn scheduled(s: &Scenario, starts_m: &[f64], speeds: &[f64]) -> Scenario {
    let mut s = s.clone();
    let t = s.trip.as_mut().unwrap();
    let mut rows: Vec<(f64, f64)> = starts_m
        .iter()
        .copied()
        .zip(speeds.iter().copied())
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    t.speed = TripSpeed::Table { rows };
    t.stands = speeds.len();
    s
}

fn passes(r: &tripsim::study::trip::StandResult) -> bool {
    !r.below_pore_margin && !r.above_fracture_margin
}

/// Three stands off bottom of the fast trip out: the window sets stands 1-3 (the
/// drawworks caps them at 1.08-1.13 m/s, above what the swab allows). Each planned stand
/// passes; a trip run on its own with the planned speeds before stand k and the next grid
/// speed up at stand k fails stand k below pore + margin; a trip run on the planned
/// schedule as a speed table reproduces the planned stands to the last bit (the planner
/// keeps the state of the try it plans).
#[test]
fn planned_stands_pass_and_the_next_grid_speed_up_fails() {
    let s = fast_plan(3, "0.05 m/s");
    let r = trip(&s);
    assert_eq!(r.stands.len(), 3);
    let starts: Vec<f64> = r.plan.stands.iter().map(|p| p.bit_start_m).collect();
    let planned: Vec<f64> = r.stands.iter().map(|x| x.cruise_speed_m_s).collect();
    eprintln!("planned {planned:?}");
    for (k, st) in r.stands.iter().enumerate() {
        assert!(passes(st), "stand {}", st.number);
        assert_eq!(st.speed_limit, "window pore", "stand {}", st.number);
        let search = st.search.unwrap();
        assert!(search.tries >= 2 && search.tries <= most_tries(grid_below(search.cap_m_s, 0.05)));
        // On the grid: a whole number of 0.05 m/s steps.
        let j = st.cruise_speed_m_s / 0.05;
        assert!((j - j.round()).abs() < 1e-9, "{}", st.cruise_speed_m_s);
        let up = (j.round() + 1.0) * 0.05;
        let failed = search.failed_speed_m_s.unwrap();
        assert!(
            (failed - up.min(search.cap_m_s)).abs() < 1e-12,
            "{failed} vs {up}"
        );
        assert!(search.failed_min_pore_margin_pa.unwrap() < 0.0);
        // Run it: the next grid speed up at stand k fails stand k.
        let mut speeds = planned[..k].to_vec();
        speeds.push(failed);
        let up_run = trip(&scheduled(&s, &starts[..=k], &speeds));
        let at = &up_run.stands[k];
        assert!((at.cruise_speed_m_s - failed).abs() < 1e-12);
        assert!(
            at.below_pore_margin,
            "stand {} at {failed} m/s passes",
            k + 1
        );
        assert_eq!(at.min_pore_margin_pa, search.failed_min_pore_margin_pa);
    }
    // The planned schedule run as a table: the same stands, margins and trip time.
    let again = trip(&scheduled(&s, &starts, &planned));
    for (a, b) in again.stands.iter().zip(&r.stands) {
        assert_eq!(
            a.min_pore_margin_pa, b.min_pore_margin_pa,
            "stand {}",
            a.number
        );
        assert_eq!(a.stand_time_s, b.stand_time_s);
        assert_eq!(a.peak_hook_load_n, b.peak_hook_load_n);
    }
    assert_eq!(again.summary.total_time_s, r.summary.total_time_s);
    assert_eq!(again.trace.len(), r.trace.len());
}

/// Why bisection: stand 1 of the fast trip out (the 30-minute gel broken at the pick-up,
/// the deepest stand: the worst) run at every grid speed of 0.1 m/s from the cap down.
/// The speeds that pass are exactly the grid's lower part up to the planned speed: the
/// margin is non-increasing in the speed there, and the downward search finds what the
/// bisection does.
#[test]
fn bisection_agrees_with_the_downward_search() {
    let s = fast_plan(1, "0.1 m/s");
    let r = trip(&s);
    let st = &r.stands[0];
    let cap = st.search.unwrap().cap_m_s;
    let m = grid_below(cap, 0.1);
    let mut margins = Vec::new();
    let mut first_pass_down = None;
    for j in (1..=m).rev() {
        let v = j as f64 * 0.1;
        let mut c = s.clone();
        c.trip.as_mut().unwrap().speed = TripSpeed::Cruise { speed_m_s: v };
        let x = trip(&c);
        let one = &x.stands[0];
        margins.push((v, one.min_pore_margin_pa.unwrap()));
        if passes(one) && first_pass_down.is_none() {
            first_pass_down = Some(v);
        }
        // Below the first passing speed every speed passes.
        if first_pass_down.is_some() {
            assert!(
                passes(one),
                "{v} m/s fails below a passing speed: {margins:?}"
            );
        }
    }
    eprintln!("margins by speed (m/s, Pa): {margins:?}");
    let down = first_pass_down.expect("a passing speed");
    assert!(
        (down - st.cruise_speed_m_s).abs() < 1e-12,
        "{down} vs {}",
        st.cruise_speed_m_s
    );
    // The margin falls with the speed over the grid.
    for w in margins.windows(2) {
        assert!(w[0].1 <= w[1].1, "{margins:?}");
    }
}

/// The trip's time is the sum of its stands' (each from its take-up to the next one's),
/// planned or not, to round-off.
#[test]
fn trip_time_is_the_sum_of_its_stands() {
    let r = trip(&fast_plan(3, "0.05 m/s"));
    let sum: f64 = r.stands.iter().map(|x| x.stand_time_s).sum();
    assert!((sum - r.summary.total_time_s).abs() < 1e-9 * r.summary.total_time_s);
    let p = r.summary.plan.unwrap();
    assert_eq!(p.trip_time_s, r.summary.total_time_s);
    // The best uniform speed is the least planned speed (every stand here is window-set),
    // its trip passes and takes longer than the plan by the time saved.
    let least = r
        .stands
        .iter()
        .map(|x| x.cruise_speed_m_s)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(p.uniform_speed_m_s, least);
    assert!(p.uniform_passes);
    assert!(p.time_saved_s > 0.0);
    assert_eq!(p.time_saved_s, p.uniform_time_s - p.trip_time_s);
}

/// A speed table whose rows are all 0.7 m/s runs the trip a uniform 0.7 m/s does: the
/// same stands and trace, bit for bit.
#[test]
fn constant_speed_table_is_the_uniform_trip() {
    let uniform = scenario(FAST, &["trip.speed=\"0.7 m/s\"", "trip.to=\"4444 m\""]);
    let mut table = uniform.clone();
    table.trip.as_mut().unwrap().speed = TripSpeed::Table {
        rows: vec![(4000.0, 0.7), (4450.0, 0.7), (4600.0, 0.7)],
    };
    let (a, b) = (trip(&uniform), trip(&table));
    assert_eq!(a.stands.len(), 2);
    for (x, y) in a.stands.iter().zip(&b.stands) {
        assert_eq!(y.speed_limit, "speed_table");
        let mut y = y.clone();
        y.speed_limit = x.speed_limit;
        assert_eq!(x, &y);
    }
    assert_eq!(a.trace, b.trace);
    // Between rows the speed is linear in the stand's start depth; beyond them, the end
    // rows' speeds: 4500 m between (4000, 0.5) and (5000, 0.9) is 0.5 + 0.5 x 0.4 = 0.7.
    let lin = TripSpeed::Table {
        rows: vec![(4000.0, 0.5), (5000.0, 0.9)],
    };
    assert!((lin.table_speed_m_s(4500.0).unwrap() - 0.7).abs() < 1e-15);
    assert_eq!(lin.table_speed_m_s(100.0), Some(0.5));
    assert_eq!(lin.table_speed_m_s(6000.0), Some(0.9));
}

/// Keys of the planner and the table refused while the scenario is validated (before
/// any run), each naming the key, the row and the value as written.
#[test]
fn bad_planner_and_table_keys_are_refused() {
    let bad = |sets: &[&str], key: &str, says: &str| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let e = Scenario::from_toml_str_with_overrides(FAST, &sets)
            .err()
            .unwrap_or_else(|| panic!("{sets:?} accepted"));
        let text = e.to_string();
        assert!(text.contains(key), "{text}");
        assert!(text.contains(says), "{text}");
    };
    bad(&["trip.speed=\"plan\""], "trip.max_speed", "missing");
    bad(
        &["trip.speed=\"plan\"", "trip.max_speed=\"-1 m/s\""],
        "trip.max_speed",
        "-1 m/s",
    );
    bad(
        &[
            "trip.speed=\"plan\"",
            "trip.max_speed=\"1 m/s\"",
            "trip.speed_resolution=\"2 m/s\"",
        ],
        "trip.speed_resolution",
        "coarser",
    );
    bad(
        &["trip.speed_resolution=\"0.1 m/s\""],
        "trip.speed_resolution",
        "plan",
    );
    bad(&["trip.speed=\"table\""], "trip.speed_table", "missing");
    bad(&["trip.max_speed=\"1 m/s\""], "trip.max_speed", "used only");
    let table = |rows: &str| {
        FAST.replace(
            "speed = \"1.2 m/s\"",
            &format!("speed = \"table\"\nspeed_table = {rows}"),
        )
    };
    let refused = |text: String, key: &str, says: &str| {
        let Err(e) = Scenario::from_toml_str(&text) else {
            panic!("accepted")
        };
        let m = e.to_string();
        assert!(m.contains(key) && m.contains(says), "{m}");
    };
    refused(
        table("[[\"4000 m\", \"0.5 m/s\"], [\"3000 m\", \"0.7 m/s\"]]"),
        "trip.speed_table[2].bit_depth",
        "\"3000 m\"",
    );
    refused(
        table("[[\"4000 m\", \"0.5 m/s\"], [\"4500 m\", \"-0.7 m/s\"]]"),
        "trip.speed_table[2].speed",
        "-0.7",
    );
    refused(table("[]"), "trip.speed_table", "no rows");
    refused(
        table("[[\"4000 m\", \"9 m/s\"]]"),
        "trip.speed_table[1].speed",
        "ramps",
    );
    // A good table is accepted, [[trip.speed_table]] rows too.
    assert!(Scenario::from_toml_str(&table("[[\"4000 m\", \"0.5 m/s\"], [4600, 0.7]]")).is_ok());
    let rows = FAST.replace("speed = \"1.2 m/s\"", "speed = \"table\"")
        + "\n[[trip.speed_table]]\nbit_depth = \"4000 m\"\nspeed = \"0.5 m/s\"\n";
    assert!(
        Scenario::from_toml_str(&rows).is_ok(),
        "{:?}",
        Scenario::from_toml_str(&rows).err()
    );
}

/// A window broken at rest (pore pressure at the mud's weight, trip margin on top): even
/// the grid's slowest speed fails stand 1, and the planner stops naming the stand, the
/// speed and the margin there.
#[test]
fn a_stand_no_grid_speed_passes_stops_the_plan() {
    let s = scenario(
        FAST,
        &[
            "trip.speed=\"plan\"",
            "trip.max_speed=\"1.2 m/s\"",
            "trip.speed_resolution=\"0.4 m/s\"",
            "trip.to=\"4472 m\"",
            "well.pore_pressure=\"10.4 ppg\"",
        ],
    );
    match run(&s, &mut |_, _| {}) {
        Err(e @ TripError::NoSafeSpeed { stand: 1, .. }) => {
            let m = e.to_string();
            assert!(m.contains("0.4 m/s") && m.contains("kPa below pore"), "{m}");
        }
        other => panic!("{:?}", other.map(|r| r.summary.plan)),
    }
}

/// The work estimate counts the planner's tries: per stand the cap, the bisection's most
/// tries and the uniform trip's stand, so it exceeds the trip at the caps by more than
/// that many times the stands' motion.
#[test]
fn work_estimate_counts_the_tries() {
    let plan = fast_plan(3, "0.05 m/s");
    let mut at_cap = plan.clone();
    at_cap.trip.as_mut().unwrap().speed = TripSpeed::Cruise { speed_m_s: 1.2 };
    let (wp, wc) = (workload(&plan).unwrap(), workload(&at_cap).unwrap());
    // Caps 1.08-1.13 m/s: 21-22 grid speeds below, ceil(log2(22 or 23)) = 5 tries after
    // the cap's, and the uniform stand: 6 more stands, each at least as long as the cap's.
    assert_eq!(most_tries(21), 6);
    assert_eq!(most_tries(22), 6);
    assert!(wp.steps > 6.9 * wc.steps, "{} vs {}", wp.steps, wc.steps);
    assert_eq!(wp.trace_rows, wc.trace_rows);
}

/// examples/trip-out-plan.toml (the trip-out example with speed = "plan" up to 1.5 m/s):
/// the 1500 hp drawworks caps stands 1-138 (E P / W at their pick-up loads, 0.543 m/s at
/// stand 1), trip.max_speed the last 17, and no stand's window binds: every cap passes on
/// its first try. The best uniform speed is then trip.max_speed, whose trip is the same
/// trip (each stand capped alike): no time saved, 20371.5 s. The window binds on the
/// fast trip out (above).
#[test]
fn trip_out_plan_example_schedule() {
    let r = trip(&scenario(PLAN, &[]));
    assert_eq!(r.stands.len(), 155);
    let p = r.summary.plan.unwrap();
    eprintln!("{p:?}");
    assert!((p.trip_time_s - 20371.5).abs() < 1.0, "{}", p.trip_time_s);
    assert_eq!(p.tries, 155);
    let first = &r.stands[0];
    assert_eq!(first.speed_limit, "drawworks");
    assert!(
        (first.cruise_speed_m_s - 0.5428).abs() < 1e-4,
        "{}",
        first.cruise_speed_m_s
    );
    let last = &r.stands[154];
    assert_eq!(
        (last.speed_limit, last.cruise_speed_m_s),
        ("max_speed", 1.5)
    );
    let drawworks = r
        .stands
        .iter()
        .filter(|s| s.speed_limit == "drawworks")
        .count();
    assert_eq!(drawworks, 138);
    assert_eq!(p.uniform_speed_m_s, 1.5);
    assert!(p.uniform_passes);
    assert_eq!(p.time_saved_s, 0.0);
}
