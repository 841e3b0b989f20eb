// Units are written in brackets after each quantity ("Axial stiffness EA [N]", style.md), which
// rustdoc would otherwise read as links to items named N, m, s...
#![allow(rustdoc::broken_intra_doc_links)]

//! vfmoor: mooring-line dynamics of floating offshore wind turbines by the vector form intrinsic
//! finite element (VFIFE) method.
//!
//! Where things live:
//! - [`case`]: the TOML input, `--set` overrides and validation;
//! - [`physics`]: one file per line-physics term (internal force, Morison, seabed, update), the CPU
//!   twins of the WGSL kernels;
//! - [`line`]: line parameters, batched state, the stepping kernel, catenary and stable step;
//! - [`kinematics`]: water velocity and acceleration at the nodes;
//! - [`motion`]: platform pose and prescribed motion;
//! - [`backend`]: the line-solver interface and its CPU implementation;
//! - [`statics`]: the static solution; [`run`]: the time loop; [`output`]: CSV, statistics, JSON;
//! - [`bench`]: throughput measurement.

pub mod backend;
pub mod bench;
pub mod case;
pub mod drive;
pub mod ensemble;
pub mod error;
pub mod gpu;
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
