//! What a run keeps, for both integrators: the trait that receives the instants a
//! simulator resolves, the extremes tracker, the trace's rows, and the distributed
//! string's recorder (rows at the output rate, every extreme and the element forces'
//! envelope at every step).
//!
//! Both simulators hand out [`Instant`]s: the distributed [`Simulator`] one per step (every
//! step end; the recorder picks its rows among them), the two-mass
//! [`TwoMassSimulator`](super::two_mass::TwoMassSimulator) every solver instant (the
//! samples of each accepted step, each extreme refined on the dense output, both sides of
//! every switching event, the start) and, separately, the output rows it interpolates
//! between them. [`Extremes`] takes every extreme over those instants, the same way for
//! both.

use super::{Instant, Simulator};
use crate::formation::WindowTracker;
use crate::simulation::{Summary, Trace};

/// Receives every instant a simulator `S` resolves, once each: in time order, except that
/// the two-mass simulator hands out the extremes it refines inside a step after the step's
/// samples.
///
/// [`Self::record`] gets the solver instants, over which every extreme is taken.
/// [`Self::row`] gets output rows that are not solver instants: the two-mass simulator
/// calls it at each multiple of the output interval (the state from the step's dense
/// output); the distributed [`Simulator`] never does (every output time is a step end,
/// handed to [`Self::record`]).
pub trait Recorder<S: ?Sized = Simulator> {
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
    /// Take one instant: every extreme it exceeds is set to its value and time.
    #[inline]
    pub fn update(&mut self, i: &Instant) {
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
        if let Some(w) = &mut self.window {
            w.update(t, i.y_m, p);
        }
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
    tr.top_stuck.push(i.top_stuck);
    tr.bha_stuck.push(i.bit_stuck);
    tr.gel_broken.push(i.bit_gel_broken);
}

/// Everything a [`StandardRecorder`] kept.
#[derive(Clone, Debug)]
pub struct RunRecord {
    /// Rows at the output interval: x = node 0, y = the bit.
    pub trace: Trace,
    pub extremes: Extremes,
    /// Largest and least axial force of each element over every instant, with the times.
    pub force_max_n: Vec<f64>,
    pub force_max_time_s: Vec<f64>,
    pub force_min_n: Vec<f64>,
    pub force_min_time_s: Vec<f64>,
    /// Times and rows of the sampled element-force table (axial force, tension positive).
    pub force_times_s: Vec<f64>,
    pub element_force_n: Vec<Vec<f64>>,
}

/// Rows every `steps_per_row` instants (instant 0 included), or at every multiple of an
/// output interval that need not be a whole number of steps ([`StandardRecorder::at_interval`]:
/// a row between two instants is interpolated linearly between them, as the two-mass
/// simulator's rows are between its solver instants), a row of element forces every
/// `rows_per_force_row` rows, and the extremes and force envelopes at every instant.
#[derive(Clone, Debug)]
pub struct StandardRecorder {
    steps_per_row: u64,
    /// Rows at the multiples of this interval instead (s), when set.
    interval_s: Option<f64>,
    rows_per_force_row: usize,
    rows: usize,
    /// The instant before the next row's time, its contacts and (for a row of element
    /// forces) its element forces, dynamic part.
    before: Option<(Instant, ContactForces)>,
    before_forces: Vec<f64>,
    record: RunRecord,
}

impl StandardRecorder {
    /// For a string of `elements` elements with `static_force_n` per element.
    pub fn new(steps_per_row: u64, rows_per_force_row: usize, static_force_n: &[f64]) -> Self {
        Self {
            steps_per_row: steps_per_row.max(1),
            interval_s: None,
            rows_per_force_row: rows_per_force_row.max(1),
            rows: 0,
            before: None,
            before_forces: Vec::new(),
            record: RunRecord {
                trace: Trace::default(),
                extremes: Extremes::default(),
                force_max_n: static_force_n.to_vec(),
                force_max_time_s: vec![0.0; static_force_n.len()],
                force_min_n: static_force_n.to_vec(),
                force_min_time_s: vec![0.0; static_force_n.len()],
                force_times_s: Vec::new(),
                element_force_n: Vec::new(),
            },
        }
    }

    /// Rows at t = k `interval_s` (k = 0, 1, ...), whatever the step: a row that falls
    /// between two instants is interpolated linearly between them.
    pub fn at_interval(interval_s: f64, rows_per_force_row: usize, static_force_n: &[f64]) -> Self {
        let mut r = Self::new(1, rows_per_force_row, static_force_n);
        r.interval_s = Some(interval_s);
        r
    }

    /// Track the window over the exposed open hole at every instant.
    pub fn track_window(&mut self, window: WindowTracker) {
        self.record.extremes.window = Some(window);
    }

    pub fn record(&self) -> &RunRecord {
        &self.record
    }

    pub fn into_record(self) -> RunRecord {
        self.record
    }

    fn contacts(sim: &Simulator, i: &Instant) -> ContactForces {
        let (guide_n, wall_n, mud_n) = sim.contact_totals_n();
        ContactForces {
            guide_n,
            wall_n,
            mud_n: mud_n + i.swab_force_n,
        }
    }

    fn row(&mut self, sim: &Simulator, i: &Instant) {
        let contacts = Self::contacts(sim, i);
        self.push(
            i,
            &contacts,
            sim.element_dynamic_forces_n(),
            None,
            &sim.model().element_static_force_n,
        );
    }

    /// Push a row; with `before` (the earlier instant's element forces and the weight of
    /// the later one) the element forces are interpolated.
    fn push(
        &mut self,
        i: &Instant,
        contacts: &ContactForces,
        forces: &[f64],
        before: Option<f64>,
        static_force_n: &[f64],
    ) {
        push_row(&mut self.record.trace, i, contacts);
        if self.rows % self.rows_per_force_row == 0 {
            self.record.force_times_s.push(i.t_s);
            let row = match before {
                None => forces
                    .iter()
                    .zip(static_force_n)
                    .map(|(d, s)| d + s)
                    .collect(),
                Some(w) => forces
                    .iter()
                    .zip(&self.before_forces)
                    .zip(static_force_n)
                    .map(|((b, a), s)| a + w * (b - a) + s)
                    .collect(),
            };
            self.record.element_force_n.push(row);
        }
        self.rows += 1;
    }

    /// Rows at the multiples of `interval` up to instant `i`, and the instant kept when
    /// the next row falls before the next instant.
    fn rows_at_interval(&mut self, sim: &Simulator, i: &Instant, interval: f64) {
        let dt = sim.time_step_s();
        let tol = 1e-9 * dt;
        let statics = &sim.model().element_static_force_n;
        loop {
            let t_row = self.rows as f64 * interval;
            if i.t_s < t_row - tol {
                break;
            }
            let contacts = Self::contacts(sim, i);
            let forces = sim.element_dynamic_forces_n();
            match self.before {
                Some((a, ca)) if i.t_s - t_row > tol && t_row > a.t_s => {
                    let w = (t_row - a.t_s) / (i.t_s - a.t_s);
                    let row = lerp_instant(&a, i, w, t_row);
                    let c = ContactForces {
                        guide_n: ca.guide_n + w * (contacts.guide_n - ca.guide_n),
                        wall_n: ca.wall_n + w * (contacts.wall_n - ca.wall_n),
                        mud_n: ca.mud_n + w * (contacts.mud_n - ca.mud_n),
                    };
                    self.push(&row, &c, forces, Some(w), statics);
                }
                _ => self.push(i, &contacts, forces, None, statics),
            }
        }
        let t_next = self.rows as f64 * interval;
        if t_next < i.t_s + dt - tol {
            self.before = Some((*i, Self::contacts(sim, i)));
            if self.rows % self.rows_per_force_row == 0 {
                self.before_forces.clear();
                self.before_forces
                    .extend_from_slice(sim.element_dynamic_forces_n());
            }
        } else {
            self.before = None;
        }
    }
}

/// The instant at time `t_s` between `a` and `b`, weight `w` of `b`: every value linear
/// between them, the flags and the step of the nearer one.
fn lerp_instant(a: &Instant, b: &Instant, w: f64, t_s: f64) -> Instant {
    let l = |x: f64, y: f64| x + w * (y - x);
    let near = if w < 0.5 { a } else { b };
    Instant {
        step: near.step,
        t_s,
        hook_load_n: l(a.hook_load_n, b.hook_load_n),
        x_m: l(a.x_m, b.x_m),
        y_m: l(a.y_m, b.y_m),
        vx_m_s: l(a.vx_m_s, b.vx_m_s),
        vy_m_s: l(a.vy_m_s, b.vy_m_s),
        ax_m_s2: l(a.ax_m_s2, b.ax_m_s2),
        ay_m_s2: l(a.ay_m_s2, b.ay_m_s2),
        tension_top_n: l(a.tension_top_n, b.tension_top_n),
        tension_bottom_n: l(a.tension_bottom_n, b.tension_bottom_n),
        swab_force_n: l(a.swab_force_n, b.swab_force_n),
        friction_pressure_pa: l(a.friction_pressure_pa, b.friction_pressure_pa),
        inertial_pressure_pa: l(a.inertial_pressure_pa, b.inertial_pressure_pa),
        bottom_hole_pressure_pa: l(a.bottom_hole_pressure_pa, b.bottom_hole_pressure_pa),
        equivalent_mud_weight_kg_m3: l(
            a.equivalent_mud_weight_kg_m3,
            b.equivalent_mud_weight_kg_m3,
        ),
        top_stuck: near.top_stuck,
        bit_stuck: near.bit_stuck,
        bit_gel_broken: near.bit_gel_broken,
        command_m: l(a.command_m, b.command_m),
        contacts: None,
    }
}

impl Recorder for StandardRecorder {
    fn record(&mut self, sim: &Simulator, i: &Instant) {
        self.record.extremes.update(i);
        let r = &mut self.record;
        envelope(
            i.t_s,
            sim.element_dynamic_forces_n(),
            &sim.model().element_static_force_n,
            &mut r.force_max_n,
            &mut r.force_max_time_s,
            &mut r.force_min_n,
            &mut r.force_min_time_s,
        );
        match self.interval_s {
            Some(interval) => self.rows_at_interval(sim, i, interval),
            None => {
                if i.step % self.steps_per_row == 0 {
                    self.row(sim, i);
                }
            }
        }
    }
}

/// Update the force envelope (largest and least axial force of each element, with the
/// times) with the forces `dynamic + statics` at time `t`. A function of its own so that
/// every slice is a separate argument (no overlap for the compiler to fear); branch-free.
#[inline(never)]
fn envelope(
    t: f64,
    dynamic: &[f64],
    statics: &[f64],
    max: &mut [f64],
    max_t: &mut [f64],
    min: &mut [f64],
    min_t: &mut [f64],
) {
    let len = dynamic.len();
    let (statics, max, max_t) = (&statics[..len], &mut max[..len], &mut max_t[..len]);
    let (min, min_t) = (&mut min[..len], &mut min_t[..len]);
    for e in 0..len {
        let f = dynamic[e] + statics[e];
        let (hi, lo) = (f > max[e], f < min[e]);
        max[e] = if hi { f } else { max[e] };
        max_t[e] = if hi { t } else { max_t[e] };
        min[e] = if lo { f } else { min[e] };
        min_t[e] = if lo { t } else { min_t[e] };
    }
}
