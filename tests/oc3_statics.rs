//! OC3-Hywind statics against MoorPy 1.3.0 (tests/data/moorpy_static.json and
//! moorpy_offset_curve.csv, its runs of this mooring, listed in tests/data/README.md). MoorPy's
//! continuous catenary is exact to round-off (moorpy_static.json checks it against an independent
//! catenary to 2e-16); the differences are this solver's 30-segment discretisation, with the touchdown
//! between nodes. The requirement was 0.3 % to 2 %; the measured errors are 10 to 50 times smaller,
//! and the tolerances below are 3x them.

mod common;
use common::*;
use vfmoor::case::Case;
use vfmoor::motion::Pose;
use vfmoor::statics::{self, Statics};

fn moorpy() -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(data("moorpy_static.json")).unwrap()).unwrap()
}

fn solve(case: &Case, dofs: [f64; 6]) -> Statics {
    statics::solve(&case.system, &Pose::from_dofs_deg(dofs), &case.water, &case.statics).unwrap()
}

#[test]
fn undisplaced_state_matches_moorpy() {
    let case = case("oc3_statics.toml", &[]);
    let st = solve(&case, [0.0; 6]);
    let m = moorpy();
    for (i, l) in st.lines.iter().enumerate() {
        let r = &m["static_undisplaced"][format!("line{}", i + 1)];
        let t_ref = r["fairlead_tension_N"].as_f64().unwrap();
        let laid_ref = r["seabed_length_m"].as_f64().unwrap();
        println!(
            "line {}: tension {:.1} N vs {t_ref:.1} N ({:.4} %), laid {:.2} m vs {laid_ref:.2} m",
            i + 1,
            l.fairlead_tension,
            100.0 * rel(l.fairlead_tension, t_ref),
            l.laid_length
        );
        assert!(l.converged);
        // Tension: measured 0.0444 %, tolerance 0.14 % (3x). Laid length: measured 0.31 m short
        // (the touchdown interpolated between nodes 30 m apart), tolerance 1 m (3x; the requirement was
        // one segment, 30.07 m).
        assert!(rel(l.fairlead_tension, t_ref) < 1.4e-3);
        assert!((l.laid_length - laid_ref).abs() < 1.0, "laid {} m", l.laid_length);
        // The line pulls the platform towards its anchor and down.
        let f = r["fairlead_force_on_platform_xyz_N"].as_array().unwrap();
        let worst_c = (0..3)
            .map(|k| (l.fairlead_force[k] - f[k].as_f64().unwrap()).abs() / t_ref)
            .fold(0.0, f64::max);
        println!(
            "line {}: force components within {:.4} % of the tension",
            i + 1,
            100.0 * worst_c
        );
        // Components: measured within 0.038 % of the tension, tolerance 0.12 % (3x).
        for (k, fk) in f.iter().enumerate() {
            let fk = fk.as_f64().unwrap();
            assert!(
                (l.fairlead_force[k] - fk).abs() < 1.2e-3 * t_ref,
                "component {k}: {} vs {fk}",
                l.fairlead_force[k]
            );
        }
    }
    // Total vertical load -1,607,184 N (published -1,607,000 N): measured 0.0400 %, tolerance
    // 0.12 % (3x).
    let fz_ref = m["static_undisplaced"]["total_force_on_platform_6dof"][2]
        .as_f64()
        .unwrap();
    println!(
        "total Fz {:.1} N vs {fz_ref:.1} N ({:.4} %)",
        st.platform_load[2],
        100.0 * rel(st.platform_load[2], fz_ref)
    );
    assert!(rel(st.platform_load[2], fz_ref) < 1.2e-3);
}

#[test]
fn stiffness_by_central_differences_matches_moorpy() {
    let case = case("oc3_statics.toml", &[]);
    let m = moorpy();
    let k_ref = &m["stiffness"]["K_analytic_moorpy_getCoupledStiffnessA"];
    let kref = |i: usize, j: usize| k_ref[i][j].as_f64().unwrap();
    // Offsets of 2 m and 2 deg. On the discrete line the local stiffness ripples as the touchdown
    // crosses a node (K33 by +-0.1 m differences swings from 11.07e3 to 12.30e3 N/m between 30 and
    // 45 segments); a +-2 m difference spans most of a segment's touchdown travel and averages
    // the ripple out, as MoorPy's continuous catenary does exactly.
    // `vfmoor stiffness`'s function, at its default steps.
    let ks = statics::stiffness(&case.system, [0.0; 6], &case.water, &case.statics, 2.0, 2.0).unwrap();
    let k = |i: usize, j: usize| ks.k[i][j];
    // Measured: K11 0.241 %, K33 0.020 %, K44 0.296 %, K55 0.196 %, K66 0.037 %, K15 0.319 %
    // (the touchdown's stiffness ripple left by the +-2 m difference); tolerances 3x.
    for (i, tol) in [(0, 0.0075), (2, 0.0006), (3, 0.009), (4, 0.006), (5, 0.0012)] {
        println!(
            "K{}{}: {:.6e} vs MoorPy {:.6e} ({:.3} %)",
            i + 1,
            i + 1,
            k(i, i),
            kref(i, i),
            100.0 * rel(k(i, i), kref(i, i))
        );
        assert!(rel(k(i, i), kref(i, i)) < tol);
    }
    println!(
        "K15: {:.6e} vs MoorPy {:.6e} ({:.3} %)",
        k(0, 4),
        kref(0, 4),
        100.0 * rel(k(0, 4), kref(0, 4))
    );
    assert!(rel(k(0, 4), kref(0, 4)) < 0.01);
    // Symmetry of the OC3 pattern: K22 = K11 (MoorPy's analytic K22 equals its K11 to 3e-8).
    // Measured 1.75e-4 (line 1 along x against lines 2 and 3 at 120 deg: the discrete
    // touchdown sits differently on them); tolerance 6e-4 (3x).
    println!("K22 {:.6e} vs K11 ({:.2e} relative)", k(1, 1), rel(k(1, 1), k(0, 0)));
    assert!(rel(k(1, 1), k(0, 0)) < 6e-4);
}

#[test]
fn offset_curve_matches_moorpy() {
    // The offset curve of `vfmoor offsets` (statics::offset_curve), surge -20 to +20 m by 2 m,
    // against MoorPy's: every line's fairlead tension and the restoring force.
    let case = case("oc3_statics.toml", &[]);
    let text = std::fs::read_to_string(data("moorpy_offset_curve.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (c_s, c_r, c_t) = (
        col("surge_m"),
        col("restoring_force_N(=-Fx)"),
        [col("L1_fair_T_N"), col("L2_fair_T_N"), col("L3_fair_T_N")],
    );
    let refs: Vec<Vec<f64>> = lines
        .map(|row| row.split(',').map(|x| x.parse().unwrap()).collect())
        .filter(|v: &Vec<f64>| v[c_s].abs() <= 20.0 + 1e-9)
        .collect();
    let offsets: Vec<f64> = refs.iter().map(|v| v[c_s]).collect();
    let curve =
        vfmoor::statics::offset_curve(&case.system, [0.0; 6], &case.water, &case.statics, &offsets, 0.0).unwrap();
    let (mut worst, mut worst_r): (f64, f64) = (0.0, 0.0);
    for (row, v) in curve.rows.iter().zip(&refs) {
        for (li, &c) in c_t.iter().enumerate() {
            let e = rel(row.fairlead_tensions[li], v[c]);
            worst = worst.max(e);
            // Every line's fairlead tension: measured worst 0.0739 %, tolerance 0.22 % (3x; the
            // requirement was 0.5 %).
            assert!(
                e < 2.2e-3,
                "surge {} m, line {}: {:.1} vs {:.1} N",
                row.offset,
                li + 1,
                row.fairlead_tensions[li],
                v[c]
            );
        }
        // The restoring force, relative to the largest on the curve (it crosses zero).
        worst_r = worst_r.max((row.restoring - v[c_r]).abs());
    }
    let scale = refs.iter().map(|v| v[c_r].abs()).fold(0.0, f64::max);
    println!(
        "offset curve: worst fairlead-tension difference {:.4} %, restoring force {:.0} N = {:.4} % of the largest, over {} offsets",
        100.0 * worst,
        worst_r,
        100.0 * worst_r / scale,
        curve.rows.len()
    );
    // Measured 0.042 % of the largest (626 N of 1.49 MN); tolerance 0.13 % (3x).
    assert!(worst_r < 1.3e-3 * scale);
    assert_eq!(curve.rows.len(), 21);
}
