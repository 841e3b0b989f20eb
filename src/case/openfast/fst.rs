//! The OpenFAST driver file (`.fst`): which modules run, the environment, the simulated time and
//! step, and the module files. What vfmoor cannot run is refused (a model without HydroDyn or
//! MoorDyn, SubDyn, a flexible-blade or simplified structural model); what it runs without
//! (aerodynamics, control, ice) is noted.

use super::entries::{Entries, Note};
use super::lex::{Source, Val};
use crate::Error;

/// The driver file's switches and files, read.
pub struct Fst<'a> {
    pub src: &'a Source,
    pub ed_file: Val<'a>,
    pub hydro_file: Val<'a>,
    /// OpenFAST 4's SeaState file, where the model has one (CompSeaSt = 1).
    pub sea_file: Option<Val<'a>>,
    pub mooring_file: Val<'a>,
}

/// A switch of the driver file that must have one of `allowed` values, else the refusal `why`.
fn switch(src: &Source, key: &str, allowed: &[i64], why: &str, fix: &str) -> Result<Option<i64>, Error> {
    let Some(v) = src.find(key) else { return Ok(None) };
    // FAST v8's flags (CompHydro True) read as 1 and 0.
    let n = match v.flag() {
        Ok(b) => b as i64,
        Err(_) => v.int()?,
    };
    if !allowed.contains(&n) {
        return Err(v.err(format!("= {n}: {why}"), fix));
    }
    Ok(Some(n))
}

/// Reads the driver file's switches and files; refuses what vfmoor cannot run.
pub fn read(src: &Source) -> Result<Fst<'_>, Error> {
    switch(
        src,
        "CompElast",
        &[1],
        "vfmoor reads ElastoDyn's rigid-body masses only (not BeamDyn's blades, not the simplified ElastoDyn)",
        "set CompElast = 1 and give the ElastoDyn blade files",
    )?;
    switch(
        src,
        "CompHydro",
        &[1],
        "vfmoor's platform needs HydroDyn's model",
        "set CompHydro = 1 and give HydroFile",
    )?;
    switch(
        src,
        "CompSub",
        &[0],
        "vfmoor's platform is rigid (no SubDyn substructure)",
        "set CompSub = 0",
    )?;
    switch(
        src,
        "CompMooring",
        &[3],
        "vfmoor reads MoorDyn decks only",
        "set CompMooring = 3 and give a MoorDyn input file as MooringFile",
    )?;
    switch(
        src,
        "MHK",
        &[0],
        "vfmoor models wind turbines (no marine hydrokinetic turbine)",
        "set MHK = 0",
    )?;
    let seast = switch(src, "CompSeaSt", &[0, 1], "is not a SeaState switch", "give 0 or 1")?;
    src.get("CompMooring")?;
    let sea_file = match seast {
        Some(1) => Some(src.get("SeaStFile")?),
        _ => None,
    };
    Ok(Fst {
        src,
        ed_file: src.get("EDFile")?,
        hydro_file: src.get("HydroFile")?,
        sea_file,
        mooring_file: src.get("MooringFile")?,
    })
}

/// The notes of the modules vfmoor runs without: aerodynamics and inflow, control, ice.
pub fn module_notes(src: &Source, rotor: &str, notes: &mut Vec<Note>) -> Result<(), Error> {
    let file = src.path.display().to_string();
    let on = |key: &str| -> Result<Option<(usize, i64)>, Error> {
        let Some(v) = src.find(key) else { return Ok(None) };
        let n = match v.flag() {
            Ok(b) => b as i64,
            Err(_) => v.int()?,
        };
        Ok((n != 0).then_some((v.line(), n)))
    };
    if let Some((line, n)) = on("CompAero")? {
        let inflow = on("CompInflow")?.map(|_| " and InflowWind's wind").unwrap_or_default();
        notes.push(Note {
            file: file.clone(),
            line: Some(line),
            key: Some("wind".into()),
            text: format!(
                "CompAero = {n}: the aerodynamic loads{inflow} are not carried over (vfmoor runs no AeroDyn); vfmoor's \
                 rotor is a thrust disc: give [rotor] {rotor} and [wind] speed = the hub-height wind in m/s (with \
                 rotor.ct_table, the rotor's C_T curve), as cases/oc3_lc2.toml does"
            ),
        });
    }
    if let Some((line, n)) = on("CompServo")? {
        notes.push(Note {
            file: file.clone(),
            line: Some(line),
            key: None,
            text: format!(
                "CompServo = {n}: ServoDyn's control (pitch, torque, yaw, the controller) is not carried over: the \
                 rotor runs at a fixed speed (rotor.rpm) and the blades at a fixed pitch"
            ),
        });
    }
    if let Some((line, n)) = on("CompIce")? {
        notes.push(Note {
            file,
            line: Some(line),
            key: None,
            text: format!("CompIce = {n}: ice loads are not carried over"),
        });
    }
    Ok(())
}

/// `[simulation]`: TMax, DT, DT_Out; vfmoor chooses the mooring step.
pub fn put_simulation(src: &Source, e: &mut Entries) -> Result<f64, Error> {
    let tmax = src.get("TMax")?;
    let dt = src.get("DT")?;
    let (t, h) = (tmax.f64()?, dt.f64()?);
    // Steps below a microsecond, or a run of more than ten thousand hours, are no model's: the
    // radiation kernel and the records would not fit in memory.
    if !(t > 0.0 && t <= 3.6e7 && (1e-6..=10.0).contains(&h)) {
        return Err(dt.err(
            format!("TMax = {t} s, DT = {h} s"),
            "give a run time up to 3.6e7 s and a time step from 1e-6 to 10 s",
        ));
    }
    e.num("simulation", "duration", t, format!("[s] {}", tmax.from()));
    e.num("simulation", "dt", h, format!("coupling step [s] {}", dt.from()));
    let auto = "vfmoor's stable step (MoorDyn's dtM is not used)";
    e.put(
        "simulation",
        None,
        "mooring_dt",
        toml::Value::String("auto".into()),
        auto,
    );
    match src.find("DT_Out") {
        Some(v) if !v.is_default() => {
            let out = v.f64()?;
            e.num("simulation", "output_dt", out, format!("[s] {}", v.from()));
        }
        Some(v) => e.num("simulation", "output_dt", h, format!("[s] {} default: DT", v.from())),
        None => e.num("simulation", "output_dt", h, "[s] DT (the file gives no DT_Out)"),
    }
    Ok(h)
}
