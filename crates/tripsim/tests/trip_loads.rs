//! The hook load as the rig reads it (the weight indicator beside the true hook load), the
//! mud's drag on the broomstick's lines, and the coarse trip model against the
//! distributed string on the trip-out example.

use tripsim::scenario::Scenario;
use tripsim::study::trip::run::steady_mud_drag_n;
use tripsim::study::trip::{plan, run, workload, TripError, TripModel, TripRun};

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");
const TRIP_IN: &str = include_str!("../../../examples/trip-in-4500m.toml");

fn with(text: &str, overrides: &[&str]) -> Scenario {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Scenario::from_toml_str_with_overrides(text, &o).unwrap_or_else(|e| panic!("{e}"))
}

/// The coarse model of an example, over the stands that `to` leaves.
fn coarse(text: &str, to: &str) -> Scenario {
    with(
        text,
        &[
            "model.kind=coarse",
            "damping.viscous_coefficient=0 N s/m",
            &format!("trip.to={to}"),
        ],
    )
}

fn trip(s: &Scenario) -> TripRun {
    run(s, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// A trip refuses the paper's two-mass model, given or by default (no `[model]` table),
/// before anything runs: the error names `model.kind` and says what to use.
#[test]
fn two_mass_on_a_trip_is_refused_naming_model_kind() {
    let given = with(TRIP_OUT, &["model.kind=two-mass"]);
    // The default case: the example without its [model] table.
    let text: String = {
        let start = TRIP_OUT.find("[model]").unwrap();
        let end = TRIP_OUT[start..].find("[solver]").unwrap() + start;
        format!("{}{}", &TRIP_OUT[..start], &TRIP_OUT[end..])
    };
    let default = with(&text, &[]);
    for s in [&given, &default] {
        let e = TripModel::of(s).unwrap_err();
        assert_eq!(e.key, "model.kind");
        let msg = e.to_string();
        for word in [
            "two-mass",
            "\"coarse\"",
            "\"distributed\"",
            "pressure peaks",
        ] {
            assert!(msg.contains(word), "{word} not in: {msg}");
        }
        match run(s, &mut |_, _| panic!("no stand may run")) {
            Err(TripError::Scenario(e)) => assert_eq!(e.key, "model.kind"),
            other => panic!("{:?}", other.map(|r| r.summary.stands)),
        }
        assert!(matches!(workload(s), Err(TripError::Scenario(_))));
    }
    // Named for what it is: "coarse" (one element per annular section), "distributed".
    assert_eq!(
        TripModel::of(&coarse(TRIP_OUT, "4472 m")).unwrap().kind,
        "coarse"
    );
    assert_eq!(
        TripModel::of(&with(TRIP_OUT, &[])).unwrap().kind,
        "distributed"
    );
}

/// `model.kind = "coarse"` refuses the keys it would ignore: the distributed string's
/// mesh, mass and step, and a non-zero lumped dashpot `damping.viscous_coefficient`
/// (the value as written in the message).
#[test]
fn coarse_refuses_the_keys_it_would_ignore() {
    let refused = |overrides: &[&str], key: &str, words: &[&str]| {
        let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
        let e = Scenario::from_toml_str_with_overrides(TRIP_OUT, &o).unwrap_err();
        assert_eq!(e.key, key, "{e}");
        for w in words {
            assert!(e.to_string().contains(w), "{w} not in: {e}");
        }
    };
    refused(
        &["model.kind=coarse"],
        "damping.viscous_coefficient",
        &["\"2000 N s/m\"", "\"0 N s/m\"", "coarse"],
    );
    refused(
        &[
            "model.kind=coarse",
            "damping.viscous_coefficient=0 N s/m",
            "model.element_length=10 m",
        ],
        "model.element_length",
        &["distributed"],
    );
    refused(
        &[
            "model.kind=coarse",
            "damping.viscous_coefficient=0 N s/m",
            "model.time_step=1 ms",
        ],
        "model.time_step",
        &["distributed"],
    );
    refused(&["model.kind=coarser"], "model.kind", &["\"coarse\""]);
}

/// The weight indicator (dead line x n) beside the true hook load. With 10 lines and
/// K = 1.04 (the examples' sheave efficiency 0.9615 = 1/1.04 to 4 digits), by hand
/// (drawworks.rs): hoisting n T_dead = W e^n / E = 0.832909 W, lowering W e / E =
/// 1.185490 W, at rest W. Pulling out the drum reels in over the whole cruise, running in
/// it pays out, so the cruise means are in these ratios to the true ones; in the slips
/// (connection, drum still) the indicator reads the block's weight, as the hook load does.
/// With e = 0.9615 exactly: e^10 = 0.675294, E = 0.810922 (block efficiency), ratios
/// 0.832749 and 1.185688.
#[test]
fn weight_indicator_reads_low_hoisting_high_lowering_and_true_at_rest() {
    let out = trip(&coarse(TRIP_OUT, "4444 m"));
    let inn = trip(&coarse(TRIP_IN, "220 m"));
    for (r, ratio) in [(&out, 0.832_749), (&inn, 1.185_688)] {
        for st in &r.stands {
            let (w, i) = (
                st.cruise_hook_load_n.unwrap(),
                st.cruise_weight_indicator_n.unwrap(),
            );
            assert!(
                (i / w - ratio).abs() < 1e-6,
                "stand {}: {i} / {w} = {}",
                st.number,
                i / w
            );
        }
        let tr = &r.trace;
        let block = 30_000.0 * 9.80665;
        let mut rest = 0;
        for k in 0..tr.len() {
            if tr.slips[k] && (tr.hook_load_n[k] - block).abs() < 1e-6 * block {
                assert_eq!(tr.weight_indicator_n[k], tr.hook_load_n[k]);
                rest += 1;
            }
        }
        assert!(rest > 10, "{rest} rows at rest in the slips");
    }
}

/// The mud's drag on the string at stand 1 of the trip-out example (bit at 4500 m, the
/// drawworks' cruise speed 0.5428 m/s), from the steady swab model the dynamics use
/// ([`steady_mud_drag_n`]), by two routes.
///
/// By hand: closed end, clinging constant 0.45, Bingham mud (PV 16 cP, YP 10 lbf/100ft2
/// = 4.78803 Pa), each annular section a slot of the radial gap h = (D_h - D_p)/2 with the
/// effective velocity v_e = v (D_p^2/(D_h^2 - D_p^2) + K_c); the exact Buckingham slot law
/// v_e = G h^2/(12 mu_p) (1 - 3/2 xi + 1/2 xi^3), xi = 2 tau_y/(G h), solved for the
/// pressure gradient G; force G L pi D_p D_h/4 per section:
///
/// | section | L [m] | h [m] | v_e [m/s] | G [Pa/m] | force [N] |
/// |---|---|---|---|---|---|
/// | casing 8.835 in, pipe 4.5 in | 3000 | 0.0550545 | 0.434435 | 244.362 | 14 768.33 |
/// | open hole 8.5 in, pipe 4.5 in | 1350 | 0.0508 | 0.455671 | 271.084 | 7 092.94 |
/// | open hole 8.5 in, collars 6.5 in | 150 | 0.0254 | 1.008775 | 826.504 | 3 470.77 |
///
/// total 25 332.0 N (Reynolds numbers 240-933: laminar, as the API RP 13D blend then
/// leaves it), worth 25.3/119.7 = 0.21 of friction factor on the string's normal force
/// W_b sin 5 deg.
///
/// Simulated: the mean true hook load over stand 1's cruise less the drag-free static
/// pick-up load of the moving string (its weight, wall and guide friction at 4500 m)
/// is what the mud takes: 25.79 kN on the coarse model with the transient mud (the
/// default), 1.8 % above the steady drag: its wall shear is the exact laminar law of the
/// moving wall (where the clinging comes from), not the steady model's given clinging
/// constant K_c = 0.45. On the steady tables it was 24.92 kN (25.03 kN on the 10 m mesh),
/// 1.6 % (1.2 %) below: the string bounces on the line over the cruise and the drag is
/// concave in the speed. The bound pinned is 2 %.
#[test]
fn mud_drag_at_stand_1_of_the_trip_out_example() {
    let s = coarse(TRIP_OUT, "4472 m");
    let p = plan(&s).unwrap();
    let st = &p.stands[0];
    assert!((st.cruise_speed_m_s - 0.542_838_7).abs() < 1e-6);
    let drag = steady_mud_drag_n(&s, st.bit_start_m, st.cruise_speed_m_s);
    assert!((drag - 25_332.0).abs() < 0.5, "{drag}");
    // Either way of motion: the same magnitude.
    assert_eq!(
        steady_mud_drag_n(&s, st.bit_start_m, -st.cruise_speed_m_s),
        drag
    );
    let r = trip(&s);
    let sim = r.stands[0].cruise_hook_load_n.unwrap() - st.loads.pick_up_n;
    assert!((sim - 25_792.7).abs() < 50.0, "{sim}");
    assert!((sim / drag - 1.0).abs() < 0.02, "{sim} vs {drag}");
}

/// The coarse model against the distributed string (10 m elements) on the trip-out
/// example's deepest two stands (the heaviest loads): the loads and the line work agree
/// as docs/guide.md says, measured over the whole 155-stand trip on the release build:
/// per stand, peak hook load -0.29 % to +0.64 %, mean cruise hook load -0.014 % to
/// +0.029 %, ton-miles -0.022 % to +0.003 %, bit end depth within 0.002 % (9 cm); pinned
/// here at 0.7 %, 0.03 %, 0.03 % and 10 cm. The pressure peaks do not agree (-10 % to
/// +14 % swab, down to -87 % surge per stand; README), and are not asserted.
#[test]
fn coarse_agrees_with_distributed_on_hook_loads() {
    let c = trip(&coarse(TRIP_OUT, "4444 m"));
    let d = trip(&with(TRIP_OUT, &["trip.to=4444 m"]));
    assert_eq!(c.summary.model.kind, "coarse");
    assert_eq!(d.summary.model.kind, "distributed");
    assert_eq!(c.stands.len(), 2);
    for (a, b) in c.stands.iter().zip(&d.stands) {
        let rel = |x: f64, y: f64| x / y - 1.0;
        let peak = rel(a.peak_hook_load_n, b.peak_hook_load_n);
        let cruise = rel(a.cruise_hook_load_n.unwrap(), b.cruise_hook_load_n.unwrap());
        let work = rel(a.ton_miles, b.ton_miles);
        eprintln!(
            "stand {}: peak {:+.4} %, cruise {:+.4} %, ton-miles {:+.4} %, bit end {:+.4} m",
            a.number,
            100.0 * peak,
            100.0 * cruise,
            100.0 * work,
            a.bit_end_m - b.bit_end_m
        );
        assert!(peak.abs() < 7e-3, "peak {peak}");
        assert!(cruise.abs() < 3e-4, "cruise {cruise}");
        assert!(work.abs() < 3e-4, "ton-miles {work}");
        assert!((a.bit_end_m - b.bit_end_m).abs() < 0.10);
    }
}
