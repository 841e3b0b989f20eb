//! Decoupled against coupled, and smooth starts.
//!
//! - On the mooring the RAOs take (MoorPy's linear stiffness, `tests/data/volturnus_rao.json`),
//!   the coupled VolturnUS-S in a small JONSWAP sea and the motion its own RAOs drive through the
//!   same sea have the same surge, heave and pitch std.
//! - With the chains, the RAO-driven fairlead tensions against the coupled run's (docs/rao.md
//!   explains the difference: the chains' reaction on the platform).
//! - A sinusoid with a ramp starts without the jump one without a ramp has, and the steady
//!   statistics do not depend on it.

mod common;

use common::volturnus::{linear_mooring, reference};
use common::{case, column, cpu_series, stats};

/// The std of `name` from 60 s on.
fn std_from_60(h: &[String], rows: &[Vec<f64>], name: &str) -> f64 {
    let (t, y) = column(h, rows, name);
    let y: Vec<f64> = t.iter().zip(&y).filter(|(t, _)| **t >= 60.0).map(|(_, y)| *y).collect();
    stats(&y)[3]
}

const SMALL_SEA: [&str; 2] = ["simulation.duration=1260", "waves.hs=1.0"];
const DOFS: [&str; 3] = ["PtfmSurge", "PtfmHeave", "PtfmPitch"];

/// The coupled run on the linear mooring against the motion of the RAOs `vfmoor rao` computes
/// for the same body and mooring, in the same sea (Hs 1 m, Tp 10 s, seed 1), 60 s to 1260 s.
#[test]
fn on_a_linear_mooring_rao_driven_motion_is_the_coupled_motion() {
    let r = reference();
    let mut sets = linear_mooring(&r);
    sets.extend(SMALL_SEA.iter().map(|s| s.to_string()));
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    let coupled = case("iea15_volturnus_jonswap.toml", &sets);
    let raos = vfmoor::case::rao::compute(&coupled).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("rao.csv");
    std::fs::write(&csv, vfmoor::case::rao_csv::write(&raos.table, &raos.comments)).unwrap();
    let file = format!("motion.file=\"{}\"", csv.display());
    let driven = case(
        "iea15_volturnus_rao.toml",
        &[SMALL_SEA[0], SMALL_SEA[1], &file, "motion.mean=[0, 0, 0, 0, 0, 0]"],
    );
    let (h, rows) = cpu_series(&coupled);
    // Tolerances: 3x the measured differences (+0.12 %, +0.57 %, -0.28 %); the heave's is the
    // fitted state-space radiation near the heave resonance.
    for (d, tol) in DOFS.iter().zip([0.004, 0.017, 0.009]) {
        let k = DOFS.iter().position(|x| x == d).map(|i| [0, 2, 4][i]).unwrap();
        let x: Vec<f64> = (600..=12600)
            .map(|i| driven.motion.dofs_at(i as f64 * 0.1)[k])
            .collect();
        let (want, got) = (std_from_60(&h, &rows, d), stats(&x)[3]);
        println!(
            "{d}: coupled std {want:.5}, RAO-driven {got:.5} ({:+.2} %)",
            100.0 * (got / want - 1.0)
        );
        assert!((got / want - 1.0).abs() < tol, "{d}");
    }
}

/// With the chains, Hs 1 m: the RAO-driven fairlead tension std against the coupled run's. The
/// RAO-driven heave is 3.6 % larger (the chains' reaction on the platform, which the RAOs'
/// linear mooring leaves out), so the tensions are larger too: measured +2.45 % (FairTen1) and
/// +3.99 % (FairTen2, 3). Tolerance: 0 to 3x those, the decoupled analysis conservative.
#[test]
fn with_chains_rao_driven_tensions_are_the_coupled_ones_a_little_larger() {
    let coupled = case("iea15_volturnus_jonswap.toml", &SMALL_SEA);
    let driven = case("iea15_volturnus_rao.toml", &SMALL_SEA);
    let (hc, rc) = cpu_series(&coupled);
    let (hd, rd) = cpu_series(&driven);
    for (name, measured) in [("FairTen1", 0.0245), ("FairTen2", 0.0399), ("FairTen3", 0.0399)] {
        let (want, got) = (std_from_60(&hc, &rc, name), std_from_60(&hd, &rd, name));
        let diff = got / want - 1.0;
        println!(
            "{name}: coupled std {:.3} kN, RAO-driven {:.3} kN ({:+.2} %)",
            want / 1e3,
            got / 1e3,
            100.0 * diff
        );
        assert!(diff > 0.0 && diff < 3.0 * measured, "{name}: {diff}");
    }
    for d in DOFS {
        let (want, got) = (std_from_60(&hc, &rc, d), std_from_60(&hd, &rd, d));
        println!(
            "{d}: coupled std {want:.5}, RAO-driven {got:.5} ({:+.2} %)",
            100.0 * (got / want - 1.0)
        );
    }
}

/// The VolturnUS-S MoorDyn deck surging 3 m / 12 s for 200 s, statistics from 100 s: with a 20 s
/// ramp the whole record's FairTen1 maximum is the steady maximum (within 2 %; measured 1.9e-8);
/// without it the start-up jump is in the whole record (measured 3778.7 kN against 2666.1 kN)
/// and the steady statistics are the same (measured 2.5e-8 relative at most, FairTen2's maximum:
/// the start-up's transient has died down to that by 100 s; tolerance 1e-7).
#[test]
fn a_ramped_sinusoid_starts_without_the_jump_and_keeps_the_steady_statistics() {
    let deck = common::root().join("cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat");
    let run = |ramp: f64| {
        let sets = vec![
            "simulation.duration=200".to_string(),
            format!("motion={{kind=\"sinusoid\", surge={{amplitude=3.0, period=12.0}}, ramp={ramp}}}"),
        ];
        let c = vfmoor::case::Case::load(&deck, &sets).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let opts = vfmoor::drive::RunOptions {
            backend: Some(vfmoor::backend::BackendChoice::Cpu),
            ..vfmoor::drive::RunOptions::new(dir.path(), 100.0)
        };
        vfmoor::drive::run(&c, &opts).unwrap().summary
    };
    let (ramped, sudden) = (run(20.0), run(0.0));
    assert_eq!(ramped.windows.channels, [0.0, 200.0]);
    assert_eq!(ramped.windows.steady, Some([100.0, 200.0]));
    let whole = ramped.channels["FairTen1"].max;
    let steady = ramped.steady["FairTen1"].max;
    println!(
        "ramp 20 s: whole max {:.1} kN, steady max {:.1} kN",
        whole / 1e3,
        steady / 1e3
    );
    assert!((whole / steady - 1.0).abs() < 0.02);
    let jump = sudden.channels["FairTen1"].max;
    println!("no ramp: whole max {:.1} kN", jump / 1e3);
    assert!(jump > 1.3 * steady, "the start-up jump is in the whole record");
    let mut worst = 0.0f64;
    for name in ["FairTen1", "FairTen2", "AnchTen1"] {
        let (a, b) = (&ramped.steady[name], &sudden.steady[name]);
        for (x, y) in [(a.max, b.max), (a.min, b.min), (a.mean, b.mean), (a.std, b.std)] {
            worst = worst.max((x / y - 1.0).abs());
        }
    }
    println!("steady statistics with and without the ramp: {worst:.2e} apart");
    assert!(worst < 1e-7, "{worst}");
}
