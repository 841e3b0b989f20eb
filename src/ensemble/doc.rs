//! `ensemble.json`, typed, and the outputs made from the records alone: `realizations.csv`, the
//! statistics and the plots.

use super::files::{read_json, write_json};
use super::plan::Plan;
use super::plots;
use super::record::Record;
use super::summary::{self, GumbelFits, Statistics};
use crate::output::write_atomic;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Where an ensemble's time loop spent its time [s]: the platforms' steps, the records
/// (statistics, rainflow counts, series files) and the line backend (`lines`). On the GPU the
/// backend's time is split into its host work (fairlead paths, strip frames, decoding), the
/// uploads and the wait for the device (stepping and readback, the host idle); the loop's wall
/// time less all of them is the driver's own bookkeeping. On the CPU the parts are summed over
/// the threads (core-seconds) and the lines' part is their stepping.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct WallSplit {
    pub platform: f64,
    pub records: f64,
    pub lines: f64,
    #[serde(default)]
    pub backend_host: f64,
    #[serde(default)]
    pub upload: f64,
    #[serde(default)]
    pub device_wait: f64,
}

impl WallSplit {
    /// The sums of two splits.
    pub fn add(&mut self, o: &WallSplit) {
        self.platform += o.platform;
        self.records += o.records;
        self.lines += o.lines;
        self.backend_host += o.backend_host;
        self.upload += o.upload;
        self.device_wait += o.device_wait;
    }
}

/// How an ensemble's outputs were made: one run, or a merge of shards.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EnsembleRun {
    pub version: String,
    /// The shards a merge read.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub merged_from: Option<Vec<String>>,
    /// The line backend of a run (`cpu f64, 2 threads`, `gpu f32, batches of up to 4096`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backend: Option<String>,
    /// The shards' backends, for a merge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backends: Option<Vec<Option<String>>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adapter: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub precision: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub realizations_run: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub realizations_resumed: Option<usize>,
    /// Realizations of a merge's range that no shard holds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub missing_realizations: Option<Vec<usize>>,
    pub wall_seconds: f64,
    pub simulated_seconds: f64,
    pub realization_seconds_per_wall_second: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_wall_seconds: Option<f64>,
    /// Where the time loop's time went (a run, not a merge).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub split: Option<WallSplit>,
    /// Realization groups per GPU batch (host and device overlapped between them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub groups: Option<usize>,
    /// Device bytes per realization of a GPU batch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub device_bytes_per_realization: Option<u64>,
}

/// `ensemble.json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EnsembleDoc {
    pub plan: Plan,
    #[serde(flatten)]
    pub statistics: Statistics,
    /// The plots written, relative to the output folder.
    pub plots: Vec<String>,
    pub run: EnsembleRun,
}

impl EnsembleDoc {
    /// What `vfmoor ensemble` and `vfmoor merge` print: the realizations, the backend, the sea's
    /// Hs, and per fairlead line its maxima, Gumbel fit and fatigue damage, then where the
    /// outputs went.
    pub fn console_summary(&self, out: &std::path::Path) -> String {
        use std::fmt::Write;
        let doc = self;
        let mut text = String::new();
        let st = &doc.statistics;
        let r = &st.realizations;
        let opt = |v: Option<usize>| v.map(|x| x.to_string()).unwrap_or_else(|| "null".into());
        let _ = writeln!(
            text,
            "realizations {}..{}: {} completed, {} failed; {:.1} realization-seconds per wall second ({})",
            opt(r.first),
            opt(r.last),
            r.completed,
            r.failed,
            doc.run.realization_seconds_per_wall_second,
            doc.run.backend.as_deref().unwrap_or("merged shards")
        );
        if let Some(h) = &st.hs {
            let _ = writeln!(
                text,
                "  Hs from WaveElev: mean {:.3} m over {} realizations",
                h.mean, h.realizations
            );
        }
        for (name, m) in st.maxima.iter().filter(|(n, _)| n.starts_with("FairTen")) {
            let (mpm, p90) = match &m.gumbel {
                GumbelFits::Fitted { max_likelihood: g, .. } => (g.most_probable_maximum, g.p90),
                GumbelFits::NoFit { .. } => (f64::NAN, f64::NAN),
            };
            let d = st.fatigue.get(name).map_or(f64::NAN, |f| f.mean_damage_per_hour);
            let _ = writeln!(
            text,
                "  {name}: {} maxima, mean {:.1} kN; Gumbel (ML) most probable {:.1} kN, p90 {:.1} kN; damage {:.3e} per hour",
                m.samples,
                m.mean / 1e3,
                mpm / 1e3,
                p90 / 1e3,
                d
            );
        }
        let _ = writeln!(
            text,
            "results: {} and {}",
            out.join("realizations.csv").display(),
            out.join("ensemble.json").display()
        );
        text
    }

    /// Reads an `ensemble.json`.
    pub fn read(path: &Path) -> Result<EnsembleDoc, Error> {
        read_json(path)
    }
}

/// Writes `realizations.csv`, `ensemble.json` (statistics from `records`, plus `run`) and the
/// plots into `dir`; returns ensemble.json.
pub fn write_outputs(dir: &Path, plan: &Plan, records: &[Record], run: EnsembleRun) -> Result<EnsembleDoc, Error> {
    let keys: Vec<String> = plan.vary.iter().map(|v| v.key.clone()).collect();
    write_atomic(
        &dir.join("realizations.csv"),
        summary::realizations_csv(records, &keys).as_bytes(),
    )?;
    // The time-series plot uses the first kept realization of the range.
    let series = std::fs::read_dir(dir.join("series")).ok().and_then(|rd| {
        let mut v: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
        v.sort();
        v.into_iter().find(|p| p.join("timeseries.csv").exists())
    });
    let plots = plots::write_all(dir, records, plan.fatigue.range_bin, series.as_deref())?;
    let doc = EnsembleDoc {
        plan: plan.clone(),
        statistics: summary::statistics(records, plan.window, plan.hs_target, plan.fatigue.hours_per_year),
        plots: plots
            .iter()
            .map(|p| p.strip_prefix(dir).unwrap_or(p).display().to_string())
            .collect(),
        run,
    };
    write_json(&dir.join("ensemble.json"), &doc)?;
    Ok(doc)
}
