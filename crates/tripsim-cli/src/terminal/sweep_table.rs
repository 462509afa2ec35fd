//! The table `sweep` prints: each varied input's effect on the outputs.

use crate::figures::tornado::Output;
use tripsim::study::sweep::Effect;

/// The effects as a table: per output, each input's low and high end; an effect within
/// the results' numerical noise ([`tripsim::study::sweep::NOISE_RELATIVE`] of the mean)
/// reads "no effect".
pub fn effects_table(outputs: &[Output], effects: &[Vec<Effect>]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    for ((_, label, unit, scale), list) in outputs.iter().zip(effects) {
        let Some(first) = list.first() else { continue };
        let _ = writeln!(
            s,
            "{label}: mean {} {unit} over the cases",
            tripsim::units::format_number(first.baseline * scale)
        );
        for e in list {
            if e.is_noise() {
                let _ = writeln!(
                    s,
                    "  {:<34} {:>14} -> {:<14} no effect (within {:e} of the mean)",
                    e.input,
                    e.low_label,
                    e.high_label,
                    tripsim::study::sweep::NOISE_RELATIVE
                );
                continue;
            }
            let pct = |v: f64| 100.0 * (v - e.baseline) / e.baseline;
            let _ = writeln!(
                s,
                "  {:<34} {:>14} -> {:<14} {:>10.4} -> {:<10.4} {unit} ({:+.2} % -> {:+.2} %)",
                e.input,
                e.low_label,
                e.high_label,
                e.low * scale,
                e.high * scale,
                pct(e.low),
                pct(e.high)
            );
        }
    }
    s
}
