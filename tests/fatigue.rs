//! Fatigue in ensembles: damage counted on every coupling step, so that it does not depend on
//! `output_dt`; a nominal diameter per line type; damage per year from the stated exposure. And
//! what a record that diverges leaves: a failed realization, never a huge histogram.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use vfmoor::backend::BackendChoice;
use vfmoor::ensemble::record::{Accumulator, MAX_BINS};
use vfmoor::ensemble::{read_records, run, EnsembleOptions};
use vfmoor::stats::fatigue::TnCurve;

fn lc3() -> PathBuf {
    root().join("cases/oc3_lc3.toml")
}

fn one_realization(dir: &Path, extra: &[&str]) -> vfmoor::ensemble::EnsembleDoc {
    one_realization_of(&lc3(), dir, extra)
}

fn one_realization_of(case: &Path, dir: &Path, extra: &[&str]) -> vfmoor::ensemble::EnsembleDoc {
    let mut sets: Vec<String> = ["simulation.duration=120", "ensemble.stats_from=20"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    sets.extend(extra.iter().map(|s| s.to_string()));
    let o = EnsembleOptions {
        backend: Some(BackendChoice::Cpu),
        ..EnsembleOptions::new(dir, 0, 1)
    };
    run(case, &sets, &o).unwrap()
}

#[test]
fn damage_does_not_depend_on_output_dt() {
    // LC3 (coupling step 0.05 s) with output every 0.1 s and every 0.05 s: the rainflow count runs
    // on every coupling step, so the damage is the same to round-off. The requirement is 1 %.
    let tmp = tempfile::tempdir().unwrap();
    let a = one_realization(&tmp.path().join("a"), &["simulation.output_dt=0.1"]);
    let b = one_realization(&tmp.path().join("b"), &["simulation.output_dt=0.05"]);
    let (ra, rb) = (
        read_records(&tmp.path().join("a")).unwrap(),
        read_records(&tmp.path().join("b")).unwrap(),
    );
    for (fa, fb) in ra[0].fatigue.iter().zip(&rb[0].fatigue) {
        let d = rel(fa.damage, fb.damage);
        println!(
            "{}: damage {:.6e} (output 0.1 s) and {:.6e} (0.05 s): {d:.1e} apart",
            fa.channel, fa.damage, fb.damage
        );
        assert!(d < 1e-12, "{}", fa.channel);
    }
    assert_eq!(a.statistics.fatigue.len(), b.statistics.fatigue.len());
}

#[test]
fn each_line_type_has_its_nominal_diameter_and_damage_per_year_its_exposure() {
    // The same realization with line type "main" at a nominal diameter of 50 mm, which wins over
    // the case's [fatigue] nominal_diameter = 0.0625: the same cycles on a smaller cross-section,
    // so damage x (62.5 / 50)^(2 m), m = 3 (DNV-OS-E301). And 2000 h a year of the sea state:
    // damage per year = damage per hour x 2000 (the default exposure is 8766 h, all year). Without
    // either, the diameter comes from the mass: 19.9e3 d^2 = 77.7066 kg/m, 62.49 mm.
    let tmp = tempfile::tempdir().unwrap();
    let base = one_realization(&tmp.path().join("base"), &[]);
    let thin = one_realization(
        &tmp.path().join("thin"),
        &["line_types.0.nominal_diameter=0.05", "fatigue.hours_per_year=2000"],
    );
    let d0 = 0.0625;
    assert_eq!(base.plan.nominal_diameters, vec![d0; 3]);
    let text = std::fs::read_to_string(lc3()).unwrap();
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("nominal_diameter"))
        .map(|l| format!("{l}\n"))
        .collect();
    let case = tmp.path().join("lc3_no_diameter.toml");
    std::fs::write(&case, without).unwrap();
    let from_mass = one_realization_of(&case, &tmp.path().join("mass"), &[]);
    println!(
        "nominal diameter from the mass: {:?} m",
        from_mass.plan.nominal_diameters
    );
    assert!(rel(from_mass.plan.nominal_diameters[0], (77.7066f64 / 19.9e3).sqrt()) < 1e-15);
    assert_eq!(thin.plan.nominal_diameters, vec![0.05; 3]);
    for (name, f) in &thin.statistics.fatigue {
        let f0 = &base.statistics.fatigue[name];
        let ratio = f.mean_damage_per_hour / f0.mean_damage_per_hour;
        let expected = (d0 / 0.05).powi(6);
        println!("{name}: damage ratio {ratio:.6} (closed form {expected:.6})");
        assert!(rel(ratio, expected) < 1e-12);
        assert!(rel(f.mean_damage_per_year, 2000.0 * f.mean_damage_per_hour) < 1e-15);
        assert!(rel(f0.mean_damage_per_year, 8766.0 * f0.mean_damage_per_hour) < 1e-15);
    }
}

#[test]
fn a_diverging_record_is_a_failed_realization_with_a_bounded_histogram() {
    let names = vec!["FairTen1".to_string()];
    let curve = [TnCurve::studless_chain(0.0625)];
    // Finite swings of +-5 GN (a 10 GN range, 1e6 bins of 10 kN): counted, the histogram held to
    // MAX_BINS bins (the last one holding the large ranges).
    let mut acc = Accumulator::new(&names, 0.0, 100.0, &curve, 1e4);
    for i in 0..=1000 {
        let t = i as f64 * 0.1;
        let row = [4.9e9 * (t * 0.5).sin()];
        acc.push_step(t, &row);
        acc.push(t, &row);
    }
    let r = acc.finish(0, 1, vec![], 100.0, None);
    assert!(r.completed(), "{:?}", r.reason);
    assert_eq!(r.fatigue[0].histogram.len(), MAX_BINS);
    assert!(r.fatigue[0].histogram[MAX_BINS - 1] > 0.0);
    // A tension that runs away to 1e12 N after 30 s: the realization is failed, with the channel,
    // its value and the time in the reason, and no statistics of a record that means nothing.
    let mut acc = Accumulator::new(&names, 0.0, 100.0, &curve, 1e4);
    for i in 0..=1000 {
        let t = i as f64 * 0.1;
        let row = [9e5 * (1.0 + (t - 30.0).max(0.0).powi(8))];
        acc.push_step(t, &row);
        acc.push(t, &row);
    }
    let r = acc.finish(0, 1, vec![], 100.0, None);
    let reason = r.reason.clone().unwrap_or_default();
    println!("{reason}");
    assert!(!r.completed());
    assert!(
        reason.contains("diverged") && reason.contains("FairTen1") && reason.contains("t = 3"),
        "{reason}"
    );
    assert!(r.channels.is_empty() && r.fatigue.is_empty());
}
