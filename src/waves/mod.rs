//! Linear (Airy) waves with finite-depth dispersion (docs/theory.md section 5): still water, a regular
//! wave, or a JONSWAP random sea discretised into components with seeded random phases.
//!
//! Reproducibility: phases and frequency jitter come from ChaCha8 seeded with `seed` alone (a
//! portable, specified generator), so a realization is the same on any machine.
//! Frequencies: `components` equal bins over [`BAND_LOW`, `BAND_HIGH`] x omega_p, each component at
//! a random point inside its bin, so that the record does not repeat with period 2 pi / d omega. The
//! discrete spectrum is scaled so that its m0 is exactly Hs^2 / 16. Long-crested, one direction.
//! Above the still water level the kinematics are zero (no stretching).

pub mod fixed_points;

use crate::kinematics::WaterKinematics;
use crate::vec3::V3;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// JONSWAP band, as fractions of the peak frequency.
pub const BAND_LOW: f64 = 0.3;
pub const BAND_HIGH: f64 = 4.0;

/// Wave number k [rad/m] of angular frequency `omega` [rad/s] in water of depth `depth` [m]:
/// Newton on omega^2 = g k tanh(k h) from the deep-water value.
pub fn wave_number(omega: f64, depth: f64, g: f64) -> f64 {
    let k_deep = omega * omega / g;
    // Shallow-water-aware start: k h tanh(k h)^(-1/2) guess (Eckart's approximation).
    let mut k = k_deep / (k_deep * depth).tanh().sqrt().max(1e-12);
    for _ in 0..50 {
        let th = (k * depth).tanh();
        let f = g * k * th - omega * omega;
        let df = g * th + g * k * depth * (1.0 - th * th);
        let dk = f / df;
        k -= dk;
        if dk.abs() < 1e-14 * k {
            break;
        }
    }
    k
}

/// JONSWAP spectral density S(omega) [m^2 s] without its scale (alpha = 1): the shape that the
/// discretisation normalises to Hs^2 / 16.
pub fn jonswap_shape(omega: f64, omega_p: f64, gamma: f64) -> f64 {
    let sigma = if omega <= omega_p { 0.07 } else { 0.09 };
    let r = (-(omega - omega_p).powi(2) / (2.0 * sigma * sigma * omega_p * omega_p)).exp();
    omega.powi(-5) * (-1.25 * (omega_p / omega).powi(4)).exp() * gamma.powf(r)
}

/// One wave component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Component {
    /// Amplitude [m].
    pub amplitude: f64,
    /// Angular frequency [rad/s].
    pub omega: f64,
    /// Wave number [rad/m].
    pub k: f64,
    /// Phase [rad].
    pub phase: f64,
}

/// A sea state: components travelling along `direction`, over water of `depth`.
#[derive(Clone, Debug, PartialEq)]
pub struct Waves {
    pub components: Vec<Component>,
    /// Propagation direction (cos, sin) in the global x-y plane.
    pub direction: (f64, f64),
    pub depth: f64,
    /// Ramp time [s]: kinematics scaled by (1 - cos(pi t / ramp)) / 2 before it.
    pub ramp: f64,
    /// Uniform current added to the velocity [m/s].
    pub current: V3,
    /// Per component (e^{-2kh}, 1 / (1 - e^{-2kh}), the sum of a w max(w, 1) from this component
    /// on),
    /// for [`Waves::orbital`].
    pub(crate) profile: Vec<(f64, f64, f64)>,
}

impl Waves {
    /// No waves.
    pub fn still(depth: f64, current: V3) -> Waves {
        Waves::from_components(vec![], 0.0, depth, 0.0, current)
    }

    /// A sea of `components` heading `direction_deg`: sorted by wave number, with their
    /// depth-profile constants cached for [`Waves::orbital`].
    pub fn from_components(
        mut components: Vec<Component>,
        direction_deg: f64,
        depth: f64,
        ramp: f64,
        current: V3,
    ) -> Waves {
        components.sort_by(|a, b| a.k.total_cmp(&b.k));
        let d = direction_deg.to_radians();
        let mut w = Waves {
            components,
            direction: (d.cos(), d.sin()),
            depth,
            ramp,
            current,
            profile: vec![],
        };
        w.cache_profiles();
        w
    }

    fn cache_profiles(&mut self) {
        let mut bound = 0.0f64;
        let mut profile: Vec<(f64, f64, f64)> = self
            .components
            .iter()
            .rev()
            .map(|c| {
                bound += c.amplitude * c.omega * c.omega.max(1.0);
                let e2kh = (-2.0 * c.k * self.depth).exp();
                (e2kh, 1.0 / (1.0 - e2kh), bound)
            })
            .collect();
        profile.reverse();
        self.profile = profile;
    }

    /// A regular wave of height `height` [m] and period `period` [s], heading `direction_deg`.
    pub fn regular(height: f64, period: f64, direction_deg: f64, depth: f64, g: f64, ramp: f64, current: V3) -> Waves {
        let omega = 2.0 * std::f64::consts::PI / period;
        let c = Component {
            amplitude: height / 2.0,
            omega,
            k: wave_number(omega, depth, g),
            phase: 0.0,
        };
        Waves::from_components(vec![c], direction_deg, depth, ramp, current)
    }

    /// A JONSWAP sea: `hs` [m], `tp` [s], `gamma`, discretised into `n` components, phases and
    /// jitter from `seed`.
    #[allow(clippy::too_many_arguments)]
    pub fn jonswap(
        hs: f64,
        tp: f64,
        gamma: f64,
        n: usize,
        seed: u64,
        direction_deg: f64,
        depth: f64,
        g: f64,
        ramp: f64,
        current: V3,
    ) -> Waves {
        let omega_p = 2.0 * std::f64::consts::PI / tp;
        let (lo, hi) = (BAND_LOW * omega_p, BAND_HIGH * omega_p);
        let dw = (hi - lo) / n as f64;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut unit = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let mut comps: Vec<Component> = (0..n)
            .map(|i| {
                let omega = lo + (i as f64 + unit()) * dw;
                let phase = 2.0 * std::f64::consts::PI * unit();
                let amplitude = (2.0 * jonswap_shape(omega, omega_p, gamma) * dw).sqrt();
                Component {
                    amplitude,
                    omega,
                    k: wave_number(omega, depth, g),
                    phase,
                }
            })
            .collect();
        // m0 of the discrete spectrum, sum a^2 / 2, set to Hs^2 / 16 exactly.
        let m0: f64 = comps.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
        let scale = (hs * hs / 16.0 / m0).sqrt();
        for c in &mut comps {
            c.amplitude *= scale;
        }
        Waves::from_components(comps, direction_deg, depth, ramp, current)
    }

    /// The ramp factor at time `t` (1 after the ramp).
    pub fn ramp_factor(&self, t: f64) -> f64 {
        if self.ramp > 0.0 && t < self.ramp {
            0.5 * (1.0 - (std::f64::consts::PI * t / self.ramp).cos())
        } else {
            1.0
        }
    }

    /// Free-surface elevation [m] at horizontal position (x, y) and time t.
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        let s = x * self.direction.0 + y * self.direction.1;
        self.ramp_factor(t)
            * self
                .components
                .iter()
                .map(|c| c.amplitude * (c.k * s - c.omega * t + c.phase).cos())
                .sum::<f64>()
    }

    /// Linear-wave velocity and acceleration [m/s, m/s^2] at `x` (zero above the SWL), without
    /// the current.
    ///
    /// The depth profiles use cosh(k (z + h)) / sinh(k h) = (E + e^{-2kh} / E) / (1 - e^{-2kh})
    /// with E = e^{k z}: one exponential per component. Components come in increasing k, whose
    /// profiles decay monotonically with depth, so the sum stops where a bound on all the
    /// remaining terms falls below 1e-14 m/s (or m/s^2).
    pub fn orbital(&self, x: V3, t: f64) -> (V3, V3) {
        if x.z > 0.0 || self.components.is_empty() {
            return (V3::ZERO, V3::ZERO);
        }
        let s = x.x * self.direction.0 + x.y * self.direction.1;
        let (mut uh, mut w, mut ah, mut aw) = (0.0, 0.0, 0.0, 0.0);
        for (c, &(e2kh, c_inv, bound)) in self.components.iter().zip(&self.profile) {
            let e = (c.k * x.z).exp();
            // tail = e^{-k(z + 2h)} <= E above the seabed: profiles <= 2 E / (1 - e^{-2kh}).
            if 2.0 * e * c_inv * bound < 1e-14 {
                break;
            }
            let tail = e2kh / e;
            let (ch, sh) = ((e + tail) * c_inv, (e - tail) * c_inv);
            let th = c.k * s - c.omega * t + c.phase;
            let (sn, cs) = th.sin_cos();
            let aw1 = c.amplitude * c.omega;
            uh += aw1 * ch * cs;
            w += aw1 * sh * sn;
            ah += aw1 * c.omega * ch * sn;
            aw -= aw1 * c.omega * sh * cs;
        }
        let r = self.ramp_factor(t);
        let (dx, dy) = self.direction;
        (V3::new(uh * dx, uh * dy, w) * r, V3::new(ah * dx, ah * dy, aw) * r)
    }
}

impl WaterKinematics for Waves {
    const ACCELERATES: bool = true;

    fn at(&self, x: V3, t: f64) -> (V3, V3) {
        let (u, a) = self.orbital(x, t);
        (u + self.current, a)
    }

    fn surface(&self, x: V3, t: f64) -> f64 {
        self.elevation(x.x, x.y, t)
    }

    /// The sum of the amplitudes (the ramp only lowers it).
    fn surface_bound(&self) -> f64 {
        self.components.iter().map(|c| c.amplitude.abs()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.80665;

    #[test]
    fn dispersion_limits() {
        // Deep water: k = w^2 / g; shallow water: k = w / sqrt(g h).
        let w = 2.0 * std::f64::consts::PI / 10.0;
        assert!((wave_number(w, 5000.0, G) - w * w / G).abs() < 1e-12 * w * w / G);
        let ws = 2.0 * std::f64::consts::PI / 200.0;
        let k = wave_number(ws, 5.0, G);
        println!(
            "deep {:.1e} relative; shallow {:.2e} relative (the limit's own error (kh)^2 / 6 = {:.2e})",
            (wave_number(w, 5000.0, G) - w * w / G).abs() / (w * w / G),
            (k - ws / (G * 5.0).sqrt()).abs() / k,
            (k * 5.0).powi(2) / 6.0
        );
        // The shallow-water limit is itself off by (kh)^2 / 6 = 8.4e-5 here (measured 8.39e-5):
        // tolerance 3e-4, 3x the reference's own error.
        assert!((k - ws / (G * 5.0).sqrt()).abs() < 3e-4 * k);
        // And the relation itself at OC3 depth, T = 10 s.
        let k = wave_number(w, 320.0, G);
        assert!((G * k * (k * 320.0).tanh() - w * w).abs() < 1e-12);
    }

    #[test]
    fn regular_wave_kinematics_at_the_surface_in_deep_water() {
        // At z = 0 in deep water: |u| = a w, |a| = a w^2, velocity in phase with the crest.
        let wv = Waves::regular(6.0, 10.0, 0.0, 320.0, G, 0.0, V3::ZERO);
        let w = 2.0 * std::f64::consts::PI / 10.0;
        let (u, a) = wv.orbital(V3::new(0.0, 0.0, -1e-9), 0.0);
        let k0 = wv.components[0].k;
        let (u50_, _) = wv.orbital(V3::new(0.0, 0.0, -50.0), 0.0);
        println!(
            "surface u {:.1e}, w {:.1e}, a_z {:.1e}, elevation {:.1e}; decay at 50 m {:.1e}",
            (u.x - 3.0 * w).abs(),
            u.z.abs(),
            (a.z + 3.0 * w * w).abs(),
            (wv.elevation(0.0, 0.0, 0.0) - 3.0).abs(),
            (u50_.x / u.x - (-50.0 * k0).exp()).abs()
        );
        // At 320 m, kh = 12.9: the deep-water values are off by e^{-2kh} (measured 5.2e-11 and
        // 4.8e-11); tolerance 2e-10 (3x). u.z is 0 at the crest: measured 0, 1e-12 round-off.
        assert!((u.x - 3.0 * w).abs() < 2e-10 && u.z.abs() < 1e-12);
        assert!((a.z + 3.0 * w * w).abs() < 2e-10);
        assert!((wv.elevation(0.0, 0.0, 0.0) - 3.0).abs() < 1e-12);
        // Decays as exp(k z) with depth.
        let k = wv.components[0].k;
        let (u50, _) = wv.orbital(V3::new(0.0, 0.0, -50.0), 0.0);
        // Measured 5.3e-11 (the same e^{-2kh}); tolerance 2e-10 (3x).
        assert!((u50.x / u.x - (-50.0 * k).exp()).abs() < 2e-10);
        // Nothing above the still water level.
        assert_eq!(wv.orbital(V3::new(0.0, 0.0, 0.5), 0.0), (V3::ZERO, V3::ZERO));
    }

    #[test]
    fn jonswap_the_seed_decides_the_sea() {
        // The spectrum itself (m0 and its shape) is checked against the closed-form JONSWAP by
        // the periodogram of a 3-hour record (tests/waves.rs); summing the components' a^2 / 2
        // here only restated the normalisation the generator applies.
        let a = Waves::jonswap(6.0, 10.0, 3.3, 200, 7, 0.0, 320.0, G, 0.0, V3::ZERO);
        let b = Waves::jonswap(6.0, 10.0, 3.3, 200, 7, 0.0, 320.0, G, 0.0, V3::ZERO);
        let c = Waves::jonswap(6.0, 10.0, 3.3, 200, 8, 0.0, 320.0, G, 0.0, V3::ZERO);
        assert_eq!(a, b);
        assert_ne!(a.components[0].phase, c.components[0].phase);
    }

    #[test]
    fn ramp_starts_from_still_water() {
        let wv = Waves::regular(6.0, 10.0, 0.0, 320.0, G, 20.0, V3::ZERO);
        assert_eq!(wv.elevation(0.0, 0.0, 0.0), 0.0);
        println!(
            "after the ramp: {:.1e} m from 3 m",
            (wv.elevation(0.0, 0.0, 20.0) - 3.0).abs()
        );
        // Measured 0; 1e-12 m is round-off.
        assert!((wv.elevation(0.0, 0.0, 20.0) - 3.0).abs() < 1e-12);
    }
}
