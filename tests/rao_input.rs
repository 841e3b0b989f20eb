//! RAO-driven motion's input: a WAMIT `.4` file reads as its `.3` twin's layout says (rotations
//! per A / L), OrcaFlex's lagging phases read as the conjugate, and every error a user can cause
//! names the file, the key and a fix; mutated RAO tables give errors, never a panic.

mod common;

use common::root;
use std::path::Path;
use vfmoor::case::Case;

/// The RAO case as text, in the folder `dir` (its `file` given as an absolute path).
fn rao_case(dir: &Path, file: &Path, extra: &str) -> (std::path::PathBuf, String) {
    let text = std::fs::read_to_string(root().join("cases/iea15_volturnus_rao.toml")).unwrap();
    let text = text.replace(
        "file = \"data/iea15_volturnus_rao.csv\"",
        &format!("file = \"{}\"\n{extra}", file.display()),
    );
    (dir.join("case.toml"), text)
}

fn load(dir: &Path, file: &Path, extra: &str, sets: &[&str]) -> Result<Case, vfmoor::Error> {
    let (path, text) = rao_case(dir, file, extra);
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Case::from_str(&text, &path, &sets)
}

fn assert_names(e: Result<Case, vfmoor::Error>, key: &str, hint: &str) {
    let msg = match e {
        Ok(_) => panic!("accepted a bad case"),
        Err(e) => e.to_string(),
    };
    println!("{msg}\n");
    assert!(
        msg.contains("case.toml") || msg.contains(".csv") || msg.contains(".4"),
        "no file: {msg}"
    );
    assert!(msg.contains(key), "message does not name {key}: {msg}");
    assert!(msg.contains("fix:"), "no fix: {msg}");
    assert!(
        msg.to_lowercase().contains(&hint.to_lowercase()),
        "lacks `{hint}`: {msg}"
    );
}

/// A `.4` file written from the shipped CSV (translations per A, rotations per A / L with
/// L = 2 m, Re and Im) reads back to the CSV's RAOs (measured 5.2e-16 relative; tolerance 2e-15, 3x:
/// 15 digits are written); and the
/// CSV read with `phase = "lag"` is its complex conjugate.
#[test]
fn wamit_4_files_and_lagging_phases_read_as_their_conventions_say() {
    let dir = tempfile::tempdir().unwrap();
    let csv = root().join("cases/data/iea15_volturnus_rao.csv");
    let lead = vfmoor::case::rao_csv::read(&csv, false).unwrap();
    let lag = vfmoor::case::rao_csv::read(&csv, true).unwrap();
    let nh = lead.headings.len();
    let mut four = String::new();
    for (f, w) in lead.omega.iter().enumerate() {
        for (h, beta) in lead.headings.iter().enumerate() {
            for d in 0..6 {
                let x = lead.x[f * nh + h][d] * if d < 3 { 1.0 } else { 2.0 };
                let per = 2.0 * std::f64::consts::PI / w;
                let (m, p) = (x.norm(), x.arg().to_degrees());
                four += &format!("{per:.12e} {beta} {} {m:e} {p} {:.15e} {:.15e}\n", d + 1, x.re, x.im);
            }
        }
    }
    let p4 = dir.path().join("vessel.4");
    std::fs::write(&p4, four).unwrap();
    let back = vfmoor::hydro::wamit::read_motion_rao(&p4, 2.0).unwrap();
    let mut worst = 0.0f64;
    for (a, b) in back.x.iter().flatten().zip(lead.x.iter().flatten()) {
        worst = worst.max((a - b).norm() / b.norm().max(1e-12));
    }
    for (a, b) in lag.x.iter().flatten().zip(lead.x.iter().flatten()) {
        assert!((a - b.conj()).norm() <= 1e-12 * b.norm().max(1e-12));
    }
    println!("the .4 file reads back within {worst:.2e}");
    assert!(worst < 2e-15, "{worst}");
    // And a case reads it, with its ULEN.
    let c = load(dir.path(), &p4, "ulen = 2.0", &[]).unwrap();
    assert!(matches!(c.motion, vfmoor::motion::Motion::Rao(_)));
}

#[test]
fn rao_errors_name_the_key_and_a_fix() {
    let dir = tempfile::tempdir().unwrap();
    let csv = root().join("cases/data/iea15_volturnus_rao.csv");
    let missing = dir.path().join("nowhere.csv");
    assert_names(load(dir.path(), &missing, "", &[]), "motion.file", "cannot read");
    assert_names(load(dir.path(), &csv, "phase = \"behind\"", &[]), "motion.phase", "lag");
    assert_names(load(dir.path(), &csv, "ramp = 10.0", &[]), "motion.ramp", "waves.ramp");
    assert_names(
        load(dir.path(), &csv, "", &["motion.kind=\"sinusoid\""]),
        "motion.mean",
        "kind = \"rao\"",
    );
    let drift = dir.path().join("no_drift.csv");
    let extra = format!("drift_file = \"{}\"", drift.display());
    assert_names(load(dir.path(), &csv, &extra, &[]), "motion.drift_file", "cannot read");
    // Headings -180 to 180 cover every direction; a table of one heading does not.
    let one = dir.path().join("one.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with('#') || l.starts_with("period") || l.split(',').nth(1) == Some("0"))
        .collect();
    std::fs::write(&one, rows.join("\n")).unwrap();
    assert_names(
        load(dir.path(), &one, "", &["waves.direction=45"]),
        "motion.file",
        "heading",
    );
    // An ensemble of RAO-driven motion in an unramped sea.
    let (path, text) = rao_case(dir.path(), &csv, "");
    std::fs::write(&path, text.replace("ramp = 60.0", "ramp = 0.0")).unwrap();
    let e = vfmoor::ensemble::Ensemble::load(&path, &[])
        .err()
        .expect("refused")
        .to_string();
    println!("{e}");
    assert!(e.contains("waves.ramp") && e.contains("fix:"), "{e}");
}

/// Mutations of an RAO CSV (lines dropped, numbers replaced by text, truncated, a column
/// removed) each give an error or a case, never a panic.
#[test]
fn mutated_rao_tables_never_panic() {
    let dir = tempfile::tempdir().unwrap();
    let csv = root().join("cases/data/iea15_volturnus_rao.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut mutants: Vec<String> = vec![String::new(), lines[..7].join("\n"), text[..text.len() / 2].to_string()];
    for k in [6, 7, 8, 500, lines.len() - 1] {
        let mut l = lines.clone();
        l.remove(k);
        mutants.push(l.join("\n"));
        let mut l = lines.clone();
        let bad = l[k].replacen(',', ",x", 1);
        l[k] = &bad;
        mutants.push(l.join("\n"));
    }
    mutants.push(text.replace("surge_phase,", ""));
    mutants.push(text.replace("period,", "frequency,period,"));
    let mut errors = 0;
    for (i, m) in mutants.iter().enumerate() {
        let p = dir.path().join(format!("m{i}.csv"));
        std::fs::write(&p, m).unwrap();
        if let Err(e) = load(dir.path(), &p, "", &[]) {
            assert!(e.to_string().contains("fix:"), "{e}");
            errors += 1;
        }
    }
    println!("{errors} of {} mutants refused", mutants.len());
    assert!(
        errors >= mutants.len() - 1,
        "a mutant with a hole in its grid was accepted"
    );
}
