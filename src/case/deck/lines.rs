//! A deck's LINES (and, for a network, its POINTS) as the case's `[[lines]]` and `[[points]]`.
//! Without Free points every line runs from a Fixed point (its `anchor`) to a Coupled one (its
//! `fairlead`), as before networks, so such a deck gives the same case as ever; with them, every
//! point becomes a `[[points]]` entry named by its ID and the lines run `from`/`to` them. A line
//! written fairlead first (end A Coupled) is turned round either way.

use super::entries::Entries;
use super::lex::{at, Note};
use super::outputs::{OutLine, OutPoint, OutView};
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

/// The deck's lines into `e` (and `output.lines`, the lines with output flags); returns the deck
/// as the OUTPUTS see it.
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
) -> Result<OutView, Error> {
    let network = points.iter().any(|p| p.attach == Attach::Free);
    if network {
        put_points(e, notes, points);
    }
    let cols = tables::line_columns(version);
    let (mut out_lines, mut swapped, mut flagged, mut shaped) = (vec![], vec![], vec![], vec![]);
    let mut out_points: Vec<OutPoint> = points
        .iter()
        .map(|p| OutPoint {
            id: p.id,
            kind: p.attach,
            ends: vec![],
        })
        .collect();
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
            segments: l.segments,
            swapped: ends[0].0 == 1,
        });
        for (pt, at_b) in [(a.id, false), (b.id, true)] {
            if let Some(op) = out_points.iter_mut().find(|p| p.id == pt) {
                op.ends.push((i + 1, at_b));
            }
        }
        if let Some(flags) = &l.flags {
            if flags.chars().any(|c| "ptPT".contains(c)) {
                shaped.push(Value::Integer(i as i64 + 1));
            }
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
                "lines {} ask for their own output files: those with p or t write their node positions and segment \
                 tensions to lines/ (output.lines), with a range graph and touchdown channels; vfmoor writes no node \
                 velocities, forces or curvature",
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
    if !shaped.is_empty() {
        e.put(
            "output",
            None,
            "lines",
            Value::Array(shaped),
            format!("line {section_line}: the lines' output flags p and t"),
        );
    }
    Ok(OutView {
        lines: out_lines,
        points: out_points,
        network,
    })
}
