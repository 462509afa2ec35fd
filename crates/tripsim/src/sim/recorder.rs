//! What a run keeps, for both integrators: the trait that receives the instants a
//! simulator resolves, the extremes tracker, the trace's rows, and the distributed
//! string's recorder (rows at the output rate, every extreme and the element forces'
//! envelope at every step).
//!
//! Both simulators hand out [`Instant`]s: the distributed [`Simulator`](crate::sim::explicit::Simulator) one per step (every
//! step end; the recorder picks its rows among them), the two-mass
//! [`TwoMassSimulator`](crate::sim::event_driven::TwoMassSimulator) every solver instant (the
//! samples of each accepted step, each extreme refined on the dense output, both sides of
//! every switching event, the start) and, separately, the output rows it interpolates
//! between them. [`Extremes`] takes every extreme over those instants, the same way for
//! both.

use crate::mud::window::WindowTracker;

use crate::sim::results::{Summary, Trace};

/// Scalars of one instant, for a [`Recorder`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Instant {
    /// Step index n and time t_n.
    pub step: u64,
    pub t_s: f64,
    pub hook_load_n: f64,
    /// Node 0 (platform) and the bit: displacement, velocity, acceleration.
    pub x_m: f64,
    pub y_m: f64,
    pub vx_m_s: f64,
    pub vy_m_s: f64,
    pub ax_m_s2: f64,
    pub ay_m_s2: f64,
    /// Effective tension at the top and bottom of the drill pipe.
    pub tension_top_n: f64,
    pub tension_bottom_n: f64,
    /// Sum of the viscous mud forces applied (swab/surge), up positive.
    pub swab_force_n: f64,
    /// Frictional pressure change at the bit from the forces applied (viscous drop plus the
    /// gel or yield pressure of the mud contacts), Pa.
    pub friction_pressure_pa: f64,
    /// Inertial pressure change at the bit, Pa.
    pub inertial_pressure_pa: f64,
    pub bottom_hole_pressure_pa: f64,
    pub equivalent_mud_weight_kg_m3: f64,
    pub top_stuck: bool,
    pub bit_stuck: bool,
    pub bit_gel_broken: bool,
    pub command_m: f64,
    /// The annulus pressure at the casing shoe and at the hole bottom, Pa gauge, and the
    /// annulus's flow out of the well at the surface (the flowline to the trip tank,
    /// m3/s): the transient mud model's (`mud.transient`), NaN without it.
    pub shoe_pressure_pa: f64,
    pub hole_bottom_pressure_pa: f64,
    pub flowline_flow_m3_s: f64,
    /// The contacts' forces, where the simulator has them at the instant (the two-mass
    /// simulator); the distributed one gives them for its current instant by
    /// [`Simulator::contact_totals_n`](crate::sim::explicit::Simulator::contact_totals_n) (a scan over the nodes, for output rows only).
    pub contacts: Option<ContactForces>,
}

/// Receives every instant a simulator `S` resolves, once each: in time order, except that
/// the two-mass simulator hands out the extremes it refines inside a step after the step's
/// samples.
///
/// [`Self::record`] gets the solver instants, over which every extreme is taken.
/// [`Self::row`] gets output rows that are not solver instants: the two-mass simulator
/// calls it at each multiple of the output interval (the state from the step's dense
/// output); the distributed [`Simulator`](crate::sim::explicit::Simulator) never does (every output time is a step end,
/// handed to [`Self::record`]).
pub trait Recorder<S: ?Sized> {
    fn record(&mut self, sim: &S, instant: &Instant);
    fn row(&mut self, sim: &S, row: &Instant) {
        let _ = (sim, row);
    }
}

/// A recorder that keeps nothing (for benchmarks of the bare scheme, or a controller that
/// reads the simulator between advances).
impl<S: ?Sized> Recorder<S> for () {
    fn record(&mut self, _: &S, _: &Instant) {}
}

/// Forces of the contacts on the string at an instant, up positive, N: the columns
/// `guide_friction`, `bha_friction` and `mud_force` of the trace.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactForces {
    /// Guide-rail friction on the platform.
    pub guide_n: f64,
    /// Wellbore (wall) friction on the string.
    pub wall_n: f64,
    /// The mud's whole resistance: gel or yield stress plus the swab/surge drag.
    pub mud_n: f64,
}

/// A value with the time it was reached.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Extreme {
    pub value: f64,
    pub t_s: f64,
}

impl Extreme {
    pub(crate) fn new(value: f64) -> Self {
        Self { value, t_s: 0.0 }
    }
    #[inline]
    pub(crate) fn max(&mut self, v: f64, t: f64) {
        if v > self.value {
            *self = Self { value: v, t_s: t };
        }
    }
    #[inline]
    pub(crate) fn min(&mut self, v: f64, t: f64) {
        if v < self.value {
            *self = Self { value: v, t_s: t };
        }
    }
}

/// Extremes over every instant of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Extremes {
    pub peak_hook_load: Extreme,
    pub min_hook_load: Extreme,
    /// Largest pressure reduction (swab) and increase (surge) at the bit, friction plus
    /// inertia, as positive numbers (0 if never reached).
    pub max_swab_pressure: Extreme,
    pub max_surge_pressure: Extreme,
    pub min_bottom_hole_pressure: Extreme,
    pub max_bottom_hole_pressure: Extreme,
    pub min_equivalent_mud_weight: Extreme,
    pub max_equivalent_mud_weight: Extreme,
    /// Largest |acceleration| and |speed| of the top and of the bit.
    pub peak_top_acceleration: Extreme,
    pub peak_bit_acceleration: Extreme,
    pub peak_top_speed: Extreme,
    pub peak_bit_speed: Extreme,
    pub peak_tension_top: Extreme,
    pub peak_tension_bottom: Extreme,
    pub min_tension_bottom: Extreme,
    /// The annulus pressure against the pore/fracture window over the exposed open hole,
    /// when the run checks it: its least margins at every instant taken.
    pub window: Option<WindowTracker>,
}

impl Default for Extremes {
    fn default() -> Self {
        let hi = Extreme::new(f64::NEG_INFINITY);
        let lo = Extreme::new(f64::INFINITY);
        let zero = Extreme::new(0.0);
        Self {
            peak_hook_load: hi,
            min_hook_load: lo,
            max_swab_pressure: zero,
            max_surge_pressure: zero,
            min_bottom_hole_pressure: lo,
            max_bottom_hole_pressure: hi,
            min_equivalent_mud_weight: lo,
            max_equivalent_mud_weight: hi,
            peak_top_acceleration: zero,
            peak_bit_acceleration: zero,
            peak_top_speed: zero,
            peak_bit_speed: zero,
            peak_tension_top: hi,
            peak_tension_bottom: hi,
            min_tension_bottom: lo,
            window: None,
        }
    }
}

/// Number of quantities in [`Extremes::oriented`].
pub(crate) const METRICS: usize = 15;

impl Extremes {
    /// Take one instant: every extreme it exceeds is set to its value and time, the
    /// window's margins from the bit's pressure change spread by the share.
    #[inline]
    pub fn update(&mut self, i: &Instant) {
        self.update_scalars(i);
        if let Some(w) = &mut self.window {
            let p = i.friction_pressure_pa + i.inertial_pressure_pa;
            w.update(i.t_s, i.y_m, p);
        }
    }

    /// [`Self::update`] but for the window (which the caller takes from elsewhere: the
    /// transient model's cells).
    #[inline]
    pub fn update_scalars(&mut self, i: &Instant) {
        let t = i.t_s;
        self.peak_hook_load.max(i.hook_load_n, t);
        self.min_hook_load.min(i.hook_load_n, t);
        let p = i.friction_pressure_pa + i.inertial_pressure_pa;
        self.max_swab_pressure.max(-p, t);
        self.max_surge_pressure.max(p, t);
        self.min_bottom_hole_pressure
            .min(i.bottom_hole_pressure_pa, t);
        self.max_bottom_hole_pressure
            .max(i.bottom_hole_pressure_pa, t);
        self.min_equivalent_mud_weight
            .min(i.equivalent_mud_weight_kg_m3, t);
        self.max_equivalent_mud_weight
            .max(i.equivalent_mud_weight_kg_m3, t);
        self.peak_top_acceleration.max(i.ax_m_s2.abs(), t);
        self.peak_bit_acceleration.max(i.ay_m_s2.abs(), t);
        self.peak_top_speed.max(i.vx_m_s.abs(), t);
        self.peak_bit_speed.max(i.vy_m_s.abs(), t);
        self.peak_tension_top.max(i.tension_top_n, t);
        self.peak_tension_bottom.max(i.tension_bottom_n, t);
        self.min_tension_bottom.min(i.tension_bottom_n, t);
    }

    /// The extremes so far, each oriented so that larger is more extreme, in the order of
    /// [`Self::oriented_of`].
    pub(crate) fn oriented(&self) -> [f64; METRICS] {
        [
            self.peak_hook_load.value,
            -self.min_hook_load.value,
            self.max_surge_pressure.value,
            self.max_swab_pressure.value,
            self.max_bottom_hole_pressure.value,
            -self.min_bottom_hole_pressure.value,
            self.max_equivalent_mud_weight.value,
            -self.min_equivalent_mud_weight.value,
            self.peak_top_acceleration.value,
            self.peak_bit_acceleration.value,
            self.peak_top_speed.value,
            self.peak_bit_speed.value,
            self.peak_tension_top.value,
            self.peak_tension_bottom.value,
            -self.min_tension_bottom.value,
        ]
    }

    /// The quantities of one instant whose extremes are kept, each oriented so that larger
    /// is more extreme: hook load (max, min), pressure change at the bit (surge, swab),
    /// bottom-hole pressure (max, min), its EMW (max, min), accelerations and speeds of
    /// the top and the bit (|.|), tensions (top max, bottom max and min). An instant sets
    /// a new extreme exactly where one of them exceeds [`Self::oriented`].
    pub(crate) fn oriented_of(i: &Instant) -> [f64; METRICS] {
        let dp = i.friction_pressure_pa + i.inertial_pressure_pa;
        let (bhp, emw) = (i.bottom_hole_pressure_pa, i.equivalent_mud_weight_kg_m3);
        [
            i.hook_load_n,
            -i.hook_load_n,
            dp,
            -dp,
            bhp,
            -bhp,
            emw,
            -emw,
            i.ax_m_s2.abs(),
            i.ay_m_s2.abs(),
            i.vx_m_s.abs(),
            i.vy_m_s.abs(),
            i.tension_top_n,
            i.tension_bottom_n,
            -i.tension_bottom_n,
        ]
    }

    /// The extremes a summary holds (the time of the peak hook load; the other times are
    /// not kept there and read 0).
    pub(crate) fn of_summary(s: &Summary) -> Self {
        let e = |value| Extreme { value, t_s: 0.0 };
        Self {
            peak_hook_load: Extreme {
                value: s.peak_hook_load_n,
                t_s: s.peak_hook_load_time_s,
            },
            min_hook_load: e(s.min_hook_load_n),
            max_swab_pressure: e(s.max_swab_pressure_pa),
            max_surge_pressure: e(s.max_surge_pressure_pa),
            min_bottom_hole_pressure: e(s.min_bottom_hole_pressure_pa),
            max_bottom_hole_pressure: e(s.max_bottom_hole_pressure_pa),
            min_equivalent_mud_weight: e(s.min_equivalent_mud_weight_kg_m3),
            max_equivalent_mud_weight: e(s.max_equivalent_mud_weight_kg_m3),
            peak_top_acceleration: e(s.peak_top_acceleration_m_s2),
            peak_bit_acceleration: e(s.peak_bha_acceleration_m_s2),
            peak_top_speed: e(s.peak_top_speed_m_s),
            peak_bit_speed: e(s.peak_bha_speed_m_s),
            peak_tension_top: e(s.peak_tension_top_n),
            peak_tension_bottom: e(s.peak_tension_bottom_n),
            min_tension_bottom: e(s.min_tension_bottom_n),
            window: None,
        }
    }

    /// Write the extremes into a run's summary (values, and the time of the peak hook
    /// load).
    pub fn write_summary(&self, s: &mut Summary) {
        s.peak_hook_load_n = self.peak_hook_load.value;
        s.peak_hook_load_time_s = self.peak_hook_load.t_s;
        s.min_hook_load_n = self.min_hook_load.value;
        s.max_swab_pressure_pa = self.max_swab_pressure.value;
        s.max_surge_pressure_pa = self.max_surge_pressure.value;
        s.min_bottom_hole_pressure_pa = self.min_bottom_hole_pressure.value;
        s.max_bottom_hole_pressure_pa = self.max_bottom_hole_pressure.value;
        s.min_equivalent_mud_weight_kg_m3 = self.min_equivalent_mud_weight.value;
        s.max_equivalent_mud_weight_kg_m3 = self.max_equivalent_mud_weight.value;
        s.peak_top_acceleration_m_s2 = self.peak_top_acceleration.value;
        s.peak_bha_acceleration_m_s2 = self.peak_bit_acceleration.value;
        s.peak_top_speed_m_s = self.peak_top_speed.value;
        s.peak_bha_speed_m_s = self.peak_bit_speed.value;
        s.peak_tension_top_n = self.peak_tension_top.value;
        s.peak_tension_bottom_n = self.peak_tension_bottom.value;
        s.min_tension_bottom_n = self.min_tension_bottom.value;
        if let Some(w) = &self.window {
            s.set_window(w);
        }
    }
}

/// Append an instant to a trace as a row, with the contacts' forces at that instant.
pub(crate) fn push_row(tr: &mut Trace, i: &Instant, c: &ContactForces) {
    tr.t_s.push(i.t_s);
    tr.x_m.push(i.x_m);
    tr.y_m.push(i.y_m);
    tr.vx_m_s.push(i.vx_m_s);
    tr.vy_m_s.push(i.vy_m_s);
    tr.ax_m_s2.push(i.ax_m_s2);
    tr.ay_m_s2.push(i.ay_m_s2);
    tr.hook_load_n.push(i.hook_load_n);
    tr.tension_top_n.push(i.tension_top_n);
    tr.tension_bottom_n.push(i.tension_bottom_n);
    tr.guide_friction_n.push(c.guide_n);
    tr.bha_friction_n.push(c.wall_n);
    tr.mud_force_n.push(c.mud_n);
    tr.swab_pressure_pa.push(i.friction_pressure_pa);
    tr.inertial_pressure_pa.push(i.inertial_pressure_pa);
    tr.bottom_hole_pressure_pa.push(i.bottom_hole_pressure_pa);
    tr.equivalent_mud_weight_kg_m3
        .push(i.equivalent_mud_weight_kg_m3);
    tr.block_command_m.push(i.command_m);
    tr.shoe_pressure_pa.push(i.shoe_pressure_pa);
    tr.hole_bottom_pressure_pa.push(i.hole_bottom_pressure_pa);
    tr.flowline_flow_m3_s.push(i.flowline_flow_m3_s);
    tr.top_stuck.push(i.top_stuck);
    tr.bha_stuck.push(i.bit_stuck);
    tr.gel_broken.push(i.bit_gel_broken);
}
