//! OC3 case (b) against MoorDyn 2.7.2 (tests/data/moordyn_case_b_fairten.csv, MoorDyn's run of
//! tests/data/moordyn_oc3_N30.dat): all fairleads surge 5 m at 10 s from static
//! equilibrium, no ramp. Over t >= 50 s, the max, min, mean and std of every line's fairlead
//! tension, and the RMS of the difference between the series, against MoorDyn's.
//!
//! Both codes discretise the same line the same way (30 segments, MoorDyn's BA, kbot, cbot and
//! coefficients), so their difference is the two time integrations (MoorDyn's RK2 at 1 ms, this
//! central difference at 3.333 ms) and MoorDyn's CSV rounding (0.01 N): measured at most 0.44 kN
//! on a statistic and an RMS of 1.09 kN (0.16 % of MoorDyn's std). The required 3 % (or 18 kN) and
//! 5 % were 40 to 200 times that; the tolerances below are 3x the measured, per line and
//! statistic.

mod common;
use common::*;
use vfmoor::backend::BackendChoice;
use vfmoor::drive::{run, RunOptions};

#[test]
fn case_b_matches_moordyn() {
    let case = case("oc3_mooring.toml", &[]);
    let dir = tempfile::tempdir().unwrap();
    let rep = run(
        &case,
        &RunOptions {
            backend: Some(BackendChoice::Cpu),
            ..RunOptions::new(dir.path(), 50.0)
        },
    )
    .unwrap();
    let (oh, ours) = read_csv(&rep.timeseries);
    let (_, refs) = read_csv(&data("moordyn_case_b_fairten.csv"));
    for line in 1..=3 {
        let c = oh.iter().position(|h| *h == format!("FairTen{line}")).unwrap();
        let (a, b) = paired_from(&ours, c, &refs, line, 50.0);
        let (sa, sb) = (stats(&a), stats(&b));
        // Measured differences [kN], max/min/mean/std: line 1 -0.25/-0.09/-0.16/-0.41; lines 2
        // and 3 -0.39/+0.44/-0.02/-0.24. Tolerances 3x, rounded up.
        let tols = if line == 1 {
            [0.8e3, 0.3e3, 0.5e3, 1.3e3]
        } else {
            [1.2e3, 1.4e3, 0.1e3, 0.8e3]
        };
        for (k, name) in ["max", "min", "mean", "std"].iter().enumerate() {
            let tol = tols[k];
            println!(
                "line {line} {name}: {:.1} kN vs MoorDyn {:.1} kN (diff {:.2} kN, tolerance {:.1} kN)",
                sa[k] / 1e3,
                sb[k] / 1e3,
                (sa[k] - sb[k]) / 1e3,
                tol / 1e3
            );
            assert!((sa[k] - sb[k]).abs() < tol);
        }
        let rms = (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
        println!(
            "line {line}: RMS difference {:.2} kN = {:.3} % of MoorDyn's std",
            rms / 1e3,
            100.0 * rms / sb[3]
        );
        // Measured 0.159 % (line 1) and 0.088 % (lines 2, 3) of MoorDyn's std; tolerance 3x.
        let rms_tol = if line == 1 { 0.005 } else { 0.0027 };
        assert!(rms < rms_tol * sb[3], "line {line}: RMS {rms} N");
    }
    // The summary's steady statistics are those of the same window (a consistency check of the
    // summary against the CSV it wrote; 1e-6 stays: the CSV rounds the series).
    let s = &rep.summary.steady["FairTen1"];
    let c = oh.iter().position(|h| h == "FairTen1").unwrap();
    let a: Vec<f64> = ours.iter().filter(|r| r[0] >= 50.0 - 1e-9).map(|r| r[c]).collect();
    assert!((s.mean - stats(&a)[2]).abs() < 1e-6 * stats(&a)[2]);
}
