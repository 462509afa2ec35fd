//! The `[well]` table: hole and bit depth, hole and casing, inclination, pore and
//! fracture pressure, trip margin.

use super::values::*;
use crate::scenario::raw::*;
use crate::scenario::*;
use crate::units::{parse_quantity, Dimension};

/// A pore or fracture pressure as an equivalent mud weight: given as one, as a pressure
/// gradient (EMW = gradient / g), or as a pressure at a true vertical depth (EMW =
/// p / (g TVD)). The EMW is taken as constant over the open interval.
fn formation_emw(key: &str, q: &FormationPressure) -> Result<f64, ScenarioError> {
    let g = crate::GRAVITY_M_S2;
    let emw = match q {
        FormationPressure::Quantity(Quantity::Number(v)) => finite(key, *v)?,
        FormationPressure::Quantity(Quantity::Text(t)) => {
            match parse_quantity(t, Dimension::Density) {
                Ok(v) => v,
                Err(density_error) => match parse_quantity(t, Dimension::PressureGradient) {
                    Ok(grad) => grad / g,
                    Err(_) => {
                        return Err(ScenarioError::new(
                            key,
                            format!(
                                "{density_error}; or a pressure gradient such as \"0.5 psi/ft\" or \"11 kPa/m\", or {{ pressure = \"6500 psi\", tvd = \"4480 m\" }}"
                            ),
                        ))
                    }
                },
            }
        }
        FormationPressure::AtDepth { pressure, tvd } => {
            let pkey = format!("{key}.pressure");
            let tkey = format!("{key}.tvd");
            let p = positive(&pkey, si(&pkey, pressure, Dimension::Pressure)?, "pressure")?;
            let d = positive(
                &tkey,
                si(&tkey, tvd, Dimension::Length)?,
                "true vertical depth",
            )?;
            p / (g * d)
        }
    };
    positive(key, finite(key, emw)?, "equivalent mud weight")
}

/// A pressure of a profile row at true vertical depth `tvd_m`, Pa: an equivalent mud
/// weight (p = EMW g TVD; a bare number is one, in kg/m3), a gradient (p = gradient TVD)
/// or a pressure, told apart by the unit.
fn row_pressure(key: &str, q: &Quantity, tvd_m: f64) -> Result<f64, ScenarioError> {
    let g = crate::GRAVITY_M_S2;
    let p = match q {
        Quantity::Number(v) => finite(key, *v)? * g * tvd_m,
        Quantity::Text(t) => {
            if let Ok(emw) = parse_quantity(t, Dimension::Density) {
                emw * g * tvd_m
            } else if let Ok(grad) = parse_quantity(t, Dimension::PressureGradient) {
                grad * tvd_m
            } else {
                match parse_quantity(t, Dimension::Pressure) {
                    Ok(p) => p,
                    Err(_) => {
                        return Err(ScenarioError::new(
                            key,
                            format!(
                                "got \"{}\": expected an equivalent mud weight (\"9.6 ppg\"), a \
                                 pressure gradient (\"0.5 psi/ft\") or a pressure (\"6500 psi\")",
                                t.trim()
                            ),
                        ))
                    }
                }
            }
        }
    };
    let p = finite(key, p)?;
    if p < 0.0 {
        return Err(ScenarioError::new(
            key,
            format!(
                "pressure must not be negative, got {} ({} Pa at {} m TVD)",
                shown(q),
                num(p),
                num(tvd_m)
            ),
        ));
    }
    Ok(p)
}

/// A raw value as written, for messages.
fn shown(q: &Quantity) -> String {
    match q {
        Quantity::Number(v) => num(*v),
        Quantity::Text(t) => format!("\"{}\"", t.trim()),
    }
}

/// `[[well.pressure_profile]]`: rows increasing in TVD, covering the exposed open hole
/// (the shoe's TVD to the hole's), pore below fracture at every row.
fn validate_profile(
    rows: &[RawPressureRow],
    shoe_tvd_m: f64,
    hole_tvd_m: f64,
) -> Result<Vec<crate::formation::PressureRow>, ScenarioError> {
    let key = "well.pressure_profile";
    if rows.is_empty() {
        return Err(ScenarioError::new(
            key,
            "no rows: give at least one `[[well.pressure_profile]]` row, or leave it out",
        ));
    }
    let mut out: Vec<crate::formation::PressureRow> = Vec::with_capacity(rows.len());
    for (i, r) in rows.iter().enumerate() {
        let k = |f: &str| format!("{key}[{i}].{f}");
        let tkey = k("tvd");
        let tvd_m = non_negative(
            &tkey,
            si(&tkey, &r.tvd, Dimension::Length)?,
            "true vertical depth",
        )?;
        if let Some(prev) = out.last() {
            if tvd_m <= prev.tvd_m {
                return Err(ScenarioError::new(
                    tkey,
                    format!(
                        "rows must increase in true vertical depth: got {} ({} m) after {} m",
                        shown(&r.tvd),
                        num(tvd_m),
                        num(prev.tvd_m)
                    ),
                ));
            }
        }
        let pore_pa = row_pressure(&k("pore"), &r.pore, tvd_m)?;
        let fracture_pa = row_pressure(&k("fracture"), &r.fracture, tvd_m)?;
        if fracture_pa <= pore_pa {
            return Err(ScenarioError::new(
                k("fracture"),
                format!(
                    "fracture pressure {} ({} Pa) must exceed the pore pressure {} ({} Pa) at \
                     {} m TVD",
                    shown(&r.fracture),
                    num(fracture_pa),
                    shown(&r.pore),
                    num(pore_pa),
                    num(tvd_m)
                ),
            ));
        }
        out.push(crate::formation::PressureRow {
            tvd_m,
            pore_pa,
            fracture_pa,
        });
    }
    // Round-off of the shoe's and the hole's TVD (MD cos I) is not a gap.
    let tol = 1e-9 * hole_tvd_m.max(1.0);
    let (first, last) = (out[0].tvd_m, out[out.len() - 1].tvd_m);
    if first > shoe_tvd_m + tol || last < hole_tvd_m - tol {
        return Err(ScenarioError::new(
            key,
            format!(
                "the rows cover {} to {} m TVD but must cover the exposed open hole, from the \
                 casing shoe at {} m TVD to the hole depth at {} m TVD",
                num(first),
                num(last),
                num(shoe_tvd_m),
                num(hole_tvd_m)
            ),
        ));
    }
    Ok(out)
}

/// The `[well]` table.
pub(super) fn validate_well(w: &RawWell) -> Result<Well, ScenarioError> {
    let hole_depth_m = positive(
        "well.depth",
        si("well.depth", &w.depth, Dimension::Length)?,
        "depth",
    )?;
    let depth_m = match &w.bit_depth {
        Some(q) => positive(
            "well.bit_depth",
            si("well.bit_depth", q, Dimension::Length)?,
            "bit depth",
        )?,
        None => hole_depth_m,
    };
    if depth_m > hole_depth_m {
        return Err(ScenarioError::new(
            "well.bit_depth",
            format!(
                "bit depth {} m is below the hole depth {} m (`well.depth`)",
                num(depth_m),
                num(hole_depth_m)
            ),
        ));
    }
    let hole_diameter_m = positive(
        "well.hole_diameter",
        si("well.hole_diameter", &w.hole_diameter, Dimension::Length)?,
        "hole diameter",
    )?;
    let casing_shoe_depth_m = non_negative(
        "well.casing_shoe_depth",
        opt_si(
            "well.casing_shoe_depth",
            &w.casing_shoe_depth,
            Dimension::Length,
            0.0,
        )?,
        "casing shoe depth",
    )?;
    let casing_inner_diameter_m = match &w.casing_inner_diameter {
        Some(q) => positive(
            "well.casing_inner_diameter",
            si("well.casing_inner_diameter", q, Dimension::Length)?,
            "casing inner diameter",
        )?,
        None if casing_shoe_depth_m > 0.0 => {
            return Err(ScenarioError::new(
                "well.casing_inner_diameter",
                "missing: a casing shoe depth is given, so the casing inner diameter is needed",
            ))
        }
        None => hole_diameter_m,
    };
    if casing_shoe_depth_m > hole_depth_m {
        return Err(ScenarioError::new(
            "well.casing_shoe_depth",
            format!(
                "casing shoe at {} m is below the hole depth {} m (`well.depth`)",
                num(casing_shoe_depth_m),
                num(hole_depth_m)
            ),
        ));
    }
    let inclination_rad = finite(
        "well.inclination",
        opt_si("well.inclination", &w.inclination, Dimension::Angle, 0.0)?.si,
    )?;
    if !(0.0..std::f64::consts::FRAC_PI_2).contains(&inclination_rad) {
        return Err(ScenarioError::new(
            "well.inclination",
            format!(
                "inclination must be at least 0 and below 90 deg, got {:.4} deg (at 90 deg the \
                 true vertical depth is zero: no hydrostatic pressure, and an equivalent mud \
                 weight is undefined)",
                inclination_rad.to_degrees()
            ),
        ));
    }
    let emw = |key: &str, q: &Option<FormationPressure>| -> Result<Option<f64>, ScenarioError> {
        q.as_ref().map(|q| formation_emw(key, q)).transpose()
    };
    let pore_pressure_emw_kg_m3 = emw("well.pore_pressure", &w.pore_pressure)?;
    let fracture_pressure_emw_kg_m3 = emw("well.fracture_pressure", &w.fracture_pressure)?;
    if let (Some(p), Some(f)) = (pore_pressure_emw_kg_m3, fracture_pressure_emw_kg_m3) {
        if f <= p {
            return Err(ScenarioError::new(
                "well.fracture_pressure",
                format!("fracture pressure {f:.1} kg/m3 EMW must exceed the pore pressure {p:.1} kg/m3 EMW"),
            ));
        }
    }
    let pressure_profile = match &w.pressure_profile {
        None => Vec::new(),
        Some(rows) => {
            for (given, key) in [
                (w.pore_pressure.is_some(), "well.pore_pressure"),
                (w.fracture_pressure.is_some(), "well.fracture_pressure"),
            ] {
                if given {
                    return Err(ScenarioError::new(
                        "well.pressure_profile",
                        format!(
                            "given together with `{key}`: give the pore and fracture pressure \
                             either as the profile or as single values, not both"
                        ),
                    ));
                }
            }
            let cos_i = inclination_rad.cos();
            validate_profile(rows, casing_shoe_depth_m * cos_i, hole_depth_m * cos_i)?
        }
    };
    let trip_margin_kg_m3 = non_negative(
        "well.trip_margin",
        opt_si("well.trip_margin", &w.trip_margin, Dimension::Density, 0.0)?,
        "trip margin",
    )?;
    Ok(Well {
        depth_m,
        hole_depth_m,
        hole_diameter_m,
        casing_inner_diameter_m,
        casing_shoe_depth_m,
        inclination_rad,
        pore_pressure_emw_kg_m3,
        fracture_pressure_emw_kg_m3,
        pressure_profile,
        trip_margin_kg_m3,
    })
}
