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
    /// Nominal chain diameter [m] of every line whose type gives none (`[[line_types]]
    /// nominal_diameter`). Default: from each line's mass per length by the studless-chain
    /// relation m = 19.9e3 d^2 kg/m (77.7 kg/m: 62.5 mm).
    #[serde(default)]
    pub nominal_diameter: Option<f64>,
    /// Bin width of the rainflow range histograms [N]. Default 10 kN.
    #[serde(default = "default_range_bin")]
    pub range_bin: f64,
    /// Hours a year the sea state lasts, for the damage per year [h]. Default 8766 (365.25 days:
    /// the sea state all year round; give its share of the year from the site's scatter
    /// diagram).
    #[serde(default = "default_hours_per_year")]
    pub hours_per_year: f64,
}

impl Default for FatigueSpec {
    fn default() -> Self {
        FatigueSpec {
            a_d: default_a_d(),
            m: default_m(),
            nominal_diameter: None,
            range_bin: default_range_bin(),
            hours_per_year: default_hours_per_year(),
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
fn default_hours_per_year() -> f64 {
    8766.0
}

/// `[design]`: the ultimate-limit-state check of each line in an ensemble: the design tension
/// `gamma_mean T_mean + gamma_dynamic (T_max - T_mean)` against the capacity `0.95 MBL`, with
/// `T_max` the most probable maximum of the Gumbel fit (and, as well, its 90 % value).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DesignSpec {
    /// The standard whose partial safety factors apply: "DNV-OS-E301" (default; edition July
    /// 2018, Ch. 2 Sec. 2, dynamic analysis) or "custom" (then both factors are required).
    #[serde(default = "default_standard")]
    pub standard: String,
    /// DNV-OS-E301's consequence class, 1 (default: gamma_mean 1.10, gamma_dynamic 1.50) or 2
    /// (1.40, 2.10).
    #[serde(default = "default_class")]
    pub consequence_class: u8,
    /// Partial safety factor on the mean tension; default: the standard's.
    #[serde(default)]
    pub gamma_mean: Option<f64>,
    /// Partial safety factor on the dynamic tension; default: the standard's.
    #[serde(default)]
    pub gamma_dynamic: Option<f64>,
}

fn default_standard() -> String {
    "DNV-OS-E301".into()
}
fn default_class() -> u8 {
    1
}
