//! Speed of the default case: the paper's 4500 m pull, 60 s simulated, output every 10 ms.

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

criterion_group!(benches, paper_case);
criterion_main!(benches);
