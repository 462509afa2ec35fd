//! Gel breaking and swab/surge ("plunger") pressure of a closed-end string moving in mud.
//!
//! The paper's F_HS = F_HS1 + F_HS2 (eq. 25c): F_HS1 breaks the gel the mud has built at
//! rest; F_HS2 comes from the extra pressure of pulling (swab) or running (surge) the string
//! through the mud. Both are computed here per annular section and turned into a force on
//! the string.
//!
//! Force on the string from a section's pressure drop dP: the closed-end pressure acts on
//! the section's full cross-section pi D_p^2/4, and the mud's wall shear on the pipe is
//! taken equal to that on the hole wall (exact for a gel at its yield, the usual slot
//! assumption otherwise), i.e. the pipe carries the fraction D_p/(D_h + D_p) of
//! dP times the annular area. Together: F = dP pi D_p D_h / 4 ([`section_force_area`]).

use crate::geometry::AnnularSection;
use crate::rheology::AnnularRheology;
use std::f64::consts::PI;

/// Annular mud velocity per unit pipe velocity, closed end (Burkhardt 1961):
/// v_m = v_p D_p^2 / (D_h^2 - D_p^2).
pub fn closed_end_velocity_ratio(pipe_od: f64, hole_d: f64) -> f64 {
    pipe_od * pipe_od / (hole_d * hole_d - pipe_od * pipe_od)
}

/// Annular mud velocity per unit pipe velocity, open end, mud flowing inside too with equal
/// pressure drops neglected (Burkhardt 1961): v_m = v_p (D_p^2 - d_i^2)/(D_h^2 - D_p^2 + d_i^2).
pub fn open_end_velocity_ratio(pipe_od: f64, pipe_id: f64, hole_d: f64) -> f64 {
    (pipe_od * pipe_od - pipe_id * pipe_id)
        / (hole_d * hole_d - pipe_od * pipe_od + pipe_id * pipe_id)
}

/// Effective annular velocity magnitude v_e = |v_m| + K_c |v_p| (Burkhardt 1961): the mud
/// displaced by the pipe and the mud dragged along by it add.
pub fn effective_velocity(pipe_speed: f64, velocity_ratio: f64, clinging_constant: f64) -> f64 {
    (velocity_ratio + clinging_constant) * pipe_speed.abs()
}

/// Pressure gradient to break a gel of strength tau_g in an annulus of gap dD:
/// dP/dL = 4 tau_g / dD (Lapeyrouse, Formulas and Calculations for Drilling; API RP 13D;
/// field form P[psi] = tau_g[lbf/100ft2] L[ft] / (300 dD[in])).
pub fn gel_breaking_gradient(gel_strength_pa: f64, gap: f64) -> f64 {
    4.0 * gel_strength_pa / gap
}

/// Area that turns a section's pressure drop into a force on the string: pi D_p D_h / 4
/// (closed-end pressure on pi D_p^2/4 plus the pipe's share of the wall shear; see the
/// module documentation).
pub fn section_force_area(section: &AnnularSection) -> f64 {
    PI * section.pipe_od_m * section.hole_diameter_m / 4.0
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
struct Section {
    length_m: f64,
    gap_m: f64,
    velocity_ratio: f64,
    force_area_m2: f64,
}

/// Swab/surge and gel model of a closed-end string; the BHA's velocity drives it (the
/// paper's lumping of F_HS at the BHA).
#[derive(Debug)]
pub struct SwabModel {
    sections: Vec<Section>,
    clinging_constant: f64,
    rheology: Box<dyn AnnularRheology>,
    gel_force_n: f64,
    yield_force_n: f64,
}

impl SwabModel {
    pub fn new(
        annulus: &[AnnularSection],
        clinging_constant: f64,
        gel_strength_pa: f64,
        rheology: Box<dyn AnnularRheology>,
    ) -> Self {
        let sections: Vec<Section> = annulus
            .iter()
            .map(|a| Section {
                length_m: a.length_m,
                gap_m: a.gap_m(),
                velocity_ratio: closed_end_velocity_ratio(a.pipe_od_m, a.hole_diameter_m),
                force_area_m2: section_force_area(a),
            })
            .collect();
        let gel_force_n = sections
            .iter()
            .map(|s| gel_breaking_gradient(gel_strength_pa, s.gap_m) * s.length_m * s.force_area_m2)
            .sum();
        let yield_force_n = sections
            .iter()
            .map(|s| rheology.yield_gradient(s.gap_m) * s.length_m * s.force_area_m2)
            .sum();
        Self {
            sections,
            clinging_constant,
            rheology,
            gel_force_n,
            yield_force_n,
        }
    }

    /// Force needed to break the gel (F_HS1), N.
    pub fn gel_force_n(&self) -> f64 {
        self.gel_force_n
    }

    /// Pressure at the bit needed to break the gel, Pa.
    pub fn gel_pressure_pa(&self, gel_strength_pa: f64) -> f64 {
        self.sections
            .iter()
            .map(|s| gel_breaking_gradient(gel_strength_pa, s.gap_m) * s.length_m)
            .sum()
    }

    /// Resistance of the flowing mud as the speed goes to zero (yield stress), N.
    pub fn yield_force_n(&self) -> f64 {
        self.yield_force_n
    }

    /// Frictional swab/surge pressure change at the bit for BHA velocity `v` (up positive):
    /// negative (swab) when pulling out, positive (surge) when running in; zero at rest.
    pub fn pressure_pa(&self, v: f64) -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        let dp: f64 = self
            .sections
            .iter()
            .map(|s| {
                let ve = effective_velocity(v, s.velocity_ratio, self.clinging_constant);
                self.rheology.pressure_gradient(ve, s.gap_m) * s.length_m
            })
            .sum();
        -dp * v.signum()
    }

    /// Magnitude of the mud's resistance to the string moving at speed |v| (F_HS2), N; its
    /// limit at zero speed is [`Self::yield_force_n`].
    pub fn resisting_force_n(&self, v: f64) -> f64 {
        self.sections
            .iter()
            .map(|s| {
                let ve = effective_velocity(v, s.velocity_ratio, self.clinging_constant);
                self.rheology.pressure_gradient(ve, s.gap_m) * s.length_m * s.force_area_m2
            })
            .sum()
    }

    /// The speed-dependent part of the resistance, as a signed force on the BHA (up
    /// positive): -(F(|v|) - F(0+)) sgn v. Smooth through v = 0.
    pub fn viscous_force_n(&self, v: f64) -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        -(self.resisting_force_n(v) - self.yield_force_n) * v.signum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::circle_area;
    use crate::rheology::Bingham;
    use crate::units::{FOOT_M, INCH_M, LBF_PER_100FT2_PA, PSI_PA};

    /// Newtonian slot, one wall (the pipe) moving at V, closed end: the mud must flow back
    /// at mean velocity v_m. Solving the slot's momentum equation gives the pressure
    /// gradient 12 mu (v_m + V/2)/h^2, i.e. a clinging constant of exactly 1/2. Check by
    /// integrating the velocity profile numerically.
    #[test]
    fn newtonian_slot_has_clinging_constant_one_half() {
        let (mu, h, v_pipe, v_m) = (0.02, 0.05, 0.8, 0.6);
        let newtonian = Bingham {
            plastic_viscosity_pa_s: mu,
            yield_point_pa: 0.0,
        };
        // dD = 2h in the annulus formula.
        let ve = v_m + 0.5 * v_pipe;
        let g = newtonian.pressure_gradient(ve, 2.0 * h); // = 12 mu ve / h^2
                                                          // Profile with the pipe wall at s = 0 moving up at V and mud pushed down by -g:
                                                          // u(s) = V (1 - s) - g h^2/(2 mu) s (1 - s).
        let n = 100_000;
        let q: f64 = (0..n)
            .map(|i| {
                let s = (i as f64 + 0.5) / n as f64;
                v_pipe * (1.0 - s) - g * h * h / (2.0 * mu) * s * (1.0 - s)
            })
            .sum::<f64>()
            / n as f64;
        // Mean velocity must equal -v_m (mud flows down to fill the space the pipe leaves).
        assert!((q + v_m).abs() < 1e-9, "mean velocity {q}");
    }

    #[test]
    fn gel_breaking_matches_field_form() {
        // P[psi] = tau[lbf/100ft2] L[ft] / (300 dD[in]).
        let (tau, l_ft, dd_in) = (10.0, 10_000.0, 4.0);
        let p =
            gel_breaking_gradient(tau * LBF_PER_100FT2_PA, dd_in * INCH_M) * l_ft * FOOT_M / PSI_PA;
        let field = tau * l_ft / (300.0 * dd_in);
        assert!((p / field - 1.0).abs() < 1e-4, "{p} vs {field}");
    }

    #[test]
    fn gel_force_equals_end_pressure_plus_wall_shear() {
        let s = AnnularSection {
            top_m: 0.0,
            length_m: 1000.0,
            pipe_od_m: 0.1143,
            hole_diameter_m: 0.2159,
        };
        let tau = 5.0;
        let model = SwabModel::new(
            std::slice::from_ref(&s),
            0.45,
            tau,
            Box::new(Bingham {
                plastic_viscosity_pa_s: 0.0,
                yield_point_pa: 0.0,
            }),
        );
        let dp = gel_breaking_gradient(tau, s.gap_m()) * s.length_m;
        let expect = dp * circle_area(s.pipe_od_m) + tau * PI * s.pipe_od_m * s.length_m;
        assert!((model.gel_force_n() / expect - 1.0).abs() < 1e-12);
    }

    #[test]
    fn velocity_ratios() {
        // 4 1/2 in in 8 1/2 in: 4.5^2/(8.5^2 - 4.5^2) = 20.25/52 = 0.389423
        let r = closed_end_velocity_ratio(4.5, 8.5);
        assert!((r - 0.389423).abs() < 1e-6);
        let ro = open_end_velocity_ratio(4.5, 3.826, 8.5);
        assert!((ro - (20.25 - 14.638276) / (52.0 + 14.638276)).abs() < 1e-9);
    }

    /// Pulling out is a swab (pressure drops), running in a surge; the pressure is odd in v
    /// and its zero-speed limit is the yield part.
    #[test]
    fn swab_is_odd_and_split_is_consistent() {
        let s = AnnularSection {
            top_m: 0.0,
            length_m: 4000.0,
            pipe_od_m: 0.1143,
            hole_diameter_m: 0.2159,
        };
        let m = SwabModel::new(
            &[s],
            0.45,
            4.0,
            Box::new(Bingham {
                plastic_viscosity_pa_s: 0.016,
                yield_point_pa: 12.0 * LBF_PER_100FT2_PA,
            }),
        );
        assert!(m.pressure_pa(0.5) < 0.0);
        assert_eq!(m.pressure_pa(0.5), -m.pressure_pa(-0.5));
        assert_eq!(m.pressure_pa(0.0), 0.0);
        let f = m.resisting_force_n(0.5);
        assert!((f + m.viscous_force_n(0.5) - m.yield_force_n()).abs() < 1e-9 * f);
        assert!((m.resisting_force_n(1e-12) - m.yield_force_n()).abs() < 1e-6);
    }
}
