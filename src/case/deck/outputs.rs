//! The OUTPUTS list of a deck (MoorDyn's channel names, `FairTen1`, `L2N4pX`, `Con5Fx`, ...):
//! each name that vfmoor can write becomes a column of `output.channels`, headed by the deck's
//! name and holding the vfmoor channel it maps to (lines renumbered and turned round as vfmoor
//! reads them); the others are noted.

use super::lex::{Note, Section};
use super::tables::{split_word, Attach};
use toml::{Table, Value};

/// A line as the outputs see it: its deck ID, its segments, and whether it was turned round
/// (written fairlead first, so MoorDyn's end B is vfmoor's end A).
pub struct OutLine {
    pub id: i64,
    pub segments: i64,
    pub swapped: bool,
}

/// A point as the outputs see it: its ID and kind, and the line ends attached to it (vfmoor's
/// line number from 1, and whether it is that line's end B).
pub struct OutPoint {
    pub id: i64,
    pub kind: Attach,
    pub ends: Vec<(usize, bool)>,
}

/// The deck as the outputs see it.
pub struct OutView {
    pub lines: Vec<OutLine>,
    pub points: Vec<OutPoint>,
    /// Whether the deck is a network (its points are `[[points]]` named by their IDs).
    pub network: bool,
}

/// The vfmoor channel of one MoorDyn name (upper case), if it has one.
fn channel(name: &str, v: &OutView) -> Option<String> {
    let (letters, digits, tail) = split_word(name);
    let id: i64 = digits.parse().ok()?;
    let line = |id: i64| v.lines.iter().position(|l| l.id == id).map(|i| (i + 1, &v.lines[i]));
    // A MoorDyn end (B when `b`) as vfmoor's: the other one when the line was turned round.
    let end = |l: &OutLine, b: bool| b != l.swapped;
    match (letters.as_str(), tail.as_str()) {
        ("FAIRTEN" | "ANCHTEN", "") => {
            let (n, l) = line(id)?;
            Some(
                if end(l, letters == "FAIRTEN") {
                    "FairTen"
                } else {
                    "AnchTen"
                }
                .to_string()
                    + &n.to_string(),
            )
        }
        ("L" | "LINE", _) => {
            let (n, l) = line(id)?;
            match tail.as_str() {
                "TENB" | "TB" | "TENA" | "TA" => {
                    let b = tail.contains('B');
                    Some(format!("{}{n}", if end(l, b) { "FairTen" } else { "AnchTen" }))
                }
                _ => {
                    let rest = tail.strip_prefix('N')?;
                    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
                    let (m, q) = match (digits.is_empty(), rest.chars().next()?) {
                        (false, _) => (digits.parse::<i64>().ok()?, &rest[digits.len()..]),
                        (true, 'A') => (0, &rest[1..]),
                        (true, 'B') => (l.segments, &rest[1..]),
                        _ => return None,
                    };
                    if !["PX", "PY", "PZ", "T", "TEN"].contains(&q) || m > l.segments {
                        return None;
                    }
                    let m = if l.swapped { l.segments - m } else { m };
                    Some(format!("L{n}N{m}{q}"))
                }
            }
        }
        ("CON" | "POINT" | "P" | "C", "FX" | "FY" | "FZ" | "PX" | "PY" | "PZ") => {
            let p = v.points.iter().find(|p| p.id == id)?;
            let q = &tail[1..];
            let force = tail.starts_with('F');
            if v.network {
                return Some(format!("Point{id}{}{}", &tail[..1], q.to_ascii_lowercase()));
            }
            let [(n, _)] = p.ends[..] else { return None };
            match (p.kind, force) {
                (Attach::Coupled, true) => Some(format!("FairF{}{n}", q.to_ascii_lowercase())),
                (Attach::Coupled, false) => Some(format!("L{n}NBP{q}")),
                (Attach::Fixed, false) => Some(format!("L{n}NAP{q}")),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The OUTPUTS section's columns for `output.channels` (as inline tables `{ name, of }`) and a
/// note of the names without a vfmoor channel.
pub fn columns(sec: Option<&Section>, v: &OutView) -> (Option<Value>, Option<Note>) {
    let Some(sec) = sec else { return (None, None) };
    let names: Vec<String> = sec
        .rows
        .iter()
        .flat_map(|r| r.tokens.iter())
        .flat_map(|t| t.split(','))
        .map(|t| t.trim_matches(['"', '\'']).to_string())
        .filter(|t| !t.is_empty())
        .collect();
    let (mut cols, mut none) = (vec![], vec![]);
    for n in &names {
        match channel(&n.to_ascii_uppercase(), v) {
            Some(c) => {
                let mut t = Table::new();
                t.insert("name".into(), Value::String(n.clone()));
                t.insert("of".into(), Value::String(c));
                cols.push(Value::Table(t));
            }
            None => none.push(n.clone()),
        }
    }
    let note = (!none.is_empty()).then(|| {
        let shown = none.iter().take(8).cloned().collect::<Vec<_>>().join(", ");
        let more = if none.len() > 8 {
            format!(" and {} more", none.len() - 8)
        } else {
            String::new()
        };
        Note::at(
            sec.line,
            format!(
                "these OUTPUTS have no vfmoor channel and are left out of the .out table: {shown}{more} (vfmoor writes \
                 FairTen, AnchTen, Line TenA/TenB, line node PX PY PZ T, and PX..FZ of points)"
            ),
        )
    });
    ((!cols.is_empty()).then_some(Value::Array(cols)), note)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_moordyn_names_to_vfmoor_channels() {
        let v = OutView {
            lines: vec![
                OutLine {
                    id: 1,
                    segments: 20,
                    swapped: false,
                },
                OutLine {
                    id: 2,
                    segments: 10,
                    swapped: true,
                },
            ],
            points: vec![
                OutPoint {
                    id: 4,
                    kind: Attach::Coupled,
                    ends: vec![(1, true)],
                },
                OutPoint {
                    id: 5,
                    kind: Attach::Coupled,
                    ends: vec![(2, true)],
                },
                OutPoint {
                    id: 1,
                    kind: Attach::Fixed,
                    ends: vec![(1, false)],
                },
            ],
            network: false,
        };
        let c = |n: &str| channel(&n.to_ascii_uppercase(), &v);
        assert_eq!(c("FairTen1").as_deref(), Some("FairTen1"));
        assert_eq!(c("AnchTen1").as_deref(), Some("AnchTen1"));
        // Line 2 is written fairlead first: MoorDyn's end B is its anchor, its node 3 vfmoor's 7.
        assert_eq!(c("FairTen2").as_deref(), Some("AnchTen2"));
        assert_eq!(c("Line2TenA").as_deref(), Some("FairTen2"));
        assert_eq!(c("L2N3pZ").as_deref(), Some("L2N7PZ"));
        assert_eq!(c("Line1NBPZ").as_deref(), Some("L1N20PZ"));
        assert_eq!(c("L1N4T").as_deref(), Some("L1N4T"));
        assert_eq!(c("Con4fx").as_deref(), Some("FairFx1"));
        assert_eq!(c("Con5Fz").as_deref(), Some("FairFz2"));
        assert_eq!(c("Point4PX").as_deref(), Some("L1NBPX"));
        assert_eq!(c("Point1PZ").as_deref(), Some("L1NAPZ"));
        for none in ["L1N21pX", "Con1fx", "FairTen3", "fx", "L1N4VX", "Body1PX"] {
            assert_eq!(c(none), None, "{none}");
        }
    }
}
