//! Running realizations: one at a time on a CPU core, or a batch of them on the GPU, each row
//! going into the realization's streaming statistics (and its series file when kept), each
//! finished realization leaving its record on disk.

use super::doc::WallSplit;
use super::files::{record_path, series_dir, write_json};
use super::plan::{Ensemble, Floating, Member};
use super::record::{Accumulator, Record};
use crate::backend::LineBackend;
use crate::case::Case;
use crate::drive::coupled::CoupledBatch;
use crate::drive::factory::{self, Water};
use crate::drive::prescribed::Prescribed;
use crate::drive::{run_loop, Driver, Row, Rows};
use crate::gpu::backend::GpuOptions;
use crate::gpu::{GpuContext, Precision};
use crate::output::SeriesWriter;
use crate::statics::Statics;
use crate::waves::Waves;
use crate::Error;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// Coupling steps between progress updates.
const PROGRESS_EVERY: usize = 500;

/// Progress on stderr: a bar over realization-steps with realizations done and throughput.
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    total: usize,
    dt: f64,
    t0: Instant,
    /// Realizations finished.
    pub done: AtomicUsize,
}

impl Progress {
    pub fn new(on: bool, realizations: usize, steps: usize, dt: f64) -> Progress {
        use std::io::IsTerminal;
        let bar = (on && std::io::stderr().is_terminal()).then(|| {
            let b = indicatif::ProgressBar::new((realizations * steps) as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template("{bar:30} {percent:>3}% | ETA {eta} | {msg}")
                    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            b
        });
        Progress {
            bar,
            total: realizations,
            dt,
            t0: Instant::now(),
            done: AtomicUsize::new(0),
        }
    }

    /// `steps` more realization-steps, and `finished` more realizations done.
    fn update(&self, steps: usize, finished: usize) {
        let done = self.done.fetch_add(finished, Ordering::Relaxed) + finished;
        if let Some(b) = &self.bar {
            b.inc(steps as u64);
            let sim = b.position() as f64 * self.dt;
            b.set_message(format!(
                "{done}/{} realizations | {:.2} h simulated | {:.1} realization-s/s",
                self.total,
                sim / 3600.0,
                sim / self.t0.elapsed().as_secs_f64().max(1e-9)
            ));
        }
    }

    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// Where each step's output row goes: the accumulator, and the series file when kept.
struct Sink {
    acc: Accumulator,
    series: Option<SeriesWriter>,
}

impl Sink {
    fn new(ens: &Ensemble, names: &[String], dir: &Path, i: usize, keep: bool) -> Result<Sink, Error> {
        let names = names.to_vec();
        let series = if keep {
            let d = series_dir(dir, i);
            std::fs::create_dir_all(&d).map_err(|e| Error::io(&d, e))?;
            Some(SeriesWriter::create(
                &d.join("timeseries.csv"),
                names.clone(),
                ens.plan.stats_from,
            )?)
        } else {
            None
        };
        let acc = Accumulator::new(
            &names,
            ens.plan.stats_from,
            ens.plan.window,
            &ens.curves,
            ens.plan.fatigue.range_bin,
        );
        Ok(Sink { acc, series })
    }

    /// A coupling step's row: fatigue on every one, statistics and the series on output rows.
    fn push(&mut self, row: Row<'_>) -> Result<(), Error> {
        self.acc.push_step(row.t, row.values);
        if row.output {
            self.acc.push(row.t, row.values);
            if let Some(s) = &mut self.series {
                s.write(row.t, row.values)?;
            }
        }
        Ok(())
    }

    fn finish(self, m: &Member, simulated: f64, reason: Option<String>, backend: &str) -> Record {
        let mut r = self.acc.finish(m.index, m.seed, m.inputs.clone(), simulated, reason);
        r.backend = backend.to_string();
        r
    }
}

/// The error with the batch-local realization index replaced by the ensemble's.
fn relabel(e: Error, index: usize) -> Error {
    match e {
        Error::NonFinite { line, node, time, .. } => Error::NonFinite {
            realization: index,
            line,
            node,
            time,
        },
        Error::PlatformNonFinite { time, .. } => Error::PlatformNonFinite {
            realization: index,
            time,
        },
        Error::PlatformSingular { time, .. } => Error::PlatformSingular {
            realization: index,
            time,
        },
        Error::PlatformEnvelope {
            time,
            channel,
            value,
            limit,
            ..
        } => Error::PlatformEnvelope {
            realization: index,
            time,
            channel,
            value,
            limit,
        },
        e => e,
    }
}

/// Normalized backend name of a record ("cpu f64", "gpu f32", "gpu f64").
fn backend_name(gpu: Option<Precision>) -> String {
    match gpu {
        None => "cpu f64".into(),
        Some(p) => format!("gpu {p}"),
    }
}

/// Runs one realization alone on the CPU (serial line backend: the ensemble is spread over the
/// cores by realization) and writes its record.
pub fn run_cpu(
    ens: &Ensemble,
    m: &Member,
    st: &Statics,
    dir: &Path,
    keep: bool,
    progress: &Progress,
    split: &std::sync::Mutex<WallSplit>,
) -> Result<Record, Error> {
    let case = &ens.base;
    let mut backend = factory::cpu_backend(case, st, 1, Water::One(m.floating.waves()))?;
    backend.set_serial();
    let mut batch = driver(case, &[m], backend);
    let mut sink = Sink::new(ens, batch.layout().names(), dir, m.index, keep)?;
    let mut reported = 0;
    let mut records = 0.0;
    let failure = run_loop(
        batch.as_mut(),
        case,
        Rows::EveryStep,
        &mut |r| timed(&mut records, || sink.push(r)),
        &mut |n| {
            if n % PROGRESS_EVERY == 0 {
                progress.update(n - reported, 0);
                reported = n;
            }
        },
    )?;
    let t = batch.timings().unwrap_or_default();
    if let Ok(mut s) = split.lock() {
        s.add(&WallSplit {
            platform: t.platform,
            records,
            lines: t.mooring,
            ..Default::default()
        });
    }
    let reason = failure.map(|e| relabel(e, m.index).to_string());
    let rec = sink.finish(m, batch.steps_done() as f64 * case.dt, reason, &backend_name(None));
    write_json(&record_path(dir, m.index), &rec)?;
    progress.update(case.coupling_steps().saturating_sub(reported), 1);
    Ok(rec)
}

/// The driver of `members` (all coupled, or all prescribed) on `backend`.
fn driver<'a>(case: &'a Case, members: &[&'a Member], backend: Box<dyn LineBackend + 'a>) -> Box<dyn Driver + 'a> {
    let coupled: Vec<_> = members
        .iter()
        .filter_map(|m| match &m.floating {
            Floating::Coupled(cp) => Some(cp),
            Floating::Prescribed { .. } => None,
        })
        .collect();
    if coupled.len() == members.len() {
        return Box::new(CoupledBatch::new(case, coupled, backend));
    }
    let prescribed = members
        .iter()
        .filter_map(|m| match &m.floating {
            Floating::Prescribed { motion, waves } => Some((motion, waves)),
            Floating::Coupled(_) => None,
        })
        .collect();
    Box::new(Prescribed::batch(case, prescribed, backend))
}

/// `f()`, its wall time added to `seconds`.
fn timed<T>(seconds: &mut f64, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    *seconds += t.elapsed().as_secs_f64();
    out
}

/// Runs `members` as one GPU batch and writes their records. A realization that goes non-finite
/// is recorded as failed and the batch is run again without it (the others' results do not
/// depend on it). Returns the device bytes per realization.
#[allow(clippy::too_many_arguments)]
pub fn run_gpu_batch(
    ens: &Ensemble,
    members: &[Member],
    st: &Statics,
    ctx: &Arc<GpuContext>,
    precision: Precision,
    groups: usize,
    dir: &Path,
    keep: &[usize],
    progress: &Progress,
    split: &mut WallSplit,
) -> Result<u64, Error> {
    let case = &ens.base;
    let name = backend_name(Some(precision));
    let mut live: Vec<&Member> = members.iter().collect();
    let mut bytes = 0;
    while !live.is_empty() {
        let seas: Vec<&Waves> = live.iter().map(|m| m.floating.waves()).collect();
        let opts = GpuOptions {
            precision,
            groups,
            ..Default::default()
        };
        let backend = factory::gpu_backend(case, st, live.len(), Water::Each(&seas), ctx.clone(), opts)?;
        bytes = backend.bytes_per_realization();
        let mut batch = driver(case, &live, Box::new(backend));
        let names = batch.layout().names().to_vec();
        let mut sinks: Vec<Sink> = live
            .iter()
            .map(|m| Sink::new(ens, &names, dir, m.index, keep.contains(&m.index)))
            .collect::<Result<_, _>>()?;
        let (failure, reported) = step_batch(batch.as_mut(), case, &mut sinks, progress, split)?;
        let simulated = batch.steps_done() as f64 * case.dt;
        match failure {
            Some(e) => {
                let r = match &e {
                    Error::NonFinite { realization, .. }
                    | Error::PlatformNonFinite { realization, .. }
                    | Error::PlatformSingular { realization, .. }
                    | Error::PlatformEnvelope { realization, .. } => *realization,
                    _ => return Err(e),
                };
                // Record the failed one; rerun the rest.
                let m = live.remove(r);
                let sink = sinks.swap_remove(r);
                let rec = sink.finish(m, simulated, Some(relabel(e, m.index).to_string()), &name);
                write_json(&record_path(dir, m.index), &rec)?;
                progress.update(0, 1);
            }
            None => {
                for (m, sink) in live.iter().zip(sinks) {
                    let rec = sink.finish(m, simulated, None, &name);
                    write_json(&record_path(dir, m.index), &rec)?;
                }
                progress.update((case.coupling_steps() - reported) * live.len(), live.len());
                live.clear();
            }
        }
    }
    Ok(bytes)
}

/// Runs `batch` to its end or its first failure, its rows into `sinks` and its steps onto the
/// progress bar, and adds its time split to `split`. Returns the failure, if one stopped it, and
/// the coupling steps reported to the progress bar.
fn step_batch(
    batch: &mut dyn Driver,
    case: &Case,
    sinks: &mut [Sink],
    progress: &Progress,
    split: &mut WallSplit,
) -> Result<(Option<Error>, usize), Error> {
    let mut reported = 0;
    let n_live = sinks.len();
    let mut records = 0.0;
    let failure = run_loop(
        batch,
        case,
        Rows::EveryStep,
        &mut |r| timed(&mut records, || sinks[r.realization].push(r)),
        &mut |n| {
            if n % PROGRESS_EVERY == 0 {
                progress.update((n - reported) * n_live, 0);
                reported = n;
            }
        },
    )?;
    let (t, d) = (
        batch.timings().unwrap_or_default(),
        batch.backend().device_timings().unwrap_or_default(),
    );
    split.add(&WallSplit {
        platform: t.platform,
        records,
        lines: t.mooring,
        backend_host: d.host,
        upload: d.upload,
        device_wait: d.gpu + d.readback,
    });
    Ok((failure, reported))
}
