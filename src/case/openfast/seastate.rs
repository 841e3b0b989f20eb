//! The sea: OpenFAST 4's SeaState file, or the waves and current of a HydroDyn v2 file (the same
//! inputs): the water (`[environment]`), the waves (`[waves]`: still water, a regular wave, a
//! JONSWAP sea) and the current, uniform in vfmoor. What vfmoor's linear, long-crested sea leaves
//! out is noted; wave models it has none of are refused.

use super::entries::{array, Entries, Note};
use super::lex::{Source, Val};
use crate::Error;
use toml::Value;

/// A note about input `v`.
fn note(v: &Val, text: String) -> Note {
    Note {
        file: v.src.path.display().to_string(),
        line: Some(v.line()),
        key: None,
        text,
    }
}

/// The water's value `key`: the sea file's where it gives a number, else the driver file's (a
/// `DEFAULT` in the sea file is the driver's, as OpenFAST takes it).
fn water<'a>(sea: &'a Source, fst: &'a Source, key: &str) -> Result<Option<(f64, Val<'a>)>, Error> {
    if let Some(v) = sea.find(key).filter(|v| !v.is_default()) {
        return Ok(Some((v.f64()?, v)));
    }
    match fst.find(key) {
        Some(v) => Ok(Some((v.f64()?, v))),
        None => Ok(None),
    }
}

/// The water of the model.
#[derive(Clone, Copy, Debug)]
pub struct Water {
    /// Depth [m].
    pub depth: f64,
    /// Density [kg/m^3].
    pub rho: f64,
    /// Gravity [m/s^2].
    pub gravity: f64,
}

/// `[environment]`: WtrDpth, WtrDens, Gravity and the current.
pub fn put_environment(
    fst: &Source,
    sea: &Source,
    ed: &Source,
    e: &mut Entries,
    notes: &mut Vec<Note>,
) -> Result<Water, Error> {
    for src in [sea, fst] {
        if let Some(v) = src.find("MSL2SWL").filter(|v| !v.is_default()) {
            if v.f64()? != 0.0 {
                return Err(v.err(
                    format!("= {} m: vfmoor's still-water level is the mean sea level", v.raw()),
                    "set MSL2SWL = 0 (HydroDyn requires it with potential flow too)",
                ));
            }
        }
    }
    let absent = |key: &str| {
        Error::input(
            &fst.path,
            key,
            "is in neither the driver file nor the sea file",
            format!("add `VALUE  {key}  - ...` to the driver file (OpenFAST 3 and later have it there)"),
        )
    };
    let (depth, dv) = water(sea, fst, "WtrDpth")?.ok_or_else(|| absent("WtrDpth"))?;
    let (rho, rv) = water(sea, fst, "WtrDens")?.ok_or_else(|| absent("WtrDens"))?;
    if !(depth > 0.0 && rho > 0.0) {
        return Err(dv.err(
            format!("= {depth} m with WtrDens = {rho} kg/m3"),
            "give a positive depth and density",
        ));
    }
    e.num("environment", "depth", depth, format!("[m] {}", dv.from()));
    e.num("environment", "rho_water", rho, format!("[kg/m3] {}", rv.from()));
    let gravity = match fst.find("Gravity").or_else(|| ed.find("Gravity")) {
        Some(g) => {
            let v = g.f64()?;
            e.num("environment", "gravity", v, format!("[m/s2] {}", g.from()));
            v
        }
        None => {
            e.num(
                "environment",
                "gravity",
                9.80665,
                "[m/s2] not in the files: OpenFAST's 9.80665",
            );
            notes.push(Note {
                file: fst.path.display().to_string(),
                line: None,
                key: Some("environment.gravity".into()),
                text: "the files give no Gravity: vfmoor takes OpenFAST's 9.80665 m/s2".into(),
            });
            9.80665
        }
    };
    put_current(sea, depth, e, notes)?;
    Ok(Water { depth, rho, gravity })
}

/// The current: CurrMod 0 none; 1 HydroDyn's profile (sub-surface power law, near-surface
/// linear, depth-independent) as vfmoor's uniform current, its depth average.
fn put_current(sea: &Source, depth: f64, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let Some(m) = sea.find("CurrMod") else {
        e.put(
            "environment",
            None,
            "current",
            array(&[0.0; 3]),
            "no current (the file gives no CurrMod)",
        );
        return Ok(());
    };
    match m.int()? {
        0 => {
            e.put(
                "environment",
                None,
                "current",
                array(&[0.0; 3]),
                format!("[m/s] {} = 0: none", m.from()),
            );
            Ok(())
        }
        1 => standard_current(sea, &m, depth, e, notes),
        n => Err(m.err(
            format!("= {n}: vfmoor has no user-defined current"),
            "use CurrMod = 0 or 1, or give environment.current with --set",
        )),
    }
}

/// HydroDyn's standard current profile as vfmoor's uniform one: the depth average of
/// V_ss ((z + d) / d)^(1/7) (7/8 V_ss), of V_ns (1 + z / h_ns) above -h_ns and of the
/// depth-independent V_di, each along its own heading.
fn standard_current(sea: &Source, m: &Val, depth: f64, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let get = |k: &str| sea.get(k).and_then(|v| v.f64());
    let wave_dir = sea.find("WaveDir").map_or(Ok(0.0), |v| v.f64())?;
    let ss_dir = match sea.get("CurrSSDir")? {
        v if v.is_default() => wave_dir,
        v => v.f64()?,
    };
    let (ss, ns, ns_ref, di) = (get("CurrSSV0")?, get("CurrNSV0")?, get("CurrNSRef")?, get("CurrDIV")?);
    let (ns_dir, di_dir) = (get("CurrNSDir")?, get("CurrDIDir")?);
    if ns != 0.0 && ns_ref <= 0.0 {
        return Err(sea
            .get("CurrNSRef")?
            .err("is not positive", "give the near-surface current's depth in m"));
    }
    let ns_mean = if ns_ref <= depth {
        ns * ns_ref / (2.0 * depth)
    } else {
        ns * (1.0 - depth / (2.0 * ns_ref))
    };
    let along = |v: f64, deg: f64| [v * deg.to_radians().cos(), v * deg.to_radians().sin()];
    let parts = [along(0.875 * ss, ss_dir), along(ns_mean, ns_dir), along(di, di_dir)];
    let u = [0, 1].map(|k| parts.iter().map(|p| p[k]).sum::<f64>());
    let from = format!("[m/s] {} = 1: HydroDyn's profile averaged over the depth", m.from());
    e.put("environment", None, "current", array(&[u[0], u[1], 0.0]), from);
    if ss != 0.0 || ns != 0.0 {
        let top = [along(ss, ss_dir), along(ns, ns_dir), along(di, di_dir)];
        let s = [0, 1].map(|k| top.iter().map(|p| p[k]).sum::<f64>());
        notes.push(Note {
            key: Some("environment.current".into()),
            ..note(
                m,
                format!(
                    "CurrSSV0 = {ss} m/s, CurrNSV0 = {ns} m/s: HydroDyn's current varies with depth, vfmoor's is \
                     uniform: its depth average [{:.4}, {:.4}] m/s (at the still-water level it is [{:.4}, {:.4}] m/s)",
                    u[0], u[1], s[0], s[1]
                ),
            )
        });
    }
    Ok(())
}

/// OpenFAST's peak-shape parameter for `DEFAULT`: IEC 61400-3's, from Tp / sqrt(Hs)
/// (SeaState's `WavePkShpDefault`).
pub fn default_gamma(hs: f64, tp: f64) -> f64 {
    let r = tp / hs.sqrt();
    if r <= 3.6 {
        5.0
    } else if r >= 5.0 {
        1.0
    } else {
        (5.75 - 1.15 * r).exp()
    }
}

/// `[waves]`: WaveMod 0, 1 (and 1P#) or 2; the others refused.
pub fn put_waves(sea: &Source, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let Some(m) = sea.find("WaveMod") else {
        e.put(
            "waves",
            None,
            "kind",
            Value::String("still".into()),
            "the file gives no WaveMod: still water",
        );
        return Ok(());
    };
    let code = m.text().to_ascii_uppercase();
    let kind = match code.as_str() {
        "0" => "still",
        "1" => "regular",
        c if c.starts_with("1P") => {
            notes.push(note(
                &m,
                format!("WaveMod = {}: vfmoor's regular wave starts at phase 0", m.raw()),
            ));
            "regular"
        }
        "2" => "jonswap",
        _ => {
            return Err(m.err(
                format!(
                    "= {}: vfmoor's seas are still water, a regular wave or a JONSWAP spectrum",
                    m.raw()
                ),
                "use WaveMod = 0, 1 or 2",
            ))
        }
    };
    e.put(
        "waves",
        None,
        "kind",
        Value::String(kind.into()),
        format!("{} = {}", m.from(), m.raw()),
    );
    if kind == "still" {
        return Ok(());
    }
    let (hs, hv) = (sea.get("WaveHs")?.f64()?, sea.get("WaveHs")?);
    let (tp, tv) = (sea.get("WaveTp")?.f64()?, sea.get("WaveTp")?);
    if kind == "regular" {
        e.num("waves", "height", hs, format!("[m] {}", hv.from()));
        e.num("waves", "period", tp, format!("[s] {}", tv.from()));
    } else {
        e.num("waves", "hs", hs, format!("[m] {}", hv.from()));
        e.num("waves", "tp", tp, format!("[s] {}", tv.from()));
        put_spectrum(sea, hs, tp, e, notes)?;
    }
    if let Some(d) = sea.find("WaveDir") {
        e.num("waves", "direction", d.f64()?, format!("[deg] {}", d.from()));
    }
    wave_notes(sea, kind, notes)
}

/// The JONSWAP sea's peak shape and seed.
fn put_spectrum(sea: &Source, hs: f64, tp: f64, e: &mut Entries, notes: &mut Vec<Note>) -> Result<(), Error> {
    let g = sea.get("WavePkShp")?;
    match g.f64_or_default()? {
        Some(v) => e.num("waves", "gamma", v, g.from()),
        None if hs > 0.0 && tp > 0.0 => {
            let v = default_gamma(hs, tp);
            let from = format!(
                "{} DEFAULT: IEC 61400-3's from Tp / sqrt(Hs) = {:.4}",
                g.from(),
                tp / hs.sqrt()
            );
            e.num("waves", "gamma", v, from);
        }
        None => {
            return Err(g.err(
                "= DEFAULT with WaveHs or WaveTp not positive",
                "give positive WaveHs and WaveTp",
            ))
        }
    }
    let s1 = sea.get("WaveSeed(1)")?;
    let a = s1.int()?;
    let b = match sea.find("WaveSeed(2)") {
        Some(v) if v.text().eq_ignore_ascii_case("ranlux") => 0,
        Some(v) => v.int()?,
        None => 0,
    };
    // The two 32-bit seeds as one seed of vfmoor's generator, below 2^63 (a TOML integer).
    let seed = (a as u32 as i64) * (1 << 31) + b.rem_euclid(1 << 31);
    let from = format!(
        "{} and WaveSeed(2): (seed 1 mod 2^32) 2^31 + (seed 2 mod 2^31)",
        s1.from()
    );
    e.put("waves", None, "seed", Value::Integer(seed), from);
    notes.push(Note {
        key: Some("waves.seed".into()),
        ..note(
            &s1,
            format!(
                "WaveSeed(1) = {a}, WaveSeed(2) = {}: the sea is vfmoor's own realization of the spectrum (its \
                 components and phases), not OpenFAST's: the seeds set vfmoor's seed {}",
                sea.find("WaveSeed(2)")
                    .map(|v| v.raw().to_string())
                    .unwrap_or_else(|| "absent".into()),
                seed
            ),
        )
    });
    Ok(())
}

/// The notes on what vfmoor's linear, long-crested sea of `kind` leaves out of the file's.
fn wave_notes(sea: &Source, kind: &str, notes: &mut Vec<Note>) -> Result<(), Error> {
    let nonzero = |k: &str| -> Result<Option<Val>, Error> {
        match sea.find(k) {
            Some(v) if v.flag().ok() == Some(true) || number_of(&v)? != 0.0 => Ok(Some(v)),
            _ => Ok(None),
        }
    };
    let mut say = |k: &str, text: &str| -> Result<(), Error> {
        if let Some(v) = nonzero(k)? {
            notes.push(note(&v, format!("{} = {}: {text}", v.key, v.raw())));
        }
        Ok(())
    };
    say(
        "WaveStMod",
        "vfmoor does not stretch the waves: their kinematics stop at the still-water level",
    )?;
    say(
        "WvDiffQTF",
        "second-order (difference-frequency) wave kinematics are not carried over",
    )?;
    say(
        "WvSumQTF",
        "second-order (sum-frequency) wave kinematics are not carried over",
    )?;
    say("ConstWaveMod", "the constrained wave is not carried over")?;
    say("MCFD", "MacCamy-Fuchs diffraction is not carried over")?;
    say(
        "WvCrntMod",
        "vfmoor adds the current to the waves without their interaction",
    )?;
    if kind != "jonswap" {
        return Ok(());
    }
    say(
        "WaveDirMod",
        "vfmoor's sea is long-crested, along WaveDir (no directional spreading)",
    )?;
    say(
        "WaveNDAmp",
        "vfmoor's amplitudes are the spectrum's, not normally distributed",
    )?;
    if let Some(lo) = sea.find("WvLowCOff") {
        let hi = sea.find("WvHiCOff").map(|v| v.raw().to_string()).unwrap_or_default();
        let (a, b) = (crate::waves::BAND_LOW, crate::waves::BAND_HIGH);
        notes.push(note(
            &lo,
            format!(
                "WvLowCOff = {}, WvHiCOff = {hi} rad/s, WaveTMax, WaveDT: vfmoor's sea is waves.components (200) \
                 components in equal bins from {a} to {b} times the peak frequency, each at a random point of its bin",
                lo.raw()
            ),
        ));
    }
    Ok(())
}

/// A switch's value as a number (a flag's False is 0).
fn number_of(v: &Val) -> Result<f64, Error> {
    match v.flag() {
        Ok(b) => Ok(if b { 1.0 } else { 0.0 }),
        Err(_) => v.f64(),
    }
}
