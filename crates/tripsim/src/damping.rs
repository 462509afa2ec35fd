//! Viscous and structural (hysteretic) damping of the string.
//!
//! The paper's structural damping (eqs. 14-21) is a complex stiffness k (1 + i s). That is
//! defined for harmonic motion only: in the time domain the direct substitute is not causal
//! (free vibration gets a growing root). tripsim keeps the exact complex stiffness for the
//! frequency domain ([`complex_modulus_factors`]) and, in the time domain, replaces it by
//! the viscous dashpot that dissipates the same energy per cycle at the elastic mode's
//! frequency ([`equivalent_viscous_coefficient`]).

use serde::Serialize;

/// Materials of the paper's Table 1 with their loss-factor ranges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum LossFactorMaterial {
    GeneralSteel,
    AlloySteel,
    CastIron,
    AluminiumAlloy,
}

impl LossFactorMaterial {
    pub const ALL: [LossFactorMaterial; 4] = [
        Self::GeneralSteel,
        Self::AlloySteel,
        Self::CastIron,
        Self::AluminiumAlloy,
    ];

    /// Name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            Self::GeneralSteel => "general_steel",
            Self::AlloySteel => "alloy_steel",
            Self::CastIron => "cast_iron",
            Self::AluminiumAlloy => "aluminium_alloy",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Loss-factor range (min, max) of the paper's Table 1.
    pub fn range(self) -> (f64, f64) {
        match self {
            Self::GeneralSteel => (0.005, 0.010),
            Self::AlloySteel => (0.001, 0.008),
            Self::CastIron => (0.020, 0.050),
            Self::AluminiumAlloy => (0.003, 0.003),
        }
    }

    /// The value used for a material name: the middle of its Table 1 range.
    pub fn loss_factor(self) -> f64 {
        let (lo, hi) = self.range();
        0.5 * (lo + hi)
    }
}

/// The paper's eq. 17: E' = E (u + i v), u = (1 - eta^2/4)/(1 + eta^2/4),
/// v = eta/(1 + eta^2/4). Returns (u, v).
///
/// u + i v = (1 + i eta/2)/(1 - i eta/2): unit modulus, phase 2 atan(eta/2) ~ eta, so the
/// loss tangent v/u is tan(2 atan(eta/2)).
pub fn complex_modulus_factors(eta: f64) -> (f64, f64) {
    let d = 1.0 + eta * eta / 4.0;
    ((1.0 - eta * eta / 4.0) / d, eta / d)
}

/// Viscous coefficient equivalent to a loss factor at angular frequency `omega_rad_s`:
/// c_s = eta k / omega. A dashpot c dissipates pi c omega X^2 per cycle of amplitude X; the
/// hysteretic spring k (1 + i eta) dissipates pi eta k X^2. At that frequency the damping
/// ratio is eta / 2.
pub fn equivalent_viscous_coefficient(eta: f64, stiffness_n_m: f64, omega_rad_s: f64) -> f64 {
    if omega_rad_s > 0.0 {
        eta * stiffness_n_m / omega_rad_s
    } else {
        0.0
    }
}

/// Viscous coefficient that gives damping ratio `zeta` to a mass `m` on a spring `k`:
/// c = 2 zeta sqrt(k m).
pub fn coefficient_for_ratio(zeta: f64, stiffness_n_m: f64, mass_kg: f64) -> f64 {
    2.0 * zeta * (stiffness_n_m * mass_kg).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_u_v_have_unit_modulus_and_phase_two_atan() {
        for eta in [0.001, 0.0075, 0.05, 0.3] {
            let (u, v) = complex_modulus_factors(eta);
            assert!(((u * u + v * v).sqrt() - 1.0).abs() < 1e-14);
            assert!((v.atan2(u) - 2.0 * (eta / 2.0f64).atan()).abs() < 1e-14);
        }
        // For alloy steel u ~ 1 (the paper's remark before eq. 20).
        let (u, _) = complex_modulus_factors(0.008);
        assert!((u - 1.0).abs() < 3.3e-5);
    }

    #[test]
    fn equivalent_dashpot_dissipates_the_hysteretic_energy_per_cycle() {
        // Numerically integrate c x'^2 over one cycle of x = X sin(w t) and compare with
        // pi eta k X^2.
        let (eta, k, w, x_amp) = (0.0075, 1.63e5, 1.55, 0.2);
        let c = equivalent_viscous_coefficient(eta, k, w);
        let n = 20_000;
        let period = 2.0 * std::f64::consts::PI / w;
        let dt = period / n as f64;
        let e: f64 = (0..n)
            .map(|i| {
                let t = (i as f64 + 0.5) * dt;
                let v = x_amp * w * (w * t).cos();
                c * v * v * dt
            })
            .sum();
        let expect = std::f64::consts::PI * eta * k * x_amp * x_amp;
        assert!((e / expect - 1.0).abs() < 1e-8, "{e} vs {expect}");
        // Damping ratio eta/2 for a mass tuned to w.
        let m = k / (w * w);
        let zeta = c / (2.0 * (k * m).sqrt());
        assert!((zeta - eta / 2.0).abs() < 1e-15);
    }

    #[test]
    fn table_1_materials() {
        assert_eq!(
            LossFactorMaterial::from_name("general_steel")
                .unwrap()
                .loss_factor(),
            0.0075
        );
        assert_eq!(
            LossFactorMaterial::from_name("cast_iron")
                .unwrap()
                .loss_factor(),
            0.035
        );
        assert_eq!(
            LossFactorMaterial::from_name("aluminium_alloy")
                .unwrap()
                .loss_factor(),
            0.003
        );
        assert!(LossFactorMaterial::from_name("titanium").is_none());
    }
}
