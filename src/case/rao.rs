//! RAOs in a case: `[motion] kind = "rao"` (the table read from a WAMIT `.4` or a CSV, driven by
//! the case's sea), and `vfmoor rao`, the RAOs a platform case computes in the frequency domain
//! with its mooring linearised at its initial pose.

use super::model::Case;
use super::motion_table::read_motion_table;
use super::rao_csv;
use super::spec::MotionSpec;
use crate::hydro::{wamit, Excitation};
use crate::motion::rao::DriftTable;
use crate::motion::{Motion, RaoMotion};
use crate::platform::frequency::LinearBody;
use crate::waves::Waves;
use crate::Error;
use nalgebra::Matrix6;
use std::path::{Path, PathBuf};

fn beside(file: &Path, rel: &str) -> PathBuf {
    file.parent().unwrap_or(Path::new(".")).join(rel)
}

/// An error reading the file that `key` names, as that key's error.
fn named(e: Error, file: &Path, key: &str, rel: &str, what: &str) -> Error {
    match e {
        Error::Io { path, cause } => Error::input(
            file,
            key,
            format!("= \"{rel}\": cannot read {}: {cause}", path),
            format!("give the path of {what} relative to the case file"),
        ),
        e => e,
    }
}

/// The RAO table of `[motion]` kind = "rao": a `.4` file (by its extension) or a CSV.
pub fn read_table(m: &MotionSpec, file: &Path) -> Result<Excitation, Error> {
    let rel = m.file.as_deref().ok_or_else(|| {
        Error::input(
            file,
            "motion.file",
            "is missing for kind = \"rao\"",
            "add file = \"rao.csv\" (as `vfmoor rao` writes) or a WAMIT .4 file",
        )
    })?;
    let path = beside(file, rel);
    let lag = match m.phase.as_deref() {
        None | Some("lead") => false,
        Some("lag") => true,
        Some(other) => {
            return Err(Error::input(
                file,
                "motion.phase",
                format!("\"{other}\" is not a phase convention"),
                "use \"lead\" (WAMIT's, the default) or \"lag\" (OrcaFlex's)",
            ))
        }
    };
    let wamit4 = path.extension().is_some_and(|e| e == "4");
    if wamit4 && m.phase.is_some() {
        return Err(Error::input(
            file,
            "motion.phase",
            "is given for a WAMIT .4 file, whose phases lead by definition",
            "remove `phase`",
        ));
    }
    let ulen = m.ulen.unwrap_or(1.0);
    super::checks::positive(file, "motion.ulen", ulen, "WAMIT's length scale ULEN in m")?;
    let table = if wamit4 {
        wamit::read_motion_rao(&path, ulen)
    } else {
        rao_csv::read(&path, lag)
    };
    table.map_err(|e| named(e, file, "motion.file", rel, "the RAO table"))
}

/// The motion of kind = "rao" in `sea`.
pub fn resolve(m: &MotionSpec, file: &Path, sea: &Waves) -> Result<Motion, Error> {
    let table = read_table(m, file)?;
    let mean = m.mean.unwrap_or([0.0; 6]);
    if mean.iter().any(|x| !x.is_finite()) {
        return Err(Error::input(
            file,
            "motion.mean",
            "has a value that is not finite",
            "give surge, sway, heave [m], roll, pitch, yaw [deg]",
        ));
    }
    let drift = match &m.drift_file {
        None => None,
        Some(rel) => match read_motion_table(&beside(file, rel)) {
            Ok(Motion::Table { time, values }) => Some(DriftTable { time, values }),
            Ok(_) => None,
            Err(e) => return Err(named(e, file, "motion.drift_file", rel, "the slow-drift table")),
        },
    };
    RaoMotion::new(&table, sea, mean, drift)
        .map(|r| Motion::Rao(Box::new(r)))
        .map_err(|e| {
            Error::input(
                file,
                "motion.file",
                e,
                "give RAOs at headings that bracket the waves' direction less the mean yaw, or a waves.direction inside them",
            )
        })
}

/// The RAOs of a platform case and what they were computed from.
pub struct ComputedRaos {
    pub table: Excitation,
    /// Undamped natural periods of the coupled modes with A(ω_n), longest first [s].
    pub natural_periods: Vec<f64>,
    /// What the CSV's header says: the case, the pose, the equation, what is left out.
    pub comments: Vec<String>,
}

/// `vfmoor rao`: the frequency-domain RAOs of `case`'s body at its initial pose (the mooring
/// linearised there by finite differences of 1 m and 1 deg).
pub fn compute(case: &Case) -> Result<ComputedRaos, Error> {
    let no = |problem: &str, fix: &str| Error::input(&case.path, "platform", problem, fix);
    let cp = case.coupled.as_ref().ok_or_else(|| {
        no(
            "is missing: RAOs are computed for a platform case",
            "give a case with [platform] and [platform.potential], e.g. cases/iea15_volturnus.toml",
        )
    })?;
    let m = &cp.model;
    let pot = m.potential.as_ref().ok_or_else(|| {
        no(
            "has no [platform.potential]: the RAOs need WAMIT's radiation and excitation",
            "add [platform.potential] with the WAMIT files' root",
        )
    })?;
    let moor = crate::statics::stiffness(&case.system, cp.initial, &case.water, &case.statics, 1.0, 1.0)?;
    let body = LinearBody {
        mass: m.rigid_mass(),
        other_added_mass: m.added_mass - pot.coefficients.a_inf,
        damping: m.b_damp,
        stiffness: m.restoring_at_rest() + Matrix6::from_fn(|i, j| moor.k[i][j]),
        potential: &pot.coefficients,
    };
    let table = body.rao_table();
    let natural_periods = body.natural_periods();
    let mut comments = vec![
        format!("RAOs of {} computed by vfmoor rao", case.path.display()),
        "[-w^2 (M + A(w)) + i w (B(w) + B_lin) + K] xi = X(w, beta) at every WAMIT frequency and heading".into(),
        format!(
            "K with the mooring linearised at the initial pose (surge..yaw {:?} m, deg)",
            cp.initial
        ),
        "left out (not linear): quadratic damping, Morison drag, rotor thrust".into(),
        "units: translations m/m, rotations deg/m; phase deg, leading: x = |R| a cos(w t + phase) for a wave a cos(w t) at the origin".into(),
    ];
    if !m.strips.is_empty() {
        comments.push("the strips' and members' added mass is in M; their drag and Froude-Krylov loads are not".into());
    }
    let fmt: Vec<String> = natural_periods.iter().map(|t| format!("{t:.2}")).collect();
    comments.push(format!(
        "undamped natural periods, coupled modes with A(w_n) [s]: {}",
        fmt.join(", ")
    ));
    Ok(ComputedRaos {
        table,
        natural_periods,
        comments,
    })
}
