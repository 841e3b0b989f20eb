//! Water kinematics seen by the line nodes (docs/theory.md sections 1 and 5): velocity and acceleration of
//! the water at a point. Still water and a uniform current now; waves implement the same trait.

use crate::vec3::V3;

/// Water velocity [m/s] and acceleration [m/s^2] at a point and time.
pub trait WaterKinematics: Send + Sync {
    /// False when the acceleration is zero everywhere, so kernels may skip the fluid-inertia term.
    const ACCELERATES: bool;

    /// Velocity and acceleration of the water at `x` [m] (global frame) at time `t` [s].
    fn at(&self, x: V3, t: f64) -> (V3, V3);

    /// The same at node `node` of the line being stepped (a table of held values may answer by
    /// index; the default evaluates at `x`).
    #[inline(always)]
    fn at_node(&self, node: usize, x: V3, t: f64) -> (V3, V3) {
        let _ = node;
        self.at(x, t)
    }

    /// The free surface's height [m] over the still water level at the horizontal position of
    /// `x` at time `t` (0: still water).
    #[inline(always)]
    fn surface(&self, x: V3, t: f64) -> f64 {
        let _ = (x, t);
        0.0
    }

    /// A bound on |surface| everywhere and always [m]: a point lower than this under the still
    /// water level is under water without evaluating it.
    #[inline(always)]
    fn surface_bound(&self) -> f64 {
        0.0
    }
}

/// The height of `x` [m] above the free surface, where `reach` [m] above it matters (a node's
/// shares reach half an element up, a point half its height): a point deeper than `reach` below
/// the lowest the surface goes is given its own height, which is as wet.
#[inline(always)]
pub fn height_above_surface<W: WaterKinematics>(water: &W, x: V3, t: f64, reach: f64) -> f64 {
    if x.z + reach < -water.surface_bound() {
        x.z
    } else {
        x.z - water.surface(x, t)
    }
}

impl<T: WaterKinematics> WaterKinematics for &T {
    const ACCELERATES: bool = T::ACCELERATES;

    #[inline(always)]
    fn at(&self, x: V3, t: f64) -> (V3, V3) {
        (**self).at(x, t)
    }

    #[inline(always)]
    fn at_node(&self, node: usize, x: V3, t: f64) -> (V3, V3) {
        (**self).at_node(node, x, t)
    }

    #[inline(always)]
    fn surface(&self, x: V3, t: f64) -> f64 {
        (**self).surface(x, t)
    }

    #[inline(always)]
    fn surface_bound(&self) -> f64 {
        (**self).surface_bound()
    }
}

/// Kinematics held over a coupling step: evaluated once per node at the step's start (node
/// positions held) and looked up by node index in every substep; the free surface is the sea's
/// `surface` at each substep's time.
#[derive(Clone, Copy, Debug)]
pub struct Held<'a, S: WaterKinematics = UniformCurrent> {
    pub velocity: &'a [V3],
    pub acceleration: &'a [V3],
    pub sea: &'a S,
}

impl<S: WaterKinematics> WaterKinematics for Held<'_, S> {
    const ACCELERATES: bool = true;

    fn at(&self, _x: V3, _t: f64) -> (V3, V3) {
        // Only reached through at_node in the kernels.
        (V3::ZERO, V3::ZERO)
    }

    #[inline(always)]
    fn at_node(&self, node: usize, _x: V3, _t: f64) -> (V3, V3) {
        (self.velocity[node], self.acceleration[node])
    }

    #[inline(always)]
    fn surface(&self, x: V3, t: f64) -> f64 {
        self.sea.surface(x, t)
    }

    #[inline(always)]
    fn surface_bound(&self) -> f64 {
        self.sea.surface_bound()
    }
}

/// Uniform, steady current (zero for still water).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UniformCurrent {
    /// Current velocity [m/s], global frame.
    pub velocity: V3,
}

impl WaterKinematics for UniformCurrent {
    const ACCELERATES: bool = false;

    #[inline(always)]
    fn at(&self, _x: V3, _t: f64) -> (V3, V3) {
        (self.velocity, V3::ZERO)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_current_is_uniform_and_steady() {
        let c = UniformCurrent {
            velocity: V3::new(0.5, -0.2, 0.0),
        };
        let (u1, a1) = c.at(V3::new(10.0, 0.0, -100.0), 0.0);
        let (u2, a2) = c.at(V3::new(-500.0, 3.0, -5.0), 123.0);
        assert_eq!(u1, u2);
        assert_eq!(u1, V3::new(0.5, -0.2, 0.0));
        assert_eq!((a1, a2), (V3::ZERO, V3::ZERO));
    }
}
