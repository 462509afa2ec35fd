//! The window verdict of a single pull (`tripsim run`): the annulus pressure against pore +
//! margin and fracture - margin at every depth of the exposed open hole (casing shoe to
//! hole depth), tracked at every instant of both models. docs/validation.md lists each
//! check with its numbers.

use tripsim::mud::envelope::Verdict;
use tripsim::scenario::{ModelKind, Scenario};
use tripsim::sim::event_driven::RunOptions;
use tripsim::sim::event_driven::TwoMassSimulator;
use tripsim::sim::explicit::Simulator;
use tripsim::sim::recorder::{Instant, Recorder};
use tripsim::sim::results::DistributedSettings;
use tripsim::sim::results::{window_tracker, Summary};
use tripsim::study::run::{run, Run};
use tripsim::units::PPG_KG_M3;
use tripsim::GRAVITY_M_S2;

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

fn paper_with(text: &str, sets: &[&str]) -> Scenario {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Scenario::from_toml_str_with_overrides(text, &sets).expect("valid scenario")
}

/// The summary of a run of `s` with the model `kind` names.
fn summary_of(s: &Scenario) -> Summary {
    match run(s).expect("the run succeeds") {
        Run::TwoMass(r) => r.summary,
        Run::Distributed(d) => d.summary.run,
    }
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tolerance {tol})");
}

/// The bit at 2900 m, inside the casing (shoe at 3000 m): every exposed depth lies below
/// the bit and takes the whole pressure change at the bit, so the least pore margin is the
/// least hydrostatic overbalance of the open hole, at the shoe (the mud's 1260 kg/m3
/// exceeds pore + margin, 9.9 ppg, so the overbalance grows with depth), less the run's
/// largest swab; the largest fracture excess is the shoe's underbalance to fracture -
/// margin with the largest surge added. By hand (1 ppg = 119.826427 kg/m3,
/// g = 9.80665 m/s2): shoe TVD 3000 cos 5 deg = 2988.584 m; overbalance (1260 - 9.9 x
/// 119.826427) x 9.80665 x 2988.584 = 73.7184 x 9.80665 x 2988.584 = 2 160 537.8 Pa;
/// fracture - margin 14.2 ppg: (1701.535 - 1260) x 9.80665 x 2988.584 = 12 940 514.8 Pa.
/// The old check at the bit (TVD 2888.96 m, overbalance 2 088 509 Pa) did not see the
/// shoe. For both models.
#[test]
fn bit_in_casing_is_critical_at_the_shoe_by_the_largest_swab() {
    for kind in ["two-mass", "distributed"] {
        let s = paper_with(
            PAPER,
            &[
                "well.bit_depth=\"2900 m\"",
                "solver.duration=\"10 s\"",
                &format!("model.kind=\"{kind}\""),
                // The steady tables: the pressure change at the bit shared over the open
                // hole; the transient mud's verdict from every cell is pressure_everywhere.rs.
                "mud.transient=false",
            ],
        );
        let m = summary_of(&s);
        assert!(m.max_swab_pressure_pa > 1e5, "{kind}: the pull swabs");
        let pore = m.min_pore_margin_pa.expect("pore edge given");
        close(pore, 2_160_537.8 - m.max_swab_pressure_pa, 0.5, kind);
        assert_eq!(m.pore_critical_depth_m, Some(3000.0), "{kind}");
        close(m.pore_critical_tvd_m.unwrap(), 2988.584, 1e-3, kind);
        let excess = m.max_fracture_excess_pa.expect("fracture edge given");
        close(excess, m.max_surge_pressure_pa - 12_940_514.8, 0.5, kind);
        assert_eq!(m.fracture_critical_depth_m, Some(3000.0), "{kind}");
        assert_eq!(m.window_verdict, Some(Verdict::Inside), "{kind}");
        assert_eq!(m.window_share_speed_m_s, Some(0.7), "{kind}");
        let t = m.min_pore_margin_time_s.unwrap();
        assert!(t > 1.0 && t <= 10.0, "{kind}: the swab's instant {t}");
    }
}

/// A pore and fracture profile with an over-pressured zone at 3700 m TVD (pore 10.0 ppg
/// there, 9.0 ppg at 2900 m, 9.6 ppg at 4490 m; fracture 14.5, 15.0, 15.5 ppg), the bit
/// at 2900 m in the casing (whole swab on the open hole). The margins are linear between
/// the shoe, the rows and the hole depth: by hand (pressures linear in TVD between rows,
/// trip margin 0.3 ppg = 35.948 kg/m3):
/// - at 3700 m TVD: hydrostatic 1260 x 9.80665 x 3700 = 45 718 602.3 Pa; pore + margin
///   10.3 x 119.826427 x 9.80665 x 3700 = 44 782 902.2 Pa: overbalance 935 700.1 Pa;
/// - at the shoe (2988.584 m TVD): pore 32 088 292.9 + margin 1 053 561.8 = 33 141 854.7;
///   hydrostatic 36 928 077.7: overbalance 3 786 223.0 Pa;
/// - at the hole depth (4482.876 m TVD): overbalance 3 225 124.0 Pa.
///
/// The zone is critical, at 3700 / cos 5 deg = 3714.133 m MD, and a swab above
/// 935.7 kPa takes the annulus below pore + margin there: the verdict is "below". The
/// fracture side is least at the shoe: the fracture pressure there, linear between the
/// rows' 14.5 ppg at 2900 m (49 412 779.8 Pa) and 15.0 ppg at 3700 m (65 217 818.8 Pa),
/// is 51 162 873.6 Pa; less the margin 1 053 561.8 and the hydrostatic 36 928 077.7:
/// 13 181 234.1 Pa.
#[test]
fn pressure_profile_zone_is_critical_by_the_largest_swab() {
    let text = PAPER
        .lines()
        .filter(|l| !l.starts_with("pore_pressure") && !l.starts_with("fracture_pressure"))
        .collect::<Vec<_>>()
        .join("\n")
        + r#"
[[well.pressure_profile]]
tvd = "2900 m"
pore = "9.0 ppg"
fracture = "14.5 ppg"
[[well.pressure_profile]]
tvd = "3700 m"
pore = "10.0 ppg"
fracture = "15.0 ppg"
[[well.pressure_profile]]
tvd = "4490 m"
pore = "9.6 ppg"
fracture = "15.5 ppg"
"#;
    for kind in ["two-mass", "distributed"] {
        let s = paper_with(
            &text,
            &[
                "well.bit_depth=\"2900 m\"",
                "solver.duration=\"10 s\"",
                &format!("model.kind=\"{kind}\""),
                // The steady tables: the pressure change at the bit shared over the open
                // hole; the transient mud's verdict from every cell is pressure_everywhere.rs.
                "mud.transient=false",
            ],
        );
        assert!(s.well.pore_pressure_emw_kg_m3.is_none());
        let m = summary_of(&s);
        assert!(
            m.max_swab_pressure_pa > 935_700.1,
            "{kind}: the swab breaks it"
        );
        close(
            m.min_pore_margin_pa.unwrap(),
            935_700.1 - m.max_swab_pressure_pa,
            0.5,
            kind,
        );
        close(m.pore_critical_depth_m.unwrap(), 3714.133, 1e-3, kind);
        close(m.pore_critical_tvd_m.unwrap(), 3700.0, 1e-6, kind);
        assert_eq!(
            m.window_verdict,
            Some(Verdict::BelowPorePlusMargin),
            "{kind}"
        );
        close(
            m.max_fracture_excess_pa.unwrap(),
            m.max_surge_pressure_pa - 13_181_234.1,
            0.5,
            kind,
        );
        assert_eq!(m.fracture_critical_depth_m, Some(3000.0), "{kind}");
    }
}

/// Every instant a simulator hands out: time, bit displacement, pressure change at the bit.
#[derive(Default)]
struct Instants(Vec<(f64, f64, f64)>);

impl Instants {
    fn take(&mut self, i: &Instant) {
        self.0.push((
            i.t_s,
            i.y_m,
            i.friction_pressure_pa + i.inertial_pressure_pa,
        ));
    }
}

impl Recorder<TwoMassSimulator> for Instants {
    fn record(&mut self, _: &TwoMassSimulator, i: &Instant) {
        self.take(i);
    }
}

impl Recorder<Simulator> for Instants {
    fn record(&mut self, _: &Simulator, i: &Instant) {
        self.take(i);
    }
}

/// The least pore margin over `instants` and a 0.5 m grid of the open hole 3000-4500 m,
/// the edges written out: pore + margin 9.9 ppg times g TVD, the annulus pressure
/// rho g TVD + S dp (S = 1 below the bit, the run's share above it). Returns (margin, time,
/// depth) and the grid's largest margin slope between neighbours, Pa/m.
fn brute_force(s: &Scenario, instants: &[(f64, f64, f64)]) -> ((f64, f64, f64), f64) {
    let w = window_tracker(s.system());
    let cos = 5f64.to_radians().cos();
    let edge_per_m = 9.9 * PPG_KG_M3 * GRAVITY_M_S2 * cos;
    let hydro_per_m = 1260.0 * GRAVITY_M_S2 * cos;
    let mut best = (f64::INFINITY, 0.0, 0.0);
    let mut slope: f64 = 0.0;
    for &(t, y, dp) in instants {
        let bit = 4500.0 - y;
        let mut last: Option<f64> = None;
        for k in 0..=3000 {
            let z = 3000.0 + 0.5 * k as f64;
            let p = hydro_per_m * z + w.share.at(bit - z) * dp;
            let m = p - edge_per_m * z;
            if let Some(l) = last {
                slope = slope.max((m - l).abs() / 0.5);
            }
            last = Some(m);
            if m < best.0 {
                best = (m, t, z);
            }
        }
    }
    (best, slope)
}

/// The default case (bit on bottom at 4500 m, shoe at 3000 m): the least pore margin of
/// the run is the least over every solver instant (the two-mass samples, refined extremes
/// and switching instants; each distributed step) and every exposed depth: checked against
/// a 0.5 m grid of the open hole at every instant. The tracker's value, exact at the
/// breakpoints, lies at or below the grid's least and within a quarter metre's slope of it
/// (the nearest grid point to any breakpoint is at most 0.25 m away). 10 s cover the
/// breakaway and the ramp, where the swab is largest.
#[test]
fn default_case_margin_is_the_least_over_every_instant_and_depth() {
    for kind in ["two-mass", "distributed"] {
        let s = paper_with(
            PAPER,
            &[
                "solver.duration=\"10 s\"",
                &format!("model.kind=\"{kind}\""),
                // The steady tables: the pressure change at the bit shared over the open
                // hole; the transient mud's verdict from every cell is pressure_everywhere.rs.
                "mud.transient=false",
            ],
        );
        let m = summary_of(&s);
        let mut rec = Instants::default();
        match &s.model {
            ModelKind::TwoMass => {
                let mut sim =
                    TwoMassSimulator::new(s.two_mass(), &s.solver, RunOptions::default()).unwrap();
                sim.advance(s.solver.duration_s, &mut rec).unwrap();
            }
            ModelKind::Distributed {
                mesh,
                mass,
                time_step_s,
            } => {
                let settings = DistributedSettings {
                    mesh: *mesh,
                    mass_model: *mass,
                    time_step_s: *time_step_s,
                };
                let dt_out = s.solver.output_interval_s;
                let (mut sim, _) =
                    tripsim::sim::distributed_run::simulator(s.system(), &settings, dt_out)
                        .unwrap();
                let n_out = (s.solver.duration_s / dt_out * (1.0 + 1e-12)).floor();
                let dt = sim.time_step_s();
                let last = (n_out * dt_out / dt * (1.0 - 1e-12)).ceil() * dt;
                sim.advance(last, &mut rec).unwrap();
            }
        }
        assert!(rec.0.len() > 100, "{kind}: {} instants", rec.0.len());
        let ((grid, t_grid, z_grid), slope) = brute_force(&s, &rec.0);
        let tracked = m.min_pore_margin_pa.unwrap();
        assert!(
            tracked <= grid + 1e-6,
            "{kind}: {tracked} above the grid's {grid}"
        );
        assert!(
            grid - tracked <= 0.25 * slope,
            "{kind}: {tracked} vs grid {grid} (slope {slope} Pa/m)"
        );
        let z = m.pore_critical_depth_m.unwrap();
        assert!((3000.0..=4500.0).contains(&z), "{kind}: {z}");
        eprintln!(
            "{kind}: least pore margin {tracked:.1} Pa at {:.4} s, {z:.3} m; grid {grid:.1} Pa at \
             {t_grid:.4} s, {z_grid:.1} m; max swab {:.1} Pa",
            m.min_pore_margin_time_s.unwrap(),
            m.max_swab_pressure_pa
        );
        // The window is stricter than the bit alone: the bit is one of its depths.
        assert_eq!(m.window_verdict, Some(Verdict::Inside), "{kind}");
    }
}

/// A prescribed hook force commands no speed: the bit's pressure change is spread with
/// the gel-breaking drops' share, 4 tau_g L / dD per section. The force-ramp example has
/// the paper's annulus: at the shoe, 1500 m above the bit, the share is
/// 27 245.729 / 43 485.887 = 0.626542 (casing 3000 m / 0.110109 m of 3000 / 0.110109 +
/// 1350 / 0.1016 + 150 / 0.0508 m, the hand calculation of the formation module's test).
#[test]
fn force_hoist_spreads_the_change_as_the_gel_breaks() {
    let s = Scenario::from_toml_str(include_str!("../../../examples/force-ramp.toml")).unwrap();
    let w = window_tracker(s.system());
    assert_eq!(w.share_speed_m_s, None);
    close(w.share.at(1500.0), 0.626_542, 1e-6, "share at the shoe");
    let m = summary_of(&s);
    assert_eq!(m.window_share_speed_m_s, None);
    assert!(m.window_verdict.is_some());
    // The pore margin lies between the open hole's least overbalance at rest less the
    // whole swab and the shoe's overbalance at rest (the shoe TVD 2988.584 m: 2 160 537.8
    // Pa, the least of the open hole).
    let pore = m.min_pore_margin_pa.unwrap();
    assert!(pore <= 2_160_537.8 && pore >= 2_160_537.8 - m.max_swab_pressure_pa - 0.5);
}
