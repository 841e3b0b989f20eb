//! The command line's stiffness matrix, offset curve and RAOs: `vfmoor stiffness` against
//! MoorPy, `vfmoor offsets` with its table, JSON and PNG, `vfmoor rao` with its table.

mod common;
use common::*;

#[test]
fn stiffness_prints_the_6x6_that_matches_moorpy() {
    // `vfmoor stiffness` of OC3 (cases/oc3_statics.toml, undisplaced, 2 m and 2 deg steps)
    // against MoorPy's analytic 6x6 (tests/data/moorpy_static.json). Measured as in
    // tests/oc3_statics.rs: diagonal within 0.30 %, K15 0.32 %; here the required bounds, 1 % on
    // the diagonal and 2 % off it, on the table's printed digits, and the JSON to the same.
    let (ok, table, err) = vfmoor(&["stiffness", "cases/oc3_statics.toml"]);
    assert!(ok, "{err}");
    assert!(table.contains("rows Fx Fy Fz [N] Mx My Mz [N m]"), "{table}");
    let (ok, json, err) = vfmoor(&["stiffness", "cases/oc3_statics.toml", "--json"]);
    assert!(ok, "{err}");
    let k: serde_json::Value = serde_json::from_str(&json).unwrap();
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data("moorpy_static.json")).unwrap()).unwrap();
    let kref = &m["stiffness"]["K_analytic_moorpy_getCoupledStiffnessA"];
    let at = |v: &serde_json::Value, i: usize, j: usize| v[i][j].as_f64().unwrap();
    for i in [0, 1, 2, 3, 4, 5] {
        let (a, b) = (at(&k["k"], i, i), at(kref, i, i));
        println!("K{}{}: {a:.6e} vs MoorPy {b:.6e}", i + 1, i + 1);
        assert!(rel(a, b) < 0.01, "K{}{}", i + 1, i + 1);
    }
    for (i, j) in [(0, 4), (4, 0), (1, 3), (3, 1)] {
        let (a, b) = (at(&k["k"], i, j), at(kref, i, j));
        println!("K{}{}: {a:.6e} vs MoorPy {b:.6e}", i + 1, j + 1);
        assert!(rel(a, b) < 0.02, "K{}{}", i + 1, j + 1);
    }
}

#[test]
fn offsets_prints_the_curve_writes_the_png_and_refuses_a_bad_range() {
    // `vfmoor offsets` (its numbers are checked against MoorPy in tests/oc3_statics.rs): the
    // table, JSON with every offset's fairlead tensions and restoring force, the PNG, and a
    // range that cannot be read named with its option.
    let (ok, out, err) = vfmoor(&["offsets", "cases/oc3_statics.toml", "--surge=-10:10:10"]);
    assert!(ok, "{err}");
    assert!(
        out.contains("| offset [m] | restoring [kN] | FairTen1 [kN] |") && out.contains("| 0 | 0.000 | 911.494 |"),
        "{out}"
    );
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("offsets.png");
    let (ok, out, err) = vfmoor(&[
        "offsets",
        "cases/oc3_statics.toml",
        "--surge",
        "-4,0,4",
        "--direction",
        "30",
        "--json",
        "--png",
        png.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["direction_deg"], 30.0);
    assert_eq!(v["rows"].as_array().unwrap().len(), 3);
    assert_eq!(v["rows"][0]["fairlead_tensions"].as_array().unwrap().len(), 3);
    assert!(v["rows"][2]["restoring"].as_f64().unwrap() > 0.0);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    let (ok, _, err) = vfmoor(&["offsets", "cases/oc3_statics.toml", "--surge", "5:-5:1"]);
    assert!(
        !ok && err.contains("--surge `5:-5:1`") && err.contains("FROM <= TO"),
        "{err}"
    );
}

/// `vfmoor rao` writes the CSV `[motion] kind = "rao"` reads and prints the natural periods: the
/// heave period of the VolturnUS-S at its static equilibrium against the reference's 20.445 s
/// at the undisplaced pose (`tests/data/volturnus_rao.json`; the mooring's heave stiffness is a
/// hundredth of the water plane's: measured 20.44 s, 0.005 s off as printed; tolerance 0.015 s).
#[test]
fn rao_writes_the_table_and_prints_the_natural_periods() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rao.csv");
    let (ok, stdout, err) = vfmoor(&["rao", "cases/iea15_volturnus.toml", "--out", out.to_str().unwrap()]);
    assert!(ok, "{err}");
    println!("{stdout}");
    let line = stdout.lines().find(|l| l.contains("natural periods")).unwrap();
    let periods: Vec<f64> = line
        .rsplit(": ")
        .next()
        .unwrap()
        .split(", ")
        .map(|t| t.parse().unwrap())
        .collect();
    let heave = periods.iter().copied().find(|t| (t - 20.445).abs() < 0.5).unwrap();
    assert!((heave - 20.445).abs() < 0.015, "{heave}");
    let (h, rows) = read_csv(&out);
    assert_eq!(h.len(), 14);
    assert_eq!(rows.len(), 100 * 37, "every WAMIT frequency at every heading");
    let (ok, _, err) = vfmoor(&[
        "check",
        "cases/iea15_volturnus_rao.toml",
        "--quiet",
        "--set",
        &format!("motion.file=\"{}\"", out.display()),
    ]);
    assert!(ok, "{err}");
}
