//! The line-solver interface the time loop talks to (method.md section 3). The CPU backend
//! implements it now; a GPU backend implements the same trait over the same flat batch layout.

pub mod cpu;

use crate::line::kernel::EndForces;
use crate::line::MooringSystem;
use crate::vec3::V3;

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
    /// Advances every line of every realization from `t0` to `t0 + k h`, each fairlead moving on the
    /// straight line from `fair_from` to `fair_to` [m] (indexed `realization * lines + line`).
    fn step(&mut self, t0: f64, fair_from: &[V3], fair_to: &[V3]) -> Result<(), crate::Error>;
    /// End forces of every line at the end of the last step (same indexing).
    fn end_forces(&self) -> &[EndForces];
    /// Node positions of one realization's lines [m] (node layout of [`MooringSystem`]).
    fn positions(&self, realization: usize) -> Vec<V3>;

    /// Wall time spent evaluating time-varying water kinematics at the nodes so far [s]
    /// (host-side only; 0 where it is not measured apart).
    fn kinematics_seconds(&self) -> f64 {
        0.0
    }

    /// Steps on the calling thread only (for ensembles spread over the cores by realization).
    fn set_serial(&mut self) {}
}
