//! Terminal output: the model table of `check`, the run summary, the progress bar.

use indicatif::{ProgressBar, ProgressStyle};
use std::cell::RefCell;
use std::fmt::Write;
use std::time::{Duration, Instant};
use tripsim::rheology::{FlowModel, FlowRegime};
use tripsim::scenario::ScenarioFile;
use tripsim::simulation::Summary;
use tripsim::two_mass::ModelReport;

/// The name a value has in scenario files (its serde spelling).
pub fn serde_name<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|j| j.as_str().map(str::to_string))
        .unwrap_or_default()
}

fn row(s: &mut String, label: &str, value: String) {
    let _ = writeln!(s, "  {label:<46} {value}");
}

/// A pressure in SI and field units: "1234.5 Pa (0.179 psi)".
fn pa_psi(p: f64) -> String {
    use tripsim::units::{from_si, Dimension};
    let psi = from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    format!("{p:.1} Pa ({psi:.2} psi)")
}

/// A force in SI and field units.
fn n_lbf(f: f64) -> String {
    use tripsim::units::{from_si, Dimension};
    let lbf = from_si(f, "lbf", Dimension::Force).unwrap_or(f64::NAN);
    format!("{f:.1} N ({lbf:.0} lbf)")
}

/// The model a scenario becomes, in SI (pressures and forces also in psi and lbf) with
/// derived quantities: the string and mud always, the two-mass model's quantities when
/// the run tables are given (`d`).
pub fn model_table(
    sc: &ScenarioFile,
    d: Option<&ModelReport>,
    gel: &tripsim::trip_speeds::GelBreaking,
) -> String {
    let mut s = String::new();
    well_and_string_rows(&mut s, sc);
    if let Some(d) = d {
        two_mass_rows(&mut s, sc, d);
    }
    mud_rows(&mut s, sc, gel);
    if let Some(d) = d {
        friction_rows(&mut s, d);
    }
    s
}

/// The "well and string" rows of the model table: depths, lengths, masses, EA, wave speed.
fn well_and_string_rows(s: &mut String, sc: &ScenarioFile) {
    let wb = sc.wellbore();
    let sm = tripsim::geometry::StringMasses::new(wb.well, wb.string, wb.mud.density_kg_m3);
    let _ = writeln!(s, "well and string");
    row(s, "bit depth", format!("{:.3} m", sc.well.bit_depth_m));
    row(s, "hole depth", format!("{:.3} m", sc.well.hole_depth_m));
    row(
        s,
        "drill pipe length L",
        format!("{:.3} m", sm.pipe_length_m),
    );
    row(s, "BHA length", format!("{:.3} m", wb.bha_length_m()));
    row(
        s,
        "pipe plain-body mass per length",
        format!(
            "{:.3} kg/m",
            tripsim::geometry::plain_mass_per_length(
                sc.string.pipe_outer_diameter_m,
                sc.string.pipe_inner_diameter_m,
                sc.string.steel_density_kg_m3
            )
        ),
    );
    row(
        s,
        "pipe adjusted mass per length",
        format!("{:.3} kg/m", sc.string.pipe_mass_per_length_kg_m),
    );
    row(
        s,
        "buoyancy factor 1 - rho_f/rho_s",
        format!("{:.5}", sm.buoyancy_factor),
    );
    row(
        s,
        "string mass in air (pipe + BHA)",
        format!("{:.1} kg", sm.pipe_steel_mass_kg + sm.bha_steel_mass_kg),
    );
    row(
        s,
        "string weight buoyed",
        n_lbf(sm.pipe_buoyed_weight_n + sm.bha_buoyed_weight_n),
    );
    row(
        s,
        "BHA mass in air",
        format!("{:.1} kg", sm.bha_steel_mass_kg),
    );
    let ea = sc.string.youngs_modulus_pa
        * tripsim::geometry::ring_area(
            sc.string.pipe_outer_diameter_m,
            sc.string.pipe_inner_diameter_m,
        );
    row(s, "EA", format!("{ea:.6e} N"));
    row(
        s,
        "axial wave speed",
        format!(
            "{:.1} m/s",
            (ea / sc.string.pipe_mass_per_length_kg_m).sqrt()
        ),
    );
}

/// The two-mass model's rows of the model table: its string quantities, the "dynamics"
/// and the "hoisting" sections.
fn two_mass_rows(s: &mut String, sc: &ScenarioFile, d: &ModelReport) {
    row(
        s,
        "travelling mass (topdrive + block + hook)",
        format!("{:.1} kg", d.travelling_mass_kg),
    );
    row(s, "k = EA/L", format!("{:.6e} N/m", d.stiffness_n_m));
    row(
        s,
        "static stretch f (eq. 9)",
        format!("{:.4} m", d.static_stretch_m),
    );
    row(s, "hook load at rest", n_lbf(d.hook_load_at_rest_n));
    let _ = writeln!(s, "dynamics");
    let model = match &sc.model {
        tripsim::scenario::ModelKind::TwoMass => "two-mass (the paper's model)".to_string(),
        tripsim::scenario::ModelKind::Distributed { mesh, .. }
            if *mesh == tripsim::trip::run::COARSE_MESH =>
        {
            "coarse (one element per annular section, lumped mass)".to_string()
        }
        tripsim::scenario::ModelKind::Distributed {
            mesh,
            mass,
            time_step_s,
        } => format!(
            "distributed: {}, {} mass, {}",
            match mesh {
                tripsim::distributed::Mesh::Elements(n) => format!("{n} elements"),
                tripsim::distributed::Mesh::ElementLength(h) => format!("{h} m elements"),
            },
            serde_name(mass),
            time_step_s.map_or("Courant time step".to_string(), |dt| format!(
                "time step {dt} s"
            ))
        ),
    };
    row(s, "string model", model);
    row(
        s,
        "natural frequencies (two-mass, hoist holding)",
        format!(
            "{:.4} Hz, {:.4} Hz",
            d.natural_frequencies_hz[0], d.natural_frequencies_hz[1]
        ),
    );
    row(
        s,
        "top fixed: two-mass / continuum",
        format!(
            "{:.4} Hz / {:.4} Hz",
            d.fixed_top_two_mass_frequency_hz, d.fixed_top_continuum_frequency_hz
        ),
    );
    row(
        s,
        "string damping c (viscous + structural)",
        format!("{:.2} N s/m", d.damping_n_s_m),
    );
    row(
        s,
        "structural part (eta k / omega_ref)",
        format!(
            "{:.2} N s/m at {:.4} Hz",
            d.structural_damping_n_s_m, d.structural_reference_hz
        ),
    );
    let _ = writeln!(s, "hoisting");
    match d.line_stiffness_n_m {
        Some(k) => row(
            s,
            "drilling line stiffness at the hook",
            format!("{k:.4e} N/m"),
        ),
        None => row(s, "hoist input", "prescribed hook force".into()),
    }
    row(s, "block efficiency", format!("{:.4}", d.block_efficiency));
    row(
        s,
        "fast-line tension hoisting the static load",
        n_lbf(d.fast_line_tension_hoisting_n),
    );
    row(
        s,
        "derrick load hoisting the static load",
        n_lbf(d.derrick_load_hoisting_n),
    );
}

/// The "mud" rows of the model table: rheology, flow model, hydrostatic and gel pressures.
fn mud_rows(s: &mut String, sc: &ScenarioFile, gel: &tripsim::trip_speeds::GelBreaking) {
    let g = tripsim::GRAVITY_M_S2;
    let _ = writeln!(s, "mud");
    let (tau_y, n, k) = sc.mud.rheology.herschel_bulkley();
    row(
        s,
        "rheology (as Herschel-Bulkley tau_y, n, K)",
        format!(
            "{}: {tau_y:.4} Pa, {n:.4}, {k:.5} Pa s^n{}",
            serde_name(&sc.mud.rheology.kind()),
            if sc.mud.fann.is_some() {
                " (fitted to Fann readings)"
            } else {
                ""
            }
        ),
    );
    row(
        s,
        "flow model, string end, clinging constant",
        format!(
            "{}, {}, {}",
            serde_name(&sc.mud.flow_model),
            serde_name(&sc.string.end),
            match sc.mud.clinging {
                tripsim::swab::Clinging::Given(k) => format!("{k} (given)"),
                tripsim::swab::Clinging::Computed => "computed".to_string(),
            }
        ),
    );
    row(
        s,
        "hydrostatic pressure at the bit",
        pa_psi(sc.mud.density_kg_m3 * g * sc.well.true_vertical_depth_m(sc.well.bit_depth_m)),
    );
    row(
        s,
        "gel strength",
        format!(
            "{:.3} Pa ({:.2} lbf/100ft2)",
            sc.mud.gel_strength_pa,
            sc.mud.gel_strength_pa / tripsim::units::LBF_PER_100FT2_PA
        ),
    );
    if let Some(ageing) = &sc.mud.gel_ageing {
        row(s, "gel build-up with rest time", ageing.to_string());
    }
    row(s, "gel-breaking pressure, annulus", pa_psi(gel.annulus_pa));
    row(
        s,
        "gel-breaking pressure, bore",
        gel.bore_pa
            .map_or("none (closed end: float valve)".to_string(), pa_psi),
    );
    row(
        s,
        "gel-breaking pressure at the bit",
        format!(
            "{} ({} governs)",
            pa_psi(gel.pressure_pa),
            serde_name(&gel.governing)
        ),
    );
}

/// The "friction" rows of the model table: guide, wellbore, gel and yield-stress forces.
fn friction_rows(s: &mut String, d: &ModelReport) {
    let _ = writeln!(s, "friction");
    row(
        s,
        "guide friction static / kinetic",
        format!(
            "{:.1} N / {:.1} N",
            d.guide_friction.static_limit_n, d.guide_friction.kinetic_n
        ),
    );
    row(
        s,
        "wellbore friction static / kinetic",
        format!(
            "{:.1} N / {:.1} N",
            d.wall_friction.static_limit_n, d.wall_friction.kinetic_n
        ),
    );
    row(s, "gel breaking force", n_lbf(d.gel_breaking_force_n));
    row(s, "mud yield-stress force", n_lbf(d.mud_yield_force_n));
    row(
        s,
        "static resistance at the BHA",
        n_lbf(d.bha_static_resistance_n),
    );
}

/// Headline results of a run.
pub fn summary_table(name: &str, m: &Summary, elapsed: Duration, simulated_s: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "tripsim run: {name}");
    row(
        &mut s,
        "static stretch",
        format!("{:.4} m", m.static_stretch_m),
    );
    row(
        &mut s,
        "hook load at rest",
        format!("{:.1} kN", m.static_hook_load_n / 1e3),
    );
    row(
        &mut s,
        "peak hook load",
        format!(
            "{:.1} kN at {:.3} s",
            m.peak_hook_load_n / 1e3,
            m.peak_hook_load_time_s
        ),
    );
    row(
        &mut s,
        "topdrive starts",
        m.top_breakaway_time_s
            .map_or("never".into(), |t| format!("{t:.4} s")),
    );
    row(
        &mut s,
        "BHA breakaway",
        m.bha_breakaway_time_s
            .map_or("never".into(), |t| format!("{t:.4} s")),
    );
    row(
        &mut s,
        "max swab pressure",
        format!("{:.1} kPa", m.max_swab_pressure_pa / 1e3),
    );
    row(
        &mut s,
        "bottom-hole pressure min / max",
        format!(
            "{:.1} / {:.1} kPa (EMW {:.1} / {:.1} kg/m3)",
            m.min_bottom_hole_pressure_pa / 1e3,
            m.max_bottom_hole_pressure_pa / 1e3,
            m.min_equivalent_mud_weight_kg_m3,
            m.max_equivalent_mud_weight_kg_m3
        ),
    );
    row(
        &mut s,
        "max surge pressure",
        format!("{:.1} kPa", m.max_surge_pressure_pa / 1e3),
    );
    window_rows(&mut s, m);
    row(
        &mut s,
        "peak acceleration top / BHA",
        format!(
            "{:.4} / {:.4} m/s2",
            m.peak_top_acceleration_m_s2, m.peak_bha_acceleration_m_s2
        ),
    );
    row(
        &mut s,
        "peak tension top / bottom of pipe",
        format!(
            "{:.1} / {:.1} kN",
            m.peak_tension_top_n / 1e3,
            m.peak_tension_bottom_n / 1e3
        ),
    );
    row(
        &mut s,
        "final position top / BHA",
        format!("{:.4} / {:.4} m", m.final_x_m, m.final_y_m),
    );
    row(
        &mut s,
        "energy in / dissipated / balance error",
        format!(
            "{:.4e} / {:.4e} / {:.2e} J",
            m.energy_input_j, m.energy_dissipated_j, m.energy_balance_error_j
        ),
    );
    row(
        &mut s,
        "steps accepted / rejected, switching events",
        format!(
            "{} / {}, {}",
            m.steps_accepted, m.steps_rejected, m.switching_events
        ),
    );
    row(
        &mut s,
        "wall time",
        format!(
            "{:.3} ms for {simulated_s} s simulated",
            elapsed.as_secs_f64() * 1e3
        ),
    );
    s
}

/// The run's window rows: the least pore margin and the largest fracture excess over the
/// exposed open hole and the run, with when and where, and the verdict.
fn window_rows(s: &mut String, m: &Summary) {
    use tripsim::units::{from_si, Dimension};
    let Some(verdict) = m.window_verdict else {
        return;
    };
    let psi = |p: f64| from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    let at =
        |v: Option<f64>, t: Option<f64>, md: Option<f64>, tvd: Option<f64>| match (v, t, md, tvd) {
            (Some(v), Some(t), Some(md), Some(tvd)) => format!(
                "{:.1} kPa ({:.1} psi) at {t:.3} s, {md:.1} m MD ({tvd:.1} m TVD)",
                v / 1e3,
                psi(v)
            ),
            _ => "not given".to_string(),
        };
    row(
        s,
        "least pore margin (open hole)",
        at(
            m.min_pore_margin_pa,
            m.min_pore_margin_time_s,
            m.pore_critical_depth_m,
            m.pore_critical_tvd_m,
        ),
    );
    row(
        s,
        "largest fracture excess (open hole)",
        at(
            m.max_fracture_excess_pa,
            m.max_fracture_excess_time_s,
            m.fracture_critical_depth_m,
            m.fracture_critical_tvd_m,
        ),
    );
    // The hydrostatic alone is not checked apart here: the moving string's verdict.
    let text = verdict_text(verdict, tripsim::trip_speeds::Verdict::Inside);
    row(s, "window verdict", text);
}

/// Progress of a run on standard error: on a terminal a bar that appears once the run has
/// taken longer than a second; otherwise (a log file, a pipe) a plain line from a timer
/// thread after [`PLAIN_FIRST`] and then every [`PLAIN_EVERY`], with the fraction last
/// reported, so that a line comes even while the simulation's fraction stands still.
pub struct Progress {
    started: Instant,
    bar: RefCell<Option<ProgressBar>>,
    /// Not a terminal: the fraction last reported (f64 bits) and the timer thread's stop.
    plain: Option<PlainProgress>,
}

struct PlainProgress {
    fraction: std::sync::Arc<std::sync::atomic::AtomicU64>,
    stop: Option<std::sync::mpsc::Sender<()>>,
    timer: Option<std::thread::JoinHandle<()>>,
}

/// First plain progress line after this long.
pub const PLAIN_FIRST: Duration = Duration::from_secs(2);
/// Then a plain progress line this often.
pub const PLAIN_EVERY: Duration = Duration::from_secs(5);

impl Progress {
    pub fn new(started: Instant) -> Self {
        use std::io::IsTerminal;
        let plain = (!std::io::stderr().is_terminal()).then(|| {
            let fraction = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(0));
            let (stop, stopped) = std::sync::mpsc::channel::<()>();
            let shared = fraction.clone();
            let timer = std::thread::spawn(move || {
                let mut wait = PLAIN_FIRST;
                // A message or a dropped sender ends the timer.
                while let Err(std::sync::mpsc::RecvTimeoutError::Timeout) =
                    stopped.recv_timeout(wait)
                {
                    wait = PLAIN_EVERY;
                    let f = f64::from_bits(shared.load(std::sync::atomic::Ordering::Relaxed));
                    use std::io::Write;
                    let _ = writeln!(
                        std::io::stderr(),
                        "simulating: {:.0}% after {:.0} s",
                        f * 100.0,
                        started.elapsed().as_secs_f64()
                    );
                }
            });
            PlainProgress {
                fraction,
                stop: Some(stop),
                timer: Some(timer),
            }
        });
        Self {
            started,
            bar: RefCell::new(None),
            plain,
        }
    }

    pub fn update(&self, fraction: f64) {
        if let Some(p) = &self.plain {
            p.fraction
                .store(fraction.to_bits(), std::sync::atomic::Ordering::Relaxed);
            return;
        }
        let mut bar = self.bar.borrow_mut();
        if bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            let b = ProgressBar::new(1000);
            b.set_style(
                ProgressStyle::with_template("simulating [{bar:40}] {percent}% ({elapsed})")
                    .expect("static template")
                    .progress_chars("=> "),
            );
            *bar = Some(b);
        }
        if let Some(b) = bar.as_ref() {
            b.set_position((fraction * 1000.0) as u64);
        }
    }

    pub fn finish(&self) {
        if let Some(stop) = self.plain.as_ref().and_then(|p| p.stop.as_ref()) {
            let _ = stop.send(());
        }
        if let Some(b) = self.bar.borrow_mut().take() {
            b.finish_and_clear();
        }
    }
}

impl Drop for PlainProgress {
    fn drop(&mut self) {
        drop(self.stop.take());
        if let Some(timer) = self.timer.take() {
            let _ = timer.join();
        }
    }
}

/// The label of a flow regime under the flow model that solved it: under
/// `mud.flow_model = "laminar"` every flow is solved laminar whatever its Reynolds number
/// (marked `*` where Re would put it elsewhere); under API RP 13D the regime is the one
/// its Reynolds limits give, and the friction factor is the standard's blend.
fn regime_label(model: FlowModel, regime: FlowRegime, flowing: bool) -> String {
    if !flowing {
        return "no flow".to_string();
    }
    let by_re = serde_name(&regime);
    match model {
        FlowModel::LaminarOnly if regime == FlowRegime::Laminar => "laminar".to_string(),
        FlowModel::LaminarOnly => "laminar*".to_string(),
        FlowModel::ApiRp13d => by_re,
    }
}

/// Per-section table of a steady surge/swab calculation and its window verdict.
pub fn swab_table(
    name: &str,
    r: &tripsim::trip_speeds::SteadySwab,
    flow_model: FlowModel,
) -> String {
    let mut s = String::new();
    swab_heading(&mut s, name, r, flow_model);
    swab_section_rows(&mut s, r, flow_model);
    swab_pressure_rows(&mut s, r);
    s
}

/// The heading of the swab table: the direction and speed of the trip and the flow model.
fn swab_heading(
    s: &mut String,
    name: &str,
    r: &tripsim::trip_speeds::SteadySwab,
    flow_model: FlowModel,
) {
    use tripsim::units::{from_si, Dimension};
    let ft_min = |v: f64| from_si(v.abs(), "ft/min", Dimension::Speed).unwrap_or(f64::NAN);
    let _ = writeln!(s, "tripsim swab: {name}");
    let direction = if r.speed_m_s > 0.0 {
        "pulling out (swab)"
    } else if r.speed_m_s < 0.0 {
        "running in (surge)"
    } else {
        "at rest"
    };
    if r.peak_factor == 1.0 {
        let _ = writeln!(
            s,
            "{direction} at {:.3} m/s ({:.1} ft/min), bit at {:.1} m (TVD {:.1} m)",
            r.speed_m_s.abs(),
            ft_min(r.speed_m_s),
            r.bit_depth_m,
            r.true_vertical_depth_m
        );
    } else {
        let _ = writeln!(
            s,
            "{direction} at a peak of {:.3} m/s ({:.1} ft/min) = {} x the average {:.3} m/s ({:.1} ft/min), bit at {:.1} m (TVD {:.1} m)",
            r.speed_m_s.abs(),
            ft_min(r.speed_m_s),
            r.peak_factor,
            r.average_speed_m_s.abs(),
            ft_min(r.average_speed_m_s),
            r.bit_depth_m,
            r.true_vertical_depth_m
        );
    }
    let _ = writeln!(
        s,
        "flow model: {}",
        match flow_model {
            FlowModel::ApiRp13d =>
                "API RP 13D (regime by Reynolds number; blended friction factor)",
            FlowModel::LaminarOnly =>
                "laminar at any Reynolds number (* : Re beyond the laminar limit)",
        }
    );
}

/// The per-section rows of the swab table, with the bore columns when the bore flows.
fn swab_section_rows(s: &mut String, r: &tripsim::trip_speeds::SteadySwab, flow_model: FlowModel) {
    use tripsim::units::{from_si, Dimension};
    let psi = |p: f64| from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    let moving = r.speed_m_s != 0.0;
    let open = r.sections.iter().any(|x| x.bore_velocity_m_s != 0.0);
    let _ = write!(
        s,
        "  {:>15} {:>7} {:>7} {:>9} {:>6} {:>8} {:>8} {:>13} {:>10} {:>8}",
        "depth [m]",
        "Dp [in]",
        "Dh [in]",
        "v_m [m/s]",
        "K_c",
        "v_e [m/s]",
        "Re",
        "regime",
        "dP [kPa]",
        "dP [psi]"
    );
    if open {
        let _ = write!(s, " {:>10} {:>13}", "v_bore", "bore regime");
    }
    let _ = writeln!(s);
    for sec in &r.sections {
        let _ = write!(
            s,
            "  {:>7.1}-{:<7.1} {:>7.3} {:>7.3} {:>9.4} {:>6.3} {:>8.4} {:>8.0} {:>13} {:>10.1} {:>8.1}",
            sec.top_m,
            sec.top_m + sec.length_m,
            sec.pipe_od_m / 0.0254,
            sec.hole_diameter_m / 0.0254,
            sec.annular_velocity_m_s,
            sec.clinging_constant,
            sec.effective_velocity_m_s,
            sec.reynolds,
            if sec.plugged {
                "plugged".to_string()
            } else {
                regime_label(flow_model, sec.regime, moving && sec.effective_velocity_m_s > 0.0)
            },
            sec.pressure_change_pa / 1e3,
            psi(sec.pressure_change_pa)
        );
        if open {
            let _ = write!(
                s,
                " {:>10.4} {:>13}",
                sec.bore_velocity_m_s,
                regime_label(flow_model, sec.bore_regime, sec.bore_velocity_m_s != 0.0)
            );
        }
        let _ = writeln!(s);
    }
}

/// The pressure rows of the swab table: at the bit, against the window, and the verdict.
fn swab_pressure_rows(s: &mut String, r: &tripsim::trip_speeds::SteadySwab) {
    use tripsim::units::{from_si, Dimension};
    let psi = |p: f64| from_si(p, "psi", Dimension::Pressure).unwrap_or(f64::NAN);
    let ppg = |d: f64| from_si(d, "ppg", Dimension::Density).unwrap_or(f64::NAN);
    row(
        s,
        "pressure change at the bit",
        format!(
            "{:.1} kPa ({:.1} psi)",
            r.pressure_change_pa / 1e3,
            psi(r.pressure_change_pa)
        ),
    );
    row(
        s,
        "hydrostatic pressure",
        format!(
            "{:.1} kPa ({:.1} psi)",
            r.hydrostatic_pressure_pa / 1e3,
            psi(r.hydrostatic_pressure_pa)
        ),
    );
    row(
        s,
        "bottom-hole pressure",
        format!(
            "{:.1} kPa ({:.1} psi), EMW {:.1} kg/m3 ({:.3} ppg)",
            r.bottom_hole_pressure_pa / 1e3,
            psi(r.bottom_hole_pressure_pa),
            r.equivalent_mud_weight_kg_m3,
            ppg(r.equivalent_mud_weight_kg_m3)
        ),
    );
    let w = &r.window;
    if w.pore_critical_depth_m
        .or(w.fracture_critical_depth_m)
        .is_some()
    {
        row(
            s,
            "window checked over",
            "the exposed open hole, casing shoe to hole depth".to_string(),
        );
    }
    // Each edge at its critical depth: where the margin to it is least.
    let edge = |label: &str,
                emw: Option<f64>,
                p: Option<f64>,
                left: Option<f64>,
                at: (Option<f64>, Option<f64>),
                s: &mut String| {
        if let (Some(p), Some(left), (Some(md), Some(tvd))) = (p, left, at) {
            let emw = emw.map_or(String::new(), |e| {
                format!(", EMW {e:.1} kg/m3 ({:.3} ppg)", ppg(e))
            });
            let left_ppg = if tvd > 0.0 {
                format!(", {:.3} ppg", ppg(left / (tripsim::GRAVITY_M_S2 * tvd)))
            } else {
                String::new()
            };
            row(
                s,
                label,
                format!(
                    "least margin at {md:.1} m MD ({tvd:.1} m TVD): edge {:.1} kPa ({:.1} psi){emw}; margin left {:.1} kPa ({:.1} psi{left_ppg})",
                    p / 1e3,
                    psi(p),
                    left / 1e3,
                    psi(left),
                ),
            );
        } else {
            row(s, label, "not given".to_string());
        }
    };
    edge(
        "pore pressure + trip margin",
        w.lower_emw_kg_m3,
        w.lower_pressure_pa,
        w.margin_above_lower_pa,
        (w.pore_critical_depth_m, w.pore_critical_tvd_m),
        s,
    );
    edge(
        "fracture pressure - trip margin",
        w.upper_emw_kg_m3,
        w.upper_pressure_pa,
        w.margin_below_upper_pa,
        (w.fracture_critical_depth_m, w.fracture_critical_tvd_m),
        s,
    );
    row(s, "verdict", verdict_text(w.verdict, w.at_rest));
}

fn verdict_text(
    v: tripsim::trip_speeds::Verdict,
    at_rest: tripsim::trip_speeds::Verdict,
) -> String {
    use tripsim::trip_speeds::Verdict;
    let moving = match v {
        Verdict::Inside => "inside the window",
        Verdict::BelowPorePlusMargin => {
            "OUTSIDE: below pore pressure + trip margin (the well may flow)"
        }
        Verdict::AboveFractureMinusMargin => {
            "OUTSIDE: above fracture pressure - trip margin (mud may be lost)"
        }
        Verdict::NoWindow => "no window (give well.pore_pressure and/or well.fracture_pressure)",
    };
    match at_rest {
        Verdict::BelowPorePlusMargin | Verdict::AboveFractureMinusMargin => {
            format!("{moving}; the window is broken at rest already (hydrostatic outside it)")
        }
        _ => moving.to_string(),
    }
}

/// The trip-speed envelope as a table.
pub fn envelope_table(name: &str, e: &tripsim::trip_speeds::Envelope) -> String {
    use tripsim::trip_speeds::Limit;
    use tripsim::units::{from_si, Dimension};
    let ppg = |d: f64| from_si(d, "ppg", Dimension::Density).unwrap_or(f64::NAN);
    let speed = |v: f64, l: Limit| match l {
        Limit::Found => format!(
            "{v:.3} m/s ({:.0} ft/min)",
            from_si(v, "ft/min", Dimension::Speed).unwrap_or(f64::NAN)
        ),
        Limit::NoSafeSpeed => "no safe speed".to_string(),
        Limit::WindowBrokenAtRest => "none: broken at rest".to_string(),
        Limit::Capped => format!(">= {v:.1} m/s"),
    };
    let mut s = String::new();
    let edge = |emw: Option<f64>| match emw {
        Some(d) => format!("{d:.1} kg/m3 ({:.2} ppg)", ppg(d)),
        None => "by the pressure profile".to_string(),
    };
    let _ = writeln!(
        s,
        "tripsim envelope: {name}\npore {}, fracture {}, trip margin {:.1} kg/m3 ({:.2} ppg) EMW\nwindow checked over the open hole from {:.1} m to {:.1} m MD; at: where the limit speed reaches the window's edge",
        edge(e.pore_pressure_emw_kg_m3),
        edge(e.fracture_pressure_emw_kg_m3),
        e.trip_margin_kg_m3,
        ppg(e.trip_margin_kg_m3),
        e.open_hole_top_m,
        e.open_hole_bottom_m,
    );
    let _ = writeln!(
        s,
        "  {:>12} {:>10} {:>26} {:>10} {:>26} {:>10}",
        "bit depth [m]",
        "TVD [m]",
        "max pulling speed",
        "at [m MD]",
        "max running speed",
        "at [m MD]"
    );
    for r in &e.rows {
        let _ = writeln!(
            s,
            "  {:>12.1} {:>10.1} {:>26} {:>10.1} {:>26} {:>10.1}",
            r.bit_depth_m,
            r.true_vertical_depth_m,
            speed(r.max_pull_speed_m_s, r.pull_limit),
            r.pull_critical_depth_m,
            speed(r.max_run_speed_m_s, r.run_limit),
            r.run_critical_depth_m
        );
    }
    s
}

/// Natural frequencies of the finite-element string; where the mesh and the mass model
/// came from (a flag, the scenario's [model] or the default).
pub fn modes_table(
    name: &str,
    m: &tripsim::distributed::Modes,
    elements: usize,
    mesh_from: &str,
    mass_from: &str,
) -> String {
    let mut s = String::new();
    use tripsim::distributed::{MassModel, TopBoundary};
    let top = match m.top {
        TopBoundary::Fixed => "fixed".to_string(),
        TopBoundary::Free => "free".to_string(),
        TopBoundary::Line(k) => format!("held by the drilling line, {k:.4e} N/m"),
    };
    let mass = match m.mass_model {
        MassModel::Consistent => "consistent",
        MassModel::Lumped => "lumped",
    };
    let _ = writeln!(
        s,
        "tripsim modes: {name}\n{elements} elements ({mesh_from}), {} nodes, {mass} mass ({mass_from}), top {top}",
        m.node_depths_m.len()
    );
    for (j, f) in m.frequencies_hz.iter().enumerate() {
        let period = if *f > 0.0 {
            format!("period {:.4} s", 1.0 / f)
        } else {
            "rigid-body mode".into()
        };
        row(
            &mut s,
            &format!("mode {}", j + 1),
            format!("{f:.6} Hz  ({period})"),
        );
    }
    s
}

/// The distributed run's own numbers: mesh, step, peak axial force.
pub fn distributed_table(d: &tripsim::distributed_dynamics::DistributedSummary) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "distributed string");
    row(
        &mut s,
        "elements / nodes, time step",
        format!("{} / {}, {:.4e} s", d.elements, d.nodes, d.time_step_s),
    );
    let f = &d.force;
    row(
        &mut s,
        "peak axial force",
        format!(
            "{:.1} kN at {:.1} m, {:.3} s (static there {:.1} kN, ratio {:.3})",
            f.peak_force_n / 1e3,
            f.peak_depth_m,
            f.peak_time_s,
            f.static_force_n / 1e3,
            f.dynamic_to_static_ratio
        ),
    );
    row(
        &mut s,
        "least axial force",
        format!(
            "{:.1} kN at {:.1} m, {:.3} s",
            f.min_force_n / 1e3,
            f.min_depth_m,
            f.min_time_s
        ),
    );
    s
}
