//! `[platform.potential]` resolved: the WAMIT files read and made dimensional, moved to the
//! reference point, and the radiation memory prepared for the coupling step (docs/platform.md).

use super::spec::PotentialSpec;
use crate::hydro::radiation::{aligned_t_max, RadiationKernel};
use crate::hydro::radiation_fit::{fit, FitOptions};
use crate::hydro::state_space::StateSpace;
use crate::hydro::{wamit, Radiation};
use crate::line::Environment;
use crate::platform::potential::{transfer, Coefficients, DriftMode, Memory};
use crate::Error;
use nalgebra::{Matrix6, Vector3};
use std::path::{Path, PathBuf};
use std::sync::Arc;

const KEY: &str = "platform.potential";

/// A file of the WAMIT root `root` (relative to the case file `file`) with extension `ext`.
fn beside(file: &Path, root: &str, ext: &str) -> PathBuf {
    let dir = file.parent().unwrap_or(Path::new("."));
    dir.join(format!("{root}.{ext}"))
}

fn relative(file: &Path, name: &str) -> PathBuf {
    file.parent().unwrap_or(Path::new(".")).join(name)
}

/// The most samples a convolution kernel may have: 100,000, 2000 s at a 20 ms coupling step
/// (29 MB of kernel, a 6x6 matrix a sample, and 4.8 MB of history per realization).
const MAX_KERNEL_SAMPLES: f64 = 1e5;

/// The coefficients of `p` for coupling steps of `dt` [s] in `env`.
pub fn coefficients(p: &PotentialSpec, env: &Environment, file: &Path, dt: f64) -> Result<Arc<Coefficients>, Error> {
    super::checks::positive(
        file,
        &format!("{KEY}.ulen"),
        p.ulen,
        "WAMIT's length scale WAMITULEN in m, e.g. 1",
    )?;
    let (rho, g, l) = (env.rho_water, env.gravity, p.ulen);
    let radiation = wamit::read_radiation(beside(file, &p.root, "1"), l, rho)?;
    let excitation = wamit::read_excitation(beside(file, &p.root, "3"), l, rho, g)?;
    let hst = wamit::read_hydrostatics(beside(file, &p.root, "hst"), l, rho, g)?;
    let origin = Vector3::from(p.origin);
    let j = transfer(&origin);
    let moved = |a: &Matrix6<f64>| j.transpose() * a * j;
    let mut notes = vec![format!(
        "potential flow from {}.1/.3/.hst: {} frequencies, {} headings",
        p.root,
        radiation.omega.len(),
        excitation.headings.len()
    )];
    let memory = memory(p, &radiation, file, dt, &mut notes)?;
    let drift = drift(p, env, file)?.map(|(q, m)| (moved_drift(q, &j), m));
    if let Some((q, mode)) = &drift {
        notes.push(format!(
            "slow drift ({mode:?}) from a QTF diagonal of {} frequencies",
            q.omega.len()
        ));
    }
    Ok(Arc::new(Coefficients {
        a_inf: moved(&radiation.a_inf),
        c_hst: moved(&hst.c),
        memory,
        radiation: Radiation {
            added_mass: radiation.added_mass.iter().map(moved).collect(),
            damping: radiation.damping.iter().map(moved).collect(),
            a_inf: moved(&radiation.a_inf),
            a_zero: moved(&radiation.a_zero),
            omega: radiation.omega,
        },
        excitation: moved_excitation(excitation, &j),
        drift,
        origin,
        notes,
    }))
}

/// The radiation memory of `p.radiation`.
fn memory(p: &PotentialSpec, r: &Radiation, file: &Path, dt: f64, notes: &mut Vec<String>) -> Result<Memory, Error> {
    match p.radiation.as_str() {
        "none" => {
            notes.push("radiation memory: none (A_inf alone)".into());
            Ok(Memory::None)
        }
        "convolution" => convolution(p, r, file, dt, notes),
        "state-space" => {
            // A file only when named: a `.ss` beside the WAMIT files is often a coarse fit (the
            // VolturnUS-S one misses B(omega) by up to 95 % in surge-pitch), and the fit
            // below reports its own error.
            let ss = match p.state_space.as_ref().map(|s| relative(file, s)) {
                Some(path) => {
                    notes.push(format!("radiation memory: the state space of {}", path.display()));
                    StateSpace::read_ss(&path)?
                }
                None => {
                    let (ss, report) = fit(r, &FitOptions::default()).map_err(|e| {
                        Error::input(
                            file,
                            format!("{KEY}.radiation"),
                            e.to_string(),
                            "give a state-space file (`state_space`) or use \"convolution\"",
                        )
                    })?;
                    let worst = report.entries.iter().map(|e| e.damping_error).fold(0.0, f64::max);
                    notes.push(format!(
                        "radiation memory: a state space fitted from the .1 file: {} states over {} kernel entries, \
                         largest error of B(omega) {:.2} % of its entry's peak",
                        report.states,
                        report.entries.len(),
                        100.0 * worst
                    ));
                    ss
                }
            };
            Ok(Memory::StateSpace(Arc::new(ss.discretize(dt))))
        }
        other => Err(Error::input(
            file,
            format!("{KEY}.radiation"),
            format!("= {other:?} is not a radiation model"),
            "use \"state-space\", \"convolution\" or \"none\"",
        )),
    }
}

/// The convolution memory of `p` over its `radiation_tmax`, lengthened to the `.1` file's grid.
fn convolution(
    p: &PotentialSpec,
    r: &Radiation,
    file: &Path,
    dt: f64,
    notes: &mut Vec<String>,
) -> Result<Memory, Error> {
    super::checks::positive(
        file,
        &format!("{KEY}.radiation_tmax"),
        p.radiation_tmax,
        "analysis time in s, e.g. 60",
    )?;
    // Lengthened to put the file's frequencies on the kernel's grid: at HydroDyn's 60 s
    // the VolturnUS-S's B(omega) comes back up to 53 % off, at 62.83 s within 0.5 %.
    let t_max = aligned_t_max(r, dt, p.radiation_tmax);
    let samples = t_max / dt;
    if samples > MAX_KERNEL_SAMPLES {
        return Err(Error::input(
            file,
            format!("{KEY}.radiation_tmax"),
            format!(
                "= {} s over the coupling step {dt} s is {samples:.0} kernel samples ({:.0} MB of kernel, \
                 {:.0} MB of history per realization), more than {MAX_KERNEL_SAMPLES:.0}",
                p.radiation_tmax,
                samples * 288.0 / 1e6,
                samples * 48.0 / 1e6
            ),
            "give a shorter radiation_tmax (60 s is HydroDyn's default), a longer simulation.dt, or \
             radiation = \"state-space\"",
        ));
    }
    let k = RadiationKernel::new(r, dt, t_max).map_err(|e| {
        Error::input(
            file,
            format!("{KEY}.radiation_tmax"),
            e.to_string(),
            "give at least one coupling step",
        )
    })?;
    notes.push(format!(
        "radiation memory: convolution over {t_max:.2} s ({} s asked, lengthened to put the .1 \
         file's frequencies on the kernel's grid), {} steps",
        p.radiation_tmax,
        k.steps()
    ));
    Ok(Memory::Convolution(Arc::new(k)))
}

/// The slow drift of `p.drift`.
fn drift(
    p: &PotentialSpec,
    env: &Environment,
    file: &Path,
) -> Result<Option<(crate::hydro::DriftQtf, DriftMode)>, Error> {
    let mode = match p.drift.as_str() {
        "none" => return Ok(None),
        "mean" => DriftMode::Mean,
        "newman" => DriftMode::Newman,
        other => {
            return Err(Error::input(
                file,
                format!("{KEY}.drift"),
                format!("= {other:?} is not a slow-drift model"),
                "use \"none\", \"mean\" or \"newman\"",
            ))
        }
    };
    let path = match &p.drift_file {
        Some(f) => relative(file, f),
        None => beside(file, &p.root, "12d"),
    };
    let (rho, g, l) = (env.rho_water, env.gravity, p.ulen);
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let q = match ext {
        "8" | "9" => wamit::read_drift_mean(&path, l, rho, g)?,
        _ => wamit::read_drift_12d(&path, l, rho, g)?,
    };
    Ok(Some((q, mode)))
}

/// Loads per unit amplitude at the WAMIT origin moved to the reference point: J^T X.
fn moved_excitation(mut x: crate::hydro::Excitation, j: &Matrix6<f64>) -> crate::hydro::Excitation {
    let jt = j.transpose().map(|v| nalgebra::Complex::new(v, 0.0));
    for row in &mut x.x {
        *row = (jt * nalgebra::Vector6::from(*row)).into();
    }
    x
}

/// Mean loads per square amplitude at the WAMIT origin moved to the reference point: J^T q.
fn moved_drift(mut q: crate::hydro::DriftQtf, j: &Matrix6<f64>) -> crate::hydro::DriftQtf {
    for row in &mut q.q {
        *row = (j.transpose() * nalgebra::Vector6::from(*row)).into();
    }
    q
}
