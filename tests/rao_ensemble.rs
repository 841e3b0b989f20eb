//! Ensembles of RAO-driven motion (`vfmoor ensemble cases/iea15_volturnus_rao.toml`): each
//! realization its own sea and its own motion, the same on the GPU as on the CPU, and the same
//! in an ensemble as alone with its seed (`vfmoor run --set waves.seed=SEED`).

mod common;

use common::{cpu_series, gpu, root};
use vfmoor::backend::BackendChoice;
use vfmoor::ensemble::{read_records, run, EnsembleOptions};
use vfmoor::gpu::Precision;

/// 30 s with a 10 s ramp, statistics from 10 s, windows of 10 s.
fn sets() -> Vec<String> {
    [
        "simulation.duration=30",
        "waves.ramp=10",
        "ensemble.stats_from=10",
        "ensemble.window=10",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn case() -> std::path::PathBuf {
    root().join("cases/iea15_volturnus_rao.toml")
}

fn opts(dir: &std::path::Path, backend: BackendChoice, precision: Option<Precision>) -> EnsembleOptions {
    EnsembleOptions {
        backend: Some(backend),
        precision,
        ..EnsembleOptions::new(dir, 0, 3)
    }
}

/// Realization 2 of the ensemble is the run of its seed alone: its record's FairTen1 maximum
/// against the maximum of the run's series from 10 s (the same arithmetic: measured 0 N;
/// tolerance 1e-6 N), and the realizations' seas differ.
#[test]
fn a_realization_is_the_run_of_its_seed() {
    let tmp = tempfile::tempdir().unwrap();
    run(&case(), &sets(), &opts(tmp.path(), BackendChoice::Cpu, None)).unwrap();
    let recs = read_records(tmp.path()).unwrap();
    assert_eq!(recs.len(), 3);
    let r = &recs[2];
    let mut alone = sets();
    alone.push(format!("waves.seed={}", r.seed));
    let alone: Vec<&str> = alone.iter().map(String::as_str).collect();
    let (h, rows) = cpu_series(&common::case("iea15_volturnus_rao.toml", &alone));
    let col = h.iter().position(|c| c == "FairTen1").unwrap();
    let max = rows
        .iter()
        .filter(|r| r[0] >= 10.0 - 1e-9)
        .map(|r| r[col])
        .fold(f64::MIN, f64::max);
    let rec = r.channels.iter().find(|c| c.name == "FairTen1").unwrap();
    println!("realization 2: record max {:.3} N, alone {max:.3} N", rec.max);
    assert!((rec.max - max).abs() < 1e-6);
    let maxima: Vec<f64> = recs.iter().map(|r| r.channels[0].max).collect();
    assert!(
        maxima[0] != maxima[1] && maxima[1] != maxima[2],
        "each realization its own sea"
    );
}

/// One GPU batch of 3 RAO-driven realizations against the CPU's, on every channel's max, min,
/// mean and std. f64: relative to each channel's largest magnitude, measured 8.8e-11 on
/// lavapipe; tolerance 2.7e-10, 3x. f32 on the tensions of 2.4 MN: measured
/// 380 N on lavapipe (1.6e-4 of the tension, as the coupled VolturnUS-S's 509 N); tolerance
/// 1200 N, 3x.
#[test]
fn the_gpu_batch_gives_each_rao_driven_realization_its_cpu_statistics() {
    let Some(ctx) = gpu() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let cpu_dir = tmp.path().join("cpu");
    run(&case(), &sets(), &opts(&cpu_dir, BackendChoice::Cpu, None)).unwrap();
    let cpu = read_records(&cpu_dir).unwrap();
    let mut precisions = vec![Precision::F32];
    if ctx.adapter.shader_f64 {
        precisions.push(Precision::F64);
    }
    for prec in precisions {
        let dir = tmp.path().join(format!("gpu_{prec}"));
        run(&case(), &sets(), &opts(&dir, BackendChoice::Gpu, Some(prec))).unwrap();
        let g = read_records(&dir).unwrap();
        let mut worst: f64 = 0.0;
        for (a, b) in g.iter().zip(&cpu) {
            assert_eq!((a.realization, a.seed), (b.realization, b.seed));
            for (ca, cb) in a.channels.iter().zip(&b.channels) {
                let scale = cb.max.abs().max(cb.min.abs());
                for (x, y) in [(ca.max, cb.max), (ca.min, cb.min), (ca.mean, cb.mean), (ca.std, cb.std)] {
                    let err = (x - y).abs();
                    match prec {
                        Precision::F64 if scale > 0.0 => worst = worst.max(err / scale),
                        Precision::F32 if ca.name.contains("Ten") => worst = worst.max(err),
                        _ => {}
                    }
                }
            }
        }
        println!("gpu {prec} against the cpu: worst {worst:.3e}");
        match prec {
            Precision::F64 => assert!(worst <= 2.7e-10, "{worst}"),
            Precision::F32 => assert!(worst <= 1200.0, "{worst}"),
        }
    }
}
