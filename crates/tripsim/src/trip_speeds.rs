//! Steady surge and swab of a trip, and the safe trip-speed envelope.
//!
//! Pulling lowers the bottom-hole pressure by the swab pressure, running in raises it by
//! the surge pressure. The pressure must stay above the pore pressure (else the well
//! flows: a kick) and below the fracture pressure (else mud is lost), each with a trip
//! margin. For each bit depth the envelope is the highest steady pipe speed in each
//! direction that keeps the bottom-hole pressure inside that window.

use crate::geometry::annular_sections;
use crate::scenario::{Scenario, ScenarioError};
use crate::swab::{SectionReport, SwabModel};
use crate::GRAVITY_M_S2;
use serde::Serialize;

/// Highest speed the envelope searches, m/s (about 2000 ft/min, beyond any trip).
pub const SPEED_CAP_M_S: f64 = 10.0;

/// Steady surge or swab of the whole string at one pipe speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SteadySwab {
    /// Pipe speed, up positive (pulling out).
    pub speed_m_s: f64,
    pub bit_depth_m: f64,
    pub true_vertical_depth_m: f64,
    /// Frictional pressure change at the bit: negative swab, positive surge.
    pub pressure_change_pa: f64,
    pub hydrostatic_pressure_pa: f64,
    pub bottom_hole_pressure_pa: f64,
    pub equivalent_mud_weight_kg_m3: f64,
    pub sections: Vec<SectionReport>,
}

/// The swab model of the scenario's string with the bit at `bit_depth_m` (the same
/// string shortened at the top).
fn model_at(s: &Scenario, bit_depth_m: f64) -> SwabModel {
    let mut at = s.clone();
    at.well.depth_m = bit_depth_m;
    SwabModel::new(&annular_sections(&at), &s.mud.swab_settings(s.string.end))
}

fn hydrostatic_pa(s: &Scenario, tvd_m: f64) -> f64 {
    s.mud.density_kg_m3 * GRAVITY_M_S2 * tvd_m
}

/// Surge or swab of the scenario's string, bit at the well depth, moving steadily at
/// `speed_m_s` (up positive).
pub fn steady_swab(s: &Scenario, speed_m_s: f64) -> SteadySwab {
    let model = model_at(s, s.well.depth_m);
    let tvd = s.well.true_vertical_depth_m(s.well.depth_m);
    let dp = model.pressure_pa(speed_m_s);
    let hydrostatic = hydrostatic_pa(s, tvd);
    let bhp = hydrostatic + dp;
    SteadySwab {
        speed_m_s,
        bit_depth_m: s.well.depth_m,
        true_vertical_depth_m: tvd,
        pressure_change_pa: dp,
        hydrostatic_pressure_pa: hydrostatic,
        bottom_hole_pressure_pa: bhp,
        equivalent_mud_weight_kg_m3: bhp / (GRAVITY_M_S2 * tvd),
        sections: model.sections_report(speed_m_s),
    }
}

/// Whether a direction's limit was found, or why not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Limit {
    /// The speed at which the bottom-hole pressure reaches the window's edge.
    Found,
    /// Even the slowest motion breaks the window (the mud's yield stress alone, or no
    /// window left at rest).
    NoSafeSpeed,
    /// Safe up to the search cap [`SPEED_CAP_M_S`].
    Capped,
}

/// One bit depth of the envelope.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EnvelopeRow {
    pub bit_depth_m: f64,
    pub true_vertical_depth_m: f64,
    /// Pressure reduction allowed while pulling: hydrostatic - (pore + margin), Pa.
    pub swab_allowance_pa: f64,
    /// Pressure increase allowed while running in: (fracture - margin) - hydrostatic, Pa.
    pub surge_allowance_pa: f64,
    pub max_pull_speed_m_s: f64,
    pub pull_limit: Limit,
    pub max_run_speed_m_s: f64,
    pub run_limit: Limit,
}

/// The safe trip-speed envelope over the well.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Envelope {
    pub pore_pressure_emw_kg_m3: f64,
    pub fracture_pressure_emw_kg_m3: f64,
    pub trip_margin_kg_m3: f64,
    pub depth_step_m: f64,
    pub rows: Vec<EnvelopeRow>,
}

/// Highest speed in (0, cap] at which `pressure(speed)` (a magnitude growing with speed)
/// stays within `allowance`, by bisection.
fn highest_speed(allowance: f64, pressure: impl Fn(f64) -> f64) -> (f64, Limit) {
    if allowance <= 0.0 || pressure(1e-9) > allowance {
        return (0.0, Limit::NoSafeSpeed);
    }
    if pressure(SPEED_CAP_M_S) <= allowance {
        return (SPEED_CAP_M_S, Limit::Capped);
    }
    let (mut lo, mut hi) = (0.0, SPEED_CAP_M_S);
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if pressure(mid) <= allowance {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo, Limit::Found)
}

/// The envelope at bit depths every `step_m` from the first below the BHA down to the
/// well depth (and at the well depth itself). Pore and fracture pressure are taken as
/// constant equivalent mud weights over the open interval, as the scenario gives them at
/// the bit. Speeds are steady pipe speeds: the peak speed during a stand must stay below
/// them.
pub fn envelope(s: &Scenario, step_m: f64) -> Result<Envelope, ScenarioError> {
    let pore = s.well.pore_pressure_emw_kg_m3.ok_or_else(|| {
        ScenarioError::new(
            "well.pore_pressure",
            "missing: the trip-speed envelope needs the pore pressure",
        )
    })?;
    let fracture = s.well.fracture_pressure_emw_kg_m3.ok_or_else(|| {
        ScenarioError::new(
            "well.fracture_pressure",
            "missing: the trip-speed envelope needs the fracture pressure",
        )
    })?;
    if !(step_m.is_finite() && step_m > 0.0) {
        return Err(ScenarioError::new(
            "--step",
            format!("depth step must be positive, got {step_m} m"),
        ));
    }
    let margin = s.well.trip_margin_kg_m3;
    let bha = s.bha_length_m();
    let mut depths = Vec::new();
    let mut d = ((bha / step_m).floor() + 1.0) * step_m;
    while d < s.well.depth_m {
        depths.push(d);
        d += step_m;
    }
    depths.push(s.well.depth_m);
    let rows = depths
        .into_iter()
        .map(|depth| {
            let model = model_at(s, depth);
            let tvd = s.well.true_vertical_depth_m(depth);
            let hydrostatic = hydrostatic_pa(s, tvd);
            let swab_allowance = hydrostatic - (pore + margin) * GRAVITY_M_S2 * tvd;
            let surge_allowance = (fracture - margin) * GRAVITY_M_S2 * tvd - hydrostatic;
            let (pull, pull_limit) = highest_speed(swab_allowance, |v| -model.pressure_pa(v));
            let (run, run_limit) = highest_speed(surge_allowance, |v| model.pressure_pa(-v));
            EnvelopeRow {
                bit_depth_m: depth,
                true_vertical_depth_m: tvd,
                swab_allowance_pa: swab_allowance,
                surge_allowance_pa: surge_allowance,
                max_pull_speed_m_s: pull,
                pull_limit,
                max_run_speed_m_s: run,
                run_limit,
            }
        })
        .collect();
    Ok(Envelope {
        pore_pressure_emw_kg_m3: pore,
        fracture_pressure_emw_kg_m3: fracture,
        trip_margin_kg_m3: margin,
        depth_step_m: step_m,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Scenario {
        Scenario::from_toml_str(include_str!("../../../examples/paper-4500m.toml")).unwrap()
    }

    #[test]
    fn zero_speed_gives_zero_swab_and_signs_follow_the_direction() {
        let s = paper();
        assert_eq!(steady_swab(&s, 0.0).pressure_change_pa, 0.0);
        let out = steady_swab(&s, 0.5);
        let inn = steady_swab(&s, -0.5);
        assert!(out.pressure_change_pa < 0.0 && inn.pressure_change_pa > 0.0);
        let total: f64 = out.sections.iter().map(|r| r.pressure_change_pa).sum();
        assert!((total / out.pressure_change_pa - 1.0).abs() < 1e-12);
        assert!(
            (out.bottom_hole_pressure_pa - out.hydrostatic_pressure_pa - out.pressure_change_pa)
                .abs()
                < 1e-6
        );
    }

    /// At each row's limit the bottom-hole pressure sits on the window's edge.
    #[test]
    fn envelope_speeds_put_the_pressure_on_the_window_edge() {
        let s = paper();
        let env = envelope(&s, 300.0).unwrap();
        assert_eq!(env.rows.last().unwrap().bit_depth_m, 4500.0);
        assert!(env.rows[0].bit_depth_m > s.bha_length_m());
        for r in &env.rows {
            let model = model_at(&s, r.bit_depth_m);
            if r.pull_limit == Limit::Found {
                let p = -model.pressure_pa(r.max_pull_speed_m_s);
                assert!(
                    p <= r.swab_allowance_pa && p > 0.999 * r.swab_allowance_pa,
                    "{r:?}"
                );
                assert!(-model.pressure_pa(r.max_pull_speed_m_s + 1e-5) > r.swab_allowance_pa);
            }
            if r.run_limit == Limit::Found {
                let p = model.pressure_pa(-r.max_run_speed_m_s);
                assert!(
                    p <= r.surge_allowance_pa && p > 0.999 * r.surge_allowance_pa,
                    "{r:?}"
                );
            }
        }
    }

    #[test]
    fn no_window_means_no_safe_speed() {
        let mut s = paper();
        s.well.pore_pressure_emw_kg_m3 = Some(s.mud.density_kg_m3);
        let env = envelope(&s, 1000.0).unwrap();
        assert!(env
            .rows
            .iter()
            .all(|r| r.pull_limit == Limit::NoSafeSpeed && r.max_pull_speed_m_s == 0.0));
        s.well.pore_pressure_emw_kg_m3 = None;
        assert_eq!(envelope(&s, 1000.0).unwrap_err().key, "well.pore_pressure");
    }
}
