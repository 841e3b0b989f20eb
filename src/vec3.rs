//! A small 3-vector for the per-node hot loops.
//!
//! The line kernels touch a handful of 3-vectors per node per step; a `Copy` struct with inlined
//! operators keeps them in registers and reads like the equations in docs/theory.md section 1.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// Cartesian vector in the global frame (x, y horizontal, z up) unless stated otherwise.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct V3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl V3 {
    pub const ZERO: V3 = V3 { x: 0.0, y: 0.0, z: 0.0 };

    #[inline(always)]
    pub const fn new(x: f64, y: f64, z: f64) -> V3 {
        V3 { x, y, z }
    }

    #[inline(always)]
    pub fn from_array(a: [f64; 3]) -> V3 {
        V3::new(a[0], a[1], a[2])
    }

    #[inline(always)]
    pub fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }

    #[inline(always)]
    pub fn dot(self, o: V3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[inline(always)]
    pub fn cross(self, o: V3) -> V3 {
        V3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    #[inline(always)]
    pub fn norm2(self) -> f64 {
        self.dot(self)
    }

    #[inline(always)]
    pub fn norm(self) -> f64 {
        self.norm2().sqrt()
    }

    /// Horizontal magnitude sqrt(x^2 + y^2).
    #[inline(always)]
    pub fn norm_h(self) -> f64 {
        (self.x * self.x + self.y * self.y).sqrt()
    }

    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// Linear interpolation `self + s (o - self)`.
    #[inline(always)]
    pub fn lerp(self, o: V3, s: f64) -> V3 {
        self + (o - self) * s
    }
}

impl Add for V3 {
    type Output = V3;
    #[inline(always)]
    fn add(self, o: V3) -> V3 {
        V3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for V3 {
    type Output = V3;
    #[inline(always)]
    fn sub(self, o: V3) -> V3 {
        V3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Neg for V3 {
    type Output = V3;
    #[inline(always)]
    fn neg(self) -> V3 {
        V3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<f64> for V3 {
    type Output = V3;
    #[inline(always)]
    fn mul(self, s: f64) -> V3 {
        V3::new(self.x * s, self.y * s, self.z * s)
    }
}

impl Mul<V3> for f64 {
    type Output = V3;
    #[inline(always)]
    fn mul(self, v: V3) -> V3 {
        v * self
    }
}

impl Div<f64> for V3 {
    type Output = V3;
    #[inline(always)]
    fn div(self, s: f64) -> V3 {
        V3::new(self.x / s, self.y / s, self.z / s)
    }
}

impl AddAssign for V3 {
    #[inline(always)]
    fn add_assign(&mut self, o: V3) {
        *self = *self + o;
    }
}

impl SubAssign for V3 {
    #[inline(always)]
    fn sub_assign(&mut self, o: V3) {
        *self = *self - o;
    }
}

/// Symmetric 3x3 matrix stored as (xx, yy, zz, xy, xz, yz): the node mass matrices of Eq. 71.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sym3 {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

impl Sym3 {
    /// `a I`.
    #[inline(always)]
    pub fn scaled_identity(a: f64) -> Sym3 {
        Sym3 {
            xx: a,
            yy: a,
            zz: a,
            xy: 0.0,
            xz: 0.0,
            yz: 0.0,
        }
    }

    /// `self + b e e^T`.
    #[inline(always)]
    pub fn add_outer(self, b: f64, e: V3) -> Sym3 {
        Sym3 {
            xx: self.xx + b * e.x * e.x,
            yy: self.yy + b * e.y * e.y,
            zz: self.zz + b * e.z * e.z,
            xy: self.xy + b * e.x * e.y,
            xz: self.xz + b * e.x * e.z,
            yz: self.yz + b * e.y * e.z,
        }
    }

    #[inline(always)]
    pub fn mul_vec(self, v: V3) -> V3 {
        V3::new(
            self.xx * v.x + self.xy * v.y + self.xz * v.z,
            self.xy * v.x + self.yy * v.y + self.yz * v.z,
            self.xz * v.x + self.yz * v.y + self.zz * v.z,
        )
    }

    /// Solves `self * d = r` by the closed-form inverse (adjugate over determinant).
    #[inline(always)]
    pub fn solve(self, r: V3) -> V3 {
        let c_xx = self.yy * self.zz - self.yz * self.yz;
        let c_xy = self.xz * self.yz - self.xy * self.zz;
        let c_xz = self.xy * self.yz - self.xz * self.yy;
        let c_yy = self.xx * self.zz - self.xz * self.xz;
        let c_yz = self.xy * self.xz - self.xx * self.yz;
        let c_zz = self.xx * self.yy - self.xy * self.xy;
        let inv_det = 1.0 / (self.xx * c_xx + self.xy * c_xy + self.xz * c_xz);
        V3::new(
            (c_xx * r.x + c_xy * r.y + c_xz * r.z) * inv_det,
            (c_xy * r.x + c_yy * r.y + c_yz * r.z) * inv_det,
            (c_xz * r.x + c_yz * r.y + c_zz * r.z) * inv_det,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sym3_solve_inverts_mul() {
        // A symmetric positive-definite matrix typical of a node mass plus added mass.
        let m = Sym3::scaled_identity(2.0)
            .add_outer(0.7, V3::new(0.6, 0.0, 0.8))
            .add_outer(-0.3, V3::new(0.0, 1.0, 0.0));
        let r = V3::new(1.5, -2.0, 0.25);
        let d = m.solve(r);
        let back = m.mul_vec(d);
        assert!((back - r).norm() < 1e-14 * r.norm(), "{back:?} vs {r:?}");
    }

    #[test]
    fn cross_is_right_handed() {
        let z = V3::new(1.0, 0.0, 0.0).cross(V3::new(0.0, 1.0, 0.0));
        assert_eq!(z, V3::new(0.0, 0.0, 1.0));
    }
}
