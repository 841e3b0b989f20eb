//! Where an ensemble's files go, and how they are written (atomically) and read back.

use crate::output::write_atomic;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub fn record_path(dir: &Path, i: usize) -> PathBuf {
    dir.join("realizations").join(format!("r{i:06}.json"))
}

pub fn series_dir(dir: &Path, i: usize) -> PathBuf {
    dir.join("series").join(format!("r{i:06}"))
}

pub fn write_json(path: &Path, v: &impl Serialize) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(v).map_err(|e| Error::io(path, std::io::Error::other(e)))?;
    write_atomic(path, text.as_bytes())
}

pub fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| {
        Error::input(
            path,
            "(file)",
            format!("is not a vfmoor ensemble file: {e}"),
            "point at a folder written by `vfmoor ensemble`, or delete the damaged file and use --resume",
        )
    })
}
