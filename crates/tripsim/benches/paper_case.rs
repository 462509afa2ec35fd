//! Speed of the default case (the paper's 4500 m pull, 60 s simulated, output every 10 ms)
//! and of the trip-speed envelope over the same well.

use criterion::{criterion_group, criterion_main, Criterion};
use tripsim::scenario::Scenario;
use tripsim::simulation::simulate;

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

fn paper_case(c: &mut Criterion) {
    let scenario = Scenario::from_toml_str(PAPER).expect("default scenario");
    assert_eq!(scenario.solver.duration_s, 60.0);
    c.bench_function("paper_4500m_60s", |b| {
        b.iter(|| simulate(std::hint::black_box(&scenario), &mut |_| {}).expect("run"))
    });
    let mut coarse = scenario.clone();
    coarse.solver.output_interval_s = 0.1;
    c.bench_function("paper_4500m_60s_output_100ms", |b| {
        b.iter(|| simulate(std::hint::black_box(&coarse), &mut |_| {}).expect("run"))
    });
}

/// The trip-speed envelope over the 4500 m well at 30 m depth steps (both directions).
fn trip_speed_envelope(c: &mut Criterion) {
    let scenario = Scenario::from_toml_str(PAPER).expect("default scenario");
    c.bench_function("envelope_4500m_30m_steps", |b| {
        b.iter(|| {
            tripsim::trip_speeds::envelope(std::hint::black_box(&scenario), 30.0).expect("envelope")
        })
    });
}

criterion_group!(benches, paper_case, trip_speed_envelope);
criterion_main!(benches);
