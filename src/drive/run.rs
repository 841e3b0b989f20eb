//! `vfmoor run`: a case from its static state to the end, or to its first failure with
//! everything so far on disk.

use super::coupled::CoupledBatch;
use super::driver::{initial_statics, run_loop, warn_statics, Driver, Row};
use super::factory::{self, Water};
use super::outputs::RunOutputs;
use super::prescribed::Prescribed;
use super::summary::{self, PlatformSummary, RunInfo, RunReport, RunStatus, RunSummary, StatsWindows};
use crate::backend::BackendChoice;
use crate::case::Case;
use crate::gpu::Precision;
use crate::output::SeriesWriter;
use crate::statics::Statics;
use crate::Error;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
    /// Also write MoorDyn's `.out` table (`output.moordyn_out`).
    pub moordyn_out: bool,
    /// Replace the outputs of an earlier run in `out_dir` (else a folder with files is refused).
    pub force: bool,
    /// No notes on stderr (warnings and errors still show).
    pub quiet: bool,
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
            moordyn_out: false,
            force: false,
            quiet: false,
        }
    }
}

/// Runs a case to completion, or to its first failure with everything so far on disk.
pub fn run(case: &Case, opts: &RunOptions) -> Result<RunReport, Error> {
    let t_total = Instant::now();
    check_out_dir(&opts.out_dir, opts.force)?;
    if opts.stats_from > case.duration {
        eprintln!(
            "warning: --stats-from {} s is after the end of the run ({} s): the steady statistics will be empty",
            opts.stats_from, case.duration
        );
    }
    let st = initial_statics(case)?;
    let static_wall = t_total.elapsed().as_secs_f64();
    warn_statics(case, &st);
    let target = factory::resolve(case, opts.backend, opts.precision, None)?;
    if !opts.quiet {
        if let Some(n) = target.note() {
            eprintln!("{n}");
        }
        if let Some(a) = target.adapter() {
            eprintln!("gpu adapter: {a}");
        }
    }
    let backend = factory::make(case, &st, 1, Water::of(case), &target)?;
    // The folder is made once the run can start: a case that fails its statics or its backend
    // leaves none.
    clear_out_dir(&opts.out_dir, opts.force)?;
    let ts_path = opts.out_dir.join("timeseries.csv");
    let summary_path = opts.out_dir.join("summary.json");
    let mut driver: Box<dyn Driver + '_> = match &case.coupled {
        Some(cp) => Box::new(CoupledBatch::new(case, vec![cp], backend)),
        None => Box::new(Prescribed::new(case, backend)),
    };
    let mut extra = RunOutputs::create(
        case,
        driver.layout().names(),
        &opts.out_dir,
        opts.stats_from,
        opts.moordyn_out,
    )?;
    let mut writer = SeriesWriter::create(&ts_path, extra.names().to_vec(), opts.stats_from)?;
    let rows = extra.rows();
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
    let failure = rayon::scope(|_| {
        run_loop(
            driver.as_mut(),
            case,
            rows,
            &mut |r: Row<'_>| writer.write(r.t, extra.row(r.t, r.values, r.positions, r.forces, r.velocities)?),
            &mut tick,
        )
    })?;
    if progress {
        eprintln!();
    }
    let wall = t_loop.elapsed().as_secs_f64();
    // What the record makes (range graphs, the VTK index), a failed run's too.
    let files = extra.finish()?;
    let summary = summarize(case, opts, &st, driver.as_ref(), &target, &writer, static_wall, wall);
    summary::finish(summary, failure, t_total, ts_path, summary_path, files)
}

/// Refuses an output folder that holds files, unless `force`.
fn check_out_dir(dir: &Path, force: bool) -> Result<(), Error> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Ok(());
    };
    let names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().to_string())
        .collect();
    let run_folder = names.iter().any(|n| n == "summary.json" || n == "timeseries.csv");
    if names.is_empty() || (force && run_folder) {
        return Ok(());
    }
    if force {
        return Err(Error::input(
            dir,
            "--out",
            "holds files but no summary.json or timeseries.csv: it is not a run's folder, and --force only replaces a run's outputs",
            "give a new or empty folder",
        ));
    }
    let shown = names.iter().take(4).cloned().collect::<Vec<_>>().join(", ");
    Err(Error::input(
        dir,
        "--out",
        format!(
            "the folder holds files ({shown}{})",
            if names.len() > 4 { ", ..." } else { "" }
        ),
        "give a new or empty folder, or add --force to delete what it holds and write this run there",
    ))
}

/// Creates the output folder, first emptying it with `force`, so that no two runs' files mix.
fn clear_out_dir(dir: &Path, force: bool) -> Result<(), Error> {
    if force && dir.is_dir() {
        for e in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?.flatten() {
            let p = e.path();
            let r = if p.is_dir() {
                std::fs::remove_dir_all(&p)
            } else {
                std::fs::remove_file(&p)
            };
            r.map_err(|e| Error::io(&p, e))?;
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))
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
        windows: StatsWindows {
            channels: [0.0, simulated],
            steady: (!steady.is_empty()).then_some([opts.stats_from, simulated]),
        },
        channels,
        steady,
        statics: st.lines.clone(),
        platform: case.coupled.as_ref().map(|cp| {
            let mp = &cp.model.mass;
            PlatformSummary {
                mass: mp.mass,
                cm: [mp.cm.x, mp.cm.y, mp.cm.z],
                inertia_diagonal: [mp.inertia[(0, 0)], mp.inertia[(1, 1)], mp.inertia[(2, 2)]],
                rotor_ct_table: cp
                    .model
                    .rotor
                    .as_ref()
                    .map(|r| r.ct_table.iter().map(|&(u, c)| [u, c]).collect()),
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
