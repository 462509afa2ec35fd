//! Speed of the transient mud model ([`tripsim::mud::transient`]): a 4500 m string (5 in
//! pipe, 200 m of 6 1/2 in collars) in a hole cased to 2000 m, 10 m cells, a Bingham mud,
//! driven kinematically at 2 ms steps (the string's Courant step on 10 m elements), closed
//! end and open end (the bore adds its cells), after a first run that builds the rows of
//! the slot table its speeds reach (the table is built lazily). The cost per cell and step
//! is printed: run time / (cells x steps) (the driver's node velocities cost about 1 ns of
//! it), by the wall clock and by the thread's own CPU time (Linux
//! `/proc/thread-self/schedstat`; robust on a shared machine).

use criterion::{criterion_group, criterion_main, Criterion};
use tripsim::mud::rheology::Rheology;
use tripsim::mud::transient::{BoreTop, HoleLayout, StringLayout, TransientMud, TransientSettings};
use tripsim::well::geometry::PipeEnd;

const STEPS: usize = 2000;
const DT_S: f64 = 2e-3;

/// This thread's CPU time so far, s (None where the kernel does not report it).
fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn layout() -> StringLayout {
    let n = 450;
    StringLayout {
        node_depth_m: (0..=n).map(|i| 10.0 * i as f64).collect(),
        element_od_m: (0..n)
            .map(|e| if e < 430 { 0.127 } else { 0.1651 })
            .collect(),
        element_id_m: (0..n)
            .map(|e| if e < 430 { 0.1086 } else { 0.0714 })
            .collect(),
        youngs_modulus_pa: 2.07e11,
    }
}

/// Drive `model` for [`STEPS`] steps with node i at 0.5 sin(1.3 t + 1e-3 i) m/s (up),
/// written as 0.5 (sin 1.3t cos b_i + cos 1.3t sin b_i), so that the driver costs two
/// products per node and step, not a sine: the time is the model's.
fn run(model: &mut TransientMud, nodes: usize) {
    let mut v = vec![0.0; nodes];
    let mut f = vec![0.0; nodes];
    let (sin_b, cos_b): (Vec<f64>, Vec<f64>) = (0..nodes)
        .map(|i| (0.5 * (1e-3 * i as f64).sin(), 0.5 * (1e-3 * i as f64).cos()))
        .unzip();
    for k in 0..STEPS {
        let t = model.time_s() + DT_S;
        let (s, c) = (1.3 * t).sin_cos();
        for ((x, sb), cb) in v.iter_mut().zip(&sin_b).zip(&cos_b) {
            *x = s * cb + c * sb;
        }
        model.step(DT_S, &v, &mut f).expect("step");
        std::hint::black_box(&f[k % nodes]);
    }
}

fn transient(c: &mut Criterion) {
    let hole = HoleLayout {
        casing_inner_diameter_m: 0.2205,
        casing_shoe_depth_m: 2000.0,
        hole_diameter_m: 0.2159,
        hole_depth_m: 4500.0,
    };
    let string = layout();
    let nodes = string.node_depth_m.len();
    let rheology = Rheology::Bingham {
        plastic_viscosity_pa_s: 0.016,
        yield_point_pa: 7.2,
    };
    let mut group = c.benchmark_group("transient_mud");
    group.sample_size(10);
    for end in [PipeEnd::Closed, PipeEnd::Open] {
        let mut settings = TransientSettings::typical(rheology, 1260.0, end);
        settings.bore_top = BoreTop::Open;
        settings.min_pressure_pa = f64::NEG_INFINITY;
        let built = std::time::Instant::now();
        let fresh = TransientMud::new(&string, &hole, &settings).expect("model");
        let build = built.elapsed().as_secs_f64();
        let cells = fresh.annulus_cells().count + fresh.bore_pressures_pa().len();
        // A first run builds the slot table's rows its speeds reach (shared by the clones).
        let cold = std::time::Instant::now();
        run(&mut fresh.clone(), nodes);
        let cold = cold.elapsed().as_secs_f64();
        let mut model = fresh.clone();
        let cpu0 = thread_cpu_s();
        let started = std::time::Instant::now();
        run(&mut model, nodes);
        let once = started.elapsed().as_secs_f64();
        let cpu = cpu0.and_then(|c0| Some(thread_cpu_s()? - c0));
        let cell_steps = (cells * STEPS) as f64;
        eprintln!(
            "{end:?} end: {cells} cells, built in {build:.3} s (first run {cold:.3} s, with \
             the table rows it reaches); {STEPS} steps {once:.3} s = {:.1} ns per cell and \
             step{}",
            once / cell_steps * 1e9,
            cpu.map_or(String::new(), |c| format!(
                " ({:.1} ns of the thread's CPU)",
                c / cell_steps * 1e9
            ))
        );
        group.bench_function(format!("4500m_10m_cells_{end:?}_{STEPS}_steps"), |b| {
            b.iter(|| {
                let mut m = fresh.clone();
                run(&mut m, nodes);
                m
            })
        });
    }
    group.finish();
}

criterion_group!(benches, transient);
criterion_main!(benches);
