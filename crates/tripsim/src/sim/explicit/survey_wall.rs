//! The wall contact along a survey, from the live tension of every step
//! ([`crate::model::SurveyContact`], [`survey_wall_pass`]): the contact limits the node
//! pass and the bit use in place of the node's own.

use super::kernels::survey_wall_pass;
use super::Simulator;
use crate::model::SurveyContact;

/// The survey's contact coefficients and the limits of the current step.
#[derive(Clone, Debug, Default)]
pub(super) struct SurveyWall {
    t0: Vec<f64>,
    aa: Vec<f64>,
    ab: Vec<f64>,
    bb: Vec<f64>,
    rest_k: Vec<f64>,
    ratio: f64,
    pub(super) lim_s: Vec<f64>,
    pub(super) lim_k: Vec<f64>,
    pub(super) slip_dv: Vec<f64>,
    pub(super) dry_s: Vec<f64>,
    pub(super) pc_k: Vec<f64>,
}

impl SurveyWall {
    pub(super) fn new(c: &SurveyContact) -> Self {
        let n = c.aa.len();
        Self {
            t0: c.static_tension_n.clone(),
            aa: c.aa.clone(),
            ab: c.ab_n.clone(),
            bb: c.bb_n2.clone(),
            rest_k: c.rest_kinetic_n.clone(),
            ratio: c.static_ratio,
            lim_s: vec![0.0; n],
            lim_k: vec![0.0; n],
            slip_dv: vec![0.0; n],
            dry_s: vec![0.0; n],
            pc_k: vec![0.0; n],
        }
    }
}

impl Simulator {
    /// The wall's contact limits of this step from the element forces of the element
    /// pass: every node by [`survey_wall_pass`], then the top again with its tension the
    /// element below's (the pass takes the mean of the padded forces above and below,
    /// i.e. half at the top; the bit's half is its convention: its share ends free).
    #[inline(always)]
    pub(super) fn survey_wall_step(&mut self) {
        let Some(w) = self.survey_wall.as_deref_mut() else {
            return;
        };
        let n = self.u.len();
        let nc = &self.node;
        let force = &self.scratch.force[..n + 1];
        survey_wall_pass(
            self.dt,
            w.ratio,
            force,
            &w.t0[..n],
            &w.aa,
            &w.ab,
            &w.bb,
            &w.rest_k,
            [&nc.lim_s, &nc.lim_k, &nc.dry_s, &nc.inv_mass, &nc.pc_k],
            [
                &mut w.lim_s,
                &mut w.lim_k,
                &mut w.slip_dv,
                &mut w.dry_s,
                &mut w.pc_k,
            ],
        );
        // The top: the same arithmetic with its tension T0 + f_below.
        let t = w.t0[0] + force[1];
        let q = (w.aa[0] * t + 2.0 * w.ab[0]) * t + w.bb[0];
        let dk = q.max(0.0).sqrt() - w.rest_k[0];
        let k = nc.lim_k[0] + dk;
        w.lim_s[0] = nc.lim_s[0] + w.ratio * dk;
        w.lim_k[0] = k;
        w.dry_s[0] = nc.dry_s[0] + w.ratio * dk;
        w.slip_dv[0] = self.dt * k * nc.inv_mass[0];
        w.pc_k[0] = if k > 0.0 {
            nc.pc_k[0] * nc.lim_k[0] / k
        } else {
            0.0
        };
    }
}
