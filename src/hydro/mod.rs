//! Potential-flow hydrodynamics of a floating body from WAMIT output (docs/platform.md): the
//! coefficients as read and made dimensional ([`Radiation`], [`Excitation`], [`Hydrostatics`],
//! [`DriftQtf`]), and the time-domain loads built on them: radiation memory ([`radiation`]),
//! first-order wave excitation ([`excitation`]) and slow drift ([`drift`]).
//!
//! Frames and units: every coefficient is about the WAMIT body's origin, in its axes, in SI
//! units, dimensional (A = Ā ρ L^k, B = B̄ ρ L^k ω with k = 3, 4, 5 for force-force,
//! force-moment and moment-moment entries; C = C̄ ρ g L^k with k = 2, 3, 4; X = X̄ ρ g L^m with
//! m = 2 for forces, 3 for moments; drift q = q̄ ρ g L^m with m = 1, 2).
//! DOF order surge, sway, heave, roll, pitch, yaw; rotations in rad.

pub mod drift;
pub mod excitation;
pub mod radiation;
pub mod radiation_fit;
pub mod state_space;
pub mod wamit;

use nalgebra::{Complex, Matrix6};

/// Frequency-dependent added mass and radiation damping (WAMIT `.1`), dimensional.
#[derive(Clone, Debug, PartialEq)]
pub struct Radiation {
    /// Finite, positive frequencies [rad/s], increasing.
    pub omega: Vec<f64>,
    /// A(omega) at each frequency [kg, kg m, kg m^2].
    pub added_mass: Vec<Matrix6<f64>>,
    /// B(omega) at each frequency [kg/s, kg m/s, kg m^2/s].
    pub damping: Vec<Matrix6<f64>>,
    /// Infinite-frequency added mass A_inf (WAMIT period 0).
    pub a_inf: Matrix6<f64>,
    /// Zero-frequency added mass A_0 (WAMIT period -1).
    pub a_zero: Matrix6<f64>,
}

/// First-order wave excitation per unit wave amplitude (WAMIT `.3`), dimensional: the load
/// Re{X(omega, beta) a e^{i omega t}} on the body at rest for an incident wave of elevation
/// Re{a e^{i omega t}} at the body origin travelling towards heading beta. The same table holds a
/// body's displacement RAOs (WAMIT `.4`, [`wamit::read_motion_rao`]): X is then the motion per
/// unit wave amplitude [m/m, rad/m] (see [`crate::motion::rao`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Excitation {
    /// Frequencies [rad/s], increasing.
    pub omega: Vec<f64>,
    /// Headings [deg] (direction of travel from +x), increasing.
    pub headings: Vec<f64>,
    /// X at `[i_omega * headings.len() + i_heading][dof]` [N/m, N m/m].
    pub x: Vec<[Complex<f64>; 6]>,
}

/// Linear hydrostatic restoring (WAMIT `.hst`), dimensional: C = C̄ ρ g L^k, about the body
/// origin [N/m, N, N m/rad]. It holds the water-plane and buoyancy terms WAMIT computed; the gravity
/// terms of the body's own mass are in it only if WAMIT was given that centre of gravity.
#[derive(Clone, Debug, PartialEq)]
pub struct Hydrostatics {
    pub c: Matrix6<f64>,
}

/// The diagonal of the difference-frequency QTF (WAMIT `.12d`, or mean drift `.8`/`.9`),
/// dimensional: the mean load of a regular wave of amplitude a is `a^2 q` [N/m^2, N m/m^2].
///
/// Convention, as verified in OpenFAST HydroDyn (`modules/hydrodyn/src/WAMIT2.f90`): the files
/// hold q̄ per square amplitude, q = q̄ ρ g L (forces) and q̄ ρ g L² (moments)
/// (`Read_DataFile4D`, `Read_DataFile3D`: exponent 1 for DOFs 1-3, 2 for 4-6); the mean drift is
/// Σ_m Re{q_m a_m a_m*} (`MnDrift_InitCalc`) with a_m the complex amplitude of component m,
/// whose modulus is the component's amplitude (SeaState `Waves.f90`,
/// `Get_1Spsd_and_WaveElevC0`: a regular wave of height H gives |a| = H/2). So a regular wave
/// feels a² q, factor 1, not 1/2; the same diagonal feeds HydroDyn's Newman approximation.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftQtf {
    /// Frequencies [rad/s], increasing.
    pub omega: Vec<f64>,
    /// Headings [deg], increasing.
    pub headings: Vec<f64>,
    /// q at `[i_omega * headings.len() + i_heading][dof]`; DOFs the file lacks are zero.
    pub q: Vec<[f64; 6]>,
}
