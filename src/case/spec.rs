//! The case file as written (TOML, serde): every key with its unit and default. Unknown keys are
//! rejected. The names are a contract with users' scripts; add keys, never rename them.

use crate::backend::{BackendChoice, FairleadPath, KinematicsRefresh};
use crate::gpu::Precision;
pub use crate::line::LineType as LineTypeSpec;
use crate::physics::internal_force::StrainMeasure;
use crate::platform::model::WaveKinematics;
use serde::{Deserialize, Deserializer, Serialize};

/// A whole case file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    pub simulation: SimulationSpec,
    pub environment: EnvironmentSpec,
    #[serde(default)]
    pub seabed: SeabedSpec,
    pub line_types: Vec<LineTypeSpec>,
    pub lines: Vec<LineSpec>,
    /// Prescribed motion of the platform reference point; absent = fixed.
    #[serde(default)]
    pub motion: Option<MotionSpec>,
    #[serde(default)]
    pub statics: StaticsSpec,
    /// Rigid components of the floating system (platform, tower, nacelle, rotor...).
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// The floating platform; present = coupled run (then `[motion]` must be absent).
    #[serde(default)]
    pub platform: Option<PlatformSpec>,
    #[serde(default)]
    pub rotor: Option<RotorSpec>,
    #[serde(default)]
    pub wind: Option<WindSpec>,
    #[serde(default)]
    pub waves: Option<WavesSpec>,
    /// Initial platform offsets (free decay).
    #[serde(default)]
    pub initial: InitialSpec,
    /// Monte Carlo ensembles (`vfmoor ensemble`).
    #[serde(default)]
    pub ensemble: EnsembleSpec,
    /// The T-N curve of the fatigue damage in ensembles.
    #[serde(default)]
    pub fatigue: FatigueSpec,
}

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

/// `[[bodies]]`: a rigid component.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    pub name: String,
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass in the body frame about the reference point [m].
    pub cm: [f64; 3],
    /// Inertia about its own centre of mass, body axes: Ixx, Iyy, Izz [kg m^2].
    pub inertia: [f64; 3],
}

/// `[platform]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PlatformSpec {
    /// Displaced volume at rest V0 [m^3].
    pub displaced_volume: f64,
    /// Diagonal of the linear hydrostatic restoring matrix C_hs (buoyancy only) [N/m, N m/rad].
    pub hydrostatic_stiffness: [f64; 6],
    /// Diagonal of the additional linear damping [N/(m/s), N m/(rad/s)]. Default 0.
    #[serde(default)]
    pub linear_damping: [f64; 6],
    /// Diagonal of an additional linear stiffness (OC3: the yaw spring) [N/m, N m/rad]. Default 0.
    #[serde(default)]
    pub extra_stiffness: [f64; 6],
    /// Morison sections along the body z axis.
    #[serde(default)]
    pub morison: Vec<MorisonSpec>,
    /// Where the Morison strips see the waves. Default `"undisplaced"`.
    #[serde(default)]
    pub wave_kinematics: WaveKinematics,
}

/// `[[platform.morison]]`: a section of the spar, cut into strips.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MorisonSpec {
    /// Top and bottom of the section on the body z axis [m].
    pub z_top: f64,
    pub z_bottom: f64,
    /// Diameter [m] (at the top, for a taper).
    pub diameter: f64,
    /// Diameter at the bottom [m] for a taper. Default: `diameter`.
    #[serde(default)]
    pub diameter_bottom: Option<f64>,
    /// Strip length [m]: the section is cut into equal strips no longer than this.
    pub strip_length: f64,
    /// Normal drag and added-mass coefficients.
    pub cd: f64,
    pub ca: f64,
}

/// `[rotor]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Hub position in the body frame [m].
    pub hub: [f64; 3],
    /// Rotor diameter [m].
    pub diameter: f64,
    /// Spin inertia about the shaft [kg m^2].
    pub spin_inertia: f64,
    /// Rotor speed [rpm]. Default 0 (parked).
    #[serde(default)]
    pub rpm: f64,
    /// (relative wind speed [m/s], C_T) pairs. Default: the NREL 5 MW steady-state curve.
    #[serde(default)]
    pub ct_table: Option<Vec<[f64; 2]>>,
    /// Air density [kg/m^3]. Default 1.225.
    #[serde(default = "default_rho_air")]
    pub rho_air: f64,
}

fn default_rho_air() -> f64 {
    1.225
}

/// `[wind]`: steady uniform wind.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// Speed [m/s].
    pub speed: f64,
    /// Direction it blows towards, from +x [deg]. Default 0.
    #[serde(default)]
    pub direction: f64,
}

/// `[waves]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WavesSpec {
    /// "still", "regular" or "jonswap".
    pub kind: String,
    /// Regular wave height [m] and period [s].
    pub height: Option<f64>,
    pub period: Option<f64>,
    /// JONSWAP significant height [m], peak period [s], peak enhancement (default 3.3).
    pub hs: Option<f64>,
    pub tp: Option<f64>,
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    /// JONSWAP components. Default 200.
    #[serde(default = "default_components")]
    pub components: usize,
    /// Random seed of the phases. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Propagation direction from +x [deg]. Default 0.
    #[serde(default)]
    pub direction: f64,
    /// Ramp time [s]. Default 0.
    #[serde(default)]
    pub ramp: f64,
}

fn default_gamma() -> f64 {
    3.3
}
fn default_components() -> usize {
    200
}

/// `[initial]`: offsets of the platform at t = 0 [m, deg].
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSpec {
    #[serde(default)]
    pub surge: f64,
    #[serde(default)]
    pub sway: f64,
    #[serde(default)]
    pub heave: f64,
    #[serde(default)]
    pub roll: f64,
    #[serde(default)]
    pub pitch: f64,
    #[serde(default)]
    pub yaw: f64,
}

/// `[simulation]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// Simulated time [s]. Required.
    pub duration: f64,
    /// Coupling step [s]: fairlead positions are exchanged once per step. Default 0.01.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Mooring step [s], or "auto" (default): `AUTO_FRACTION` of the stable limit, dividing `dt`.
    #[serde(default)]
    pub mooring_dt: MooringDt,
    /// Output interval [s], a multiple of `dt`. Default 0.1.
    #[serde(default = "default_output_dt")]
    pub output_dt: f64,
    /// Strain accumulated by the incremental internal force: "engineering" (default, the linear
    /// law of MoorDyn and MoorPy) or "logarithmic" (the paper's form).
    #[serde(default)]
    pub strain: StrainMeasure,
    /// Line backend: "auto" (default: a real GPU when present, else the CPU), "cpu" or "gpu"
    /// (any adapter, software Vulkan included). `--backend` overrides it.
    #[serde(default)]
    pub backend: BackendChoice,
    /// GPU precision: "f64" (default) or "f32". The CPU path is always f64. `--precision`
    /// overrides it.
    #[serde(default)]
    pub precision: Precision,
    /// Where and when the wave kinematics reach the line nodes: "undisplaced" (default: once per
    /// coupling step at each node's static position), "coupling" (once per coupling step where
    /// the nodes are) or "substep" (every mooring step where the nodes are; CPU only).
    #[serde(default)]
    pub kinematics: KinematicsRefresh,
    /// The fairlead's path over a coupling step: "straight" (default, method.md section 3: the
    /// straight line at the secant velocity) or "parabolic" (through the positions at t_{n-1},
    /// t_n and t_{n+1}: its velocity does not jump at each coupling step).
    #[serde(default)]
    pub fairlead_path: FairleadPath,
}

fn default_dt() -> f64 {
    0.01
}
fn default_output_dt() -> f64 {
    0.1
}

/// `mooring_dt`: a number [s] or "auto".
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub enum MooringDt {
    #[default]
    Auto,
    Fixed(f64),
}

impl<'de> Deserialize<'de> for MooringDt {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = MooringDt;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a time step in seconds or the string \"auto\"")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<MooringDt, E> {
                if s == "auto" {
                    Ok(MooringDt::Auto)
                } else {
                    Err(E::invalid_value(serde::de::Unexpected::Str(s), &self))
                }
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<MooringDt, E> {
                Ok(MooringDt::Fixed(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<MooringDt, E> {
                Ok(MooringDt::Fixed(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<MooringDt, E> {
                Ok(MooringDt::Fixed(v as f64))
            }
        }
        d.deserialize_any(V)
    }
}

/// `[environment]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    /// Water depth [m]; the seabed is flat at z = -depth. Required.
    pub depth: f64,
    /// Water density [kg/m^3]. Default 1025.
    #[serde(default = "default_rho")]
    pub rho_water: f64,
    /// Gravity [m/s^2]. Default 9.80665.
    #[serde(default = "default_g")]
    pub gravity: f64,
    /// Uniform current [m/s], global frame. Default [0, 0, 0].
    #[serde(default)]
    pub current: [f64; 3],
}

fn default_rho() -> f64 {
    1025.0
}
fn default_g() -> f64 {
    9.80665
}

/// `[seabed]` (MoorDyn's kbot, cbot).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SeabedSpec {
    /// Contact stiffness per unit area [Pa/m]. Default 3.0e6.
    #[serde(default = "default_kb")]
    pub stiffness: f64,
    /// Contact damping per unit area [Pa s/m]. Default 3.0e5.
    #[serde(default = "default_cb")]
    pub damping: f64,
    /// Coulomb friction coefficient [-]. Default 0 (off).
    #[serde(default)]
    pub friction: f64,
    /// Speed scale of the smoothed friction sign tanh(v / v_c) [m/s]. Default 1e-3.
    #[serde(default = "default_vc")]
    pub friction_velocity: f64,
}

impl Default for SeabedSpec {
    fn default() -> Self {
        SeabedSpec {
            stiffness: default_kb(),
            damping: default_cb(),
            friction: 0.0,
            friction_velocity: default_vc(),
        }
    }
}

fn default_kb() -> f64 {
    3.0e6
}
fn default_cb() -> f64 {
    3.0e5
}
fn default_vc() -> f64 {
    1e-3
}

/// `[[lines]]`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// Name of a `[[line_types]]` entry. Required.
    #[serde(rename = "type")]
    pub line_type: String,
    /// Anchor position, global [m]; on or above the seabed. Required.
    pub anchor: [f64; 3],
    /// Fairlead position in the platform's body frame about its reference point [m]. Required.
    pub fairlead: [f64; 3],
    /// Unstretched length [m]. Required.
    pub length: f64,
    /// Number of elements (at least 1). Default 20.
    #[serde(default = "default_segments")]
    pub segments: i64,
}

fn default_segments() -> i64 {
    20
}

/// `[motion]`: prescribed motion of the platform reference point.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    /// "sinusoid" or "table". Required.
    pub kind: String,
    /// Sinusoids per degree of freedom ([m] for surge, sway, heave; [deg] for roll, pitch, yaw).
    pub surge: Option<SinusoidSpec>,
    pub sway: Option<SinusoidSpec>,
    pub heave: Option<SinusoidSpec>,
    pub roll: Option<SinusoidSpec>,
    pub pitch: Option<SinusoidSpec>,
    pub yaw: Option<SinusoidSpec>,
    /// CSV table for kind = "table": columns time,surge,sway,heave,roll,pitch,yaw [s, m, deg];
    /// relative to the case file.
    pub file: Option<String>,
}

/// One sinusoidal degree of freedom: `amplitude sin(2 pi t / period + phase)`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SinusoidSpec {
    /// Amplitude [m] or [deg]. Required.
    pub amplitude: f64,
    /// Period [s]. Required.
    pub period: f64,
    /// Phase [deg]. Default 0.
    #[serde(default)]
    pub phase: f64,
}

/// `[statics]`: dynamic relaxation.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StaticsSpec {
    /// Stop when the largest node speed is below this [m/s]. Default 1e-5.
    #[serde(default = "default_tol")]
    pub tolerance: f64,
    /// Pseudo-time limit [s]. Default 1000.
    #[serde(default = "default_max_time")]
    pub max_time: f64,
}

impl Default for StaticsSpec {
    fn default() -> Self {
        StaticsSpec {
            tolerance: default_tol(),
            max_time: default_max_time(),
        }
    }
}

fn default_tol() -> f64 {
    1e-5
}
fn default_max_time() -> f64 {
    1000.0
}
