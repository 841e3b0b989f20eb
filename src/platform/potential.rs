//! Potential flow from WAMIT files as one of the body's loads (docs/platform.md): the constant
//! infinite-frequency added mass and the hydrostatic restoring go into the body's matrices
//! ([`PotentialFlow::a_inf`], [`PotentialFlow::c_hst`]); each step adds the radiation memory,
//! the first-order wave excitation and the slow drift ([`PotentialFlow::load`]).
//!
//! Frames: the WAMIT coefficients are about the WAMIT body's origin, which sits at `origin` in
//! the body frame. With J = [[I, -[r]x], [0, I]] mapping the reference point's velocity to the
//! origin's, every matrix is moved to the reference point as J^T A J and every load as J^T F.
//! The loads are linear: they act on the body at rest (the wave excitation and drift) or on its
//! generalized velocity (the memory), in the global frame, and are rotated into the body frame
//! with the mooring load.

use crate::hydro::drift::DriftSea;
use crate::hydro::excitation::{ExcitationSea, Phasors};
use crate::hydro::radiation::{Convolution, RadiationKernel};
use crate::hydro::state_space::{DiscreteStateSpace, StateSpaceState};
use crate::hydro::{DriftQtf, Excitation, Radiation};
use crate::waves::Waves;
use nalgebra::{Matrix6, Vector3, Vector6};
use std::sync::Arc;

/// The radiation memory of a body, shared by its realizations.
#[derive(Clone, Debug)]
pub enum Memory {
    /// No memory: A_inf alone.
    None,
    /// A state-space realisation stepped exactly for the coupling step.
    StateSpace(Arc<DiscreteStateSpace>),
    /// The convolution with the tabulated impulse response.
    Convolution(Arc<RadiationKernel>),
}

/// Slow drift.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriftMode {
    /// The mean drift of the sea alone, ramped with the square of the wave ramp.
    Mean,
    /// Newman's approximation from the QTF diagonal.
    Newman,
}

/// A body's potential-flow coefficients as read and prepared, shared by its realizations.
#[derive(Clone, Debug)]
pub struct Coefficients {
    /// Infinite-frequency added mass A_inf about O_t [kg, kg m, kg m^2] (the caller adds it to
    /// the body's added mass: it acts on the left-hand side).
    pub a_inf: Matrix6<f64>,
    /// Hydrostatic restoring of the `.hst` file about O_t [N/m, N, N m/rad] (added to C_hs).
    pub c_hst: Matrix6<f64>,
    pub memory: Memory,
    /// The frequency-domain radiation A(ω), B(ω) about O_t, for the linear response
    /// ([`super::frequency`]).
    pub radiation: Radiation,
    /// First-order excitation per unit amplitude about the WAMIT origin.
    pub excitation: Excitation,
    /// The QTF diagonal and how it is used; `None`: no slow drift.
    pub drift: Option<(DriftQtf, DriftMode)>,
    /// The WAMIT body's origin in the body frame, from O_t [m].
    pub origin: Vector3<f64>,
    /// What was read or fitted, for `vfmoor check`.
    pub notes: Vec<String>,
}

/// The potential-flow model of one body in one sea, about the reference point O_t.
#[derive(Clone, Debug)]
pub struct PotentialFlow {
    pub coefficients: Arc<Coefficients>,
    /// First-order excitation in this sea; `None` in still water.
    pub excitation: Option<ExcitationSea>,
    /// Slow drift in this sea; `None` without.
    pub drift: Option<DriftSea>,
}

/// The memory's state in one realization.
#[derive(Clone, Debug)]
pub enum MemoryState {
    None,
    StateSpace(StateSpaceState),
    Convolution(Convolution),
}

/// The state of a body's potential-flow loads in one realization: the radiation memory and the
/// sea's phasors at the body.
#[derive(Clone, Debug)]
pub struct PotentialState {
    memory: MemoryState,
    phasors: Option<Phasors>,
}

/// J of the module header for origin `r`.
pub fn transfer(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut j = Matrix6::identity();
    let s = super::rigid_body::skew(r);
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s));
    j
}

impl PotentialFlow {
    /// The model of a body with `coefficients` in `waves`, at rest with its reference point at
    /// the global origin (so its WAMIT origin at the coefficients' `origin`) and its axes those
    /// of the global frame. Errors when the sea's heading lies outside the files' headings.
    pub fn new(coefficients: Arc<Coefficients>, waves: &Waves) -> Result<PotentialFlow, String> {
        let o = [coefficients.origin.x, coefficients.origin.y];
        let (excitation, drift) = if waves.components.is_empty() {
            (None, None)
        } else {
            let e = ExcitationSea::new(&coefficients.excitation, waves, o, 0.0)?;
            let d = match &coefficients.drift {
                Some((q, _)) => Some(DriftSea::new(q, waves, o, 0.0)?),
                None => None,
            };
            (Some(e), d)
        };
        Ok(PotentialFlow {
            coefficients,
            excitation,
            drift,
        })
    }

    /// The state of a body at rest at t = 0 (no velocity history) for steps of `h` [s].
    pub fn state(&self, h: f64) -> PotentialState {
        let memory = match &self.coefficients.memory {
            Memory::None => MemoryState::None,
            Memory::StateSpace(m) => MemoryState::StateSpace(StateSpaceState::new(m.clone())),
            Memory::Convolution(k) => MemoryState::Convolution(Convolution::new(k.clone())),
        };
        let phasors = self.excitation.as_ref().map(|e| e.phasors(0.0, h));
        PotentialState { memory, phasors }
    }

    /// The memory, excitation and drift load at `time` [s] on a body of generalized velocity
    /// `xd` (surge, sway, heave [m/s], roll, pitch, yaw rates [rad/s]) [N, N m], global frame,
    /// about O_t. Advances the memory by one step and the phasors to `time`.
    pub fn load(&self, st: &mut PotentialState, xd: &Vector6<f64>, time: f64, waves: &Waves) -> Vector6<f64> {
        let c = &self.coefficients;
        let j = transfer(&c.origin);
        let qd = j * xd;
        let q: [f64; 6] = qd.into();
        let mut f = Vector6::from(match &mut st.memory {
            MemoryState::None => [0.0; 6],
            MemoryState::StateSpace(s) => s.step(q),
            MemoryState::Convolution(c) => c.push_and_load(q),
        });
        if let (Some(e), Some(p)) = (&self.excitation, st.phasors.as_mut()) {
            while p.time() < time - 1e-9 * time.abs().max(1.0) {
                p.advance();
            }
            f += Vector6::from(e.load_at(p));
            match (&self.drift, c.drift.as_ref().map(|d| d.1)) {
                (Some(d), Some(DriftMode::Newman)) => f += Vector6::from(d.load_at(p)),
                (Some(d), Some(DriftMode::Mean)) => f += Vector6::from(d.mean()) * waves.ramp_factor(time).powi(2),
                _ => {}
            }
        }
        j.transpose() * f
    }
}
