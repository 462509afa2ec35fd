//! The distributed string's recorder: rows at the output rate (interpolated between step
//! ends), every extreme and the element forces' envelope at every step.

use crate::mud::window::WindowTracker;
use crate::mud::window_cells::CellWindow;
use crate::sim::annulus_map::AnnulusPressureMap;
use crate::sim::explicit::Simulator;
use crate::sim::recorder::{push_row, ContactForces, Extremes, Instant, Recorder};
use crate::sim::results::Trace;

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
    /// The transient mud model's annulus pressure on every row (None without it).
    pub annulus: Option<AnnulusPressureMap>,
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
    /// The annulus pressures of the instant kept in `before` (transient mud).
    before_pressure: Vec<f64>,
    /// The window's edges at the transient model's open-hole cells, once seen.
    cells: Option<CellWindow>,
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
            before_pressure: Vec::new(),
            cells: None,
            record: RunRecord {
                trace: Trace::default(),
                extremes: Extremes::default(),
                force_max_n: static_force_n.to_vec(),
                force_max_time_s: vec![0.0; static_force_n.len()],
                force_min_n: static_force_n.to_vec(),
                force_min_time_s: vec![0.0; static_force_n.len()],
                force_times_s: Vec::new(),
                element_force_n: Vec::new(),
                annulus: None,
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
            sim.transient_mud().map(|tm| tm.annulus_pressures_pa()),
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
        pressure: Option<&[f64]>,
    ) {
        push_row(&mut self.record.trace, i, contacts);
        if let (Some(map), Some(p)) = (&mut self.record.annulus, pressure) {
            map.push(i.t_s, p, before.map(|w| (&self.before_pressure[..], w)));
        }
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
        let pressure = sim.transient_mud().map(|tm| tm.annulus_pressures_pa());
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
                    self.push(&row, &c, forces, Some(w), statics, pressure);
                }
                _ => self.push(i, &contacts, forces, None, statics, pressure),
            }
        }
        let t_next = self.rows as f64 * interval;
        if t_next < i.t_s + dt - tol {
            self.before = Some((*i, Self::contacts(sim, i)));
            if let Some(p) = pressure {
                self.before_pressure.clear();
                self.before_pressure.extend_from_slice(p);
            }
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
        shoe_pressure_pa: l(a.shoe_pressure_pa, b.shoe_pressure_pa),
        hole_bottom_pressure_pa: l(a.hole_bottom_pressure_pa, b.hole_bottom_pressure_pa),
        flowline_flow_m3_s: l(a.flowline_flow_m3_s, b.flowline_flow_m3_s),
        contacts: None,
    }
}

impl Recorder<Simulator> for StandardRecorder {
    fn record(&mut self, sim: &Simulator, i: &Instant) {
        let x = &mut self.record.extremes;
        match (sim.transient_mud(), x.window.is_some()) {
            (Some(tm), true) => {
                // The window from the pressure of every open-hole cell at this step
                // ([`crate::mud::window_cells`]); the share is not used.
                x.update_scalars(i);
                let w = x.window.as_mut().expect("checked");
                let cells = self.cells.get_or_insert_with(|| {
                    w.share_speed_m_s = None;
                    CellWindow::new(&w.window, tm.annulus_cells())
                });
                w.take(i.t_s, cells.margins(tm.annulus_pressures_pa(), 0.0));
            }
            _ => x.update(i),
        }
        if let (Some(tm), None) = (sim.transient_mud(), &self.record.annulus) {
            self.record.annulus = Some(AnnulusPressureMap::of(tm));
        }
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
