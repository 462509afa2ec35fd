//! The wall contact along a survey, from the live tension of every step
//! ([`crate::model::SurveyContact`]): the node pass forms every node's contact limits
//! itself ([`survey_node_pass`]); here the coefficients, the top's tension and the bit's
//! limits.

use super::kernels::{survey_node_pass, wall_change, NodeSums, SurveyCoefs};
use super::{Simulator, SurveyWall};
use crate::model::SurveyContact;

impl SurveyWall {
    pub(super) fn new(c: &SurveyContact) -> Self {
        Self {
            t0: c.static_tension_n.clone(),
            top_rest_n: c.static_tension_n[0],
            aa: c.aa.clone(),
            ab: c.ab_n.clone(),
            bb: c.bb_n2.clone(),
            rest_k: c.rest_kinetic_n.clone(),
            ratio: c.static_ratio,
            bit: [0.0; 5],
        }
    }
}

impl Simulator {
    /// The survey's part of a step after the element pass: the top's tension from the
    /// element force below, and the bit's limits from its tension (T0 plus half the
    /// element force above: its share ends free).
    #[inline(always)]
    pub(super) fn survey_wall_step(&mut self) {
        let Some(w) = self.survey_wall.as_deref_mut() else {
            return;
        };
        let n = self.u.len();
        let last = n - 1;
        let force = &self.scratch.force;
        w.t0[0] = w.top_rest_n + 0.5 * force[1];
        let nc = &self.node;
        let t = w.t0[last] + 0.5 * (force[last] + force[last + 1]);
        let dk = wall_change(w.aa[last], w.ab[last], w.bb[last], w.rest_k[last], t);
        let k = nc.lim_k[last] + dk;
        w.bit = [
            nc.lim_s[last] + w.ratio * dk,
            k,
            self.dt * k * nc.inv_mass[last],
            nc.dry_s[last] + w.ratio * dk,
            if k > 0.0 {
                nc.pc_k[last] * nc.lim_k[last] / k
            } else {
                0.0
            },
        ];
    }

    /// [`survey_node_pass`] over every node but the bit, if the well has a survey.
    #[inline(always)]
    pub(super) fn survey_node_step<const KV: bool>(&mut self) -> Option<NodeSums> {
        let w = self.survey_wall.as_deref()?;
        let n = self.u.len();
        let last = n - 1;
        let sc = &mut self.scratch;
        let nc = &self.node;
        Some(survey_node_pass::<KV>(
            self.dt,
            SurveyCoefs {
                t0: &w.t0[..last],
                aa: &w.aa[..last],
                ab: &w.ab[..last],
                bb: &w.bb[..last],
                rest_k: &w.rest_k[..last],
                lim_k: &nc.lim_k[..last],
                ratio: w.ratio,
            },
            &sc.force[..n],
            &sc.shear[..n],
            &sc.viscous[..n],
            &sc.extra[..last],
            &nc.inv_mass[..last],
            &nc.mass_per_dt[..last],
            &nc.lim_s[..last],
            &nc.dry_s[..last],
            &nc.pc_s[..last],
            &nc.pc_k[..last],
            &mut self.u[..last],
            &mut self.v[..last],
            &mut self.r[..last],
            &mut sc.contact_power[..last],
            &mut sc.other_power[..last],
            &mut sc.contact_pressure[..last],
        ))
    }
}
