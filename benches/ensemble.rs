//! Criterion bench of coupled ensembles (cases/oc3_lc3.toml, JONSWAP Hs 6 m, Tp 10 s): a whole
//! `vfmoor ensemble` of 1 and 16 realizations of 2 s each, on the CPU and, when an adapter is
//! found, on the GPU (f32), side by side. Criterion's elements/s are realization-seconds per wall
//! second. Other sizes: VFMOOR_BENCH_SIZES=1,16,256,4096.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::path::Path;
use vfmoor::backend::BackendChoice;
use vfmoor::ensemble::{run, EnsembleOptions};
use vfmoor::gpu::Precision;

const SECONDS: u64 = 2;

fn bench(c: &mut Criterion) {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/oc3_lc3.toml");
    let sets = vec![
        format!("simulation.duration={SECONDS}"),
        "ensemble.stats_from=0".to_string(),
    ];
    let sizes: Vec<usize> = std::env::var("VFMOOR_BENCH_SIZES")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![1, 16]);
    let mut backends = vec![(BackendChoice::Cpu, None)];
    if vfmoor::gpu::GpuContext::new(true).is_ok() {
        backends.push((BackendChoice::Gpu, Some(Precision::F32)));
    }
    let scratch = std::env::temp_dir().join(format!("vfmoor-criterion-{}", std::process::id()));
    let mut group = c.benchmark_group("oc3_lc3_ensemble");
    group.sample_size(10);
    for &n in &sizes {
        group.throughput(Throughput::Elements(n as u64 * SECONDS));
        for &(b, p) in &backends {
            let name = format!("{}_{n}_realizations", if p.is_some() { "gpu_f32" } else { "cpu" });
            group.bench_function(name, |bench| {
                bench.iter(|| {
                    let _ = std::fs::remove_dir_all(&scratch);
                    let opts = EnsembleOptions {
                        backend: Some(b),
                        precision: p,
                        ..EnsembleOptions::new(scratch.clone(), 0, n)
                    };
                    run(&case, &sets, &opts).expect("ensemble")
                })
            });
        }
    }
    group.finish();
    let _ = std::fs::remove_dir_all(&scratch);
}

criterion_group!(benches, bench);
criterion_main!(benches);
