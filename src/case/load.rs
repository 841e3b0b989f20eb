//! Loading a case: the file as text (a TOML case, or a MoorDyn deck or an OpenFAST model
//! translated into the same tree), `--set` overrides on the tree, the typed [`CaseFile`] and its
//! validation into a [`Case`]; and `vfmoor convert`, a deck or a model as the equivalent TOML
//! case.

use super::checks;
use super::deck::{self, Translation};
use super::ensemble;
use super::model::{Case, Coupled};
use super::openfast;
use super::overrides;
use super::platform;
use super::sea;
use super::spec::CaseFile;
use super::validate::{self, plausible};
use crate::backend::{FairleadPath, KinematicsRefresh};
use crate::motion::Motion;
use crate::waves::Waves;
use crate::Error;
use std::path::Path;

impl Case {
    /// Whether the fairleads follow the parabolic path (`simulation.fairlead_path`).
    pub fn parabolic_fairleads(&self) -> bool {
        self.spec.simulation.fairlead_path == FairleadPath::Parabolic
    }

    /// When and where the water kinematics reach the line nodes (`simulation.kinematics`).
    pub fn kinematics(&self) -> KinematicsRefresh {
        self.spec.simulation.kinematics
    }

    /// The pose the case starts from: the initial offsets of a coupled case, else the motion at 0.
    pub fn initial_pose(&self) -> crate::motion::Pose {
        match &self.coupled {
            Some(cp) => crate::motion::Pose::from_dofs_deg(cp.initial),
            None => self.motion.pose_at(0.0),
        }
    }

    /// Coupling steps of the whole run: the duration over dt, the last step whole.
    pub fn coupling_steps(&self) -> usize {
        (self.duration / self.dt - 1e-9).ceil() as usize
    }

    /// As [`Case::load`], saying the case's notes (what it asks for that is used differently)
    /// on stderr, as every command does.
    pub fn load_noted(path: &Path, sets: &[String]) -> Result<Case, Error> {
        let c = Case::load(path, sets)?;
        for n in &c.notes {
            eprintln!("note: {n}");
        }
        Ok(c)
    }

    /// Reads, overrides (`key=value` strings) and validates a case file: TOML, a MoorDyn input
    /// deck or an OpenFAST driver file (`.fst`), told by its content.
    pub fn load(path: &Path, sets: &[String]) -> Result<Case, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Case::from_str(&text, path, sets)
    }

    /// As [`Case::load`], from text; `path` names the file in messages and anchors relative paths.
    pub fn from_str(text: &str, path: &Path, sets: &[String]) -> Result<Case, Error> {
        if openfast::is_fst(text) {
            return from_fst(text, path, sets);
        }
        if !deck::is_deck(text) {
            let mut table = parse_toml(text, path)?;
            apply_sets(&mut table, sets)?;
            return typed(table, path)
                .and_then(|spec| validate::validate(spec, path))
                .map_err(|e| blame_sets(e, sets));
        }
        let tr = deck::translate(text, path)?;
        let mut table = tr.table();
        apply_sets(&mut table, sets)?;
        let mut case = typed(table, path)
            .and_then(|spec| validate::validate(spec, path))
            .map_err(|e| blame_sets(tr.locate(e), sets))?;
        let mut notes = deck_notes(&tr, &case, path, sets);
        notes.append(&mut case.notes);
        case.notes = notes;
        Ok(case)
    }

    /// The floating system of a realization: this case's, with the wave seed `seed` and the
    /// drawn `inputs` applied. The same function resolves `vfmoor run --set waves.seed=SEED`
    /// (with the drawn inputs as `--set`s), so the two give the same realization.
    /// `strip_tables`: precompute the sea at the strips for the host's platform step (a GPU
    /// batch sums the strips on the device and needs no tables: about 350 KB a realization for
    /// LC3).
    pub fn realization(&self, seed: u64, inputs: &[ensemble::Input], strip_tables: bool) -> Result<Coupled, Error> {
        let spec = self.realization_spec(seed, inputs);
        let waves = sea::sea(&spec, &self.system.env, &self.path)?;
        platform::resolve_coupled(
            &spec,
            &self.system.env,
            &self.path,
            waves,
            strip_tables,
            self.coupled.as_ref(),
        )?
        .ok_or_else(|| {
            Error::input(
                &self.path,
                "platform",
                "is missing: a realization is of a coupled case",
                "add [platform], e.g. as cases/oc3_lc3.toml",
            )
        })
    }
}

impl Case {
    /// The case's spec with the wave seed `seed` and the drawn `inputs` applied.
    fn realization_spec(&self, seed: u64, inputs: &[ensemble::Input]) -> CaseFile {
        let mut spec = self.spec.clone();
        if let Some(w) = spec.waves.as_mut() {
            w.seed = seed;
        }
        for x in inputs {
            ensemble::apply_input(&mut spec, &x.key, x.value);
        }
        spec
    }

    /// The sea and the prescribed motion of a realization of a case without a platform, as
    /// [`Case::realization`] gives a coupled one's: an RAO-driven motion follows its own sea.
    pub fn prescribed_realization(&self, seed: u64, inputs: &[ensemble::Input]) -> Result<(Waves, Motion), Error> {
        let spec = self.realization_spec(seed, inputs);
        let waves = sea::sea(&spec, &self.system.env, &self.path)?;
        let motion = super::motion::resolve_motion(&spec, &self.path, &waves)?;
        Ok((waves, motion))
    }
}

/// A MoorDyn deck or an OpenFAST model as the equivalent TOML case, written beside it (as
/// [`convert_to`] with `out` = `path`).
pub fn convert(text: &str, path: &Path) -> Result<String, Error> {
    convert_to(text, path, path)
}

/// A MoorDyn deck or an OpenFAST model (`.fst`) read from `path` as the equivalent TOML case to
/// be written at `out` (its paths relative to `out`): the input must load as a case (it is
/// validated), and the TOML written loads to the same case.
pub fn convert_to(text: &str, path: &Path, out: &Path) -> Result<String, Error> {
    if openfast::is_fst(text) {
        Case::from_str(text, path, &[])?;
        return Ok(openfast::to_toml(&openfast::translate(text, path)?, path, out));
    }
    if !deck::is_deck(text) {
        return Err(Error::input(
            path,
            "(file)",
            "is neither a MoorDyn input deck (no `---- SECTION ----` header lines, no MoorDyn title line) nor an \
             OpenFAST driver file (no EDFile and HydroFile inputs)",
            "give a MoorDyn v1 or v2 input file or an OpenFAST .fst file; a TOML case needs no conversion",
        ));
    }
    Case::from_str(text, path, &[])?;
    Ok(deck::to_toml(&deck::translate(text, path)?, path))
}

/// An OpenFAST model as a case: its translation overridden, typed and validated, with its notes
/// (less those a `--set` makes moot) before the case's own.
fn from_fst(text: &str, path: &Path, sets: &[String]) -> Result<Case, Error> {
    let tr = openfast::translate(text, path)?;
    let mut table = tr.table();
    apply_sets(&mut table, sets)?;
    let mut case = typed(table, path)
        .and_then(|spec| validate::validate(spec, path))
        .map_err(|e| blame_sets(tr.locate(e), sets))?;
    // A note is moot where a `--set` gives its key, or a key inside it (`wind.speed` for `wind`).
    let keys = set_keys(sets);
    let moot = |k: &str| keys.iter().any(|s| *s == k || s.starts_with(&format!("{k}.")));
    let mut notes: Vec<String> = tr
        .notes
        .iter()
        .filter(|n| n.key.as_deref().is_none_or(|k| !moot(k)))
        .map(openfast::Note::say)
        .collect();
    let from = |key: &str| tr.entries.iter().find(|e| e.path() == key).map(|e| e.from.clone());
    notes.extend(line_type_notes(&case, path, from));
    notes.append(&mut case.notes);
    case.notes = notes;
    Ok(case)
}

/// The keys the `--set`s give.
fn set_keys(sets: &[String]) -> Vec<&str> {
    sets.iter()
        .filter_map(|s| s.split_once('='))
        .map(|(k, _)| k.trim())
        .collect()
}

fn parse_toml(text: &str, path: &Path) -> Result<toml::Table, Error> {
    toml::from_str(text).map_err(|e| {
        let msg = e.message().to_string();
        let at = e.span().map(|s| checks::line_col(text, s.start)).unwrap_or_default();
        Error::input(
            path,
            format!("(syntax{at})"),
            msg,
            "correct the TOML syntax at that place",
        )
    })
}

/// An error of a key that a `--set` gave names that `--set` beside the file.
fn blame_sets(e: Error, sets: &[String]) -> Error {
    let Error::Input {
        file,
        key,
        problem,
        fix,
    } = e
    else {
        return e;
    };
    let norm = |k: &str| k.replace('[', ".").replace(']', "");
    let key_n = norm(&key);
    let by = sets.iter().find(|s| {
        let k = norm(s.split('=').next().unwrap_or("").trim());
        !k.is_empty() && (key_n == k || key_n.starts_with(&format!("{k}.")) || k.starts_with(&format!("{key_n}.")))
    });
    match by {
        Some(s) => Error::Input {
            file: format!("{file} (as `--set {s}` makes it)"),
            key,
            problem,
            fix,
        },
        None => Error::Input {
            file,
            key,
            problem,
            fix,
        },
    }
}

fn apply_sets(table: &mut toml::Table, sets: &[String]) -> Result<(), Error> {
    for s in sets {
        let (p, v) = overrides::parse(s)?;
        overrides::apply(table, &p, v)?;
    }
    Ok(())
}

/// The tree as the typed case file, its errors naming the key and the fix.
fn typed(table: toml::Table, path: &Path) -> Result<CaseFile, Error> {
    serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
        let key = e.path().to_string();
        let inner = e.into_inner().message().to_string();
        let fix = if inner.starts_with("unknown field") {
            "remove the key or correct its spelling (the allowed keys are listed above; see README, Case file reference)".to_string()
        } else if let Some(rest) = inner.strip_prefix("missing field ") {
            format!("add {rest} to this table (README, Case file reference, gives its unit)")
        } else {
            "give a value of the type named above (README, Case file reference)".to_string()
        };
        // Name the missing key itself, not only its table.
        let key = match inner.strip_prefix("missing field `").and_then(|r| r.strip_suffix('`')) {
            Some(field) if key == "." => field.to_string(),
            Some(field) => format!("{key}.{field}"),
            None if key == "." => "(top level)".into(),
            None => key,
        };
        Error::input(path, key, inner, fix)
    })
}

/// The deck's notes, less those a `--set` made moot, and the line types whose values look like
/// a unit mistake (a deck's are taken as meant, so they are said, not refused).
fn deck_notes(tr: &Translation, case: &Case, path: &Path, sets: &[String]) -> Vec<String> {
    let set_keys = set_keys(sets);
    let file = path.display();
    let mut out: Vec<String> = tr
        .notes
        .iter()
        .filter(|n| n.key.is_none_or(|k| !set_keys.contains(&k)))
        .map(|n| match n.line {
            Some(l) => format!("{file}:{l}: {}", n.text),
            None => format!("{file}: {}", n.text),
        })
        .collect();
    let from = |key: &str| tr.entries.iter().find(|e| e.path() == key).map(|e| e.from.clone());
    out.extend(line_type_notes(case, path, from));
    out
}

/// The line types taken as meant (`plausibility_check = false`, as a deck's are) whose values
/// look like a unit mistake: `from` says which input a key came from.
fn line_type_notes(case: &Case, path: &Path, from: impl Fn(&str) -> Option<String>) -> Vec<String> {
    let mut out = vec![];
    for (i, t) in case.spec.line_types.iter().enumerate() {
        let checked = super::spec::LineTypeSpec {
            plausibility_check: true,
            ..t.clone()
        };
        if let (false, Err(Error::Input { problem, key, .. })) = (t.plausibility_check, plausible(path, i, &checked)) {
            let source = from(&key).unwrap_or(key);
            out.push(format!(
                "{}: line type `{}` ({source}) {problem}; vfmoor runs it as given, as MoorDyn does",
                path.display(),
                t.name
            ));
        }
    }
    out
}
