//! The line-solver interface the drivers talk to (method.md section 3), the choices that select
//! and configure a backend, and the CPU implementation. The GPU implementation is [`crate::gpu`].

pub mod cpu;

use crate::line::kernel::EndForces;
use crate::line::MooringSystem;
use crate::vec3::V3;
use serde::{Deserialize, Serialize};

/// A line solver over `realizations` copies of one [`MooringSystem`].
pub trait LineBackend: Send {
    /// Short description for logs and `summary.json` (e.g. `cpu f64, 2 threads`).
    fn description(&self) -> String;
    /// The mooring system every realization shares.
    fn system(&self) -> &MooringSystem;
    /// Number of realizations in the batch.
    fn realizations(&self) -> usize;
    /// Mooring step h [s] and substeps k per coupling step.
    fn mooring_step(&self) -> (f64, usize);
    /// Advances every line of every realization from `t0` to `t0 + k h`, each fairlead moving
    /// from `fair_from` to `fair_to` [m] (indexed `realization * lines + line`) on the path
    /// [`FairleadPath`] chooses.
    fn step(&mut self, t0: f64, fair_from: &[V3], fair_to: &[V3]) -> Result<(), crate::Error>;
    /// End forces of every line at the end of the last step (same indexing).
    fn end_forces(&self) -> &[EndForces];
    /// Node positions of one realization's lines [m] (node layout of [`MooringSystem`]).
    fn positions(&self, realization: usize) -> Result<Vec<V3>, crate::Error>;

    /// Wall time spent evaluating time-varying water kinematics at the nodes so far [s]
    /// (host-side only; 0 where it is not measured apart).
    fn kinematics_seconds(&self) -> f64 {
        0.0
    }

    /// Steps on the calling thread only (for ensembles spread over the cores by realization).
    fn set_serial(&mut self) {}
}

/// Which line backend runs a case (`simulation.backend`, `--backend`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BackendChoice {
    /// A real GPU when one is present, else the CPU path (default).
    #[default]
    Auto,
    Cpu,
    /// Any adapter, software Vulkan included.
    Gpu,
}

impl std::str::FromStr for BackendChoice {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(BackendChoice::Auto),
            "cpu" => Ok(BackendChoice::Cpu),
            "gpu" => Ok(BackendChoice::Gpu),
            _ => Err(format!("`{s}` is not a backend: use auto, cpu or gpu")),
        }
    }
}

/// The fairlead's path over a coupling step (`simulation.fairlead_path`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FairleadPath {
    /// The straight line between its positions at t_n and t_{n+1}, at the secant velocity
    /// (method.md section 3; default).
    #[default]
    Straight,
    /// The parabola through its positions at t_{n-1}, t_n and t_{n+1}: its velocity does not jump
    /// at each coupling step.
    Parabolic,
}

/// Where and when the water kinematics reach the line nodes (`simulation.kinematics`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum KinematicsRefresh {
    /// Once per coupling step at the nodes' positions then, held over its substeps.
    Coupling,
    /// At every mooring step at the nodes' positions (CPU only).
    Substep,
    /// Once per coupling step at each node's static position (first-order consistent, as the
    /// platform's undisplaced strips), held over its substeps (default).
    #[default]
    Undisplaced,
}
