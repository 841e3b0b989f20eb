//! The free surface: which part of a node's share of an element is in the water. CPU twin of
//! `wet_fraction` in `shaders/surface.wgsl`.
//!
//! Heights are taken from the free surface (the still water level in still water, the wave
//! elevation at the node's horizontal position in waves). A node's share of an element is the half element
//! next to it, the straight piece from the node at height `z` to `z + dz`, `dz = +-l0 e_z / 2`
//! (unstretched length, so that the share needs only the node and the element's direction). The
//! part of that piece below z = 0 carries buoyancy, drag, added mass and fluid inertia; the part
//! above carries its weight in air only.

/// Fraction [0, 1] of the straight piece from height `z` to `z + dz` [m] (above the surface)
/// below the surface.
#[inline(always)]
pub fn wet_fraction(z: f64, dz: f64) -> f64 {
    let (lo, hi) = if dz < 0.0 { (z + dz, z) } else { (z, z + dz) };
    if hi <= 0.0 {
        1.0
    } else if lo >= 0.0 {
        0.0
    } else {
        -lo / (hi - lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wet_fraction_is_the_part_below_the_still_water_level() {
        // Closed forms: a piece wholly below or above, and one crossing z = 0 at a third of
        // its height, either way up; exact in binary floating point but for the last (1e-15).
        assert_eq!(wet_fraction(-5.0, 2.0), 1.0);
        assert_eq!(wet_fraction(-5.0, 5.0), 1.0);
        assert_eq!(wet_fraction(1.0, 2.0), 0.0);
        assert_eq!(wet_fraction(0.0, 2.0), 0.0);
        assert!((wet_fraction(-1.0, 3.0) - 1.0 / 3.0).abs() < 1e-15);
        assert!((wet_fraction(2.0, -3.0) - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(wet_fraction(-1.0, 0.0), 1.0);
    }
}
