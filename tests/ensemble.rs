//! Monte Carlo ensembles (`vfmoor ensemble`, `vfmoor merge`): a realization is the same alone or
//! in an ensemble, shards merge into one run's outputs, a killed run resumes to the same result,
//! a failed realization is recorded while the others finish, and the seas are Gaussian seas of
//! their spectrum.

mod common;

use common::{gpu, root};
use serde_json::Value;
use std::path::{Path, PathBuf};
use vfmoor::backend::BackendChoice;
use vfmoor::ensemble::record::{Accumulator, Record};
use vfmoor::ensemble::{merge, read_records, run, Ensemble, EnsembleDoc, EnsembleOptions};
use vfmoor::gpu::Precision;
use vfmoor::stats::fatigue::TnCurve;

fn lc3() -> PathBuf {
    root().join("cases/oc3_lc3.toml")
}

/// LC3 shortened: 70 s, statistics from 30 s (after the 20 s ramp), extreme windows of 20 s.
fn short_sets() -> Vec<String> {
    ["simulation.duration=70", "ensemble.stats_from=30", "ensemble.window=20"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

fn opts(dir: &Path, first: usize, count: usize) -> EnsembleOptions {
    EnsembleOptions {
        backend: Some(BackendChoice::Cpu),
        ..EnsembleOptions::new(dir, first, count)
    }
}

/// ensemble.json without what differs between runs of the same ensemble (wall time, backend
/// threads, shard list).
fn stats_of(doc: &EnsembleDoc) -> Value {
    let mut d = serde_json::to_value(doc).unwrap();
    d.as_object_mut().unwrap().remove("run");
    d
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_realization_in_an_ensemble_equals_the_same_realization_run_alone() {
    // CPU: identical. Realization 2 of a 3-realization ensemble against `vfmoor run` with the
    // seed realizations.csv gives it, statistics over the same window.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ens");
    let sets = short_sets();
    run(&lc3(), &sets, &opts(&dir, 0, 3)).unwrap();
    let rec = read_records(&dir)
        .unwrap()
        .into_iter()
        .find(|r| r.realization == 2)
        .unwrap();
    let mut alone_sets = sets.clone();
    alone_sets.push(format!("waves.seed={}", rec.seed));
    let case = vfmoor::case::Case::load(&lc3(), &alone_sets).unwrap();
    let mut o = vfmoor::drive::RunOptions::new(tmp.path().join("alone"), 30.0);
    o.backend = Some(BackendChoice::Cpu);
    let rep = vfmoor::drive::run(&case, &o).unwrap();
    let steady = &rep.summary.steady;
    for c in &rec.channels {
        let s = &steady[&c.name];
        for (k, got, v) in [
            ("max", s.max, c.max),
            ("min", s.min, c.min),
            ("mean", s.mean, c.mean),
            ("std", s.std, c.std),
        ] {
            assert_eq!(got, v, "{} {k}", c.name);
        }
    }
    // And the seed is the documented one: SplitMix64 of the case seed (1), output 2, >> 1.
    assert_eq!(rec.seed, vfmoor::ensemble::realization_seed(1, 2));
}

#[test]
fn the_gpu_batch_gives_each_realization_its_cpu_statistics() {
    // One batch of 3 realizations, each with its own sea, on the GPU against the CPU alone (the
    // reference), on the max, min, mean and std of every channel. f64: measured 5.5e-10 of each
    // channel's largest magnitude (lavapipe); tolerance 2e-9 (3x). f32, on the tensions:
    // measured 65.6 N on lavapipe (0.007 % of the 911.5 kN static tension); tolerance 330 N:
    // 3x lavapipe's plus a margin for other hardware, whose f32 rounding (fused multiply-adds,
    // division and square-root accuracy) differs from llvmpipe's, so its error is of the same
    // size but not the same number (remeasure there before tightening).
    let Some(ctx) = gpu() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let sets = short_sets();
    let cpu_dir = tmp.path().join("cpu");
    run(&lc3(), &sets, &opts(&cpu_dir, 0, 3)).unwrap();
    let cpu = read_records(&cpu_dir).unwrap();
    let mut precisions = vec![Precision::F32];
    if ctx.adapter.shader_f64 {
        precisions.push(Precision::F64);
    }
    for prec in precisions {
        let dir = tmp.path().join(format!("gpu_{prec}"));
        let mut o = opts(&dir, 0, 3);
        o.backend = Some(BackendChoice::Gpu);
        o.precision = Some(prec);
        run(&lc3(), &sets, &o).unwrap();
        let g = read_records(&dir).unwrap();
        assert_eq!(g.len(), 3);
        let mut worst: f64 = 0.0;
        for (a, b) in g.iter().zip(&cpu) {
            assert_eq!((a.realization, a.seed), (b.realization, b.seed));
            for (ca, cb) in a.channels.iter().zip(&b.channels) {
                let scale = cb.max.abs().max(cb.min.abs());
                for (x, y) in [(ca.max, cb.max), (ca.min, cb.min), (ca.mean, cb.mean), (ca.std, cb.std)] {
                    let err = (x - y).abs();
                    match prec {
                        Precision::F64 => {
                            if scale > 0.0 {
                                worst = worst.max(err / scale);
                                assert!(err <= 2e-9 * scale, "{} f64: {x} vs {y}", ca.name);
                            }
                        }
                        Precision::F32 => {
                            if ca.name.contains("Ten") {
                                worst = worst.max(err);
                                assert!(err <= 330.0, "{} f32: {x} vs {y}", ca.name);
                            }
                        }
                    }
                }
            }
        }
        println!(
            "gpu {prec} batch of 3 against the cpu: worst {worst:.3e} ({})",
            if prec == Precision::F64 {
                "relative"
            } else {
                "N on tensions"
            }
        );
    }
}

#[test]
fn the_gpu_groups_do_not_change_the_realizations() {
    // A batch stepped as one group or as three (the host stepping one group's platforms while
    // the device steps another's lines) gives every realization bit for bit the same record:
    // each realization's arithmetic does not depend on which group or chunk holds it.
    let Some(ctx) = gpu() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let sets: Vec<String> = ["simulation.duration=30", "ensemble.stats_from=10", "ensemble.window=10"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let prec = if ctx.adapter.shader_f64 {
        Precision::F64
    } else {
        Precision::F32
    };
    let mut records = vec![];
    for groups in [1, 3] {
        let dir = tmp.path().join(format!("groups_{groups}"));
        let mut o = opts(&dir, 0, 5);
        o.backend = Some(BackendChoice::Gpu);
        o.precision = Some(prec);
        o.groups = Some(groups);
        let doc = run(&lc3(), &sets, &o).unwrap();
        assert_eq!(doc.run.groups, Some(groups));
        let split = doc.run.split.expect("the time loop's split");
        assert!(
            split.platform > 0.0 && split.lines > 0.0 && split.device_wait > 0.0,
            "{split:?}"
        );
        records.push(read_records(&dir).unwrap());
    }
    assert_eq!(records[0].len(), 5);
    for (a, b) in records[0].iter().zip(&records[1]) {
        assert_eq!(a.channels, b.channels, "realization {}", a.realization);
    }
}

#[test]
fn shards_merge_into_the_single_run_and_a_killed_run_resumes_to_it() {
    // 300 s realizations, so that the one-thread run killed below is caught between records.
    let tmp = tempfile::tempdir().unwrap();
    let mut sets = short_sets();
    sets[0] = "simulation.duration=300".into();
    let single = tmp.path().join("single");
    let mut o = opts(&single, 0, 5);
    o.keep_series = vec![1];
    let doc = run(&lc3(), &sets, &o).unwrap();
    assert_eq!(doc.statistics.realizations.completed, 5);
    // 13 whole 20 s windows in the 270 s record of each realization (the last 10 s are not one).
    assert_eq!(doc.statistics.maxima["FairTen1"].samples, 65);
    assert_eq!(doc.statistics.window_seconds, 20.0);
    for p in [
        "plots/tension_series.png",
        "plots/maxima_histogram.png",
        "plots/gumbel_probability.png",
        "plots/rainflow_histogram.png",
        "series/r000001/timeseries.csv",
    ] {
        assert!(single.join(p).exists(), "{p}");
    }

    // Shards 0..2 and 2..5, merged.
    let (a, b, merged) = (tmp.path().join("a"), tmp.path().join("b"), tmp.path().join("merged"));
    let mut oa = opts(&a, 0, 2);
    oa.keep_series = vec![1];
    run(&lc3(), &sets, &oa).unwrap();
    run(&lc3(), &sets, &opts(&b, 2, 3)).unwrap();
    let m = merge(&[b.clone(), a.clone()], &merged).unwrap();
    assert_eq!(
        read(&merged.join("realizations.csv")),
        read(&single.join("realizations.csv"))
    );
    assert_eq!(stats_of(&m), stats_of(&doc));
    // ensemble.json reads back into what was written, for a run and for a merge (typed both
    // ways: the console and merge read fields).
    assert_eq!(EnsembleDoc::read(&single.join("ensemble.json")).unwrap(), doc);
    assert_eq!(EnsembleDoc::read(&merged.join("ensemble.json")).unwrap(), m);
    // Overlapping shards are refused, naming the realization.
    let err = merge(&[a.clone(), a.clone()], &tmp.path().join("bad"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("realization 0") && err.contains("disjoint"), "{err}");
    // A second merge into the merged folder is refused rather than overwriting it.
    let err = merge(&[b.clone(), a.clone()], &merged).unwrap_err().to_string();
    assert!(err.contains("--out") && err.contains("ensemble.json"), "{err}");

    // Killed: the binary, on one thread (one realization at a time), is stopped once its first
    // realization is on disk, then resumed.
    let killed = tmp.path().join("killed");
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_vfmoor"));
    cmd.args([
        "ensemble",
        lc3().to_str().unwrap(),
        "--realizations",
        "5",
        "--backend",
        "cpu",
        "--quiet",
        "--keep-series",
        "1",
        "--out",
    ])
    .arg(&killed);
    for s in &sets {
        cmd.args(["--set", s]);
    }
    let mut child = cmd
        .env("RAYON_NUM_THREADS", "1")
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    loop {
        let n = read_records(&killed).map(|r| r.len()).unwrap_or(0);
        if n >= 1 || t0.elapsed().as_secs() > 120 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = read_records(&killed).unwrap().len();
    assert!(
        (1..5).contains(&before),
        "{before} realizations were on disk when it was killed"
    );
    assert!(!killed.join("ensemble.json").exists(), "no summary from a killed run");
    // Without --resume the folder is refused; with it, the rest is run.
    let err = run(&lc3(), &sets, &opts(&killed, 0, 5)).unwrap_err().to_string();
    assert!(err.contains("--resume"), "{err}");
    let mut or = opts(&killed, 0, 5);
    or.resume = true;
    or.keep_series = vec![1];
    let r = run(&lc3(), &sets, &or).unwrap();
    assert_eq!(r.run.realizations_resumed, Some(before));
    assert_eq!(
        read(&killed.join("realizations.csv")),
        read(&single.join("realizations.csv"))
    );
    assert_eq!(stats_of(&r), stats_of(&doc));
    // A resume with another ensemble's inputs is refused, naming what differs.
    let mut other = sets.clone();
    other.push("ensemble.window=40".into());
    let err = run(&lc3(), &other, &or).unwrap_err().to_string();
    assert!(err.contains("differs") && err.contains("sets"), "{err}");
}

#[test]
fn a_failed_realization_is_recorded_and_the_others_finish() {
    // Realizations draw Hs from [6, 3000] m: the 3000 m seas blow up; the ensemble names them
    // failed with the reason (the ensemble's realization index) and the rest complete.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ens");
    let mut sets = short_sets();
    sets[0] = "simulation.duration=40".into();
    sets[2] = "ensemble.window=10".into();
    sets.push("ensemble.vary=[{key=\"waves.hs\", values=[6.0, 3000.0]}]".into());
    let doc = run(&lc3(), &sets, &opts(&dir, 0, 4)).unwrap();
    let recs = read_records(&dir).unwrap();
    let failed: Vec<&Record> = recs.iter().filter(|r| !r.completed()).collect();
    assert!(!failed.is_empty() && failed.len() < 4, "{} failed", failed.len());
    for f in &failed {
        assert_eq!(f.inputs[0].value, 3000.0);
        let why = f.reason.as_deref().unwrap();
        assert!(
            (why.contains("non-finite") || why.contains("plausibility envelope"))
                && why.contains(&format!("realization {}", f.realization)),
            "{why}"
        );
    }
    assert_eq!(doc.statistics.realizations.failed, failed.len());
    assert_eq!(doc.statistics.realizations.completed, 4 - failed.len());
    assert!(recs.iter().filter(|r| r.completed()).all(|r| r.inputs[0].value == 6.0));
}

#[test]
fn three_hour_jonswap_realizations_are_gaussian_seas_of_the_spectrum() {
    // The seas of 12 realizations of LC3 (Hs 6 m, Tp 10 s, gamma 3.3, 200 components; the
    // ensemble's seeds through `Ensemble::member`), 3 hours each after the ramp, sampled every
    // 0.25 s. Their Hs = 4 sqrt(m0) of WaveElev comes from the ensemble's accumulator; that mean
    // Hs is the target by construction (the generator scales the components to m0 = Hs^2 / 16),
    // so the checks are of what the normalisation does not fix:
    // - the mean zero-upcrossing period against Rice's T_z = 2 pi sqrt(m0 / m2) of the closed-form
    //   JONSWAP (tests/common, written independently of vfmoor::waves) over the generator's band
    //   0.3 to 4.0 w_p (docs/theory.md, 5. Waves);
    // - the fraction of time above Hs / 2 (= 2 standard deviations, with the realization's own
    //   Hs) against the Gaussian 1 - Phi(2) = 2.275 %;
    // - the sample kurtosis against that of a sum of sinusoids with random phases,
    //   3 - 3/2 sum a^4 / (sum a^2)^2 (each realization's own components; 3 for a Gaussian sea).
    // Tolerances: 4 standard errors of the mean over the 12 realizations, from their own
    // scatter (the statistics' sampling error; measured below).
    let sets = vec![
        "simulation.duration=10820".to_string(),
        "ensemble.stats_from=20".to_string(),
    ];
    let ens = Ensemble::load(&lc3(), &sets).unwrap();
    let names = vec!["WaveElev".to_string()];
    let js = common::Jonswap::new(6.0, 10.0, 3.3);
    let tz_rice = 2.0
        * std::f64::consts::PI
        * (js.moment(0, 0.3 * js.wp, 4.0 * js.wp) / js.moment(2, 0.3 * js.wp, 4.0 * js.wp)).sqrt();
    let p_gauss = 0.5 * libm_erfc(2.0 / std::f64::consts::SQRT_2);
    let dt = 0.25;
    let (mut hs, mut tz, mut above, mut kurt, mut kurt_th) = (vec![], vec![], vec![], vec![], vec![]);
    for i in 0..12 {
        let m = ens.member(i, true).unwrap();
        let w = m.floating.waves();
        let mut acc = Accumulator::new(&names, 20.0, 10800.0, &[TnCurve::studless_chain(0.0625)], 1e4);
        let mut eta = vec![];
        for k in 0..=(10820 * 4) {
            let t = k as f64 * dt;
            let e = w.elevation(0.0, 0.0, t);
            acc.push(t, &[e]);
            if t > 20.0 {
                eta.push(e);
            }
        }
        let h = acc.finish(i, m.seed, vec![], 10820.0, None).hs.unwrap();
        let n = eta.len() as f64;
        let mean = eta.iter().sum::<f64>() / n;
        let ups = eta
            .windows(2)
            .filter(|p| p[0] - mean < 0.0 && p[1] - mean >= 0.0)
            .count();
        let m2 = eta.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n;
        let m4 = eta.iter().map(|e| (e - mean).powi(4)).sum::<f64>() / n;
        let (s2, s4) = w.components.iter().fold((0.0, 0.0), |(s2, s4), c| {
            (s2 + c.amplitude.powi(2), s4 + c.amplitude.powi(4))
        });
        hs.push(h);
        tz.push(10800.0 / ups as f64);
        above.push(eta.iter().filter(|e| **e - mean > h / 2.0).count() as f64 / n);
        kurt.push(m4 / (m2 * m2));
        kurt_th.push(3.0 - 1.5 * s4 / (s2 * s2));
    }
    let mean_se = |x: &[f64]| {
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        let sd = (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        (m, sd / n.sqrt())
    };
    let ((tz_m, tz_se), (p_m, p_se), (k_m, k_se)) = (mean_se(&tz), mean_se(&above), mean_se(&kurt));
    let k_ref = kurt_th.iter().sum::<f64>() / 12.0;
    println!("per-realization Hs: {hs:.3?}");
    println!(
        "zero-upcrossing period {tz_m:.4} s (+- {tz_se:.4}) vs Rice {tz_rice:.4} s: {:+.2} standard errors",
        (tz_m - tz_rice) / tz_se
    );
    println!(
        "fraction above Hs/2 {:.4} % (+- {:.4}) vs Gaussian {:.4} %: {:+.2} standard errors",
        100.0 * p_m,
        100.0 * p_se,
        100.0 * p_gauss,
        (p_m - p_gauss) / p_se
    );
    println!(
        "kurtosis {k_m:.4} (+- {k_se:.4}) vs random-phase sinusoids {k_ref:.4}: {:+.2} standard errors",
        (k_m - k_ref) / k_se
    );
    assert!((tz_m - tz_rice).abs() < 4.0 * tz_se, "T_z {tz_m} vs {tz_rice}");
    assert!((p_m - p_gauss).abs() < 4.0 * p_se, "fraction {p_m} vs {p_gauss}");
    assert!((k_m - k_ref).abs() < 4.0 * k_se, "kurtosis {k_m} vs {k_ref}");
    // Different realizations are different seas.
    assert!(hs.windows(2).all(|p| p[0] != p[1]));
}

/// erfc(x) (Numerical Recipes' erfcc, relative error below 1.2e-7).
fn libm_erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398 + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

#[test]
fn vary_takes_only_keys_that_leave_the_batch_alone() {
    let text = read(&lc3()) + "\n[[ensemble.vary]]\nkey = \"lines.0.length\"\nuniform = [900.0, 905.0]\n";
    let err = vfmoor::case::Case::from_str(&text, Path::new("x.toml"), &[])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("ensemble.vary[0].key") && err.contains("waves.hs"),
        "{err}"
    );
    let text = read(&lc3()) + "\n[[ensemble.vary]]\nkey = \"waves.tp\"\nuniform = [12.0, 9.0]\n";
    let err = vfmoor::case::Case::from_str(&text, Path::new("x.toml"), &[])
        .unwrap_err()
        .to_string();
    assert!(err.contains("ensemble.vary[0]") && err.contains("lo <= hi"), "{err}");
}
