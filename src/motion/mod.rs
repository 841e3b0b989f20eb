//! Platform pose and prescribed motion of the platform reference point (docs/theory.md section 2 for the
//! Cardan angles; T_gb is [`crate::platform::rigid_body::t_gb`]): sinusoids, a table, or the
//! response of displacement RAOs to the case's sea ([`rao`]).

pub mod rao;
mod table;

pub use rao::RaoMotion;
use table::table_at;

use crate::platform::rigid_body::t_gb;
use crate::vec3::V3;
use nalgebra::Matrix3;

/// Names of the six degrees of freedom, in order.
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// Position of the reference point O_t [m] and Cardan angles roll, pitch, yaw [rad].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    pub translation: V3,
    /// Roll alpha, pitch beta, yaw gamma [rad].
    pub angles: [f64; 3],
}

impl Pose {
    /// From surge, sway, heave [m] and roll, pitch, yaw [deg].
    pub fn from_dofs_deg(d: [f64; 6]) -> Pose {
        Pose {
            translation: V3::new(d[0], d[1], d[2]),
            angles: [d[3].to_radians(), d[4].to_radians(), d[5].to_radians()],
        }
    }

    /// Surge, sway, heave [m] and roll, pitch, yaw [deg].
    pub fn to_dofs_deg(&self) -> [f64; 6] {
        let t = self.translation;
        [
            t.x,
            t.y,
            t.z,
            self.angles[0].to_degrees(),
            self.angles[1].to_degrees(),
            self.angles[2].to_degrees(),
        ]
    }

    /// The global-to-body rotation T_gb of Eq. 2.
    pub fn t_gb(&self) -> Matrix3<f64> {
        let [a, b, g] = self.angles;
        t_gb(a, b, g)
    }

    /// Global position of a point given in the body frame about O_t: `O_t + T_gb^T r`.
    pub fn to_global(&self, r_body: V3) -> V3 {
        let t = self.t_gb();
        let r = [r_body.x, r_body.y, r_body.z];
        let col = |i: usize| t[(0, i)] * r[0] + t[(1, i)] * r[1] + t[(2, i)] * r[2];
        self.translation + V3::new(col(0), col(1), col(2))
    }
}

/// One sinusoidal degree of freedom: `r(t) amplitude sin(2 pi t / period + phase)`, with the
/// start ramp r of [`ramp_factor`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sinusoid {
    /// Amplitude [m] or [deg].
    pub amplitude: f64,
    /// Period [s].
    pub period: f64,
    /// Phase [deg].
    pub phase: f64,
    /// Ramp time [s]; 0 for none (the motion starts at full amplitude, its velocity jumping at
    /// t = 0 unless the phase is -90 deg).
    pub ramp: f64,
}

impl Sinusoid {
    fn at(&self, t: f64) -> f64 {
        let s = (2.0 * std::f64::consts::PI * t / self.period + self.phase.to_radians()).sin();
        ramp_factor(self.ramp, t) * self.amplitude * s
    }
}

/// The start ramp at `t` [s] for a ramp time `ramp` [s]: (1 - cos(pi t / ramp)) / 2 before it, 1
/// after, and 1 throughout for `ramp` = 0. The same as the sea's ([`crate::waves::Waves::ramp_factor`]):
/// a ramped displacement r(t) x(t) starts at rest, its velocity r' x + r x' zero at t = 0, and
/// reaches x(t) with no jump at t = ramp.
pub fn ramp_factor(ramp: f64, t: f64) -> f64 {
    if ramp > 0.0 && t < ramp {
        0.5 * (1.0 - (std::f64::consts::PI * t.max(0.0) / ramp).cos())
    } else {
        1.0
    }
}

/// Prescribed motion of the platform reference point.
#[derive(Clone, Debug)]
pub enum Motion {
    /// The platform stays at its reference position.
    Fixed,
    /// Independent sinusoids per degree of freedom (absent = zero).
    Sinusoid([Option<Sinusoid>; 6]),
    /// Linear interpolation in a table: `time` increasing [s], `values` surge..yaw [m, deg]. Held
    /// constant outside the table.
    Table { time: Vec<f64>, values: Vec<[f64; 6]> },
    /// The response of displacement RAOs to the case's sea, plus a mean offset and slow drift.
    Rao(Box<RaoMotion>),
}

impl Motion {
    /// Surge, sway, heave [m] and roll, pitch, yaw [deg] at time `t` [s].
    pub fn dofs_at(&self, t: f64) -> [f64; 6] {
        match self {
            Motion::Fixed => [0.0; 6],
            Motion::Sinusoid(s) => {
                let mut d = [0.0; 6];
                for (di, si) in d.iter_mut().zip(s) {
                    if let Some(si) = si {
                        *di = si.at(t);
                    }
                }
                d
            }
            Motion::Table { time, values } => table_at(time, values, t),
            Motion::Rao(r) => r.dofs_at(t),
        }
    }

    pub fn pose_at(&self, t: f64) -> Pose {
        Pose::from_dofs_deg(self.dofs_at(t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_gb_is_orthonormal() {
        let p = Pose::from_dofs_deg([0.0, 0.0, 0.0, 7.0, -12.0, 33.0]);
        let t = p.t_gb();
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| t[(i, k)] * t[(j, k)]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn pitch_rotates_the_keel_upwind() {
        // Right-handed pitch about +y moves a point below O_t towards -x.
        let p = Pose::from_dofs_deg([0.0, 0.0, 0.0, 0.0, 10.0, 0.0]);
        let g = p.to_global(V3::new(0.0, 0.0, -70.0));
        let b = 10f64.to_radians();
        assert!((g - V3::new(-70.0 * b.sin(), 0.0, -70.0 * b.cos())).norm() < 1e-12);
        // Yaw about +z turns +x towards +y.
        let y = Pose::from_dofs_deg([1.0, 2.0, 3.0, 0.0, 0.0, 90.0]).to_global(V3::new(5.2, 0.0, 0.0));
        assert!((y - V3::new(1.0, 7.2, 3.0)).norm() < 1e-12);
    }

    #[test]
    fn table_interpolates_and_holds() {
        let m = Motion::Table {
            time: vec![0.0, 10.0],
            values: vec![[0.0; 6], [10.0, 0.0, 0.0, 0.0, 0.0, 20.0]],
        };
        assert_eq!(m.dofs_at(5.0)[0], 5.0);
        assert_eq!(m.dofs_at(5.0)[5], 10.0);
        assert_eq!(m.dofs_at(-1.0)[0], 0.0);
        assert_eq!(m.dofs_at(99.0)[0], 10.0);
    }

    #[test]
    fn sinusoid_phase_in_degrees() {
        let s = Sinusoid {
            amplitude: 5.0,
            period: 10.0,
            phase: 90.0,
            ramp: 0.0,
        };
        let m = Motion::Sinusoid([Some(s), None, None, None, None, None]);
        assert!((m.dofs_at(0.0)[0] - 5.0).abs() < 1e-12);
        assert!((m.dofs_at(2.5)[0]).abs() < 1e-12);
    }
}
