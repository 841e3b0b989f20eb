//! Seabed contact with smoothed Coulomb friction (method.md section 1, Eqs. 59-60). CPU twin of
//! `shaders/seabed.wgsl`.
//!
//! Stiffness and damping per unit contact area (MoorDyn's kbot [Pa/m] and cbot [Pa s/m]) on the node's
//! contact area `d (l0_j + l0_{j+1}) / 2`, no suction; friction `-mu F_z tanh(|v_h| / v_c)` along the
//! horizontal velocity so that explicit stepping does not chatter.

use crate::vec3::V3;
use serde::{Deserialize, Serialize};

/// Seabed parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeabedParams {
    /// Seabed height `-depth` [m].
    pub z: f64,
    /// Contact stiffness kbot [Pa/m].
    pub stiffness: f64,
    /// Contact damping cbot [Pa s/m].
    pub damping: f64,
    /// Coulomb friction coefficient mu [-]; 0 disables friction.
    pub friction: f64,
    /// Speed scale v_c of the smoothed friction sign [m/s].
    pub friction_velocity: f64,
}

/// Seabed force on a node at `x` moving at `v` with contact area `area` [m^2]; zero above the seabed.
#[inline(always)]
pub fn seabed_force(x: V3, v: V3, area: f64, sb: &SeabedParams) -> V3 {
    seabed_force_gap(x.z - sb.z, v, area, sb)
}

/// As [`seabed_force`], from the node's height above the seabed `gap = z - z_bot` [m] (the input
/// the GPU twin gets: its positions are stored relative to the seabed).
#[inline(always)]
pub fn seabed_force_gap(gap: f64, v: V3, area: f64, sb: &SeabedParams) -> V3 {
    if gap >= 0.0 {
        return V3::ZERO;
    }
    let normal = area * (-sb.stiffness * gap - sb.damping * v.z);
    let fz = normal.max(0.0);
    let mut f = V3::new(0.0, 0.0, fz);
    if sb.friction > 0.0 && fz > 0.0 {
        let vh = (v.x * v.x + v.y * v.y).sqrt();
        if vh > 0.0 {
            let scale = -sb.friction * fz * (vh / sb.friction_velocity).tanh() / vh;
            f.x = scale * v.x;
            f.y = scale * v.y;
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sb(mu: f64) -> SeabedParams {
        SeabedParams {
            z: -320.0,
            stiffness: 3.0e6,
            damping: 3.0e5,
            friction: mu,
            friction_velocity: 1e-3,
        }
    }

    #[test]
    fn no_force_above_seabed() {
        assert_eq!(
            seabed_force(V3::new(0.0, 0.0, -319.999), V3::new(1.0, 0.0, -1.0), 2.7, &sb(0.5)),
            V3::ZERO
        );
    }

    #[test]
    fn spring_and_damper_below_seabed() {
        // 2.6 mm penetration, moving down at 1 cm/s, area d l0 = 0.09 * 30.
        let a = 0.09 * 30.0;
        let f = seabed_force(V3::new(0.0, 0.0, -320.0026), V3::new(0.0, 0.0, -0.01), a, &sb(0.0));
        let expected = a * (3.0e6 * 0.0026 + 3.0e5 * 0.01);
        println!(
            "seabed normal force {:.6} N: {:.1e} relative",
            f.z,
            (f.z - expected).abs() / expected
        );
        // Measured 7.6e-12: the round-off of the 2.6 mm penetration taken from -320.0026 m
        // (320 x 1.1e-16 / 0.0026); tolerance 3e-11 (3x).
        assert!((f.z - expected).abs() < 3e-11 * expected, "{f:?}");
        assert_eq!((f.x, f.y), (0.0, 0.0));
    }

    #[test]
    fn no_suction_when_leaving_fast() {
        // Rising fast enough that the damper would pull the node down: clamped at zero.
        let f = seabed_force(V3::new(0.0, 0.0, -320.001), V3::new(0.0, 0.0, 1.0), 2.7, &sb(0.3));
        assert_eq!(f, V3::ZERO);
    }

    #[test]
    fn friction_opposes_sliding_and_saturates_at_mu_n() {
        let a = 2.7;
        let x = V3::new(0.0, 0.0, -320.003);
        let fast = seabed_force(x, V3::new(0.3, -0.4, 0.0), a, &sb(0.6));
        let fh = V3::new(fast.x, fast.y, 0.0);
        println!(
            "fast sliding: |F_h| {:.1e} relative from mu F_z",
            (fh.norm() - 0.6 * fast.z).abs() / fast.z
        );
        // tanh(0.5 / 1e-3) = 1: full Coulomb friction opposite the velocity.
        // Measured 0 (tanh(500) is 1 exactly); 1e-12 is round-off.
        assert!((fh.norm() - 0.6 * fast.z).abs() < 1e-12 * fast.z);
        assert!(fh.dot(V3::new(0.3, -0.4, 0.0)) < 0.0);
        // Slow sliding: smoothed, |F_h| = mu F_z tanh(v / v_c).
        let slow = seabed_force(x, V3::new(5e-4, 0.0, 0.0), a, &sb(0.6));
        let expected = 0.6 * slow.z * (0.5f64).tanh();
        println!(
            "slow sliding: {:.1e} relative from mu F_z tanh(v / v_c)",
            (slow.x + expected).abs() / expected
        );
        // Measured 0; 1e-12 is round-off.
        assert!((slow.x + expected).abs() < 1e-12 * expected);
    }
}
