//! The command line as a user runs it: `check`, `statics --json`, `run` outputs, errors and exit
//! codes, failure handling, and `--help` of every command.

mod common;
use common::*;

#[test]
fn check_prints_the_stable_step_and_its_limiting_term() {
    let (ok, out, err) = vfmoor(&["check", "cases/oc3_mooring.toml"]);
    assert!(ok, "{err}");
    println!("{out}");
    // The structure of what `check` prints, not its numbers: the bounds themselves are checked
    // against docs/theory.md (src/line/stability.rs) and shown sharp by running the scheme at
    // and around them (tests/stability.rs). Each line prints its three bounds, the smallest, and
    // the term that sets it; for OC3 that is the seabed contact.
    let number_before = |text: &str, unit: &str| -> f64 {
        let head = &text[..text.find(unit).unwrap_or_else(|| panic!("no `{unit}` in {text}"))];
        head.trim_end()
            .rsplit(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap_or_else(|e| panic!("{head}: {e}"))
    };
    let bounds: Vec<&str> = out
        .lines()
        .filter(|l| l.trim_start().starts_with("stable step:"))
        .collect();
    assert_eq!(bounds.len(), 3, "one stable-step line per line: {out}");
    for l in &bounds {
        let terms: Vec<f64> = ["axial wave ", "with axial damping ", "seabed contact "]
            .iter()
            .map(|t| {
                number_before(
                    &l[l.find(t).unwrap_or_else(|| panic!("no `{t}` in {l}")) + t.len()..],
                    "ms",
                )
            })
            .collect();
        let chosen = number_before(&l[l.find("->").unwrap() + 2..], "ms");
        let smallest = terms.iter().cloned().fold(f64::INFINITY, f64::min);
        assert_eq!(chosen, smallest, "the limit is the smallest bound: {l}");
        assert_eq!(chosen, terms[2], "{l}");
        assert!(
            l.ends_with("(seabed contact stiffness and damping (kbot, cbot))"),
            "{l}"
        );
    }
    // The wet weight against the published 698.094 N/m (docs/theory.md section 1; MoorPy 698.0945),
    // printed to 3 decimals: the published number's own precision.
    let w = number_before(&out[..out.find("N/m").unwrap() + 3], "N/m");
    assert!((w - 698.094).abs() < 1.5e-3, "{w}");
    // The mooring step divides the 10 ms coupling step into whole substeps, below the limit by
    // the `auto` fraction (0.8).
    let h = number_before(&out[out.find("mooring step").unwrap()..], "ms");
    let k = number_before(&out[out.find("mooring step").unwrap()..], "substep(s)");
    let limit = number_before(&bounds[0][bounds[0].find("->").unwrap() + 2..], "ms");
    println!("mooring step {h} ms x {k} substeps, limit {limit} ms");
    assert!(
        (h * k - 10.0).abs() < 1e-3 && h <= 0.8 * limit,
        "{h} x {k} against {limit}"
    );
    assert!(out.contains("93 nodes"), "{out}");
}

#[test]
fn statics_json_has_the_documented_keys_and_takes_negative_offsets() {
    let (ok, out, err) = vfmoor(&["statics", "cases/oc3_statics.toml", "--offset=-10,0,0,0,0,0", "--json"]);
    assert!(ok, "{err}");
    // A leading minus needs no `=` (README, Commands): the same statics either way.
    let (ok, spaced, err) = vfmoor(&[
        "statics",
        "cases/oc3_statics.toml",
        "--offset",
        "-10,0,0,0,0,0",
        "--json",
    ]);
    assert!(ok && spaced == out, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let lines = v["lines"].as_array().unwrap();
    assert_eq!(lines.len(), 3);
    for l in lines {
        let f: Vec<f64> = l["fairlead_force"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let t = l["fairlead_tension"].as_f64().unwrap();
        println!(
            "|F| {:.1e}, H {:.1e}, V {:.1e} relative to the printed tension",
            (f.iter().map(|x| x * x).sum::<f64>().sqrt() - t).abs() / t,
            (l["horizontal"].as_f64().unwrap() - f[0].hypot(f[1])).abs() / t,
            (l["vertical"].as_f64().unwrap() - f[2].abs()).abs() / t
        );
        // Consistency of the printed fields (serde writes f64 exactly): measured 0; 1e-12 is
        // round-off of recomputing them.
        assert!((f.iter().map(|x| x * x).sum::<f64>().sqrt() - t).abs() < 1e-12 * t);
        assert!((l["horizontal"].as_f64().unwrap() - f[0].hypot(f[1])).abs() < 1e-12 * t);
        assert!((l["vertical"].as_f64().unwrap() - f[2].abs()).abs() < 1e-12 * t);
        for k in ["anchor_tension", "laid_length"] {
            assert!(l[k].as_f64().unwrap() >= 0.0);
        }
    }
    // Surge -10 m loads line 1 (anchor at +x): moorpy_offset_curve.csv gives 1,356,848 N (tested
    // to 0.5 % in oc3_statics.rs); here only the direction of the effect.
    let t1 = lines[0]["fairlead_tension"].as_f64().unwrap();
    let t2 = lines[1]["fairlead_tension"].as_f64().unwrap();
    assert!(t1 > 1.2e6 && t2 < 9.0e5, "{t1} {t2}");
    let load = v["platform_load"].as_array().unwrap();
    assert_eq!(load.len(), 6);
    assert!(load[0].as_f64().unwrap() > 0.0, "restoring force towards +x");
    // Every quantity of a line and of the whole has its unit under `units`: forces in N (the
    // tension above is 1.36e6 N by MoorPy), lengths in m, the pose and the load by entry.
    let units = &v["units"];
    let line = lines[0].as_object().unwrap();
    let keys = line
        .iter()
        .filter(|(_, x)| x.is_number() || x.is_array())
        .map(|(k, _)| k.as_str());
    for key in keys.chain(["pose_dofs", "platform_load"]) {
        assert!(!units[key].is_null(), "no unit for `{key}` in {units}");
    }
    assert_eq!(units["fairlead_tension"], "N");
    assert_eq!(units["laid_length"], "m");
    assert_eq!(units["pose_dofs"][3], "deg");
    assert_eq!(units["platform_load"][4], "N m");
    assert_eq!(v["line_labels"], serde_json::json!(["1", "2", "3"]));
    // A line with sections is one entry per section, named n.k: the semi-taut case's second,
    // fourth and sixth [[lines]] have two sections each (cases/semitaut_network.toml).
    let (ok, out, err) = vfmoor(&["statics", "cases/semitaut_network.toml", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let want = ["1", "2.1", "2.2", "3", "4.1", "4.2", "5", "6.1", "6.2"];
    assert_eq!(v["line_labels"], serde_json::json!(want));
    assert_eq!(v["lines"].as_array().unwrap().len(), want.len());
}

#[test]
fn run_writes_streamed_csv_and_summary_with_overrides() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let (ok, stdout, err) = vfmoor(&[
        "run",
        "cases/oc3_mooring.toml",
        "--out",
        out.to_str().unwrap(),
        "--stats-from",
        "2",
        "--backend",
        "cpu",
        "--set",
        "simulation.duration=5",
        "--set",
        "lines.0.segments=20",
        "--set",
        "motion.surge.amplitude=2",
    ]);
    assert!(ok, "{err}");
    assert!(stdout.contains("timeseries.csv"), "{stdout}");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("time,FairTen1,FairTen2,FairTen3,AnchTen1,AnchTen2,AnchTen3,FairFx1,FairFy1,FairFz1,"));
    assert!(header.ends_with("PtfmSurge,PtfmSway,PtfmHeave,PtfmRoll,PtfmPitch,PtfmYaw"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 51, "0 to 5 s every 0.1 s");
    // PtfmSurge follows the override: 2 sin(2 pi t / 10).
    let surge = header.split(',').position(|h| h == "PtfmSurge").unwrap();
    let r = &rows[25];
    println!(
        "PtfmSurge at t = {}: {:.1e} m from 2 sin(2 pi t / 10)",
        r[0],
        (r[surge] - 2.0 * (2.0 * std::f64::consts::PI * r[0] / 10.0).sin()).abs()
    );
    // The CSV writes f64 exactly: measured 0; 1e-12 m is round-off of recomputing the sine.
    assert!((r[surge] - 2.0 * (2.0 * std::f64::consts::PI * r[0] / 10.0).sin()).abs() < 1e-12);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for k in ["min", "max", "mean", "std"] {
        assert!(s["channels"]["FairTen1"][k].is_f64());
        assert!(s["steady"]["AnchTen3"][k].is_f64());
    }
    let run = &s["run"];
    for k in [
        "wall_seconds",
        "total_wall_seconds",
        "node_steps_per_second",
        "real_time_factor",
    ] {
        assert!(run[k].as_f64().unwrap() > 0.0, "{k}");
    }
    assert_eq!(run["steps"].as_u64(), Some(500));
    assert_eq!(run["status"], "completed");
    // The typed summary reads the file and writes it back the same: no field is lost.
    let typed = vfmoor::drive::summary::RunSummary::read(&out.join("summary.json")).unwrap();
    assert_eq!(typed.run.steps, 500);
    assert_eq!(serde_json::to_value(&typed).unwrap(), s);
    assert!(run["backend"].as_str().unwrap().starts_with("cpu"));
    assert_eq!(run["version"], env!("CARGO_PKG_VERSION"));
    // 20 segments on line 1: 21 + 31 + 31 nodes.
    assert_eq!(run["nodes"].as_u64(), Some(83));
}

#[test]
fn bad_input_exits_non_zero_with_one_message() {
    let (ok, _, err) = vfmoor(&["check", "cases/oc3_mooring.toml", "--set", "lines.0.segments=0"]);
    assert!(!ok);
    assert!(
        err.starts_with("error: cases/oc3_mooring.toml (as `--set lines.0.segments=0` makes it): `lines[0].segments`"),
        "{err}"
    );
    assert!(err.contains("fix:"));
    let (ok, _, err) = vfmoor(&["statics", "cases/oc3_statics.toml", "--offset=1,2"]);
    assert!(!ok && err.contains("six values"), "{err}");
    let (ok, _, err) = vfmoor(&["run", "cases/no_such_case.toml", "--out", "/tmp/x"]);
    assert!(!ok && err.contains("no_such_case.toml"), "{err}");
}

#[test]
fn non_finite_run_names_line_node_and_time_and_keeps_the_output() {
    // A 10 ms mooring step, above the 6.06 ms seabed-contact limit, forced with
    // stability_check = "warn": the explicit scheme goes unstable and the run stops.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let (ok, _, err) = succeeded(run_oc3(
        &out,
        &[
            "--set",
            "simulation.mooring_dt=0.01",
            "--set",
            "simulation.stability_check=warn",
            "--set",
            "simulation.duration=30",
            "--quiet",
        ],
    ));
    assert!(!ok);
    println!("{err}");
    assert!(
        err.contains("non-finite") && err.contains("line 1, node") && err.contains("t = "),
        "{err}"
    );
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let n_cols = csv.lines().next().unwrap().split(',').count();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(!rows.is_empty());
    for r in &rows {
        assert_eq!(r.split(',').count(), n_cols, "every written row is whole");
    }
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["run"]["status"], "failed");
    assert!(s["run"]["error"].as_str().unwrap().contains("node"));
}

#[test]
fn motion_table_reproduces_the_sinusoid() {
    // A table sampled every 0.01 s from the case (b) sinusoid, relative to the case file, gives
    // the same tensions. The table's samples fall on the coupling steps (dt = 0.01 s), where the
    // line backend takes the fairlead positions, so the interpolation error vanishes and what is
    // left is round-off of the tabulated times: measured 0 N; tolerance 1e-3 N (round-off of a
    // 1 MN tension is 1e-9 N per operation; the requirement was 0.1 % of the static tension, 911 N).
    let dir = tempfile::tempdir().unwrap();
    let mut table = String::from("time,surge,sway,heave,roll,pitch,yaw\n");
    for i in 0..=2000 {
        let t = i as f64 * 0.01;
        table += &format!(
            "{t},{},0,0,0,0,0\n",
            5.0 * (2.0 * std::f64::consts::PI * t / 10.0).sin()
        );
    }
    std::fs::write(dir.path().join("motion.csv"), table).unwrap();
    let text = std::fs::read_to_string(root().join("cases/oc3_mooring.toml"))
        .unwrap()
        .replace(
            "kind = \"sinusoid\"\nsurge = { amplitude = 5.0, period = 10.0, phase = 0.0 }",
            "kind = \"table\"\nfile = \"motion.csv\"",
        );
    let case_path = dir.path().join("table.toml");
    std::fs::write(&case_path, text).unwrap();
    let sets = ["simulation.duration=20".to_string()];
    let a = vfmoor::case::Case::load(&case_path, &sets).unwrap();
    let b = case("oc3_mooring.toml", &["simulation.duration=20"]);
    let opts = |d: &str| vfmoor::drive::RunOptions {
        backend: Some(vfmoor::backend::BackendChoice::Cpu),
        ..vfmoor::drive::RunOptions::new(dir.path().join(d), 0.0)
    };
    let ra = vfmoor::drive::run(&a, &opts("a")).unwrap();
    let rb = vfmoor::drive::run(&b, &opts("b")).unwrap();
    let ta = std::fs::read_to_string(ra.timeseries).unwrap();
    let tb = std::fs::read_to_string(rb.timeseries).unwrap();
    let mut worst: f64 = 0.0;
    for (la, lb) in ta.lines().skip(1).zip(tb.lines().skip(1)) {
        let fa: f64 = la.split(',').nth(1).unwrap().parse().unwrap();
        let fb: f64 = lb.split(',').nth(1).unwrap().parse().unwrap();
        worst = worst.max((fa - fb).abs());
    }
    println!("table vs sinusoid: largest FairTen1 difference {worst:.3e} N");
    assert!(worst < 1e-3, "{worst} N");
}

#[test]
fn plot_writes_a_png_and_names_a_missing_channel() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("r");
    let (ok, _, err) = succeeded(run_oc3(&run, &["--set", "simulation.duration=5", "--quiet"]));
    assert!(ok, "{err}");
    let png = dir.path().join("f.png");
    let (ok, _, err) = vfmoor(&[
        "plot",
        &format!("{}=case b", run.display()),
        "--channels",
        "FairTen1,PtfmSurge",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 10_000, "a drawn plot, not an empty image");
    let (ok, _, err) = vfmoor(&[
        "plot",
        run.to_str().unwrap(),
        "--channels",
        "NoSuch",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("NoSuch") && err.contains("FairTen1"), "{err}");
}

#[test]
fn ensemble_and_merge_refuse_what_they_cannot_use() {
    // A prescribed-motion case without a random sea has no sea to draw; a folder without
    // plan.json is no shard;
    // zero realizations run nothing. Each names the file or option and a fix, and exits 1.
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("e");
    let out = out.to_str().unwrap();
    for (args, key) in [
        (
            vec![
                "ensemble",
                "cases/oc3_mooring.toml",
                "--realizations",
                "2",
                "--out",
                out,
            ],
            "`waves`: is missing or not random",
        ),
        (
            vec!["ensemble", "cases/oc3_lc3.toml", "--realizations", "0", "--out", out],
            "`--realizations`: = 0",
        ),
        (vec!["merge", "cases", "--out", out], "`plan.json`: is missing"),
    ] {
        let (ok, _, err) = vfmoor(&args);
        assert!(!ok, "{args:?}");
        assert!(err.contains(key) && err.contains("fix:"), "{args:?}: {err}");
    }
}

#[test]
fn unconverged_statics_are_said_for_coupled_runs_and_ensembles_too() {
    // A pseudo-time limit of 0.5 s stops dynamic relaxation early: every command that starts from
    // the static state says which line and how far it got.
    let dir = tempfile::tempdir().unwrap();
    let short = [
        "--set",
        "statics.max_time=0.5",
        "--set",
        "simulation.duration=1",
        "--quiet",
    ];
    for cmd in [
        vec!["run", "cases/oc3_lc1.toml", "--backend", "cpu", "--out"],
        vec![
            "ensemble",
            "cases/oc3_lc3.toml",
            "--realizations",
            "1",
            "--backend",
            "cpu",
            "--set",
            "ensemble.stats_from=0",
            "--out",
        ],
    ] {
        let out = dir.path().join(cmd[0]);
        let mut args = cmd.clone();
        args.push(out.to_str().unwrap());
        args.extend(short);
        let (ok, _, err) = vfmoor(&args);
        println!("{err}");
        assert!(ok, "{err}");
        assert!(
            err.contains("warning: line 1: the statics did not converge: dynamic relaxation stopped")
                && err.contains("raise `statics.max_time`"),
            "{}: {err}",
            cmd[0]
        );
    }
}

#[test]
fn networks_show_their_points_in_check_statics_and_run() {
    // The clump case: `check` lists the points, which line ends meet there and the free point's
    // stable step; `statics --json` lists every point with its position and its lines' net force
    // (the clump's balances its own wet weight, (10000 - 1.27 x 1025) x 9.80665 = 85,300.7 N up,
    // to the relaxation's residual: measured 0.07 N; tolerance 0.25 N); `run` writes its
    // channels; an unconverged network names what still moves.
    let (ok, out, err) = vfmoor(&["check", "cases/clump.toml"]);
    assert!(ok, "{err}");
    println!("{out}");
    assert!(
        out.contains("point \"clump\" (free)") && out.contains("line 1 end B, line 2 end A"),
        "{out}"
    );
    assert!(out.contains("stable step") && out.contains("from point \"anchor\" (fixed) to point \"clump\" (free)"));
    let (ok, out, err) = vfmoor(&["statics", "cases/clump.toml", "--json"]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let clump = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "clump")
        .unwrap();
    assert_eq!(clump["kind"], "free");
    let fz = clump["force"][2].as_f64().unwrap();
    let wet = (10000.0 - 1.27 * 1025.0) * 9.80665;
    println!("clump: lines' net force {fz:.2} N up, its wet weight {wet:.2} N");
    assert!((fz - wet).abs() < 0.25);
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("r");
    let (ok, _, err) = vfmoor(&[
        "run",
        "cases/clump.toml",
        "--backend",
        "cpu",
        "--quiet",
        "--set",
        "simulation.duration=1",
        "--out",
        o.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let csv = std::fs::read_to_string(o.join("timeseries.csv")).unwrap();
    let head = csv.lines().next().unwrap();
    for c in [
        "FairTen2",
        "AnchTen1",
        "PointclumpPz",
        "PointclumpFz",
        "PointfairleadFx",
    ] {
        assert!(head.split(',').any(|h| h == c), "{c} not in {head}");
    }
    let (ok, out, _) = vfmoor(&["statics", "cases/clump.toml", "--set", "statics.max_time=0.5"]);
    assert!(ok);
    assert!(
        out.contains("NOT CONVERGED") && out.contains("was still moving fastest"),
        "{out}"
    );
}
