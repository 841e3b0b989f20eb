//! Throughput of the time loop (`vfmoor bench`, `benches/line_step.rs`): node-steps per second,
//! the real-time factor and realization-seconds per wall second, for batches of realizations on
//! the CPU (per thread count) and the GPU (per precision), side by side in one run, with the GPU's
//! time split into upload, stepping, readback and host work.

use crate::backend::{BackendChoice, LineBackend};
use crate::case::Case;
use crate::drive::factory::{cpu_backend, gpu_backend, Water};
use crate::drive::{fairleads, initial_statics};
use crate::gpu::backend::{GpuOptions, GpuTimings, Kernel};
use crate::gpu::{GpuContext, Precision};
use crate::motion::Pose;
use crate::vec3::V3;
use crate::Error;
use serde::Serialize;
use std::sync::Arc;
use std::time::Instant;

/// How long each measurement runs: at least `min_steps` coupling steps, then until `min_wall`
/// seconds of wall time or `max_simulated` simulated seconds, whichever comes first.
#[derive(Clone, Copy, Debug)]
pub struct BenchLength {
    pub min_steps: usize,
    pub min_wall: f64,
    pub max_simulated: f64,
}

impl Default for BenchLength {
    fn default() -> Self {
        BenchLength {
            min_steps: 20,
            min_wall: 1.0,
            max_simulated: 60.0,
        }
    }
}

/// Share of GPU wall time per phase [%].
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Shares {
    pub upload: f64,
    pub gpu: f64,
    pub readback: f64,
    pub host: f64,
}

/// One measured configuration.
#[derive(Clone, Debug, Serialize)]
pub struct BenchRow {
    pub backend: String,
    pub precision: String,
    pub kernel: String,
    pub realizations: usize,
    pub threads: usize,
    pub substeps: usize,
    pub simulated_seconds: f64,
    pub wall_seconds: f64,
    /// Node updates per wall second over the whole batch.
    pub node_steps_per_second: f64,
    /// Simulated seconds of one realization per wall second.
    pub real_time_factor: f64,
    /// Simulated seconds summed over the batch per wall second.
    pub realization_seconds_per_wall_second: f64,
    /// GPU node-steps/s over the CPU's (most threads, same batch) in this run.
    pub gpu_over_cpu: Option<f64>,
    /// GPU time split, from a profiled pass that waits between stepping and readback.
    pub shares: Option<Shares>,
}

/// Steps `backend` through the case's motion (every realization the same) for `len`.
pub fn measure(case: &Case, backend: &mut dyn LineBackend, len: BenchLength) -> Result<(usize, f64), Error> {
    let n_lines = case.system.lines.len();
    let r = backend.realizations();
    let (mut from, mut to) = (vec![V3::ZERO; n_lines * r], vec![V3::ZERO; n_lines * r]);
    let mut one = vec![V3::ZERO; n_lines];
    fairleads(case, &case.motion.pose_at(0.0), &mut one);
    from.chunks_mut(n_lines).for_each(|c| c.copy_from_slice(&one));
    let start = Instant::now();
    let mut n = 0usize;
    loop {
        let t0 = n as f64 * case.dt;
        fairleads(case, &Pose::from_dofs_deg(case.motion.dofs_at(t0 + case.dt)), &mut one);
        to.chunks_mut(n_lines).for_each(|c| c.copy_from_slice(&one));
        backend.step(t0, &from, &to)?;
        std::mem::swap(&mut from, &mut to);
        n += 1;
        let wall = start.elapsed().as_secs_f64();
        if n >= len.min_steps && (wall >= len.min_wall || n as f64 * case.dt >= len.max_simulated) {
            return Ok((n, wall));
        }
    }
}

fn row(
    case: &Case,
    backend: &dyn LineBackend,
    precision: &str,
    kernel: &str,
    threads: usize,
    steps: usize,
    wall: f64,
) -> BenchRow {
    let r = backend.realizations();
    let (_, k) = backend.mooring_step();
    let simulated = steps as f64 * case.dt;
    let node_steps = (steps * k * case.system.nodes_per_realization() * r) as f64;
    BenchRow {
        backend: backend.description(),
        precision: precision.into(),
        kernel: kernel.into(),
        realizations: r,
        threads,
        substeps: k,
        simulated_seconds: simulated,
        wall_seconds: wall,
        node_steps_per_second: node_steps / wall,
        real_time_factor: simulated / wall,
        realization_seconds_per_wall_second: simulated * r as f64 / wall,
        gpu_over_cpu: None,
        shares: None,
    }
}

/// What to measure.
#[derive(Clone, Debug)]
pub struct BenchPlan {
    pub backends: Vec<BackendChoice>,
    pub precisions: Vec<Precision>,
    pub realizations: Vec<usize>,
    pub threads: Vec<usize>,
    /// Repeats per configuration; the fastest is kept (noise only slows a run down).
    pub repeat: usize,
    pub length: BenchLength,
    /// GPU kernel (default: the backend's choice).
    pub kernel: Option<Kernel>,
}

fn best<T>(repeat: usize, mut f: impl FnMut() -> Result<(T, f64), Error>) -> Result<(T, f64), Error> {
    let mut out: Option<(T, f64)> = None;
    for _ in 0..repeat.max(1) {
        let r = f()?;
        if out.as_ref().is_none_or(|o| r.1 < o.1) {
            out = Some(r);
        }
    }
    out.ok_or_else(|| Error::Statics("no measurement".into()))
}

/// Runs the plan; CPU rows first, then GPU rows with their ratio to the CPU.
pub fn sweep(case: &Case, plan: &BenchPlan) -> Result<Vec<BenchRow>, Error> {
    let st = initial_statics(case)?;
    let mut rows = Vec::new();
    if plan.backends.contains(&BackendChoice::Cpu) {
        for &t in &plan.threads {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| Error::input("--threads", "threads", e.to_string(), "give a positive thread count"))?;
            for &r in &plan.realizations {
                let (steps, wall) = pool.install(|| {
                    best(plan.repeat, || {
                        let mut b = cpu_backend(case, &st, r, Water::of(case))?;
                        measure(case, b.as_mut(), plan.length)
                    })
                })?;
                let b = pool.install(|| cpu_backend(case, &st, r, Water::of(case)))?;
                rows.push(row(case, b.as_ref(), "f64", "-", t, steps, wall));
            }
        }
    }
    if plan.backends.contains(&BackendChoice::Gpu) {
        let ctx = Arc::new(GpuContext::new(true)?);
        for &p in &plan.precisions {
            if p == Precision::F64 && !ctx.adapter.shader_f64 {
                eprintln!("bench: {} has no f64; skipping the f64 GPU rows", ctx.adapter.name);
                continue;
            }
            for &r in &plan.realizations {
                let make = |profile: bool| {
                    let opts = GpuOptions {
                        precision: p,
                        kernel: plan.kernel,
                        profile,
                        ..Default::default()
                    };
                    gpu_backend(case, &st, r, Water::of(case), ctx.clone(), opts)
                };
                let (steps, wall) = best(plan.repeat, || {
                    let mut b = make(false)?;
                    measure(case, &mut b, plan.length)
                })?;
                let mut b = make(true)?;
                measure(case, &mut b, plan.length)?;
                let t: GpuTimings = b.timings;
                let total = t.upload + t.gpu + t.readback + t.host;
                let mut rw = row(case, &b, &p.to_string(), &format!("{:?}", b.kernel()), 0, steps, wall);
                if total > 0.0 {
                    rw.shares = Some(Shares {
                        upload: 100.0 * t.upload / total,
                        gpu: 100.0 * t.gpu / total,
                        readback: 100.0 * t.readback / total,
                        host: 100.0 * t.host / total,
                    });
                }
                let cpu = rows
                    .iter()
                    .filter(|c| c.precision == "f64" && c.kernel == "-" && c.realizations == r)
                    .max_by_key(|c| c.threads);
                rw.gpu_over_cpu = cpu.map(|c| rw.node_steps_per_second / c.node_steps_per_second);
                rows.push(rw);
            }
        }
    }
    Ok(rows)
}

/// The Markdown table `vfmoor bench` prints.
pub fn table(rows: &[BenchRow]) -> String {
    use std::fmt::Write;
    let mut s = String::from(
        "| backend | realizations | threads | node-steps/s | real-time factor | realization-s per wall s | GPU/CPU | upload % | GPU % | readback % | host % |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let opt = |v: Option<f64>, d: usize| v.map(|x| format!("{x:.d$}")).unwrap_or_else(|| "-".into());
        let sh = r.shares;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.3e} | {:.1} | {:.0} | {} | {} | {} | {} | {} |",
            r.backend,
            r.realizations,
            if r.threads == 0 {
                "-".to_string()
            } else {
                r.threads.to_string()
            },
            r.node_steps_per_second,
            r.real_time_factor,
            r.realization_seconds_per_wall_second,
            opt(r.gpu_over_cpu, 2),
            opt(sh.map(|x| x.upload), 1),
            opt(sh.map(|x| x.gpu), 1),
            opt(sh.map(|x| x.readback), 1),
            opt(sh.map(|x| x.host), 1),
        );
    }
    s
}

/// One measured ensemble size (`vfmoor bench --ensemble`).
#[derive(Clone, Debug, Serialize)]
pub struct EnsembleBenchRow {
    pub backend: String,
    pub precision: String,
    pub realizations: usize,
    /// Realization groups per GPU batch (none on the CPU).
    pub groups: Option<usize>,
    pub simulated_seconds_each: f64,
    pub wall_seconds: f64,
    /// Simulated seconds summed over the ensemble per wall second (the ensemble's time loop).
    pub realization_seconds_per_wall_second: f64,
    /// Over the CPU row of the same size in this run.
    pub gpu_over_cpu: Option<f64>,
    /// Where the time loop's time went ([`crate::ensemble::WallSplit`]).
    pub split: Option<crate::ensemble::WallSplit>,
    /// The host's platform step per realization and coupling step [us] (summed over threads).
    pub platform_us_per_step: f64,
    /// Device bytes per realization of a GPU batch.
    pub device_bytes_per_realization: Option<u64>,
    /// The process's peak resident memory during the row above what it held before, per
    /// realization (Linux; on a software adapter the device's buffers are in it too). Fixed
    /// costs (opening the device, compiling its pipelines) are in it, so it falls with the batch
    /// size; the difference of two sizes gives the cost of one realization.
    pub host_bytes_per_realization: Option<u64>,
}

/// Resident and peak resident memory of this process [bytes], from /proc/self/status (Linux).
fn memory() -> Option<(u64, u64)> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb = |key: &str| {
        s.lines()
            .find(|l| l.starts_with(key))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<u64>().ok())
            .map(|v| v * 1024)
    };
    Some((kb("VmRSS:")?, kb("VmHWM:")?))
}

/// Resets the peak resident memory to the current one (Linux: `5` to /proc/self/clear_refs).
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// Runs the case (coupled or with a prescribed motion) as an ensemble of each size on each backend (and GPU precision and
/// group count), side by side, through `vfmoor ensemble` itself (outputs into a scratch folder,
/// removed after), `duration` simulated seconds per realization.
#[allow(clippy::too_many_arguments)]
pub fn ensemble_sweep(
    case: &std::path::Path,
    sets: &[String],
    backends: &[BackendChoice],
    precisions: &[Precision],
    sizes: &[usize],
    groups: &[usize],
    duration: f64,
) -> Result<Vec<EnsembleBenchRow>, Error> {
    let mut sets = sets.to_vec();
    sets.push(format!("simulation.duration={duration:?}"));
    sets.push("ensemble.stats_from=0".into());
    let scratch = std::env::temp_dir().join(format!("vfmoor-bench-{}", std::process::id()));
    let mut rows: Vec<EnsembleBenchRow> = vec![];
    for &n in sizes {
        for &b in backends {
            let runs: Vec<(Option<Precision>, Option<usize>)> = if b == BackendChoice::Cpu {
                vec![(None, None)]
            } else {
                precisions
                    .iter()
                    .flat_map(|p| groups.iter().map(move |g| (Some(*p), Some(*g))))
                    .collect()
            };
            for (p, g) in runs {
                let _ = std::fs::remove_dir_all(&scratch);
                let opts = crate::ensemble::EnsembleOptions {
                    backend: Some(b),
                    precision: p,
                    groups: g,
                    ..crate::ensemble::EnsembleOptions::new(scratch.clone(), 0, n)
                };
                let before = reset_peak().then(memory).flatten();
                let doc = crate::ensemble::run(case, &sets, &opts);
                let host = match (before, memory()) {
                    (Some((rss, _)), Some((_, peak))) => Some(peak.saturating_sub(rss) / n.max(1) as u64),
                    _ => None,
                };
                let _ = std::fs::remove_dir_all(&scratch);
                let run = doc?.run;
                let steps = run.simulated_seconds / crate::case::Case::load(case, &sets)?.dt;
                rows.push(EnsembleBenchRow {
                    backend: run.backend.unwrap_or_default(),
                    precision: run.precision.unwrap_or_default(),
                    realizations: n,
                    groups: run.groups,
                    simulated_seconds_each: duration,
                    wall_seconds: run.wall_seconds,
                    realization_seconds_per_wall_second: run.realization_seconds_per_wall_second,
                    gpu_over_cpu: None,
                    platform_us_per_step: run.split.map(|s| 1e6 * s.platform / steps.max(1.0)).unwrap_or(0.0),
                    split: run.split,
                    device_bytes_per_realization: run.device_bytes_per_realization,
                    host_bytes_per_realization: host,
                });
            }
        }
    }
    for i in 0..rows.len() {
        if rows[i].backend.starts_with("gpu") {
            let cpu = rows
                .iter()
                .find(|r| r.realizations == rows[i].realizations && r.backend.starts_with("cpu"))
                .map(|r| r.realization_seconds_per_wall_second);
            rows[i].gpu_over_cpu = cpu.map(|c| rows[i].realization_seconds_per_wall_second / c);
        }
    }
    Ok(rows)
}

/// The ensemble bench as a table: throughput, then the time loop's split in percent of its wall
/// time (of its core-seconds on the CPU): platform steps, records, the line backend (on the GPU:
/// its host work, uploads and the wait for the device), and the rest.
pub fn ensemble_table(rows: &[EnsembleBenchRow]) -> String {
    let mut s = format!(
        "{:<34} {:>5} {:>7} {:>6} {:>8} {:>9} {:>9} {:>13} {:>7} {:>9} | {:>8} {:>7} {:>6} {:>8} {:>6} {:>6} {:>6}\n",
        "backend",
        "prec",
        "reals",
        "groups",
        "dev kB/r",
        "host kB/r",
        "wall [s]",
        "real-s per s",
        "gpu/cpu",
        "plat [us]",
        "platform",
        "records",
        "lines",
        "gpu host",
        "upload",
        "wait",
        "other"
    );
    for r in rows {
        let pct = |x: f64, of: f64| format!("{:.1}%", 100.0 * x / of.max(1e-12));
        let (p, rec, l, h, u, w, o) = match r.split {
            Some(sp) if r.groups.is_some() => {
                let wall = r.wall_seconds;
                let other = wall - sp.platform - sp.records - sp.lines;
                (
                    pct(sp.platform, wall),
                    pct(sp.records, wall),
                    pct(sp.lines, wall),
                    pct(sp.backend_host, wall),
                    pct(sp.upload, wall),
                    pct(sp.device_wait, wall),
                    pct(other, wall),
                )
            }
            Some(sp) => {
                let core = sp.platform + sp.records + sp.lines;
                let blank = String::new;
                (
                    pct(sp.platform, core),
                    pct(sp.records, core),
                    pct(sp.lines, core),
                    blank(),
                    blank(),
                    blank(),
                    blank(),
                )
            }
            None => Default::default(),
        };
        s += &format!(
            "{:<34} {:>5} {:>7} {:>6} {:>8} {:>9} {:>9.2} {:>13.1} {:>7} {:>9.2} | {:>8} {:>7} {:>6} {:>8} {:>6} {:>6} {:>6}\n",
            r.backend,
            r.precision,
            r.realizations,
            r.groups.map(|g| g.to_string()).unwrap_or_default(),
            r.device_bytes_per_realization
                .map(|b| format!("{:.1}", b as f64 / 1e3))
                .unwrap_or_default(),
            r.host_bytes_per_realization
                .map(|b| format!("{:.1}", b as f64 / 1e3))
                .unwrap_or_default(),
            r.wall_seconds,
            r.realization_seconds_per_wall_second,
            r.gpu_over_cpu.map(|x| format!("{x:.2}")).unwrap_or_default(),
            r.platform_us_per_step,
            p,
            rec,
            l,
            h,
            u,
            w,
            o
        );
    }
    s
}
