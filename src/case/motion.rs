//! `[motion]`: the prescribed motion of the platform reference point, as sinusoids, a table
//! read from a CSV file, or displacement RAOs in the case's sea ([`super::rao`]).

use super::checks::{non_negative, positive};
use super::motion_table::read_motion_table;
use super::spec::{CaseFile, MotionSpec, SinusoidSpec};
use crate::motion::{Motion, Sinusoid, DOF_NAMES};
use crate::waves::Waves;
use crate::Error;
use std::path::Path;

/// The prescribed motion of `[motion]` (fixed when absent) in the case's sea `sea`.
pub fn resolve_motion(spec: &CaseFile, file: &Path, sea: &Waves) -> Result<Motion, Error> {
    let Some(m) = &spec.motion else {
        return Ok(Motion::Fixed);
    };
    refuse_foreign_keys(m, file)?;
    let sins: [Option<SinusoidSpec>; 6] = [m.surge, m.sway, m.heave, m.roll, m.pitch, m.yaw];
    match m.kind.as_str() {
        "sinusoid" => sinusoids(m, &sins, file),
        "rao" => {
            if let Some(i) = sins.iter().position(Option::is_some) {
                return Err(Error::input(
                    file,
                    format!("motion.{}", DOF_NAMES[i]),
                    "is a sinusoid but kind = \"rao\"",
                    "remove the sinusoids or set kind = \"sinusoid\"",
                ));
            }
            super::rao::resolve(m, file, sea)
        }
        "table" => {
            if let Some(i) = sins.iter().position(Option::is_some) {
                return Err(Error::input(
                    file,
                    format!("motion.{}", DOF_NAMES[i]),
                    "is a sinusoid but kind = \"table\"",
                    "remove the sinusoids or set kind = \"sinusoid\"",
                ));
            }
            let rel = m.file.as_ref().ok_or_else(|| {
                Error::input(
                    file,
                    "motion.file",
                    "is missing for kind = \"table\"",
                    "add file = \"motion.csv\" (columns time,surge,sway,heave,roll,pitch,yaw)",
                )
            })?;
            let path = file.parent().unwrap_or(Path::new(".")).join(rel);
            read_motion_table(&path).map_err(|e| match e {
                Error::Io { cause, .. } => Error::input(
                    file,
                    "motion.file",
                    format!("= \"{rel}\": cannot read {}: {cause}", path.display()),
                    "give the motion table's path relative to the case file (columns time,surge,...,yaw)",
                ),
                e => e,
            })
        }
        other => Err(Error::input(
            file,
            "motion.kind",
            format!("\"{other}\" is not a motion kind"),
            "use \"sinusoid\", \"table\" or \"rao\"",
        )),
    }
}

/// The sinusoids of kind = "sinusoid", each with its ramp (its own, else `motion.ramp`).
fn sinusoids(m: &MotionSpec, sins: &[Option<SinusoidSpec>; 6], file: &Path) -> Result<Motion, Error> {
    if m.file.is_some() {
        return Err(Error::input(
            file,
            "motion.file",
            "is given with kind = \"sinusoid\"",
            "remove `file`, or set kind = \"table\" or \"rao\"",
        ));
    }
    let ramp = m.ramp.unwrap_or(0.0);
    non_negative(file, "motion.ramp", ramp, "ramp time in s (0 for none)")?;
    let mut out = [None; 6];
    for (i, s) in sins.iter().enumerate() {
        if let Some(s) = s {
            let key = |k: &str| format!("motion.{}.{k}", DOF_NAMES[i]);
            positive(file, &key("period"), s.period, "period in s")?;
            let ramp = s.ramp.unwrap_or(ramp);
            non_negative(file, &key("ramp"), ramp, "ramp time in s (0 for none)")?;
            out[i] = Some(Sinusoid {
                amplitude: s.amplitude,
                period: s.period,
                phase: s.phase,
                ramp,
            });
        }
    }
    Ok(Motion::Sinusoid(out))
}

/// Refuses the keys of one motion kind given with another.
fn refuse_foreign_keys(m: &MotionSpec, file: &Path) -> Result<(), Error> {
    let rao_only = [
        ("ulen", m.ulen.is_some()),
        ("phase", m.phase.is_some()),
        ("mean", m.mean.is_some()),
        ("drift_file", m.drift_file.is_some()),
    ];
    if m.kind != "rao" {
        if let Some((k, _)) = rao_only.iter().find(|(_, given)| *given) {
            return Err(Error::input(
                file,
                format!("motion.{k}"),
                format!("is a key of kind = \"rao\", given with kind = \"{}\"", m.kind),
                format!("remove `{k}`, or set kind = \"rao\""),
            ));
        }
    }
    if m.kind != "sinusoid" && m.ramp.is_some() {
        let fix = if m.kind == "rao" {
            "remove it: an RAO-driven motion starts with its sea's ramp, `waves.ramp`"
        } else {
            "remove it: a table is followed as given (start it at rest)"
        };
        return Err(Error::input(
            file,
            "motion.ramp",
            format!("is given with kind = \"{}\"", m.kind),
            fix,
        ));
    }
    Ok(())
}
