//! Readers of WAMIT's numeric output files (`.1`, `.3`, `.4`, `.hst`, `.12d`, `.8`/`.9`), made
//! dimensional as WAMIT defines its outputs (WAMIT User Manual v7.4, chapter 3) and as OpenFAST
//! HydroDyn reads them (`modules/hydrodyn/src/WAMIT.f90`, `WAMIT2.f90`).
//!
//! Periods: WAMIT writes periods [s] in the first column(s); omega = 2 pi / PER. In `.1`, period
//! -1 is the zero-frequency limit and period 0 the infinite-frequency limit (added mass only).
//! Scales, with L = `ulen` (WAMIT's ULEN) and k, m by the DOF pair or DOF:
//! - added mass A = Ā ρ L^k, damping B = B̄ ρ L^k ω, k = 3, 4, 5 (force-force, mixed, moment-moment);
//! - excitation X = X̄ ρ g L^m, m = 2 forces, 3 moments (per unit wave amplitude);
//! - hydrostatics C = C̄ ρ g L^k, k = 2, 3, 4;
//! - second-order (drift) loads per square amplitude: q = q̄ ρ g L^m, m = 1 forces, 2 moments
//!   (WAMIT normalises them by ρ g A² L and ρ g A² L², so one L less than first order: HydroDyn's
//!   `Read_DataFile3D`/`Read_DataFile4D` use the exponent 1 for forces and 2 for moments).
//!
//! Text lines before the first numeric row are skipped as a header (WAMIT may write one in the
//! second-order files, and HydroDyn skips it too); after that every non-blank line must be a row.
//! One body only: DOF indices above 6 are refused.

use super::{DriftQtf, Excitation, Hydrostatics, Radiation};
use crate::Error;
use nalgebra::{Complex, Matrix6};
use std::f64::consts::PI;
use std::path::Path;

const FIX_FORMAT: &str = "give WAMIT's own output file, unchanged (numbers in columns, one row a line)";

/// One numeric row: its 1-based line number in the file and its numbers.
struct Row {
    line: usize,
    v: Vec<f64>,
}

/// The numeric rows of `path`, each with `min..=max` numbers (`columns` names them for the error).
fn read_rows(path: &Path, min: usize, max: usize, columns: &str) -> Result<Vec<Row>, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let parsed: Result<Vec<f64>, _> = line.split_whitespace().map(str::parse::<f64>).collect();
        let v = match parsed {
            Ok(v) => v,
            Err(_) if rows.is_empty() => continue, // a header line
            Err(_) => {
                let problem = format!("`{}` is not a row of numbers ({columns})", line.trim());
                return Err(Error::input(path, format!("line {n}"), problem, FIX_FORMAT));
            }
        };
        if v.len() < min || v.len() > max || v.iter().any(|x| !x.is_finite()) {
            let problem = format!("{} numbers where the columns are {columns} (all finite)", v.len());
            return Err(Error::input(path, format!("line {n}"), problem, FIX_FORMAT));
        }
        rows.push(Row { line: n, v });
    }
    if rows.is_empty() {
        let problem = format!("no rows of numbers ({columns})");
        return Err(Error::input(path, "line 1", problem, FIX_FORMAT));
    }
    Ok(rows)
}

/// The DOF index (1..=6) in column `col` of `row`, as a 0-based index.
fn dof(path: &Path, row: &Row, col: usize) -> Result<usize, Error> {
    let x = row.v[col];
    if x.fract() != 0.0 || !(1.0..=6.0).contains(&x) {
        let problem = format!("column {} is the DOF index, 1 to 6, not {x}", col + 1);
        let fix = "give the output of a one-body WAMIT run (modes 1 to 6)";
        return Err(Error::input(path, format!("line {}", row.line), problem, fix));
    }
    Ok(x as usize - 1)
}

/// Length exponent of a DOF pair's coefficient: `base` for two forces, +1 per moment.
fn pair_exponent(i: usize, j: usize, base: i32) -> i32 {
    base + i32::from(i >= 3) + i32::from(j >= 3)
}

/// The distinct values of `v`, increasing, merging those within 1e-9 relative.
fn grid(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
    v
}

/// Index of `x` in `grid` (as built by [`grid`]).
fn index(grid: &[f64], x: f64) -> usize {
    let i = grid.partition_point(|&g| g < x - 1e-9 * x.abs().max(1.0));
    i.min(grid.len() - 1)
}

/// Added mass and damping from a WAMIT `.1` file (columns PER I J Ā [B̄]), water density `rho`
/// [kg/m^3], WAMIT length scale `ulen` [m]. Entries the file lacks are zero. The file must hold
/// the zero- (PER = -1) and infinite-frequency (PER = 0) limits.
pub fn read_radiation(path: impl AsRef<Path>, ulen: f64, rho: f64) -> Result<Radiation, Error> {
    let path = path.as_ref();
    let rows = read_rows(path, 4, 5, "PER I J Abar [Bbar]")?;
    let periods = grid(rows.iter().filter(|r| r.v[0] > 0.0).map(|r| r.v[0]).collect());
    // Increasing frequency is decreasing period: index from the back.
    let n = periods.len();
    let omega: Vec<f64> = periods.iter().rev().map(|p| 2.0 * PI / p).collect();
    let (mut a, mut b) = (vec![Matrix6::zeros(); n], vec![Matrix6::zeros(); n]);
    let (mut a_zero, mut a_inf) = (None::<Matrix6<f64>>, None::<Matrix6<f64>>);
    for r in &rows {
        let (i, j) = (dof(path, r, 1)?, dof(path, r, 2)?);
        let scale = rho * ulen.powi(pair_exponent(i, j, 3));
        let per = r.v[0];
        if per == -1.0 || per == 0.0 {
            let m = if per == 0.0 { &mut a_inf } else { &mut a_zero };
            m.get_or_insert_with(Matrix6::zeros)[(i, j)] = r.v[3] * scale;
        } else if per > 0.0 {
            let Some(&bbar) = r.v.get(4) else {
                let problem = "a finite period needs both Abar and Bbar (5 columns)";
                return Err(Error::input(path, format!("line {}", r.line), problem, FIX_FORMAT));
            };
            let k = n - 1 - index(&periods, per);
            a[k][(i, j)] = r.v[3] * scale;
            b[k][(i, j)] = bbar * scale * omega[k];
        } else {
            let problem = format!("period {per}: WAMIT periods are positive, or -1 and 0 for the limits");
            return Err(Error::input(path, format!("line {}", r.line), problem, FIX_FORMAT));
        }
    }
    let limit = |m: Option<Matrix6<f64>>, per: &str, what: &str| {
        m.ok_or_else(|| {
            let problem = format!("the {what} added mass (period {per}) is missing");
            let fix =
                "run WAMIT with the zero and infinite periods among its periods (PER = -1 and 0 in the .pot file)";
            Error::input(path, format!("period {per}"), problem, fix)
        })
    };
    Ok(Radiation {
        omega,
        added_mass: a,
        damping: b,
        a_inf: limit(a_inf, "0", "infinite-frequency")?,
        a_zero: limit(a_zero, "-1", "zero-frequency")?,
    })
}

/// First-order excitation from a WAMIT `.3` file (columns PER BETA I Mod Pha Re Im; Re and Im
/// are used), water density `rho` [kg/m^3], gravity `g` [m/s^2], length scale `ulen` [m].
/// Frequencies and headings come out increasing; every (period, heading) pair must be present,
/// DOFs the file lacks are zero. Rows at periods -1 and 0 (limits WAMIT does not compute for
/// diffraction) are skipped.
pub fn read_excitation(path: impl AsRef<Path>, ulen: f64, rho: f64, g: f64) -> Result<Excitation, Error> {
    read_transfer(path.as_ref(), |i| rho * g * ulen.powi(if i < 3 { 2 } else { 3 }))
}

/// Motion RAOs from a WAMIT `.4` file (the same columns as `.3`), length scale `ulen` [m]:
/// WAMIT writes translations per unit wave amplitude and rotations per A / L, so translations
/// come out in m/m and rotations in rad/m (WAMIT User Manual v7.4, section 4.4).
pub fn read_motion_rao(path: impl AsRef<Path>, ulen: f64) -> Result<Excitation, Error> {
    read_transfer(path.as_ref(), |i| if i < 3 { 1.0 } else { 1.0 / ulen })
}

/// A table of PER BETA I Mod Pha Re Im rows, each DOF `i`'s Re + i Im times `scale(i)`.
fn read_transfer(path: &Path, scale: impl Fn(usize) -> f64) -> Result<Excitation, Error> {
    let rows: Vec<Row> = read_rows(path, 7, 7, "PER BETA I Mod Pha Re Im")?
        .into_iter()
        .filter(|r| r.v[0] > 0.0)
        .collect();
    if rows.is_empty() {
        let problem = "no rows at a positive period".to_string();
        return Err(Error::input(path, "line 1", problem, FIX_FORMAT));
    }
    let periods = grid(rows.iter().map(|r| r.v[0]).collect());
    let headings = grid(rows.iter().map(|r| r.v[1]).collect());
    let (np, nh) = (periods.len(), headings.len());
    let mut x = vec![[Complex::new(0.0, 0.0); 6]; np * nh];
    let mut seen = vec![false; np * nh];
    for r in &rows {
        let i = dof(path, r, 2)?;
        let k = (np - 1 - index(&periods, r.v[0])) * nh + index(&headings, r.v[1]);
        x[k][i] = Complex::new(r.v[5], r.v[6]) * scale(i);
        seen[k] = true;
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        let (per, beta) = (periods[np - 1 - k / nh], headings[k % nh]);
        let problem = format!("no rows for period {per} s at heading {beta} deg: the table must be complete");
        return Err(Error::input(path, format!("period {per}"), problem, FIX_FORMAT));
    }
    Ok(Excitation {
        omega: periods.iter().rev().map(|p| 2.0 * PI / p).collect(),
        headings,
        x,
    })
}

/// Hydrostatic restoring from a WAMIT `.hst` file (columns I J C̄), water density `rho`
/// [kg/m^3], gravity `g` [m/s^2], length scale `ulen` [m]. Entries the file lacks are zero.
pub fn read_hydrostatics(path: impl AsRef<Path>, ulen: f64, rho: f64, g: f64) -> Result<Hydrostatics, Error> {
    let path = path.as_ref();
    let mut c = Matrix6::zeros();
    for r in read_rows(path, 3, 3, "I J Cbar")? {
        let (i, j) = (dof(path, &r, 0)?, dof(path, &r, 1)?);
        c[(i, j)] = r.v[2] * rho * g * ulen.powi(pair_exponent(i, j, 2));
    }
    Ok(Hydrostatics { c })
}

/// The diagonal (PER_i = PER_j, BETA_i = BETA_j) of the difference-frequency QTF from a WAMIT
/// `.12d` file (columns PER_i PER_j BETA_i BETA_j I Mod Pha Re Im; Re is used, the diagonal being
/// real), dimensional per square amplitude (see [`DriftQtf`] for the convention).
pub fn read_drift_12d(path: impl AsRef<Path>, ulen: f64, rho: f64, g: f64) -> Result<DriftQtf, Error> {
    let path = path.as_ref();
    let rows = read_rows(path, 9, 9, "PER_i PER_j BETA_i BETA_j I Mod Pha Re Im")?;
    // Columns of a diagonal row: (PER, BETA, I, Re) at (0, 2, 4, 7).
    let diag = rows
        .into_iter()
        .filter(|r| same(r.v[0], r.v[1]) && same(r.v[2], r.v[3]))
        .map(|r| Row {
            line: r.line,
            v: vec![r.v[0], r.v[2], r.v[4], r.v[7]],
        })
        .collect();
    drift_table(path, diag, ulen, rho, g)
}

/// Mean drift loads from a WAMIT `.8` (momentum) or `.9` (pressure integration) file (columns
/// PER BETA_i BETA_j I Mod Pha Re Im), the unidirectional entries BETA_i = BETA_j, dimensional
/// per square amplitude (see [`DriftQtf`]). `.8` holds surge, sway and yaw only; the other DOFs
/// are zero.
pub fn read_drift_mean(path: impl AsRef<Path>, ulen: f64, rho: f64, g: f64) -> Result<DriftQtf, Error> {
    let path = path.as_ref();
    let rows = read_rows(path, 8, 8, "PER BETA_i BETA_j I Mod Pha Re Im")?;
    let diag = rows
        .into_iter()
        .filter(|r| same(r.v[1], r.v[2]))
        .map(|r| Row {
            line: r.line,
            v: vec![r.v[0], r.v[1], r.v[3], r.v[6]],
        })
        .collect();
    drift_table(path, diag, ulen, rho, g)
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

/// The drift table from rows (PER, BETA, I, Re): a complete grid of positive periods and
/// headings, dimensional with ρ g L (forces) and ρ g L² (moments).
fn drift_table(path: &Path, rows: Vec<Row>, ulen: f64, rho: f64, g: f64) -> Result<DriftQtf, Error> {
    if let Some(r) = rows.iter().find(|r| r.v[0] <= 0.0) {
        let problem = format!("period {}: drift loads are given at positive periods", r.v[0]);
        return Err(Error::input(path, format!("line {}", r.line), problem, FIX_FORMAT));
    }
    if rows.is_empty() {
        let problem = "no diagonal rows (equal periods and equal headings)";
        return Err(Error::input(path, "line 1", problem, FIX_FORMAT));
    }
    let periods = grid(rows.iter().map(|r| r.v[0]).collect());
    let headings = grid(rows.iter().map(|r| r.v[1]).collect());
    let (np, nh) = (periods.len(), headings.len());
    let mut q = vec![[0.0; 6]; np * nh];
    let mut seen = vec![false; np * nh];
    for r in &rows {
        let i = dof(path, r, 2)?;
        let k = (np - 1 - index(&periods, r.v[0])) * nh + index(&headings, r.v[1]);
        q[k][i] = r.v[3] * rho * g * ulen.powi(if i < 3 { 1 } else { 2 });
        seen[k] = true;
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        let (per, beta) = (periods[np - 1 - k / nh], headings[k % nh]);
        let problem = format!("no diagonal rows for period {per} s at heading {beta} deg: the table must be complete");
        return Err(Error::input(path, format!("period {per}"), problem, FIX_FORMAT));
    }
    Ok(DriftQtf {
        omega: periods.iter().rev().map(|p| 2.0 * PI / p).collect(),
        headings,
        q,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn file(text: &str) -> tempfile::NamedTempFile {
        let mut f = tempfile::NamedTempFile::new().unwrap();
        f.write_all(text.as_bytes()).unwrap();
        f
    }

    fn message(e: Error) -> String {
        let m = e.to_string();
        println!("{m}");
        m
    }

    #[test]
    fn bad_files_are_errors_that_name_the_line() {
        let one = " -1 1 1 1.0\n 0 1 1 2.0\n 10.0 1 1 3.0 4.0\n";
        assert!(read_radiation(file(one).path(), 1.0, 1025.0).is_ok());
        // Garbage after the data began, a truncated row, a DOF out of range, a NaN.
        for (text, line) in [
            (format!("{one} 5.0 1 1 garbage 1.0\n"), "line 4"),
            (format!("{one} 5.0 1\n"), "line 4"),
            (format!("{one} 5.0 7 1 1.0 1.0\n"), "line 4"),
            (format!("{one}\n 5.0 1 1 NaN 1.0\n"), "line 5"),
        ] {
            let m = message(read_radiation(file(&text).path(), 1.0, 1025.0).unwrap_err());
            assert!(m.contains(line), "{m}");
        }
        for text in ["", "not a WAMIT file\n", "1 2\n3 4 5\n"] {
            assert!(read_excitation(file(text).path(), 1.0, 1025.0, 9.8).is_err());
            assert!(read_drift_12d(file(text).path(), 1.0, 1025.0, 9.8).is_err());
            assert!(read_drift_mean(file(text).path(), 1.0, 1025.0, 9.8).is_err());
            assert!(read_hydrostatics(file(text).path(), 1.0, 1025.0, 9.8).is_err());
        }
        // Binary noise never panics.
        let noise: String = (0..2000u32)
            .map(|i| char::from_u32(32 + (i * 7919) % 90).unwrap())
            .collect();
        assert!(read_drift_12d(file(&noise).path(), 1.0, 1025.0, 9.8).is_err());
    }

    #[test]
    fn missing_limits_and_files_are_named() {
        let m = message(read_radiation(file(" 0 1 1 2.0\n 10.0 1 1 3.0 4.0\n").path(), 1.0, 1.0).unwrap_err());
        assert!(m.contains("period -1") && m.contains("zero-frequency"), "{m}");
        let m = message(read_radiation(file(" -1 1 1 2.0\n 10.0 1 1 3.0 4.0\n").path(), 1.0, 1.0).unwrap_err());
        assert!(m.contains("period 0") && m.contains("infinite-frequency"), "{m}");
        let m = message(read_excitation("/nonexistent/x.3", 1.0, 1.0, 1.0).unwrap_err());
        assert!(m.contains("/nonexistent/x.3"), "{m}");
        // A (period, heading) pair without rows.
        let three = " 10 0 1 1 0 1 0\n 10 30 1 1 0 1 0\n 5 0 1 1 0 1 0\n";
        let m = message(read_excitation(file(three).path(), 1.0, 1.0, 1.0).unwrap_err());
        assert!(m.contains("period 5") && m.contains("heading 30"), "{m}");
    }

    #[test]
    fn scales_follow_the_dof_pair() {
        // With L = 2, rho = 3, g = 5 each exponent shows as a power of 2 (closed form).
        let one = " -1 1 1 1\n 0 4 4 1\n 3.0 1 5 1 1\n";
        let r = read_radiation(file(one).path(), 2.0, 3.0).unwrap();
        let w = 2.0 * PI / 3.0;
        assert_eq!((r.a_zero[(0, 0)], r.a_inf[(3, 3)]), (3.0 * 8.0, 3.0 * 32.0));
        assert_eq!(
            (r.added_mass[0][(0, 4)], r.damping[0][(0, 4)]),
            (3.0 * 16.0, 3.0 * 16.0 * w)
        );
        let c = read_hydrostatics(file(" 3 3 1\n 3 5 1\n 5 5 1\n").path(), 2.0, 3.0, 5.0)
            .unwrap()
            .c;
        assert_eq!((c[(2, 2)], c[(2, 4)], c[(4, 4)]), (15.0 * 4.0, 15.0 * 8.0, 15.0 * 16.0));
        let x = read_excitation(file(" 3 0 1 1 0 1 2\n 3 0 5 1 0 1 2\n").path(), 2.0, 3.0, 5.0).unwrap();
        assert_eq!(
            (x.x[0][0], x.x[0][4]),
            (Complex::new(60.0, 120.0), Complex::new(120.0, 240.0))
        );
        let d = " 3 3 0 0 1 1 0 1 0\n 3 3 0 0 5 1 0 1 0\n 3 2 0 0 1 9 0 9 0\n";
        let q = read_drift_12d(file(d).path(), 2.0, 3.0, 5.0).unwrap();
        assert_eq!((q.omega.len(), q.q[0][0], q.q[0][4]), (1, 30.0, 60.0));
        // A .8 file: surge, sway and yaw only, the unidirectional rows kept, sorted by frequency.
        let eight = " 10 0 0 1 1 0 1 0\n 10 0 0 6 1 0 2 0\n 10 0 30 1 1 0 9 0\n 5 0 0 2 1 0 -3 0\n";
        let m = read_drift_mean(file(eight).path(), 2.0, 3.0, 5.0).unwrap();
        assert_eq!(
            (m.omega, m.headings),
            (vec![2.0 * PI / 10.0, 2.0 * PI / 5.0], vec![0.0])
        );
        assert_eq!((m.q[0][0], m.q[0][5], m.q[1][1], m.q[1][2]), (30.0, 120.0, -90.0, 0.0));
    }
}
