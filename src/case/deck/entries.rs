//! A translated deck: the entries of its case, each with the deck entry it came from, the case
//! tree they make, and errors of the case located in the deck.

use super::lex::Note;
use super::options::Val;
use super::tables::Version;
use crate::Error;
use toml::{Table, Value};

/// One value of the case and where it came from.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The top-level table (`environment`) or array of tables (`lines`), and the index in it.
    pub table: &'static str,
    pub index: Option<usize>,
    pub key: &'static str,
    pub value: Value,
    /// The deck entry (`line 12: type main, Diam`), or why vfmoor chose it.
    pub from: String,
}

impl Entry {
    /// The key as the case's messages write it (`lines[0].anchor`).
    pub fn path(&self) -> String {
        match self.index {
            Some(i) => format!("{}[{i}].{}", self.table, self.key),
            None => format!("{}.{}", self.table, self.key),
        }
    }
}

/// A translated deck.
#[derive(Clone, Debug)]
pub struct Translation {
    pub version: Version,
    pub entries: Vec<Entry>,
    pub notes: Vec<Note>,
}

impl Translation {
    /// The case tree, as `toml::from_str` gives it for a TOML case.
    pub fn table(&self) -> Table {
        let mut t = Table::new();
        for e in &self.entries {
            let slot = match e.index {
                None => t.entry(e.table).or_insert_with(|| Value::Table(Table::new())),
                Some(i) => {
                    let a = t.entry(e.table).or_insert_with(|| Value::Array(vec![]));
                    let Value::Array(a) = a else { continue };
                    while a.len() <= i {
                        a.push(Value::Table(Table::new()));
                    }
                    &mut a[i]
                }
            };
            if let Value::Table(s) = slot {
                s.insert(e.key.to_string(), e.value.clone());
            }
        }
        t
    }

    /// An error of the case, with the deck entry its key came from.
    pub fn locate(&self, e: Error) -> Error {
        match e {
            Error::Input {
                file,
                key,
                problem,
                fix,
            } => {
                let from = self.entries.iter().find(|x| x.path() == key);
                let problem = match from {
                    Some(x) => format!("{problem} (from the deck's {})", x.from),
                    None => problem,
                };
                Error::Input {
                    file,
                    key,
                    problem,
                    fix,
                }
            }
            e => e,
        }
    }
}

/// Collects the entries in the order a case file lists them.
#[derive(Default)]
pub struct Entries(Vec<Entry>);

impl Entries {
    pub fn into_inner(self) -> Vec<Entry> {
        self.0
    }
    pub fn put(&mut self, table: &'static str, index: Option<usize>, key: &'static str, value: Value, from: String) {
        self.0.push(Entry {
            table,
            index,
            key,
            value,
            from,
        });
    }
    pub fn val(&mut self, table: &'static str, key: &'static str, v: &Val) {
        self.put(
            table,
            None,
            key,
            Value::Float(v.value),
            format!("line {}: {}", v.line, v.name),
        );
    }
}
