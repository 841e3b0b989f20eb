//! Shared helpers of the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use vfmoor::case::Case;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A file under tests/data (copied from shared/validation so that a bare checkout has it).
pub fn data(name: &str) -> PathBuf {
    root().join("tests/data").join(name)
}

/// A shipped case with overrides.
pub fn case(name: &str, sets: &[&str]) -> Case {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Case::load(&root().join("cases").join(name), &sets).unwrap_or_else(|e| panic!("{e}"))
}

/// A case from TOML text, named `path` in messages.
pub fn case_text(text: &str, path: &Path) -> Case {
    Case::from_str(text, path, &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// Relative difference |a - b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A one-line case: one line type, one line, platform fixed.
pub struct SingleLine<'a> {
    pub depth: f64,
    pub rho: f64,
    pub g: f64,
    /// Body of the `[[line_types]]` table (name "t" is added).
    pub line_type: &'a str,
    pub anchor: [f64; 3],
    pub fairlead: [f64; 3],
    pub length: f64,
    pub segments: usize,
    /// Appended verbatim (more tables).
    pub extra: &'a str,
}

impl SingleLine<'_> {
    pub fn toml(&self) -> String {
        let SingleLine {
            depth,
            rho,
            g,
            line_type,
            anchor,
            fairlead,
            length,
            segments,
            extra,
        } = self;
        format!(
            "[simulation]\nduration = 10.0\ndt = 0.01\n[environment]\ndepth = {depth}\nrho_water = {rho}\ngravity = {g}\n\
             [[line_types]]\nname = \"t\"\n{line_type}\n[[lines]]\ntype = \"t\"\nanchor = {anchor:?}\nfairlead = {fairlead:?}\n\
             length = {length}\nsegments = {segments}\n{extra}\n"
        )
    }
}
