//! The OUTPUTS list of a deck (MoorDyn's channel names, `FairTen1`, `L2N4pX`, `Con5Fx`, ...).
//! vfmoor has no channel selection: it writes all of its channels, so the list becomes a note
//! naming the vfmoor channel each MoorDyn name maps to.

use super::lex::{Note, Section};
use super::tables::split_word;

/// A line as the outputs see it: its deck ID, and whether end A is its fairlead (written
/// fairlead first, so MoorDyn's end B, and its `FairTen`, is the anchor).
pub struct OutLine {
    pub id: i64,
    pub swapped: bool,
}

/// The vfmoor channel of one MoorDyn name, if it has one. `lines` are in vfmoor's order;
/// `fairleads` maps a Coupled point's ID to the vfmoor line numbers (1-based) attached to it.
fn channel(name: &str, lines: &[OutLine], fairleads: &[(i64, Vec<usize>)]) -> Option<String> {
    let (letters, digits, tail) = split_word(name);
    let id: i64 = digits.parse().ok()?;
    let line = |id: i64| lines.iter().position(|l| l.id == id).map(|i| (i + 1, lines[i].swapped));
    // End B is the fairlead unless the line is written fairlead first.
    let end = |(n, swapped): (usize, bool), b: bool| {
        if b != swapped {
            format!("FairTen{n}")
        } else {
            format!("AnchTen{n}")
        }
    };
    match (letters.as_str(), tail.as_str()) {
        ("FAIRTEN", "") => line(id).map(|l| end(l, true)),
        ("ANCHTEN", "") => line(id).map(|l| end(l, false)),
        ("L" | "LINE", "TENB" | "TB") => line(id).map(|l| end(l, true)),
        ("L" | "LINE", "TENA" | "TA") => line(id).map(|l| end(l, false)),
        ("CON" | "POINT" | "P" | "C", "FX" | "FY" | "FZ") => match fairleads.iter().find(|(p, _)| *p == id) {
            Some((_, ls)) if ls.len() == 1 => Some(format!("FairF{}{}", tail[1..].to_ascii_lowercase(), ls[0])),
            _ => None,
        },
        _ => None,
    }
}

/// The note of the OUTPUTS section, if the deck has one.
pub fn note(sec: Option<&Section>, lines: &[OutLine], fairleads: &[(i64, Vec<usize>)]) -> Option<Note> {
    let sec = sec?;
    let names: Vec<String> = sec
        .rows
        .iter()
        .flat_map(|r| r.tokens.iter())
        .flat_map(|t| t.split(','))
        .map(|t| t.trim_matches(['"', '\'']).to_string())
        .filter(|t| !t.is_empty())
        .collect();
    if names.is_empty() {
        return None;
    }
    let (mut mapped, mut none) = (vec![], vec![]);
    for n in &names {
        match channel(&n.to_ascii_uppercase(), lines, fairleads) {
            Some(c) => mapped.push(format!("{n} -> {c}")),
            None => none.push(n.clone()),
        }
    }
    let mut text = format!(
        "the OUTPUTS ask for {} channel(s); vfmoor has no channel selection and writes all of its own (FairTen1..{n}, \
         AnchTen1..{n}, FairFx, FairFy, FairFz1..{n}, PtfmSurge..PtfmYaw, and WaveElev in waves)",
        names.len(),
        n = lines.len()
    );
    if !mapped.is_empty() {
        text += &format!("; these MoorDyn names map to: {}", mapped.join(", "));
    }
    if !none.is_empty() {
        let shown = none.iter().take(8).cloned().collect::<Vec<_>>().join(", ");
        let more = if none.len() > 8 {
            format!(" and {} more", none.len() - 8)
        } else {
            String::new()
        };
        text += &format!("; these have no vfmoor channel: {shown}{more}");
    }
    Some(Note::at(sec.line, text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_tensions_and_fairlead_forces() {
        let lines = [OutLine { id: 1, swapped: false }, OutLine { id: 2, swapped: true }];
        let fair = [(4, vec![1]), (5, vec![2])];
        let c = |n: &str| channel(&n.to_ascii_uppercase(), &lines, &fair);
        assert_eq!(c("FairTen1").as_deref(), Some("FairTen1"));
        assert_eq!(c("AnchTen1").as_deref(), Some("AnchTen1"));
        // Line 2 is written fairlead first: MoorDyn's end B is its anchor.
        assert_eq!(c("FairTen2").as_deref(), Some("AnchTen2"));
        assert_eq!(c("Line2TenA").as_deref(), Some("FairTen2"));
        assert_eq!(c("Con4fx").as_deref(), Some("FairFx1"));
        assert_eq!(c("Con5Fz").as_deref(), Some("FairFz2"));
        for none in ["L1N4pX", "Con1fx", "FairTen3", "fx"] {
            assert_eq!(c(none), None, "{none}");
        }
    }
}
