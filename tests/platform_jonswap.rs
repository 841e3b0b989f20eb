//! The VolturnUS-S in a JONSWAP sea (`cases/iea15_volturnus_jonswap.toml`: Hs 6 m, Tp 10 s,
//! one hour): the standard deviations of surge, heave and pitch against RAFT 2.0.4 on the same
//! WAMIT files, mass and moorings (`tests/data/volturnus_raft.json`, written by
//! `validation/reference_volturnus_raft.py`), and against the linear frequency-domain model of
//! the same script with the case's AddBQuad linearised.

mod common;

use common::{case, column, cpu_series};
use serde_json::Value;

fn std_after(h: &[String], rows: &[Vec<f64>], name: &str, from: f64) -> f64 {
    let (t, y) = column(h, rows, name);
    let y: Vec<f64> = t.iter().zip(y).filter(|(t, _)| **t >= from).map(|(_, y)| y).collect();
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / y.len() as f64).sqrt()
}

#[test]
fn jonswap_motions_match_raft() {
    let text = std::fs::read_to_string(common::data("volturnus_raft.json")).unwrap();
    let r: Value = serde_json::from_str(&text).unwrap();
    let sea = r["seas"].as_array().unwrap().iter().find(|s| s["hs_m"] == 6.0).unwrap();
    let (h, rows) = cpu_series(&case("iea15_volturnus_jonswap.toml", &[]));
    // One hour is one sample of the sea: scale by the Hs it realised (4 std of the elevation),
    // which takes out most of the sampling error of the response's std (the responses are
    // nearly linear in the elevation).
    let hs = 4.0 * std_after(&h, &rows, "WaveElev", 60.0);
    // (DOF, channel, scale to RAFT's units, tolerance). Measured against RAFT with the case's
    // mass: surge +0.5 %, heave -3.5 %, pitch -3.2 %; tolerances 3x. What differs: RAFT's
    // hydrostatics come from its members (C33 0.8 % and C55 5.7 % above the .hst's with
    // gravity), it linearises the drag of its members (and adds their drag excitation) where
    // vfmoor has the case's quadratic damping on the body's velocity, and its moorings are
    // quasi-static where vfmoor's chains have their own inertia and drag (which lower the heave
    // RAO by 2 to 3.5 % between 10 and 16 s: tests/platform_rao.rs's runs on the chains).
    for (dof, channel, tol) in [
        ("surge", "PtfmSurge", 0.015),
        ("heave", "PtfmHeave", 0.105),
        ("pitch", "PtfmPitch", 0.10),
    ] {
        let ours = std_after(&h, &rows, channel, 60.0) * 6.0 / hs;
        let raft = sea["raft"]["case_mass"]["std"][dof].as_f64().unwrap();
        let linear = sea["linear_std"]["addbquad_linearised"][dof].as_f64().unwrap();
        let (e_raft, e_lin) = (ours / raft - 1.0, ours / linear - 1.0);
        println!(
            "{dof}: vfmoor {ours:.4} (sea realised Hs {hs:.3} m), RAFT {raft:.4} ({:+.2} %), linear with AddBQuad \
             linearised {linear:.4} ({:+.2} %)",
            100.0 * e_raft,
            100.0 * e_lin
        );
        assert!(e_raft.abs() < tol, "{dof}: {:.2} % from RAFT", 100.0 * e_raft);
    }
}
