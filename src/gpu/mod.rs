//! GPU line backend (wgpu + WGSL): the same line physics as the CPU path, run for every node of
//! every line of every realization at once. See `shaders/` for the kernels.
//!
//! - [`context`]: the adapter, device and queue, shared, with the compiled pipelines cached;
//! - [`pipelines`]: the kernels and their bind group layout, compiled once per precision;
//! - [`chunk`]: the buffers of the batch, shared and per chunk of realizations;
//! - [`backend`]: the [`crate::backend::LineBackend`] over them; [`step`] its step and readback;
//! - [`layout`]: host mirrors of the WGSL structs; [`shaders`]: the sources and shared constants;
//! - [`terms`]: one WGSL term per test case, to compare each with its CPU twin.

pub mod backend;
pub mod chunk;
pub mod context;
pub mod layout;
pub mod pipelines;
pub mod shaders;
pub mod step;
pub mod terms;

pub use context::{AdapterSummary, GpuContext};

use serde::{Deserialize, Serialize};

/// Floating-point precision of the GPU kernels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// Single precision: positions as displacements from a per-node reference.
    F32,
    /// Double precision through `SHADER_F64` (default).
    #[default]
    F64,
}

impl std::str::FromStr for Precision {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "f32" => Ok(Precision::F32),
            "f64" => Ok(Precision::F64),
            _ => Err(format!("`{s}` is not a precision: use f32 or f64")),
        }
    }
}

impl std::fmt::Display for Precision {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        })
    }
}
