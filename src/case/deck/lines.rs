//! A deck's LINES (and, for a network, its POINTS) as the case's `[[lines]]` and `[[points]]`.
//! Without Free points every line runs from a Fixed point (its `anchor`) to a Coupled one (its
//! `fairlead`), as before networks, so such a deck gives the same case as ever; with them, every
//! point becomes a `[[points]]` entry named by its ID and the lines run `from`/`to` them. A line
//! written fairlead first (end A Coupled) is turned round either way.

use super::entries::Entries;
use super::lex::{at, Note};
use super::outputs::OutLine;
use super::tables::{self, Attach, LineRow, LineTypeRow, PointRow, Version};
use crate::Error;
use std::path::Path;
use toml::Value;

fn array(v: [f64; 3]) -> Value {
    Value::Array(v.iter().map(|x| Value::Float(*x)).collect())
}

fn from_point(p: &PointRow, what: &str) -> String {
    format!("line {}: point {} ({}) {what}", p.line, p.id, p.word)
}

/// Every deck point as a `[[points]]` entry (a network), with notes for what it carries that
/// vfmoor does not apply.
fn put_points(e: &mut Entries, notes: &mut Vec<Note>, points: &[PointRow]) {
    for (k, p) in points.iter().enumerate() {
        let kind = match p.attach {
            Attach::Fixed => "fixed",
            Attach::Coupled => "fairlead",
            _ => "free",
        };
        e.put(
            "points",
            Some(k),
            "name",
            Value::String(p.id.to_string()),
            from_point(p, "ID"),
        );
        e.put(
            "points",
            Some(k),
            "kind",
            Value::String(kind.into()),
            from_point(p, "Attachment"),
        );
        let frame = if p.attach == Attach::Coupled {
            "X Y Z, in the platform's body frame"
        } else {
            "X Y Z, global"
        };
        e.put("points", Some(k), "position", array(p.pos), from_point(p, frame));
        if p.attach == Attach::Free {
            for (key, v, col) in [
                ("mass", p.extras[0], "M"),
                ("volume", p.extras[1], "V"),
                ("cd_area", p.extras[5], "CdA"),
                ("ca", p.extras[6], "Ca"),
            ] {
                e.put("points", Some(k), key, Value::Float(v), from_point(p, col));
            }
            if p.extras[2..5].iter().any(|f| *f != 0.0) {
                notes.push(Note::at(
                    p.line,
                    format!(
                        "point {} has a constant force FX FY FZ = {:?} N: vfmoor applies none to its points",
                        p.id,
                        &p.extras[2..5]
                    ),
                ));
            }
        }
    }
}

/// Per Coupled point's ID, the (1-based) lines ending there.
pub type Fairleads = Vec<(i64, Vec<usize>)>;

/// The deck's lines into `e`; returns the lines as the OUTPUTS see them and the fairleads.
#[allow(clippy::too_many_arguments)]
pub fn put_lines(
    e: &mut Entries,
    notes: &mut Vec<Note>,
    types: &[LineTypeRow],
    points: &[PointRow],
    lines: &[LineRow],
    version: Version,
    section_line: usize,
    path: &Path,
) -> Result<(Vec<OutLine>, Fairleads), Error> {
    let network = points.iter().any(|p| p.attach == Attach::Free);
    if network {
        put_points(e, notes, points);
    }
    let cols = tables::line_columns(version);
    let (mut out_lines, mut fairleads, mut swapped, mut flagged) = (vec![], Fairleads::new(), vec![], vec![]);
    for (i, l) in lines.iter().enumerate() {
        if !types.iter().any(|t| t.name == l.type_name) {
            let known: Vec<&str> = types.iter().map(|t| t.name.as_str()).collect();
            return Err(at(
                path,
                l.line,
                cols[1],
                format!("`{}` is not a line type of the deck", l.type_name),
                format!("use one of the LINE TYPES: {}", known.join(", ")),
            ));
        }
        let mut ends = [0, 1].map(|k| (k, points.iter().find(|p| p.id == l.ends[k])));
        for (k, p) in ends {
            if p.is_none() {
                let ids: Vec<String> = points.iter().map(|p| p.id.to_string()).collect();
                return Err(at(
                    path,
                    l.line,
                    cols[2 + k],
                    format!(
                        "= {}: the deck has no point {} (its points: {})",
                        l.ends[k],
                        l.ends[k],
                        ids.join(", ")
                    ),
                    "give the ID of a point of the POINTS section",
                ));
            }
        }
        let kinds = ends.map(|(_, p)| p.map(|p| p.attach));
        let coupled = kinds.map(|k| k == Some(Attach::Coupled));
        if coupled[0] && !coupled[1] {
            ends.swap(0, 1);
            swapped.push(l.id.to_string());
        } else if coupled[0] || (!network && kinds != [Some(Attach::Fixed), Some(Attach::Coupled)]) {
            let what = if coupled[0] { "Coupled" } else { "Fixed" };
            return Err(at(
                path,
                l.line,
                "line ends",
                format!(
                    "line {} runs between two {what} points: vfmoor's lines each run from a Fixed or Free point to \
                     any point, and a deck without Free points from a Fixed point (the anchor) to a Coupled point (the \
                     fairlead)",
                    l.id
                ),
                "attach one end to a Fixed point and the other to a Coupled point",
            ));
        }
        let (a, b) = (ends[0].1.expect("checked"), ends[1].1.expect("checked"));
        let froml = |c: &str| format!("line {}: line {}, {c}", l.line, l.id);
        e.put(
            "lines",
            Some(i),
            "type",
            Value::String(l.type_name.clone()),
            froml(cols[1]),
        );
        if network {
            e.put(
                "lines",
                Some(i),
                "from",
                Value::String(a.id.to_string()),
                froml(cols[2]),
            );
            e.put("lines", Some(i), "to", Value::String(b.id.to_string()), froml(cols[3]));
        } else {
            e.put("lines", Some(i), "anchor", array(a.pos), from_point(a, "X Y Z, global"));
            e.put(
                "lines",
                Some(i),
                "fairlead",
                array(b.pos),
                from_point(b, "X Y Z, in the platform's body frame"),
            );
        }
        e.put("lines", Some(i), "length", Value::Float(l.length), froml(cols[4]));
        e.put("lines", Some(i), "segments", Value::Integer(l.segments), froml(cols[5]));
        out_lines.push(OutLine {
            id: l.id,
            swapped: ends[0].0 == 1,
        });
        if b.attach == Attach::Coupled {
            match fairleads.iter_mut().find(|(p, _)| *p == b.id) {
                Some((_, ls)) => ls.push(i + 1),
                None => fairleads.push((b.id, vec![i + 1])),
            }
        }
        if let Some(flags) = &l.flags {
            flagged.push(format!("{} (`{flags}`)", l.id));
        }
    }
    if !swapped.is_empty() {
        notes.push(Note::at(
            section_line,
            format!(
                "lines {} are written fairlead first (end A Coupled): vfmoor numbers their nodes from the other end",
                swapped.join(", ")
            ),
        ));
    }
    if !flagged.is_empty() {
        notes.push(Note::at(
            section_line,
            format!(
                "lines {} ask for their own output files: vfmoor writes no per-line files, its channels are in \
                 timeseries.csv",
                flagged.join(", ")
            ),
        ));
    }
    for p in points
        .iter()
        .filter(|p| p.attach == Attach::Coupled && p.extras.iter().any(|x| *x != 0.0))
    {
        notes.push(Note::at(
            p.line,
            format!(
                "point {} is Coupled with a mass, volume, force or drag (M V FX FY FZ CdA Ca = {:?}): vfmoor's \
                 fairleads carry none; the line tensions are the same, the load on the platform lacks them",
                p.id, p.extras
            ),
        ));
    }
    Ok((out_lines, fairleads))
}
