//! Mooring lines: parameters derived from the case, flat batched state, the CPU stepping kernel,
//! the analytic catenary and the stable step (method.md section 1).
//!
//! Layout: every node of every line of every realization sits in one flat array, realization-major,
//! then line, then node (anchor = node 0, fairlead = node N). Elements likewise. All realizations
//! share the line parameters and the offset tables, so one offset table serves the whole batch.

pub mod catenary;
pub mod kernel;
pub mod stability;
pub mod state;

use crate::physics::internal_force::{resolve_axial_damping, AxialSection, StrainMeasure};
use crate::physics::morison::MorisonShare;
use crate::physics::seabed::SeabedParams;
use crate::physics::wet_weight_per_length;
use crate::vec3::V3;

/// Physical and numerical parameters of one line, all SI, derived once from the case.
#[derive(Clone, Debug)]
pub struct LineParams {
    /// Number of elements N (nodes N + 1).
    pub segments: usize,
    /// Unstretched length L [m].
    pub length: f64,
    /// Unstretched element length l0 = L / N [m].
    pub l0: f64,
    /// 1 / l0 [1/m].
    pub inv_l0: f64,
    /// Hydrodynamic diameter d [m].
    pub diameter: f64,
    /// Cross-section area pi d^2 / 4 [m^2].
    pub area: f64,
    /// Mass per unit length m_l [kg/m].
    pub mass_per_length: f64,
    /// Axial stiffness EA [N].
    pub ea: f64,
    /// Young's modulus E = EA / A [Pa].
    pub e_mod: f64,
    /// Axial strain-rate damping BA, resolved [N s].
    pub ba: f64,
    /// VFIFE mass-proportional damping xi [1/s].
    pub xi: f64,
    /// Strain accumulated by the incremental internal force.
    pub strain: StrainMeasure,
    /// Mass of an interior node M_j = m_l l0 [kg]; end nodes carry half.
    pub node_mass: f64,
    /// Wet weight per length w [N/m] (Eq. 58).
    pub wet_weight: f64,
    /// One node's share of one element's Morison coefficients.
    pub morison: MorisonShare,
    /// Seabed contact area of one node's share of one element, d l0 / 2 [m^2].
    pub contact_area_share: f64,
    /// Anchor position, global [m].
    pub anchor: V3,
    /// Fairlead position in the platform body frame about the reference point [m].
    pub fairlead_body: V3,
    /// Line-type name (for messages).
    pub type_name: String,
}

/// Inputs of one line in SI units, as read from the case.
#[derive(Clone, Debug)]
pub struct LineInput {
    pub type_name: String,
    pub diameter: f64,
    pub mass_per_length: f64,
    pub ea: f64,
    /// BA input: [N s], or negative for a fraction of critical.
    pub axial_damping: f64,
    pub internal_damping: f64,
    pub cd_normal: f64,
    pub cd_tangential: f64,
    pub ca_normal: f64,
    pub ca_tangential: f64,
    pub anchor: V3,
    pub fairlead_body: V3,
    pub length: f64,
    pub segments: usize,
    pub strain: StrainMeasure,
}

/// Water and gravity shared by all lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Environment {
    /// Water depth [m]; the seabed is at z = -depth.
    pub depth: f64,
    /// Water density rho_w [kg/m^3].
    pub rho_water: f64,
    /// Gravity g [m/s^2].
    pub gravity: f64,
    /// Uniform current [m/s].
    pub current: V3,
}

impl LineParams {
    pub fn new(inp: &LineInput, env: &Environment) -> LineParams {
        let n = inp.segments;
        let l0 = inp.length / n as f64;
        let area = std::f64::consts::PI * inp.diameter * inp.diameter / 4.0;
        LineParams {
            segments: n,
            length: inp.length,
            l0,
            inv_l0: 1.0 / l0,
            diameter: inp.diameter,
            area,
            mass_per_length: inp.mass_per_length,
            ea: inp.ea,
            e_mod: inp.ea / area,
            ba: resolve_axial_damping(inp.axial_damping, l0, inp.ea, inp.mass_per_length),
            xi: inp.internal_damping,
            strain: inp.strain,
            node_mass: inp.mass_per_length * l0,
            wet_weight: wet_weight_per_length(inp.mass_per_length, inp.diameter, env.rho_water, env.gravity),
            morison: MorisonShare::new(
                env.rho_water,
                inp.diameter,
                l0,
                inp.cd_normal,
                inp.cd_tangential,
                inp.ca_normal,
                inp.ca_tangential,
            ),
            contact_area_share: 0.5 * inp.diameter * l0,
            anchor: inp.anchor,
            fairlead_body: inp.fairlead_body,
            type_name: inp.type_name.clone(),
        }
    }

    /// The element properties the internal force needs.
    #[inline(always)]
    pub fn axial(&self) -> AxialSection {
        AxialSection {
            l0: self.l0,
            inv_l0: self.inv_l0,
            e_mod: self.e_mod,
            area: self.area,
            measure: self.strain,
        }
    }

    /// Nodes N + 1.
    pub fn nodes(&self) -> usize {
        self.segments + 1
    }
}

/// A set of lines sharing one environment and seabed: the whole mooring of one realization.
#[derive(Clone, Debug)]
pub struct MooringSystem {
    pub lines: Vec<LineParams>,
    pub env: Environment,
    pub seabed: SeabedParams,
    /// First node of each line within one realization; last entry = nodes per realization.
    pub node_offset: Vec<usize>,
    /// First element of each line within one realization; last entry = elements per realization.
    pub elem_offset: Vec<usize>,
}

impl MooringSystem {
    pub fn new(lines: Vec<LineParams>, env: Environment, seabed: SeabedParams) -> MooringSystem {
        let mut node_offset = vec![0];
        let mut elem_offset = vec![0];
        for l in &lines {
            node_offset.push(node_offset.last().unwrap_or(&0) + l.nodes());
            elem_offset.push(elem_offset.last().unwrap_or(&0) + l.segments);
        }
        MooringSystem {
            lines,
            env,
            seabed,
            node_offset,
            elem_offset,
        }
    }

    pub fn nodes_per_realization(&self) -> usize {
        *self.node_offset.last().unwrap_or(&0)
    }

    pub fn elems_per_realization(&self) -> usize {
        *self.elem_offset.last().unwrap_or(&0)
    }
}
