//! Flat batched state of all lines of all realizations.

use super::MooringSystem;
use crate::physics::internal_force::stress_total;
use crate::vec3::V3;

/// Node positions at steps n and n-1 and the incremental element state, for `realizations`
/// copies of a [`MooringSystem`]. Velocities are not stored: the central-difference scheme uses the
/// lagged velocity `(x^n - x^{n-1}) / h` (docs/theory.md section 1).
#[derive(Clone, Debug)]
pub struct BatchState {
    pub realizations: usize,
    /// Positions x^n [m], realization-major, then line, then node.
    pub x: Vec<V3>,
    /// Positions x^{n-1} [m], same layout.
    pub x_prev: Vec<V3>,
    /// Element stress sigma [Pa] at the last path unit, realization-major, then line, then element.
    pub sigma: Vec<f64>,
    /// Element length [m] at the last path unit, same layout.
    pub length: Vec<f64>,
    /// Friction anchor of every node on the seabed (x, y) [m], node layout (physics/seabed.rs).
    pub anchor: Vec<[f64; 2]>,
}

/// Mutable view of one line's part of a [`BatchState`].
pub struct LineMut<'a> {
    pub x: &'a mut [V3],
    pub x_prev: &'a mut [V3],
    pub sigma: &'a mut [f64],
    pub length: &'a mut [f64],
    pub anchor: &'a mut [[f64; 2]],
}

/// One realization's state: positions x^n and x^{n-1} and the element and friction state, in the
/// node and element layout of [`MooringSystem`].
pub struct NetMut<'a> {
    pub x: &'a mut [V3],
    pub x_prev: &'a mut [V3],
    pub sigma: &'a mut [f64],
    pub length: &'a mut [f64],
    pub anchor: &'a mut [[f64; 2]],
}

/// Shared view of one line's part of a [`BatchState`].
#[derive(Clone, Copy)]
pub struct LineRef<'a> {
    pub x: &'a [V3],
    pub x_prev: &'a [V3],
    pub sigma: &'a [f64],
    pub length: &'a [f64],
    pub anchor: &'a [[f64; 2]],
}

impl BatchState {
    /// A batch at rest in the given node positions (one realization's worth, repeated), every
    /// friction anchor under its node.
    pub fn at_rest(sys: &MooringSystem, positions: &[V3], realizations: usize) -> BatchState {
        let anchors: Vec<[f64; 2]> = positions.iter().map(|x| [x.x, x.y]).collect();
        BatchState::resting(sys, positions, &anchors, realizations)
    }

    /// A batch at rest in the given node positions and friction anchors (one realization's
    /// worth, repeated): the static state a run starts from.
    pub fn resting(sys: &MooringSystem, positions: &[V3], anchors: &[[f64; 2]], realizations: usize) -> BatchState {
        assert_eq!(positions.len(), sys.nodes_per_realization());
        assert_eq!(anchors.len(), positions.len());
        let x: Vec<V3> = (0..realizations).flat_map(|_| positions.iter().copied()).collect();
        let mut st = BatchState {
            realizations,
            x_prev: x.clone(),
            x,
            sigma: vec![0.0; realizations * sys.elems_per_realization()],
            length: vec![0.0; realizations * sys.elems_per_realization()],
            anchor: (0..realizations).flat_map(|_| anchors.iter().copied()).collect(),
        };
        st.rebuild_element_state(sys);
        st
    }

    /// Sets every element's incremental state from the current positions (total form).
    pub fn rebuild_element_state(&mut self, sys: &MooringSystem) {
        for r in 0..self.realizations {
            for (li, p) in sys.lines.iter().enumerate() {
                let n0 = r * sys.nodes_per_realization() + sys.node_offset[li];
                let e0 = r * sys.elems_per_realization() + sys.elem_offset[li];
                for i in 0..p.segments {
                    let l = (self.x[n0 + i + 1] - self.x[n0 + i]).norm();
                    self.length[e0 + i] = l;
                    self.sigma[e0 + i] = stress_total(l, p.l0, p.e_mod, p.strain);
                }
            }
        }
    }

    fn ranges(sys: &MooringSystem, r: usize, line: usize) -> (std::ops::Range<usize>, std::ops::Range<usize>) {
        let n0 = r * sys.nodes_per_realization() + sys.node_offset[line];
        let e0 = r * sys.elems_per_realization() + sys.elem_offset[line];
        let p = &sys.lines[line];
        (n0..n0 + p.nodes(), e0..e0 + p.segments)
    }

    /// One line of one realization, read-only.
    pub fn line(&self, sys: &MooringSystem, r: usize, line: usize) -> LineRef<'_> {
        let (n, e) = Self::ranges(sys, r, line);
        LineRef {
            x: &self.x[n.clone()],
            x_prev: &self.x_prev[n.clone()],
            sigma: &self.sigma[e.clone()],
            length: &self.length[e],
            anchor: &self.anchor[n],
        }
    }

    /// One line of one realization, mutable.
    pub fn line_mut(&mut self, sys: &MooringSystem, r: usize, line: usize) -> LineMut<'_> {
        let (n, e) = Self::ranges(sys, r, line);
        LineMut {
            x: &mut self.x[n.clone()],
            x_prev: &mut self.x_prev[n.clone()],
            sigma: &mut self.sigma[e.clone()],
            length: &mut self.length[e],
            anchor: &mut self.anchor[n],
        }
    }

    /// Realization `r`'s whole network, mutable.
    pub fn realization_mut(&mut self, sys: &MooringSystem, r: usize) -> NetMut<'_> {
        let (n, e) = (sys.nodes_per_realization(), sys.elems_per_realization());
        NetMut {
            x: &mut self.x[r * n..(r + 1) * n],
            x_prev: &mut self.x_prev[r * n..(r + 1) * n],
            sigma: &mut self.sigma[r * e..(r + 1) * e],
            length: &mut self.length[r * e..(r + 1) * e],
            anchor: &mut self.anchor[r * n..(r + 1) * n],
        }
    }

    /// Every realization's whole network as disjoint mutable views.
    pub fn realizations_mut<'a>(&'a mut self, sys: &MooringSystem) -> Vec<NetMut<'a>> {
        let (npr, epr) = (sys.nodes_per_realization(), sys.elems_per_realization());
        self.x
            .chunks_mut(npr)
            .zip(self.x_prev.chunks_mut(npr))
            .zip(self.sigma.chunks_mut(epr.max(1)))
            .zip(self.length.chunks_mut(epr.max(1)))
            .zip(self.anchor.chunks_mut(npr))
            .map(|((((x, x_prev), sigma), length), anchor)| NetMut {
                x,
                x_prev,
                sigma,
                length,
                anchor,
            })
            .collect()
    }

    /// All lines of every realization as disjoint mutable views (realization-major, then line).
    pub fn lines_mut<'a>(&'a mut self, sys: &MooringSystem) -> Vec<LineMut<'a>> {
        let mut out = Vec::with_capacity(self.realizations * sys.lines.len());
        let (mut x, mut xp) = (&mut self.x[..], &mut self.x_prev[..]);
        let (mut sg, mut ln) = (&mut self.sigma[..], &mut self.length[..]);
        let mut an = &mut self.anchor[..];
        for _ in 0..self.realizations {
            for p in &sys.lines {
                let (a, b) = std::mem::take(&mut x).split_at_mut(p.nodes());
                x = b;
                let (c, d) = std::mem::take(&mut xp).split_at_mut(p.nodes());
                xp = d;
                let (e, f) = std::mem::take(&mut sg).split_at_mut(p.segments);
                sg = f;
                let (g, h) = std::mem::take(&mut ln).split_at_mut(p.segments);
                ln = h;
                let (i, j) = std::mem::take(&mut an).split_at_mut(p.nodes());
                an = j;
                out.push(LineMut {
                    x: a,
                    x_prev: c,
                    sigma: e,
                    length: g,
                    anchor: i,
                });
            }
        }
        out
    }
}
