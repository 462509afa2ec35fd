//! Coulomb (dry) friction with distinct static and kinetic limits, the paper's eq. 22 with a
//! real stick law, and the normal forces behind it.
//!
//! The paper writes F = -f N sgn(v). At v = 0 that is undefined; here a contact is
//! set-valued (Karnopp 1985; Leine 1998): while stuck it supplies whatever force keeps the
//! body at rest up to `static_limit_n`; while sliding it supplies `kinetic_n` against the
//! velocity. The switching itself lives with the coupled equations in
//! [`crate::two_mass`], since the force that would move one body depends on the other's
//! acceleration.

use crate::scenario::NormalForceModel;

/// One Coulomb contact.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CoulombContact {
    /// Largest force the contact can supply while stuck (N).
    pub static_limit_n: f64,
    /// Force magnitude while sliding (N).
    pub kinetic_n: f64,
}

impl CoulombContact {
    /// Contact from coefficients and a normal force.
    pub fn from_coefficients(
        static_coefficient: f64,
        kinetic_coefficient: f64,
        normal_n: f64,
    ) -> Self {
        Self {
            static_limit_n: static_coefficient * normal_n,
            kinetic_n: kinetic_coefficient * normal_n,
        }
    }

    /// Neither sticks nor drags: the body never needs the stick law.
    pub fn is_frictionless(&self) -> bool {
        self.static_limit_n == 0.0 && self.kinetic_n == 0.0
    }

    /// Kinetic force for sliding in direction `dir` (+1 up, -1 down): -F_k dir.
    pub fn sliding_force(&self, dir: f64) -> f64 {
        -self.kinetic_n * dir
    }

    /// Whether a holding force `r` (the force the contact must supply to keep the body at
    /// rest) is within the static limit.
    pub fn can_hold(&self, r: f64) -> bool {
        r.abs() <= self.static_limit_n
    }
}

/// Normal force behind wellbore friction lumped at the BHA.
///
/// - [`NormalForceModel::Inclination`]: a straight hole at inclination I with the string
///   lying on the low side (soft-string model, Johancsik et al. 1984): N = W_b sin I, with
///   W_b the buoyed weight of string and BHA. Zero in a vertical hole.
/// - [`NormalForceModel::DragFactor`]: the paper's eq. 25b, F = k (G + G_AA): the
///   coefficient multiplies the buoyed weight itself, i.e. it is a drag factor.
pub fn wellbore_normal_force(
    model: NormalForceModel,
    buoyed_weight_n: f64,
    inclination_rad: f64,
) -> f64 {
    match model {
        NormalForceModel::Inclination => buoyed_weight_n * inclination_rad.sin(),
        NormalForceModel::DragFactor => buoyed_weight_n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_force_models() {
        let w = 1.0e6;
        assert_eq!(
            wellbore_normal_force(NormalForceModel::Inclination, w, 0.0),
            0.0
        );
        let n30 = wellbore_normal_force(NormalForceModel::Inclination, w, 30f64.to_radians());
        assert!((n30 - 0.5e6).abs() < 1e-6);
        assert_eq!(
            wellbore_normal_force(NormalForceModel::DragFactor, w, 0.3),
            w
        );
    }

    #[test]
    fn contact_limits() {
        let c = CoulombContact::from_coefficients(0.3, 0.25, 1000.0);
        assert!(c.can_hold(300.0) && c.can_hold(-300.0) && !c.can_hold(300.1));
        assert_eq!(c.sliding_force(1.0), -250.0);
        assert_eq!(c.sliding_force(-1.0), 250.0);
        assert!(!c.is_frictionless());
        assert!(CoulombContact::from_coefficients(0.3, 0.2, 0.0).is_frictionless());
    }
}
