//! Properties that hold for any valid scenario: the run succeeds, energy balances, a stuck
//! body does not creep, and dissipation is never negative.

use proptest::prelude::*;
use tripsim::rheology::Rheology;
use tripsim::scenario::{HoistInput, Scenario};
use tripsim::simulation::simulate;

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

#[derive(Debug, Clone)]
struct Case {
    speed: f64,
    ramp: f64,
    mu_s: f64,
    kinetic_ratio: f64,
    gel: f64,
    yield_point: f64,
    pv: f64,
    eta: f64,
    guide_normal: f64,
    inclination_deg: f64,
    viscous: f64,
}

prop_compose! {
    fn case()(
        speed in prop_oneof![-1.2..-0.1f64, 0.1..1.5f64],
        ramp in 0.3..6.0f64,
        mu_s in 0.0..0.6f64,
        kinetic_ratio in 0.5..1.0f64,
        gel in 0.0..15.0f64,
        yield_point in 0.0..8.0f64,
        pv in 0.0..0.04f64,
        eta in 0.0..0.05f64,
        guide_normal in 0.0..5e4f64,
        inclination_deg in 0.0..60.0f64,
        viscous in 0.0..2e4f64,
    ) -> Case {
        Case { speed, ramp, mu_s, kinetic_ratio, gel, yield_point, pv, eta, guide_normal, inclination_deg, viscous }
    }
}

fn scenario(c: &Case) -> Scenario {
    let mut s = Scenario::from_toml_str(PAPER).unwrap();
    s.hoist = HoistInput::BlockSpeed {
        start_s: 1.0,
        speed_m_s: c.speed,
        ramp_up_s: c.ramp,
        ramp_down_s: c.ramp,
        travel_m: 20.0,
    };
    s.friction.static_coefficient = c.mu_s;
    s.friction.kinetic_coefficient = c.mu_s * c.kinetic_ratio;
    s.mud.gel_strength_pa = c.gel;
    s.mud.rheology = Rheology::Bingham {
        plastic_viscosity_pa_s: c.pv,
        yield_point_pa: c.yield_point,
    };
    s.damping.loss_factor = c.eta;
    s.damping.viscous_coefficient_n_s_m = c.viscous;
    s.rig.guide_normal_force_n = c.guide_normal;
    s.well.inclination_rad = c.inclination_deg.to_radians();
    s.solver.duration_s = 50.0;
    s.solver.output_interval_s = 0.02;
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn any_trip_balances_energy_and_sticks_without_creep(c in case()) {
        let s = scenario(&c);
        let sim = simulate(&s, &mut |_| {}).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let m = &sim.summary;
        let scale = m.energy_input_j.abs() + m.energy_dissipated_j + 1.0;
        prop_assert!(m.energy_balance_error_j.abs() < 1e-8 * scale, "balance {} of {}", m.energy_balance_error_j, scale);
        prop_assert!(m.energy_dissipated_j >= -1e-9 * scale);
        let tr = &sim.trace;
        for i in 1..tr.len() {
            if tr.bha_stuck[i] {
                prop_assert_eq!(tr.vy_m_s[i], 0.0);
                if tr.bha_stuck[i - 1] {
                    prop_assert_eq!(tr.y_m[i], tr.y_m[i - 1], "BHA crept while stuck at {}", tr.t_s[i]);
                }
            }
            if tr.top_stuck[i] {
                prop_assert_eq!(tr.vx_m_s[i], 0.0);
                if tr.top_stuck[i - 1] {
                    prop_assert_eq!(tr.x_m[i], tr.x_m[i - 1]);
                }
            }
            prop_assert!(tr.x_m[i].is_finite() && tr.hook_load_n[i].is_finite());
        }
        // The string went where it was sent.
        prop_assert!((m.final_x_m.signum() - c.speed.signum()).abs() < 1e-12);
    }
}
