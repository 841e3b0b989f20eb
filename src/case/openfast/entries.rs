//! An OpenFAST model translated into the tree a TOML case gives: each value an [`Entry`] naming
//! the file, line and input it came from, and [`Note`]s for what vfmoor does differently or does
//! not carry over.

use crate::Error;
use std::path::PathBuf;
use toml::{Table, Value};

/// One value of the case and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The table (`platform.potential`) or array of tables (`bodies`), and the index in it.
    pub table: String,
    pub index: Option<usize>,
    pub key: String,
    pub value: Value,
    /// The input (`ED line 80 PtfmMass`), or why vfmoor chose it.
    pub from: String,
    /// The value is a path relative to the model's `.fst` folder (written relative to the case).
    pub is_path: bool,
}

impl Entry {
    /// The key as the case's messages write it (`bodies[0].mass`).
    pub fn path(&self) -> String {
        match self.index {
            Some(i) => format!("{}[{i}].{}", self.table, self.key),
            None => format!("{}.{}", self.table, self.key),
        }
    }
}

/// What the model asks for that vfmoor reads differently or does not carry over.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    /// The file (as the messages name it) and line it is about.
    pub file: String,
    pub line: Option<usize>,
    /// The case key that a `--set` of it makes the note moot for.
    pub key: Option<String>,
    pub text: String,
}

impl Note {
    /// The note as every command prints it: `file:line: text`.
    pub fn say(&self) -> String {
        match self.line {
            Some(l) => format!("{}:{l}: {}", self.file, self.text),
            None => format!("{}: {}", self.file, self.text),
        }
    }
}

/// A translated model.
#[derive(Clone, Debug, PartialEq)]
pub struct Translation {
    pub entries: Vec<Entry>,
    pub notes: Vec<Note>,
    /// The files read, each with the label the comments give it (`ED`, `HD`).
    pub files: Vec<(String, PathBuf)>,
}

impl Translation {
    /// The case tree, as `toml::from_str` gives it for a TOML case, paths relative to the
    /// `.fst` file's folder.
    pub fn table(&self) -> Table {
        let mut root = Table::new();
        for e in &self.entries {
            let mut parts: Vec<&str> = e.table.split('.').collect();
            let Some(last) = parts.pop() else { continue };
            let Some(t) = table_at(&mut root, &parts) else { continue };
            let slot = match e.index {
                None => t.entry(last).or_insert_with(|| Value::Table(Table::new())),
                Some(i) => {
                    let a = t.entry(last).or_insert_with(|| Value::Array(vec![]));
                    let Value::Array(a) = a else { continue };
                    while a.len() <= i {
                        a.push(Value::Table(Table::new()));
                    }
                    &mut a[i]
                }
            };
            if let Value::Table(s) = slot {
                s.insert(e.key.clone(), e.value.clone());
            }
        }
        root
    }

    /// An error of the case, with the input its key came from.
    pub fn locate(&self, e: Error) -> Error {
        let Error::Input {
            file,
            key,
            problem,
            fix,
        } = e
        else {
            return e;
        };
        let problem = match self.entries.iter().find(|x| x.path() == key) {
            Some(x) => format!("{problem} (from {})", x.from),
            None => problem,
        };
        Error::Input {
            file,
            key,
            problem,
            fix,
        }
    }
}

/// The table at the dotted path `parts` of `root`, made where missing.
fn table_at<'t>(root: &'t mut Table, parts: &[&str]) -> Option<&'t mut Table> {
    let mut t = root;
    for p in parts {
        t = match t.entry(*p).or_insert_with(|| Value::Table(Table::new())) {
            Value::Table(inner) => inner,
            _ => return None,
        };
    }
    Some(t)
}

/// Collects the entries in the order a case file lists them.
#[derive(Default)]
pub struct Entries(pub Vec<Entry>);

impl Entries {
    /// Adds `table.key` (element `index` of an array of tables) = `value`, from `from`.
    pub fn put(&mut self, table: &str, index: Option<usize>, key: &str, value: Value, from: impl Into<String>) {
        self.0.push(Entry {
            table: table.into(),
            index,
            key: key.into(),
            value,
            from: from.into(),
            is_path: false,
        });
    }

    /// Adds a number (`-0` written as 0).
    pub fn num(&mut self, table: &str, key: &str, v: f64, from: impl Into<String>) {
        self.put(table, None, key, Value::Float(v + 0.0), from);
    }

    /// Adds a path relative to the `.fst` file's folder.
    pub fn path(&mut self, table: &str, key: &str, path: &std::path::Path, from: impl Into<String>) {
        self.put(table, None, key, Value::String(path.to_string_lossy().into()), from);
        if let Some(e) = self.0.last_mut() {
            e.is_path = true;
        }
    }
}

/// Numbers as a TOML array (`-0` written as 0).
pub fn array(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|x| Value::Float(x + 0.0)).collect())
}

/// A 6x6 matrix as a TOML array of rows.
pub fn matrix(m: &[[f64; 6]; 6]) -> Value {
    Value::Array(m.iter().map(|r| array(r)).collect())
}
