//! OpenFAST models read as cases: the IEA 15 MW VolturnUS-S's `.fst` (cases/data/iea15_umainesemi/,
//! HydroDyn v2.03) against the independent Python reading of its ElastoDyn files
//! (`tests/data/iea15_rigid_mass.json`) and against the hand-written `cases/iea15_volturnus.toml`
//! (mass, restoring, natural periods, a free decay), its OpenFAST 4 layout (HydroDyn + SeaState,
//! tests/data/iea15_openfast4/) against the v2.03 one, and `vfmoor convert` and `check` on it.
//! Bad models (missing files, fuzzed mutations) are in `tests/openfast_input.rs`.

mod common;

use common::{case, column, cpu_series, root, vfmoor};
use nalgebra::{Matrix3, Matrix6};
use vfmoor::case::Case;

const FST: &str = "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi.fst";
const FST4: &str = "tests/data/iea15_openfast4/IEA-15-240-RWT-UMaineSemi.fst";

fn load(path: &str, sets: &[String]) -> Case {
    Case::load(&root().join(path), sets).unwrap_or_else(|e| panic!("{e}"))
}

/// The inertia tensor of a `[[bodies]]` entry (Ixx, Iyy, Izz, then the products, each the
/// integral of x y dm: the tensor holds their negatives).
fn tensor(i: &[f64]) -> Matrix3<f64> {
    let p = |k: usize| -i.get(k).copied().unwrap_or(0.0);
    Matrix3::new(i[0], p(3), p(4), p(3), i[1], p(5), p(4), p(5), i[2])
}

/// The largest |a - b| over the largest |b|.
fn rel6(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    (a - b).abs().max() / b.abs().max()
}

#[test]
fn the_bodies_are_elastodyns_rigid_mass_as_the_python_reading_gives_it() {
    let c = load(FST, &[]);
    let text = std::fs::read_to_string(common::data("iea15_rigid_mass.json")).unwrap();
    let r: serde_json::Value = serde_json::from_str(&text).unwrap();
    let refs = r["bodies"].as_array().unwrap();
    assert_eq!(c.spec.bodies.len(), refs.len());
    let mut worst: f64 = 0.0;
    for (b, x) in c.spec.bodies.iter().zip(refs) {
        assert_eq!(b.name, x["name"].as_str().unwrap());
        let num = |v: &serde_json::Value| v.as_f64().unwrap();
        let cm: Vec<f64> = x["cm_m"].as_array().unwrap().iter().map(num).collect();
        let j = Matrix3::from_fn(|a, k| num(&x["inertia_kg_m2"][a][k]));
        let e_mass = (b.mass - num(&x["mass_kg"])).abs() / num(&x["mass_kg"]);
        // Positions against the 150 m of the rotor's height, inertias against the body's largest.
        let e_cm = (0..3).map(|k| (b.cm[k] - cm[k]).abs() / 150.0).fold(0.0, f64::max);
        let e_j = (tensor(&b.inertia) - j).abs().max() / j.abs().max().max(1.0);
        println!("{}: mass {e_mass:.1e}, centre {e_cm:.1e}, inertia {e_j:.1e}", b.name);
        worst = worst.max(e_mass).max(e_cm).max(e_j);
    }
    // The same arithmetic (ElastoDyn's geometry, the stations refined 20 to an interval) in
    // another language, summed in another order: measured 1.5e-17 relative at worst (the hub's
    // tensor); tolerance 1e-14, a few ulps of the sums over 2,940 blade points (3x would be
    // below the spread of two libms' sin and cos).
    assert!(worst < 1e-14, "{worst:e}");
}

/// The settings of the hand-written case that are not the model's: its coupling and output
/// steps, still water, the fitted state-space radiation (the file asks for HydroDyn's
/// convolution, RdtnMod = 1), no drift (the file's DiffQTF = 12 reads as Newman's), vfmoor's
/// statics time, and its static equilibrium as the initial pose.
fn as_hand_written(duration: f64, surge: f64) -> Vec<String> {
    [
        format!("simulation.duration={duration}"),
        "simulation.dt=0.02".into(),
        "simulation.output_dt=0.1".into(),
        "waves.kind=still".into(),
        "platform.potential.radiation=state-space".into(),
        "platform.potential.drift=none".into(),
        "statics.max_time=1000".into(),
        format!("initial.surge={surge}"),
        "initial.heave=-0.351".into(),
        "initial.pitch=-1.451".into(),
    ]
    .to_vec()
}

/// `--set`s giving a case the bodies of `c`, at full precision.
fn bodies_of(c: &Case) -> Vec<String> {
    let mut out = vec![];
    for (i, b) in c.spec.bodies.iter().enumerate() {
        out.push(format!("bodies.{i}.mass={:?}", b.mass));
        out.push(format!("bodies.{i}.cm={:?}", b.cm));
        out.push(format!("bodies.{i}.inertia={:?}", b.inertia));
    }
    out
}

/// The rigid mass, the restoring with the mooring at the initial pose (as `vfmoor check`
/// prints it) and the coupled natural periods of a case.
fn linear(c: &Case) -> (Matrix6<f64>, Matrix6<f64>, Vec<f64>) {
    let cp = c.coupled.as_ref().unwrap();
    let m = &cp.model;
    let moor = vfmoor::statics::stiffness(&c.system, cp.initial, &c.water, &c.statics, 1.0, 1.0).unwrap();
    let k = m.restoring_at_rest() + Matrix6::from_fn(|i, j| moor.k[i][j]);
    let p = vfmoor::platform::linear::natural_periods(&(m.rigid_mass() + m.added_mass), &k);
    (m.rigid_mass(), k, p.coupled)
}

fn periods_error(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x / y - 1.0).abs()).fold(0.0, f64::max)
}

#[test]
fn the_fst_gives_the_hand_written_case() {
    let sets = as_hand_written(600.0, 0.42);
    let of = load(FST, &sets);
    let (m, k, t) = linear(&of);
    // With the model's bodies, at full precision, the hand-written case is the same arithmetic:
    // measured 0 (mass), 0 (restoring), 0 (periods); tolerance 1e-12, round-off.
    let same = case(
        "iea15_volturnus.toml",
        &bodies_of(&of).iter().map(String::as_str).collect::<Vec<_>>(),
    );
    let (m1, k1, t1) = linear(&same);
    let (em, ek, et) = (rel6(&m, &m1), rel6(&k, &k1), periods_error(&t, &t1));
    println!("with the model's bodies: mass {em:.1e}, restoring {ek:.1e}, periods {et:.1e}; periods {t:.3?} s");
    assert!(em < 1e-12 && ek < 1e-12 && et < 1e-12, "{em:e} {ek:e} {et:e}");
    // As written, its bodies carry 12 digits of tests/data/iea15_rigid_mass.json: measured
    // 9.4e-11 (mass), 5.4e-12 (restoring), 4.7e-11 (periods); tolerances 3x.
    let hand = case("iea15_volturnus.toml", &[]);
    let (m2, k2, t2) = linear(&hand);
    let (em, ek, et) = (rel6(&m, &m2), rel6(&k, &k2), periods_error(&t, &t2));
    println!("as written: mass {em:.2e}, restoring {ek:.2e}, periods {et:.2e}; periods {t2:.3?} s");
    assert!(em < 2.8e-10 && ek < 1.6e-11 && et < 1.4e-10, "{em:e} {ek:e} {et:e}");
}

/// The surge series of a case: its times and values.
fn surge(c: &Case) -> (Vec<f64>, Vec<f64>) {
    let (h, rows) = cpu_series(c);
    column(&h, &rows, "PtfmSurge")
}

/// The times and values of the local maxima of `y(t)`, each through the parabola of its three
/// samples.
fn peaks(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    (1..y.len() - 1)
        .filter(|&k| y[k] > y[k - 1] && y[k] >= y[k + 1])
        .map(|k| {
            let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
            let s = 0.5 * (a - c) / (a - 2.0 * b + c);
            (t[k] + s * (t[k + 1] - t[k]), b - 0.25 * (a - c) * s)
        })
        .collect()
}

#[test]
fn the_fst_decays_as_the_hand_written_case() {
    // A surge decay from 10 m off the equilibrium, 450 s (three periods of 137 s).
    let sets = as_hand_written(450.0, 10.42);
    let of = load(FST, &sets);
    let (t, x) = surge(&of);
    let mut hand_sets: Vec<String> = bodies_of(&of);
    hand_sets.extend(["simulation.duration=450".into(), "initial.surge=10.42".into()]);
    let same = case(
        "iea15_volturnus.toml",
        &hand_sets.iter().map(String::as_str).collect::<Vec<_>>(),
    );
    let (_, x1) = surge(&same);
    let diff = x.iter().zip(&x1).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    // The same physics step for step: measured 0 m; tolerance 1e-9 m, round-off.
    println!("with the model's bodies: largest surge difference {diff:.1e} m");
    assert!(diff < 1e-9, "{diff:e}");
    let hand = case(
        "iea15_volturnus.toml",
        &["simulation.duration=450", "initial.surge=10.42"],
    );
    let (th, xh) = surge(&hand);
    let (p, ph) = (peaks(&t, &x), peaks(&th, &xh));
    assert!(p.len() >= 3 && ph.len() >= 3, "{p:?} {ph:?}");
    let period = |p: &[(f64, f64)]| (p[2].0 - p[0].0) / 2.0;
    let e_t = period(&p) / period(&ph) - 1.0;
    let e_x = x.iter().zip(&xh).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    // As written (12-digit bodies): measured period -2.8e-12 relative (136.1181 s), the surge
    // series 2.8e-10 m apart at most; tolerances 3x.
    println!(
        "as written: period {:.4} s against {:.4} s ({e_t:+.1e}), largest surge difference {e_x:.1e} m",
        period(&p),
        period(&ph)
    );
    assert!(e_t.abs() < 8.4e-12 && e_x < 8.4e-10, "{e_t:e} {e_x:e}");
    // The file's own radiation model, HydroDyn's convolution (RdtnMod = 1), against the fitted
    // state space of the comparison above: measured period +1.4e-3 (136.309 s), the peaks 0.04
    // to 0.05 m higher (less radiation damping at the surge period); tolerance 3x on the period.
    let conv_sets: Vec<String> = sets.into_iter().filter(|s| !s.contains("radiation=")).collect();
    let (tc, xc) = surge(&load(FST, &conv_sets));
    let pc = peaks(&tc, &xc);
    let e_c = period(&pc) / period(&p) - 1.0;
    println!(
        "with the convolution: period {:.3} s ({e_c:+.1e}), peaks {:.3?}",
        period(&pc),
        pc
    );
    assert!(e_c.abs() < 4.2e-3, "{e_c:e}");
}

/// A case file's spec as JSON, its WAMIT paths resolved against the file's folder.
fn resolved(c: &Case) -> serde_json::Value {
    let mut v = serde_json::to_value(&c.spec).unwrap();
    let dir = c.path.parent().unwrap();
    let pot = &mut v["platform"]["potential"];
    for key in ["root", "drift_file", "state_space"] {
        if let Some(s) = pot[key].as_str() {
            let p = vfmoor::case::openfast::writer::relative_to(&dir.join(s), &root());
            pot[key] = serde_json::Value::String(p.display().to_string());
        }
    }
    v
}

#[test]
fn the_openfast_4_layout_gives_the_same_case() {
    let (v2, v4) = (load(FST, &[]), load(FST4, &[]));
    let (a, b) = (resolved(&v2), resolved(&v4));
    println!("{}", serde_json::to_string(&b["platform"]["potential"]).unwrap());
    // Every key of the case alike: bodies, platform (potential flow, matrices, members), waves,
    // lines, the initial pose; and so the resolved platform.
    for key in [
        "bodies",
        "platform",
        "waves",
        "environment",
        "lines",
        "line_types",
        "initial",
        "simulation",
    ] {
        assert_eq!(a[key], b[key], "{key}");
    }
    assert_eq!(a, b);
    let (m2, m4) = (&v2.coupled.as_ref().unwrap().model, &v4.coupled.as_ref().unwrap().model);
    assert_eq!(m2.rigid_mass(), m4.rigid_mass());
    assert_eq!(m2.restoring_at_rest(), m4.restoring_at_rest());
    // The sea comes from the SeaState file: the same notes, from the other file.
    assert!(
        v4.notes
            .iter()
            .any(|n| n.contains("SeaState.dat") && n.contains("WaveSeed(1)")),
        "{:?}",
        v4.notes
    );
}

#[test]
fn convert_writes_a_case_that_loads_and_check_reads_the_fst() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("case.toml");
    let (ok, stdout, err) = vfmoor(&["convert", FST, "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    println!("{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    // Every value says where it came from, e.g. the platform's mass from ElastoDyn's line 80.
    assert!(
        text.contains("mass = 17838000.0") && text.contains("# [kg] ED line 80 PtfmMass"),
        "{text}"
    );
    assert!(
        text.contains("DiffQTF = 12:") && text.contains("drift = \"newman\""),
        "{text}"
    );
    // The WAMIT root is relative to the written file, which loads to the model's case.
    let written = Case::load(&out, &[]).unwrap_or_else(|e| panic!("{e}"));
    let direct = load(FST, &[]);
    let (a, b) = (resolved(&written), resolved(&direct));
    assert_eq!(a, b);
    let (ok, stdout, err) = vfmoor(&["check", FST]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("IEA-15-240-RWT-UMaineSemi.fst: valid") && stdout.contains("6 bodies"),
        "{stdout}"
    );
    assert!(
        err.contains("CompAero = 2") && err.contains("give [rotor] hub"),
        "{err}"
    );
}
