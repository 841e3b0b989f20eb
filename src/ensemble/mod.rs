//! Monte Carlo ensembles of random-sea realizations (`vfmoor ensemble`, `vfmoor merge`).
//!
//! Realization i of a case is fixed by the case and i alone: its wave seed is the i-th output of
//! SplitMix64 seeded with the case's `waves.seed` (shifted right by one bit, so that it is a TOML
//! integer), and its `[[ensemble.vary]]` inputs are drawn from ChaCha8 seeded with that seed,
//! stream 1 (the wave phases use stream 0). So realization 17 is the same alone, in a batch of 64,
//! or in shard 3 of 10, and `vfmoor run CASE --set waves.seed=SEED` with the seed of
//! `realizations.csv` (and the drawn inputs) replays it.
//!
//! Every finished realization leaves `DIR/realizations/r000017.json` (written atomically); the
//! ensemble outputs are made from those records alone, so that `--resume` continues a killed run
//! and `merge` of shards gives what one run gives.

pub mod plots;
pub mod record;
pub mod summary;

use crate::case::spec::{BackendChoice, FatigueSpec, VarySpec};
use crate::case::{Case, Coupled};
use crate::coupled::{channel_names, cpu_backend_for, initial_state, CoupledBatch};
use crate::gpu::backend::GpuOptions;
use crate::gpu::{GpuContext, Precision};
use crate::output::{write_atomic, SeriesWriter};
use crate::run::{resolve_backend, Resolved};
use crate::stats::fatigue::TnCurve;
use crate::Error;
use record::{Accumulator, Input, Record};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// Options of `vfmoor ensemble`.
#[derive(Clone, Debug)]
pub struct EnsembleOptions {
    pub out_dir: PathBuf,
    /// First realization index (`--first`).
    pub first: usize,
    /// Number of realizations (`--realizations`).
    pub count: usize,
    pub backend: Option<BackendChoice>,
    pub precision: Option<Precision>,
    /// Realizations whose time series are written (`DIR/series/r000017/timeseries.csv`).
    pub keep_series: Vec<usize>,
    /// Skip the realizations already recorded in `out_dir`.
    pub resume: bool,
    /// Progress bar on stderr (only drawn when stderr is a terminal).
    pub progress: bool,
    /// Realizations per GPU batch (default: the case's `ensemble.batch`, else up to 4096).
    pub batch: Option<usize>,
}

impl EnsembleOptions {
    /// Realizations `first..first + count` into `out_dir` on the case's backend, no kept series,
    /// no resume, no progress bar, the default batch.
    pub fn new(out_dir: impl Into<PathBuf>, first: usize, count: usize) -> EnsembleOptions {
        EnsembleOptions {
            out_dir: out_dir.into(),
            first,
            count,
            backend: None,
            precision: None,
            keep_series: vec![],
            resume: false,
            progress: false,
            batch: None,
        }
    }
}

/// The i-th output (from 0) of SplitMix64 seeded with `base`, shifted right by one bit.
pub fn realization_seed(base: u64, i: usize) -> u64 {
    let mut z = base.wrapping_add((i as u64).wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) >> 1
}

/// The `[[ensemble.vary]]` inputs of the realization with wave seed `seed`.
pub fn draw_inputs(vary: &[VarySpec], seed: u64) -> Vec<Input> {
    use rand_chacha::rand_core::{RngCore, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    vary.iter()
        .map(|v| {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            let value = match (&v.uniform, &v.values) {
                (Some([lo, hi]), _) => lo + u * (hi - lo),
                (None, Some(list)) => list[((u * list.len() as f64) as usize).min(list.len() - 1)],
                (None, None) => f64::NAN,
            };
            Input {
                key: v.key.clone(),
                value,
            }
        })
        .collect()
}

/// What fixes an ensemble's realizations: shards and resumed runs must agree on all of it.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Plan {
    pub case: String,
    /// FNV-1a 64 of the case file's text.
    pub case_fingerprint: String,
    pub sets: Vec<String>,
    pub base_seed: u64,
    pub duration: f64,
    pub dt: f64,
    pub output_dt: f64,
    pub stats_from: f64,
    pub window: f64,
    pub vary: Vec<VarySpec>,
    pub fatigue: FatigueSpec,
    /// The JONSWAP Hs every realization has (none when it is varied or the sea is not JONSWAP).
    pub hs_target: Option<f64>,
    /// The nominal diameter used [m], and where it came from.
    pub nominal_diameter: f64,
    pub nominal_diameter_source: String,
    /// Realizations first..first + count - 1.
    pub first: usize,
    pub count: usize,
}

impl Plan {
    /// The first field (other than the realization range) in which two plans differ.
    pub fn differs(&self, other: &Plan) -> Option<&'static str> {
        let checks: [(&'static str, bool); 10] = [
            (
                "case_fingerprint (the case file's text)",
                self.case_fingerprint == other.case_fingerprint,
            ),
            ("sets (--set overrides)", self.sets == other.sets),
            ("base_seed", self.base_seed == other.base_seed),
            ("duration", self.duration == other.duration),
            ("dt", self.dt == other.dt),
            ("output_dt", self.output_dt == other.output_dt),
            ("stats_from", self.stats_from == other.stats_from),
            ("window", self.window == other.window),
            ("vary", self.vary == other.vary),
            (
                "fatigue",
                self.fatigue == other.fatigue && self.nominal_diameter == other.nominal_diameter,
            ),
        ];
        checks.iter().find(|(_, same)| !same).map(|(n, _)| *n)
    }
}

fn fnv1a(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// A case prepared for ensembles.
pub struct Ensemble {
    text: String,
    path: PathBuf,
    sets: Vec<String>,
    pub base: Case,
    pub plan: Plan,
    pub curve: TnCurve,
}

impl Ensemble {
    /// Reads the case (with `--set` overrides); it must be a coupled case.
    pub fn load(path: &Path, sets: &[String]) -> Result<Ensemble, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let base = Case::from_str(&text, path, sets)?;
        if base.coupled.is_none() {
            return Err(Error::input(
                path,
                "platform",
                "is missing: an ensemble runs the coupled floating system in random seas",
                "add [platform] (and [waves], kind = \"jonswap\"), e.g. as cases/oc3_lc3.toml",
            ));
        }
        let spec = &base.spec;
        crate::case::validate_ensemble_record(spec, path)?;
        let stats_from = spec.ensemble.stats_from;
        let window = spec.ensemble.window.unwrap_or(spec.simulation.duration - stats_from);
        let (d, source) = match spec.fatigue.nominal_diameter {
            Some(d) => (d, "fatigue.nominal_diameter".to_string()),
            None => {
                let m = base.system.lines[0].mass_per_length;
                (
                    (m / 19.9e3).sqrt(),
                    format!("the first line's {m} kg/m by the studless-chain mass 19.9e3 d^2 kg/m"),
                )
            }
        };
        let f = &spec.fatigue;
        let plan = Plan {
            case: path.display().to_string(),
            case_fingerprint: fnv1a(&text),
            sets: sets.to_vec(),
            base_seed: spec.waves.as_ref().map(|w| w.seed).unwrap_or(0),
            duration: spec.simulation.duration,
            dt: spec.simulation.dt,
            output_dt: spec.simulation.output_dt,
            stats_from,
            window,
            vary: spec.ensemble.vary.clone(),
            fatigue: f.clone(),
            hs_target: spec
                .waves
                .as_ref()
                .filter(|w| w.kind == "jonswap" && !spec.ensemble.vary.iter().any(|v| v.key == "waves.hs"))
                .and_then(|w| w.hs),
            nominal_diameter: d,
            nominal_diameter_source: source,
            first: 0,
            count: 0,
        };
        let curve = TnCurve {
            a_d: f.a_d,
            m: f.m,
            nominal_diameter: d,
        };
        Ok(Ensemble {
            text,
            path: path.to_path_buf(),
            sets: sets.to_vec(),
            base,
            plan,
            curve,
        })
    }

    /// Realization `i`: its wave seed, drawn inputs and case.
    pub fn member(&self, i: usize) -> Result<Member, Error> {
        let seed = realization_seed(self.plan.base_seed, i);
        let inputs = draw_inputs(&self.plan.vary, seed);
        let mut sets = self.sets.clone();
        if self.base.spec.waves.is_some() {
            sets.push(format!("waves.seed={seed}"));
        }
        sets.extend(inputs.iter().map(|x| format!("{}={:?}", x.key, x.value)));
        let case = Case::from_str(&self.text, &self.path, &sets)?;
        Ok(Member {
            index: i,
            seed,
            inputs,
            case,
        })
    }

    fn accumulator(&self) -> Accumulator {
        let names = channel_names(self.base.system.lines.len());
        Accumulator::new(
            &names,
            self.plan.stats_from,
            self.plan.window,
            self.curve,
            self.plan.fatigue.range_bin,
        )
    }
}

/// One realization to run.
pub struct Member {
    pub index: usize,
    pub seed: u64,
    pub inputs: Vec<Input>,
    pub case: Case,
}

impl Member {
    fn coupled(&self) -> &Coupled {
        self.case.coupled.as_ref().expect("ensembles are coupled")
    }
}

fn record_path(dir: &Path, i: usize) -> PathBuf {
    dir.join("realizations").join(format!("r{i:06}.json"))
}

fn series_dir(dir: &Path, i: usize) -> PathBuf {
    dir.join("series").join(format!("r{i:06}"))
}

fn write_json(path: &Path, v: &impl Serialize) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(v).map_err(|e| Error::io(path, std::io::Error::other(e)))?;
    write_atomic(path, text.as_bytes())
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| {
        Error::input(
            path,
            "(file)",
            format!("is not a vfmoor ensemble file: {e}"),
            "point at a folder written by `vfmoor ensemble`, or delete the damaged file and use --resume",
        )
    })
}

/// Records found in `dir/realizations` (unfinished `.tmp` files are ignored), sorted.
pub fn read_records(dir: &Path) -> Result<Vec<Record>, Error> {
    let rd = dir.join("realizations");
    let mut out = vec![];
    let Ok(entries) = std::fs::read_dir(&rd) else {
        return Ok(out);
    };
    for e in entries {
        let p = e.map_err(|e| Error::io(&rd, e))?.path();
        if p.extension().is_some_and(|x| x == "json") {
            out.push(read_json::<Record>(&p)?);
        }
    }
    out.sort_by_key(|r| r.realization);
    Ok(out)
}

/// Normalized backend name of a record ("cpu f64", "gpu f32", "gpu f64").
fn backend_name(gpu: Option<Precision>) -> String {
    match gpu {
        None => "cpu f64".into(),
        Some(p) => format!("gpu {p}"),
    }
}

/// Progress on stderr: a bar over realization-steps with realizations done and throughput.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    total: usize,
    dt: f64,
    t0: Instant,
}

impl Progress {
    fn new(on: bool, realizations: usize, steps: usize, dt: f64) -> Progress {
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
        }
    }

    fn update(&self, steps: usize, done: usize) {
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

    fn finish(&self) {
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
    fn new(ens: &Ensemble, dir: &Path, i: usize, keep: bool) -> Result<Sink, Error> {
        let series = if keep {
            let d = series_dir(dir, i);
            std::fs::create_dir_all(&d).map_err(|e| Error::io(&d, e))?;
            let names = channel_names(ens.base.system.lines.len());
            Some(SeriesWriter::create(
                &d.join("timeseries.csv"),
                names,
                ens.plan.stats_from,
            )?)
        } else {
            None
        };
        Ok(Sink {
            acc: ens.accumulator(),
            series,
        })
    }

    fn push(&mut self, t: f64, row: &[f64]) -> Result<(), Error> {
        self.acc.push(t, row);
        if let Some(s) = &mut self.series {
            s.write(t, row)?;
        }
        Ok(())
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
        e => e,
    }
}

fn finish_record(sink: Sink, m: &Member, simulated: f64, reason: Option<String>, backend: &str) -> Record {
    let mut r = sink.acc.finish(m.index, m.seed, m.inputs.clone(), simulated, reason);
    r.backend = backend.to_string();
    r
}

/// Runs one realization alone on the CPU (serial line backend: the ensemble is spread over the
/// cores by realization).
fn run_cpu(
    ens: &Ensemble,
    m: &Member,
    st: &crate::statics::Statics,
    dir: &Path,
    keep: bool,
    progress: &Progress,
    done: &std::sync::atomic::AtomicUsize,
) -> Result<Record, Error> {
    let case = &ens.base;
    let cp = m.coupled();
    let mut backend = cpu_backend_for(case, cp, st);
    backend.set_serial();
    let mut batch = CoupledBatch::new(case, vec![cp], backend);
    let mut sink = Sink::new(ens, dir, m.index, keep)?;
    let mut row = vec![0.0; channel_names(case.system.lines.len()).len()];
    batch.fill_row(0, &mut row);
    sink.push(0.0, &row)?;
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let mut reason = None;
    let mut reported = 0;
    for n in 0..n_steps {
        if let Err(e) = batch.step() {
            reason = Some(relabel(e, m.index).to_string());
            break;
        }
        if (n + 1) % case.output_every == 0 {
            batch.fill_row(0, &mut row);
            sink.push(batch.time(), &row)?;
        }
        if (n + 1) % 500 == 0 {
            progress.update(n + 1 - reported, done.load(std::sync::atomic::Ordering::Relaxed));
            reported = n + 1;
        }
    }
    let rec = finish_record(sink, m, batch.time(), reason, &backend_name(None));
    write_json(&record_path(dir, m.index), &rec)?;
    let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
    progress.update(n_steps - reported, d);
    Ok(rec)
}

/// Runs `members` as one GPU batch. A realization that goes non-finite is recorded as failed and
/// the batch is run again without it (the others' results do not depend on it).
#[allow(clippy::too_many_arguments)]
fn run_gpu_batch(
    ens: &Ensemble,
    members: &[&Member],
    st: &crate::statics::Statics,
    ctx: &Arc<GpuContext>,
    precision: Precision,
    dir: &Path,
    keep: &[usize],
    progress: &Progress,
    done: &std::sync::atomic::AtomicUsize,
) -> Result<Vec<Record>, Error> {
    let case = &ens.base;
    let name = backend_name(Some(precision));
    let mut live: Vec<&Member> = members.to_vec();
    let mut out = vec![];
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let n_ch = channel_names(case.system.lines.len()).len();
    while !live.is_empty() {
        let seas: Vec<&crate::waves::Waves> = live.iter().map(|m| &m.coupled().waves).collect();
        let backend = crate::run::gpu_backend_in(
            case,
            st,
            live.len(),
            &seas,
            ctx.clone(),
            GpuOptions {
                precision,
                ..Default::default()
            },
        )?;
        let mut batch = CoupledBatch::new(case, live.iter().map(|m| m.coupled()).collect(), Box::new(backend));
        let mut sinks: Vec<Sink> = live
            .iter()
            .map(|m| Sink::new(ens, dir, m.index, keep.contains(&m.index)))
            .collect::<Result<_, _>>()?;
        let mut row = vec![0.0; n_ch];
        for (r, s) in sinks.iter_mut().enumerate() {
            batch.fill_row(r, &mut row);
            s.push(0.0, &row)?;
        }
        let mut failed = None;
        let mut reported = 0;
        for n in 0..n_steps {
            if let Err(e) = batch.step() {
                let r = match &e {
                    Error::NonFinite { realization, .. } | Error::PlatformNonFinite { realization, .. } => *realization,
                    _ => return Err(e),
                };
                failed = Some((r, relabel(e, live[r].index).to_string()));
                break;
            }
            if (n + 1) % case.output_every == 0 {
                let t = batch.time();
                for (r, s) in sinks.iter_mut().enumerate() {
                    batch.fill_row(r, &mut row);
                    s.push(t, &row)?;
                }
            }
            if (n + 1) % 500 == 0 {
                progress.update(
                    (n + 1 - reported) * live.len(),
                    done.load(std::sync::atomic::Ordering::Relaxed),
                );
                reported = n + 1;
            }
        }
        match failed {
            Some((r, reason)) => {
                // Record the failed one (its statistics up to the failure); rerun the rest.
                let m = live.remove(r);
                let sink = sinks.swap_remove(r);
                let rec = finish_record(sink, m, batch.time(), Some(reason), &name);
                write_json(&record_path(dir, m.index), &rec)?;
                done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                out.push(rec);
            }
            None => {
                let simulated = batch.time();
                for (m, sink) in live.iter().zip(sinks) {
                    let rec = finish_record(sink, m, simulated, None, &name);
                    write_json(&record_path(dir, m.index), &rec)?;
                    out.push(rec);
                }
                let d = done.fetch_add(live.len(), std::sync::atomic::Ordering::Relaxed) + live.len();
                progress.update((n_steps - reported) * live.len(), d);
                live.clear();
            }
        }
    }
    Ok(out)
}

/// Writes `realizations.csv`, `ensemble.json` (statistics from `records`, plus `run`) and the
/// plots into `dir`; returns ensemble.json.
pub fn write_outputs(dir: &Path, plan: &Plan, records: &[Record], run: Value) -> Result<Value, Error> {
    let keys: Vec<String> = plan.vary.iter().map(|v| v.key.clone()).collect();
    write_atomic(
        &dir.join("realizations.csv"),
        summary::realizations_csv(records, &keys).as_bytes(),
    )?;
    let mut doc = json!({"plan": plan});
    if let (Value::Object(d), Value::Object(s)) = (&mut doc, summary::statistics(records, plan.window, plan.hs_target))
    {
        d.extend(s);
    }
    // The time-series plot uses the first kept realization of the range.
    let series = std::fs::read_dir(dir.join("series")).ok().and_then(|rd| {
        let mut v: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
        v.sort();
        v.into_iter().find(|p| p.join("timeseries.csv").exists())
    });
    let plots = plots::write_all(dir, records, plan.fatigue.range_bin, series.as_deref())?;
    doc["plots"] = json!(plots
        .iter()
        .map(|p| p.strip_prefix(dir).unwrap_or(p).display().to_string())
        .collect::<Vec<_>>());
    doc["run"] = run;
    write_json(&dir.join("ensemble.json"), &doc)?;
    Ok(doc)
}

/// Runs realizations `first..first + count` of the case into `opts.out_dir`.
pub fn run(path: &Path, sets: &[String], opts: &EnsembleOptions) -> Result<Value, Error> {
    let t_total = Instant::now();
    let ens = Ensemble::load(path, sets)?;
    let dir = &opts.out_dir;
    if opts.count == 0 {
        return Err(Error::input(
            "command line",
            "--realizations",
            "= 0 runs nothing",
            "ask for at least one realization, e.g. --realizations 16",
        ));
    }
    let mut plan = ens.plan.clone();
    plan.first = opts.first;
    plan.count = opts.count;
    let plan_path = dir.join("plan.json");
    let existing = read_records(dir)?;
    if plan_path.exists() || !existing.is_empty() {
        if !opts.resume {
            return Err(Error::input(
                dir,
                "--out",
                "already holds an ensemble",
                "use --resume to continue it, or another --out folder",
            ));
        }
        let old: Plan = read_json(&plan_path)?;
        if let Some(field) = plan.differs(&old) {
            return Err(Error::input(
                &plan_path,
                field,
                "differs from this run's: --resume continues only the same ensemble",
                "run with the same case, overrides and [ensemble]/[fatigue] sections, or use another --out folder",
            ));
        }
    }
    std::fs::create_dir_all(dir.join("realizations")).map_err(|e| Error::io(dir, e))?;
    write_json(&plan_path, &plan)?;
    let range = opts.first..opts.first + opts.count;
    let have: std::collections::BTreeSet<usize> = existing.iter().map(|r| r.realization).collect();
    let pending: Vec<usize> = range.clone().filter(|i| !have.contains(i)).collect();
    let members: Vec<Member> = pending.iter().map(|&i| ens.member(i)).collect::<Result<_, _>>()?;
    let case = &ens.base;
    let cp = case.coupled.as_ref().expect("checked in load");
    let st = crate::statics::solve(
        &case.system,
        &crate::motion::Pose {
            translation: crate::vec3::V3::new(cp.initial[0], cp.initial[1], cp.initial[2]),
            angles: {
                let x0 = initial_state(cp);
                [x0[3], x0[4], x0[5]]
            },
        },
        &case.water,
        &case.statics,
    )?;
    let choice = opts.backend.unwrap_or(case.spec.simulation.backend);
    let precision = opts.precision.unwrap_or(case.spec.simulation.precision);
    let resolved = resolve_backend(case, choice, precision, None)?;
    let n_steps = (case.duration / case.dt - 1e-9).ceil() as usize;
    let progress = Progress::new(opts.progress, members.len(), n_steps, case.dt);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let t_loop = Instant::now();
    let (backend, adapter) = match resolved {
        Resolved::Cpu { note } => {
            if let Some(n) = note {
                eprintln!("{n}");
            }
            use rayon::prelude::*;
            members
                .par_iter()
                .map(|m| run_cpu(&ens, m, &st, dir, opts.keep_series.contains(&m.index), &progress, &done))
                .collect::<Result<Vec<_>, _>>()?;
            (format!("cpu f64, {} threads", rayon::current_num_threads()), None)
        }
        Resolved::Gpu(ctx) => {
            let cap = opts.batch.or(case.spec.ensemble.batch).unwrap_or(4096).max(1);
            let refs: Vec<&Member> = members.iter().collect();
            for chunk in refs.chunks(cap) {
                run_gpu_batch(
                    &ens,
                    chunk,
                    &st,
                    &ctx,
                    precision,
                    dir,
                    &opts.keep_series,
                    &progress,
                    &done,
                )?;
            }
            (
                format!("gpu {precision}, batches of up to {cap}"),
                Some(ctx.adapter.to_string()),
            )
        }
    };
    progress.finish();
    let wall = t_loop.elapsed().as_secs_f64();
    let records: Vec<Record> = read_records(dir)?
        .into_iter()
        .filter(|r| range.contains(&r.realization))
        .collect();
    let simulated: f64 = records
        .iter()
        .filter(|r| pending.contains(&r.realization))
        .map(|r| r.simulated_seconds)
        .sum();
    let run = json!({
        "version": env!("CARGO_PKG_VERSION"),
        "backend": backend,
        "adapter": adapter,
        "precision": if adapter.is_some() { precision.to_string() } else { "f64".into() },
        "realizations_run": pending.len(),
        "realizations_resumed": opts.count - pending.len(),
        "wall_seconds": wall,
        "simulated_seconds": simulated,
        "realization_seconds_per_wall_second": simulated / wall.max(1e-12),
        "total_wall_seconds": t_total.elapsed().as_secs_f64(),
    });
    write_outputs(dir, &plan, &records, run)
}

/// Merges shard folders into `out`: the same realizations.csv and ensemble.json statistics as
/// one run over all their realizations.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Value, Error> {
    let mut plan: Option<Plan> = None;
    let mut records: Vec<(Record, &PathBuf)> = vec![];
    let mut walls = 0.0;
    let mut simulated = 0.0;
    let mut backends = vec![];
    for d in dirs {
        if !d.join("plan.json").exists() {
            return Err(Error::input(
                d,
                "plan.json",
                "is missing: this is not a folder written by `vfmoor ensemble`",
                "give the --out folders of the shards' `vfmoor ensemble` runs",
            ));
        }
        let p: Plan = read_json(&d.join("plan.json"))?;
        match &plan {
            None => plan = Some(p.clone()),
            Some(first) => {
                if let Some(field) = first.differs(&p) {
                    return Err(Error::input(
                        d.join("plan.json"),
                        field,
                        format!(
                            "differs from {}'s: these are shards of different ensembles",
                            dirs[0].display()
                        ),
                        "merge only shards of one case run with the same overrides",
                    ));
                }
            }
        }
        if let Ok(e) = read_json::<Value>(&d.join("ensemble.json")) {
            walls += e["run"]["wall_seconds"].as_f64().unwrap_or(0.0);
            simulated += e["run"]["simulated_seconds"].as_f64().unwrap_or(0.0);
            backends.push(e["run"]["backend"].clone());
        }
        for r in read_records(d)? {
            if let Some((_, other)) = records.iter().find(|(x, _)| x.realization == r.realization) {
                return Err(Error::input(
                    d,
                    format!("realization {}", r.realization),
                    format!("is also in {}", other.display()),
                    "merge shards with disjoint --first/--realizations ranges",
                ));
            }
            records.push((r, d));
        }
    }
    let Some(mut plan) = plan else {
        return Err(Error::input(
            "merge",
            "DIRS",
            "no shard folders given",
            "vfmoor merge DIR1 DIR2 ... --out DIR",
        ));
    };
    records.sort_by_key(|(r, _)| r.realization);
    std::fs::create_dir_all(out.join("realizations")).map_err(|e| Error::io(out, e))?;
    for (r, d) in &records {
        write_json(&record_path(out, r.realization), r)?;
        let s = series_dir(d, r.realization);
        if s.join("timeseries.csv").exists() {
            let o = series_dir(out, r.realization);
            std::fs::create_dir_all(&o).map_err(|e| Error::io(&o, e))?;
            std::fs::copy(s.join("timeseries.csv"), o.join("timeseries.csv")).map_err(|e| Error::io(&s, e))?;
        }
    }
    let recs: Vec<Record> = records.into_iter().map(|(r, _)| r).collect();
    plan.first = recs.first().map(|r| r.realization).unwrap_or(0);
    plan.count = recs.last().map(|r| r.realization + 1 - plan.first).unwrap_or(0);
    write_json(&out.join("plan.json"), &plan)?;
    let missing: Vec<usize> = (plan.first..plan.first + plan.count)
        .filter(|i| recs.binary_search_by_key(i, |r| r.realization).is_err())
        .collect();
    let run = json!({
        "version": env!("CARGO_PKG_VERSION"),
        "merged_from": dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>(),
        "backends": backends,
        "missing_realizations": missing,
        "wall_seconds": walls,
        "simulated_seconds": simulated,
        "realization_seconds_per_wall_second": simulated / walls.max(1e-12),
    });
    write_outputs(out, &plan, &recs, run)
}
