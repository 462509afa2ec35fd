//! The pieces the tables share: a labelled row, pressures and forces in SI and field
//! units, a value's name in scenario files, a window verdict in words.

use std::fmt::Write;

/// The name a value has in scenario files (its serde spelling).
pub fn serde_name<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|j| j.as_str().map(str::to_string))
        .unwrap_or_default()
}

pub(super) fn row(s: &mut String, label: &str, value: String) {
    let _ = writeln!(s, "  {label:<46} {value}");
}

/// A pressure in SI and field units: "12.3 Pa (0.0018 psi)" below 1 kPa, else in kPa or
/// MPa and psi ([`crate::shown::pressure`]).
pub(super) fn pa_psi(p: f64) -> String {
    use tripsim::units::{from_si, Dimension};
    if p.abs() >= 1e3 {
        return crate::shown::pressure(p);
    }
    let psi = from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    format!("{p:.1} Pa ({psi:.2} psi)")
}

/// A pressure in kPa (MPa from 10 MPa on) and psi (6894.757 Pa), the chosen unit
/// system's first ([`crate::shown::pressure`]).
pub(super) fn kpa_psi(p: f64) -> String {
    crate::shown::pressure(p)
}

/// A force in SI and field units.
pub(super) fn n_lbf(f: f64) -> String {
    use tripsim::units::{from_si, Dimension};
    let lbf = from_si(f, "lbf", Dimension::Force).unwrap_or(f64::NAN);
    format!("{f:.1} N ({lbf:.0} lbf)")
}

pub(super) fn verdict_text(
    v: tripsim::mud::envelope::Verdict,
    at_rest: tripsim::mud::envelope::Verdict,
) -> String {
    use tripsim::mud::envelope::Verdict;
    let moving = match v {
        Verdict::Inside => "inside the window",
        Verdict::BelowPorePlusMargin => {
            "OUTSIDE: below pore pressure + trip margin (the well may flow)"
        }
        Verdict::AboveFractureMinusMargin => {
            "OUTSIDE: above fracture pressure - trip margin (mud may be lost)"
        }
        Verdict::NoWindow => "no window (give well.pore_pressure and/or well.fracture_pressure)",
    };
    match at_rest {
        Verdict::BelowPorePlusMargin | Verdict::AboveFractureMinusMargin => {
            format!("{moving}; the window is broken at rest already (hydrostatic outside it)")
        }
        _ => moving.to_string(),
    }
}
