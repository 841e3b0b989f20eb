//! The TOML case of a translated OpenFAST model (`vfmoor convert MODEL.fst --out case.toml`):
//! a header naming the files read and listing what vfmoor reads differently or does not carry
//! over, then every value with a comment naming the file, line and input it came from. Paths
//! (the WAMIT root) are written relative to the case file, so that it loads where it is written.

use super::entries::{Entry, Translation};
use crate::case::deck::convert::{wrap, COMMENT_AT};
use std::fmt::Write;
use std::path::{Component, Path, PathBuf};
use toml::Value;

/// `p` with `.` and `..` resolved in its text (a folder's `..` is its parent).
pub fn normal(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            c => out.push(c.as_os_str()),
        }
    }
    out
}

/// `target` relative to the folder `dir` (both relative to the working folder, or absolute).
pub fn relative_to(target: &Path, dir: &Path) -> PathBuf {
    let here = |p: &Path| {
        let p = if p.as_os_str().is_empty() { Path::new(".") } else { p };
        std::path::absolute(p).map(|a| normal(&a))
    };
    let (Ok(t), Ok(d)) = (here(target), here(dir)) else {
        return target.to_path_buf();
    };
    let (tc, dc): (Vec<Component>, Vec<Component>) = (t.components().collect(), d.components().collect());
    let common = tc.iter().zip(&dc).take_while(|(a, b)| a == b).count();
    if common == 0 {
        return t;
    }
    let mut out = PathBuf::new();
    for _ in common..dc.len() {
        out.push("..");
    }
    for c in &tc[common..] {
        out.push(c.as_os_str());
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

/// A value as TOML: numbers in their shortest exact form, with an exponent where they are very
/// small or large (round-off of a sum, 3.2e-15, reads as such).
fn fmt(v: &Value) -> String {
    match v {
        Value::Float(x) if *x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e15) => format!("{x:e}"),
        Value::Array(a) => format!("[{}]", a.iter().map(fmt).collect::<Vec<_>>().join(", ")),
        v => v.to_string(),
    }
}

/// One `key = value  # from` line; a matrix over several lines.
fn entry_line(out: &mut String, e: &Entry, value: &Value) {
    if let Value::Array(rows) = value {
        if rows.iter().all(|r| matches!(r, Value::Array(_))) && !rows.is_empty() {
            let _ = writeln!(
                out,
                "{} = [{}# {}",
                e.key,
                " ".repeat(COMMENT_AT.saturating_sub(e.key.len() + 4)),
                e.from
            );
            for r in rows {
                let _ = writeln!(out, "    {},", fmt(r));
            }
            out.push_str("]\n");
            return;
        }
    }
    let kv = format!("{} = {}", e.key, fmt(value));
    let pad = COMMENT_AT.saturating_sub(kv.len()).max(1);
    let _ = writeln!(out, "{kv}{}# {}", " ".repeat(pad), e.from);
}

/// The case file of the model translated in `t`, read from the driver file `fst`, to be written
/// at `out`.
pub fn to_toml(t: &Translation, fst: &Path, out: &Path) -> String {
    let mut s = String::new();
    wrap(
        &mut s,
        "",
        &format!(
            "vfmoor case converted by `vfmoor convert` from the OpenFAST model {}. Each value names the file \
             (below), line and input it came from, or why vfmoor chose it.",
            fst.display()
        ),
    );
    s.push_str("#\n# The files read:\n");
    for (label, path) in &t.files {
        wrap(&mut s, "  ", &format!("{label} = {}", path.display()));
    }
    s.push_str("#\n# Read differently or not carried over (what vfmoor does instead):\n");
    for n in &t.notes {
        wrap(&mut s, "- ", &n.say());
    }
    let base = fst.parent().unwrap_or(Path::new(""));
    let dir = out.parent().unwrap_or(Path::new(""));
    // Tables in the order of their first entry, each whole.
    let mut groups: Vec<(&str, Option<usize>)> = vec![];
    for e in &t.entries {
        if !groups.contains(&(e.table.as_str(), e.index)) {
            groups.push((e.table.as_str(), e.index));
        }
    }
    for (table, index) in groups {
        match index {
            Some(_) => writeln!(s, "\n[[{table}]]"),
            None => writeln!(s, "\n[{table}]"),
        }
        .expect("writing to a String");
        for e in t.entries.iter().filter(|e| e.table == table && e.index == index) {
            let value = match (&e.value, e.is_path) {
                (Value::String(p), true) => Value::String(relative_to(&base.join(p), dir).to_string_lossy().into()),
                (v, _) => v.clone(),
            };
            entry_line(&mut s, e, &value);
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_made_relative_to_the_case_folder() {
        let p = relative_to(Path::new("cases/data/a/HydroData/x"), Path::new("/tmp/out"));
        assert!(p.is_absolute() || p.starts_with(".."), "{}", p.display());
        let q = relative_to(Path::new("cases/data/a/../b/x"), Path::new("cases/data"));
        assert_eq!(q, PathBuf::from("b/x"));
        assert_eq!(relative_to(Path::new("x"), Path::new("")), PathBuf::from("x"));
        assert_eq!(relative_to(Path::new("a/x"), Path::new("b")), PathBuf::from("../a/x"));
    }

    #[test]
    fn numbers_are_written_exactly() {
        for x in [3.1591202817578332e-15, 1466657.1783096024, -0.0000065, 2.5e20, 0.0, 1.0] {
            let back: toml::Table = toml::from_str(&format!("x = {}", fmt(&Value::Float(x)))).unwrap();
            assert_eq!(back["x"].as_float(), Some(x), "{x}");
        }
    }
}
