//! HydroDyn's platform model, in both layouts (HydroDyn v2 with the waves inside, OpenFAST 4's
//! HydroDyn beside a SeaState file: the same inputs): the potential flow from WAMIT files
//! (`[platform.potential]`), the displaced volume, the additional loads and matrices
//! (`[platform]`); the Morison members in `super::members`. A WAMIT model of several bodies, a
//! rotated one and one without potential flow are refused.

use super::entries::{array, matrix, Entries, Note};
use super::lex::{Source, Val};
use crate::Error;
use nalgebra::Vector3;
use std::path::{Path, PathBuf};
use toml::Value;

const POT: &str = "platform.potential";

/// A note about input `v`.
pub fn note(v: &Val, text: String) -> Note {
    Note {
        file: v.src.path.display().to_string(),
        line: Some(v.line()),
        key: None,
        text,
    }
}

/// A switch's whole value, 0 where the file has none.
fn switch<'a>(hd: &'a Source, key: &str) -> Result<(i64, Option<Val<'a>>), Error> {
    match hd.find(key) {
        Some(v) => Ok((v.int()?, Some(v))),
        None => Ok((0, None)),
    }
}

/// `[platform]` and `[platform.potential]` from HydroDyn. `reference`: the platform reference
/// point (ElastoDyn's) from the still-water level [m]; `rel`: a path as the `.fst` file's folder
/// sees it.
pub fn put(
    hd: &Source,
    reference: Vector3<f64>,
    buoyancy: f64,
    rel: &dyn Fn(&Path) -> PathBuf,
    e: &mut Entries,
    notes: &mut Vec<Note>,
) -> Result<(), Error> {
    let pot = hd.get("PotMod")?;
    if pot.int()? != 1 {
        return Err(pot.err(
            format!(
                "= {}: vfmoor's platform takes its hydrostatics and radiation from WAMIT files",
                pot.raw()
            ),
            "set PotMod = 1 and give PotFile (vfmoor's Morison members carry no buoyancy)",
        ));
    }
    if let Some(n) = hd.find("NBody") {
        if n.int()? != 1 {
            return Err(n.err(
                format!("= {}: vfmoor's platform is one body", n.raw()),
                "give NBody = 1",
            ));
        }
    }
    let vol = hd.get("PtfmVol0")?;
    e.num(
        "platform",
        "displaced_volume",
        vol.f64()?,
        format!("[m3] {}", vol.from()),
    );
    put_matrices(hd, buoyancy * vol.f64()?, e, notes)?;
    put_potential(hd, reference, rel, e)?;
    put_radiation(hd, rel, e, notes)?;
    put_drift(hd, rel, e, notes)?;
    excitation_notes(hd, notes)
}

/// `root`, `ulen` and `origin` of `[platform.potential]`.
fn put_potential(
    hd: &Source,
    reference: Vector3<f64>,
    rel: &dyn Fn(&Path) -> PathBuf,
    e: &mut Entries,
) -> Result<(), Error> {
    let file = hd.get("PotFile")?;
    for ext in ["1", "3", "hst"] {
        readable(&file, ext)?;
    }
    e.path(POT, "root", &rel(&file.path()?), file.from());
    let ulen = hd.get("WAMITULEN")?;
    e.num(POT, "ulen", ulen.f64()?, format!("[m] {}", ulen.from()));
    let mut origin = [0.0; 3];
    let mut from = vec![];
    for (k, key) in ["PtfmRefxt", "PtfmRefyt", "PtfmRefzt"].iter().enumerate() {
        if let Some(v) = hd.find(key) {
            origin[k] = v.f64()? - reference[k];
            from.push(format!("line {} {}", v.line(), v.key));
        }
    }
    let from = format!("[m] {} {} less the platform reference point", hd.label, from.join(", "));
    e.put(POT, None, "origin", array(&origin), from);
    if let Some(rot) = hd.find("PtfmRefztRot") {
        if rot.f64()? != 0.0 {
            return Err(rot.err(
                format!("= {} deg: vfmoor's WAMIT body is not turned about z", rot.raw()),
                "set PtfmRefztRot = 0 (rotate the WAMIT model itself)",
            ));
        }
    }
    Ok(())
}

/// Refuses, at input `by` (PotFile, or the switch that asks for the file), a WAMIT file of the
/// root that PotFile names with extension `ext` that cannot be read.
fn readable(by: &Val, ext: &str) -> Result<(), Error> {
    let hd = by.src;
    let mut name = hd.get("PotFile")?.path()?.into_os_string();
    name.push(format!(".{ext}"));
    let path = PathBuf::from(name);
    std::fs::File::open(&path).map(|_| ()).map_err(|e| {
        by.err(
            format!("asks for {}: cannot read it: {e}", path.display()),
            format!(
                "give PotFile as the WAMIT files' root relative to {} (the HydroDyn file's folder), without extension",
                by.dir().display()
            ),
        )
    })
}

/// The WAMIT file of the root that PotFile names, with extension `ext`, as the `.fst` folder sees it.
fn beside(hd: &Source, ext: &str, rel: &dyn Fn(&Path) -> PathBuf) -> Result<PathBuf, Error> {
    let root = hd.get("PotFile")?.path()?;
    let mut name = root.into_os_string();
    name.push(format!(".{ext}"));
    Ok(rel(&PathBuf::from(name)))
}

/// RdtnMod: 0 none, 1 the convolution over RdtnTMax, 2 the `.ss` state space.
fn put_radiation(
    hd: &Source,
    rel: &dyn Fn(&Path) -> PathBuf,
    e: &mut Entries,
    notes: &mut Vec<Note>,
) -> Result<(), Error> {
    let m = hd.get("RdtnMod")?;
    let from = format!("{} = {}", m.from(), m.raw());
    match m.int()? {
        0 => e.put(POT, None, "radiation", Value::String("none".into()), from),
        1 => {
            e.put(POT, None, "radiation", Value::String("convolution".into()), from);
            let t = hd.get("RdtnTMax")?;
            let tmax = t.f64()?;
            // A kernel of an hour is thousands of times the memory of any platform's.
            if tmax > 3600.0 {
                return Err(t.err(
                    format!("= {tmax} s: longer than an hour"),
                    "give the kernel's length, e.g. 60 s",
                ));
            }
            e.num(POT, "radiation_tmax", tmax, format!("[s] {}", t.from()));
        }
        2 => {
            e.put(POT, None, "radiation", Value::String("state-space".into()), from);
            readable(&m, "ss")?;
            e.path(
                POT,
                "state_space",
                &beside(hd, "ss", rel)?,
                format!("{}: PotFile.ss", m.from()),
            );
        }
        n => return Err(m.err(format!("= {n} is no radiation model"), "give RdtnMod = 0, 1 or 2")),
    }
    if let Some(dt) = hd.find("RdtnDT").filter(|v| !v.is_default()) {
        if m.int()? == 1 {
            notes.push(note(
                &dt,
                format!("RdtnDT = {} s: vfmoor's convolution steps with simulation.dt", dt.raw()),
            ));
        }
    }
    Ok(())
}

/// The WAMIT file of a second-order switch's value: .8 and .9 mean drift, .10d to .12d the
/// difference-frequency QTF.
fn drift_ext(v: &Val, n: i64) -> Result<String, Error> {
    match n {
        8 | 9 => Ok(n.to_string()),
        10..=12 => Ok(format!("{n}d")),
        _ => Err(v.err(
            format!("= {n}: vfmoor reads the mean drift of WAMIT's .8 and .9 files and the QTFs of .10d to .12d"),
            "give 8, 9, 10, 11 or 12 (or 0 for none)",
        )),
    }
}

/// MnDrift, NewmanApp, DiffQTF as `drift` and `drift_file`; SumQTF noted.
fn put_drift(hd: &Source, rel: &dyn Fn(&Path) -> PathBuf, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let mut chosen = vec![];
    for (key, mode) in [("MnDrift", "mean"), ("NewmanApp", "newman"), ("DiffQTF", "newman")] {
        if let (n, Some(v)) = switch(hd, key)? {
            if n != 0 {
                chosen.push((v, n, mode));
            }
        }
    }
    if chosen.len() > 1 {
        let names: Vec<String> = chosen.iter().map(|c| c.0.key.clone()).collect();
        return Err(chosen[1].0.err(
            format!(
                "{} are all given: only one of MnDrift, NewmanApp and DiffQTF may be",
                names.join(" and ")
            ),
            "give one of them, the others 0 (HydroDyn requires it too)",
        ));
    }
    match chosen.pop() {
        None => e.put(
            POT,
            None,
            "drift",
            Value::String("none".into()),
            "MnDrift, NewmanApp and DiffQTF are 0",
        ),
        Some((v, n, mode)) => {
            e.put(
                POT,
                None,
                "drift",
                Value::String(mode.into()),
                format!("{} = {n}", v.from()),
            );
            let ext = drift_ext(&v, n)?;
            readable(&v, &ext)?;
            e.path(
                POT,
                "drift_file",
                &beside(hd, &ext, rel)?,
                format!("{}: PotFile.{ext}", v.from()),
            );
            if v.key.eq_ignore_ascii_case("DiffQTF") {
                notes.push(Note {
                    key: Some(format!("{POT}.drift")),
                    ..note(
                        &v,
                        format!(
                            "DiffQTF = {n}: vfmoor has no full difference-frequency QTF; its nearest is Newman's \
                             approximation from the QTF's diagonal (drift = \"newman\"), of the same .{ext} file"
                        ),
                    )
                });
            }
        }
    }
    if let (n, Some(v)) = switch(hd, "SumQTF")? {
        if n != 0 {
            notes.push(note(
                &v,
                format!("SumQTF = {n}: second-order sum-frequency loads are not carried over"),
            ));
        }
    }
    Ok(())
}

/// The notes on HydroDyn's excitation, yaw and force options vfmoor does not have.
fn excitation_notes(hd: &Source, notes: &mut Vec<Note>) -> Result<(), Error> {
    match switch(hd, "ExctnMod")? {
        (0, Some(v)) => notes.push(note(
            &v,
            "ExctnMod = 0 asks for no wave excitation: vfmoor computes it from the .3 file (run in still water to \
             leave it out)"
                .into(),
        )),
        (2, Some(v)) => notes.push(note(
            &v,
            "ExctnMod = 2 asks for the state-space excitation (.ssexctn): vfmoor computes the excitation from the .3 \
             file in the frequency domain"
                .into(),
        )),
        _ => {}
    }
    for (key, text) in [
        ("ExctnDisp", "vfmoor's excitation is at the undisplaced position"),
        (
            "PtfmYMod",
            "HydroDyn's large-yaw model is not carried over: the WAMIT data are at the undisplaced heading",
        ),
        (
            "AMMod",
            "vfmoor's members take their added mass below the still-water level at rest",
        ),
    ] {
        if let (n, Some(v)) = switch(hd, key)? {
            if n != 0 {
                notes.push(note(&v, format!("{key} = {n}: {text}")));
            }
        }
    }
    let mut off = vec![];
    let mut first = None;
    for key in ["PtfmSgF", "PtfmSwF", "PtfmHvF", "PtfmRF", "PtfmPF", "PtfmYF"] {
        if let Some(v) = hd.find(key).filter(|v| !v.is_default()) {
            if !v.flag()? {
                first.get_or_insert(v.clone());
                off.push(v.key.clone());
            }
        }
    }
    if let Some(v) = first {
        notes.push(note(
            &v,
            format!(
                "{} = False: vfmoor applies every hydrodynamic load component",
                off.join(", ")
            ),
        ));
    }
    Ok(())
}

/// The six numbers of a vector input: on its line (HydroDyn v2.03) or one a line (OpenFAST 3 and
/// later, a column for each body).
fn vector6<'a>(hd: &'a Source, key: &str) -> Result<Option<([f64; 6], Val<'a>)>, Error> {
    let Some(v) = hd.find(key) else { return Ok(None) };
    if v.values.len() >= 6 {
        let n = v.numbers(6)?;
        return Ok(Some((std::array::from_fn(|i| n[i]), v)));
    }
    let mut out = [v.f64()?, 0.0, 0.0, 0.0, 0.0, 0.0];
    let rest = hd.from_index(v.index + 1);
    for (i, slot) in out.iter_mut().enumerate().skip(1) {
        let l = rest
            .get(i - 1)
            .ok_or_else(|| v.err("the file ends before its 6 lines", "give 6 lines, one number each"))?;
        let t = l.tokens.first().map(String::as_str).unwrap_or("");
        *slot = super::lex::number(t).ok_or_else(|| {
            super::lex::at(
                &hd.path,
                l.number,
                key,
                format!("row {}: `{t}` is not a number", i + 1),
                "give 6 lines, one number each",
            )
        })?;
    }
    Ok(Some((out, v)))
}

/// A 6x6 matrix as its rows.
type Rows6 = [[f64; 6]; 6];

/// A 6x6 matrix input: six numbers on its line and on each of the five after it.
fn matrix6<'a>(hd: &'a Source, key: &str) -> Result<Option<(Rows6, Val<'a>)>, Error> {
    let Some(v) = hd.find(key) else { return Ok(None) };
    let mut m = [[0.0; 6]; 6];
    let first = v.numbers(6)?;
    m[0].copy_from_slice(&first);
    let rest = hd.from_index(v.index + 1);
    for (i, row) in m.iter_mut().enumerate().skip(1) {
        let l = rest
            .get(i - 1)
            .ok_or_else(|| v.err("the file ends before its 6 rows", "give 6 rows of 6 numbers"))?;
        for (j, x) in row.iter_mut().enumerate() {
            let t = l.tokens.get(j).map(String::as_str).unwrap_or("");
            *x = super::lex::number(t).ok_or_else(|| {
                super::lex::at(
                    &hd.path,
                    l.number,
                    key,
                    format!("row {}, column {}: `{t}` is not a number", i + 1, j + 1),
                    "give 6 rows of 6 numbers",
                )
            })?;
        }
    }
    Ok(Some((m, v)))
}

/// AddF0 (and the moment of the buoyancy `b0` [N] at PtfmCOBxt, PtfmCOByt) as `constant_load`;
/// AddCLin, AddBLin, AddBQuad as `extra_stiffness`, `linear_damping`, `quadratic_damping`,
/// where not zero.
fn put_matrices(hd: &Source, b0: f64, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let mut load = [0.0; 6];
    let mut from = vec![];
    if let Some((f, v)) = vector6(hd, "AddF0")? {
        load = f;
        from.push(format!("{} line {} AddF0", hd.label, v.line()));
    }
    let cob = [hd.find("PtfmCOBxt"), hd.find("PtfmCOByt")];
    if let [Some(x), Some(y)] = &cob {
        let (cx, cy) = (x.f64()?, y.f64()?);
        if cx != 0.0 || cy != 0.0 {
            // The buoyancy rho g V0 up at (x, y): the moment (y B, -x B, 0) about the reference point.
            load[3] += cy * b0;
            load[4] -= cx * b0;
            from.push(format!(
                "the buoyancy's moment at PtfmCOBxt, PtfmCOByt (lines {}, {})",
                x.line(),
                y.line()
            ));
            notes.push(note(
                x,
                format!("PtfmCOBxt = {cx} m, PtfmCOByt = {cy} m: the buoyancy's constant moment is in constant_load"),
            ));
        }
    }
    if load.iter().any(|&x| x != 0.0) {
        e.put(
            "platform",
            None,
            "constant_load",
            array(&load),
            format!("[N, N m] {}", from.join(", ")),
        );
    }
    for (key, name, unit) in [
        ("extra_stiffness", "AddCLin", "[N/m, N/rad, N m/m, N m/rad]"),
        (
            "linear_damping",
            "AddBLin",
            "[N/(m/s), N/(rad/s), N m/(m/s), N m/(rad/s)]",
        ),
        (
            "quadratic_damping",
            "AddBQuad",
            "[N/(m/s)^2, N/(rad/s)^2, N m/(m/s)^2, N m/(rad/s)^2]",
        ),
    ] {
        if let Some((m, v)) = matrix6(hd, name)? {
            if m.iter().flatten().any(|&x| x != 0.0) {
                let lines = format!("{} lines {}-{} {name}", hd.label, v.line(), v.line() + 5);
                e.put("platform", None, key, matrix(&m), format!("{unit} {lines}"));
            }
        }
    }
    Ok(())
}
