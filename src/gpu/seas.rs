//! The seas of a batch as the device holds them: per sea a header and its components, with the
//! phases reduced at an epoch.

use crate::kinematics::WaterKinematics;
use crate::vec3::V3;
use crate::waves::Waves;

/// The seas on the device: per sea a header (direction cos, sin, depth, ramp time) and two
/// records per component, (amplitude x omega, omega, k, phase at t = 0) and the constants of its
/// depth profile (e^{-2kh}, 1 / (1 - e^{-2kh})) with its amplitude (for the surface), computed
/// here once in f64 rather than by every node at every step; with the epoch the uploaded phases
/// are reduced to.
pub struct Seas {
    pub rows: Vec<[f64; 4]>,
    /// Rows per sea: its header and two per component.
    per_sea: usize,
    pub current: V3,
    pub epoch: f64,
    /// The largest of the seas' surface bounds (sums of amplitudes) [m].
    pub surface_bound: f64,
}

impl Seas {
    pub fn new(seas: &[&Waves]) -> Seas {
        let rows = seas
            .iter()
            .flat_map(|w| {
                std::iter::once([w.direction.0, w.direction.1, w.depth, w.ramp]).chain(
                    w.components.iter().zip(&w.profile).flat_map(|(c, &(e2kh, c_inv, _))| {
                        [
                            [c.amplitude * c.omega, c.omega, c.k, c.phase],
                            [e2kh, c_inv, c.amplitude, 0.0],
                        ]
                    }),
                )
            })
            .collect();
        Seas {
            rows,
            per_sea: 1 + 2 * seas[0].components.len(),
            current: seas[0].current,
            epoch: 0.0,
            surface_bound: seas.iter().map(|w| w.surface_bound()).fold(0.0, f64::max),
        }
    }

    /// The rows with the phases at `epoch` reduced modulo 2 pi in f64 (`wave_components` in
    /// kinematics.wgsl, airy_at).
    pub fn rows_at(&self, epoch: f64) -> impl Iterator<Item = [f64; 4]> + '_ {
        let tau = 2.0 * std::f64::consts::PI;
        let per_sea = self.per_sea;
        self.rows.iter().enumerate().map(move |(i, r)| {
            // A component's first record has an odd index in its sea.
            if i % per_sea % 2 == 1 {
                [r[0], r[1], r[2], (r[3] - r[1] * epoch).rem_euclid(tau)]
            } else {
                *r
            }
        })
    }
}
