//! The TOML case equivalent to a deck (`vfmoor convert`): every value with a comment naming the
//! deck entry it came from, and a header listing what the deck asks for that vfmoor reads
//! differently or does not carry over. Loaded again, it gives the deck's run.

use super::entries::Translation;
use super::tables::Version;
use std::fmt::Write;
use std::path::Path;

/// Comments start at this column (a converted deck's and a converted OpenFAST model's).
pub(crate) const COMMENT_AT: usize = 40;
/// Header lines wrap at this width.
const WIDTH: usize = 100;

/// `text` as comment lines, the first prefixed by `first`, the rest indented to match.
pub(crate) fn wrap(out: &mut String, first: &str, text: &str) {
    let indent = " ".repeat(first.len());
    let mut line = format!("# {first}");
    for word in text.split_whitespace() {
        if line.len() + 1 + word.len() > WIDTH && line.len() > 2 + first.len() {
            out.push_str(line.trim_end());
            out.push('\n');
            line = format!("# {indent}");
        } else if line.len() > 2 + first.len() {
            line.push(' ');
        }
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
}

/// The case file of a translated deck read from `deck`.
pub fn to_toml(t: &Translation, deck: &Path) -> String {
    let v = if t.version == Version::V1 { "v1" } else { "v2" };
    let mut out = String::new();
    wrap(
        &mut out,
        "",
        &format!(
            "vfmoor case converted by `vfmoor convert` from the MoorDyn {v} deck {}. Each value names the deck \
             entry it came from (its line number and name), or why vfmoor chose it.",
            deck.display()
        ),
    );
    out.push_str("#\n# Read differently or not carried over (what vfmoor does instead):\n");
    for n in &t.notes {
        let at = n.line.map(|l| format!("line {l}: ")).unwrap_or_default();
        wrap(&mut out, "- ", &format!("{at}{}", n.text));
    }
    // Tables in the order the entries list them, arrays of tables one element at a time.
    let mut current: Option<(&str, Option<usize>)> = None;
    for e in &t.entries {
        if current != Some((e.table, e.index)) {
            match e.index {
                Some(_) => writeln!(out, "\n[[{}]]", e.table),
                None => writeln!(out, "\n[{}]", e.table),
            }
            .expect("writing to a String");
            current = Some((e.table, e.index));
        }
        let kv = format!("{} = {}", e.key, e.value);
        let pad = COMMENT_AT.saturating_sub(kv.len()).max(1);
        writeln!(out, "{kv}{}# {}", " ".repeat(pad), e.from).expect("writing to a String");
    }
    out
}
