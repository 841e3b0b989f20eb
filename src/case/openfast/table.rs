//! OpenFAST's tables: a header line of column names, a line of units, then the rows, as many as
//! a count input before them says (`44  NJoints`). Columns are read by their names, so that the
//! layouts of several OpenFAST versions (HydroDyn's members gained `MHstLMod`, its coefficient
//! tables `Cb` columns) read alike.

use super::lex::{at, flag, number, Line, Source, Val};
use crate::Error;

/// A table of a file.
#[derive(Clone, Debug)]
pub struct Table<'a> {
    src: &'a Source,
    /// The column names of its header line.
    names: Vec<String>,
    header_line: usize,
    rows: Vec<&'a Line>,
}

/// A row's tokens without a trailing `!` comment.
fn cells(l: &Line) -> &[String] {
    let end = l
        .tokens
        .iter()
        .position(|t| t.starts_with('!'))
        .unwrap_or(l.tokens.len());
    &l.tokens[..end]
}

impl<'a> Table<'a> {
    /// The table that `count` counts: the header line starting with `first` after it, its units
    /// line, then `count` rows.
    pub fn counted(src: &'a Source, count: &Val, first: &str) -> Result<Table<'a>, Error> {
        let n = count.count()?;
        Table::at_header(src, first, n, count.index + 1).map_err(|e| match e {
            Error::Input { problem, .. } => count.err(
                problem,
                format!("give the header line `{first} ...`, its units line and {n} row(s) after this line"),
            ),
            e => e,
        })
    }

    /// The table whose header line starts with `first` (searched from line index `from` on), with
    /// `n` rows after its units line.
    pub fn at_header(src: &'a Source, first: &str, n: usize, from: usize) -> Result<Table<'a>, Error> {
        let h = src.header(first, from).ok_or_else(|| {
            Error::input(
                &src.path,
                first,
                format!("no table header line starting with `{first}`"),
                "give the table with its header line, as OpenFAST's template has it",
            )
        })?;
        let header = &src.lines[h];
        let names: Vec<String> = header
            .tokens
            .iter()
            .take_while(|t| !t.starts_with(['[', '!', '(']))
            .cloned()
            .collect();
        let rows: Vec<&Line> = src
            .from_index(h + 2)
            .iter()
            .filter(|l| !cells(l).is_empty())
            .take(n)
            .collect();
        if rows.len() < n {
            return Err(at(
                &src.path,
                header.number,
                first,
                format!("the file ends after {} of the table's {n} rows", rows.len()),
                format!("give {n} rows after the header and units lines"),
            ));
        }
        Ok(Table {
            src,
            names,
            header_line: header.number,
            rows,
        })
    }

    pub fn len(&self) -> usize {
        self.rows.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Whether the header names column `name`.
    pub fn has(&self, name: &str) -> bool {
        self.names.iter().any(|n| n.eq_ignore_ascii_case(name))
    }

    /// The 1-based line number of row `r`.
    pub fn line(&self, r: usize) -> usize {
        self.rows[r].number
    }

    /// Where the written case's comment says a value of row `r` came from.
    pub fn from(&self, r: usize, what: &str) -> String {
        format!("{} line {} {what}", self.src.label, self.line(r))
    }

    /// The error of column `name` in row `r`.
    pub fn err(&self, r: usize, name: &str, problem: impl Into<String>, fix: impl Into<String>) -> Error {
        at(&self.src.path, self.line(r), name, problem, fix)
    }

    /// The cell of column `name` in row `r`.
    pub fn cell(&self, r: usize, name: &str) -> Result<&str, Error> {
        let c = self
            .names
            .iter()
            .position(|n| n.eq_ignore_ascii_case(name))
            .ok_or_else(|| {
                at(
                    &self.src.path,
                    self.header_line,
                    name,
                    format!(
                        "the table's header has no column `{name}` (it has {})",
                        self.names.join(", ")
                    ),
                    "give the header line of this OpenFAST version's template",
                )
            })?;
        cells(self.rows[r]).get(c).map(String::as_str).ok_or_else(|| {
            self.err(
                r,
                name,
                format!(
                    "the row has {} value(s), too few to reach this column",
                    cells(self.rows[r]).len()
                ),
                format!("give a value in every column ({})", self.names.join(", ")),
            )
        })
    }

    /// Column `name` of row `r` as a number.
    pub fn num(&self, r: usize, name: &str) -> Result<f64, Error> {
        let t = self.cell(r, name)?;
        number(t).ok_or_else(|| self.err(r, name, format!("= {t} is not a finite number"), "give a number"))
    }

    /// Column `name` of row `r` as a whole number (an ID).
    pub fn int(&self, r: usize, name: &str) -> Result<i64, Error> {
        let v = self.num(r, name)?;
        if v.fract() != 0.0 || v.abs() > 1e15 {
            return Err(self.err(r, name, format!("= {v} is not a whole number"), "give a whole number"));
        }
        Ok(v as i64)
    }

    /// Column `name` of row `r` as a flag (`TRUE`, `F`; HydroDyn's PropPot).
    pub fn flag(&self, r: usize, name: &str) -> Result<bool, Error> {
        let t = self.cell(r, name)?;
        flag(t).ok_or_else(|| self.err(r, name, format!("= {t} is not a flag"), "give TRUE or FALSE"))
    }

    /// The row whose column `id` is `value`.
    pub fn row_of(&self, id: &str, value: i64) -> Result<Option<usize>, Error> {
        for r in 0..self.len() {
            if self.int(r, id)? == value {
                return Ok(Some(r));
            }
        }
        Ok(None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn columns_are_read_by_their_names() {
        let s = Source::parse(
            "2   NJoints  - joints\nJointID  Jointxi  Jointzi  JointAxID  [a note]\n (-) (m) (m) (-)\n\
             1  0.0  -20.0  1  ! keel\n\n 2  0.0  10.0  2\n",
            Path::new("hd.dat"),
            "HD",
        );
        let t = Table::counted(&s, &s.get("NJoints").unwrap(), "JointID").unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!(t.num(0, "jointzi").unwrap(), -20.0);
        assert_eq!((t.line(1), t.int(1, "JointAxID").unwrap()), (6, 2));
        assert_eq!(t.row_of("JointID", 2).unwrap(), Some(1));
        let e = t.num(0, "Jointyi").unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("no column"), "{e}");
        let short = Source::parse("3 NJoints\nJointID Jointxi\n(-) (m)\n1 0\n", Path::new("x"), "HD");
        let e = Table::counted(&short, &short.get("NJoints").unwrap(), "JointID").unwrap_err();
        assert!(e.to_string().contains("ends after 1"), "{e}");
    }
}
