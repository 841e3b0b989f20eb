//! What a line's shape says at one instant: the tension of each segment from its stretch, and the
//! touchdown point (where the line leaves the seabed). Read from node positions alone, so every
//! backend's output gives the same numbers.

use super::LineParams;
use crate::physics::internal_force::stress_total;
use crate::vec3::V3;

/// The elastic tension of each segment of a line with nodes `x` (end A first) [N]: the stress the
/// case's strain measure gives its stretched length, times the area, none in compression. The
/// axial damping BA times the strain rate is not part of it.
pub fn segment_tensions(p: &LineParams, x: &[V3], out: &mut Vec<f64>) {
    out.clear();
    out.extend(x.windows(2).map(|w| {
        let l = (w[1] - w[0]).norm();
        (stress_total(l, p.l0, p.e_mod, p.strain) * p.area).max(0.0)
    }));
}

/// The tension at each node [N]: at an interior node the mean of its two segments', at an end
/// its segment's (MoorDyn's node tension, but for the ends, where MoorDyn gives the node's net
/// force).
pub fn node_tensions(seg: &[f64], out: &mut Vec<f64>) {
    out.clear();
    if seg.is_empty() {
        return;
    }
    out.push(seg[0]);
    out.extend(seg.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    out.push(seg[seg.len() - 1]);
}

/// The touchdown point of a line with nodes `x` (end A first) on a seabed at height `seabed_z`:
/// the node in contact (below the seabed, where the contact force acts) nearest end B, as its
/// unstretched arc length from end A [m] and its position. `None` when no node touches.
pub fn touchdown(p: &LineParams, x: &[V3], seabed_z: f64) -> Option<(f64, V3)> {
    let j = x.iter().rposition(|n| n.z < seabed_z)?;
    Some((j as f64 * p.l0, x[j]))
}
