//! RAO-driven motion: the reference point moves as its displacement RAOs answer the case's own
//! sea, plus a mean offset and an optional slow-drift table (docs/rao.md).
//!
//! Convention (WAMIT's, as [`crate::hydro::excitation`]): a wave whose elevation at the RAOs'
//! origin is Re{A e^{iωt}} moves DOF j as Re{RAO_j(ω, β) A e^{iωt}}, translations in m per m of
//! wave amplitude, rotations in rad per m. So the motion in a sea of components
//! a_i cos(k_i s - ω_i t + φ_i) is the excitation sum of [`ExcitationSea`] with the RAO table in
//! place of the excitation table, evaluated at the mean position (the waves' phase origin) and
//! rotated by the mean yaw: the same sea, the same components, as the lines see.
//!
//! The wave part takes the sea's start ramp ([`crate::waves::Waves::ramp_factor`]), so motion and
//! line kinematics start together; the mean offset and the slow drift do not.
//! Interpolation as for the excitation: complex-linear in frequency, held below the table's
//! lowest frequency, zero above its highest, linear in heading.

use super::table::table_at;
use crate::hydro::excitation::{ExcitationSea, Phasors};
use crate::hydro::Excitation;
use crate::waves::Waves;

/// A slow-drift motion table: `time` increasing [s], `values` surge..yaw [m, deg], linear in
/// between and held outside.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftTable {
    pub time: Vec<f64>,
    pub values: Vec<[f64; 6]>,
}

/// The motion of one realization: its RAOs in its sea.
#[derive(Clone, Debug)]
pub struct RaoMotion {
    sea: ExcitationSea,
    /// Mean offset surge..yaw [m, deg].
    mean: [f64; 6],
    drift: Option<DriftTable>,
}

impl RaoMotion {
    /// The motion of RAOs `rao` (translations [m/m], rotations [rad/m], body axes) in `waves`,
    /// about the mean offset `mean` (surge..yaw [m, deg]), with the slow drift `drift` added.
    /// Errors when the waves' heading relative to the mean yaw lies outside the RAOs' headings.
    pub fn new(
        rao: &Excitation,
        waves: &Waves,
        mean: [f64; 6],
        drift: Option<DriftTable>,
    ) -> Result<RaoMotion, String> {
        let sea = ExcitationSea::new(rao, waves, [mean[0], mean[1]], mean[5])?;
        Ok(RaoMotion { sea, mean, drift })
    }

    /// The wave-frequency part at `t` [s]: surge, sway, heave [m], roll, pitch, yaw [deg].
    pub fn wave_part(&self, t: f64) -> [f64; 6] {
        let x = self.sea.load(t);
        std::array::from_fn(|d| if d < 3 { x[d] } else { x[d].to_degrees() })
    }

    /// The whole motion at `t` [s]: mean offset, slow drift and wave part [m, deg].
    pub fn dofs_at(&self, t: f64) -> [f64; 6] {
        self.with_wave_part(t, self.wave_part(t))
    }

    /// Phasors of this motion's sea from `t0` [s] by steps `h` [s], for [`RaoMotion::dofs_at_phasors`].
    pub fn phasors(&self, t0: f64, h: f64) -> Phasors {
        self.sea.phasors(t0, h)
    }

    /// The whole motion at the phasors' time: [`RaoMotion::dofs_at`] within round-off, one
    /// complex multiply-add per component instead of a sine and a cosine.
    pub fn dofs_at_phasors(&self, p: &Phasors) -> [f64; 6] {
        let x = self.sea.load_at(p);
        let w = std::array::from_fn(|d| if d < 3 { x[d] } else { x[d].to_degrees() });
        self.with_wave_part(p.time(), w)
    }

    fn with_wave_part(&self, t: f64, w: [f64; 6]) -> [f64; 6] {
        let s = self
            .drift
            .as_ref()
            .map(|d| table_at(&d.time, &d.values, t))
            .unwrap_or([0.0; 6]);
        std::array::from_fn(|d| self.mean[d] + s[d] + w[d])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vec3::V3;
    use nalgebra::Complex;

    /// One regular wave and an RAO of one frequency: the closed form |R| a cos(ωt + arg R - φ)
    /// at the origin (the wave's elevation there a cos(φ - ωt)).
    #[test]
    fn a_regular_wave_moves_each_dof_as_the_closed_form() {
        let waves = Waves::regular(2.0, 10.0, 0.0, 200.0, 9.81, 0.0, V3::ZERO);
        let w = waves.components[0].omega;
        let r = [Complex::new(0.3, -0.4), Complex::new(0.0, 0.0), Complex::new(0.6, 0.8)];
        let rao = Excitation {
            omega: vec![0.5 * w, 2.0 * w],
            headings: vec![0.0],
            x: vec![[r[0], r[1], r[2], r[1], r[0] * 0.01, r[1]]; 2],
        };
        let m = RaoMotion::new(&rao, &waves, [0.0; 6], None).unwrap();
        let phi = waves.components[0].phase;
        for t in [0.0, 1.3, 7.7] {
            let d = m.dofs_at(t);
            let closed = |x: Complex<f64>| x.norm() * 1.0 * (w * t + x.arg() - phi).cos();
            assert!((d[0] - closed(r[0])).abs() < 1e-12);
            assert!((d[2] - closed(r[2])).abs() < 1e-12);
            assert!((d[4] - closed(r[0] * 0.01).to_degrees()).abs() < 1e-12);
        }
        // The phasors give the same motion, step after step.
        let mut p = m.phasors(0.5, 0.02);
        for _ in 0..3000 {
            let (a, b) = (m.dofs_at_phasors(&p), m.dofs_at(p.time()));
            assert!((0..6).all(|d| (a[d] - b[d]).abs() < 1e-12));
            p.advance();
        }
    }
}
