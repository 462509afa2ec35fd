//! The window from the pressure at every open-hole depth with the transient mud model
//! (`mud.transient = true`): the run's verdict takes the pressure of every annulus cell
//! below the shoe at every step; the shoe's and the hole bottom's pressures and the
//! flowline's flow of every instant. docs/validation.md lists each check with its
//! numbers; each test prints what it obtained.

use tripsim::mud::envelope::Verdict;
use tripsim::mud::window::WindowTracker;
use tripsim::scenario::Scenario;
use tripsim::sim::distributed_run::simulator;
use tripsim::sim::explicit::record::StandardRecorder;
use tripsim::sim::explicit::Simulator;
use tripsim::sim::recorder::{Instant, Recorder};
use tripsim::sim::results::{window_tracker, DistributedSettings};
use tripsim::study::run::{run, Run};
use tripsim::units::PPG_KG_M3;
use tripsim::GRAVITY_M_S2;

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

fn paper_with(sets: &[&str]) -> Scenario {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Scenario::from_toml_str_with_overrides(PAPER, &sets).expect("valid scenario")
}

/// The least margins by brute force over every annulus cell of the open hole at every
/// step, the edges by hand from the paper's constant EMWs (pore 9.6 ppg + 0.3 ppg margin,
/// fracture 14.5 ppg - 0.3 ppg, times g TVD), beside the library's recorder; and the old
/// check (the bit's pressure change spread by the steady share) fed the same instants.
struct Check {
    inner: StandardRecorder,
    old: WindowTracker,
    /// (margin, time, depth) of the least pore margin and the least fracture margin.
    pore: (f64, f64, f64),
    fracture: (f64, f64, f64),
    steps: usize,
}

impl Recorder<Simulator> for Check {
    fn record(&mut self, sim: &Simulator, i: &Instant) {
        Recorder::record(&mut self.inner, sim, i);
        self.old.update(
            i.t_s,
            i.y_m,
            i.friction_pressure_pa + i.inertial_pressure_pa,
        );
        let tm = sim.transient_mud().expect("mud.transient is on");
        let cells = tm.annulus_cells();
        let cos_i = 5f64.to_radians().cos();
        for k in 0..cells.count {
            let z = (k as f64 + 0.5) * cells.dz;
            if !(3000.0..=4500.0).contains(&z) {
                continue;
            }
            let g_tvd = GRAVITY_M_S2 * z * cos_i;
            let p = tm.annulus_cell_pressure_pa(k).0;
            let pore = p - 9.9 * PPG_KG_M3 * g_tvd;
            let fracture = 14.2 * PPG_KG_M3 * g_tvd - p;
            if pore < self.pore.0 {
                self.pore = (pore, i.t_s, z);
            }
            if fracture < self.fracture.0 {
                self.fracture = (fracture, i.t_s, z);
            }
        }
        self.steps += 1;
    }
}

/// The default pull (bit on bottom at 4500 m, shoe at 3000 m, 0.7 m/s) with the transient
/// mud over 15 s: the run's least pore margin and least fracture margin, their times and
/// depths are those of the brute-force scan of every open-hole cell at every step
/// (the same pressures, the edges by hand): equal to 1e-6 Pa, the same instant and cell.
/// The old check, the bit's swab spread along the annulus by the steady model's share, is
/// printed beside it: it puts the critical depth at the bit with the bit's whole swab,
/// where the waves' pressure differs.
#[test]
fn the_run_verdict_is_the_least_margin_of_every_cell_at_every_step() {
    let s = paper_with(&[
        "model.kind=\"distributed\"",
        "mud.transient=true",
        "solver.duration=\"15 s\"",
        "solver.output_interval=\"0.1 s\"",
    ]);
    let (mut sim, _) = simulator(s.system(), &DistributedSettings::default(), 0.1).unwrap();
    let statics = sim.model().element_static_force_n.clone();
    let mut inner = StandardRecorder::at_interval(0.1, 1, &statics);
    inner.track_window(window_tracker(s.system()));
    let inf = (f64::INFINITY, 0.0, 0.0);
    let mut check = Check {
        inner,
        old: window_tracker(s.system()),
        pore: inf,
        fracture: inf,
        steps: 0,
    };
    sim.advance(15.0, &mut check).unwrap();
    let w = check
        .inner
        .record()
        .extremes
        .window
        .clone()
        .expect("window tracked");
    let pore = w.least_pore.unwrap();
    let fracture = w.least_fracture.unwrap();
    let old = check.old.least_pore.unwrap();
    eprintln!(
        "{} steps: least pore margin {:.1} Pa at {:.3} s, {:.2} m (brute force {:.1} Pa at \
         {:.3} s, {:.2} m); least fracture margin {:.1} Pa at {:.2} m; the old share check \
         {:.1} Pa at {:.3} s, {:.2} m",
        check.steps,
        pore.critical.margin_pa,
        pore.t_s,
        pore.critical.depth_m,
        check.pore.0,
        check.pore.1,
        check.pore.2,
        fracture.critical.margin_pa,
        fracture.critical.depth_m,
        old.critical.margin_pa,
        old.t_s,
        old.critical.depth_m,
    );
    assert!(check.steps > 7000, "every step seen: {}", check.steps);
    assert!((pore.critical.margin_pa - check.pore.0).abs() < 1e-6);
    assert_eq!(pore.t_s, check.pore.1);
    assert!((pore.critical.depth_m - check.pore.2).abs() < 1e-9);
    assert!((fracture.critical.margin_pa - check.fracture.0).abs() < 1e-6);
    assert_eq!(fracture.t_s, check.fracture.1);
    assert!((fracture.critical.depth_m - check.fracture.2).abs() < 1e-9);
    // With the cells the share is not used.
    assert_eq!(w.share_speed_m_s, None);
    // The pull swabs: the least pore margin is below the rest's by more than 100 kPa.
    let rest = (1260.0 - 9.9 * PPG_KG_M3) * GRAVITY_M_S2 * 3000.0 * 5f64.to_radians().cos();
    assert!(pore.critical.margin_pa < rest - 1e5, "{pore:?} {rest}");
}

/// A stiff mud (`mud.sound_speed = 1e7 m/s`: K = rho c^2 = 1.26e17 Pa, so that the
/// column's compression (rho g z)^2 / (2K) is below 0.02 Pa) at rest (the hoist starts
/// after the run's 1 s), and a pore profile with one over-pressured zone: pore 9.0 ppg at
/// 2980 m TVD, 11.0 ppg at 3500 m, 9.0 ppg at 4000 m and 4490 m (fracture 15 ppg). Only
/// near 3500 m TVD does pore + 0.3 ppg exceed the mud's 1260 kg/m3. The annulus cells of
/// the paper's 10 m mesh are 4500/421 = 10.68884 m long; 3500 m TVD is 3513.369 m MD
/// (cos 5 deg = 0.9961947), between the centres of cells 328 (3511.283 m MD, 3497.921 m
/// TVD) and 329 (3521.971 m, 3508.569 m). By hand (1 ppg = 119.826427 kg/m3, g =
/// 9.80665 m/s2), the edge linear in TVD between the rows, plus 0.3 ppg x TVD:
/// - cell 328: 9.0 x 2980 + (11.0 x 3500 - 9.0 x 2980) x 517.921/520 + 0.3 x 3497.921
///   = 39 502.68 ppg m = 46 419 437.6 Pa; the mud 1260 x 9.80665 x 3497.921 =
///   43 221 639.7 Pa: margin -3 197 798.0 Pa;
/// - cell 329: 11.0 x 3500 - 2 x 3500 x 8.569/500 + 0.3 x 3508.569 = 39 509.72 ppg m =
///   46 427 712.1 Pa; mud 43 353 212.4 Pa: margin -3 074 499.7 Pa;
/// - cell 327 (3487.273 m TVD): -3 044 564.4 Pa.
///
/// Cell 328 is critical; the shoe (3000 m MD) keeps a positive margin. The old check
/// evaluates at the profile's rows, 3513.369 m, not a cell.
#[test]
fn only_the_over_pressured_depth_breaks_the_window_at_rest() {
    let toml = PAPER
        .replace("pore_pressure = \"9.6 ppg\"", "")
        .replace("fracture_pressure = \"14.5 ppg\"", "")
        + r#"
[[well.pressure_profile]]
tvd = "2980 m"
pore = "9.0 ppg"
fracture = "15 ppg"
[[well.pressure_profile]]
tvd = "3500 m"
pore = "11.0 ppg"
fracture = "15 ppg"
[[well.pressure_profile]]
tvd = "4000 m"
pore = "9.0 ppg"
fracture = "15 ppg"
[[well.pressure_profile]]
tvd = "4490 m"
pore = "9.0 ppg"
fracture = "15 ppg"
"#;
    let sets: Vec<String> = [
        "model.kind=\"distributed\"",
        "mud.transient=true",
        // 421 cells of 4500/421 m (ceil(4500/10.69)), the hand arithmetic's cells.
        "mud.cell_length=\"10.69 m\"",
        "mud.sound_speed=\"1e7 m/s\"",
        "hoist.start=\"5 s\"",
        "solver.duration=\"1 s\"",
        "solver.output_interval=\"0.1 s\"",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let s = Scenario::from_toml_str_with_overrides(&toml, &sets).expect("valid scenario");
    let Run::Distributed(d) = run(&s).unwrap() else {
        panic!("distributed")
    };
    let m = &d.summary.run;
    eprintln!(
        "at rest: least pore margin {:?} Pa at {:?} m MD ({:?} m TVD), verdict {:?}",
        m.min_pore_margin_pa, m.pore_critical_depth_m, m.pore_critical_tvd_m, m.window_verdict
    );
    assert_eq!(m.window_verdict, Some(Verdict::BelowPorePlusMargin));
    let z = m.pore_critical_depth_m.unwrap();
    assert!((z - 328.5 * 4500.0 / 421.0).abs() < 1e-9, "{z}");
    let margin = m.min_pore_margin_pa.unwrap();
    assert!((margin + 3_197_798.0).abs() < 1.0, "{margin}");
    // The fracture side is far (15 ppg less the margin, 4.2 ppg above the mud).
    assert!(m.max_fracture_excess_pa.unwrap() < -1e7);
}

/// At rest (the hoist starts after the run) with the stiff mud, the traces' shoe and
/// hole-bottom pressures are the static rho g TVD (1260 x 9.80665 x 3000 cos 5 deg =
/// 36 928 077.7 Pa; x 4500 cos 5 deg = 55 392 116.6 Pa) to 1e-9 of it (the column's
/// compression is 2e-10 of it) on every row, and the flowline carries nothing.
#[test]
fn shoe_and_bottom_pressure_at_rest_are_the_static_column() {
    let s = paper_with(&[
        "model.kind=\"distributed\"",
        "mud.transient=true",
        // 421 cells of 4500/421 m (ceil(4500/10.69)), the hand arithmetic's cells.
        "mud.cell_length=\"10.69 m\"",
        "mud.sound_speed=\"1e7 m/s\"",
        "hoist.start=\"5 s\"",
        "solver.duration=\"1 s\"",
        "solver.output_interval=\"0.1 s\"",
    ]);
    let Run::Distributed(d) = run(&s).unwrap() else {
        panic!("distributed")
    };
    let cos_i = 5f64.to_radians().cos();
    let shoe = 1260.0 * GRAVITY_M_S2 * 3000.0 * cos_i;
    let bottom = 1260.0 * GRAVITY_M_S2 * 4500.0 * cos_i;
    let tr = &d.trace;
    assert_eq!(tr.shoe_pressure_pa.len(), tr.t_s.len());
    eprintln!(
        "shoe {} Pa (by hand {shoe}), bottom {} Pa (by hand {bottom})",
        tr.shoe_pressure_pa[5], tr.hole_bottom_pressure_pa[5]
    );
    for k in 0..tr.len() {
        assert!((tr.shoe_pressure_pa[k] / shoe - 1.0).abs() < 1e-9, "{k}");
        assert!(
            (tr.hole_bottom_pressure_pa[k] / bottom - 1.0).abs() < 1e-9,
            "{k}"
        );
        assert!(tr.flowline_flow_m3_s[k].abs() < 1e-12, "{k}");
    }
    let map = d.annulus.as_ref().expect("the annulus map");
    assert_eq!(map.times_s, tr.t_s);
    assert_eq!(map.depths_m.len(), 421);
}
