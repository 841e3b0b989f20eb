//! OpenFAST models (`.fst` with ElastoDyn, HydroDyn, SeaState and MoorDyn files) read as cases:
//! the model is translated into the tree a TOML case gives, so `--set` and validation work on it
//! unchanged, as for MoorDyn decks (`super::deck`).
//!
//! - [`lex`]: the `value  Key  - description` line format; [`table`]: its tables;
//! - [`fst`]: the driver file (modules, time, files); [`elastodyn`]: the rigid turbine as
//!   `[[bodies]]` ([`rigid`]: the arithmetic) and `[initial]`;
//! - [`hydrodyn`]: the platform and its potential flow; [`members`]: its Morison members;
//! - [`seastate`]: the water, waves and current (SeaState, or HydroDyn v2's own);
//! - the MoorDyn deck through `super::deck`; [`writer`]: the commented TOML (`vfmoor convert`).

pub mod elastodyn;
pub mod entries;
pub mod fst;
pub mod hydrodyn;
pub mod lex;
pub mod members;
pub mod rigid;
pub mod seastate;
pub mod table;
pub mod writer;

pub use entries::{Entry, Note, Translation};
pub use writer::to_toml;

use super::deck;
use entries::Entries;
use lex::{Source, Val};
use std::path::{Path, PathBuf};

/// Whether `text` is an OpenFAST driver file: its title line (`OpenFAST INPUT FILE`, FAST v8's
/// `FAST V8... INPUT FILE`), or the EDFile and HydroFile inputs; never a file TOML reads (a case
/// whose comments name them).
pub fn is_fst(text: &str) -> bool {
    if toml::from_str::<toml::Table>(text).is_ok() {
        return false;
    }
    let title = text.lines().find(|l| !l.trim().is_empty()).is_some_and(|l| {
        let t = l.to_ascii_uppercase();
        t.starts_with('-') && t.contains("FAST") && t.contains("INPUT FILE") && !t.contains("MOORDYN")
    });
    let src = Source::parse(text, Path::new(""), "fst");
    title || (src.find("EDFile").is_some() && src.find("HydroFile").is_some())
}

/// Reads the model of the driver file `text` (read from `path`) and translates it.
pub fn translate(text: &str, path: &Path) -> Result<Translation, crate::Error> {
    let src = Source::parse(text, path, "fst");
    let f = fst::read(&src)?;
    let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let rel = |p: &Path| -> PathBuf { writer::relative_to(p, &base) };
    let ed = Source::read_named(&f.ed_file, "ED")?;
    let hd = Source::read_named(&f.hydro_file, "HD")?;
    let sea_file = match &f.sea_file {
        Some(v) => Some(Source::read_named(v, "SeaState")?),
        None => None,
    };
    let sea = sea_file.as_ref().unwrap_or(&hd);
    let mut e = Entries::default();
    let mut notes = vec![];
    fst::put_simulation(&src, &mut e)?;
    let water = seastate::put_environment(&src, sea, &ed, &mut e, &mut notes)?;
    let md = put_mooring(&f.mooring_file, &mut e, &mut notes)?;
    let turbine = elastodyn::put(&ed, &mut e, &mut notes)?;
    hydrodyn::put(
        &hd,
        turbine.reference,
        water.rho * water.gravity,
        &rel,
        &mut e,
        &mut notes,
    )?;
    members::put(&hd, turbine.reference, &mut e, &mut notes)?;
    seastate::put_waves(sea, &mut e, &mut notes)?;
    elastodyn::put_initial(&ed, &mut e)?;
    fst::module_notes(&src, &turbine.rotor, &mut notes)?;
    let mut files = vec![("fst".to_string(), path.to_path_buf())];
    files.extend([&ed, &hd].iter().map(|s| (s.label.clone(), s.path.clone())));
    files.extend(sea_file.iter().map(|s| (s.label.clone(), s.path.clone())));
    files.push(("MD".into(), md));
    Ok(Translation {
        entries: e.0,
        notes,
        files,
    })
}

/// The case keys the driver and sea files set, which the MoorDyn deck's translation leaves to
/// the glue code (its notes on them are moot).
const FROM_THE_GLUE_CODE: [&str; 6] = [
    "simulation.duration",
    "simulation.dt",
    "simulation.output_dt",
    "environment.depth",
    "environment.rho_water",
    "environment.gravity",
];

/// The MoorDyn deck MooringFile names, translated by `super::deck`: its seabed, line types,
/// lines (and points), statics and outputs; the water and time the driver file's. Returns its path.
fn put_mooring(by: &Val, e: &mut Entries, notes: &mut Vec<Note>) -> Result<PathBuf, crate::Error> {
    let (text, path) = lex::read_text(by)?;
    let tr = deck::translate(&text, &path)?;
    let file = path.display().to_string();
    for d in tr.entries {
        let key = d.path();
        if d.table == "simulation" || FROM_THE_GLUE_CODE.contains(&key.as_str()) {
            let ours =
                e.0.iter()
                    .find(|x| x.path() == key && x.value != d.value && d.from.starts_with("line"));
            if let Some(x) = ours {
                notes.push(Note {
                    file: file.clone(),
                    line: None,
                    key: None,
                    text: format!(
                        "the deck's {} gives {key} = {}, the driver's files {}: vfmoor takes theirs for the whole model",
                        d.from, d.value, x.value
                    ),
                });
            }
            continue;
        }
        e.put(d.table, d.index, d.key, d.value, format!("MD {}", d.from));
    }
    for n in tr.notes {
        if n.key.is_some_and(|k| FROM_THE_GLUE_CODE.contains(&k)) {
            continue;
        }
        notes.push(Note {
            file: file.clone(),
            line: n.line,
            key: n.key.map(str::to_string),
            text: n.text,
        });
    }
    Ok(path)
}
