//! The seas of a batch as the device holds them: per sea a header and its components, with the
//! phases reduced at an epoch.

use crate::vec3::V3;
use crate::waves::Waves;

/// The seas on the device: per sea a header (direction cos, sin, depth, ramp time) and its
/// components (amplitude, omega, k, phase at t = 0), with the epoch the uploaded phases are
/// reduced to.
pub struct Seas {
    pub rows: Vec<[f64; 4]>,
    /// Rows per sea: its header and its components.
    per_sea: usize,
    pub current: V3,
    pub epoch: f64,
}

impl Seas {
    pub fn new(seas: &[&Waves]) -> Seas {
        let rows = seas
            .iter()
            .flat_map(|w| {
                std::iter::once([w.direction.0, w.direction.1, w.depth, w.ramp])
                    .chain(w.components.iter().map(|c| [c.amplitude, c.omega, c.k, c.phase]))
            })
            .collect();
        Seas {
            rows,
            per_sea: 1 + seas[0].components.len(),
            current: seas[0].current,
            epoch: 0.0,
        }
    }

    /// The rows with the phases at `epoch` reduced modulo 2 pi in f64 (`wave_components` in
    /// kinematics.wgsl, airy_at).
    pub fn rows_at(&self, epoch: f64) -> impl Iterator<Item = [f64; 4]> + '_ {
        let tau = 2.0 * std::f64::consts::PI;
        let per_sea = self.per_sea;
        self.rows.iter().enumerate().map(move |(i, r)| {
            if i % per_sea == 0 {
                *r
            } else {
                [r[0], r[1], r[2], (r[3] - r[1] * epoch).rem_euclid(tau)]
            }
        })
    }
}
