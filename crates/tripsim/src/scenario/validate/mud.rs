//! The `[mud]` table: density, rheology (by parameters or Fann readings), gel and its
//! build-up with rest time, clinging constant, flow model, sound speed.

use super::values::*;
use crate::mud::gel::{GelAgeing, GelLaw, GelReadings};
use crate::mud::rheology::{fit, FlowModel, Rheology, RheologyKind};
use crate::mud::swab::{Clinging, DEFAULT_SOUND_SPEED_M_S};
use crate::mud::Mud;
use crate::scenario::error::ScenarioError;
use crate::scenario::raw::*;
use crate::units::Dimension;

/// The `[mud]` table; its density must be below the string's steel density.
pub(super) fn validate_mud_table(m: &RawMud, steel_density: f64) -> Result<Mud, ScenarioError> {
    let density = positive(
        "mud.density",
        si("mud.density", &m.density, Dimension::Density)?,
        "mud density",
    )?;
    if density >= steel_density {
        return Err(ScenarioError::new(
            "mud.density",
            format!("mud density {} kg/m3 must be below the steel density {} kg/m3 (the string would float)", num(density), num(steel_density)),
        ));
    }
    validate_mud(m, density)
}

/// A consistency K with a unit such as "0.522 lbf s^n/100ft2" or "1.2 Pa s^n": the
/// "s^n" factor is the same in every unit system, so the rest is read as a stress.
fn consistency(key: &str, q: &Quantity) -> Result<Given, ScenarioError> {
    let si = match q {
        Quantity::Number(v) => finite(key, *v)?,
        Quantity::Text(t) => {
            let stripped = t.replace("s^n", " ").replace("·", " ");
            let stripped = stripped.split_whitespace().collect::<Vec<_>>().join(" ");
            let stripped = stripped.replace(" /", "/");
            si(key, &Quantity::Text(stripped), Dimension::Pressure)?.si
        }
    };
    Ok(Given {
        si,
        written: match q {
            Quantity::Text(t) => Some(t.trim().to_string()),
            Quantity::Number(_) => None,
        },
        unit: Some("Pa s^n"),
    })
}

/// The mud table: density (checked by the caller), rheology by parameters or Fann
/// readings, gel, clinging, flow model and sound speed.
fn validate_mud(m: &RawMud, density: f64) -> Result<Mud, ScenarioError> {
    let (rheology, fann) = validate_rheology(m)?;
    let clinging = match &m.clinging_constant {
        None => Clinging::Computed,
        Some(NumberOrName::Number(k)) => {
            let k = finite("mud.clinging_constant", *k)?;
            if !(0.0..=1.0).contains(&k) {
                return Err(ScenarioError::new(
                    "mud.clinging_constant",
                    format!("the clinging constant must lie in [0, 1], got {}", num(k)),
                ));
            }
            Clinging::Given(k)
        }
        Some(NumberOrName::Name(n)) if n == "computed" => Clinging::Computed,
        Some(NumberOrName::Name(n)) => {
            return Err(ScenarioError::new(
                "mud.clinging_constant",
                format!("expected a number in [0, 1] or \"computed\", got \"{n}\""),
            ))
        }
    };
    let flow_model = match m.flow_model.as_deref().unwrap_or("api-rp-13d") {
        "api-rp-13d" => FlowModel::ApiRp13d,
        "laminar" => FlowModel::LaminarOnly,
        other => {
            return Err(ScenarioError::new(
                "mud.flow_model",
                format!("unknown flow model \"{other}\"; expected \"api-rp-13d\" or \"laminar\""),
            ))
        }
    };
    let sound_speed_m_s = positive(
        "mud.sound_speed",
        opt_si(
            "mud.sound_speed",
            &m.sound_speed,
            Dimension::Speed,
            DEFAULT_SOUND_SPEED_M_S,
        )?,
        "sound speed",
    )?;
    let gel_ageing = validate_gel_ageing(m)?;
    let transient_cell_length_m = validate_cell_length(m)?;
    // Without a gel strength the mud at the start has rested long: the last API reading
    // (the law's value after a long rest), or no gel.
    let rested_gel_pa = gel_ageing.map_or(0.0, |(_, last)| last);
    Ok(Mud {
        density_kg_m3: density,
        rheology,
        fann,
        gel_strength_pa: non_negative(
            "mud.gel_strength",
            opt_si(
                "mud.gel_strength",
                &m.gel_strength,
                Dimension::Pressure,
                rested_gel_pa,
            )?,
            "gel strength",
        )?,
        gel_ageing: gel_ageing.map(|(law, _)| law),
        clinging,
        flow_model,
        sound_speed_m_s,
        transient: m.transient.unwrap_or(true),
        transient_cell_length_m,
    })
}

/// `mud.cell_length`: the transient model's longest cell, positive, from a centimetre to
/// a kilometre (a shorter cell would need a step far below the string's; a longer one
/// leaves no wave along the annulus).
fn validate_cell_length(m: &RawMud) -> Result<f64, ScenarioError> {
    let key = "mud.cell_length";
    let given = opt_si(
        key,
        &m.cell_length,
        Dimension::Length,
        crate::mud::transient::DEFAULT_CELL_LENGTH_M,
    )?;
    let dz = positive(key, given.clone(), "cell length")?;
    if !(0.01..=1000.0).contains(&dz) {
        return Err(ScenarioError::new(
            key,
            format!(
                "the transient model's cell length must lie within 0.01-1000 m, got {}",
                given.shown()
            ),
        ));
    }
    Ok(dz)
}

/// The gel's build-up with rest time from the API gels `mud.gel_10s`, `mud.gel_10min`
/// and `mud.gel_30min` by the law `mud.gel_law` ([`crate::mud::gel`]), with the last reading;
/// `None` without gels. Every key is checked with the value as written: both of the first
/// two or neither, positive, never falling with rest time, the 30-minute gel with the log
/// law only, no law without gels.
fn validate_gel_ageing(m: &RawMud) -> Result<Option<(GelAgeing, f64)>, ScenarioError> {
    let law = match m.gel_law.as_deref() {
        None => GelLaw::default(),
        Some(name) => GelLaw::from_name(name).ok_or_else(|| {
            ScenarioError::new(
                "mud.gel_law",
                format!(
                    "unknown gel law \"{name}\"; expected \"{}\" or \"{}\"",
                    GelLaw::NAMES[0],
                    GelLaw::NAMES[1]
                ),
            )
        })?,
    };
    let reading = |key: &str, q: &Quantity, what: &str| -> Result<Given, ScenarioError> {
        let g = si(key, q, Dimension::Pressure)?;
        positive(key, g.clone(), what)?;
        Ok(g)
    };
    let (g10s, g10m) = match (&m.gel_10s, &m.gel_10min) {
        (Some(a), Some(b)) => (
            reading("mud.gel_10s", a, "10-second gel")?,
            reading("mud.gel_10min", b, "10-minute gel")?,
        ),
        (Some(_), None) => {
            return Err(ScenarioError::new(
                "mud.gel_10min",
                "missing: mud.gel_10s is given, and the gel's build-up with rest time needs both",
            ))
        }
        (None, Some(_)) => {
            return Err(ScenarioError::new(
                "mud.gel_10s",
                "missing: mud.gel_10min is given, and the gel's build-up with rest time needs both",
            ))
        }
        (None, None) => {
            for (key, given) in [
                ("mud.gel_30min", m.gel_30min.is_some()),
                ("mud.gel_law", m.gel_law.is_some()),
            ] {
                if given {
                    return Err(ScenarioError::new(
                        key,
                        "needs mud.gel_10s and mud.gel_10min: the gel's build-up runs through the API readings",
                    ));
                }
            }
            return Ok(None);
        }
    };
    if g10m.si < g10s.si {
        return Err(ScenarioError::new(
            "mud.gel_10min",
            format!(
                "the 10-minute gel {} is below the 10-second gel {}: a gel that falls with rest time is not a reading of a water-based mud",
                g10m.shown(),
                g10s.shown()
            ),
        ));
    }
    let g30m = match &m.gel_30min {
        None => None,
        Some(q) => {
            let g = reading("mud.gel_30min", q, "30-minute gel")?;
            if law == GelLaw::FirstOrder {
                return Err(ScenarioError::new(
                    "mud.gel_30min",
                    format!(
                        "got {}, but mud.gel_law = \"first-order\" is fitted through the 10-second and 10-minute gels only: remove mud.gel_30min or use the \"log\" law",
                        g.shown()
                    ),
                ));
            }
            if g.si < g10m.si {
                return Err(ScenarioError::new(
                    "mud.gel_30min",
                    format!(
                        "the 30-minute gel {} is below the 10-minute gel {}: a gel that falls with rest time (\"fragile\") is not a reading of a water-based mud, whose gel is progressive or flat",
                        g.shown(),
                        g10m.shown()
                    ),
                ));
            }
            Some(g)
        }
    };
    let readings = GelReadings {
        ten_second_pa: g10s.si,
        ten_minute_pa: g10m.si,
        thirty_minute_pa: g30m.as_ref().map(|g| g.si),
    };
    let ageing = GelAgeing::new(law, readings).map_err(|e| {
        ScenarioError::new(
            "mud.gel_10min",
            format!(
                "{e} (mud.gel_10s = {}, mud.gel_10min = {}, mud.gel_law = \"{}\")",
                g10s.shown(),
                g10m.shown(),
                law.name()
            ),
        )
    })?;
    Ok(Some((ageing, g30m.map_or(g10m.si, |g| g.si))))
}

/// The rheology: its model and parameters, given or fitted to the Fann readings.
fn validate_rheology(
    m: &RawMud,
) -> Result<(Rheology, Option<crate::mud::rheology::FannReadings>), ScenarioError> {
    let kind = match m.rheology.as_deref().unwrap_or("bingham") {
        "newtonian" => RheologyKind::Newtonian,
        "bingham" => RheologyKind::Bingham,
        "power-law" => RheologyKind::PowerLaw,
        "herschel-bulkley" => RheologyKind::HerschelBulkley,
        other => {
            return Err(ScenarioError::new(
                "mud.rheology",
                format!("unknown rheology \"{other}\"; expected \"newtonian\", \"bingham\", \"power-law\" or \"herschel-bulkley\""),
            ))
        }
    };
    // Which parameter keys each model takes.
    let params: [(&str, bool, bool); 6] = [
        (
            "viscosity",
            m.viscosity.is_some(),
            kind == RheologyKind::Newtonian,
        ),
        (
            "plastic_viscosity",
            m.plastic_viscosity.is_some(),
            kind == RheologyKind::Bingham,
        ),
        (
            "yield_point",
            m.yield_point.is_some(),
            kind == RheologyKind::Bingham,
        ),
        (
            "flow_index",
            m.flow_index.is_some(),
            matches!(kind, RheologyKind::PowerLaw | RheologyKind::HerschelBulkley),
        ),
        (
            "consistency",
            m.consistency.is_some(),
            matches!(kind, RheologyKind::PowerLaw | RheologyKind::HerschelBulkley),
        ),
        (
            "yield_stress",
            m.yield_stress.is_some(),
            kind == RheologyKind::HerschelBulkley,
        ),
    ];
    let model_name = m.rheology.as_deref().unwrap_or("bingham");
    for (name, given, used) in params {
        if given && !used {
            return Err(ScenarioError::new(
                format!("mud.{name}"),
                format!("not a parameter of the {model_name} rheology"),
            ));
        }
        if given && m.fann.is_some() {
            return Err(ScenarioError::new(
                format!("mud.{name}"),
                "give either the rheology's parameters or mud.fann readings, not both",
            ));
        }
        if used && !given && m.fann.is_none() {
            return Err(ScenarioError::new(
                format!("mud.{name}"),
                format!("missing: the {model_name} rheology needs it (or give mud.fann readings)"),
            ));
        }
    }
    let (rheology, fann) = match &m.fann {
        Some(f) => {
            let r = fit(kind, f).map_err(|e| ScenarioError::new("mud.fann", e.to_string()))?;
            (r, Some(*f))
        }
        None => {
            let nonneg = |key: &str,
                          q: &Option<Quantity>,
                          dim: Dimension,
                          what: &str|
             -> Result<f64, ScenarioError> {
                let key = format!("mud.{key}");
                non_negative(
                    &key,
                    si(&key, q.as_ref().expect("checked above"), dim)?,
                    what,
                )
            };
            let index = |v: Option<f64>| -> Result<f64, ScenarioError> {
                let n = finite("mud.flow_index", v.expect("checked above"))?;
                if n > 0.0 && n <= 2.0 {
                    Ok(n)
                } else {
                    Err(ScenarioError::new(
                        "mud.flow_index",
                        format!("flow index n must lie in (0, 2], got {n}"),
                    ))
                }
            };
            let k = |q: &Option<Quantity>| -> Result<f64, ScenarioError> {
                positive(
                    "mud.consistency",
                    consistency("mud.consistency", q.as_ref().expect("checked above"))?,
                    "consistency",
                )
            };
            let r = match kind {
                RheologyKind::Newtonian => Rheology::Newtonian {
                    viscosity_pa_s: positive(
                        "mud.viscosity",
                        nonneg("viscosity", &m.viscosity, Dimension::Viscosity, "viscosity")?,
                        "viscosity",
                    )?,
                },
                RheologyKind::Bingham => Rheology::Bingham {
                    plastic_viscosity_pa_s: nonneg(
                        "plastic_viscosity",
                        &m.plastic_viscosity,
                        Dimension::Viscosity,
                        "plastic viscosity",
                    )?,
                    yield_point_pa: nonneg(
                        "yield_point",
                        &m.yield_point,
                        Dimension::Pressure,
                        "yield point",
                    )?,
                },
                RheologyKind::PowerLaw => Rheology::PowerLaw {
                    flow_index: index(m.flow_index)?,
                    consistency_pa_sn: k(&m.consistency)?,
                },
                RheologyKind::HerschelBulkley => Rheology::HerschelBulkley {
                    yield_stress_pa: nonneg(
                        "yield_stress",
                        &m.yield_stress,
                        Dimension::Pressure,
                        "yield stress",
                    )?,
                    flow_index: index(m.flow_index)?,
                    consistency_pa_sn: k(&m.consistency)?,
                },
            };
            (r, None)
        }
    };
    rheology
        .validate()
        .map_err(|e| ScenarioError::new("mud.rheology", e.to_string()))?;
    Ok((rheology, fann))
}
