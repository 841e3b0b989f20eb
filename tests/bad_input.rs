//! Every error a user can cause names the file, the key and a fix.

mod common;
use common::*;
use std::path::Path;
use vfmoor::case::Case;

fn oc3_text() -> String {
    std::fs::read_to_string(root().join("cases/oc3_mooring.toml")).unwrap()
}

/// Loads `text` (as file `bad.toml`) with overrides and returns the error message.
fn error(text: &str, sets: &[&str]) -> String {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match Case::from_str(text, Path::new("cases/bad.toml"), &sets) {
        Ok(_) => panic!("accepted a bad case (sets {sets:?})"),
        Err(e) => e.to_string(),
    }
}

fn assert_names(msg: &str, file: &str, key: &str, hint: &str) {
    println!("{msg}\n");
    assert!(msg.contains(file), "message does not name the file {file}: {msg}");
    assert!(msg.contains(key), "message does not name the key {key}: {msg}");
    assert!(msg.contains("fix:"), "message gives no fix: {msg}");
    assert!(
        msg.to_lowercase().contains(&hint.to_lowercase()),
        "message lacks `{hint}`: {msg}"
    );
}

#[test]
fn missing_key() {
    let text = oc3_text().replacen("length = 902.2\n", "", 1);
    assert_names(&error(&text, &[]), "cases/bad.toml", "lines[0].length", "is missing");
}

#[test]
fn unknown_key() {
    let text = oc3_text().replace("duration = 200.0", "durration = 200.0");
    assert_names(
        &error(&text, &[]),
        "cases/bad.toml",
        "simulation.durration",
        "unknown field",
    );
}

#[test]
fn wrong_type() {
    let text = oc3_text().replace("duration = 200.0", "duration = \"long\"");
    assert_names(
        &error(&text, &[]),
        "cases/bad.toml",
        "simulation.duration",
        "expected f64",
    );
}

#[test]
fn syntax_error_gives_the_line() {
    let text = oc3_text().replace("duration = 200.0", "duration = = 200.0");
    assert_names(&error(&text, &[]), "cases/bad.toml", "line 7", "syntax");
}

#[test]
fn non_positive_length() {
    assert_names(
        &error(&oc3_text(), &["lines.1.length=-5"]),
        "cases/bad.toml",
        "lines[1].length",
        "must be positive",
    );
}

#[test]
fn non_positive_ea() {
    assert_names(
        &error(&oc3_text(), &["line_types.0.ea=0"]),
        "cases/bad.toml",
        "line_types[0].ea",
        "must be positive",
    );
}

#[test]
fn non_positive_diameter() {
    assert_names(
        &error(&oc3_text(), &["line_types.0.diameter=-0.09"]),
        "cases/bad.toml",
        "line_types[0].diameter",
        "must be positive",
    );
}

#[test]
fn non_positive_mass() {
    assert_names(
        &error(&oc3_text(), &["line_types.0.mass_per_length=0"]),
        "cases/bad.toml",
        "line_types[0].mass_per_length",
        "must be positive",
    );
}

#[test]
fn anchor_below_seabed() {
    assert_names(
        &error(&oc3_text(), &["lines.2.anchor=[-426.935, -739.473112, -330.0]"]),
        "cases/bad.toml",
        "lines[2].anchor",
        "below the seabed",
    );
}

#[test]
fn fewer_than_one_segment() {
    assert_names(
        &error(&oc3_text(), &["lines.0.segments=0"]),
        "cases/bad.toml",
        "lines[0].segments",
        "at least 1",
    );
}

#[test]
fn line_too_short_to_reach_its_fairlead() {
    // Anchor-fairlead distance 884.8 m; 800 m stretched by 10 % reaches 880 m.
    assert_names(
        &error(&oc3_text(), &["lines.0.length=800"]),
        "cases/bad.toml",
        "lines[0].length",
        "cannot reach",
    );
}

#[test]
fn unknown_line_type() {
    assert_names(
        &error(&oc3_text(), &["lines.0.type=\"chain\""]),
        "cases/bad.toml",
        "lines[0].type",
        "\"main\"",
    );
}

#[test]
fn time_step_above_the_stable_limit() {
    // The OC3 limit is 6.06 ms (seabed contact); 10 ms is refused, with the term that sets it.
    let msg = error(&oc3_text(), &["simulation.mooring_dt=0.01"]);
    assert_names(&msg, "cases/bad.toml", "simulation.mooring_dt", "seabed contact");
    assert!(msg.contains("stable limit") && msg.contains("auto"), "{msg}");
}

#[test]
fn mooring_step_must_divide_the_coupling_step() {
    assert_names(
        &error(&oc3_text(), &["simulation.mooring_dt=0.003"]),
        "cases/bad.toml",
        "simulation.mooring_dt",
        "does not divide",
    );
}

#[test]
fn motion_table_with_non_increasing_time() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("motion.csv"), "time,surge\n0.0,0.0\n1.0,0.5\n1.0,1.0\n").unwrap();
    let case = dir.path().join("case.toml");
    let text = oc3_text().replace(
        "kind = \"sinusoid\"\nsurge = { amplitude = 5.0, period = 10.0, phase = 0.0 }",
        "kind = \"table\"\nfile = \"motion.csv\"",
    );
    std::fs::write(&case, text).unwrap();
    let msg = Case::load(&case, &[]).unwrap_err().to_string();
    assert_names(&msg, "motion.csv", "line 4", "does not increase");
}

#[test]
fn bad_override() {
    assert_names(
        &error(&oc3_text(), &["lines.9.length=3"]),
        "--set",
        "lines.9.length",
        "past the end",
    );
}

fn lc3_text() -> String {
    std::fs::read_to_string(root().join("cases/oc3_lc3.toml")).unwrap()
}

#[test]
fn jonswap_peak_enhancement_must_be_positive() {
    // gamma <= 0 made a NaN sea, then "lower simulation.dt".
    for g in ["0", "-1.5"] {
        let msg = error(&lc3_text(), &[&format!("waves.gamma={g}")]);
        assert_names(&msg, "cases/bad.toml", "waves.gamma", "peak enhancement");
    }
}

#[test]
fn negative_wave_ramp_and_air_density() {
    let msg = error(&lc3_text(), &["waves.ramp=-5"]);
    assert_names(&msg, "cases/bad.toml", "waves.ramp", "ramp time");
    let gyro = std::fs::read_to_string(root().join("cases/oc3_gyro_idling.toml")).unwrap();
    let msg = error(&gyro, &["rotor.rho_air=-1.225"]);
    assert_names(&msg, "cases/bad.toml", "rotor.rho_air", "air density");
}

#[test]
fn anchor_above_the_water_names_the_flipped_sign() {
    // z = +320 with the seabed at -320: a sign mistake, said as such.
    let msg = error(&oc3_text(), &["lines.0.anchor=[853.87, 0.0, 320.0]"]);
    assert_names(&msg, "cases/bad.toml", "lines[0].anchor", "above the water surface");
    assert!(msg.contains("z = -320") && msg.contains("sign looks flipped"), "{msg}");
}

#[test]
fn unit_mistakes_are_refused_with_the_mistake_named() {
    // A diameter of 90 (millimetres typed as metres: wet weight -6.4e7 N/m, then "raise
    // statics.max_time"), a mass per length in g/m, EA in kN.
    let msg = error(&oc3_text(), &["line_types.0.diameter=90"]);
    assert_names(&msg, "cases/bad.toml", "line_types[0].diameter", "90 mm is 0.09 m");
    let msg = error(&oc3_text(), &["line_types.0.mass_per_length=77706.6"]);
    assert_names(&msg, "cases/bad.toml", "line_types[0].mass_per_length", "g/m");
    let msg = error(&oc3_text(), &["line_types.0.ea=384243"]);
    assert_names(&msg, "cases/bad.toml", "line_types[0].ea", "kN");
    // The case can say it means it: a 2.5 m float line of the same mass is accepted as written.
    let sets = [
        "line_types.0.diameter=2.5",
        "line_types.0.mass_per_length=4000",
        "line_types.0.plausibility_check=false",
    ];
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let c = Case::from_str(&oc3_text(), Path::new("cases/ok.toml"), &sets).unwrap();
    assert_eq!(c.system.lines[0].diameter, 2.5);
}

#[test]
fn a_platform_without_inertia_is_an_error_not_a_platform_held_still() {
    // One point mass at the reference point, no inertia, no Morison strips and no linear damping:
    // the rotational equations have no mass, M_s + h C_s / 2 is singular, and the run says so (it
    // used to keep the platform where it was).
    let mut t = drop_tables(&lc3_text(), &["[[bodies]]", "[[platform.morison]]", "[rotor]"]);
    t.push_str("\n[[bodies]]\nname = \"point\"\nmass = 8066048.0\ncm = [0.0, 0.0, 0.0]\ninertia = [0.0, 0.0, 0.0]\n");
    let dir = tempfile::tempdir().unwrap();
    let sets = [
        "simulation.duration=10".to_string(),
        "platform.linear_damping=[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]".to_string(),
        // With its mass at the SWL the spar's buoyancy-only C44 leaves it no roll restoring.
        "platform.allow_unstable=true".to_string(),
    ];
    let case = match Case::from_str(&t, Path::new("point.toml"), &sets) {
        Ok(c) => c,
        Err(e) => panic!("{e}"),
    };
    let mut o = vfmoor::drive::RunOptions::new(dir.path(), 0.0);
    o.backend = Some(vfmoor::backend::BackendChoice::Cpu);
    let msg = vfmoor::drive::run(&case, &o).unwrap_err().to_string();
    println!("{msg}");
    assert!(
        msg.contains("could not be solved") && msg.contains("singular") && msg.contains("fix:"),
        "{msg}"
    );
}

/// `text` without the tables (their header line and keys) whose header is one of `headers`.
fn drop_tables(text: &str, headers: &[&str]) -> String {
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        if line.starts_with('[') {
            skipping = headers.contains(&line.split('#').next().unwrap_or("").trim());
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

#[test]
fn unknown_static_friction_state() {
    assert_names(
        &error(&oc3_text(), &["statics.friction=sideways"]),
        "cases/bad.toml",
        "statics.friction",
        "as-laid",
    );
}

#[test]
fn a_radiation_kernel_too_long_for_memory_is_refused() {
    // One hour of memory at a 2.5 ms coupling step would be 1.46 million 6x6 samples (420 MB,
    // and 70 MB of history per realization): refused, naming the key and what to give instead.
    let text = std::fs::read_to_string(root().join("cases/iea15_volturnus.toml")).unwrap();
    let msg = error(
        &text,
        &[
            "platform.potential.radiation=\"convolution\"",
            "platform.potential.radiation_tmax=3600",
            "simulation.dt=0.0025",
        ],
    );
    assert_names(
        &msg,
        "cases/bad.toml",
        "platform.potential.radiation_tmax",
        "state-space",
    );
}
