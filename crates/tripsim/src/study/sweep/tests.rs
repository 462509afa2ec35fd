//! Unit tests of `sweep.rs`.

use super::trips::*;
use super::*;

fn plan(specs: &[&str], sampling: Sampling) -> Plan {
    Plan {
        varies: specs.iter().map(|s| Vary::parse(s).unwrap()).collect(),
        sampling,
    }
}

#[test]
fn counted_range_includes_both_ends_and_keeps_the_unit() {
    let p = plan(&["mud.density=10 ppg:11 ppg:5"], Sampling::Grid);
    let texts: Vec<String> = p
        .cases()
        .unwrap()
        .iter()
        .map(|c| c.values[0].text.clone())
        .collect();
    assert_eq!(
        texts,
        ["10 ppg", "10.25 ppg", "10.5 ppg", "10.75 ppg", "11 ppg"]
    );
    let p = plan(&["damping.loss_factor=0.005:0.010:6"], Sampling::Grid);
    let cases = p.cases().unwrap();
    assert_eq!(cases.len(), 6);
    assert_eq!(cases[0].values[0].text, "0.005");
    assert_eq!(cases[5].values[0].text, "0.01");
    assert!((cases[1].values[0].si - 0.006).abs() < 1e-15);
}

#[test]
fn grid_is_the_full_product_first_key_slowest() {
    let p = plan(
        &[
            "mud.density=\"1200 kg/m3,1260 kg/m3\"",
            "damping.loss_factor=0.005:0.01:3",
        ],
        Sampling::Grid,
    );
    let cases = p.cases().unwrap();
    assert_eq!(cases.len(), 6);
    let pairs: Vec<(String, String)> = cases
        .iter()
        .map(|c| (c.values[0].text.clone(), c.values[1].text.clone()))
        .collect();
    assert_eq!(pairs[0], ("1200 kg/m3".into(), "0.005".into()));
    assert_eq!(pairs[2], ("1200 kg/m3".into(), "0.01".into()));
    assert_eq!(pairs[3], ("1260 kg/m3".into(), "0.005".into()));
    assert_eq!(
        cases[4].overrides(),
        ["mud.density=1260 kg/m3", "damping.loss_factor=0.0075"]
    );
    assert_eq!(cases[4].values[0].si, 1260.0);
}

/// Each of the N strata of every range holds exactly one sample, and the same seed
/// gives the same samples.
#[test]
fn latin_hypercube_fills_each_stratum_once() {
    let n = 50;
    let p = plan(
        &[
            "mud.density=1200:1320",
            "damping.viscous_coefficient=1 kN s/m:3 kN s/m",
        ],
        Sampling::LatinHypercube {
            samples: n,
            seed: 7,
        },
    );
    let cases = p.cases().unwrap();
    assert_eq!(cases.len(), n);
    for (k, (lo, hi)) in [(1200.0, 1320.0), (1000.0, 3000.0)].iter().enumerate() {
        let mut strata: Vec<usize> = cases
            .iter()
            .map(|c| ((c.values[k].si - lo) / (hi - lo) * n as f64).floor() as usize)
            .collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>(), "key {k}");
    }
    assert!(cases[0].values[1].text.ends_with(" kN s/m"));
    assert_eq!(p.cases().unwrap(), cases);
    let other = Plan {
        sampling: Sampling::LatinHypercube {
            samples: n,
            seed: 8,
        },
        ..p.clone()
    };
    assert_ne!(other.cases().unwrap(), cases);
}

#[test]
fn bad_specifications_name_the_problem() {
    let e = Vary::parse("mud.density").unwrap_err();
    assert!(e.reason.contains("key.path="), "{e}");
    let e = Vary::parse("mud.density=1200 kg/m3:10 ppg:3").unwrap_err();
    assert!(e.reason.contains("same unit"), "{e}");
    let e = Vary::parse("mud.density=1200:1300:x").unwrap_err();
    assert!(e.reason.contains("whole number"), "{e}");
    let e = plan(&["mud.density=1200:1300"], Sampling::Grid)
        .cases()
        .unwrap_err();
    assert!(e.reason.contains("--samples"), "{e}");
    let e = plan(
        &["mud.density=1200:1300:3"],
        Sampling::LatinHypercube {
            samples: 4,
            seed: 1,
        },
    )
    .cases()
    .unwrap_err();
    assert!(e.reason.contains("lo:hi"), "{e}");
    let e = plan(&["a=1,2", "a=3,4"], Sampling::Grid)
        .cases()
        .unwrap_err();
    assert!(e.reason.contains("twice"), "{e}");
}

/// Counts, lists and grids past the limit are refused while parsing, before a level
/// or a case is made: a count of 1e9 would otherwise allocate 1e9 value texts (24 GB),
/// and 18446744073709551615 overflow the capacity.
#[test]
fn counts_past_the_case_limit_are_refused_while_parsing() {
    for count in [
        "1000001",
        "10000000",
        "1000000000",
        "18446744073709551615",
        "99999999999999999999999",
    ] {
        let spec = format!("damping.loss_factor=0.005:0.01:{count}");
        let e = Vary::parse(&spec).unwrap_err();
        assert_eq!(e.spec, spec);
        assert!(e.reason.contains("limit of 1000000 cases"), "{e}");
        assert!(
            e.to_string()
                .starts_with(&format!("--vary {spec}: count {count}")),
            "{e}"
        );
    }
    // The limit itself is a valid count.
    assert!(Vary::parse("a=0:1:1000000").is_ok());
    assert!(Vary::parse("a=0:1:-3")
        .unwrap_err()
        .reason
        .contains("whole number"));
    // A list longer than the limit.
    let long = format!("a={}", vec!["1"; MAX_CASES + 1].join(","));
    let e = Vary::parse(&long).unwrap_err();
    assert!(
        e.reason.contains("1000001 values, past the limit"),
        "{}",
        e.reason
    );
    // A product past the limit: counted, never made (1001 x 1000 = 1 001 000 cases).
    let p = plan(&["a=0:1:1001", "b=0:1:1000"], Sampling::Grid);
    let e = p.case_count().unwrap_err();
    assert_eq!(
            e.to_string(),
            "--vary a=0:1:1001 --vary b=0:1:1000: the grid has 1001 x 1000 cases, past the limit of 1000000 cases of a sweep"
        );
    assert_eq!(p.cases().unwrap_err(), e);
    // A product that overflows usize is refused the same way.
    let p = plan(
        &[
            "a=0:1:1000000",
            "b=0:1:1000000",
            "c=0:1:1000000",
            "d=0:1:1000000",
        ],
        Sampling::Grid,
    );
    assert!(p
        .case_count()
        .unwrap_err()
        .reason
        .contains("past the limit"));
    assert_eq!(
        plan(&["a=0:1:1000", "b=1,2,3"], Sampling::Grid).case_count(),
        Ok(3000)
    );
    // Latin-hypercube samples.
    let lhs =
        |samples| plan(&["a=0:1"], Sampling::LatinHypercube { samples, seed: 0 }).case_count();
    let e = lhs(MAX_CASES + 1).unwrap_err();
    assert_eq!(
        e.to_string(),
        "--samples: must be 1 to 1000000 (the limit of cases of a sweep), got 1000001"
    );
    assert_eq!(lhs(usize::MAX).unwrap_err().spec, "--samples");
    assert_eq!(lhs(MAX_CASES), Ok(MAX_CASES));
}

#[test]
fn si_values_of_value_texts() {
    assert_eq!(si_value("1260 kg/m3"), (1260.0, "kg/m3"));
    assert_eq!(si_value("2 kN s/m"), (2000.0, "N s/m"));
    assert_eq!(si_value("0.0075"), (0.0075, ""));
    assert!(si_value("general_steel").0.is_nan());
    assert_eq!(unit_of_field("peak_hook_load_n"), "N");
    assert_eq!(unit_of_field("peak_bha_acceleration_m_s2"), "m/s2");
    assert_eq!(unit_of_field("peak_top_speed_m_s"), "m/s");
    assert_eq!(unit_of_field("switching_events"), "");
}

/// On a grid whose output is known exactly, the main effects are the means at the
/// first and last levels.
#[test]
fn grid_main_effects_are_level_means() {
    let p = plan(&["a=1:3:3", "b=10,20"], Sampling::Grid);
    let results: Vec<CaseResult> = p
        .cases()
        .unwrap()
        .into_iter()
        .map(|c| {
            let y = 2.0 * c.values[0].si + c.values[1].si;
            CaseResult {
                case: c,
                outcome: Ok(vec![("y".into(), y)]),
            }
        })
        .collect();
    let e = sensitivity(&p, &results, "y");
    // y mean over all = 2*2 + 15 = 19; a=1: 2+15 = 17, a=3: 21; b=10: 14, b=20: 24.
    assert_eq!((e[0].baseline, e[0].low, e[0].high), (19.0, 17.0, 21.0));
    assert_eq!((e[1].low, e[1].high), (14.0, 24.0));
    assert_eq!(e[1].high_label, "20");
}

/// On Latin-hypercube samples of a linear response the fitted line is that response.
#[test]
fn latin_hypercube_effect_of_a_linear_response() {
    let p = plan(
        &["a=2:12"],
        Sampling::LatinHypercube {
            samples: 40,
            seed: 3,
        },
    );
    let results: Vec<CaseResult> = p
        .cases()
        .unwrap()
        .into_iter()
        .map(|c| {
            let y = 3.0 * c.values[0].si - 1.0;
            CaseResult {
                case: c,
                outcome: Ok(vec![("y".into(), y)]),
            }
        })
        .collect();
    let e = sensitivity(&p, &results, "y");
    assert!((e[0].low - 5.0).abs() < 1e-9, "{e:?}");
    assert!((e[0].high - 35.0).abs() < 1e-9, "{e:?}");
}

/// An output that no input changes: the mean of three copies of 0.1 is
/// (0.1 + 0.1 + 0.1) / 3 = 0.10000000000000002 in binary floating point, so the effect of
/// each level is 2.8e-17 off the mean, 2.8e-16 of it: round-off, reported as no effect.
/// An effect of 1e-8 of the mean is past the 1e-9 threshold and is one.
#[test]
fn round_off_of_the_mean_is_no_effect() {
    let p = plan(&["a=1:3:3"], Sampling::Grid);
    let with = |y: &dyn Fn(f64) -> f64| -> Vec<Effect> {
        let results: Vec<CaseResult> = p
            .cases()
            .unwrap()
            .into_iter()
            .map(|c| {
                let v = y(c.values[0].si);
                CaseResult {
                    case: c,
                    outcome: Ok(vec![("y".into(), v)]),
                }
            })
            .collect();
        sensitivity(&p, &results, "y")
    };
    let flat = with(&|_| 0.1);
    assert_eq!(flat[0].baseline, 0.10000000000000002);
    assert_eq!((flat[0].low, flat[0].high), (0.1, 0.1));
    assert_ne!(
        flat[0].low, flat[0].baseline,
        "the round-off this test is about"
    );
    assert!(flat[0].is_noise(), "{:?}", flat[0]);
    // An output that is zero in every case has no effect either.
    assert!(with(&|_| 0.0)[0].is_noise());
    // 1 + 1e-8 (a - 2): low and high 1e-8 from the mean of 1 (0.1 ppm of a 1.7 MN hook
    // load is 17 mN: small, but a change of the output).
    let small = with(&|a| 1.0 + 1e-8 * (a - 2.0));
    assert!(!small[0].is_noise(), "{:?}", small[0]);
    // At the threshold itself: 0.5e-9 either side is noise, 2e-9 is not.
    assert!(with(&|a| 1.0 + 0.5e-9 * (a - 2.0))[0].is_noise());
    assert!(!with(&|a| 1.0 + 2e-9 * (a - 2.0))[0].is_noise());
}

const TRIP_OUT: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/trip-out-4500m.toml"
));
const PAPER: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/paper-4500m.toml"
));

/// A scenario with `[trip]` sweeps the trip unless `run` is asked; `trip` without it is
/// refused naming --command.
#[test]
fn the_command_of_a_sweep() {
    let trip = Scenario::from_toml_str_with_overrides(TRIP_OUT, &[]).unwrap();
    let pull = Scenario::from_toml_str_with_overrides(PAPER, &[]).unwrap();
    assert_eq!(Command::choose(&trip, None), Ok(Command::Trip));
    assert_eq!(Command::choose(&trip, Some(Command::Run)), Ok(Command::Run));
    assert_eq!(Command::choose(&pull, None), Ok(Command::Run));
    let e = Command::choose(&pull, Some(Command::Trip)).unwrap_err();
    assert_eq!(e.spec, "--command");
    assert!(e.reason.contains("no [trip] table"), "{e}");
}

/// Each command refuses the keys it does not read, naming the --vary argument: a run the
/// [trip] table (with or without one in the scenario), a trip [hoist] and [solver]; the
/// keys each reads pass.
#[test]
fn keys_the_command_does_not_read_are_refused() {
    let refused = |c: Command, spec: &str, has_trip: bool| {
        c.check_keys(&plan(&[spec], Sampling::Grid), has_trip)
            .unwrap_err()
    };
    let e = refused(Command::Run, "trip.speed=0.3:0.7:3", true);
    assert_eq!(e.spec, "trip.speed=0.3:0.7:3");
    assert!(e.reason.contains("does not read [trip] keys"), "{e}");
    assert!(e.reason.contains("--command trip"), "{e}");
    let e = refused(Command::Run, "trip.connection_time=60,90", false);
    assert!(
        e.reason.starts_with("the scenario has no [trip] table"),
        "{e}"
    );
    let e = refused(Command::Trip, "hoist.speed=0.3:0.7:3", true);
    assert!(e.reason.contains("does not read [hoist] keys"), "{e}");
    let e = refused(Command::Trip, "solver.output_interval=0.01,0.1", true);
    assert!(e.reason.contains("does not read [solver] keys"), "{e}");
    assert!(
        e.to_string().starts_with("--vary solver.output_interval"),
        "{e}"
    );
    for spec in [
        "trip.speed=0.3:0.7:3",
        "mud.density=1200,1260",
        "model.element_length=10,20",
    ] {
        assert_eq!(
            Command::Trip.check_keys(&plan(&[spec], Sampling::Grid), true),
            Ok(())
        );
    }
    for spec in [
        "hoist.speed=0.3:0.7:3",
        "solver.duration=30,60",
        "mud.density=1200,1260",
    ] {
        assert_eq!(
            Command::Run.check_keys(&plan(&[spec], Sampling::Grid), true),
            Ok(())
        );
    }
    // The first key the command does not read is the one named.
    let two = plan(
        &["mud.density=1200,1260", "hoist.travel=10,28"],
        Sampling::Grid,
    );
    assert_eq!(
        Command::Trip.check_keys(&two, true).unwrap_err().spec,
        "hoist.travel=10,28"
    );
}

/// The trip ignores [hoist] and [solver], so refusing them loses nothing: a two-stand
/// coarse trip with every [hoist] and [solver] value changed has the same row.
#[test]
fn a_trip_reads_neither_hoist_nor_solver() {
    let short = [
        "trip.to=4444 m".to_string(),
        "model.kind=coarse".to_string(),
        "damping.viscous_coefficient=0 N s/m".to_string(),
    ];
    let case = Case::from_overrides(0, &[]).unwrap();
    let base = run_trip_case(TRIP_OUT, &short, &case);
    let mut changed = short.to_vec();
    changed.extend(
        [
            "hoist.speed=0.3 m/s",
            "hoist.start=3 s",
            "hoist.ramp_up=8 s",
            "hoist.travel=10 m",
            "solver.duration=20 s",
            "solver.output_interval=0.1 s",
            "solver.tolerance=1e-5",
        ]
        .map(String::from),
    );
    let other = run_trip_case(TRIP_OUT, &changed, &case);
    let row = base.outcome.unwrap();
    assert_eq!(row, other.outcome.unwrap());
    let at = |name: &str| row.iter().find(|(k, _)| k == name).unwrap().1;
    assert_eq!(at("stands"), 2.0);
    assert!(at("total_time_s") > 0.0 && at("peak_hook_load_n") > 1e6);
}
