//! A MoorDyn deck cut into its sections and rows, each row with its line number, the way
//! MoorDyn's own readers cut it (MoorDyn-C `source/MoorDyn2.cpp` `findStartOfSection`, OpenFAST's
//! `modules/moordyn/src/MoorDyn_IO.f90`): a line holding `---` starts a section, named by the
//! words between its dashes (case-insensitive, several spellings each); a table section skips its
//! two header lines (column names, units), and the FAST v8 count line (`3 NLines`) before them;
//! `!`, `#` and `%` start a comment.

use crate::Error;
use std::path::Path;

/// One data row: its 1-based line number and its whitespace-separated tokens.
#[derive(Clone, Debug)]
pub struct Row {
    pub line: usize,
    pub tokens: Vec<String>,
}

/// The sections vfmoor knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    LineTypes,
    RodTypes,
    Bodies,
    Points,
    Rods,
    Lines,
    Failure,
    Control,
    ExternalLoads,
    Options,
    Outputs,
}

/// Section names as MoorDyn-C v2 and OpenFAST's MoorDyn (v1 and v2) spell them, the more specific
/// first: a section header names one of them.
const NAMES: &[(&str, Kind)] = &[
    ("LINE DICTIONARY", Kind::LineTypes),
    ("LINE TYPES", Kind::LineTypes),
    ("ROD DICTIONARY", Kind::RodTypes),
    ("ROD TYPES", Kind::RodTypes),
    ("BODIES", Kind::Bodies),
    ("BODY LIST", Kind::Bodies),
    ("BODY PROPERTIES", Kind::Bodies),
    ("POINTS", Kind::Points),
    ("POINT LIST", Kind::Points),
    ("POINT PROPERTIES", Kind::Points),
    ("CONNECTION PROPERTIES", Kind::Points),
    ("NODE PROPERTIES", Kind::Points),
    ("RODS", Kind::Rods),
    ("ROD LIST", Kind::Rods),
    ("ROD PROPERTIES", Kind::Rods),
    ("LINES", Kind::Lines),
    ("LINE LIST", Kind::Lines),
    ("LINE PROPERTIES", Kind::Lines),
    ("FAILURE", Kind::Failure),
    ("CONTROL", Kind::Control),
    ("EXTERNAL LOADS", Kind::ExternalLoads),
    ("OPTIONS", Kind::Options),
    ("OUTPUT", Kind::Outputs),
];

impl Kind {
    /// The v2 name, for messages.
    pub fn title(self) -> &'static str {
        match self {
            Kind::LineTypes => "LINE TYPES",
            Kind::RodTypes => "ROD TYPES",
            Kind::Bodies => "BODIES",
            Kind::Points => "POINTS",
            Kind::Rods => "RODS",
            Kind::Lines => "LINES",
            Kind::Failure => "FAILURE",
            Kind::Control => "CONTROL",
            Kind::ExternalLoads => "EXTERNAL LOADS",
            Kind::Options => "OPTIONS",
            Kind::Outputs => "OUTPUTS",
        }
    }

    /// Whether the section is a table with two header lines (OPTIONS and OUTPUTS have none).
    fn is_table(self) -> bool {
        !matches!(self, Kind::Options | Kind::Outputs)
    }
}

/// One section: where its header is, the first header line of a table (the column names), and
/// its data rows.
#[derive(Clone, Debug)]
pub struct Section {
    pub kind: Kind,
    pub line: usize,
    pub labels: Option<Row>,
    pub rows: Vec<Row>,
}

/// A deck cut into sections.
#[derive(Clone, Debug)]
pub struct Lexed {
    pub sections: Vec<Section>,
    /// Number of lines of the deck.
    pub lines: usize,
}

impl Lexed {
    /// The first section of `kind`, if any.
    pub fn section(&self, kind: Kind) -> Option<&Section> {
        self.sections.iter().find(|s| s.kind == kind)
    }
}

/// Something the deck asks for that vfmoor does differently or not at all, said once by every
/// command that loads the deck.
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    /// The deck line it is about.
    pub line: Option<usize>,
    /// The case key that a `--set` of it makes the note moot for.
    pub key: Option<&'static str>,
    pub text: String,
}

impl Note {
    pub fn at(line: usize, text: impl Into<String>) -> Note {
        Note {
            line: Some(line),
            key: None,
            text: text.into(),
        }
    }
}

/// The error of an entry of the deck: the key names its line and the entry.
pub fn at(path: &Path, line: usize, entry: &str, problem: impl Into<String>, fix: impl Into<String>) -> Error {
    Error::input(path, format!("line {line}: {entry}"), problem, fix)
}

/// Whether `text` is a MoorDyn deck rather than a TOML case: a line starting with `---` and a
/// word (a section header, which TOML cannot hold), or a first line naming MoorDyn that is not
/// TOML (a comment, a table or a key).
pub fn is_deck(text: &str) -> bool {
    let header = |l: &str| {
        let t = l.trim();
        t.starts_with("---") && t.chars().any(|c| c.is_ascii_alphabetic())
    };
    let title = text.lines().find(|l| !l.trim().is_empty()).is_some_and(|l| {
        let t = l.trim_start();
        t.to_ascii_uppercase().contains("MOORDYN") && !t.starts_with(['#', '[']) && !t.contains('=')
    });
    title || text.lines().any(header)
}

/// The tokens of a line with its comment cut.
fn tokens(line: &str) -> Vec<String> {
    let code = line.split(['!', '#', '%']).next().unwrap_or("");
    code.split_whitespace().map(str::to_string).collect()
}

/// Whether a row is the FAST v8 count line of a table (`3 NLines - number of lines`).
fn is_count(tokens: &[String]) -> bool {
    tokens.len() >= 2
        && tokens[0].parse::<i64>().is_ok()
        && tokens[1].len() > 1
        && tokens[1].starts_with(['N', 'n'])
        && tokens[1].chars().all(|c| c.is_ascii_alphabetic())
}

/// What a header line starts: a known section, the end of the sections, or the title.
enum Header {
    Section(Kind),
    End,
    Title,
}

fn header(path: &Path, n: usize, line: &str) -> Result<Header, Error> {
    let name = line.trim().trim_matches('-').trim().to_ascii_uppercase();
    if name.is_empty() || name.contains("NEED THIS LINE") || name == "END" {
        return Ok(Header::End);
    }
    if name.contains("MOORDYN") {
        return Ok(Header::Title);
    }
    match NAMES.iter().find(|(n, _)| name.contains(n)) {
        Some((_, k)) => Ok(Header::Section(*k)),
        None => Err(at(
            path,
            n,
            "section header",
            format!("`{}` is not a MoorDyn section", line.trim()),
            "use the MoorDyn v2 names LINE TYPES, POINTS, LINES, OPTIONS, OUTPUTS (v1: LINE DICTIONARY, NODE \
             PROPERTIES, LINE PROPERTIES, SOLVER OPTIONS), or remove the header",
        )),
    }
}

/// Cuts `text` into sections. Rows before the first section (the title, notes, `Echo`) and after
/// an end header are not read.
pub fn lex(text: &str, path: &Path) -> Result<Lexed, Error> {
    let mut sections: Vec<Section> = vec![];
    // The open section, its header lines still to skip, and whether it ended (`END`).
    let mut open: Option<(Section, usize, bool)> = None;
    let mut n_lines = 0;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        n_lines = n;
        if raw.contains("---") {
            if let Some((s, _, _)) = open.take() {
                sections.push(s);
            }
            if let Header::Section(kind) = header(path, n, raw)? {
                let skip = if kind.is_table() { 2 } else { 0 };
                let s = Section {
                    kind,
                    line: n,
                    labels: None,
                    rows: vec![],
                };
                open = Some((s, skip, false));
            }
            continue;
        }
        let Some((s, skip, ended)) = open.as_mut() else {
            continue;
        };
        if raw.trim().is_empty() || *ended {
            continue;
        }
        let tokens = tokens(raw);
        if *skip > 0 {
            // The count line of a FAST v8 table comes before the two header lines.
            if *skip == 2 && s.labels.is_none() && is_count(&tokens) {
                continue;
            }
            if *skip == 2 {
                s.labels = Some(Row {
                    line: n,
                    tokens: raw.split_whitespace().map(str::to_string).collect(),
                });
            }
            *skip -= 1;
            continue;
        }
        if tokens.is_empty() {
            continue;
        }
        if !s.kind.is_table() && tokens[0].eq_ignore_ascii_case("END") {
            *ended = true;
            continue;
        }
        s.rows.push(Row { line: n, tokens });
    }
    if let Some((s, _, _)) = open {
        sections.push(s);
    }
    Ok(Lexed {
        sections,
        lines: n_lines,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const DECK: &str = "--- MoorDyn v2 ---\ntitle\n--- line types ---\nName Diam\n(-) (m)\nmain 0.09 ! note\n\
                        --- Node Properties ---\n2 NConnects\nNode Type\n(-) (-)\n1 fixed\n2 vessel\n\
                        --- SOLVER OPTIONS ---\n0.001 dtM - step\nEND\n9 g\n--- need this line ---\n";

    #[test]
    fn cuts_sections_skips_headers_counts_and_comments() {
        let p = Path::new("deck.dat");
        assert!(is_deck(DECK));
        assert!(!is_deck("# a MoorDyn-equivalent case\n[simulation]\nduration = 1.0\n"));
        let l = lex(DECK, p).unwrap();
        let kinds: Vec<Kind> = l.sections.iter().map(|s| s.kind).collect();
        assert_eq!(kinds, [Kind::LineTypes, Kind::Points, Kind::Options]);
        let types = &l.sections[0];
        assert_eq!(types.rows.len(), 1);
        assert_eq!(
            (types.rows[0].line, types.rows[0].tokens.clone()),
            (6, vec!["main".into(), "0.09".into()])
        );
        assert_eq!(types.labels.as_ref().unwrap().line, 4);
        let points = &l.sections[1];
        assert_eq!(points.rows.iter().map(|r| r.line).collect::<Vec<_>>(), [11, 12]);
        // The options end at END: `9 g` after it is not read.
        assert_eq!(l.sections[2].rows.len(), 1);
        let bad = lex("--- LINE TYPES ---\n--- CURRENT PROFILE ---\n", p)
            .unwrap_err()
            .to_string();
        assert!(
            bad.contains("line 2") && bad.contains("CURRENT PROFILE") && bad.contains("fix:"),
            "{bad}"
        );
    }
}
