//! Mooring networks: the points that line ends attach to (fixed anchors, fairleads on the
//! platform, free points such as clump weights, buoys and the joints of multi-section lines) and
//! which line ends meet at each.
//!
//! A line's end A (node 0) is a fixed or a free point; its end B (node N) a fixed, fairlead or
//! free point. The kernels drive every end that is not free along a prescribed path (constant for
//! a fixed point); a free point is one particle whose state lives in the end nodes of the lines
//! attached to it (the same position in each), stepped after their interior nodes in every
//! substep (`crate::line::net_kernel`).

use crate::physics::point::PointConst;
use crate::vec3::V3;
use serde::{Deserialize, Serialize};

/// What holds a point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PointKind {
    /// Fixed in space (an anchor).
    #[default]
    Fixed,
    /// Fixed to the platform, given in its body frame.
    Fairlead,
    /// A 3-DOF particle moved by its own loads and the lines attached to it.
    Free,
}

impl std::fmt::Display for PointKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PointKind::Fixed => "fixed",
            PointKind::Fairlead => "fairlead",
            PointKind::Free => "free",
        })
    }
}

/// What one end of a line is attached to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attach {
    pub kind: PointKind,
    /// Global position (fixed), body-frame position (fairlead) or the initial guess (free) [m].
    pub position: V3,
    /// The named point, index into [`crate::line::MooringSystem::points`]; always set for a free
    /// end, `None` for the `anchor`/`fairlead` shorthand.
    pub point: Option<usize>,
}

impl Attach {
    pub fn fixed(position: V3) -> Attach {
        Attach {
            kind: PointKind::Fixed,
            position,
            point: None,
        }
    }

    pub fn fairlead(body: V3) -> Attach {
        Attach {
            kind: PointKind::Fairlead,
            position: body,
            point: None,
        }
    }

    pub fn is_free(&self) -> bool {
        self.kind == PointKind::Free
    }
}

/// Which end of a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// Node 0.
    A,
    /// Node N.
    B,
}

/// A named point of the network.
#[derive(Clone, Debug)]
pub struct PointParams {
    pub name: String,
    pub kind: PointKind,
    /// As [`Attach::position`].
    pub position: V3,
    /// Own mass, buoyancy, drag and contact (zero for a joint).
    pub own: PointConst,
    /// Damping of its friction anchor on the seabed per unit contact area [Pa s/m].
    pub shear_damping: f64,
    /// The line ends attached here, in line order: (line, end).
    pub attached: Vec<(usize, End)>,
}

impl PointParams {
    /// The node (within one realization) that holds the point's state: the end node of its first
    /// attached line.
    pub fn state_node(&self, node_offset: &[usize]) -> usize {
        let (l, e) = self.attached[0];
        end_node(node_offset, l, e)
    }
}

/// The node index within one realization of end `e` of line `l`.
pub fn end_node(node_offset: &[usize], l: usize, e: End) -> usize {
    match e {
        End::A => node_offset[l],
        End::B => node_offset[l + 1] - 1,
    }
}
