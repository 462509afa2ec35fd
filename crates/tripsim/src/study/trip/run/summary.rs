//! The totals of a trip from its stands' results and the run's tallies.

use super::driver::Driver;
use super::results::{StandResult, TripSummary, Violation, Worst, WorstMargin};
use crate::study::trip::plan::TripPlan;

fn worst(results: &[StandResult], key: impl Fn(&StandResult) -> f64, largest: bool) -> Worst {
    let mut best = Worst {
        stand: 0,
        value: if largest {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        },
    };
    for r in results {
        let v = key(r);
        if (largest && v > best.value) || (!largest && v < best.value) {
            best = Worst {
                stand: r.number,
                value: v,
            };
        }
    }
    best
}

pub(super) fn summarize(
    p: &TripPlan,
    results: &[StandResult],
    d: &Driver,
    total_time_s: f64,
) -> TripSummary {
    let mut violations = Vec::new();
    for r in results {
        let x = &r.extremes;
        if r.below_pore_margin {
            violations.push(Violation {
                stand: r.number,
                kind: "below pore + margin",
                t_s: x.min_pore_margin_pa.t_s,
                by_pa: -x.min_pore_margin_pa.value,
                depth_m: x.pore_critical_depth_m,
                tvd_m: x.pore_critical_tvd_m,
            });
        }
        if r.above_fracture_margin {
            violations.push(Violation {
                stand: r.number,
                kind: "above fracture - margin",
                t_s: x.max_fracture_excess_pa.t_s,
                by_pa: x.max_fracture_excess_pa.value,
                depth_m: x.fracture_critical_depth_m,
                tvd_m: x.fracture_critical_tvd_m,
            });
        }
    }
    let ton_miles: f64 = results.iter().map(|r| r.ton_miles).sum();
    TripSummary {
        direction: p.trip.direction,
        model: d.tm,
        stands: results.len(),
        bit_start_m: results.first().map_or(p.trip.from_m, |r| r.bit_start_m),
        bit_end_m: results.last().map_or(p.trip.to_m, |r| r.bit_end_m),
        total_time_s,
        time_in_motion_s: results.iter().map(|r| r.time_in_motion_s).sum(),
        time_in_slips_s: results.iter().map(|r| r.time_in_slips_s).sum(),
        plan: None,
        rest_skipped_s: d.rest_skipped_s,
        ton_miles,
        textbook_this_trip_ton_miles: p.textbook.this_trip_ton_miles,
        textbook_round_trip_ton_miles: p.textbook.round_trip_ton_miles,
        peak_hook_load: worst(results, |r| r.peak_hook_load_n, true),
        max_swab: worst(results, |r| r.max_swab_pa, true),
        max_surge: worst(results, |r| r.max_surge_pa, true),
        min_emw: worst(results, |r| r.min_emw_kg_m3, false),
        max_emw: worst(results, |r| r.max_emw_kg_m3, true),
        min_bottom_hole_pressure: worst(results, |r| r.min_bottom_hole_pressure_pa, false),
        max_bottom_hole_pressure: worst(results, |r| r.max_bottom_hole_pressure_pa, true),
        peak_fast_line_tension_n: results
            .iter()
            .map(|r| r.peak_fast_line_tension_n)
            .fold(0.0, f64::max),
        peak_max_equivalent_derrick_load_n: results
            .iter()
            .map(|r| r.peak_max_equivalent_derrick_load_n)
            .fold(0.0, f64::max),
        violations,
        min_pore_margin: WorstMargin::of(
            results,
            |r| {
                Some((
                    r.min_pore_margin_pa?,
                    r.pore_critical_depth_m?,
                    r.pore_critical_tvd_m?,
                ))
            },
            false,
        ),
        max_fracture_excess: WorstMargin::of(
            results,
            |r| {
                Some((
                    r.max_fracture_excess_pa?,
                    r.fracture_critical_depth_m?,
                    r.fracture_critical_tvd_m?,
                ))
            },
            true,
        ),
        energy: d.energy,
        mud: d.mud,
        steps: d.steps,
        node_steps: d.node_steps,
        largest_time_step_s: d.dt_range.1,
        smallest_time_step_s: d.dt_range.0,
        most_nodes: d.most_nodes,
    }
}
