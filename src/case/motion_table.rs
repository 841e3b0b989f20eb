//! Motion tables: a CSV with a `time` column and any of surge..yaw, as `[motion] kind = "table"`
//! and an RAO-driven motion's `drift_file` read it.

use crate::motion::{Motion, DOF_NAMES};
use crate::Error;
use std::path::Path;

/// The lines of a CSV table that are neither blank nor `#` comments, each with its index from 0.
pub(crate) fn data_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
}

/// Reads a motion table: a header naming `time` and any of surge..yaw, then rows [s, m, deg].
pub fn read_motion_table(path: &Path) -> Result<Motion, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = data_lines(&text);
    let (_, header) = lines.next().ok_or_else(|| {
        Error::input(
            path,
            "(header)",
            "the table is empty",
            "add a header line time,surge,sway,heave,roll,pitch,yaw and rows",
        )
    })?;
    let cols = Columns::read(path, header)?;
    let (mut time, mut values) = (Vec::new(), Vec::new());
    for (ln, row) in lines {
        let key = format!("row at line {}", ln + 1);
        let f = row_values(path, &key, row, cols.count)?;
        let t = f[cols.time];
        if let Some(&last) = time.last() {
            if t <= last || t.is_nan() {
                return Err(Error::input(
                    path,
                    &key,
                    format!("time {t} s does not increase (previous {last} s)"),
                    "sort the rows by strictly increasing time",
                ));
            }
        }
        let mut v = [0.0; 6];
        for (vd, col) in v.iter_mut().zip(&cols.dofs) {
            if let Some(ci) = col {
                *vd = f[*ci];
            }
        }
        time.push(t);
        values.push(v);
    }
    if time.is_empty() {
        return Err(Error::input(
            path,
            "(rows)",
            "the table has no rows",
            "add at least one row of values",
        ));
    }
    Ok(Motion::Table { time, values })
}

/// Where a motion table's header puts the time and each degree of freedom.
struct Columns {
    /// How many columns the header names.
    count: usize,
    time: usize,
    /// The column of surge, sway, heave, roll, pitch, yaw, where given.
    dofs: [Option<usize>; 6],
}

impl Columns {
    /// The columns of `header`: a `time` column and any of the degrees of freedom.
    fn read(path: &Path, header: &str) -> Result<Columns, Error> {
        let cols: Vec<String> = header.split(',').map(|c| c.trim().to_ascii_lowercase()).collect();
        let time = cols.iter().position(|c| c == "time").ok_or_else(|| {
            Error::input(
                path,
                "(header)",
                format!("has no `time` column: {header}"),
                "name the columns time,surge,sway,heave,roll,pitch,yaw",
            )
        })?;
        let mut dofs = [None; 6];
        for (ci, c) in cols.iter().enumerate() {
            match DOF_NAMES.iter().position(|d| d == c) {
                Some(d) => dofs[d] = Some(ci),
                None if ci != time => {
                    return Err(Error::input(
                        path,
                        "(header)",
                        format!("unknown column `{c}`"),
                        "use only time,surge,sway,heave,roll,pitch,yaw",
                    ))
                }
                None => {}
            }
        }
        Ok(Columns {
            count: cols.len(),
            time,
            dofs,
        })
    }
}

/// The numbers of one table row, `count` of them; `key` names the row in messages.
pub(crate) fn row_values(path: &Path, key: &str, row: &str, count: usize) -> Result<Vec<f64>, Error> {
    let f: Vec<f64> = row
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|e| {
            Error::input(
                path,
                key,
                format!("has a value that is not a number ({e})"),
                "write plain numbers separated by commas",
            )
        })?;
    if f.len() != count {
        return Err(Error::input(
            path,
            key,
            format!("has {} values for {} columns", f.len(), count),
            "give one value per header column",
        ));
    }
    Ok(f)
}
