//! The case file as written (TOML, serde): every key with its unit and default. Unknown keys are
//! rejected. The names are a contract with users' scripts; add keys, never rename them.

use crate::backend::{BackendChoice, FairleadPath, KinematicsRefresh};
use crate::gpu::Precision;
use crate::physics::internal_force::StrainMeasure;
use crate::statics::StaticFriction;
use serde::{Deserialize, Deserializer, Serialize};

mod ensemble;
mod floating;
mod members;
mod network;
mod output;

pub use ensemble::{DesignSpec, EnsembleSpec, FatigueSpec, VarySpec};
pub use floating::{
    BodySpec, EnvelopeSpec, InitialSpec, Matrix6Spec, MorisonSpec, PlatformSpec, PotentialSpec, RotorSpec, WavesSpec,
    WindSpec,
};
pub use members::MemberSpec;
pub use network::{PointSpec, SectionSpec};
pub use output::{ChannelPick, LineFormat, LineSelect, OutputSpec};

/// `[[line_types]]`: a line type (material and hydrodynamic coefficients) as the case file gives
/// it; [`LineTypeSpec::material`] resolves what the line physics takes.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LineTypeSpec {
    /// Name that `lines[].type` refers to. Required.
    pub name: String,
    /// Hydrodynamic (volume-equivalent) diameter [m]. Required.
    pub diameter: f64,
    /// Dry mass per unit length [kg/m]. Required.
    pub mass_per_length: f64,
    /// Axial stiffness EA [N]. Required.
    pub ea: f64,
    /// Axial strain-rate damping BA [N s]; negative = fraction of a segment's critical damping
    /// (MoorDyn's convention). Default 0.
    #[serde(default)]
    pub axial_damping: f64,
    /// VFIFE mass-proportional damping xi [1/s]. Default 0.
    #[serde(default)]
    pub internal_damping: f64,
    /// Normal drag coefficient [-] on the diameter. Default 1.6.
    #[serde(default = "default_cdn")]
    pub cd_normal: f64,
    /// Tangential drag coefficient [-] on the surface pi d. Default 0.1.
    #[serde(default = "default_cdt")]
    pub cd_tangential: f64,
    /// Normal added-mass coefficient [-]. Default 1.0.
    #[serde(default = "default_can")]
    pub ca_normal: f64,
    /// Tangential added-mass coefficient [-]. Default 0.
    #[serde(default)]
    pub ca_tangential: f64,
    /// Whether the case check refuses values that look like a unit mistake (a diameter over
    /// 2 m, a material density outside 50 to 25,000 kg/m3, an axial wave speed sqrt(EA / m)
    /// outside 100 to 20,000 m/s). Default true; false says the values are meant.
    #[serde(default = "default_true")]
    pub plausibility_check: bool,
    /// Nominal diameter of the chain or rope [m], for fatigue (the T-N curve's stress is the
    /// tension over two legs of a link of this diameter). Default: `[fatigue] nominal_diameter`,
    /// else from the mass per length (studless chain).
    #[serde(default)]
    pub nominal_diameter: Option<f64>,
    /// Minimum breaking strength [N], for the design check of ensembles (`[design]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mbl: Option<f64>,
}

fn default_true() -> bool {
    true
}

fn default_cdn() -> f64 {
    1.6
}
fn default_cdt() -> f64 {
    0.1
}
fn default_can() -> f64 {
    1.0
}

impl LineTypeSpec {
    /// The material and coefficients the line physics takes.
    pub fn material(&self) -> crate::line::LineType {
        crate::line::LineType {
            name: self.name.clone(),
            diameter: self.diameter,
            mass_per_length: self.mass_per_length,
            ea: self.ea,
            axial_damping: self.axial_damping,
            internal_damping: self.internal_damping,
            cd_normal: self.cd_normal,
            cd_tangential: self.cd_tangential,
            ca_normal: self.ca_normal,
            ca_tangential: self.ca_tangential,
        }
    }
}

/// The serde shape of [`StrainMeasure`] (`[simulation] strain`).
#[derive(Deserialize, Serialize)]
#[serde(remote = "StrainMeasure", rename_all = "lowercase")]
enum StrainMeasureDef {
    Engineering,
    Logarithmic,
}

/// A whole case file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    pub simulation: SimulationSpec,
    pub environment: EnvironmentSpec,
    #[serde(default)]
    pub seabed: SeabedSpec,
    pub line_types: Vec<LineTypeSpec>,
    /// Points that line ends attach to (networks); none for anchor-to-fairlead lines.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<PointSpec>,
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
    /// The plausibility envelope of a coupled run.
    #[serde(default)]
    pub envelope: EnvelopeSpec,
    /// Monte Carlo ensembles (`vfmoor ensemble`).
    #[serde(default)]
    pub ensemble: EnsembleSpec,
    /// The T-N curve of the fatigue damage in ensembles.
    #[serde(default)]
    pub fatigue: FatigueSpec,
    /// The design check of ensembles (absent: none).
    #[serde(default)]
    pub design: Option<DesignSpec>,
    /// Line shapes, VTK and MoorDyn-style output of `vfmoor run`.
    #[serde(default)]
    pub output: OutputSpec,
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
    #[serde(default, with = "StrainMeasureDef")]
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
    /// The fairlead's path over a coupling step: "straight" (default, docs/theory.md section 3: the
    /// straight line at the secant velocity) or "parabolic" (through the positions at t_{n-1},
    /// t_n and t_{n+1}: its velocity does not jump at each coupling step).
    #[serde(default)]
    pub fairlead_path: FairleadPath,
    /// What a `mooring_dt` above the stable limit does: "refuse" (default: an error naming the
    /// limit and the term that sets it) or "warn" (a note, and the run goes ahead).
    #[serde(default)]
    pub stability_check: StabilityCheck,
}

/// See [`SimulationSpec::stability_check`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StabilityCheck {
    #[default]
    Refuse,
    Warn,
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
    /// Coulomb friction coefficient [-]: in every direction, or across the line where
    /// `friction_axial` is given. Default 0 (off).
    #[serde(default)]
    pub friction: f64,
    /// Coulomb friction coefficient along the line's axis [-] (OrcaFlex's axial coefficient,
    /// MoorDyn's MU_KA). Default: `friction`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_axial: Option<f64>,
    /// Horizontal stiffness of a node's friction anchor per unit contact area [Pa/m]: how far a
    /// node moves before it slides (mu N / (k a)). Default: `stiffness`.
    #[serde(default)]
    pub shear_stiffness: Option<f64>,
    /// Horizontal damping of a node's friction anchor per unit contact area [Pa s/m]. Default:
    /// critical damping of each line's node on its anchor spring, 2 sqrt(k m) / a.
    #[serde(default)]
    pub shear_damping: Option<f64>,
    /// No longer used (the speed scale of an earlier smoothed friction law, which did not stick);
    /// accepted so that older cases still load, with a note.
    #[serde(default)]
    pub friction_velocity: Option<f64>,
}

impl Default for SeabedSpec {
    fn default() -> Self {
        SeabedSpec {
            stiffness: default_kb(),
            damping: default_cb(),
            friction: 0.0,
            friction_axial: None,
            shear_stiffness: None,
            shear_damping: None,
            friction_velocity: None,
        }
    }
}

fn default_kb() -> f64 {
    3.0e6
}
fn default_cb() -> f64 {
    3.0e5
}

/// `[[lines]]`: end A from `anchor` or `from`, end B from `fairlead` or `to`, and either one
/// `type`, `length` and `segments` or `sections`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// Name of a `[[line_types]]` entry. Required unless `sections` is given.
    #[serde(rename = "type", default, skip_serializing_if = "Option::is_none")]
    pub line_type: Option<String>,
    /// End A at a fixed anchor, global [m]; on or above the seabed. Or `from`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anchor: Option<[f64; 3]>,
    /// End B at a fairlead, in the platform's body frame about its reference point [m]. Or `to`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fairlead: Option<[f64; 3]>,
    /// End A at the named `[[points]]` entry (fixed or free).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<String>,
    /// End B at the named `[[points]]` entry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<String>,
    /// Unstretched length [m]. Required unless `sections` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Number of elements (at least 1). Default 20.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segments: Option<i64>,
    /// A multi-section line from end A to end B, in order: each section becomes a line, joined to
    /// the next at a free point without mass (named `line<n>_joint<k>`, n this entry's number
    /// from 1, k the joint's from 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sections: Option<Vec<SectionSpec>>,
}

/// Elements of a line or section that gives no `segments`.
pub const DEFAULT_SEGMENTS: i64 = 20;

/// `[motion]`: prescribed motion of the platform reference point.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    /// "sinusoid", "table" or "rao". Required.
    pub kind: String,
    /// Sinusoids per degree of freedom ([m] for surge, sway, heave; [deg] for roll, pitch, yaw).
    pub surge: Option<SinusoidSpec>,
    pub sway: Option<SinusoidSpec>,
    pub heave: Option<SinusoidSpec>,
    pub roll: Option<SinusoidSpec>,
    pub pitch: Option<SinusoidSpec>,
    pub yaw: Option<SinusoidSpec>,
    /// CSV table for kind = "table": columns time,surge,sway,heave,roll,pitch,yaw [s, m, deg];
    /// for kind = "rao", the RAOs: a WAMIT `.4` file or a CSV (docs/rao.md). Relative to the
    /// case file.
    pub file: Option<String>,
    /// Ramp time of every sinusoid [s] (each DOF's own `ramp` overrides it). Default 0: none.
    pub ramp: Option<f64>,
    /// WAMIT's length scale ULEN of a `.4` RAO file [m]. Default 1.
    pub ulen: Option<f64>,
    /// The phase convention of a CSV RAO file: "lead" (WAMIT's, x = |R| a cos(wt + phase), the
    /// default) or "lag" (OrcaFlex's, x = |R| a cos(wt - phase)).
    pub phase: Option<String>,
    /// The mean offset of an RAO-driven motion: surge, sway, heave [m], roll, pitch, yaw [deg].
    /// Default zero.
    pub mean: Option<[f64; 6]>,
    /// A slow-drift motion table added to an RAO-driven motion: columns as `file` of kind
    /// "table". Relative to the case file.
    pub drift_file: Option<String>,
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
    /// Ramp time [s]: the sinusoid grows as (1 - cos(pi t / ramp)) / 2 before it, so the motion
    /// starts at rest. Default `motion.ramp`, else 0 (none).
    pub ramp: Option<f64>,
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
    /// What seabed friction holds at rest: "as-laid" (default: the frictionless equilibrium,
    /// every friction anchor under its node, no shear on the seabed) or "relaxed" (friction acts
    /// while the state settles from the catenary first guess, and keeps the shear that leaves).
    /// `false` and `true`, an earlier form of this key, mean "as-laid" and "relaxed".
    #[serde(default)]
    pub friction: StaticFriction,
}

impl Default for StaticsSpec {
    fn default() -> Self {
        StaticsSpec {
            tolerance: default_tol(),
            max_time: default_max_time(),
            friction: StaticFriction::AsLaid,
        }
    }
}

fn default_tol() -> f64 {
    1e-5
}
fn default_max_time() -> f64 {
    1000.0
}
