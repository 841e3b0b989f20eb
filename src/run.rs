//! The prescribed-motion time loop (method.md section 3 with the platform motion given): statics at
//! the initial pose, then per coupling step the fairlead positions at t_n and t_{n+1} go to the
//! line backend, which runs the k mooring substeps; outputs stream to disk as they are made.

use crate::backend::cpu::CpuBackend;
use crate::backend::LineBackend;
use crate::case::spec::BackendChoice;
use crate::case::Case;
use crate::gpu::backend::{GpuBackend, GpuOptions};
use crate::gpu::{AdapterSummary, GpuContext, Precision};
use crate::line::state::BatchState;
use crate::motion::Pose;
use crate::output::{channel_names, write_atomic, SeriesWriter};
use crate::statics::{self, Statics};
use crate::vec3::V3;
use crate::waves::Waves;
use crate::Error;
use serde_json::json;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;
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

/// A backend request resolved against the machine.
pub struct Selected {
    pub backend: Box<dyn LineBackend>,
    /// The adapter, when a GPU backend was chosen.
    pub adapter: Option<AdapterSummary>,
    pub precision: Precision,
    /// Why `auto` fell back to the CPU, if it did.
    pub note: Option<String>,
}

/// Where a backend request lands on this machine.
pub enum Resolved {
    /// The CPU path, with why `auto` fell back to it, if it did.
    Cpu {
        note: Option<String>,
    },
    Gpu(Arc<GpuContext>),
}

/// Resolves a backend request against the machine. `auto` takes a real GPU when one is present
/// and the CPU path otherwise (a software adapter is slower than the CPU path, so only `gpu`
/// uses one).
pub fn resolve_backend(
    case: &Case,
    choice: BackendChoice,
    precision: Precision,
    ctx: Option<Arc<GpuContext>>,
) -> Result<Resolved, Error> {
    let ctx = match (choice, ctx) {
        (BackendChoice::Cpu, _) => {
            if precision == Precision::F32 {
                return Err(Error::input(
                    &case.path,
                    "simulation.precision",
                    "f32 applies to the GPU backend only; the CPU path is f64",
                    "use --precision f64 with --backend cpu",
                ));
            }
            return Ok(Resolved::Cpu { note: None });
        }
        (_, Some(c)) => c,
        (BackendChoice::Gpu, None) => Arc::new(GpuContext::new(true)?),
        (BackendChoice::Auto, None) => match GpuContext::new(false) {
            Ok(c) => Arc::new(c),
            Err(e) => {
                return Ok(Resolved::Cpu {
                    note: Some(format!(
                        "backend auto: no real GPU, using the CPU path ({})",
                        e.to_string().lines().next().unwrap_or("")
                    )),
                })
            }
        },
    };
    if choice == BackendChoice::Auto && precision == Precision::F64 && !ctx.adapter.shader_f64 {
        return Ok(Resolved::Cpu {
            note: Some(format!(
                "backend auto: {} has no f64, using the CPU path (or ask for --precision f32)",
                ctx.adapter.name
            )),
        });
    }
    Ok(Resolved::Gpu(ctx))
}

/// Makes the line backend for `realizations` copies of the case's static state, as
/// [`resolve_backend`] decides.
pub fn select_backend(
    case: &Case,
    st: &Statics,
    realizations: usize,
    choice: BackendChoice,
    precision: Precision,
    ctx: Option<Arc<GpuContext>>,
) -> Result<Selected, Error> {
    let ctx = match resolve_backend(case, choice, precision, ctx)? {
        Resolved::Cpu { note } => {
            return Ok(Selected {
                backend: Box::new(cpu_backend(case, st, realizations)),
                adapter: None,
                precision: Precision::F64,
                note,
            })
        }
        Resolved::Gpu(ctx) => ctx,
    };
    let adapter = ctx.adapter.clone();
    let b = gpu_backend(
        case,
        st,
        realizations,
        ctx,
        GpuOptions {
            precision,
            ..Default::default()
        },
    )?;
    Ok(Selected {
        backend: Box::new(b),
        adapter: Some(adapter),
        precision,
        note: None,
    })
}

/// What a finished run reports.
#[derive(Clone, Debug)]
pub struct RunReport {
    pub summary: serde_json::Value,
    pub timeseries: PathBuf,
    pub summary_path: PathBuf,
}

/// Fairlead positions of every line at `pose`.
pub fn fairleads(case: &Case, pose: &Pose, out: &mut [V3]) {
    for (o, p) in out.iter_mut().zip(&case.system.lines) {
        *o = pose.to_global(p.fairlead_body);
    }
}

/// Static solution at the case's initial pose.
pub fn initial_statics(case: &Case) -> Result<Statics, Error> {
    statics::solve(&case.system, &case.motion.pose_at(0.0), &case.water, &case.statics)
}

/// A CPU backend for `realizations` copies of the case, started from `st`.
pub fn cpu_backend(case: &Case, st: &Statics, realizations: usize) -> CpuBackend {
    let state = BatchState::at_rest(&case.system, &st.positions, realizations);
    let mut b = CpuBackend::new(
        case.system.clone(),
        state,
        case.water,
        case.mooring.h,
        case.mooring.substeps,
    );
    b.parabolic_fairleads = case.parabolic_fairleads();
    b
}

/// A GPU backend for `realizations` copies of the case's static state `st` on `ctx`, all in the
/// case's sea (still water with the current for a case without one).
pub fn gpu_backend(
    case: &Case,
    st: &Statics,
    realizations: usize,
    ctx: Arc<GpuContext>,
    opts: GpuOptions,
) -> Result<GpuBackend, Error> {
    let still = Waves::still(case.system.env.depth, case.water.velocity);
    let water = case.coupled.as_ref().map(|c| &c.waves).unwrap_or(&still);
    gpu_backend_in(case, st, realizations, &[water], ctx, opts)
}

/// As [`gpu_backend`], in `seas`: one for all realizations or one each. The case's kinematics
/// and fairlead-path choices override those of `opts`.
pub fn gpu_backend_in(
    case: &Case,
    st: &Statics,
    realizations: usize,
    seas: &[&Waves],
    ctx: Arc<GpuContext>,
    opts: GpuOptions,
) -> Result<GpuBackend, Error> {
    let state = BatchState::at_rest(&case.system, &st.positions, realizations);
    let opts = GpuOptions {
        undisplaced_kinematics: case.spec.simulation.kinematics == crate::case::spec::KinematicsRefresh::Undisplaced,
        parabolic_fairleads: case.parabolic_fairleads(),
        ..opts
    };
    GpuBackend::new(
        ctx,
        case.system.clone(),
        &state,
        seas,
        case.mooring.h,
        case.mooring.substeps,
        opts,
    )
}

/// Runs a case to completion, or to its first failure with everything so far on disk.
pub fn run(case: &Case, opts: &RunOptions) -> Result<RunReport, Error> {
    if let Some(cp) = &case.coupled {
        return crate::coupled::run(case, cp, opts);
    }
    let t_total = Instant::now();
    std::fs::create_dir_all(&opts.out_dir).map_err(|e| Error::io(&opts.out_dir, e))?;
    let ts_path = opts.out_dir.join("timeseries.csv");
    let summary_path = opts.out_dir.join("summary.json");
    let st = initial_statics(case)?;
    let static_wall = t_total.elapsed().as_secs_f64();
    for (i, l) in st.lines.iter().enumerate() {
        if !l.converged {
            eprintln!(
                "warning: line {}: dynamic relaxation stopped at {:.0} s pseudo time with node speed {:.2e} m/s above the tolerance {:.1e} m/s (raise statics.max_time)",
                i + 1, l.relaxation_time, l.residual_speed, case.statics.tolerance
            );
        }
    }
    let sel = select_backend(
        case,
        &st,
        1,
        opts.backend.unwrap_or(case.spec.simulation.backend),
        opts.precision.unwrap_or(case.spec.simulation.precision),
        None,
    )?;
    if let Some(n) = &sel.note {
        eprintln!("{n}");
    }
    if let Some(a) = &sel.adapter {
        eprintln!("gpu adapter: {a}");
    }
    let mut backend = sel.backend;
    let n_lines = case.system.lines.len();
    let mut writer = SeriesWriter::create(&ts_path, channel_names(n_lines), opts.stats_from)?;
    let mut row = vec![0.0; writer.names.len()];
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let (mut from, mut to) = (vec![V3::ZERO; n_lines], vec![V3::ZERO; n_lines]);
    let mut dofs = case.motion.dofs_at(0.0);
    fill_row(&mut row, backend.end_forces(), dofs);
    writer.write(0.0, &row)?;
    fairleads(case, &Pose::from_dofs_deg(dofs), &mut from);
    let progress = opts.progress && std::io::stderr().is_terminal();
    let t_loop = Instant::now();
    let mut last_report = t_loop;
    // The loop runs on a rayon worker so that the backend's per-step fork-join stays inside the
    // pool: injected from a foreign thread, each step pays a wake-up that costs more than the work.
    let (failure, steps_done) = rayon::scope(|_| -> Result<(Option<Error>, usize), Error> {
        for n in 0..n_steps {
            let t0 = n as f64 * case.dt;
            let t1 = (n + 1) as f64 * case.dt;
            dofs = case.motion.dofs_at(t1);
            fairleads(case, &Pose::from_dofs_deg(dofs), &mut to);
            if let Err(e) = backend.step(t0, &from, &to) {
                return Ok((Some(e), n));
            }
            std::mem::swap(&mut from, &mut to);
            if (n + 1) % case.output_every == 0 {
                fill_row(&mut row, backend.end_forces(), dofs);
                writer.write(t1, &row)?;
            }
            if progress && last_report.elapsed().as_secs_f64() > 1.0 {
                last_report = Instant::now();
                eprint!(
                    "\r  t = {t1:.1} / {:.1} s ({:.0} % done)",
                    case.duration,
                    100.0 * t1 / case.duration
                );
            }
        }
        Ok((None, n_steps))
    })?;
    if progress {
        eprintln!();
    }
    let wall = t_loop.elapsed().as_secs_f64();
    let (h, k) = backend.mooring_step();
    let node_steps = (steps_done * k * case.system.nodes_per_realization()) as f64;
    let simulated = steps_done as f64 * case.dt;
    let (channels, steady) = writer.stats_json();
    let summary = json!({
        "case": case.path.display().to_string(),
        "stats_from": opts.stats_from,
        "channels": channels,
        "steady": steady,
        "statics": st.lines,
        "run": {
            "version": env!("CARGO_PKG_VERSION"),
            "backend": backend.description(),
            "precision": sel.precision.to_string(),
            "adapter": sel.adapter,
            "status": if failure.is_some() { "failed" } else { "completed" },
            "steps": steps_done,
            "dt": case.dt,
            "mooring_dt": h,
            "substeps": k,
            "mooring_dt_limit": case.mooring.limit,
            "mooring_dt_limited_by": case.mooring.limit_term.to_string(),
            "simulated_seconds": simulated,
            "nodes": case.system.nodes_per_realization(),
            "node_steps": node_steps,
            "static_wall_seconds": static_wall,
            "wall_seconds": wall,
            "node_steps_per_second": node_steps / wall.max(1e-12),
            "real_time_factor": simulated / wall.max(1e-12),
        }
    });
    finish(summary, failure, t_total, ts_path, summary_path)
}

/// Completes `summary` (error, total wall time), writes it atomically and returns the report, or
/// the run's failure once its outputs are on disk.
pub(crate) fn finish(
    mut summary: serde_json::Value,
    failure: Option<Error>,
    t_total: Instant,
    timeseries: PathBuf,
    summary_path: PathBuf,
) -> Result<RunReport, Error> {
    if let Some(e) = &failure {
        summary["run"]["error"] = json!(e.to_string());
    }
    summary["run"]["total_wall_seconds"] = json!(t_total.elapsed().as_secs_f64());
    let text =
        serde_json::to_string_pretty(&summary).map_err(|e| Error::io(&summary_path, std::io::Error::other(e)))?;
    write_atomic(&summary_path, text.as_bytes())?;
    match failure {
        Some(e) => Err(e),
        None => Ok(RunReport {
            summary,
            timeseries,
            summary_path,
        }),
    }
}

fn fill_row(row: &mut [f64], forces: &[crate::line::kernel::EndForces], dofs: [f64; 6]) {
    let n = forces.len();
    for (i, f) in forces.iter().enumerate() {
        row[i] = f.fairlead.norm();
        row[n + i] = f.anchor_tension;
        row[2 * n + 3 * i] = f.fairlead.x;
        row[2 * n + 3 * i + 1] = f.fairlead.y;
        row[2 * n + 3 * i + 2] = f.fairlead.z;
    }
    row[5 * n..5 * n + 6].copy_from_slice(&dofs);
}
