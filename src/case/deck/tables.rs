//! The tables of a deck read column by column, in the order of its format (MoorDyn-C
//! `readLineProps` and the POINTS and LINES readers of `source/MoorDyn2.cpp`; OpenFAST's
//! `MDIO_ReadInput` for v1):
//!
//! | table | v1 | v2 |
//! | --- | --- | --- |
//! | line types | Name Diam MassDen EA BA/-zeta Can Cat Cdn Cdt | TypeName Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx \[Cl dF cF\] |
//! | points | Node Type X Y Z M V FX FY FZ \[CdA CA\] | ID Attachment X Y Z Mass Volume \[FX FY FZ\] CdA Ca |
//! | lines | Line LineType UnstrLen NumSegs NodeAnch NodeFair \[Flags\] | ID LineType AttachA AttachB UnstrLen NumSegs \[Outputs\] |

use super::lex::{at, Row, Section};
use crate::Error;
use std::path::Path;

/// The deck's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    V1,
    V2,
}

const TYPE_V1: [&str; 9] = ["Name", "Diam", "MassDen", "EA", "BA/-zeta", "Can", "Cat", "Cdn", "Cdt"];
const TYPE_V2: [&str; 13] = [
    "TypeName", "Diam", "MassDen", "EA", "BA/-zeta", "EI", "Cd", "Ca", "CdAx", "CaAx", "Cl", "dF", "cF",
];

impl Version {
    /// The line-type columns read, in order.
    pub fn type_columns(self) -> &'static [&'static str] {
        match self {
            Version::V1 => &TYPE_V1,
            Version::V2 => &TYPE_V2[..10],
        }
    }
}

/// The format of a deck from its line-type table: by the header's column names where they are
/// one format's (v1: Can Cat Cdn Cdt; v2: EI, Cd Ca CdAx CaAx), else by the number of columns (v1
/// 9, v2 10 or more). Returns how it was told, for the notes.
pub fn version(types: &Section, path: &Path) -> Result<(Version, String), Error> {
    let labels: Vec<String> = types
        .labels
        .iter()
        .flat_map(|r| r.tokens.iter().map(|t| t.to_ascii_uppercase()))
        .collect();
    let has = |names: &[&str]| labels.iter().any(|l| names.contains(&l.as_str()));
    let v1 = has(&["CAN", "CAT", "CDN", "CDT"]);
    let v2 = has(&["EI", "CD", "CA", "CDAX", "CAAX"]);
    let line = types.labels.as_ref().map_or(types.line, |r| r.line);
    match (v1, v2) {
        (true, false) => Ok((
            Version::V1,
            format!("its line-type columns (line {line}) are v1's: Can Cat Cdn Cdt"),
        )),
        (false, true) => Ok((
            Version::V2,
            format!("its line-type columns (line {line}) are v2's: EI Cd Ca CdAx CaAx"),
        )),
        (true, true) => Err(at(
            path,
            line,
            "line-type columns",
            "name both v1's Can Cat Cdn Cdt and v2's EI/Cd/Ca/CdAx/CaAx: the column order is unclear",
            "use v2's TypeName Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx, or v1's Name Diam MassDen EA BA/-zeta Can \
             Cat Cdn Cdt, and label the header line so",
        )),
        (false, false) => match types.rows.first().map(|r| r.tokens.len()) {
            Some(9) => Ok((Version::V1, "its line types have v1's 9 columns".into())),
            _ => Ok((Version::V2, "its line types have v2's 10 or more columns".into())),
        },
    }
}

/// A number of the deck. MoorDyn reads C `atof` and Fortran list input, so `1.5D6` is a number too.
pub fn number(path: &Path, row: &Row, col: usize, name: &str, unit: &str) -> Result<f64, Error> {
    let tok = &row.tokens[col];
    let v = tok
        .parse::<f64>()
        .or_else(|_| tok.replace(['d', 'D'], "e").parse::<f64>())
        .map_err(|_| {
            at(
                path,
                row.line,
                name,
                format!("`{tok}` (column {}) is not a number", col + 1),
                format!("write {name} as a number{unit}, e.g. 1.0e3"),
            )
        })?;
    if !v.is_finite() {
        return Err(at(
            path,
            row.line,
            name,
            format!("`{tok}` (column {}) is not a finite number", col + 1),
            format!("give {name} as a finite number{unit}"),
        ));
    }
    Ok(v)
}

/// A whole number of the deck (an ID, a segment count); `20.0` is 20, as C `atoi` reads it.
pub fn whole(path: &Path, row: &Row, col: usize, name: &str) -> Result<i64, Error> {
    let v = number(path, row, col, name, "")?;
    if v.fract() != 0.0 || v.abs() > 1e15 {
        return Err(at(
            path,
            row.line,
            name,
            format!("`{}` (column {}) is not a whole number", row.tokens[col], col + 1),
            format!("write {name} as a whole number, e.g. 20"),
        ));
    }
    Ok(v as i64)
}

/// A row must hold at least `names.len()` columns.
pub fn columns(path: &Path, row: &Row, what: &str, names: &[&str]) -> Result<(), Error> {
    if row.tokens.len() >= names.len() {
        return Ok(());
    }
    Err(at(
        path,
        row.line,
        what,
        format!(
            "has {} column(s) where {} are needed ({})",
            row.tokens.len(),
            names.len(),
            names.join(" ")
        ),
        format!("give every column: {}", names.join(" ")),
    ))
}

/// A line type as written.
#[derive(Clone, Debug)]
pub struct LineTypeRow {
    pub line: usize,
    pub name: String,
    /// Diam, MassDen, EA, BA/-zeta, Cdn, Can, Cdt, Cat, in that order (the column names differ).
    pub values: [f64; 8],
    /// v2's EI and Cl (0 where absent).
    pub ei: f64,
    pub cl: f64,
}

/// The line-type table. A nonlinear stiffness (a table file or `EA|...` pairs) is refused.
pub fn line_types(sec: &Section, v: Version, path: &Path) -> Result<Vec<LineTypeRow>, Error> {
    let cols = v.type_columns();
    // Where Cdn, Can, Cdt, Cat sit.
    let hydro = match v {
        Version::V1 => [7, 5, 8, 6],
        Version::V2 => [6, 7, 8, 9],
    };
    let mut out = vec![];
    for row in &sec.rows {
        columns(path, row, "line type", cols)?;
        for (c, what) in [(3, "stiffness EA"), (4, "damping BA")] {
            let t = row.tokens[c].to_ascii_lowercase();
            let table = [".txt", ".dat", ".csv"].iter().any(|x| t.ends_with(x)) || t.contains(['/', '\\']);
            if t.contains('|') || (table && t.parse::<f64>().is_err()) {
                return Err(at(
                    path,
                    row.line,
                    cols[c],
                    format!(
                        "`{}` is a nonlinear or visco-elastic {what} (a table file or `|` pairs): vfmoor's lines are \
                         linear elastic with linear damping",
                        row.tokens[c]
                    ),
                    format!("give one {} as a number, the linear value", cols[c]),
                ));
            }
        }
        let mut values = [0.0; 8];
        for (k, c) in [1, 2, 3, 4].into_iter().chain(hydro).enumerate() {
            values[k] = number(path, row, c, cols[c], "")?;
        }
        let (ei, cl) = match v {
            Version::V1 => (0.0, 0.0),
            Version::V2 => (
                number(path, row, 5, "EI", " in N m^2")?,
                if row.tokens.len() > 10 {
                    number(path, row, 10, "Cl", "")?
                } else {
                    0.0
                },
            ),
        };
        out.push(LineTypeRow {
            line: row.line,
            name: row.tokens[0].clone(),
            values,
            ei,
            cl,
        });
    }
    Ok(out)
}

/// What a point is attached to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attach {
    Fixed,
    Coupled,
    Free,
    Body(i64),
}

/// A point as written.
#[derive(Clone, Debug)]
pub struct PointRow {
    pub line: usize,
    pub id: i64,
    pub attach: Attach,
    pub word: String,
    pub pos: [f64; 3],
    /// Mass, volume, FX, FY, FZ, CdA, Ca.
    pub extras: [f64; 7],
}

/// The leading letters of a word (upper case) and the digits after them.
pub fn split_word(w: &str) -> (String, String, String) {
    let letters: String = w.chars().take_while(|c| c.is_ascii_alphabetic()).collect();
    let rest = &w[letters.len()..];
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    let tail = rest[digits.len()..].to_ascii_uppercase();
    (letters.to_ascii_uppercase(), digits, tail)
}

fn attach(path: &Path, row: &Row) -> Result<Attach, Error> {
    let w = &row.tokens[1];
    let (letters, digits, _) = split_word(w);
    match letters.as_str() {
        "FIXED" | "FIX" | "ANCHOR" => Ok(Attach::Fixed),
        "COUPLED" | "CPLD" | "VESSEL" | "VES" | "FAIRLEAD" => Ok(Attach::Coupled),
        "FREE" | "CONNECT" | "CON" | "POINT" => Ok(Attach::Free),
        "BODY" if !digits.is_empty() => Ok(Attach::Body(digits.parse().unwrap_or(0))),
        _ => Err(at(
            path,
            row.line,
            "Attachment",
            format!("`{w}` is not a MoorDyn point type"),
            "use Fixed (an anchor) or Coupled (a fairlead on the platform; v1: Vessel)",
        )),
    }
}

/// The point table.
pub fn points(sec: &Section, v: Version, path: &Path) -> Result<Vec<PointRow>, Error> {
    let names: &[&str] = match v {
        Version::V1 => &["Node", "Type", "X", "Y", "Z", "M", "V", "FX", "FY", "FZ"],
        Version::V2 => &["ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "CdA", "Ca"],
    };
    let mut out: Vec<PointRow> = vec![];
    for row in &sec.rows {
        columns(path, row, "point", names)?;
        let id = whole(path, row, 0, names[0])?;
        let attach = attach(path, row)?;
        let mut pos = [0.0; 3];
        for (k, p) in pos.iter_mut().enumerate() {
            *p = number(path, row, 2 + k, ["X", "Y", "Z"][k], " in m")?;
        }
        // MoorDyn-C: with 12 columns or more the forces come before CdA and Ca.
        let forces = v == Version::V1 || row.tokens.len() >= 12;
        let cols: Vec<(usize, &str)> = if forces {
            vec![
                (5, "M"),
                (6, "V"),
                (7, "FX"),
                (8, "FY"),
                (9, "FZ"),
                (10, "CdA"),
                (11, "Ca"),
            ]
        } else {
            vec![
                (5, "M"),
                (6, "V"),
                (99, "FX"),
                (99, "FY"),
                (99, "FZ"),
                (7, "CdA"),
                (8, "Ca"),
            ]
        };
        let mut extras = [0.0; 7];
        for (k, (c, name)) in cols.into_iter().enumerate() {
            if c < row.tokens.len() {
                extras[k] = number(path, row, c, name, "")?;
            }
        }
        if let Some(o) = out.iter().find(|o| o.id == id) {
            return Err(at(
                path,
                row.line,
                names[0],
                format!("point {id} is defined twice (first on line {})", o.line),
                "number the points 1, 2, 3, ... once each",
            ));
        }
        out.push(PointRow {
            line: row.line,
            id,
            attach,
            word: row.tokens[1].clone(),
            pos,
            extras,
        });
    }
    Ok(out)
}

/// A line as written; `ends` are the point IDs of ends A and B (v1: anchor and fairlead).
#[derive(Clone, Debug)]
pub struct LineRow {
    pub line: usize,
    pub id: i64,
    pub type_name: String,
    pub ends: [i64; 2],
    pub length: f64,
    pub segments: i64,
    pub flags: Option<String>,
}

/// The v1 and v2 names of the line columns read, by meaning: ID, type, end A, end B, length,
/// segments.
pub fn line_columns(v: Version) -> [&'static str; 6] {
    match v {
        Version::V1 => ["Line", "LineType", "NodeAnch", "NodeFair", "UnstrLen", "NumSegs"],
        Version::V2 => ["ID", "LineType", "AttachA", "AttachB", "UnstrLen", "NumSegs"],
    }
}

/// A line end: a point ID, written `4`, `C4`, `Con4`, `P4` or `Point4`; rod ends (`R1A`) are refused.
fn end(path: &Path, row: &Row, col: usize, name: &str) -> Result<i64, Error> {
    let w = &row.tokens[col];
    let (letters, digits, tail) = split_word(w);
    let point = matches!(letters.as_str(), "" | "C" | "CON" | "P" | "POINT");
    if point && !digits.is_empty() && tail.is_empty() {
        return Ok(digits.parse().unwrap_or(-1));
    }
    if matches!(letters.as_str(), "R" | "ROD") {
        return Err(at(
            path,
            row.line,
            name,
            format!("`{w}` attaches the line to a rod end: vfmoor does not model rods"),
            "attach the line to a Fixed or Coupled point; rods need vfmoor's bodies and rods, which it does not have yet",
        ));
    }
    Err(at(
        path,
        row.line,
        name,
        format!("`{w}` is not a point ID"),
        "give the ID of a point of the POINTS section, e.g. 4",
    ))
}

/// The line table.
pub fn lines(sec: &Section, v: Version, path: &Path) -> Result<Vec<LineRow>, Error> {
    let names = line_columns(v);
    // Where end A, end B, the length and the segments sit.
    let at_cols = match v {
        Version::V1 => [4, 5, 2, 3],
        Version::V2 => [2, 3, 4, 5],
    };
    let mut out: Vec<LineRow> = vec![];
    for row in &sec.rows {
        columns(path, row, "line", &names)?;
        let id = whole(path, row, 0, names[0])?;
        let ends = [
            end(path, row, at_cols[0], names[2])?,
            end(path, row, at_cols[1], names[3])?,
        ];
        let length = number(path, row, at_cols[2], names[4], " in m")?;
        let segments = whole(path, row, at_cols[3], names[5])?;
        if let Some(o) = out.iter().find(|o| o.id == id) {
            return Err(at(
                path,
                row.line,
                names[0],
                format!("line {id} is defined twice (first on line {})", o.line),
                "number the lines 1, 2, 3, ... once each",
            ));
        }
        out.push(LineRow {
            line: row.line,
            id,
            type_name: row.tokens[1].clone(),
            ends,
            length,
            segments,
            flags: row.tokens.get(6).filter(|f| f.as_str() != "-").cloned(),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::lex::lex;
    use super::*;

    #[test]
    fn reads_v1_and_v2_columns_by_their_order() {
        let p = Path::new("d.dat");
        let v1 = "--- LINE DICTIONARY ---\nName Diam MassDen EA BA Can Cat Cdn Cdt\n(-)\nm 0.1 20 1e8 -0.8 1.0 0.2 1.6 0.05\n";
        let v2 = "--- LINE TYPES ---\nTypeName Diam MassDen EA BA EI Cd Ca CdAx CaAx\n(-)\nm 0.1 20 1e8 -0.8 0 1.6 1.0 0.05 0.2\n";
        for (text, want) in [(v1, Version::V1), (v2, Version::V2)] {
            let l = lex(text, p).unwrap();
            let (v, _) = version(&l.sections[0], p).unwrap();
            assert_eq!(v, want);
            let t = line_types(&l.sections[0], v, p).unwrap();
            // Cdn, Can, Cdt, Cat land in the same places from either order.
            assert_eq!(t[0].values, [0.1, 20.0, 1e8, -0.8, 1.6, 1.0, 0.05, 0.2]);
        }
        let row = Row {
            line: 7,
            tokens: vec!["1.5D3".into(), "x".into()],
        };
        assert_eq!(number(p, &row, 0, "EA", "").unwrap(), 1500.0);
        let e = number(p, &row, 1, "EA", "").unwrap_err().to_string();
        assert!(
            e.contains("line 7: EA") && e.contains("`x`") && e.contains("fix:"),
            "{e}"
        );
        assert_eq!(split_word("R12a"), ("R".into(), "12".into(), "A".into()));
    }
}
