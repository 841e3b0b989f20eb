// Units are written in brackets after each quantity ("Axial stiffness EA [N]"), which rustdoc
// would otherwise read as links to items named N, m, s...
#![allow(rustdoc::broken_intra_doc_links)]

//! vfmoor: mooring-line dynamics of floating offshore wind turbines by the vector form intrinsic
//! finite element (VFIFE) method.
//!
//! Where things live, by layer (a module imports only from its own layer or below, and no two
//! modules import each other; `tests/layers.rs` checks both):
//!
//! 1. [`error`], [`vec3`]: errors that name the file, the key and the fix; 3-vectors.
//! 2. [`physics`]: one file per line-physics term (internal force, Morison, seabed, update), the
//!    CPU twins of the WGSL functions in `shaders/`.
//! 3. [`line`]: line parameters, batched state, the CPU stepping kernel, the catenary and the
//!    stable step; [`kinematics`]: the water at the nodes; [`waves`]: Airy and JONSWAP seas;
//!    [`hydro`]: potential-flow coefficients from WAMIT files and the loads built on them.
//! 4. [`motion`]: the platform pose and prescribed motion, RAO-driven included; [`platform`]:
//!    the 6-DOF floating platform and its linear frequency-domain response; [`statics`]: the static solution; [`stats`]: rainflow, fatigue, Gumbel fits;
//!    [`output`]: streamed CSV, running statistics, atomic files; [`plot`]: PNG plots.
//! 5. [`backend`]: the line-solver interface, its choices and the CPU backend; [`gpu`]: the GPU
//!    backend (wgpu and WGSL).
//! 6. [`case`]: the TOML input and MoorDyn decks read as cases, `--set` overrides, validation and
//!    the resolved case.
//! 7. [`drive`]: the time loop of prescribed-motion and coupled runs, the backend factory, the
//!    output channels and `summary.json`.
//! 8. [`ensemble`]: Monte Carlo ensembles; [`bench`]: throughput measurement.
//!
//! The command line (`src/main.rs`, each command run by its function in `src/commands/`) sits on
//! top.

pub mod backend;
pub mod bench;
pub mod case;
pub mod drive;
pub mod ensemble;
pub mod error;
pub mod gpu;
pub mod hydro;
pub mod kinematics;
pub mod line;
pub mod motion;
pub mod output;
pub mod physics;
pub mod platform;
pub mod plot;
pub mod statics;
pub mod stats;
pub mod vec3;
pub mod waves;

pub use error::{Error, Result};
