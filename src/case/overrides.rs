//! `--set key=value` overrides on the parsed TOML tree, before it is typed.
//!
//! `key` is a dotted path; numeric parts index arrays (`lines.0.segments=20`). Missing tables are
//! created, so a key the file leaves out can be set (`motion.surge.amplitude=10`). `value` is read
//! as a TOML value (number, boolean, array, inline table, quoted string); anything else is taken as
//! a bare string (`mooring_dt=auto`).

use crate::Error;
use toml::{Table, Value};

const SOURCE: &str = "--set";

/// Parses `key=value`.
pub fn parse(arg: &str) -> Result<(Vec<String>, Value), Error> {
    let (key, raw) = arg.split_once('=').ok_or_else(|| {
        Error::input(
            SOURCE,
            arg,
            "has no `=`",
            "write overrides as `--set key.path=value`, e.g. `--set simulation.duration=60`",
        )
    })?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(|p| p.is_empty()) {
        return Err(Error::input(
            SOURCE,
            key,
            "is not a dotted key path",
            "use e.g. `lines.0.segments`",
        ));
    }
    let raw = raw.trim();
    let value = match toml::from_str::<Table>(&format!("v = {raw}")) {
        Ok(mut t) => t.remove("v").unwrap_or_else(|| Value::String(raw.to_string())),
        Err(_) => Value::String(raw.to_string()),
    };
    Ok((key.split('.').map(str::to_string).collect(), value))
}

/// Sets `path` in `root` to `value`, creating tables as needed.
pub fn apply(root: &mut Table, path: &[String], value: Value) -> Result<(), Error> {
    let key = path.join(".");
    let mut cur: &mut Value = root.entry(path[0].clone()).or_insert_with(|| {
        if path.len() > 1 {
            Value::Table(Table::new())
        } else {
            Value::Boolean(false)
        }
    });
    for (depth, part) in path.iter().enumerate().skip(1) {
        let last_container = depth == path.len() - 1;
        let fresh = || {
            if last_container {
                Value::Boolean(false)
            } else {
                Value::Table(Table::new())
            }
        };
        cur = match cur {
            Value::Table(t) => t.entry(part.clone()).or_insert_with(fresh),
            Value::Array(a) => {
                let i: usize = part.parse().map_err(|_| {
                    Error::input(
                        SOURCE,
                        &key,
                        format!("`{part}` indexes an array but is not a number"),
                        "use a 0-based index, e.g. `lines.0.length`",
                    )
                })?;
                if i > a.len() {
                    return Err(Error::input(
                        SOURCE,
                        &key,
                        format!("index {i} is past the end of an array of {}", a.len()),
                        format!("use an index from 0 to {}", a.len()),
                    ));
                }
                if i == a.len() {
                    a.push(fresh());
                }
                &mut a[i]
            }
            _ => {
                return Err(Error::input(
                    SOURCE,
                    &key,
                    format!("`{}` is a value, not a table", path[..depth].join(".")),
                    "override the value itself, or a key of a table",
                ));
            }
        };
    }
    *cur = value;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_missing_and_indexed_keys() {
        let mut t: Table = toml::from_str("[simulation]\nduration = 200.0\n[[lines]]\nsegments = 30\n").unwrap();
        for arg in [
            "simulation.duration=60",
            "lines.0.segments=20",
            "motion.surge.amplitude=10",
            "simulation.mooring_dt=auto",
        ] {
            let (p, v) = parse(arg).unwrap();
            apply(&mut t, &p, v).unwrap();
        }
        assert_eq!(t["simulation"]["duration"].as_integer(), Some(60));
        assert_eq!(t["lines"][0]["segments"].as_integer(), Some(20));
        assert_eq!(t["motion"]["surge"]["amplitude"].as_integer(), Some(10));
        assert_eq!(t["simulation"]["mooring_dt"].as_str(), Some("auto"));
    }

    #[test]
    fn rejects_bad_paths() {
        let mut t: Table = toml::from_str("[[lines]]\nsegments = 30\n").unwrap();
        let (p, v) = parse("lines.x.segments=3").unwrap();
        assert!(apply(&mut t, &p, v).is_err());
        let (p, v) = parse("lines.5.segments=3").unwrap();
        assert!(apply(&mut t, &p, v).is_err());
        assert!(parse("nothing").is_err());
    }
}
