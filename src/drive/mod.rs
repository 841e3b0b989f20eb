//! Drives a case through time: one loop for prescribed-motion and coupled runs, with outputs
//! streamed to disk as they are made.
//!
//! - [`factory`]: where a backend request lands, and the line backend of a case;
//! - [`channels`]: the output channels and how a row is filled;
//! - [`prescribed`] and [`coupled`]: the two drivers of the loop;
//! - [`summary`]: `summary.json`, typed, and the writer that finishes a run.

pub mod channels;
pub mod coupled;
pub mod factory;
pub mod prescribed;
pub mod summary;

use crate::backend::{BackendChoice, LineBackend};
use crate::case::Case;
use crate::gpu::Precision;
use crate::motion::Pose;
use crate::output::SeriesWriter;
use crate::statics::{self, Statics};
use crate::vec3::V3;
use crate::Error;
use channels::{Frame, Layout};
use coupled::{initial_state, pose, CoupledBatch, CoupledTimings};
use factory::Water;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;
use summary::{PlatformSummary, RunInfo, RunStatus, RunSummary};

/// Options of `vfmoor run`.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Output folder (created).
    pub out_dir: PathBuf,
    /// Start of the steady statistics window [s].
    pub stats_from: f64,
    /// Show progress on stderr (only when it is a terminal).
    pub progress: bool,
    /// Backend and precision (default: the case file's).
    pub backend: Option<BackendChoice>,
    pub precision: Option<Precision>,
}

impl RunOptions {
    /// Output to `out_dir`, statistics from `stats_from`, no progress, the case's backend.
    pub fn new(out_dir: impl Into<PathBuf>, stats_from: f64) -> RunOptions {
        RunOptions {
            out_dir: out_dir.into(),
            stats_from,
            progress: false,
            backend: None,
            precision: None,
        }
    }
}

/// What a finished run reports.
#[derive(Clone, Debug)]
pub struct RunReport {
    pub summary: RunSummary,
    pub timeseries: PathBuf,
    pub summary_path: PathBuf,
}

/// A batch of realizations that advances one coupling step at a time and reports its rows.
pub trait Driver: Send {
    /// The channels of its rows.
    fn layout(&self) -> &Layout;
    /// Realizations it advances.
    fn realizations(&self) -> usize;
    /// Coupling steps done.
    fn steps_done(&self) -> usize;
    /// The line backend.
    fn backend(&self) -> &dyn LineBackend;
    /// One coupling step of every realization.
    fn step(&mut self) -> Result<(), Error>;
    /// Realization `r`'s row at the current time.
    fn frame(&self, r: usize) -> Frame<'_>;
    /// Wall time of the platform and line parts (coupled runs).
    fn timings(&self) -> Option<CoupledTimings> {
        None
    }
}

/// Fairlead positions of every line at `pose`.
pub fn fairleads(case: &Case, pose: &Pose, out: &mut [V3]) {
    for (o, p) in out.iter_mut().zip(&case.system.lines) {
        *o = pose.to_global(p.fairlead_body);
    }
}

/// The pose the case starts from: the initial offsets of a coupled case, else the motion at 0.
pub fn initial_pose(case: &Case) -> Pose {
    match &case.coupled {
        Some(cp) => pose(&initial_state(cp)),
        None => case.motion.pose_at(0.0),
    }
}

/// Static solution at the case's initial pose.
pub fn initial_statics(case: &Case) -> Result<Statics, Error> {
    statics::solve(&case.system, &initial_pose(case), &case.water, &case.statics)
}

/// Warns on stderr for every line whose dynamic relaxation stopped before the tolerance.
pub fn warn_unconverged(case: &Case, st: &Statics) {
    for (i, l) in st.lines.iter().enumerate() {
        if !l.converged {
            eprintln!(
                "warning: line {}: dynamic relaxation stopped at {:.0} s pseudo time with node speed {:.2e} m/s above the tolerance {:.1e} m/s (raise statics.max_time)",
                i + 1, l.relaxation_time, l.residual_speed, case.statics.tolerance
            );
        }
    }
}

/// Where a row goes: `sink(realization, time, row)`.
pub type RowSink<'a> = dyn FnMut(usize, f64, &[f64]) -> Result<(), Error> + 'a;

/// Runs `driver` from where it is to the end of the case: every `output_every` steps each
/// realization's row goes to `sink(r, t, row)`, and `tick(steps done)` follows every step. The
/// row at t = 0 goes first when nothing has run yet. Returns the failure that stopped it early,
/// if one did (an error of `sink` is returned as the error).
pub fn run_loop(
    driver: &mut dyn Driver,
    case: &Case,
    sink: &mut RowSink<'_>,
    tick: &mut dyn FnMut(usize),
) -> Result<Option<Error>, Error> {
    let mut row = vec![0.0; driver.layout().len()];
    let mut emit = |d: &dyn Driver, row: &mut [f64]| -> Result<(), Error> {
        let t = d.steps_done() as f64 * case.dt;
        for r in 0..d.realizations() {
            d.layout().fill(&d.frame(r), row);
            sink(r, t, row)?;
        }
        Ok(())
    };
    if driver.steps_done() == 0 {
        emit(driver, &mut row)?;
    }
    for n in driver.steps_done()..case.coupling_steps() {
        if let Err(e) = driver.step() {
            return Ok(Some(e));
        }
        if (n + 1) % case.output_every == 0 {
            emit(driver, &mut row)?;
        }
        tick(n + 1);
    }
    Ok(None)
}

/// Runs a case to completion, or to its first failure with everything so far on disk.
pub fn run(case: &Case, opts: &RunOptions) -> Result<RunReport, Error> {
    let t_total = Instant::now();
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| Error::io(&opts.out_dir, e))?;
    let ts_path = opts.out_dir.join("timeseries.csv");
    let summary_path = opts.out_dir.join("summary.json");
    let st = initial_statics(case)?;
    let static_wall = t_total.elapsed().as_secs_f64();
    warn_unconverged(case, &st);
    let target = factory::resolve(case, opts.backend, opts.precision, None)?;
    if let Some(n) = target.note() {
        eprintln!("{n}");
    }
    if let Some(a) = target.adapter() {
        eprintln!("gpu adapter: {a}");
    }
    let backend = factory::make(case, &st, 1, Water::of(case), &target)?;
    let mut driver: Box<dyn Driver + '_> = match &case.coupled {
        Some(cp) => Box::new(CoupledBatch::new(case, vec![cp], backend)),
        None => Box::new(prescribed::Prescribed::new(case, backend)),
    };
    let mut writer = SeriesWriter::create(&ts_path, driver.layout().names().to_vec(), opts.stats_from)?;
    let progress = opts.progress && std::io::stderr().is_terminal();
    let t_loop = Instant::now();
    let mut last_report = t_loop;
    let mut tick = |n: usize| {
        if progress && last_report.elapsed().as_secs_f64() > 1.0 {
            last_report = Instant::now();
            let t = n as f64 * case.dt;
            eprint!(
                "\r  t = {t:.1} / {:.1} s ({:.0} % done)",
                case.duration,
                100.0 * t / case.duration
            );
        }
    };
    // The loop runs on a rayon worker so that the backend's per-step fork-join stays inside the
    // pool: injected from a foreign thread, each step pays a wake-up that costs more than the work.
    let failure = rayon::scope(|_| run_loop(driver.as_mut(), case, &mut |_, t, row| writer.write(t, row), &mut tick))?;
    if progress {
        eprintln!();
    }
    let wall = t_loop.elapsed().as_secs_f64();
    let summary = summarize(case, opts, &st, driver.as_ref(), &target, &writer, static_wall, wall);
    summary::finish(summary, failure, t_total, ts_path, summary_path)
}

#[allow(clippy::too_many_arguments)]
fn summarize(
    case: &Case,
    opts: &RunOptions,
    st: &Statics,
    driver: &dyn Driver,
    target: &factory::Target,
    writer: &SeriesWriter,
    static_wall: f64,
    wall: f64,
) -> RunSummary {
    let backend = driver.backend();
    let (h, k) = backend.mooring_step();
    let steps = driver.steps_done();
    let nodes = case.system.nodes_per_realization();
    let node_steps = (steps * k * nodes) as f64;
    let simulated = steps as f64 * case.dt;
    let (channels, steady) = writer.stats();
    let timings = driver.timings();
    RunSummary {
        case: case.path.display().to_string(),
        stats_from: opts.stats_from,
        channels,
        steady,
        statics: st.lines.clone(),
        platform: case.coupled.as_ref().map(|cp| {
            let mp = &cp.model.mass;
            PlatformSummary {
                mass: mp.mass,
                cm: [mp.cm.x, mp.cm.y, mp.cm.z],
                inertia_diagonal: [mp.inertia[(0, 0)], mp.inertia[(1, 1)], mp.inertia[(2, 2)]],
            }
        }),
        run: RunInfo {
            version: env!("CARGO_PKG_VERSION").into(),
            backend: backend.description(),
            precision: target.precision().to_string(),
            adapter: target.adapter().cloned(),
            status: RunStatus::Completed,
            steps,
            dt: case.dt,
            mooring_dt: h,
            substeps: k,
            mooring_dt_limit: case.mooring.limit,
            mooring_dt_limited_by: case.mooring.limit_term.to_string(),
            simulated_seconds: simulated,
            nodes,
            node_steps,
            static_wall_seconds: static_wall,
            wall_seconds: wall,
            platform_wall_seconds: timings.map(|t| t.platform),
            platform_morison_wall_seconds: timings.map(|t| t.platform_morison),
            mooring_wall_seconds: timings.map(|t| t.mooring),
            mooring_kinematics_wall_seconds: timings.map(|_| backend.kinematics_seconds()),
            node_steps_per_second: node_steps / wall.max(1e-12),
            real_time_factor: simulated / wall.max(1e-12),
            error: None,
            total_wall_seconds: 0.0,
        },
    }
}
