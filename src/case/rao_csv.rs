//! The RAO table as CSV: what `vfmoor rao` writes and `[motion] kind = "rao"` reads, laid out
//! as OrcaFlex's vessel displacement RAOs are (docs/rao.md):
//!
//! ```text
//! # comment lines start with '#'
//! period,heading,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,pitch_amp,pitch_phase,yaw_amp,yaw_phase
//! 10.0,0.0,0.52,-91.3,...
//! ```
//!
//! `period` [s] (or `frequency` [rad/s]), `heading` [deg] (the direction the waves travel
//! towards, relative to the vessel's x axis), then any of the DOFs' amplitude (translations
//! [m/m], rotations [deg/m]) and phase [deg]; DOFs not given are zero. Every (period, heading)
//! pair of the grid must be present once. Phases lead by default (WAMIT's convention: DOF =
//! |R| a cos(ωt + phase) where the wave's elevation at the origin is a cos(ωt)); `lag` reads
//! OrcaFlex's (|R| a cos(ωt - phase)).

use crate::hydro::Excitation;
use crate::motion::DOF_NAMES;
use crate::Error;
use nalgebra::Complex;
use std::f64::consts::PI;
use std::path::Path;

/// Where the header puts each column.
struct Columns {
    count: usize,
    /// The period's column, or the frequency's (then `true`).
    abscissa: (usize, bool),
    heading: usize,
    /// Per DOF its amplitude's and phase's columns.
    dofs: [Option<(usize, usize)>; 6],
}

fn columns(path: &Path, header: &str) -> Result<Columns, Error> {
    let cols: Vec<String> = header.split(',').map(|c| c.trim().to_ascii_lowercase()).collect();
    let find = |name: &str| cols.iter().position(|c| c == name);
    let fix = "name the columns period (or frequency),heading,surge_amp,surge_phase,...,yaw_amp,yaw_phase";
    let abscissa = match (find("period"), find("frequency")) {
        (Some(p), None) => (p, false),
        (None, Some(f)) => (f, true),
        _ => {
            let problem = format!("needs one of `period` [s] or `frequency` [rad/s]: {header}");
            return Err(Error::input(path, "(header)", problem, fix));
        }
    };
    let heading = find("heading").ok_or_else(|| Error::input(path, "(header)", "has no `heading` column", fix))?;
    let mut dofs = [None; 6];
    for (d, name) in DOF_NAMES.iter().enumerate() {
        match (find(&format!("{name}_amp")), find(&format!("{name}_phase"))) {
            (Some(a), Some(p)) => dofs[d] = Some((a, p)),
            (None, None) => {}
            _ => {
                let problem = format!("gives one of {name}_amp and {name}_phase without the other");
                return Err(Error::input(path, "(header)", problem, fix));
            }
        }
    }
    let known = 2 + 2 * dofs.iter().flatten().count();
    if known != cols.len() {
        let problem = format!("has columns that are not RAO columns: {header}");
        return Err(Error::input(path, "(header)", problem, fix));
    }
    Ok(Columns {
        count: cols.len(),
        abscissa,
        heading,
        dofs,
    })
}

/// One data row: (ω [rad/s], heading [deg], the six RAOs [m/m, rad/m]).
type RaoRow = (f64, f64, [Complex<f64>; 6]);

fn row(path: &Path, n: usize, text: &str, c: &Columns, lag: bool) -> Result<RaoRow, Error> {
    let key = format!("line {n}");
    let v = super::motion_table::row_values(path, &key, text, c.count)?;
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Error::input(
            path,
            &key,
            "has a value that is not finite",
            "give finite numbers",
        ));
    }
    let a = v[c.abscissa.0];
    if a <= 0.0 {
        return Err(Error::input(
            path,
            &key,
            format!("period or frequency {a} is not positive"),
            "give positive periods [s] or frequencies [rad/s]",
        ));
    }
    let omega = if c.abscissa.1 { a } else { 2.0 * PI / a };
    let sign = if lag { -1.0 } else { 1.0 };
    let x = std::array::from_fn(|d| match c.dofs[d] {
        Some((ai, pi)) => {
            let amp = if d < 3 { v[ai] } else { v[ai].to_radians() };
            Complex::from_polar(amp, sign * v[pi].to_radians())
        }
        None => Complex::new(0.0, 0.0),
    });
    Ok((omega, v[c.heading], x))
}

/// Reads an RAO CSV; `lag` for phases that lag (OrcaFlex's convention).
pub fn read(path: &Path, lag: bool) -> Result<Excitation, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = super::motion_table::data_lines(&text);
    let (_, header) = lines.next().ok_or_else(|| {
        Error::input(
            path,
            "(header)",
            "the file is empty",
            "write the header line and the rows",
        )
    })?;
    let cols = columns(path, header)?;
    let rows: Vec<RaoRow> = lines
        .map(|(i, l)| row(path, i + 1, l, &cols, lag))
        .collect::<Result<_, _>>()?;
    grid_table(path, rows)
}

/// The rows as a complete table over their distinct frequencies and headings.
fn grid_table(path: &Path, rows: Vec<RaoRow>) -> Result<Excitation, Error> {
    let distinct = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
        v
    };
    let omega = distinct(rows.iter().map(|r| r.0).collect());
    let headings = distinct(rows.iter().map(|r| r.1).collect());
    let nh = headings.len();
    let at = |grid: &[f64], x: f64| grid.iter().position(|g| (g - x).abs() <= 1e-9 * x.abs().max(1.0));
    let mut x = vec![None; omega.len() * nh];
    for r in &rows {
        if let (Some(f), Some(h)) = (at(&omega, r.0), at(&headings, r.1)) {
            x[f * nh + h] = Some(r.2);
        }
    }
    let fix = "give every period at every heading (a full grid), each once";
    if rows.len() != x.len() || x.iter().any(Option::is_none) {
        let problem = format!(
            "{} rows for {} periods x {} headings: the table is not a full grid",
            rows.len(),
            omega.len(),
            nh
        );
        return Err(Error::input(path, "(rows)", problem, fix));
    }
    Ok(Excitation {
        omega,
        headings,
        x: x.into_iter().flatten().collect(),
    })
}

/// The CSV text of `table` (translations [m/m], rotations [rad/m]), each of `comments` a `#`
/// line above the header; rows by heading, then by increasing period; phases lead.
pub fn write(table: &Excitation, comments: &[String]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    for c in comments {
        let _ = writeln!(s, "# {c}");
    }
    let cols: Vec<String> = DOF_NAMES.iter().map(|d| format!("{d}_amp,{d}_phase")).collect();
    let _ = writeln!(s, "period,heading,{}", cols.join(","));
    let nh = table.headings.len();
    for (h, heading) in table.headings.iter().enumerate() {
        for f in (0..table.omega.len()).rev() {
            let x = &table.x[f * nh + h];
            let vals: Vec<String> = (0..6)
                .map(|d| {
                    let amp = if d < 3 { x[d].norm() } else { x[d].norm().to_degrees() };
                    format!("{amp:.9e},{:.6}", x[d].arg().to_degrees())
                })
                .collect();
            let _ = writeln!(s, "{:.9},{heading},{}", 2.0 * PI / table.omega[f], vals.join(","));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What is written reads back: amplitudes to 1e-9 relative, phases to 1e-6 deg.
    #[test]
    fn written_tables_read_back() {
        let t = Excitation {
            omega: vec![0.3, 0.6],
            headings: vec![0.0, 45.0],
            x: (0..4)
                .map(|k| std::array::from_fn(|d| Complex::from_polar(0.1 + k as f64 + d as f64, 0.2 * d as f64 - 0.5)))
                .collect(),
        };
        let dir = std::env::temp_dir().join(format!("vfmoor-rao-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("rao.csv");
        std::fs::write(&p, write(&t, &["a comment".into()])).unwrap();
        let back = read(&p, false).unwrap();
        assert_eq!(back.headings, t.headings);
        for (a, b) in back.x.iter().flatten().zip(t.x.iter().flatten()) {
            assert!((a - b).norm() < 1e-8 * b.norm());
        }
        let lag = read(&p, true).unwrap();
        assert!((lag.x[1][2] - t.x[1][2].conj()).norm() < 1e-8);
    }
}
