//! The optional `[model]` table: two-mass, coarse or distributed string, mesh, mass, time
//! step.

use super::values::*;
use crate::scenario::*;
use crate::units::Dimension;

/// The optional `[model]` table, for a string `string_length_m` long with the raw
/// `[damping]` table `damping` (if given).
///
/// `kind = "coarse"` is the explicit string simulator on the builder's fewest elements,
/// one per annular section, lumped mass ([`ModelKind::Distributed`] with
/// `Mesh::Elements(1)`): what a trip ran as "two-mass" before. It takes no mesh, mass or
/// step keys, and it has no lumped dashpot between platform and BHA, so a non-zero
/// `damping.viscous_coefficient` (which it would ignore) is refused.
pub(super) fn validate_model(
    m: Option<&crate::scenario::raw::RawModel>,
    string_length_m: f64,
    damping: Option<&crate::scenario::raw::RawDamping>,
) -> Result<ModelKind, ScenarioError> {
    use crate::distributed::{MassModel, Mesh};
    let Some(m) = m else {
        return Ok(ModelKind::TwoMass);
    };
    let distributed_only = [
        ("model.elements", m.elements.is_some()),
        ("model.element_length", m.element_length.is_some()),
        ("model.mass", m.mass.is_some()),
        ("model.time_step", m.time_step.is_some()),
    ];
    match m.kind.as_str() {
        "two-mass" => {
            if let Some((key, _)) = distributed_only.iter().find(|(_, given)| *given) {
                return Err(ScenarioError::new(
                    *key,
                    "used only with model.kind = \"distributed\"",
                ));
            }
            Ok(ModelKind::TwoMass)
        }
        "coarse" => {
            if let Some((key, _)) = distributed_only.iter().find(|(_, given)| *given) {
                return Err(ScenarioError::new(
                    *key,
                    "used only with model.kind = \"distributed\" (the coarse model's mesh is one \
                     element per annular section, its mass lumped, its step its own)",
                ));
            }
            if let Some(d) = damping {
                let key = "damping.viscous_coefficient";
                let c = si(key, &d.viscous_coefficient, Dimension::DampingCoefficient)?;
                if c.si != 0.0 {
                    return Err(ScenarioError::new(
                        key,
                        format!(
                            "model.kind = \"coarse\" has no lumped dashpot between platform and \
                             BHA (the two-mass model's c) and would ignore it, got {}: set \
                             it to \"0 N s/m\" (the string's damping is damping.loss_factor and \
                             damping.kelvin_voigt_time), or use model.kind = \"two-mass\" for \
                             `tripsim run`",
                            c.shown()
                        ),
                    ));
                }
            }
            Ok(ModelKind::Distributed {
                mesh: Mesh::Elements(1),
                mass: MassModel::Lumped,
                time_step_s: None,
            })
        }
        "distributed" => {
            let mesh = match (m.elements, &m.element_length) {
                (Some(_), Some(_)) => {
                    return Err(ScenarioError::new(
                        "model.elements",
                        "give either model.elements or model.element_length, not both",
                    ))
                }
                (Some(n), None) => {
                    if !(1..=1_000_000).contains(&n) {
                        return Err(ScenarioError::new(
                            "model.elements",
                            format!("number of elements must lie in 1..=1000000, got {n}"),
                        ));
                    }
                    Mesh::Elements(n as usize)
                }
                (None, q) => {
                    let given = opt_si("model.element_length", q, Dimension::Length, 10.0)?;
                    let h = positive("model.element_length", given.clone(), "element length")?;
                    if h > string_length_m {
                        return Err(ScenarioError::new(
                            "model.element_length",
                            format!(
                                "element length {} is longer than the string ({} m)",
                                given.shown(),
                                num(string_length_m)
                            ),
                        ));
                    }
                    let elements = string_length_m / h;
                    if elements > crate::distributed::MAX_ELEMENTS as f64 {
                        return Err(ScenarioError::new(
                            "model.element_length",
                            format!(
                                "element length {} gives about {} elements over the {} m string, above the limit of {}",
                                given.shown(),
                                num(elements.ceil()),
                                num(string_length_m),
                                crate::distributed::MAX_ELEMENTS
                            ),
                        ));
                    }
                    Mesh::ElementLength(h)
                }
            };
            let mass = match m.mass.as_deref().unwrap_or("consistent") {
                "consistent" => MassModel::Consistent,
                "lumped" => MassModel::Lumped,
                other => {
                    return Err(ScenarioError::new(
                        "model.mass",
                        format!(
                            "unknown mass model \"{other}\"; expected \"consistent\" or \"lumped\""
                        ),
                    ))
                }
            };
            let time_step_s = match &m.time_step {
                Some(q) => Some(positive(
                    "model.time_step",
                    si("model.time_step", q, Dimension::Time)?,
                    "time step",
                )?),
                None => None,
            };
            Ok(ModelKind::Distributed {
                mesh,
                mass,
                time_step_s,
            })
        }
        other => Err(ScenarioError::new(
            "model.kind",
            format!(
                "unknown model \"{other}\"; expected \"two-mass\", \"coarse\" or \"distributed\""
            ),
        )),
    }
}
