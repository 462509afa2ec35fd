//! The summary `trip` prints: the trip's totals, peaks and the stands outside the window.

use super::text::kpa_psi;
use crate::shown::Kind;
use std::fmt::Write as _;
use tripsim::study::trip::TripRun;

/// Runs of consecutive stands with the same limit and, where the window or the command
/// set it, the same speed (the drawworks' E P / W changes from stand to stand): (first,
/// last stand, least and largest speed, limit).
fn schedule_groups(run: &TripRun) -> Vec<(usize, usize, f64, f64, &'static str)> {
    let mut g: Vec<(usize, usize, f64, f64, &'static str)> = Vec::new();
    for r in &run.stands {
        let v = r.cruise_speed_m_s;
        match g.last_mut() {
            Some(last)
                if last.4 == r.speed_limit
                    && (r.speed_limit == "drawworks" || (last.2 - v).abs() < 5e-4) =>
            {
                last.1 = r.number;
                last.2 = last.2.min(v);
                last.3 = last.3.max(v);
            }
            _ => g.push((r.number, r.number, v, v, r.speed_limit)),
        }
    }
    g
}

/// The terminal summary of a trip.
pub(crate) fn table(name: &str, run: &TripRun, elapsed: std::time::Duration) -> String {
    let s = &run.summary;
    let mut o = String::new();
    let h = |t: f64| format!("{:.0} s ({:.2} h)", t, t / 3600.0);
    let kn = |f: f64| Kind::Force.show(f);
    let m = |x: f64| Kind::Length.show(x);
    let speed = |v: f64| Kind::Speed.show(v);
    let _ = writeln!(
        o,
        "trip of {name}: {} stands, {}, bit {} -> {} ({} model)",
        s.stands,
        super::text::serde_name(&s.direction),
        m(s.bit_start_m),
        m(s.bit_end_m),
        s.model.kind
    );
    let mut row = |label: &str, value: String| {
        let _ = writeln!(o, "  {label:<46} {value}");
    };
    row("trip time", h(s.total_time_s));
    row(
        "  in motion / in slips",
        format!("{} / {}", h(s.time_in_motion_s), h(s.time_in_slips_s)),
    );
    if let Some(p) = &s.plan {
        row(
            "planned schedule (trip.speed = \"plan\")",
            format!(
                "{} stands run {} times in all, grid {}",
                s.stands,
                p.tries,
                speed(p.resolution_m_s)
            ),
        );
        for (first, last, lo, hi, limit) in schedule_groups(run) {
            let stands = if first == last {
                format!("    stand {first}")
            } else {
                format!("    stands {first}-{last}")
            };
            let v = if hi - lo < 5e-4 {
                speed(lo)
            } else {
                format!("{}-{}", speed(lo), speed(hi))
            };
            row(&stands, format!("{v} ({limit})"));
        }
        row(
            "  best uniform speed (least window-set speed)",
            format!(
                "{}: trip time {}, {}",
                speed(p.uniform_speed_m_s),
                h(p.uniform_time_s),
                if p.uniform_passes {
                    "inside the window"
                } else {
                    "OUTSIDE the window"
                }
            ),
        );
        row("  time saved by the plan", h(p.time_saved_s));
    }
    row(
        "drilling-line work (simulated)",
        format!("{:.2} ton-miles", s.ton_miles),
    );
    row(
        "  textbook, this trip's depths (ADE eq. 1.16)",
        format!("{:.2} ton-miles", s.textbook_this_trip_ton_miles),
    );
    row(
        "  textbook, round trip from the deepest depth",
        format!("{:.2} ton-miles", s.textbook_round_trip_ton_miles),
    );
    row(
        "peak hook load (true)",
        format!(
            "{} (stand {})",
            kn(s.peak_hook_load.value),
            s.peak_hook_load.stand
        ),
    );
    if let Some(r) = run.stands.iter().max_by(|a, b| {
        a.peak_weight_indicator_n
            .total_cmp(&b.peak_weight_indicator_n)
    }) {
        row(
            "peak weight indicator (dead line x n)",
            format!("{} (stand {})", kn(r.peak_weight_indicator_n), r.number),
        );
    }
    row("peak fast-line tension", kn(s.peak_fast_line_tension_n));
    row(
        "peak max. equivalent derrick load",
        kn(s.peak_max_equivalent_derrick_load_n),
    );
    row(
        "max swab at the bit",
        format!("{} (stand {})", kpa_psi(s.max_swab.value), s.max_swab.stand),
    );
    row(
        "max surge at the bit",
        format!(
            "{} (stand {})",
            kpa_psi(s.max_surge.value),
            s.max_surge.stand
        ),
    );
    row(
        "EMW at the bit, least / largest",
        format!(
            "{} / {} (stands {} / {})",
            Kind::Density.show(s.min_emw.value),
            Kind::Density.show(s.max_emw.value),
            s.min_emw.stand,
            s.max_emw.stand
        ),
    );
    let worst = |w: &Option<tripsim::study::trip::run::WorstMargin>| match w {
        Some(w) => format!(
            "{} at {} MD ({} TVD), stand {}",
            kpa_psi(w.value_pa),
            m(w.depth_m),
            m(w.tvd_m),
            w.stand
        ),
        None => "no edge given".to_string(),
    };
    row(
        "least margin to pore + margin (open hole)",
        worst(&s.min_pore_margin),
    );
    row(
        "largest excess over fracture - margin",
        worst(&s.max_fracture_excess),
    );
    row(
        "window violations (stands)",
        if s.violations.is_empty() {
            "none".into()
        } else {
            violations_line(&s.violations)
        },
    );
    row(
        "energy balance error / hook work",
        format!(
            "{:.2e}",
            s.energy.balance_error_j / s.energy.input_j.abs().max(1.0)
        ),
    );
    row(
        "steps / node steps",
        format!(
            "{} / {:.3e} (time step {:.3e}..{:.3e} s)",
            s.steps, s.node_steps, s.smallest_time_step_s, s.largest_time_step_s
        ),
    );
    row("rest stepped over", h(s.rest_skipped_s));
    row("wall time", format!("{:.2} s", elapsed.as_secs_f64()));
    o
}

/// The stands outside the window, by kind, as runs of consecutive stands:
/// "96: below pore + margin in stands 60-155; above fracture - margin in stand 3".
fn violations_line(violations: &[tripsim::study::trip::run::Violation]) -> String {
    let mut kinds: Vec<&str> = violations.iter().map(|v| v.kind).collect();
    kinds.dedup();
    kinds.sort_unstable();
    kinds.dedup();
    let parts: Vec<String> = kinds
        .iter()
        .map(|kind| {
            let mut stands: Vec<usize> = violations
                .iter()
                .filter(|v| v.kind == *kind)
                .map(|v| v.stand)
                .collect();
            stands.sort_unstable();
            stands.dedup();
            let mut runs: Vec<String> = Vec::new();
            let mut i = 0;
            while i < stands.len() {
                let mut j = i;
                while j + 1 < stands.len() && stands[j + 1] == stands[j] + 1 {
                    j += 1;
                }
                runs.push(if j > i {
                    format!("{}-{}", stands[i], stands[j])
                } else {
                    stands[i].to_string()
                });
                i = j + 1;
            }
            let word = if stands.len() == 1 { "stand" } else { "stands" };
            format!("{kind} in {word} {}", runs.join(", "))
        })
        .collect();
    format!("{}: {}", violations.len(), parts.join("; "))
}
