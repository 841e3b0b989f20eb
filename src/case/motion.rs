//! `[motion]`: the prescribed motion of the platform reference point, as sinusoids, a table
//! read from a CSV file, or displacement RAOs in the case's sea ([`super::rao`]).

use super::checks::{non_negative, positive};
use super::spec::{CaseFile, MotionSpec, SinusoidSpec};
use crate::motion::{Motion, Sinusoid, DOF_NAMES};
use crate::waves::Waves;
use crate::Error;
use std::path::Path;

/// The prescribed motion of `[motion]` (fixed when absent) in the case's sea `sea`.
pub fn resolve_motion(spec: &CaseFile, file: &Path, sea: &Waves) -> Result<Motion, Error> {
    let Some(m) = &spec.motion else {
        return Ok(Motion::Fixed);
    };
    refuse_foreign_keys(m, file)?;
    let sins: [Option<SinusoidSpec>; 6] = [m.surge, m.sway, m.heave, m.roll, m.pitch, m.yaw];
    match m.kind.as_str() {
        "sinusoid" => sinusoids(m, &sins, file),
        "rao" => {
            if let Some(i) = sins.iter().position(Option::is_some) {
                return Err(Error::input(
                    file,
                    format!("motion.{}", DOF_NAMES[i]),
                    "is a sinusoid but kind = \"rao\"",
                    "remove the sinusoids or set kind = \"sinusoid\"",
                ));
            }
            super::rao::resolve(m, file, sea)
        }
        "table" => {
            if let Some(i) = sins.iter().position(Option::is_some) {
                return Err(Error::input(
                    file,
                    format!("motion.{}", DOF_NAMES[i]),
                    "is a sinusoid but kind = \"table\"",
                    "remove the sinusoids or set kind = \"sinusoid\"",
                ));
            }
            let rel = m.file.as_ref().ok_or_else(|| {
                Error::input(
                    file,
                    "motion.file",
                    "is missing for kind = \"table\"",
                    "add file = \"motion.csv\" (columns time,surge,sway,heave,roll,pitch,yaw)",
                )
            })?;
            let path = file.parent().unwrap_or(Path::new(".")).join(rel);
            read_motion_table(&path).map_err(|e| match e {
                Error::Io { cause, .. } => Error::input(
                    file,
                    "motion.file",
                    format!("= \"{rel}\": cannot read {}: {cause}", path.display()),
                    "give the motion table's path relative to the case file (columns time,surge,...,yaw)",
                ),
                e => e,
            })
        }
        other => Err(Error::input(
            file,
            "motion.kind",
            format!("\"{other}\" is not a motion kind"),
            "use \"sinusoid\", \"table\" or \"rao\"",
        )),
    }
}

/// The sinusoids of kind = "sinusoid", each with its ramp (its own, else `motion.ramp`).
fn sinusoids(m: &MotionSpec, sins: &[Option<SinusoidSpec>; 6], file: &Path) -> Result<Motion, Error> {
    if m.file.is_some() {
        return Err(Error::input(
            file,
            "motion.file",
            "is given with kind = \"sinusoid\"",
            "remove `file`, or set kind = \"table\" or \"rao\"",
        ));
    }
    let ramp = m.ramp.unwrap_or(0.0);
    non_negative(file, "motion.ramp", ramp, "ramp time in s (0 for none)")?;
    let mut out = [None; 6];
    for (i, s) in sins.iter().enumerate() {
        if let Some(s) = s {
            let key = |k: &str| format!("motion.{}.{k}", DOF_NAMES[i]);
            positive(file, &key("period"), s.period, "period in s")?;
            let ramp = s.ramp.unwrap_or(ramp);
            non_negative(file, &key("ramp"), ramp, "ramp time in s (0 for none)")?;
            out[i] = Some(Sinusoid {
                amplitude: s.amplitude,
                period: s.period,
                phase: s.phase,
                ramp,
            });
        }
    }
    Ok(Motion::Sinusoid(out))
}

/// Refuses the keys of one motion kind given with another.
fn refuse_foreign_keys(m: &MotionSpec, file: &Path) -> Result<(), Error> {
    let rao_only = [
        ("ulen", m.ulen.is_some()),
        ("phase", m.phase.is_some()),
        ("mean", m.mean.is_some()),
        ("drift_file", m.drift_file.is_some()),
    ];
    if m.kind != "rao" {
        if let Some((k, _)) = rao_only.iter().find(|(_, given)| *given) {
            return Err(Error::input(
                file,
                format!("motion.{k}"),
                format!("is a key of kind = \"rao\", given with kind = \"{}\"", m.kind),
                format!("remove `{k}`, or set kind = \"rao\""),
            ));
        }
    }
    if m.kind != "sinusoid" && m.ramp.is_some() {
        let fix = if m.kind == "rao" {
            "remove it: an RAO-driven motion starts with its sea's ramp, `waves.ramp`"
        } else {
            "remove it: a table is followed as given (start it at rest)"
        };
        return Err(Error::input(
            file,
            "motion.ramp",
            format!("is given with kind = \"{}\"", m.kind),
            fix,
        ));
    }
    Ok(())
}

/// Reads a motion table: a header naming `time` and any of surge..yaw, then rows [s, m, deg].
pub fn read_motion_table(path: &Path) -> Result<Motion, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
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
fn row_values(path: &Path, key: &str, row: &str, count: usize) -> Result<Vec<f64>, Error> {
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
