//! `[ensemble]` and `[fatigue]` as written.

use serde::{Deserialize, Serialize};

/// `[ensemble]`: statistics windows and the per-realization variation of inputs.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EnsembleSpec {
    /// Statistics start here [s] (the ramp and start-up transient are left out). Default 0.
    #[serde(default)]
    pub stats_from: f64,
    /// Length of the extreme-value window [s]: each whole window of each realization gives one
    /// maximum per channel. Default: the whole record after `stats_from`.
    #[serde(default)]
    pub window: Option<f64>,
    /// Realizations per GPU batch. Default: all of the run, at most 4096.
    #[serde(default)]
    pub batch: Option<usize>,
    /// Inputs drawn per realization.
    #[serde(default)]
    pub vary: Vec<VarySpec>,
}

/// `[[ensemble.vary]]`: one input drawn per realization, from `uniform = [lo, hi]` or from the
/// list `values` (each equally likely).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VarySpec {
    /// A case key, e.g. `waves.hs`.
    pub key: String,
    #[serde(default)]
    pub uniform: Option<[f64; 2]>,
    #[serde(default)]
    pub values: Option<Vec<f64>>,
}

/// `[fatigue]`: T-N curve N = a_d s^-m, s the nominal stress range [MPa] over the two legs of a
/// link of nominal diameter d. Defaults: DNV-OS-E301 (Ch. 2 Sec. 2) studless chain.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FatigueSpec {
    #[serde(default = "default_a_d")]
    pub a_d: f64,
    #[serde(default = "default_m")]
    pub m: f64,
    /// Nominal chain diameter [m]. Default: from the first line's mass per length by the
    /// studless-chain relation m = 19.9e3 d^2 kg/m (77.7 kg/m: 62.5 mm).
    #[serde(default)]
    pub nominal_diameter: Option<f64>,
    /// Bin width of the rainflow range histograms [N]. Default 10 kN.
    #[serde(default = "default_range_bin")]
    pub range_bin: f64,
}

impl Default for FatigueSpec {
    fn default() -> Self {
        FatigueSpec {
            a_d: default_a_d(),
            m: default_m(),
            nominal_diameter: None,
            range_bin: default_range_bin(),
        }
    }
}

fn default_a_d() -> f64 {
    6.0e10
}
fn default_m() -> f64 {
    3.0
}
fn default_range_bin() -> f64 {
    1.0e4
}
