//! Monte Carlo ensembles of random-sea realizations (`vfmoor ensemble`, `vfmoor merge`).
//!
//! - [`plan`]: what fixes the realizations, and realization i's seed, inputs and sea;
//! - [`run`]: `vfmoor ensemble`; [`runner`]: realizations on the CPU cores or in GPU batches;
//! - [`record`]: one realization's streaming statistics and the record it leaves;
//! - [`summary`]: the statistics across records; [`design`]: the lines' design check; [`doc`]: `ensemble.json` and the outputs made
//!   from the records; [`merge`]: shards into one; [`files`]: where things go; [`plots`].
//!
//! Every finished realization leaves `DIR/realizations/r000017.json` (written atomically); the
//! ensemble outputs are made from those records alone, so that `--resume` continues a killed run
//! and `merge` of shards gives what one run gives. Realizations are built batch by batch (one at
//! a time per core on the CPU), never all at once.

pub mod design;
pub mod doc;
pub mod files;
pub mod merge;
pub mod plan;
pub mod plots;
pub mod record;
pub mod run;
pub mod runner;
pub mod summary;

pub use doc::{EnsembleDoc, EnsembleRun, WallSplit};
pub use merge::{merge, read_records};
pub use plan::{draw_inputs, realization_seed, Ensemble, Member, Plan};
pub use run::{run, EnsembleOptions, DEFAULT_GROUPS};
