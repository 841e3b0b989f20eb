//! `summary.json`, typed: what a run did and the statistics of every channel. It serializes and
//! deserializes both ways, so scripts and the console read fields, not strings.

use crate::gpu::AdapterSummary;
use crate::output::write_atomic;
pub use crate::output::ChannelMap;
use crate::statics::LineStatics;
use crate::Error;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a finished run reports.
#[derive(Clone, Debug)]
pub struct RunReport {
    pub summary: RunSummary,
    pub timeseries: PathBuf,
    pub summary_path: PathBuf,
    /// The other files written (line shapes, range graphs, VTK, the `.out` table).
    pub files: Vec<PathBuf>,
}

impl RunReport {
    /// What `vfmoor run` prints when the run of `case` is done.
    pub fn console(&self, case: &Path) -> String {
        use std::fmt::Write as _;
        let r = &self.summary.run;
        let mut s = format!(
            "{}: {} s simulated in {:.2} s ({:.0}x real time, {:.3e} node-steps/s, {}, mooring step {:.4} ms x {} per coupling step)\n",
            case.display(),
            serde_json::json!(r.simulated_seconds),
            r.wall_seconds,
            r.real_time_factor,
            r.node_steps_per_second,
            r.backend,
            1e3 * r.mooring_dt,
            r.substeps
        );
        let from = self.summary.stats_from;
        let stats = if from > 0.0 && !self.summary.steady.is_empty() {
            let _ = writeln!(s, "  from t = {from} s (--stats-from):");
            &self.summary.steady
        } else {
            if from > 0.0 {
                let _ = writeln!(
                    s,
                    "  no output row at or after --stats-from {from} s (the run ends at {} s): over the whole record:",
                    r.simulated_seconds
                );
            }
            &self.summary.channels
        };
        for (name, c) in stats.iter().filter(|(n, _)| n.starts_with("FairTen")) {
            let _ = writeln!(
                s,
                "  {name}: min {:.1} kN, max {:.1} kN, mean {:.1} kN",
                c.min / 1e3,
                c.max / 1e3,
                c.mean / 1e3
            );
        }
        let _ = writeln!(
            s,
            "results: {} and {}",
            self.timeseries.display(),
            self.summary_path.display()
        );
        if !self.files.is_empty() {
            let dirs: Vec<String> = self.files.iter().map(|f| f.display().to_string()).collect();
            let _ = writeln!(s, "also: {}", dirs.join(", "));
        }
        s
    }
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunStatus {
    Completed,
    Failed,
    /// Stopped by SIGINT or SIGTERM; `simulated_seconds` is the time reached.
    Interrupted,
}

/// `summary.json` of `vfmoor run`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RunSummary {
    /// The case file.
    pub case: String,
    /// Start of the `steady` window [s].
    pub stats_from: f64,
    /// The time each block of statistics covers.
    #[serde(default)]
    pub windows: StatsWindows,
    /// Statistics of every channel over the whole record.
    pub channels: ChannelMap,
    /// The same from `stats_from` on.
    pub steady: ChannelMap,
    /// The static solution the run started from, per line.
    pub statics: Vec<LineStatics>,
    /// The assembled floating system, for a coupled run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub platform: Option<PlatformSummary>,
    pub run: RunInfo,
}

/// The windows the statistics of `summary.json` cover, [start, end] [s] of the output rows
/// they take in.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct StatsWindows {
    /// Of `channels`: the whole record, from t = 0 (start-up transient and ramp included).
    pub channels: [f64; 2],
    /// Of `steady`: from `stats_from` (`vfmoor run --stats-from`) to the end; `None` when no
    /// output row lies there.
    pub steady: Option<[f64; 2]>,
}

/// Mass properties of the floating system about its reference point.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PlatformSummary {
    /// Total mass [kg].
    pub mass: f64,
    /// Centre of mass, body frame [m].
    pub cm: [f64; 3],
    /// Ixx, Iyy, Izz about the reference point [kg m^2].
    pub inertia_diagonal: [f64; 3],
    /// The rotor's thrust coefficient table the run used, (relative wind speed along the shaft
    /// [m/s], C_T) rows: the case's `rotor.ct_table`, else the NREL 5 MW default. None without a
    /// rotor.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_ct_table: Option<Vec<[f64; 2]>>,
}

/// What ran, and how fast.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RunInfo {
    pub version: String,
    /// The line backend (`cpu f64, 2 threads`, `gpu f32, TwoPass kernel, ...`).
    pub backend: String,
    pub precision: String,
    pub adapter: Option<AdapterSummary>,
    pub status: RunStatus,
    /// Coupling steps done.
    pub steps: usize,
    /// Coupling step [s].
    pub dt: f64,
    /// Mooring step [s] and substeps per coupling step.
    pub mooring_dt: f64,
    pub substeps: usize,
    /// The stable bound [s] and the term that sets it.
    pub mooring_dt_limit: f64,
    pub mooring_dt_limited_by: String,
    pub simulated_seconds: f64,
    /// Nodes per realization and node updates done.
    pub nodes: usize,
    pub node_steps: f64,
    /// Wall time of the static solution, then of the time loop [s].
    pub static_wall_seconds: f64,
    pub wall_seconds: f64,
    /// Wall time of the platform steps (a prescribed motion: of evaluating the motion), the part
    /// of them in the Morison strips, the lines, and the part of those in the water kinematics
    /// [s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub platform_wall_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub platform_morison_wall_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mooring_wall_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mooring_kinematics_wall_seconds: Option<f64>,
    pub node_steps_per_second: f64,
    pub real_time_factor: f64,
    /// Why the run stopped early.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Wall time of everything [s].
    pub total_wall_seconds: f64,
}

impl RunSummary {
    /// Reads a `summary.json`.
    pub fn read(path: &Path) -> Result<RunSummary, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        serde_json::from_str(&text).map_err(|e| {
            Error::input(
                path,
                "(file)",
                format!("is not a vfmoor summary.json: {e}"),
                "point at the summary.json a `vfmoor run` wrote",
            )
        })
    }
}

/// Completes `summary` (error, total wall time), writes it atomically and returns the report, or
/// the run's failure once its outputs are on disk.
pub fn finish(
    mut summary: RunSummary,
    failure: Option<Error>,
    t_total: Instant,
    timeseries: PathBuf,
    summary_path: PathBuf,
    files: Vec<PathBuf>,
) -> Result<RunReport, Error> {
    if let Some(e) = &failure {
        summary.run.error = Some(e.to_string());
        summary.run.status = match e {
            Error::Interrupted { .. } => RunStatus::Interrupted,
            _ => RunStatus::Failed,
        };
    }
    summary.run.total_wall_seconds = t_total.elapsed().as_secs_f64();
    let text =
        serde_json::to_string_pretty(&summary).map_err(|e| Error::io(&summary_path, std::io::Error::other(e)))?;
    write_atomic(&summary_path, text.as_bytes())?;
    match failure {
        Some(e) => Err(e),
        None => Ok(RunReport {
            summary,
            timeseries,
            summary_path,
            files,
        }),
    }
}
