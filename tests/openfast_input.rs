//! Bad OpenFAST models: a missing file names the input that names it (its file, line and key)
//! and a fix; mutated files (lines deleted, doubled or swapped, values replaced by text, files
//! cut short) give an error with a fix, never a panic. The model is the VolturnUS-S of
//! cases/data/iea15_umainesemi/ and its OpenFAST 4 layout (tests/data/iea15_openfast4/), copied
//! into a scratch folder in the repository's layout (the WAMIT files linked, not copied).

mod common;

use common::{root, Rng};
use std::path::{Path, PathBuf};
use vfmoor::case::Case;

const V2: &str = "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi.fst";
const V4: &str = "tests/data/iea15_openfast4/IEA-15-240-RWT-UMaineSemi.fst";

/// The text files of the model (relative to the repository) and the driver file reading each.
const FILES: [(&str, &str); 9] = [
    (V2, V2),
    (
        "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat",
        V2,
    ),
    (
        "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_ElastoDyn_tower.dat",
        V2,
    ),
    ("cases/data/IEA-15-240-RWT/IEA-15-240-RWT_ElastoDyn_blade.dat", V2),
    ("cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_HydroDyn.dat", V2),
    ("cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat", V2),
    (V4, V4),
    ("tests/data/iea15_openfast4/IEA-15-240-RWT-UMaineSemi_HydroDyn.dat", V4),
    ("tests/data/iea15_openfast4/IEA-15-240-RWT-UMaineSemi_SeaState.dat", V4),
];

/// A scratch copy of the model's files, the WAMIT folder linked.
fn scratch() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for (f, _) in FILES {
        let to = dir.path().join(f);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(root().join(f), &to).unwrap();
    }
    let hydro = "cases/data/iea15_umainesemi/HydroData";
    std::os::unix::fs::symlink(root().join(hydro), dir.path().join(hydro)).unwrap();
    dir
}

/// The error of loading the driver file `fst` of the scratch folder `dir`.
fn error(dir: &Path, fst: &str) -> String {
    match Case::load(&dir.join(fst), &[]) {
        Ok(_) => panic!("{fst} loaded"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_missing_file_names_the_input_that_names_it() {
    for (gone, fst, key) in [
        (
            "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_HydroDyn.dat",
            V2,
            "`line 40: HydroFile`",
        ),
        (
            "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat",
            V2,
            "`line 33: EDFile`",
        ),
        (
            "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat",
            V2,
            "`line 42: MooringFile`",
        ),
        (
            "cases/data/iea15_umainesemi/IEA-15-240-RWT-UMaineSemi_ElastoDyn_tower.dat",
            V2,
            "`line 108: TwrFile`",
        ),
        (
            "cases/data/IEA-15-240-RWT/IEA-15-240-RWT_ElastoDyn_blade.dat",
            V2,
            "`line 86: BldFile1`",
        ),
        (
            "tests/data/iea15_openfast4/IEA-15-240-RWT-UMaineSemi_SeaState.dat",
            V4,
            "`line 41: SeaStFile`",
        ),
    ] {
        let dir = scratch();
        std::fs::remove_file(dir.path().join(gone)).unwrap();
        let msg = error(dir.path(), fst);
        println!("{msg}\n");
        let name = Path::new(gone).file_name().unwrap().to_str().unwrap();
        assert!(
            msg.contains(key) && msg.contains("cannot read") && msg.contains(name),
            "{msg}"
        );
        assert!(msg.contains("fix: give the path of the file, relative to"), "{msg}");
    }
    // The WAMIT files: the case's key, and the HydroDyn input it came from.
    let dir = scratch();
    std::fs::remove_file(dir.path().join("cases/data/iea15_umainesemi/HydroData")).unwrap();
    let msg = error(dir.path(), V2);
    println!("{msg}\n");
    assert!(
        msg.contains("HydroData/IEA-15-240-RWT-UMaineSemi") && msg.contains("fix:"),
        "{msg}"
    );
}

/// One mutation of `text`: a line deleted, doubled or swapped, a value replaced by text or an
/// extreme number, or the text cut short.
fn mutate(text: &str, rng: &mut Rng) -> String {
    const GARBAGE: [&str; 18] = [
        "0", "-1", "1e308", "-1e308", "nan", "x", "\"", "DEFAULT", "True", "---", "END", "1,2", "2.5", "-0.3",
        "100001", "\"none\"", "1P2", "7",
    ];
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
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
                // The values are the first tokens: hit them more often than the descriptions.
                let k = pick(rng, toks.len().min(3));
                toks[k] = GARBAGE[pick(rng, GARBAGE.len())].to_string();
                lines[i] = toks.join(" ");
            }
        }
        _ => {
            let s = lines.join("\n");
            let mut cut = pick(rng, s.len());
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            return s[..cut].to_string();
        }
    }
    lines.join("\n")
}

#[test]
fn mutated_models_give_an_error_never_a_panic() {
    let dir = scratch();
    let mut rng = Rng(20250611);
    let (mut ok, mut err) = (0, 0);
    let mut refused: Vec<String> = vec![];
    for (file, fst) in FILES {
        let path: PathBuf = dir.path().join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        for _ in 0..100 {
            let mut m = text.clone();
            for _ in 0..1 + rng.next_u64() % 2 {
                m = mutate(&m, &mut rng);
            }
            std::fs::write(&path, &m).unwrap();
            let got = std::panic::catch_unwind(|| Case::load(&dir.path().join(fst), &[]).map(|_| ()));
            match got {
                Ok(Ok(())) => ok += 1,
                Ok(Err(e)) => {
                    let e = e.to_string();
                    assert!(e.contains("fix:"), "an error without a fix: {e}");
                    if refused.len() < 8 && rng.next_u64() % 8 == 0 {
                        refused.push(e);
                    }
                    err += 1;
                }
                Err(_) => panic!("panicked on this {file}:\n{m}"),
            }
        }
        std::fs::write(&path, &text).unwrap();
    }
    println!("{ok} mutated models loaded, {err} refused with a message, none panicked; some of the messages:");
    for e in &refused {
        println!("  {}", e.replace('\n', "\n  "));
    }
    assert!(ok > 0 && err > 0, "the mutations reach both outcomes");
}
