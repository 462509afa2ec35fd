//! One instant of the two-mass model as its schemes resolve it: the state's values, the
//! pressures at the bit derived from them, the checks that stop a run leaving the model's
//! validity, and the recording of an instant.

use crate::model::BIT_DEPTH_ALLOWANCE_M;
use crate::sim::recorder::push_row;
use crate::sim::recorder::{ContactForces, Extremes, Instant};
use crate::sim::results::SimulationError;
use crate::sim::results::Summary;
use crate::sim::results::Trace;
use crate::string::two_mass::{Contact, TwoMass};

/// The pressures at the bit of one instant: frictional and inertial change, bottom-hole
/// pressure and its equivalent mud weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Derived {
    pub(crate) p: f64,
    pub(crate) p_inertia: f64,
    pub(crate) bhp: f64,
    pub(crate) emw: f64,
}

impl Derived {
    pub(crate) fn of(
        model: &TwoMass,
        y: f64,
        vy: f64,
        ay: f64,
        bha: Contact,
        speed_change: f64,
    ) -> Self {
        let (p, p_inertia, bhp) = model.bottom_hole_pressure_pa(y, vy, ay, bha, speed_change);
        let emw = model.equivalent_mud_weight(bhp, y);
        Self {
            p,
            p_inertia,
            bhp,
            emw,
        }
    }

    pub(crate) fn of_row(model: &TwoMass, r: &Row) -> Self {
        Self::of(model, r.y, r.vy, r.ay, r.bha, r.speed_change)
    }
}

/// Values of one instant of the two-mass model.
pub(crate) struct Row {
    pub(crate) t: f64,
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) vx: f64,
    pub(crate) vy: f64,
    pub(crate) ax: f64,
    pub(crate) ay: f64,
    pub(crate) hook: f64,
    pub(crate) tension_top: f64,
    pub(crate) tension_bottom: f64,
    pub(crate) guide: f64,
    pub(crate) wall: f64,
    pub(crate) mud: f64,
    pub(crate) command: f64,
    pub(crate) top_stuck: bool,
    pub(crate) bha: Contact,
    /// Largest change of the BHA speed within the mud's round-trip time.
    pub(crate) speed_change: f64,
    pub(crate) gel_broken: bool,
}

impl Row {
    /// The instant with its pressures `d` at the bit ([`crate::sim::recorder::Instant`]: x is the
    /// platform, y the BHA, `swab_force_n` the mud's whole force on the BHA).
    pub(crate) fn instant(&self, d: &Derived) -> Instant {
        Instant {
            step: 0,
            t_s: self.t,
            hook_load_n: self.hook,
            x_m: self.x,
            y_m: self.y,
            vx_m_s: self.vx,
            vy_m_s: self.vy,
            ax_m_s2: self.ax,
            ay_m_s2: self.ay,
            tension_top_n: self.tension_top,
            tension_bottom_n: self.tension_bottom,
            swab_force_n: self.mud,
            friction_pressure_pa: d.p,
            inertial_pressure_pa: d.p_inertia,
            bottom_hole_pressure_pa: d.bhp,
            equivalent_mud_weight_kg_m3: d.emw,
            top_stuck: self.top_stuck,
            bit_stuck: self.bha.is_stuck(),
            bit_gel_broken: self.gel_broken,
            command_m: self.command,
            // The two-mass model has no transient mud.
            shoe_pressure_pa: f64::NAN,
            hole_bottom_pressure_pa: f64::NAN,
            flowline_flow_m3_s: f64::NAN,
            contacts: Some(ContactForces {
                guide_n: self.guide,
                wall_n: self.wall,
                mud_n: self.mud,
            }),
        }
    }
}

/// Stop the run when the state leaves the model's validity: the bit at the hole depth,
/// the block at the crown, or the pressure at the bit below zero.
pub(crate) fn check_validity(model: &TwoMass, r: &Row) -> Result<(), SimulationError> {
    check_validity_with(model, r, Derived::of_row(model, r).bhp)
}

/// [`check_validity`] with the bottom-hole pressure `bhp` of the instant given.
pub(crate) fn check_validity_with(
    model: &TwoMass,
    r: &Row,
    bhp: f64,
) -> Result<(), SimulationError> {
    let bit_depth_m = model.bit_depth_m - r.y;
    // A bit on bottom may move down by round-off (or the consistent mass's small reverse
    // motion as the top is pulled away): a micrometre is allowed.
    if bit_depth_m > model.hole_depth_m + BIT_DEPTH_ALLOWANCE_M {
        return Err(SimulationError::BitAtHoleDepth {
            t_s: r.t,
            bit_depth_m,
            hole_depth_m: model.hole_depth_m,
        });
    }
    if r.x >= model.crown_to_block_m {
        return Err(SimulationError::BlockAtCrown {
            t_s: r.t,
            block_travel_m: r.x,
            crown_to_block_m: model.crown_to_block_m,
        });
    }
    if bhp < 0.0 {
        return Err(SimulationError::NegativeBottomHolePressure {
            t_s: r.t,
            pressure_pa: bhp,
        });
    }
    Ok(())
}

/// Given a summary, update its extremes with one instant (a solver sample); given a trace,
/// append the instant as a row.
pub(crate) fn record_row(
    model: &TwoMass,
    summary: Option<&mut Summary>,
    trace: Option<&mut Trace>,
    r: &Row,
) {
    let i = r.instant(&Derived::of_row(model, r));
    if let Some(ps) = summary {
        let mut x = Extremes::of_summary(ps);
        x.update(&i);
        x.write_summary(ps);
    }
    if let Some(tr) = trace {
        push_row(tr, &i, &i.contacts.unwrap_or_default());
    }
}
