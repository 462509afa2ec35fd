//! Speed of the distributed (finite-element) string in the time domain: the paper's 4500 m
//! pull at the default (Courant) time step: 60 s simulated with 10 m elements, and the first
//! 6 s with 1 m elements (the cost is linear in the simulated time: times 10 for 60 s).

use criterion::{criterion_group, criterion_main, Criterion};
use tripsim::distributed::{MassModel, Mesh};
use tripsim::distributed_dynamics::{simulate_distributed, DistributedSettings};
use tripsim::scenario::Scenario;

const PAPER: &str = include_str!("../../../examples/paper-4500m.toml");

fn distributed(c: &mut Criterion) {
    let scenario = Scenario::from_toml_str(PAPER).expect("default scenario");
    assert_eq!(scenario.solver.duration_s, 60.0);
    let mut group = c.benchmark_group("distributed");
    group.sample_size(10);
    for (h, seconds) in [(10.0, 60.0), (1.0, 6.0)] {
        let mut scenario = scenario.clone();
        scenario.solver.duration_s = seconds;
        let settings = DistributedSettings {
            mesh: Mesh::ElementLength(h),
            mass_model: MassModel::Consistent,
            time_step_s: None,
        };
        let r = simulate_distributed(&scenario, &settings, &mut |_| {}).expect("run");
        eprintln!(
            "{h} m elements: {} nodes, dt = {:.4e} s, {} steps",
            r.summary.nodes, r.summary.time_step_s, r.summary.run.steps_accepted
        );
        group.bench_function(format!("paper_4500m_{seconds}s_{h}m_elements"), |b| {
            b.iter(|| {
                simulate_distributed(std::hint::black_box(&scenario), &settings, &mut |_| {})
                    .expect("run")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, distributed);
criterion_main!(benches);
