//! The trip planner (`trip.speed = "plan"`): each stand's highest cruise speed on a grid
//! that keeps the open hole inside the window through the whole stand, searched on the
//! resumable simulator, and the best uniform speed to compare it with.
//!
//! **The search.** Before each stand the trip's state (simulator, recorder, tallies: the
//! trip driver) is checkpointed; a try runs the stand from a copy at one speed, and its
//! verdict is the one the trip reports per stand: no instant of the stand (take-up and
//! pick-up from the slips, motion, slips, connection) with the annulus below pore +
//! margin or above fracture - margin anywhere in the open hole. The candidates are the
//! grid speeds `j r` below the stand's cap (`trip.max_speed`, the drawworks' E P / W at the
//! pick-up load, the ramps) and the cap itself. The cap is tried first; if it fails, a
//! bisection on the grid's indices finds the highest passing speed in at most
//! ceil(log2(m + 1)) more tries (m grid speeds below the cap). The copy of the highest
//! passing try is kept: it is the trip's state for the next stand, and its rows and result
//! are the stand's (no re-run).
//!
//! **Why bisection holds.** A stand's margin is the least over its phases. The take-up
//! (the gel's breakaway at the pick-up) and the connection do not depend on the cruise
//! speed: the gel's rest is 2 take-up times plus the connection, the level's fall is the
//! plan's, and the state entering the stand comes to a stop before the slips are set.
//! The motion's swab (surge) grows with the speed: the steady annular pressure drop
//! increases monotonically with the flow rate for every rheology and flow regime
//! (`crate::mud::swab`), the ramps' acceleration is v / t_ramp, and the string's bounce
//! on the line is excited in proportion to v (a linear system). So the margin is a
//! constant's minimum with a function non-increasing in v: the passing speeds are the
//! grid's lower part, which a bisection finds (`tests/trip_plan.rs` checks it against the
//! downward search, every grid speed, on a stand).
//!
//! **The best uniform speed.** The least planned speed of the stands the window limits
//! (`trip.max_speed` if none): a uniform trip at a higher grid speed runs a window-limited
//! stand above its planned speed, which that stand failed from the same entering state
//! (speed-independent, above); at this speed every stand runs at or below its planned
//! speed. It is exact under the monotonicity the bisection uses, and cheaper than a search
//! over whole trips; the uniform trip is then run once for its time and checked.

use super::driver::Driver;
use super::model::TripError;
use super::results::{PlanSummary, StandResult, StandSearch, TripRun};
use super::summary::summarize;
use crate::scenario::trip::TripSpeed;
use crate::scenario::Scenario;
use crate::study::trip::plan::{plan, SpeedLimit, StandPlan, TripPlan};
use crate::study::trip::record::TripTrace;

/// Grid speeds `j r` (j >= 1) strictly below the cap, with a relative tolerance so that a
/// cap on the grid is not counted twice: how many.
pub fn grid_below(cap_m_s: f64, resolution_m_s: f64) -> usize {
    ((cap_m_s / resolution_m_s - 1e-9).ceil() as usize).saturating_sub(1)
}

/// Most tries of one stand: the cap, then a bisection over m grid speeds (ceil(log2(m + 1))).
pub fn most_tries(grid_below: usize) -> u32 {
    1 + (usize::BITS - grid_below.leading_zeros())
}

/// One try of stand `k` at `v`: a copy of the checkpoint runs it; the copy, the previous
/// stand's result (its time in the slips is closed by this stand's take-up) and this one's.
struct Try<'a> {
    driver: Driver<'a>,
    previous: Option<StandResult>,
    result: StandResult,
}

impl Try<'_> {
    fn passes(&self) -> bool {
        !self.result.below_pore_margin && !self.result.above_fracture_margin
    }
}

fn try_stand<'a>(
    checkpoint: &Driver<'a>,
    k: usize,
    sp: &StandPlan,
    v: f64,
    previous_connection_s: Option<f64>,
    previous: Option<&StandResult>,
) -> Result<Try<'a>, TripError> {
    let mut driver = checkpoint.clone();
    let mut sp = sp.clone();
    sp.cruise_speed_m_s = v;
    let mut last: Vec<StandResult> = previous.cloned().into_iter().collect();
    let result = driver.stand(k, &sp, previous_connection_s, &mut last)?;
    Ok(Try {
        driver,
        previous: last.pop(),
        result,
    })
}

/// Run the trip of plan `p` (`trip.speed = "plan"`, the stands' speeds at their caps)
/// with each stand's speed planned on a grid of `resolution_m_s`, then the uniform trip at
/// the best uniform speed. `progress` receives the stands planned.
///
/// # Errors
///
/// What a trip refuses; a stand that fails the window even at the grid's slowest speed
/// ([`TripError::NoSafeSpeed`], with its margin there).
pub fn plan_run(
    s: &Scenario,
    mut p: TripPlan,
    resolution_m_s: f64,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<TripRun, TripError> {
    let n = p.trip.stands;
    let mut d = Driver::start(s, &p)?;
    let mut results: Vec<StandResult> = Vec::with_capacity(n);
    let mut trace = TripTrace::default();
    let mut tries_total = 0;
    for k in 0..n {
        let previous_connection_s = k.checked_sub(1).map(|j| p.stands[j].connection_s);
        trace.append(&mut d.rec.trace);
        let sp = p.stands[k].clone();
        let cap = sp.cruise_speed_m_s;
        let m = grid_below(cap, resolution_m_s);
        let run = |v: f64| try_stand(&d, k, &sp, v, previous_connection_s, results.last());
        let mut tries = 1;
        let at_cap = run(cap)?;
        let (kept, limit, failed) = if at_cap.passes() {
            (at_cap, sp.speed_limit, None)
        } else {
            // Indices: lo passes (0: none yet), hi fails (m + 1: the cap).
            let (mut lo, mut hi) = (0usize, m + 1);
            let mut best: Option<Try> = None;
            let mut fail = at_cap;
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                let t = run(mid as f64 * resolution_m_s)?;
                tries += 1;
                if t.passes() {
                    lo = mid;
                    best = Some(t);
                } else {
                    hi = mid;
                    fail = t;
                }
            }
            let Some(best) = best else {
                return Err(no_safe_speed(k, &fail.result));
            };
            let limit = if fail.result.below_pore_margin {
                SpeedLimit::WindowPore
            } else {
                SpeedLimit::WindowFracture
            };
            (best, limit, Some(fail.result))
        };
        tries_total += tries;
        let Try {
            driver,
            previous,
            mut result,
        } = kept;
        d = driver;
        if let (Some(prev), Some(last)) = (previous, results.last_mut()) {
            *last = prev;
        }
        result.speed_limit = limit.name();
        result.search = Some(StandSearch {
            tries,
            cap_m_s: cap,
            failed_speed_m_s: failed.as_ref().map(|f| f.cruise_speed_m_s),
            failed_min_pore_margin_pa: failed.as_ref().and_then(|f| f.min_pore_margin_pa),
            failed_max_fracture_excess_pa: failed.as_ref().and_then(|f| f.max_fracture_excess_pa),
        });
        p.stands[k].cruise_speed_m_s = result.cruise_speed_m_s;
        p.stands[k].speed_limit = limit;
        results.push(result);
        progress(k + 1, n);
    }
    trace.append(&mut d.rec.trace);
    d.rec.trace = trace;
    d.book_energy();
    let total_time_s = d.now();
    let mut summary = summarize(&p, &results, &d, total_time_s);
    let TripSpeed::Plan { max_speed_m_s, .. } = p.trip.speed else {
        unreachable!("plan_run runs speed = \"plan\"")
    };
    let uniform_speed_m_s = uniform_speed(&results, max_speed_m_s);
    let mut us = s.clone();
    if let Some(t) = us.trip.as_mut() {
        t.speed = TripSpeed::Cruise {
            speed_m_s: uniform_speed_m_s,
        };
    }
    let uniform = super::stand::run_as_planned(&us, plan(&us)?, &mut |_, _| {})?;
    summary.plan = Some(PlanSummary {
        trip_time_s: total_time_s,
        tries: tries_total,
        resolution_m_s,
        uniform_speed_m_s,
        uniform_time_s: uniform.summary.total_time_s,
        uniform_passes: uniform.summary.violations.is_empty(),
        time_saved_s: uniform.summary.total_time_s - total_time_s,
    });
    Ok(TripRun {
        plan: p,
        stands: results,
        trace: d.rec.trace,
        summary,
        annulus: d.rec.annulus,
    })
}

/// The best uniform speed of a planned trip: the least planned speed of the stands the
/// window limits, or `max_speed_m_s` when none is (see the module's documentation).
pub fn uniform_speed(results: &[StandResult], max_speed_m_s: f64) -> f64 {
    results
        .iter()
        .filter(|r| {
            r.speed_limit == SpeedLimit::WindowPore.name()
                || r.speed_limit == SpeedLimit::WindowFracture.name()
        })
        .map(|r| r.cruise_speed_m_s)
        .fold(max_speed_m_s, f64::min)
}

/// The error of stand `k` (0-based) failing at the grid's slowest speed, with its margins.
fn no_safe_speed(k: usize, r: &StandResult) -> TripError {
    use crate::units::format_number as num;
    let mut parts = Vec::new();
    if let (true, Some(m)) = (r.below_pore_margin, r.min_pore_margin_pa) {
        parts.push(format!(
            "the annulus falls {} kPa below pore pressure + margin at {} m",
            num(-m * 1e-3),
            num(r.pore_critical_depth_m.unwrap_or(f64::NAN))
        ));
    }
    if let (true, Some(x)) = (r.above_fracture_margin, r.max_fracture_excess_pa) {
        parts.push(format!(
            "the annulus rises {} kPa above fracture pressure - margin at {} m",
            num(x * 1e-3),
            num(r.fracture_critical_depth_m.unwrap_or(f64::NAN))
        ));
    }
    TripError::NoSafeSpeed {
        stand: k + 1,
        reason: format!(
            "at the grid's slowest speed, {} m/s (trip.speed_resolution), {}; lower the trip \
             margin, fill the hole more often or review the mud",
            num(r.cruise_speed_m_s),
            parts.join(" and ")
        ),
    }
}
