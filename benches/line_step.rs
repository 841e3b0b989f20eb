//! Criterion bench of the CPU time loop on OC3 case (b) (cases/oc3_mooring.toml): one coupling
//! step of 1 and 16 realizations, reported as node-steps per second (criterion's elements/s).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::path::Path;
use vfmoor::case::Case;
use vfmoor::drive::factory::{cpu_backend, Water};
use vfmoor::drive::{fairleads, initial_statics};
use vfmoor::motion::Pose;
use vfmoor::vec3::V3;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/oc3_mooring.toml");
    let case = Case::load(&path, &[]).expect("case");
    let st = initial_statics(&case).expect("statics");
    let n_lines = case.system.lines.len();
    let mut group = c.benchmark_group("oc3_case_b_coupling_step");
    for realizations in [1usize, 16] {
        let mut backend = cpu_backend(&case, &st, realizations, Water::Still).unwrap();
        let node_steps = (case.system.nodes_per_realization() * case.mooring.substeps * realizations) as u64;
        group.throughput(Throughput::Elements(node_steps));
        let (mut from, mut to) = (
            vec![V3::ZERO; n_lines * realizations],
            vec![V3::ZERO; n_lines * realizations],
        );
        let mut one = vec![V3::ZERO; n_lines];
        let mut n = 0usize;
        group.bench_function(format!("{realizations}_realizations"), |b| {
            b.iter(|| {
                // Keep driving the sinusoid so the lines stay in their dynamic regime.
                let t0 = (n % 20_000) as f64 * case.dt;
                fairleads(&case, &Pose::from_dofs_deg(case.motion.dofs_at(t0)), &mut one);
                from.chunks_mut(n_lines).for_each(|c| c.copy_from_slice(&one));
                fairleads(&case, &Pose::from_dofs_deg(case.motion.dofs_at(t0 + case.dt)), &mut one);
                to.chunks_mut(n_lines).for_each(|c| c.copy_from_slice(&one));
                backend.step(t0, &from, &to).expect("step");
                n += 1;
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
