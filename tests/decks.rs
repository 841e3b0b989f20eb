//! MoorDyn input decks read as cases: the OC3 deck against `cases/oc3_mooring.toml` (statics and
//! the case (b) series, identical), `vfmoor convert` and its TOML, the v1 and v2 forms of one
//! mooring, real decks written by others (tests/data/decks/README.md names their sources), the
//! messages of bad decks, and mutated decks and cases that must give an error, never a panic.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use vfmoor::backend::BackendChoice;
use vfmoor::case::Case;
use vfmoor::drive::{run, RunOptions};
use vfmoor::motion::Pose;
use vfmoor::statics::Statics;

/// The OC3 deck (tests/data/moordyn_oc3_N30.dat: Jonkman 2010, NREL/TP-500-47535, Table 5-1).
fn oc3_deck() -> PathBuf {
    data("moordyn_oc3_N30.dat")
}

fn deck(name: &str) -> PathBuf {
    data(&format!("decks/{name}"))
}

fn strings(sets: &[&str]) -> Vec<String> {
    sets.iter().map(|s| s.to_string()).collect()
}

/// Case (b) of cases/oc3_mooring.toml, as `--set`s on a deck, shortened to 20 s for CI.
const CASE_B: [&str; 4] = [
    "motion.kind=sinusoid",
    "motion.surge.amplitude=5",
    "motion.surge.period=10",
    "simulation.duration=20",
];

fn load(path: &Path, sets: &[&str]) -> Case {
    let c = Case::load(path, &strings(sets)).unwrap_or_else(|e| panic!("{e}"));
    for n in &c.notes {
        println!("note: {n}");
    }
    c
}

fn statics(c: &Case) -> Statics {
    let pose = Pose::from_dofs_deg(c.motion.dofs_at(0.0));
    vfmoor::statics::solve(&c.system, &pose, &c.water, &c.statics).unwrap()
}

/// The largest relative difference of two runs, value by value (relative to max(|b|, 1)).
fn largest_difference(a: &(Vec<String>, Vec<Vec<f64>>), b: &(Vec<String>, Vec<Vec<f64>>)) -> f64 {
    assert_eq!(a.0, b.0, "the same channels");
    assert_eq!(a.1.len(), b.1.len(), "the same rows");
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.1.iter().zip(&b.1) {
        for (x, y) in ra.iter().zip(rb) {
            worst = worst.max((x - y).abs() / y.abs().max(1.0));
        }
    }
    worst
}

#[test]
fn the_oc3_deck_is_the_oc3_case() {
    // The deck holds the numbers of cases/oc3_mooring.toml (both written from NREL/TP-500-47535
    // Table 5-1 with MoorDyn's settings), so the two give the same case: the statics and the
    // case (b) series must agree to the last bit. 1e-12 relative is the bound asked of the
    // reader; identity (0) is what a faithful translation gives.
    let d = load(&oc3_deck(), &CASE_B);
    let t = case("oc3_mooring.toml", &["simulation.duration=20"]);
    let (sd, st) = (statics(&d), statics(&t));
    for (l, (a, b)) in sd.lines.iter().zip(&st.lines).enumerate() {
        let e = rel(a.fairlead_tension, b.fairlead_tension).max(rel(a.anchor_tension, b.anchor_tension));
        println!(
            "line {}: fairlead tension {:.3} kN, relative difference {e:e}",
            l + 1,
            a.fairlead_tension / 1e3
        );
        assert!(e <= 1e-12, "line {}: {e}", l + 1);
    }
    let worst = largest_difference(&cpu_series(&d), &cpu_series(&t));
    println!("case (b), 20 s: largest relative difference deck - TOML {worst:e}");
    assert!(worst <= 1e-12, "{worst}");
}

#[test]
fn convert_writes_a_toml_case_that_gives_the_deck_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("oc3.toml");
    let res = Command::new(env!("CARGO_BIN_EXE_vfmoor"))
        .args(["convert", oc3_deck().to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(res.status.success(), "{}", String::from_utf8_lossy(&res.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    println!("{text}");
    // The comments with their wrapping undone.
    let flat = text
        .split_whitespace()
        .filter(|w| *w != "#")
        .collect::<Vec<_>>()
        .join(" ");
    // Each value names its deck line and entry; the header lists what was not carried over.
    for want in [
        "diameter = 0.09 line 10: type main, Diam",
        "line 14: point 1 (Fixed) X Y Z",
        "length = 902.2 line 23: line 1, UnstrLen",
        "depth = 320.0 line 32: WtrDpth",
        "line 28: `dtM` = 0.001",
        "name = \"FairTen1\", of = \"FairTen1\"",
        "line 41: OUTPUTS",
    ] {
        assert!(flat.contains(want), "no `{want}` in the converted case");
    }
    // The TOML case loads and runs as the deck does (same --set), value by value.
    let (c, d) = (load(&out, &CASE_B), load(&oc3_deck(), &CASE_B));
    assert!(c.notes.is_empty(), "a TOML case has no deck notes: {:?}", c.notes);
    let worst = largest_difference(&cpu_series(&c), &cpu_series(&d));
    println!("converted TOML - deck: largest relative difference {worst:e}");
    assert!(worst <= 1e-12, "{worst}");
}

#[test]
fn v1_and_v2_decks_of_one_mooring_read_alike() {
    // OpenFAST wrote the OC3-Hywind mooring in both formats (its 2016 regression test in v1 with
    // FAST v8 count lines, r-test in v2): v1's Can Cat Cdn Cdt and v2's EI Cd Ca CdAx CaAx are
    // the same coefficients in other places, so the cases must be equal.
    let v1 = load(&deck("openfast_oc3hywind_v1.dat"), &[]);
    let v2 = load(&deck("rtest_oc3hywind_v2.dat"), &[]);
    let (a, b) = (
        serde_json::to_value(&v1.spec).unwrap(),
        serde_json::to_value(&v2.spec).unwrap(),
    );
    assert_eq!(a, b);
    assert!(v1.notes[0].contains("MoorDyn v1 deck") && v2.notes[0].contains("MoorDyn v2 deck"));
    // Both leave out the depth: it is the anchors', 320 m (Jonkman 2010, Table 5-1).
    assert_eq!(v1.system.env.depth, 320.0);
}

/// Decks with only fixed and coupled points: each loads, settles and stays at rest.
#[test]
fn real_decks_load_settle_and_hold_their_static_state() {
    // Two facts per deck, each line checked. With the platform held still the static state is an
    // equilibrium of the dynamics: over a 2 s run each fairlead tension stays at its static value
    // (what it moves is the relaxation's residual, node speeds below 1e-5 m/s). And the relaxed
    // static tension agrees with the analytic elastic catenary of the same line (the lumped-mass
    // discretisation's difference, largest for coarse lines on the seabed). The numbers are the
    // measured worst line of each deck; the tolerances are 3x them.
    let decks: [(&str, f64, f64); 9] = [
        ("openfast_oc3hywind_v1.dat", 7.071e-5, 1.315e-3),
        ("openfast_tlp_v1.dat", 6.592e-9, 1.434e-12),
        ("rtest_oc3hywind_v2.dat", 7.071e-5, 1.315e-3),
        ("rtest_oc4semi_v2.dat", 6.952e-5, 1.463e-3),
        ("rtest_itibarge_v2.dat", 3.842e-5, 4.937e-3),
        ("iea15_umainesemi.dat", 1.801e-5, 6.509e-4),
        ("moordyn_lines.txt", 7.071e-5, 1.315e-3),
        ("moordyn_wd0050_chain.txt", 3.649e-5, 3.178e-3),
        ("moorpy_case1.dat", 7.488e-6, 3.259e-5),
    ];
    for (name, drift_measured, catenary_measured) in decks {
        println!("--- {name}");
        let c = load(&deck(name), &["simulation.duration=2"]);
        let st = statics(&c);
        let (h, rows) = cpu_series(&c);
        assert_eq!(rows.len(), 21, "{name}: rows every 0.1 s over 2 s");
        for (l, s) in st.lines.iter().enumerate() {
            assert!(s.converged, "{name} line {}: static solve unsettled", l + 1);
            let col = h.iter().position(|x| *x == format!("FairTen{}", l + 1)).unwrap();
            let drift = rows.iter().map(|r| rel(r[col], s.fairlead_tension)).fold(0.0, f64::max);
            let cat = rel(s.fairlead_tension, s.catenary_fairlead_tension.expect("a catenary"));
            println!(
                "  line {}: {:.2} kN static, drift {drift:.3e} (tolerance {:.2e}), catenary difference {cat:.3e} \
                 (tolerance {:.2e})",
                l + 1,
                s.fairlead_tension / 1e3,
                3.0 * drift_measured,
                3.0 * catenary_measured
            );
            assert!(drift < 3.0 * drift_measured, "{name} line {}: drift {drift}", l + 1);
            assert!(
                cat < 3.0 * catenary_measured,
                "{name} line {}: {cat} from the catenary",
                l + 1
            );
        }
    }
}

fn refusal(name: &str) -> String {
    match Case::load(&deck(name), &[]) {
        Ok(_) => panic!("{name} was accepted"),
        Err(e) => {
            let m = e.to_string();
            println!("{name}: {m}");
            m
        }
    }
}

#[test]
fn a_deck_with_a_free_point_runs_as_a_network_and_bodies_are_refused() {
    // OpenFAST's md_case2: a chain from an anchor to a free (massless) connection point, then a
    // rope to a fixed point at the surface. It loads as a network: every deck point a
    // [[points]] entry named by its ID, the lines from/to them; the free point settles where its
    // two lines balance (a massless point: the lines' net force on it vanishes to the
    // relaxation's residual, measured 3.4 N of the 1.3 MN tensions; tolerance 10 N) and the run
    // goes. The tripod's free points come with bending stiffness (EI), refused at its line;
    // MoorPy's sample has a body, refused at its BODIES section.
    let case = Case::load(&deck("rtest_md_case2.dat"), &[]).unwrap();
    let sys = &case.system;
    assert_eq!(sys.points.len(), 3);
    assert_eq!(sys.free.len(), 1);
    let st = vfmoor::drive::initial_statics(&case).unwrap();
    let free = st.points.iter().find(|p| p.name == "2").unwrap();
    let f = free.force;
    let net = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    println!(
        "md_case2: point 2 at {:.3?} m, its lines' net force {net:.2} N; FairTen2 {:.1} kN",
        free.position,
        st.lines[1].fairlead_tension / 1e3
    );
    assert!(net < 10.0, "{net}");
    let dir = tempfile::tempdir().unwrap();
    let opts = RunOptions {
        backend: Some(BackendChoice::Cpu),
        ..RunOptions::new(dir.path(), 0.0)
    };
    let rep = run(
        &Case::load(&deck("rtest_md_case2.dat"), &["simulation.duration=2".to_string()]).unwrap(),
        &opts,
    )
    .unwrap();
    let (head, _) = read_csv(&rep.timeseries);
    assert!(head.iter().any(|h| h == "Point2Px"), "{head:?}");
    let m = refusal("moordyn_tripod.txt");
    assert!(m.contains("line 8:") && m.contains("EI") && m.contains("fix:"), "{m}");
    let m = refusal("moorpy_sample.txt");
    assert!(
        m.contains("line 13:") && m.contains("BODIES") && m.contains("fix:"),
        "{m}"
    );
}

/// The OC3 deck with `from` replaced by `to` (once); the error it gives.
fn bad(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(oc3_deck()).unwrap();
    assert!(text.contains(from), "{from}");
    let text = text.replacen(from, to, 1);
    match Case::from_str(&text, Path::new("decks/bad.dat"), &[]) {
        Ok(_) => panic!("accepted a bad deck ({from} -> {to})"),
        Err(e) => {
            let m = e.to_string();
            println!("{m}\n");
            assert!(m.contains("decks/bad.dat") && m.contains("fix:"), "{m}");
            m
        }
    }
}

#[test]
fn a_missing_section_is_named_with_where_the_others_are() {
    let text = std::fs::read_to_string(oc3_deck()).unwrap();
    let start = text.find("---------------------- LINES").unwrap();
    let end = text.find("---------------------- OPTIONS").unwrap();
    let cut = format!("{}{}", &text[..start], &text[end..]);
    let m = Case::from_str(&cut, Path::new("decks/bad.dat"), &[])
        .unwrap_err()
        .to_string();
    println!("{m}");
    assert!(
        m.contains("decks/bad.dat") && m.contains("LINES section") && m.contains("missing"),
        "{m}"
    );
    assert!(m.contains("POINTS (line 11)") && m.contains("fix:"), "{m}");
}

#[test]
fn a_line_naming_an_unknown_point_or_type() {
    let m = bad("1  main  1  4  902.2", "1  main  1  9  902.2");
    assert!(m.contains("line 23: AttachB") && m.contains("no point 9"), "{m}");
    let m = bad("2  main  2  5", "2  chain  2  5");
    assert!(
        m.contains("line 24: LineType") && m.contains("`chain`") && m.contains("main"),
        "{m}"
    );
}

#[test]
fn a_row_with_too_few_columns() {
    let m = bad(
        "5  Coupled  -2.600000  4.503332  -70.000  0  0  0  0",
        "5  Coupled  -2.600000",
    );
    assert!(
        m.contains("line 18: point") && m.contains("has 3 column(s) where 9 are needed"),
        "{m}"
    );
}

#[test]
fn a_number_that_does_not_parse() {
    let m = bad("3  main  3  6  902.2", "3  main  3  6  9o2.2");
    assert!(
        m.contains("line 25: UnstrLen") && m.contains("`9o2.2`") && m.contains("not a number"),
        "{m}"
    );
    let m = bad("0.09  77.7066", "0.09  nan");
    assert!(
        m.contains("line 10: MassDen") && m.contains("not a finite number"),
        "{m}"
    );
}

#[test]
fn an_unknown_option() {
    let m = bad("0.001  dtM", "0.001  dtMM");
    assert!(m.contains("line 28: dtMM") && m.contains("not a MoorDyn option"), "{m}");
}

#[test]
fn a_validation_error_names_the_deck_line_of_its_value() {
    // The case's own checks run on the deck's values; their messages add the deck entry.
    let m = bad("1  main  1  4  902.2", "1  main  1  4  90.2");
    assert!(
        m.contains("lines[0].length") && m.contains("line 23: line 1, UnstrLen"),
        "{m}"
    );
}

#[test]
fn the_command_line_takes_a_deck_as_a_case() {
    let out = Command::new(env!("CARGO_BIN_EXE_vfmoor"))
        .args(["check", "tests/data/moordyn_oc3_N30.dat"])
        .current_dir(root())
        .output()
        .unwrap();
    let (o, e) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    println!("{o}\n{e}");
    assert!(out.status.success(), "{e}");
    assert!(
        e.contains("note: tests/data/moordyn_oc3_N30.dat: read as a MoorDyn v2 deck"),
        "{e}"
    );
    assert!(o.contains("93 nodes"), "{o}");
}

/// One mutation of `text`: a line deleted, duplicated or swapped, a token replaced by garbage,
/// the text truncated, or a stray section header put in.
fn mutate(text: &str, rng: &mut Rng) -> String {
    const GARBAGE: [&str; 20] = [
        "0", "-1", "1e308", "-1e308", "nan", "inf", "1e-300", "0.5", "-3.7", "7", "x", "\"", "[", "=", "---", "Free",
        "Body1", "R1A", "1,2", "END",
    ];
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    if n == 0 {
        return String::new();
    }
    let pick = |rng: &mut Rng, k: usize| (rng.next_u64() % k.max(1) as u64) as usize;
    let i = pick(rng, n);
    match pick(rng, 6) {
        0 => {
            lines.remove(i);
        }
        1 => lines.insert(i, lines[i].clone()),
        2 => lines.swap(i, pick(rng, n)),
        3 | 4 => {
            let mut toks: Vec<String> = lines[i].split_whitespace().map(str::to_string).collect();
            if !toks.is_empty() {
                let k = pick(rng, toks.len());
                toks[k] = GARBAGE[pick(rng, GARBAGE.len())].to_string();
                lines[i] = toks.join(" ");
            }
        }
        _ => {
            let s = lines.join("\n");
            let mut cut = pick(rng, s.len().max(1));
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            return s[..cut].to_string();
        }
    }
    if pick(rng, 10) == 0 {
        lines.insert(pick(rng, lines.len()), "------- RODS -------".into());
    }
    lines.join("\n")
}

#[test]
fn mutated_decks_and_cases_give_an_error_never_a_panic() {
    let inputs = [
        oc3_deck(),
        deck("openfast_oc3hywind_v1.dat"),
        deck("rtest_oc4semi_v2.dat"),
        root().join("cases/oc3_mooring.toml"),
    ];
    let mut rng = Rng(20240611);
    let (mut ok, mut err) = (0, 0);
    for path in &inputs {
        let text = std::fs::read_to_string(path).unwrap();
        for _ in 0..1500 {
            // One to three mutations at a time.
            let mut m = text.clone();
            for _ in 0..1 + rng.next_u64() % 3 {
                m = mutate(&m, &mut rng);
            }
            let got = std::panic::catch_unwind(|| Case::from_str(&m, path, &[]).map(|_| ()));
            match got {
                Ok(Ok(())) => ok += 1,
                Ok(Err(e)) => {
                    assert!(e.to_string().contains("fix:"), "an error without a fix: {e}");
                    err += 1;
                }
                Err(_) => panic!("panicked on this input:\n{m}"),
            }
        }
    }
    println!("{ok} mutated inputs loaded, {err} refused with a message, none panicked");
    assert!(ok > 0 && err > 0, "the mutations reach both outcomes");
}
