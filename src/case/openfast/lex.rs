//! OpenFAST's input-file format: a `value  Key  - description` line per input (several values
//! before the key for a list or a matrix row), and tables of a header line of column names, a
//! line of units and one row per entry, counted by a key before them (`44  NJoints`). Values are
//! whitespace- or comma-separated, strings may be quoted, and the names compare without case, as
//! OpenFAST's own parser (`modules/nwtc-library/src/NWTC_IO.f90`, `ParseVar`) compares them.
//!
//! A key is looked up by its name, not by its line: vfmoor reads every version's layout the same
//! way, where OpenFAST reads each version's lines in their order.

use crate::Error;
use std::path::{Path, PathBuf};

/// One line of a file: its 1-based number and its tokens.
#[derive(Clone, Debug)]
pub struct Line {
    pub number: usize,
    pub tokens: Vec<String>,
}

/// An OpenFAST input file, cut into tokens.
#[derive(Clone, Debug)]
pub struct Source {
    /// The file as the messages name it.
    pub path: PathBuf,
    /// What the written case's comments call it (`ED`, `HD`, `fst`).
    pub label: String,
    pub lines: Vec<Line>,
}

/// The tokens of a line: quoted strings whole (quotes kept), the rest split at whitespace and
/// commas.
pub fn tokens(line: &str) -> Vec<String> {
    let mut out = vec![];
    let mut cur = String::new();
    let mut quoted = false;
    for ch in line.chars() {
        match ch {
            '"' => {
                cur.push(ch);
                if quoted {
                    out.push(std::mem::take(&mut cur));
                }
                quoted = !quoted;
            }
            c if quoted => cur.push(c),
            c if c.is_whitespace() || c == ',' => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// Whether a token ends the values of a line: the description's dash, or a comment.
fn ends_values(t: &str) -> bool {
    t == "-" || t == "–" || t.starts_with('!')
}

/// The error of an input: the key names its line and name.
pub fn at(file: &Path, line: usize, key: &str, problem: impl Into<String>, fix: impl Into<String>) -> Error {
    Error::input(file, format!("line {line}: {key}"), problem, fix)
}

/// A number as OpenFAST writes one (Fortran's `1.0D+03` included); finite only.
pub fn number(t: &str) -> Option<f64> {
    let t = t.trim_matches('"');
    let v: f64 = t.replace(['D', 'd'], "E").parse().ok()?;
    v.is_finite().then_some(v)
}

impl Source {
    /// `text` read from `path`, named `label` in the written case's comments.
    pub fn parse(text: &str, path: &Path, label: &str) -> Source {
        Source {
            path: path.to_path_buf(),
            label: label.to_string(),
            lines: text
                .lines()
                .enumerate()
                .map(|(i, l)| Line {
                    number: i + 1,
                    tokens: tokens(l),
                })
                .collect(),
        }
    }

    /// The file that input `by` names, relative to the directory of the file holding `by` (as
    /// OpenFAST takes a relative path), labelled `label`.
    pub fn read_named(by: &Val, label: &str) -> Result<Source, Error> {
        let (text, path) = read_text(by)?;
        Ok(Source::parse(&text, &path, label))
    }

    /// The input `key`: the first line with `key` after its values (before any description);
    /// section lines (`---- FURLING ----`) give none.
    pub fn find(&self, key: &str) -> Option<Val<'_>> {
        for (i, l) in self.lines.iter().enumerate() {
            let t = &l.tokens;
            if t.first().is_some_and(|f| f.starts_with("--")) {
                continue;
            }
            for k in 1..t.len() {
                if ends_values(&t[k - 1]) {
                    break;
                }
                if t[k].eq_ignore_ascii_case(key) {
                    return Some(Val {
                        src: self,
                        index: i,
                        key: t[k].clone(),
                        values: t[..k].to_vec(),
                    });
                }
            }
        }
        None
    }

    /// The input `key`, which must be there.
    pub fn get(&self, key: &str) -> Result<Val<'_>, Error> {
        self.find(key).ok_or_else(|| {
            Error::input(
                &self.path,
                key,
                "is missing (no line gives a value before this name)",
                format!("add the line `VALUE  {key}  - ...` as OpenFAST's template of this file has it"),
            )
        })
    }

    /// The line at `index` and those after it.
    pub fn from_index(&self, index: usize) -> &[Line] {
        &self.lines[index.min(self.lines.len())..]
    }

    /// The first line whose first token is `name` (a table's header), from line index `from` on.
    pub fn header(&self, name: &str, from: usize) -> Option<usize> {
        (from..self.lines.len()).find(|&i| {
            self.lines[i]
                .tokens
                .first()
                .is_some_and(|t| t.eq_ignore_ascii_case(name))
        })
    }
}

/// The text and path of the file that input `by` names (relative to the folder of its file; the
/// path's `..` resolved in its text, as messages name it).
pub fn read_text(by: &Val) -> Result<(String, PathBuf), Error> {
    let path = super::writer::normal(&by.path()?);
    let text = std::fs::read_to_string(&path).map_err(|e| {
        let dir = by.dir();
        let dir = if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            &dir
        };
        by.err(
            format!("= {}: cannot read {}: {e}", by.raw(), path.display()),
            format!(
                "give the path of the file, relative to {} (the folder of the file naming it), as OpenFAST takes it",
                dir.display()
            ),
        )
    })?;
    Ok((text, path))
}

/// An input: the line that gives it, its name as written and its values.
#[derive(Clone, Debug)]
pub struct Val<'a> {
    pub src: &'a Source,
    /// The index of its line in `src.lines`.
    pub index: usize,
    pub key: String,
    pub values: Vec<String>,
}

impl Val<'_> {
    /// Its 1-based line number.
    pub fn line(&self) -> usize {
        self.src.lines[self.index].number
    }

    /// The error of this input.
    pub fn err(&self, problem: impl Into<String>, fix: impl Into<String>) -> Error {
        at(&self.src.path, self.line(), &self.key, problem, fix)
    }

    /// Where the written case's comment says it came from: `ED line 80 PtfmMass`.
    pub fn from(&self) -> String {
        format!("{} line {} {}", self.src.label, self.line(), self.key)
    }

    /// The first value as written.
    pub fn raw(&self) -> &str {
        &self.values[0]
    }

    /// The first value without its quotes.
    pub fn text(&self) -> &str {
        self.raw().trim_matches('"')
    }

    /// Whether the value is OpenFAST's `DEFAULT` (any case, quoted or not).
    pub fn is_default(&self) -> bool {
        self.text().eq_ignore_ascii_case("default")
    }

    /// The first value as a number.
    pub fn f64(&self) -> Result<f64, Error> {
        number(self.raw()).ok_or_else(|| self.err(format!("= {} is not a finite number", self.raw()), "give a number"))
    }

    /// The first value as a number, or `None` for `DEFAULT`.
    pub fn f64_or_default(&self) -> Result<Option<f64>, Error> {
        if self.is_default() {
            return Ok(None);
        }
        self.f64().map(Some)
    }

    /// The first value as a whole number.
    pub fn int(&self) -> Result<i64, Error> {
        let v = self.f64()?;
        if v.fract() != 0.0 || v.abs() > 1e15 {
            return Err(self.err(format!("= {} is not a whole number", self.raw()), "give a whole number"));
        }
        Ok(v as i64)
    }

    /// A count of table rows: a whole number from 0 to 100,000.
    pub fn count(&self) -> Result<usize, Error> {
        let n = self.int()?;
        if !(0..=100_000).contains(&n) {
            return Err(self.err(format!("= {n} is not a count"), "give the number of rows, 0 or more"));
        }
        Ok(n as usize)
    }

    /// The first value as a flag (`True`, `F`, `.true.`, any case).
    pub fn flag(&self) -> Result<bool, Error> {
        flag(self.text()).ok_or_else(|| self.err(format!("= {} is not a flag", self.raw()), "give True or False"))
    }

    /// The first `n` values as numbers.
    pub fn numbers(&self, n: usize) -> Result<Vec<f64>, Error> {
        if self.values.len() < n {
            return Err(self.err(
                format!("has {} value(s) before its name", self.values.len()),
                format!("give {n} numbers"),
            ));
        }
        self.values[..n]
            .iter()
            .map(|t| number(t).ok_or_else(|| self.err(format!("holds {t}, not a finite number"), "give numbers")))
            .collect()
    }

    /// The folder of the file holding this input: where OpenFAST takes its relative paths from.
    pub fn dir(&self) -> PathBuf {
        self.src.path.parent().unwrap_or(Path::new("")).to_path_buf()
    }

    /// The path this input names, relative to the folder of its file.
    pub fn path(&self) -> Result<PathBuf, Error> {
        let name = self.text();
        if name.is_empty() || ["none", "unused"].iter().any(|u| name.eq_ignore_ascii_case(u)) {
            return Err(self.err(
                format!("= {}: names no file", self.raw()),
                "give the path of the file, in quotes",
            ));
        }
        Ok(self.dir().join(name))
    }
}

/// A flag as Fortran reads one.
pub fn flag(t: &str) -> Option<bool> {
    match t.trim_matches('.').to_ascii_lowercase().as_str() {
        "true" | "t" => Some(true),
        "false" | "f" => Some(false),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_key_is_the_first_name_after_the_values() {
        let s = Source::parse(
            "---- WAVEMOD ----\n  \"default\"  MSL2SWL  - offset [unused when WaveMod = 6]\n  2  WaveMod  - model\n\
             \"a b.dat\"  EDFile - name\n 5,  9, 13   BldGagNd - list\n",
            Path::new("hd.dat"),
            "HD",
        );
        // WaveMod in MSL2SWL's description is not MSL2SWL's key.
        let w = s.get("wavemod").unwrap();
        assert_eq!((w.line(), w.int().unwrap()), (3, 2));
        assert!(s.get("MSL2SWL").unwrap().is_default());
        assert_eq!(s.get("EDFile").unwrap().text(), "a b.dat");
        assert_eq!(s.get("BldGagNd").unwrap().numbers(3).unwrap(), vec![5.0, 9.0, 13.0]);
        assert_eq!(number("1.5D+03"), Some(1500.0));
        assert_eq!(number("nan"), None);
        let e = s.get("NoSuchKey").unwrap_err().to_string();
        assert!(e.contains("hd.dat") && e.contains("NoSuchKey"), "{e}");
    }
}
