//! A free point's own loads (clump weight, buoy, connection plate): weight, buoyancy, drag and
//! fluid inertia on its displaced volume, scaled by the fraction of the point under the surface.
//! CPU twin of `point_load` in `shaders/point.wgsl`. The lines attached to the point add their
//! end nodes' mass and loads to it (`crate::line::net_kernel`).

use crate::vec3::V3;

/// A point's constants, SI, derived once from the case.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointConst {
    /// Dry mass [kg].
    pub mass: f64,
    /// Weight in air m g [N].
    pub weight: f64,
    /// Buoyancy when submerged rho g V [N].
    pub buoyancy: f64,
    /// Drag 1/2 rho CdA [kg/m].
    pub drag: f64,
    /// Added mass Ca rho V [kg].
    pub added: f64,
    /// Displaced mass rho V [kg] (Froude-Krylov inertia).
    pub displaced: f64,
    /// Seabed contact area [m^2] (the attached line ends add their shares).
    pub seabed_area: f64,
    /// Vertical extent [m] over which the point's volume is spread for the surface (0 = a point).
    pub height: f64,
}

impl PointConst {
    /// From the case's values: mass [kg], volume [m^3], drag area CdA [m^2], added-mass
    /// coefficient, contact area [m^2] and vertical extent [m], in water of density `rho` [kg/m^3]
    /// under gravity `g` [m/s^2].
    #[allow(clippy::too_many_arguments)]
    pub fn new(mass: f64, volume: f64, cd_area: f64, ca: f64, seabed_area: f64, height: f64, rho: f64, g: f64) -> Self {
        PointConst {
            mass,
            weight: mass * g,
            buoyancy: rho * g * volume,
            drag: 0.5 * rho * cd_area,
            added: ca * rho * volume,
            displaced: rho * volume,
            seabed_area,
            height,
        }
    }
}

/// Fraction [0, 1] of a point at height `z` [m] under the still water level: for a point of
/// vertical extent `height` centred on `z`, the part below z = 0; for a point (`height` 0), 1 at
/// or below the surface and 0 above.
#[inline(always)]
pub fn point_wet_fraction(z: f64, height: f64) -> f64 {
    if height > 0.0 {
        (0.5 - z / height).clamp(0.0, 1.0)
    } else if z <= 0.0 {
        1.0
    } else {
        0.0
    }
}

/// The point's own load [N] at height `z` above the free surface moving at `v` in water of
/// velocity `u` and acceleration `a_w`, and its added mass [kg] (isotropic), both scaled by the
/// wet fraction.
#[inline(always)]
pub fn point_load(c: &PointConst, z: f64, v: V3, u: V3, a_w: V3) -> (V3, f64) {
    let f = point_wet_fraction(z, c.height);
    let v_rel = u - v;
    let mut force = v_rel * (f * c.drag * v_rel.norm()) + a_w * (f * (c.displaced + c.added));
    force.z += f * c.buoyancy - c.weight;
    (force, f * c.added)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_loses_buoyancy_drag_and_added_mass_above_the_surface() {
        // 2 t, 8 m3, CdA 4 m2, Ca 0.5 in 1025 kg/m3: submerged, (rho V - m) g up, 1/2 rho CdA
        // |v| v of drag, Ca rho V added; above, m g down and nothing else; a 2 m tall point
        // centred 0.5 m above the surface is a quarter under. Closed forms, round-off only.
        let c = PointConst::new(2000.0, 8.0, 4.0, 0.5, 0.0, 0.0, 1025.0, 9.80665);
        let v = V3::new(-1.0, 0.0, 0.0);
        let (f, a) = point_load(&c, -10.0, v, V3::ZERO, V3::ZERO);
        assert!((f.z - (1025.0 * 8.0 - 2000.0) * 9.80665).abs() < 1e-9);
        assert!((f.x - 0.5 * 1025.0 * 4.0).abs() < 1e-9);
        assert!((a - 0.5 * 1025.0 * 8.0).abs() < 1e-9);
        let (f, a) = point_load(&c, 1.0, v, V3::ZERO, V3::new(1.0, 0.0, 0.0));
        assert_eq!((f, a), (V3::new(0.0, 0.0, -2000.0 * 9.80665), 0.0));
        assert!((point_wet_fraction(0.5, 2.0) - 0.25).abs() < 1e-15);
    }
}
