//! The added cost of the wall contact along a survey (the normal force of every node from
//! the live tension, every step): the paper's 4500 m pull, 60 s at 10 m elements on the
//! explicit step with no recorder, in its straight 5 deg hole (`inclination`: the wall's
//! limits fixed) and in the same hole given as a survey (the live normal force); the same
//! numbers to round-off, so the difference of the two is the survey's pass. Printed: the
//! thread's CPU time per node and step of each (Linux `/proc/thread-self/schedstat`, robust
//! on a shared machine), the least of nine interleaved runs of each, and their difference.

use criterion::{criterion_group, criterion_main, Criterion};
use tripsim::scenario::Scenario;
use tripsim::sim::distributed_run;
use tripsim::sim::results::DistributedSettings;
use tripsim::string::mesh::{MassModel, Mesh};
use tripsim::well::survey::{Survey, SurveyStation};

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn scenarios() -> (Scenario, Scenario) {
    let mut straight = Scenario::from_toml_str(PAPER).expect("default scenario");
    let k = straight.friction.kinetic_coefficient;
    straight.friction.cased_coefficient = k;
    straight.friction.open_hole_coefficient = k;
    let inc = straight.well.inclination_rad;
    let mut surveyed = straight.clone();
    surveyed.well.inclination_rad = 0.0;
    let st = |md_m: f64| SurveyStation {
        md_m,
        inclination_rad: inc,
        azimuth_rad: 0.0,
    };
    surveyed.well.survey = Some(Survey::new(&[st(0.0), st(4500.0)]).expect("survey"));
    (straight, surveyed)
}

/// One 60 s run on the explicit step without a recorder: (CPU s or wall s, node steps).
fn run(s: &Scenario) -> (f64, f64) {
    let settings = DistributedSettings {
        mesh: Mesh::ElementLength(10.0),
        mass_model: MassModel::Lumped,
        time_step_s: None,
    };
    let (mut sim, _) = distributed_run::simulator(s.system(), &settings, 0.01).expect("model");
    let cpu0 = thread_cpu_s();
    let started = std::time::Instant::now();
    sim.advance(s.solver.duration_s, &mut ()).expect("run");
    let wall = started.elapsed().as_secs_f64();
    let t = cpu0
        .and_then(|c0| Some(thread_cpu_s()? - c0))
        .unwrap_or(wall);
    (t, (sim.model().node_count() as u64 * sim.steps()) as f64)
}

fn survey(c: &mut Criterion) {
    let (straight, surveyed) = scenarios();
    // Interleaved, so that a busy machine weighs on both alike; the least of each.
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..9 {
        for (s, best) in [(&straight, &mut a), (&surveyed, &mut b)] {
            let (t, ns) = run(s);
            *best = best.min(t / ns * 1e9);
        }
    }
    eprintln!(
        "10 m elements, 60 s, no recorder, least of 9 interleaved (thread CPU): straight hole \
         {a:.2} ns per node and step, the same hole as a survey {b:.2} ns: the live wall \
         contact adds {:.2} ns",
        b - a
    );
    let mut group = c.benchmark_group("survey");
    group.sample_size(10);
    for (name, s) in [("inclination", &straight), ("survey", &surveyed)] {
        group.bench_function(format!("paper_4500m_60s_10m_{name}"), |bch| {
            bch.iter(|| run(std::hint::black_box(s)))
        });
    }
    group.finish();
}

criterion_group!(benches, survey);
criterion_main!(benches);
