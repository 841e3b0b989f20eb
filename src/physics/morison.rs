//! Morison hydrodynamics on a line node (docs/theory.md section 1, Eqs. 61-67): drag on the relative
//! velocity, the 3x3 added mass and the fluid inertia. CPU twin of `shaders/morison.wgsl`.
//!
//! Each element gives half of its force to each of its two nodes, with the relative velocity taken
//! at the node and split along that element's axis. (Averaging the two node velocities at the element
//! midpoint instead leaves the zig-zag transverse mode undamped.) Unstretched length and diameter
//! are used: the paper's sqrt(1 + eps) factors are not included (they change drag by about eps / 2,
//! 0.1 % at OC3 pretension). A circular section makes the vector projection equal to the paper's
//! principal-axes form and avoids its singular Euler matrix for vertical elements.

use crate::vec3::{Sym3, V3};

/// Per-element coefficients, each already halved for one node's share.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MorisonShare {
    /// Normal drag `1/2 * 1/2 rho_w Cd_n d l0` [kg/m].
    pub drag_normal: f64,
    /// Tangential drag `1/2 * 1/2 rho_w Cd_t pi d l0` [kg/m].
    pub drag_tangential: f64,
    /// Normal added mass `1/2 rho_w A l0 Ca_n` [kg].
    pub added_normal: f64,
    /// Tangential added mass `1/2 rho_w A l0 Ca_t` [kg].
    pub added_tangential: f64,
    /// Displaced mass `1/2 rho_w A l0` [kg] (Froude-Krylov part of the fluid inertia).
    pub displaced: f64,
}

impl MorisonShare {
    /// Coefficients of one node's half of an element of unstretched length `l0` [m].
    pub fn new(rho_water: f64, diameter: f64, l0: f64, cd_n: f64, cd_t: f64, ca_n: f64, ca_t: f64) -> Self {
        let area = std::f64::consts::PI * diameter * diameter / 4.0;
        let half = 0.5;
        MorisonShare {
            drag_normal: half * 0.5 * rho_water * cd_n * diameter * l0,
            drag_tangential: half * 0.5 * rho_water * cd_t * std::f64::consts::PI * diameter * l0,
            added_normal: half * rho_water * area * l0 * ca_n,
            added_tangential: half * rho_water * area * l0 * ca_t,
            displaced: half * rho_water * area * l0,
        }
    }

    /// The coefficients of the `wet` fraction of the share (physics/surface.rs).
    #[inline(always)]
    pub fn scaled(&self, wet: f64) -> Self {
        MorisonShare {
            drag_normal: self.drag_normal * wet,
            drag_tangential: self.drag_tangential * wet,
            added_normal: self.added_normal * wet,
            added_tangential: self.added_tangential * wet,
            displaced: self.displaced * wet,
        }
    }
}

/// One element's drag share on a node [N]: `v_rel = u_water - v_node`, split along the element's
/// unit vector `e`: `F = c_n |V_n| V_n + c_t |V_t| V_t`.
#[inline(always)]
pub fn drag_share(v_rel: V3, e: V3, c: &MorisonShare) -> V3 {
    let vt_mag = v_rel.dot(e);
    let v_t = e * vt_mag;
    let v_n = v_rel - v_t;
    v_n * (c.drag_normal * v_n.norm()) + v_t * (c.drag_tangential * vt_mag.abs())
}

/// Adds one element's added-mass share `Ca_n (I - e e^T) + Ca_t e e^T` (scaled) to `m` (Eq. 63).
#[inline(always)]
pub fn add_added_mass_share(m: Sym3, e: V3, c: &MorisonShare) -> Sym3 {
    let mut out = m;
    out.xx += c.added_normal;
    out.yy += c.added_normal;
    out.zz += c.added_normal;
    out.add_outer(c.added_tangential - c.added_normal, e)
}

/// One element's fluid-inertia share on a node [N] (Eq. 66): Froude-Krylov plus the added mass of
/// the water's acceleration, `[I + Ca_n (I - e e^T) + Ca_t e e^T] rho_w A l0 / 2 * a_water`.
#[inline(always)]
pub fn fluid_inertia_share(a_water: V3, e: V3, c: &MorisonShare) -> V3 {
    let along = e * a_water.dot(e);
    let normal = a_water - along;
    normal * (c.displaced + c.added_normal) + along * (c.displaced + c.added_tangential)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oc3() -> MorisonShare {
        MorisonShare::new(1025.0, 0.09, 30.0, 1.6, 0.1, 1.0, 0.0)
    }

    #[test]
    fn normal_flow_on_horizontal_element() {
        // Flow 1 m/s along z across an element along x: F = 1/2 * 1/2 rho Cd d l0 * 1 * 1.
        let c = oc3();
        let f = drag_share(V3::new(0.0, 0.0, 1.0), V3::new(1.0, 0.0, 0.0), &c);
        let expected = 0.25 * 1025.0 * 1.6 * 0.09 * 30.0;
        println!("normal drag {:.1e} N from the closed form", (f.z - expected).abs());
        // Measured 0; 1e-12 N (on 277 N) is round-off.
        assert!((f.z - expected).abs() < 1e-12 && f.x == 0.0 && f.y == 0.0, "{f:?}");
    }

    #[test]
    fn axial_flow_uses_tangential_coefficient() {
        let c = oc3();
        let e = V3::new(0.0, 0.6, 0.8);
        let f = drag_share(e * -2.0, e, &c);
        let expected = -0.25 * 1025.0 * 0.1 * std::f64::consts::PI * 0.09 * 30.0 * 4.0;
        println!("axial drag {:.1e} relative", (f - e * expected).norm() / expected.abs());
        // Measured 0; 1e-12 is round-off.
        assert!((f - e * expected).norm() < 1e-12 * expected.abs(), "{f:?}");
    }

    #[test]
    fn vertical_element_is_not_singular() {
        // The paper's Euler-angle projection is singular here; the vector form is not.
        let c = oc3();
        let f = drag_share(V3::new(0.3, -0.4, 0.0), V3::new(0.0, 0.0, 1.0), &c);
        let expected = V3::new(0.3, -0.4, 0.0) * (c.drag_normal * 0.5);
        println!("vertical element drag {:.1e} N", (f - expected).norm());
        assert!((f - expected).norm() < 1e-12);
    }

    #[test]
    fn drag_is_quadratic_and_odd() {
        let c = oc3();
        let e = V3::new(0.8, 0.0, 0.6);
        let v = V3::new(0.2, 0.5, -0.1);
        let f1 = drag_share(v, e, &c);
        let f2 = drag_share(v * 2.0, e, &c);
        let fm = drag_share(-v, e, &c);
        println!(
            "quadratic {:.1e}, odd {:.1e} relative",
            (f2 - f1 * 4.0).norm() / f2.norm(),
            (fm + f1).norm() / f1.norm()
        );
        assert!((f2 - f1 * 4.0).norm() < 1e-12 * f2.norm());
        assert!((fm + f1).norm() < 1e-12 * f1.norm());
    }

    #[test]
    fn added_mass_matrix_has_normal_and_tangential_eigenvalues() {
        let c = MorisonShare::new(1025.0, 0.09, 30.0, 1.6, 0.1, 1.0, 0.25);
        let e = V3::new(0.0, 0.6, 0.8);
        let m = add_added_mass_share(Sym3::default(), e, &c);
        // Along e: Ca_t share; normal to e: Ca_n share.
        let along = m.mul_vec(e);
        println!(
            "added mass along e {:.1e}, normal {:.1e} kg",
            (along - e * c.added_tangential).norm(),
            (m.mul_vec(V3::new(1.0, 0.0, 0.0)) - V3::new(1.0, 0.0, 0.0) * c.added_normal).norm()
        );
        assert!((along - e * c.added_tangential).norm() < 1e-12);
        let n = V3::new(1.0, 0.0, 0.0);
        assert!((m.mul_vec(n) - n * c.added_normal).norm() < 1e-12);
    }

    #[test]
    fn fluid_inertia_equals_displaced_plus_added_mass_times_acceleration() {
        let c = oc3();
        let e = V3::new(1.0, 0.0, 0.0);
        let a = V3::new(0.5, 0.0, 2.0);
        let f = fluid_inertia_share(a, e, &c);
        println!(
            "fluid inertia x {:.1e}, z {:.1e} N",
            (f.x - c.displaced * 0.5).abs(),
            (f.z - 2.0 * c.displaced * 2.0).abs()
        );
        // along x: displaced (Ca_t = 0); along z: displaced * (1 + Ca_n) = 2 displaced.
        assert!((f.x - c.displaced * 0.5).abs() < 1e-12);
        assert!((f.z - 2.0 * c.displaced * 2.0).abs() < 1e-12);
    }
}
