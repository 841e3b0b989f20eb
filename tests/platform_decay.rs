//! Free decays of the moored VolturnUS-S (`cases/iea15_volturnus_decay_*.toml`): their periods
//! against the undamped natural periods of the linear model of the same WAMIT data, mass and
//! MoorPy's linearised mooring (`tests/data/volturnus_rao.json`: A(omega_n) iterated at each
//! mode). The published table of the platform's definition report (Allen et al. 2020,
//! NREL/TP-5000-76773) is not in `tests/data/` (`volturnus_natural_frequencies.json` says what
//! was found instead); RAFT's eigen frequencies of the same files are beside the linear model's
//! in `tests/data/volturnus_raft.json`.

mod common;

use common::volturnus::{linear_mooring, reference};
use common::{case, column, cpu_series};

/// The mean period between zero up-crossings (about the record's mean) of `y(t)` [s].
fn decay_period(t: &[f64], y: &[f64]) -> f64 {
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let ups: Vec<f64> = (1..y.len())
        .filter(|&k| y[k - 1] < mean && y[k] >= mean)
        .map(|k| t[k - 1] + (mean - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]))
        .collect();
    assert!(ups.len() >= 3, "{} up-crossings", ups.len());
    (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64
}

/// The period of the `dof` decay case, on its chains or on `mooring` instead (then from its
/// decay's amplitude `from` off the undisplaced pose).
fn period(dof: &str, channel: &str, mooring: &[String], from: f64) -> f64 {
    let mut sets = mooring.to_vec();
    if !mooring.is_empty() {
        sets.push(format!("initial={{{dof}={from}}}"));
    }
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    let c = case(&format!("iea15_volturnus_decay_{dof}.toml"), &sets);
    let (h, rows) = cpu_series(&c);
    let (t, y) = column(&h, &rows, channel);
    decay_period(&t, &y)
}

#[test]
fn decay_periods_match_the_linear_natural_periods() {
    let r = reference();
    let linear = linear_mooring(&r);
    // (DOF, channel, tolerance on the linear mooring, tolerance on the chains). On the linear
    // mooring the body is the reference's; measured 0.08 % surge, 0.07 % heave, 0.23 % pitch,
    // 0.07 % yaw; tolerances 3x, at least 0.3 %. On the chains the lines' own inertia and drag,
    // and the mooring at its own pose (the body settles 0.35 m deeper and 1.5 deg nose down),
    // come in, which the linear model leaves out: measured +0.32 %, +0.77 %, +0.97 %, +2.98 %
    // (yaw: the chains' mass at the fairleads' radius adds yaw inertia); tolerances 3x.
    for (dof, channel, from, tol_linear, tol_chains) in [
        ("surge", "PtfmSurge", 10.0, 0.003, 0.014),
        ("heave", "PtfmHeave", 2.0, 0.003, 0.023),
        ("pitch", "PtfmPitch", 3.0, 0.003, 0.03),
        ("yaw", "PtfmYaw", 5.0, 0.003, 0.09),
    ] {
        let expected = r["natural_periods"][dof]["period_s"].as_f64().unwrap();
        let on_linear = period(dof, channel, &linear, from);
        let on_chains = period(dof, channel, &[], from);
        let (e_lin, e_ch) = (on_linear / expected - 1.0, on_chains / expected - 1.0);
        println!(
            "{dof}: linear model {expected:.3} s; decay on the linear mooring {on_linear:.3} s ({:+.2} %), \
             on the chains {on_chains:.3} s ({:+.2} %)",
            100.0 * e_lin,
            100.0 * e_ch
        );
        assert!(
            e_lin.abs() < tol_linear,
            "{dof} on the linear mooring: {:.2} %",
            100.0 * e_lin
        );
        assert!(e_ch.abs() < tol_chains, "{dof} on the chains: {:.2} %", 100.0 * e_ch);
    }
}
