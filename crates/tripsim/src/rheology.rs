//! Drilling-mud flow laws for the annulus, behind one interface.
//!
//! The swab/surge model ([`crate::swab`]) only asks a rheology for the frictional pressure
//! gradient at an effective annular velocity; other flow laws (power law, Herschel-Bulkley,
//! turbulent API RP 13D) plug in behind [`AnnularRheology`].

/// Frictional pressure gradient of mud flowing in an annular gap.
pub trait AnnularRheology: Send + Sync + std::fmt::Debug {
    /// Pressure gradient dp/dL in Pa/m for an effective annular velocity `v_e >= 0` (m/s)
    /// in a gap `gap = D_h - D_p` (m).
    fn pressure_gradient(&self, v_e: f64, gap: f64) -> f64;

    /// The gradient's limit as the velocity goes to zero from above: the part of the
    /// resistance that does not vanish with speed (yield stress). Zero for a Newtonian mud.
    fn yield_gradient(&self, gap: f64) -> f64 {
        self.pressure_gradient(0.0, gap)
    }
}

/// Bingham-plastic mud in the slot approximation of the annulus.
///
/// dp/dL = 48 mu_p v_e / dD^2 + 6 tau_y / dD (slot approximation of the annulus; field form
/// PV v / (1000 dD^2) + YP / (200 dD) psi/ft with v in ft/s and dD in in, API RP 13D).
/// The slot of width h = dD/2 gives 12 mu v / h^2 for the Newtonian part and the linearised
/// Buckingham term 3 tau_y / h for the yield stress.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bingham {
    pub plastic_viscosity_pa_s: f64,
    pub yield_point_pa: f64,
}

impl AnnularRheology for Bingham {
    fn pressure_gradient(&self, v_e: f64, gap: f64) -> f64 {
        48.0 * self.plastic_viscosity_pa_s * v_e / (gap * gap) + 6.0 * self.yield_point_pa / gap
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{CENTIPOISE_PA_S, FOOT_M, INCH_M, LBF_PER_100FT2_PA, PSI_PA};

    /// The SI slot formula against the API field form it is the source of.
    #[test]
    fn bingham_matches_api_field_form() {
        let pv_cp = 18.0;
        let yp = 12.0; // lbf/100ft2
        let v_ft_s = 2.5;
        let dd_in = 3.25;
        let mud = Bingham {
            plastic_viscosity_pa_s: pv_cp * CENTIPOISE_PA_S,
            yield_point_pa: yp * LBF_PER_100FT2_PA,
        };
        let gap = dd_in * INCH_M;
        let psi_per_ft = |pa_per_m: f64| pa_per_m * FOOT_M / PSI_PA;
        // Viscous part: field constant 1/1000 is rounded from 1/997.5 (0.25 %).
        let visc_si =
            psi_per_ft(mud.pressure_gradient(v_ft_s * FOOT_M, gap) - mud.yield_gradient(gap));
        let visc_field = pv_cp * v_ft_s / (1000.0 * dd_in * dd_in);
        assert!(
            (visc_si / visc_field - 1.0025).abs() < 2e-4,
            "{visc_si} vs {visc_field}"
        );
        // Yield part: 1/200 holds to 1e-5.
        let yield_si = psi_per_ft(mud.yield_gradient(gap));
        let yield_field = yp / (200.0 * dd_in);
        assert!(
            (yield_si / yield_field - 1.0).abs() < 1e-4,
            "{yield_si} vs {yield_field}"
        );
    }

    #[test]
    fn yield_gradient_is_the_zero_speed_limit() {
        let mud = Bingham {
            plastic_viscosity_pa_s: 0.02,
            yield_point_pa: 5.0,
        };
        assert_eq!(mud.yield_gradient(0.1), 6.0 * 5.0 / 0.1);
        let newtonian = Bingham {
            plastic_viscosity_pa_s: 0.02,
            yield_point_pa: 0.0,
        };
        assert_eq!(newtonian.yield_gradient(0.1), 0.0);
    }
}
