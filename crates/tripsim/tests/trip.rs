//! Whole trips: the `[trip]` table, the plan, the hoisting report and the run on the string
//! simulator, against hand calculations, the textbook and the field record.

use tripsim::gel::GelAgeing;
use tripsim::scenario::trip::TripDirection;
use tripsim::scenario::{Scenario, ScenarioFile};
use tripsim::trip::{plan, run, HoistingReport, TripRun};

const TRIP_OUT: &str = include_str!("../../../examples/trip-out-4500m.toml");
const TRIP_IN: &str = include_str!("../../../examples/trip-in-4500m.toml");

const G: f64 = 9.80665;
const PI: f64 = std::f64::consts::PI;

/// A straight inclined 1500 m hole, a 100 m BHA, Newtonian water-thin mud without gel or
/// yield stress, no guide friction: the hook load is the weight along the hole and the
/// wall friction, and little else. `[trip]` and any other table are appended by `extra`.
fn base(inclination_deg: f64, extra: &str) -> String {
    format!(
        r#"
[well]
depth = "1500 m"
hole_diameter = "8.5 in"
inclination = "{inclination_deg} deg"
pore_pressure = "8.6 ppg"
fracture_pressure = "14 ppg"

[string]
pipe_od = "4.5 in"
pipe_id = "3.64 in"
adjusted_weight = "33 kg/m"
end = "closed"

[[string.bha]]
od = "6.5 in"
id = "2.8125 in"
length = "100 m"
mass = "13 t"

[mud]
density = "1200 kg/m3"
rheology = "newtonian"
viscosity = "1 cP"
clinging_constant = 0.45

[rig]
topdrive_mass = "20 t"
block_mass = "8 t"
hook_mass = "2 t"
guide_normal_force = "0 N"
guide_static_friction = 0.0
guide_kinetic_friction = 0.0
lines_strung = 10
line_diameter = "1 3/8 in"
line_modulus = "100 GPa"
line_metallic_area_factor = 0.40
crown_to_block = "40 m"
dead_and_fast_line = "60 m"
line_damping_ratio = 0.05
sheave_efficiency = 0.9615

[friction]
static = 0.30
kinetic = 0.25
normal_force = "inclination"

[damping]
viscous_coefficient = "0 N s/m"
loss_factor = 0.0

[hoist]
mode = "block_speed"
speed = "0.5 m/s"
ramp_up = "2 s"
ramp_down = "2 s"
travel = "28 m"

[solver]
duration = "60 s"
output_interval = "0.01 s"
tolerance = 1e-8

{extra}
"#
    )
}

fn trip_table(direction: &str, from: &str, stands: usize, speed: &str, more: &str) -> String {
    format!(
        r#"
[trip]
direction = "{direction}"
from = "{from}"
stands = {stands}
stand_length = "28 m"
speed = "{speed}"
ramp_up = "4 s"
ramp_down = "4 s"
connection_time = "60 s"
empty_block_speed = "1 m/s"
{more}
"#
    )
}

/// The scenario of `text`; without a `[model]` table, the coarse trip model.
fn scenario(text: &str) -> Scenario {
    let text = if text.contains("[model]") {
        text.to_string()
    } else {
        format!("{text}\n[model]\nkind = \"coarse\"\n")
    };
    Scenario::from_toml_str(&text).unwrap_or_else(|e| panic!("{e}"))
}

fn trip(s: &Scenario) -> TripRun {
    run(s, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"))
}

/// Buoyed weight of the base string with the bit at `bit_m`, by hand: 33 kg/m of pipe
/// above the 100 m BHA of 13 t, buoyancy factor 1 - 1200/7850.
fn buoyed_weight_n(bit_m: f64) -> f64 {
    (33.0 * (bit_m - 100.0) + 13_000.0) * G * (1.0 - 1200.0 / 7850.0)
}

/// Each stand's static pick-up load is the block plus the buoyed weight along the hole
/// (W_b cos I) plus the wall friction mu_k W_b sin I; the slack-off load the same minus
/// the friction (soft string in a straight 30 deg hole). The plan's values must be these
/// (by hand) to 1e-9, and the simulated hook load averaged over each stand's cruise, at a
/// slow 0.05 m/s where the mud's drag is a few newtons, must agree to 0.1 % (pulling out:
/// pick-up; running in: slack-off).
#[test]
fn static_pick_up_and_slack_off_along_an_inclined_hole() {
    let inc = 30f64.to_radians();
    let block = 30_000.0 * G;
    for (direction, from) in [("out", "1400 m"), ("in", "1300 m")] {
        let s = scenario(&base(
            30.0,
            &trip_table(
                direction,
                from,
                2,
                "0.05 m/s",
                if direction == "in" {
                    "pickup_height = \"0 m\""
                } else {
                    ""
                },
            ),
        ));
        let p = plan(&s).unwrap();
        let r = trip(&s);
        for (sp, st) in p.stands.iter().zip(&r.stands) {
            let w = buoyed_weight_n(sp.moving_string_m);
            let pick_up = block + w * inc.cos() + 0.25 * w * inc.sin();
            let slack_off = block + w * inc.cos() - 0.25 * w * inc.sin();
            assert!((sp.loads.pick_up_n / pick_up - 1.0).abs() < 1e-9);
            assert!((sp.loads.slack_off_n / slack_off - 1.0).abs() < 1e-9);
            let expected = if direction == "out" {
                pick_up
            } else {
                slack_off
            };
            let cruise = st.cruise_hook_load_n.unwrap();
            assert!(
                (cruise / expected - 1.0).abs() < 1e-3,
                "{direction} stand {}: cruise {cruise} N, static {expected} N",
                st.number
            );
        }
    }
}

/// Trip-tank volumes are the displaced steel and, closed end, the mud in the bore: by hand
/// 28 m x (33/7850 + pi/4 0.092456^2) = 0.30568 m3 per stand closed, 0.11771 m3 open. With
/// the tank filling every third stand the level falls by the volume over the annulus at
/// the surface, pi/4 (0.2159^2 - 0.1143^2) = 0.026352 m2 closed (the open bore adds
/// pi/4 0.092456^2 to the surface), and the bottom-hole pressure at rest follows:
/// rho g (TVD - level drop), with no mud force at rest (no gel, no yield stress).
#[test]
fn trip_tank_volumes_and_the_level_they_leave() {
    let id = 3.64 * 0.0254;
    for (end, per_stand) in [("closed", 0.305_68), ("open", 0.117_71)] {
        let text = base(
            10.0,
            &trip_table(
                "out",
                "1400 m",
                4,
                "0.5 m/s",
                "fill_every = 3\noutput_interval = \"0.1 s\"",
            ),
        )
        .replace("end = \"closed\"", &format!("end = \"{end}\""));
        let s = scenario(&text);
        let by_hand = 28.0
            * (33.0 / 7850.0
                + if end == "closed" {
                    PI / 4.0 * id * id
                } else {
                    0.0
                });
        assert!((by_hand - per_stand).abs() < 1e-5, "{by_hand}");
        let surface = PI / 4.0 * (0.2159f64.powi(2) - 0.1143f64.powi(2))
            + if end == "open" {
                PI / 4.0 * id * id
            } else {
                0.0
            };
        let r = trip(&s);
        for (k, st) in r.stands.iter().enumerate() {
            assert!((st.trip_tank_m3 - by_hand).abs() < 1e-9);
            let unfilled = (k % 3 + 1) as f64;
            assert!(
                (st.level_drop_m - unfilled * by_hand / surface).abs() < 1e-9,
                "{end} {k}"
            );
        }
        assert_eq!(r.stands[2].fill_m3, 3.0 * by_hand);
        // At rest in the slips at the end of stand 2's connection (two stands unfilled),
        // the last trace row before stand 3's take-up.
        let tr = &r.trace;
        let i = (0..tr.len())
            .rev()
            .find(|&i| tr.stand[i] == 2 && tr.slips[i])
            .unwrap();
        let level = 2.0 * by_hand / surface;
        assert!((tr.level_drop_m[i] - level).abs() < 1e-9);
        let bhp = 1200.0 * G * (tr.bit_depth_m[i] - level) * 10f64.to_radians().cos();
        assert!(
            (tr.bottom_hole_pressure_pa[i] - bhp).abs() < 1.0,
            "{end}: {} vs {bhp}",
            tr.bottom_hole_pressure_pa[i]
        );
    }
}

/// Drilling-line work of a slow, frictionless round trip (out from 1400 m to 672 m, then
/// back in) against the textbook (Applied Drilling Engineering, eq. 1.16): the book sums,
/// over the stands, the string's buoyed weight times the stand length, and the block
/// (weight M, with half the collars' excess weight C) over four stand lengths per stand of
/// a round trip; between the bit depths D and d that sum is
/// w_m (D - d)(D + d + L_s) + 4 (D - d)(M + C/2), at d = 0 the book's formula. Its
/// approximations (the string's weight at the stand's start, no line stretch, no drag)
/// hold here to within 1 %.
#[test]
fn ton_miles_of_a_slow_frictionless_round_trip() {
    let extra = "[friction]\nstatic = 0.0\nkinetic = 0.0\nnormal_force = \"inclination\"";
    let mk = |direction: &str, from: &str| {
        let lift = if direction == "in" {
            "pickup_height = \"0 m\""
        } else {
            ""
        };
        let text = base(0.0, &trip_table(direction, from, 26, "0.3 m/s", lift)).replace(
            "[friction]\nstatic = 0.30\nkinetic = 0.25\nnormal_force = \"inclination\"",
            extra,
        );
        scenario(&text)
    };
    let out = mk("out", "1400 m");
    let inn = mk("in", "672 m");
    let p = plan(&out).unwrap();
    let (r_out, r_in) = (trip(&out), trip(&inn));
    let simulated = r_out.summary.ton_miles + r_in.summary.ton_miles;
    let (d_deep, d_shallow, ls) = (1400.0, 672.0, 28.0);
    let w_m = 33.0 * G * (1.0 - 1200.0 / 7850.0);
    let m = 30_000.0 * G;
    let c = (13_000.0 - 33.0 * 100.0) * G * (1.0 - 1200.0 / 7850.0);
    let book = w_m * (d_deep - d_shallow) * (d_deep + d_shallow + ls)
        + 4.0 * (d_deep - d_shallow) * (m + 0.5 * c);
    let book_tm = book / tripsim::drawworks::TON_MILE_J;
    assert!((2.0 * p.textbook.this_trip_ton_miles / book_tm - 1.0).abs() < 1e-12);
    assert!(
        (simulated / book_tm - 1.0).abs() < 0.01,
        "simulated {simulated} ton-miles, textbook {book_tm}"
    );
    // At d = 0 the one-way sum is half the book's round trip.
    let half = tripsim::trip::plan::one_way_work_j(1400.0, 0.0, ls, w_m, m, c);
    let round = tripsim::drawworks::round_trip_work_j(1400.0, ls, w_m, m, c);
    assert!((2.0 * half / round - 1.0).abs() < 1e-12);
}

/// The hoisting report of a trip reproduces Applied Drilling Engineering, Example 1.2:
/// 300 000 lbf on 8 lines, 500 hp into the drawworks, sheaves of bearing factor K = 1.04
/// (the book's E = 0.841): fast line 44 590 lbf, hook power 420.5 hp, hoisting speed
/// 46.3 ft/min, derrick load 382 090 lbf, maximum equivalent derrick load 450 000 lbf,
/// derrick efficiency factor 0.849 (the book rounds E to 0.841; API RP 9B's 0.8417 moves
/// the answers by under 0.1 %).
#[test]
fn hoisting_report_of_the_textbook_example() {
    let lbf = 4.448_221_615_260_5;
    let text = base(0.0, "")
        .replace("lines_strung = 10", "lines_strung = 8")
        .replace(
            "sheave_efficiency = 0.9615",
            "sheave_efficiency = 0.961538461538\ndrawworks_power = \"500 hp\"",
        );
    let s = scenario(&text);
    let r = HoistingReport::new(&s.rig, 300_000.0 * lbf);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(r.loads.fast_line_tension_n / lbf, 44_590.0) < 1e-3);
    assert!(rel(r.hook_power_w.unwrap() / 745.699_871_582_270_2, 420.5) < 1.5e-3);
    assert!(rel(r.max_hook_speed_m_s.unwrap() / (0.3048 / 60.0), 46.3) < 1.5e-3);
    assert!(rel(r.loads.derrick_load_n / lbf, 382_090.0) < 1e-3);
    assert!(rel(r.loads.max_equivalent_derrick_load_n / lbf, 450_000.0) < 1e-12);
    assert!(rel(r.loads.dead_line_tension_n / lbf, 37_500.0) < 1e-12);
    assert!(rel(r.derrick_efficiency_factor, 0.849) < 1.5e-3);
}

/// The gel breakaway after a rest follows the gel law at two rest times. The hook load at
/// the bit's breakaway, less the same trip's without any gel (the friction and the
/// pick-up on a critically damped line, the same in all three), is the force of the gel the string
/// rested in, proportional to the gel strength. With gels of 2 Pa (10 s) and 8 Pa
/// (10 min), connections of 40 s and 600 s (rests of 44 s and 604 s with the two 2 s
/// take-ups) give the gels G(44 s) and G(604 s) of the default log law; the second
/// stand's breakaway forces must stand in the same ratio to 3 %.
#[test]
fn gel_breakaway_follows_the_gel_law_at_two_rest_times() {
    let breakaway = |conn: &str, gel: bool| {
        let mut text = base(
            3.0,
            &trip_table("out", "1400 m", 2, "0.1 m/s", "")
                .replace(
                    "connection_time = \"60 s\"",
                    &format!("connection_time = \"{conn}\""),
                )
                .replace("ramp_up = \"4 s\"", "ramp_up = \"20 s\""),
        );
        // A critically damped line: the top's release does not set the string bouncing on
        // it, so the pick-up stays quasi-static.
        text = text.replace("line_damping_ratio = 0.05", "line_damping_ratio = 1.0");
        if gel {
            text = text.replace(
                "clinging_constant = 0.45",
                "clinging_constant = 0.45\ngel_10s = \"2 Pa\"\ngel_10min = \"8 Pa\"",
            );
        }
        let r = trip(&scenario(&text));
        let st = &r.stands[1];
        (
            st.breakaway_hook_load_n.unwrap(),
            st.rest_s.unwrap(),
            st.gel_strength_pa,
        )
    };
    let (f0, _, g0) = breakaway("40 s", false);
    assert_eq!(g0, 0.0);
    let (fa, ra, ga) = breakaway("40 s", true);
    let (fb, rb, gb) = breakaway("600 s", true);
    assert!(
        (ra - 44.0).abs() < 1e-9 && (rb - 604.0).abs() < 1e-9,
        "{ra} {rb}"
    );
    let law = GelAgeing::log(2.0, 8.0, None).unwrap();
    assert!((ga - law.strength_pa(44.0)).abs() < 1e-12);
    assert!((gb - law.strength_pa(604.0)).abs() < 1e-12);
    let (da, db) = (fa - f0, fb - f0);
    assert!(da > 0.0 && db > da, "{f0} {fa} {fb}");
    let ratio = (da / db) / (ga / gb);
    eprintln!(
        "gels {ga:.4} / {gb:.4} Pa, force ratio {:.4}, ratio of ratios {ratio:.4}",
        da / db
    );
    assert!(
        (ratio - 1.0).abs() < 0.03,
        "force ratio {} vs gel ratio {}",
        da / db,
        ga / gb
    );
}

/// The transients Burkhardt (1961, SPE-1546-G) measured running pipe: a negative pulse
/// when the string is lifted from the slips, the largest surge at the highest pipe speed,
/// and a negative pulse when the brake stops the pipe. Running in at 3000 m: the pressure
/// change at the bit is negative during the lift, largest (positive) within the cruise at
/// the time the bit moves fastest, and negative again at the end of the ramp-down.
#[test]
fn burkhardt_transients_running_in() {
    let text = base(
        0.0,
        &trip_table(
            "in",
            "1300 m",
            1,
            "1 m/s",
            "pickup_height = \"0.1 m\"\noutput_interval = \"0.01 s\"\ntake_up_time = \"1 s\"",
        ),
    )
    .replace("depth = \"1500 m\"", "depth = \"3500 m\"")
    .replace("from = \"1300 m\"", "from = \"3000 m\"")
    .replace("ramp_down = \"4 s\"", "ramp_down = \"2 s\"")
    .replace(
        "rheology = \"newtonian\"\nviscosity = \"1 cP\"",
        "rheology = \"bingham\"\nplastic_viscosity = \"20 cP\"\nyield_point = \"2 Pa\"",
    );
    let s = scenario(&text);
    let r = trip(&s);
    let st = &r.stands[0];
    let tr = &r.trace;
    let moving: Vec<usize> = (0..tr.len())
        .filter(|&i| tr.stand[i] == 1 && !tr.slips[i])
        .collect();
    let (first, last) = (moving[0], *moving.last().unwrap());
    // The lift: before the lowering starts, the pressure falls.
    let lowering = (first..=last)
        .find(|&i| tr.bit_speed_m_s[i] < -0.05)
        .unwrap();
    let lift_min = (first..lowering)
        .map(|i| tr.pressure_change_pa[i])
        .fold(f64::INFINITY, f64::min);
    assert!(lift_min < -1e4, "lift: {lift_min} Pa");
    // Surge peak at the highest pipe speed.
    let x = &st.extremes;
    assert!(x.max_surge.value > 1e5);
    let i_peak = (first..=last)
        .min_by(|&a, &b| tr.bit_speed_m_s[a].total_cmp(&tr.bit_speed_m_s[b]))
        .unwrap();
    assert!(
        (x.max_surge.t_s - tr.t_s[i_peak]).abs() < 5.0,
        "surge at {} s, fastest at {} s",
        x.max_surge.t_s,
        tr.t_s[i_peak]
    );
    // The brake: the last moving rows before the slips, after the fastest instant, reach a
    // negative pressure change.
    let brake_min = (i_peak..=last)
        .filter(|&i| tr.t_s[i] > x.max_surge.t_s)
        .map(|i| tr.pressure_change_pa[i])
        .fold(f64::INFINITY, f64::min);
    assert!(brake_min < -1e4, "brake: {brake_min} Pa");
}

/// Energy closes over a whole trip out and back in on the distributed string (10 m
/// elements, structural damping, wall friction, gel, re-meshing at every stand): the sum
/// of every model's balance error stays below 1e-6 of the hook's work, and the kinetic and
/// strain energy changed at the re-derivations below 1e-3 of it.
#[test]
fn energy_closes_over_a_whole_trip() {
    for (direction, from) in [("out", "1400 m"), ("in", "1300 m")] {
        let text = base(
            5.0,
            &trip_table(direction, from, 3, "0.8 m/s", "connection_time = \"30 s\""),
        )
        .replace("connection_time = \"60 s\"\n", "")
        .replace("loss_factor = 0.0", "loss_factor = \"general_steel\"")
        .replace(
            "clinging_constant = 0.45",
            "clinging_constant = 0.45\ngel_10s = \"2 Pa\"\ngel_10min = \"6 Pa\"",
        ) + "\n[model]\nkind = \"distributed\"\nelement_length = \"10 m\"\n";
        let s = scenario(&text);
        let r = trip(&s);
        let e = r.summary.energy;
        assert!(e.input_j.abs() > 1e6);
        assert!(e.balance_error_j.abs() < 1e-6 * e.input_j.abs(), "{e:?}");
        assert!(e.transfer_j.abs() < 1e-3 * e.input_j.abs(), "{e:?}");
        let closure = e.stored_change_j + e.dissipated_j - e.input_j - e.balance_error_j;
        assert!(closure.abs() < 1e-6 * e.input_j.abs(), "{e:?}");
    }
}

/// The quasi-static limit (slow trip, no gel) agrees between the coarse model (one
/// element) and the distributed string (10 m elements): each stand's cruise hook load to
/// 0.2 %, the drilling-line work to 0.5 %, the bit's end depth to 5 cm.
#[test]
fn quasi_static_trip_agrees_between_the_models() {
    for (direction, from) in [("out", "1400 m"), ("in", "1300 m")] {
        let text = base(20.0, &trip_table(direction, from, 2, "0.1 m/s", ""));
        let two = trip(&scenario(&text));
        let dist = trip(&scenario(
            &(text + "\n[model]\nkind = \"distributed\"\nelement_length = \"10 m\"\n"),
        ));
        for (a, b) in two.stands.iter().zip(&dist.stands) {
            let (fa, fb) = (a.cruise_hook_load_n.unwrap(), b.cruise_hook_load_n.unwrap());
            assert!(
                (fa / fb - 1.0).abs() < 2e-3,
                "{direction} stand {}: {fa} vs {fb}",
                a.number
            );
            assert!(
                (a.bit_end_m - b.bit_end_m).abs() < 0.05,
                "{} vs {}",
                a.bit_end_m,
                b.bit_end_m
            );
        }
        let (ta, tb) = (two.summary.ton_miles, dist.summary.ton_miles);
        assert!((ta / tb - 1.0).abs() < 5e-3, "{ta} vs {tb}");
    }
}

/// The examples validate and plan: 155 stands out to 160 m (the BHA stays in the hole),
/// 154 stands in to 4476 m, every stand's speed limit named; the drawworks caps the deep
/// stands pulling out (E P / W below the 0.7 m/s cruise).
#[test]
fn examples_plan() {
    let out = plan(&scenario(TRIP_OUT)).unwrap();
    assert_eq!(out.stands.len(), 155);
    assert_eq!(out.trip.direction, TripDirection::Out);
    assert!((out.trip.to_m - 160.0).abs() < 1e-9);
    assert_eq!(
        out.stands[0].speed_limit,
        tripsim::trip::SpeedLimit::Drawworks
    );
    assert_eq!(
        out.stands[154].speed_limit,
        tripsim::trip::SpeedLimit::Command
    );
    let inn = plan(&scenario(TRIP_IN)).unwrap();
    assert_eq!(inn.stands.len(), 154);
    assert!((inn.trip.to_m - 4476.0).abs() < 1e-9);
    assert!(inn.stands.iter().all(|s| s.envelope_speed_m_s.is_some()));
}

/// Impossible set-ups are refused before any run, naming the key.
#[test]
fn impossible_trips_are_refused() {
    let refused = |text: String, key: &str| {
        let e = ScenarioFile::from_toml_str(&text).unwrap_err();
        assert_eq!(e.key, key, "{e}");
    };
    // Running in below the hole depth.
    refused(
        base(0.0, &trip_table("in", "1300 m", 8, "0.5 m/s", "")),
        "trip.stands",
    );
    // Pulling the BHA to the surface (above it).
    refused(
        base(0.0, &trip_table("out", "1400 m", 50, "0.5 m/s", "")),
        "trip.stands",
    );
    // A bit start below the hole.
    refused(
        base(0.0, &trip_table("out", "1600 m", 1, "0.5 m/s", "")),
        "trip.from",
    );
    // A stand longer than the crown-to-block travel.
    refused(
        base(0.0, &trip_table("out", "1400 m", 1, "0.5 m/s", ""))
            .replace("stand_length = \"28 m\"", "stand_length = \"45 m\""),
        "trip.stand_length",
    );
    // The envelope without a pore pressure.
    refused(
        base(0.0, &trip_table("out", "1400 m", 1, "envelope", ""))
            .replace("pore_pressure = \"8.6 ppg\"\n", ""),
        "trip.speed",
    );
    // Ramps longer than the stand at the cruise speed.
    refused(
        base(0.0, &trip_table("out", "1400 m", 1, "8 m/s", "")),
        "trip.ramp_up",
    );
    // A trip.to that goes the wrong way.
    refused(
        base(0.0, &trip_table("out", "1400 m", 1, "0.5 m/s", ""))
            .replace("stands = 1", "to = \"1450 m\""),
        "trip.to",
    );
    // A 10-minute gel below the 10-second one.
    refused(
        base(0.0, "").replace(
            "clinging_constant = 0.45",
            "clinging_constant = 0.45\ngel_10s = \"5 Pa\"\ngel_10min = \"2 Pa\"",
        ),
        "mud.gel_10min",
    );
    // A drawworks power in a length unit.
    refused(
        base(0.0, "").replace(
            "sheave_efficiency = 0.9615",
            "sheave_efficiency = 0.9615\ndrawworks_power = \"1500 m\"",
        ),
        "rig.drawworks_power",
    );
}

/// The bit's travel per stand of a slow trip without wall friction or gel, against the
/// static hanging string. A stand of unstretched length L_s at the top of a string hanging
/// in the slips carries T(x) = W_b - w x (x from the top of the pipe, W_b the buoyed weight
/// below the slips, w = 33 kg/m g (1 - 1200/7850) in a vertical hole), so it hangs
/// h = int_0^L_s (1 + T/EA) dx = L_s (1 + (W_b - w L_s/2)/EA) long. Pulling out, the driller
/// lifts until the next tool joint is at the rotary table: the top rises h, and the string
/// below that joint keeps its tension, so the bit rises h too. Running in, the joined
/// stand carries W_b + w x below its top and the bit goes down L_s (1 + (W_b + w L_s/2)/EA).
/// With EA = 207 GPa x pi/4 (0.1143^2 - 0.092456^2) the stretch of a stand is 1.5-1.8 cm;
/// the drilling line's own stretch (F/(n EA_line), 0.16 % of the travel here, 4.4 cm) must
/// not add to it. The bit is compared at rest (a loss factor of 0.1 damps the string's
/// ringing in the slips), when the slips are pulled for consecutive stands: each stand's
/// travel to 0.5 mm and the bit's depth to 1 mm over three stands, in both models (the
/// line's strain at the command's face value made each stand 4.4 cm too long).
#[test]
fn bit_travel_per_stand_is_the_stand_as_it_hangs() {
    let no_friction = "[friction]\nstatic = 0.0\nkinetic = 0.0\nnormal_force = \"inclination\"";
    let ea = 207e9 * PI / 4.0 * (0.1143f64.powi(2) - (3.64f64 * 0.0254).powi(2));
    let w = 33.0 * G * (1.0 - 1200.0 / 7850.0);
    let ls = 28.0;
    for (direction, from) in [("out", "1400 m"), ("in", "1300 m")] {
        for model in [
            "",
            "\n[model]\nkind = \"distributed\"\nelement_length = \"10 m\"\n",
        ] {
            let lift = if direction == "in" {
                "pickup_height = \"0 m\""
            } else {
                ""
            };
            let text = base(0.0, &trip_table(direction, from, 4, "0.1 m/s", lift))
                .replace(
                    "[friction]\nstatic = 0.30\nkinetic = 0.25\nnormal_force = \"inclination\"",
                    no_friction,
                )
                .replace("loss_factor = 0.0", "loss_factor = 0.1")
                + model;
            let r = trip(&scenario(&text));
            let start: f64 = from.trim_end_matches(" m").parse().unwrap();
            let mut expected = r.stands[0].bit_start_m;
            for (k, pair) in r.stands.windows(2).enumerate() {
                let travel = (pair[1].bit_start_m - pair[0].bit_start_m).abs();
                let (string, half) = if direction == "out" {
                    (start - ls * k as f64, -0.5 * w * ls)
                } else {
                    (start + ls * k as f64, 0.5 * w * ls)
                };
                let hanging = ls * (1.0 + (buoyed_weight_n(string) + half) / ea);
                expected -= if direction == "out" {
                    hanging
                } else {
                    -hanging
                };
                let bit = pair[1].bit_start_m;
                eprintln!(
                    "{direction} {} stand {}: travel - hanging {:.2e} m, bit - expected {:.2e} m",
                    if model.is_empty() {
                        "coarse"
                    } else {
                        "distributed"
                    },
                    pair[0].number,
                    travel - hanging,
                    bit - expected
                );
                assert!(
                    (travel - hanging).abs() < 5e-4 && (bit - expected).abs() < 1e-3,
                    "{direction}{model} stand {}: bit travel {travel} m, hanging stand {hanging} m; \
                     bit {bit} m, expected {expected} m",
                    pair[0].number
                );
            }
        }
    }
}

/// With wall friction (mu_s 0.30, mu_k 0.25, soft string in a 30 deg hole, lumped at the
/// BHA) the string at rest holds what the friction locks in: at most mu_s N more or less
/// tension along the whole string, N = W_b sin I, so the bit sits at most
/// mu_s W_b sin I (L_pipe/EA + L_BHA/EA_BHA) (12 cm at 1400 m) deeper than the
/// frictionless static depth of the same string (pulled up, the friction holds the string
/// stretched, not shortened), and the offset does not add up from stand to stand: the bit
/// after each stand, at rest, is the hanging string's depth (measured from the first
/// stand's start) to between -1 mm and that bound plus 1 mm.
#[test]
fn friction_locks_in_a_bounded_stretch() {
    let ea = 207e9 * PI / 4.0 * (0.1143f64.powi(2) - (3.64f64 * 0.0254).powi(2));
    let ea_bha = 207e9 * PI / 4.0 * (0.1651f64.powi(2) - (2.8125f64 * 0.0254).powi(2));
    let inc = 30f64.to_radians();
    let w = 33.0 * G * (1.0 - 1200.0 / 7850.0) * inc.cos();
    let ls = 28.0;
    let text = base(30.0, &trip_table("out", "1400 m", 7, "0.3 m/s", ""))
        .replace("loss_factor = 0.0", "loss_factor = 0.1");
    let r = trip(&scenario(&text));
    let mut expected = r.stands[0].bit_start_m;
    let mut largest = 0f64;
    for (k, pair) in r.stands.windows(2).enumerate() {
        let string = 1400.0 - ls * k as f64;
        let wb = buoyed_weight_n(string) * inc.cos();
        expected -= ls * (1.0 + (wb - 0.5 * w * ls) / ea);
        let next = string - ls;
        let bound =
            0.30 * buoyed_weight_n(next) * inc.sin() * ((next - 100.0) / ea + 100.0 / ea_bha);
        let off = pair[1].bit_start_m - expected;
        largest = largest.max(off.abs());
        assert!(
            off > -1e-3 && off < bound + 1e-3,
            "stand {}: bit {} m, hanging string {expected} m, off {off} m, bound {bound} m",
            pair[1].number,
            pair[1].bit_start_m
        );
    }
    // The friction did lock something in (the check is not empty).
    eprintln!("largest locked-in offset {largest:.4} m");
    assert!(largest > 0.01, "largest offset {largest} m");
}

/// The trip-out example with `fill_every = "rule"`, by hand. A closed-end stand takes out
/// 28 m x (33/7850 + pi/4 0.0925^2) = 28 x (0.00420382 + 0.00672006) = 0.305869 m3; the
/// level falls in the 8.835 in casing around the 4 1/2 in pipe, pi/4 (0.224409^2 -
/// 0.1143^2) = 0.0292914 m2, by 10.44229 m per stand, a loss of 1260 x 9.80665 x cos 5 deg
/// x 10.44229 = 128 538 Pa. 75 psi is 517 107 Pa: four stands lose 514 152 Pa, a fifth
/// would lose 642 689 Pa, so the rule fills after stands 4, 8, ..., 152 (the next stand
/// would pass 75 psi). At the end the level reaches the collars, whose annulus is
/// pi/4 (0.224409^2 - 0.1651^2) = 0.0181438 m2: after stand 155 the bit is at 155.516 m
/// with 5.516 m of pipe above the BHA, so three unfilled stands (0.917606 m3) would put
/// the level at 5.516 + (0.917606 - 5.516 x 0.0292914)/0.0181438 = 47.185 m, 580 819 Pa:
/// the rule fills after stand 154 as well, and stand 155 ends the trip one stand down,
/// 5.516 + (0.305869 - 0.161568)/0.0181438 = 13.469 m (165 796 Pa), with no fill booked.
/// Every 5 stands would have lost 642 689 Pa: the rule's loss is the lower.
/// Open end, a stand takes out 28 x 0.00420382 = 0.117707 m3 over pi/4 (0.224409^2 -
/// 0.1143^2) + pi/4 0.0925^2 = 0.0360115 m2: 3.268597 m and 40 234 Pa per stand, five
/// stands 201 168 Pa, so the five stands bind and it fills after stands 5, 10, ..., 155.
#[test]
fn fill_rule_fills_before_75_psi_on_the_trip_out_example() {
    use tripsim::trip::plan::FillReason;
    let p = plan(&scenario(TRIP_OUT)).unwrap();
    assert_eq!(
        p.trip.fill,
        tripsim::scenario::trip::TripTankFill::Rule,
        "the example fills by the rule"
    );
    for st in &p.stands[..4] {
        let k = st.number as f64;
        assert!(
            (st.level_drop_m - k * 10.442_29).abs() < 1e-4,
            "stand {}: {} m",
            st.number,
            st.level_drop_m
        );
        assert!((st.level_pressure_loss_pa - k * 128_538.0).abs() < 5.0);
        assert!((st.displaced_volume_m3 - 0.305_869).abs() < 1e-6);
    }
    let fills: Vec<usize> = p
        .stands
        .iter()
        .filter(|st| st.fill_volume_m3 > 0.0)
        .map(|st| st.number)
        .collect();
    let mut by_hand: Vec<usize> = (1..=38).map(|i| 4 * i).collect();
    by_hand.push(154);
    assert_eq!(fills, by_hand);
    assert!(p
        .stands
        .iter()
        .filter(|st| st.fill_volume_m3 > 0.0)
        .all(|st| st.fill_reason == Some(FillReason::RuleLoss)
            && (st.fill_volume_m3 - if st.number == 154 { 2.0 } else { 4.0 } * 0.305_869).abs()
                < 1e-5));
    let worst = p
        .stands
        .iter()
        .map(|st| st.level_pressure_loss_pa)
        .fold(0.0, f64::max);
    assert!((worst - 514_152.0).abs() < 20.0, "{worst}");
    assert!(worst < 517_107.0);
    let last = p.stands.last().unwrap();
    assert_eq!(last.fill_volume_m3, 0.0);
    assert!(
        (last.level_drop_m - 13.469).abs() < 2e-3,
        "{}",
        last.level_drop_m
    );
    // Every 5 stands: the fifth stand's loss is past 75 psi.
    let every5 = plan(&scenario(
        &TRIP_OUT.replace("fill_every = \"rule\"", "fill_every = 5"),
    ))
    .unwrap();
    assert!((every5.stands[4].level_pressure_loss_pa - 642_689.0).abs() < 30.0);
    // Open end: the five stands bind.
    let open = plan(&scenario(
        &TRIP_OUT.replace("end = \"closed\"", "end = \"open\""),
    ))
    .unwrap();
    assert!((open.stands[0].level_drop_m - 3.268_597).abs() < 1e-5);
    let fills: Vec<usize> = open
        .stands
        .iter()
        .filter(|st| st.fill_volume_m3 > 0.0)
        .map(|st| st.number)
        .collect();
    assert_eq!(fills, (1..=31).map(|i| 5 * i).collect::<Vec<_>>());
    assert!(open
        .stands
        .iter()
        .all(|st| st.fill_reason.is_none() || st.fill_reason == Some(FillReason::RuleStands)));
}

/// `fill_every = 3` over four stands: the tank fills after stand 3 and not after stand 4
/// (the hole is not filled there, so no fill is booked), which is left one stand down.
#[test]
fn fill_every_books_a_fill_only_when_the_hole_is_filled() {
    let s = scenario(&base(
        10.0,
        &trip_table("out", "1400 m", 4, "0.5 m/s", "fill_every = 3"),
    ));
    let p = plan(&s).unwrap();
    let v = p.stands[0].displaced_volume_m3;
    assert_eq!(p.stands[2].fill_volume_m3, 3.0 * v);
    assert_eq!(p.stands[3].fill_volume_m3, 0.0);
    assert_eq!(p.stands[3].fill_reason, None);
    assert!((p.stands[3].level_drop_m - p.stands[0].level_drop_m).abs() < 1e-12);
}

/// `fill_every = 1000` on the trip-out example never fills: after j stands the level is
/// down j x 10.44229 m while it is above the BHA, whose top is at 4500 - 28 j - r_j -
/// 150 m, r_j the static stretch recovered by then, (28 j / EA)(W_BHA + w (4350 - 14 j))
/// with EA = 207 GPa x pi/4 (0.1143^2 - 0.0925^2) = 7.3294e8 N, W_BHA = 150 m x 136.59
/// kg/m x g x (1 - 1260/7850) cos 5 deg = 168 034 N, w = 270.64 N/m. After stand 115 the
/// bit is at 4500 - 3220 - 4.00 = 1276.01 m and the 35.175 m3 out of the hole exceed the
/// annulus above the BHA (1126.01 m x 0.0292914 m2) by 2.1927 m3, which puts the level
/// 2.1927/0.0181438 = 120.85 m down the collars' annulus, at 1246.86 m, above the bit.
/// After stand 116 (bit 1247.99 m) the excess is 3.3192 m3, more than the 150 m of
/// collars' annulus hold (2.7216 m3): the annulus above the bit would empty.
/// The plan refuses the trip there, naming `trip.fill_every` and the stand, before
/// anything runs.
#[test]
fn a_fill_that_would_empty_the_annulus_is_refused() {
    let s = scenario(&TRIP_OUT.replace("fill_every = \"rule\"", "fill_every = 1000"));
    let e = plan(&s).unwrap_err();
    assert_eq!(e.key, "trip.fill_every", "{e}");
    assert!(e.reason.starts_with("stand 116:"), "{e}");
    assert!(!e.reason.contains(" -"), "a negative number in: {e}");
    let e = tripsim::trip::workload(&s).unwrap_err();
    assert!(e.to_string().contains("trip.fill_every"), "{e}");
}

/// The plan is the stand sequence the run takes: each stand moves the bit by its length
/// as it hangs, so over the trip out of the example the bit recovers the string's static
/// stretch. Summed in closed form with the tension at each stand's nominal depth,
/// 4500 - 155 x 28 - (155 x 28 / EA)(W_BHA + w (4350 - 155 x 14)) = 4340 - ... =
/// 155.5114 m (EA, W_BHA and w as in the test above); the tension at the stretched depths
/// is lower by at most w x 4.5 m, which moves the sum by at most 155 x 28 x w x 4.5 / EA
/// = 7 mm. From 4494 m to 154 m the same 155 stands would take the bit to 149.52 m, into
/// the 150 m BHA: the plan (and so `check`) refuses it, naming `trip.to` and the stand.
#[test]
fn the_plan_is_the_stand_sequence_the_run_takes() {
    let p = plan(&scenario(TRIP_OUT)).unwrap();
    let end = p.stands.last().unwrap().bit_end_m;
    assert!((end - 155.511_4).abs() < 7e-3, "{end}");
    for pair in p.stands.windows(2) {
        assert_eq!(pair[0].bit_end_m, pair[1].bit_start_m);
    }
    let short = TRIP_OUT
        .replace("# bit_depth = \"4500 m\"", "bit_depth = \"4494 m\"")
        .replace("to = \"160 m\"", "to = \"154 m\"");
    let s = scenario(&short);
    assert_eq!(s.trip.as_ref().unwrap().stands, 155);
    let e = plan(&s).unwrap_err();
    assert_eq!(e.key, "trip.to", "{e}");
    assert!(e.reason.contains("stand 155 of 155"), "{e}");
    assert!(e.reason.contains("at most 154 stands"), "{e}");
    // One stand fewer runs to the plan's depth: the last stands of the run, from 214 m.
    let shorter = short.replace("to = \"154 m\"", "to = \"182 m\"");
    let s = scenario(&shorter);
    assert_eq!(s.trip.as_ref().unwrap().stands, 154);
    let p = plan(&s).unwrap();
    assert!(p.stands.last().unwrap().bit_end_m > 150.0);
    // Running in from 188 m, 154 stands measure exactly the 4500 m hole; the stretch the
    // string takes on (about 4.4 m) would put the bit below it: refused at stand 154.
    let deep = TRIP_IN.replace("bit_depth = \"164 m\"", "bit_depth = \"188 m\"");
    let s = scenario(&deep);
    assert_eq!(s.trip.as_ref().unwrap().stands, 154);
    let e = plan(&s).unwrap_err();
    assert_eq!(e.key, "trip.to", "{e}");
    assert!(e.reason.contains("stand 154 of 154"), "{e}");
}

/// A trip whose trace would pass the rows a trip holds in memory is refused while the
/// scenario is validated, naming the key that makes it long, with readable numbers and
/// saying that `--allow-long` does not lift the bound: a 1e30 s connection (155 stands
/// of at least 1e30 s each), or a 1e-4 s output interval on the example's trip of at
/// least 155 x (90 + 4 + 28/0.7) s = 20 770 s (2.077e8 rows at 1e-4 s, 41 540 at the
/// default 0.5 s).
#[test]
fn a_trace_past_the_memory_bound_is_refused_in_validation() {
    for (key, set, numbers) in [
        (
            "trip.connection_time",
            "connection_time = \"1e30 s\"",
            ["1e30 s", "1.55e32 s"],
        ),
        (
            "trip.output_interval",
            "connection_time = \"90 s\"\noutput_interval = \"1e-4 s\"",
            ["20770 s", "2.077e8 rows"],
        ),
    ] {
        let text = TRIP_OUT
            .replace("output_interval = \"0.5 s\"", "")
            .replace("connection_time = \"90 s\"", set);
        let e = ScenarioFile::from_toml_str(&text).unwrap_err();
        assert_eq!(e.key, key, "{e}");
        for n in numbers {
            assert!(e.reason.contains(n), "{n} not in: {e}");
        }
        assert!(e.reason.contains("--allow-long"), "{e}");
        assert!(
            !e.reason.contains("0000000"),
            "a number of many digits in: {e}"
        );
    }
}

/// Running in, the first stand's connection comes before anything moves: the rows over it
/// show the string at rest in the slips at 1300 m (vertical hole), the block on the hook,
/// the hydrostatic 1200 x 9.80665 x 1300 = 15 298 374 Pa and an EMW of the mud's
/// 1200 kg/m3, not zeros.
#[test]
fn trip_in_rows_before_the_first_stand_carry_the_state_at_rest() {
    let s = scenario(&base(0.0, &trip_table("in", "1300 m", 1, "0.5 m/s", "")));
    let r = trip(&s);
    let tr = &r.trace;
    let before: Vec<usize> = (0..tr.len()).filter(|&i| tr.t_s[i] < 59.0).collect();
    assert!(before.len() > 100, "{} rows", before.len());
    for i in before {
        assert!(tr.slips[i]);
        assert_eq!(tr.bit_depth_m[i], 1300.0, "row {i}");
        assert!(
            (tr.bottom_hole_pressure_pa[i] - 15_298_374.0).abs() < 1.0,
            "row {i}: {}",
            tr.bottom_hole_pressure_pa[i]
        );
        assert!((tr.emw_kg_m3[i] - 1200.0).abs() < 1e-9);
        assert!((tr.hook_load_n[i] - 30_000.0 * G).abs() < 1e-6);
    }
}

/// The work estimate against the steps a trip takes. In a vertical hole with a
/// Newtonian mud (no wall friction, no gel, no yield stress) nothing holds the
/// distributed string below the slips: it rings through each 300 s connection and no rest
/// is stepped over, so every connection is stepped to its end; the estimate counts them
/// (before, it counted 10 s of settling per connection, about 82 s of the 372 s stepped
/// per stand: 4.6 times low). The steps are then known but for the wait for the top to
/// stop (the estimate takes half its 15 s bound), a few seconds in 372 s per stand: within
/// 5 %. In the same hole inclined 30 deg the wall's static friction brings the string to
/// rest and the connections are stepped over: the estimate counts 10 s of settling and
/// the whole wait, so it is high, never low.
#[test]
fn workload_counts_the_rests_a_string_cannot_be_held_through() {
    for (inclination, low, high) in [(0.0, 0.95, 1.05), (30.0, 0.5, 1.0)] {
        let text = base(
            inclination,
            &trip_table("out", "400 m", 2, "0.5 m/s", "output_interval = \"1 s\""),
        )
        .replace("connection_time = \"60 s\"", "connection_time = \"300 s\"")
            + "\n[model]\nkind = \"distributed\"\nelement_length = \"10 m\"\n";
        let s = scenario(&text);
        let w = tripsim::trip::workload(&s).unwrap();
        let r = trip(&s);
        let ratio = r.summary.steps as f64 / w.steps;
        eprintln!(
            "inclination {inclination} deg: {} steps, estimate {:.0}, ratio {ratio:.3}, rest skipped {} s",
            r.summary.steps, w.steps, r.summary.rest_skipped_s
        );
        assert!(ratio > low && ratio <= high, "ratio {ratio}");
    }
}

/// The window belongs to the open hole below the shoe (1300 m), not to the bit. Three
/// stands out from 1330 m, the hole filled continuously (no level drop): once the bit is
/// inside the casing the least pore margin is at the shoe, and it is the shoe's
/// hydrostatic overbalance less the stand's largest swab at the bit (all of it acts
/// below the bit). By hand: (1200 - 8.6 x 119.826427) = 169.4927 kg/m3 x 9.80665 x
/// 1300 m x cos 5 deg = 2 152 580 Pa.
#[test]
fn window_is_checked_at_the_shoe_with_the_bit_in_casing() {
    let text = base(
        5.0,
        &trip_table(
            "out",
            "1330 m",
            3,
            "0.8 m/s",
            "fill_every = \"continuous\"",
        ),
    )
    .replace(
        "hole_diameter = \"8.5 in\"\n",
        "hole_diameter = \"8.5 in\"\ncasing_inner_diameter = \"8.835 in\"\ncasing_shoe_depth = \"1300 m\"\n",
    );
    let r = trip(&scenario(&text));
    let overbalance_at_shoe = 2_152_580.1;
    let last = r.stands.last().unwrap();
    assert!(last.bit_start_m < 1300.0, "{}", last.bit_start_m);
    assert_eq!(last.pore_critical_depth_m, Some(1300.0));
    let tvd = last.pore_critical_tvd_m.unwrap();
    assert!((tvd - 1300.0 * 5f64.to_radians().cos()).abs() < 1e-9);
    let margin = last.min_pore_margin_pa.unwrap();
    assert!(
        (margin - (overbalance_at_shoe - last.max_swab_pa)).abs() < 1.0,
        "{margin} vs {} - {}",
        overbalance_at_shoe,
        last.max_swab_pa
    );
    // The fracture side, least at the shoe too with the bit above it.
    assert_eq!(last.fracture_critical_depth_m, Some(1300.0));
    // The summary's least margin is one of the stands', with its depth.
    let worst = r.summary.min_pore_margin.unwrap();
    let least = r
        .stands
        .iter()
        .map(|s| s.min_pore_margin_pa.unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(worst.value_pa, least);
    assert!(worst.depth_m >= 1300.0 && worst.depth_m <= 1500.0);
}
