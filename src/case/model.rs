//! The resolved case: SI parameters of the mooring, its steps and motion, and the floating
//! system of a coupled case.

use super::output::OutputPlan;
use super::spec::CaseFile;
use crate::kinematics::UniformCurrent;
use crate::line::stability::StepLimit;
use crate::line::MooringSystem;
use crate::motion::Motion;
use crate::platform::model::PlatformModel;
use crate::statics::StaticsOptions;
use crate::waves::Waves;
use std::path::PathBuf;

/// The mooring step chosen for a case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MooringStep {
    /// Mooring step h [s].
    pub h: f64,
    /// Substeps per coupling step k = dt / h.
    pub substeps: usize,
    /// Smallest stable bound over all lines [s], the term that sets it and its line (0-based).
    pub limit: f64,
    pub limit_term: StepLimit,
    pub limit_line: usize,
    /// Whether `h` was chosen automatically.
    pub auto: bool,
}

/// A validated case.
#[derive(Clone, Debug)]
pub struct Case {
    /// The case file.
    pub path: PathBuf,
    pub spec: CaseFile,
    pub system: MooringSystem,
    pub water: UniformCurrent,
    pub motion: Motion,
    pub duration: f64,
    /// Coupling step [s].
    pub dt: f64,
    /// Coupling steps per output row.
    pub output_every: usize,
    pub mooring: MooringStep,
    pub statics: StaticsOptions,
    /// The sea (`[waves]`, else still water with the current): what the lines of a
    /// prescribed-motion run see; a coupled run's platform and lines see its realization's.
    pub sea: Waves,
    /// The floating platform and its sea, for a coupled run.
    pub coupled: Option<Coupled>,
    /// What a run writes beside its time series (`[output]`).
    pub output: OutputPlan,
    /// What the case asked for that is used differently or not at all, said once by every
    /// command that loads it (on stderr).
    pub notes: Vec<String>,
}

/// A coupled case: the platform model, the sea and the initial offsets.
#[derive(Clone, Debug)]
pub struct Coupled {
    pub model: PlatformModel,
    pub waves: Waves,
    /// Initial offsets surge, sway, heave [m], roll, pitch, yaw [deg].
    pub initial: [f64; 6],
}
