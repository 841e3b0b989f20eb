//! A VolturnUS-S ensemble (`cases/iea15_volturnus_jonswap.toml`, potential flow, three chains)
//! on the GPU backend against the CPU: the host steps the bodies the same way on both, so each
//! realization's statistics agree to the line solver's precision.

mod common;

use common::gpu;
use std::path::Path;
use vfmoor::backend::BackendChoice;
use vfmoor::ensemble::{read_records, run, EnsembleOptions};
use vfmoor::gpu::Precision;

fn opts(dir: &Path, backend: BackendChoice, precision: Option<Precision>) -> EnsembleOptions {
    EnsembleOptions {
        backend: Some(backend),
        precision,
        ..EnsembleOptions::new(dir, 0, 3)
    }
}

#[test]
fn a_volturnus_ensemble_on_the_gpu_repeats_the_cpu() {
    let Some(ctx) = gpu() else { return };
    let case = common::root().join("cases/iea15_volturnus_jonswap.toml");
    // 120 s after the 60 s ramp, statistics over the last 60 s in one window.
    let sets: Vec<String> = [
        "simulation.duration=120",
        "ensemble.stats_from=60",
        "ensemble.window=60",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let tmp = tempfile::tempdir().unwrap();
    let cpu_dir = tmp.path().join("cpu");
    run(&case, &sets, &opts(&cpu_dir, BackendChoice::Cpu, None)).unwrap();
    let cpu = read_records(&cpu_dir).unwrap();
    // The static fairlead tension (`vfmoor statics` of the case: 2,417 to 2,432 kN).
    let static_tension = 2.417e6;
    let mut precisions = vec![Precision::F32];
    if ctx.adapter.shader_f64 {
        precisions.push(Precision::F64);
    }
    for prec in precisions {
        let dir = tmp.path().join(format!("gpu_{prec}"));
        run(&case, &sets, &opts(&dir, BackendChoice::Gpu, Some(prec))).unwrap();
        let g = read_records(&dir).unwrap();
        assert_eq!(g.len(), 3);
        let (mut worst_rel, mut worst_ten): (f64, f64) = (0.0, 0.0);
        for (a, b) in g.iter().zip(&cpu) {
            assert!(a.completed() && b.completed());
            for (ca, cb) in a.channels.iter().zip(&b.channels) {
                let scale = cb.max.abs().max(cb.min.abs());
                for (x, y) in [(ca.max, cb.max), (ca.min, cb.min), (ca.mean, cb.mean), (ca.std, cb.std)] {
                    if scale > 0.0 {
                        worst_rel = worst_rel.max((x - y).abs() / scale);
                    }
                    if ca.name.contains("Ten") {
                        worst_ten = worst_ten.max((x - y).abs());
                    }
                }
            }
        }
        println!(
            "gpu {prec} against the cpu, 3 realizations: worst {worst_rel:.3e} of each channel's largest value, \
             {worst_ten:.1} N on the tensions ({:.4} % of the static tension)",
            100.0 * worst_ten / static_tension
        );
        match prec {
            // Measured 1.26e-10 on lavapipe; tolerance 3.8e-10 (3x; the acceptance bound is 1e-8).
            Precision::F64 => assert!(worst_rel < 3.8e-10, "{worst_rel}"),
            // Measured 509 N on lavapipe (0.021 % of the static tension); tolerance 1.5 kN (3x;
            // the acceptance bound is 0.5 %, 12 kN). Other hardware rounds f32 differently
            // (fused multiply-adds, division): remeasure there before tightening.
            Precision::F32 => assert!(worst_ten < 1.5e3, "{worst_ten}"),
        }
    }
}
