//! First-order wave excitation of a body at rest in a sea of Airy components, from WAMIT's
//! excitation table ([`Excitation`]).
//!
//! Convention (WAMIT User Manual v7.4, section 3, eqs. 3.1-3.2): an incident wave whose elevation
//! at the body origin is Re{A e^{iωt}} loads the body with Re{X A e^{iωt}}. A component of
//! [`Waves`] has elevation a cos(k s - ωt + φ), s = x cos θ + y sin θ, so at the body origin
//! (s = s0) its complex amplitude is A = a e^{-i(k s0 + φ)} and the load is
//! Re{Σ_i X_i a_i e^{i(ω_i t - k_i s0 - φ_i)}}. Check of the sign: for waves along +x at long
//! period the surge excitation leads the elevation by +90 deg (in the IEA 15 MW semi's `.3`,
//! +89.8 deg at 125.7 s): the Froude-Krylov load follows the water's acceleration, a quarter
//! period ahead of the crest.
//!
//! Frames: WAMIT's loads are in body axes, for the heading β of the wave relative to the body.
//! The body rests at `origin` with yaw ψ0, so β = θ - ψ0 (wrapped into the table's headings;
//! beyond them is an error), and the load is rotated by ψ0 into the global frame (surge, sway,
//! roll, pitch rotate; heave and yaw do not), as HydroDyn does (`WAMIT.f90`, `PtfmRefztRot`).
//!
//! Interpolation: per component, X is linear in frequency on its real and imaginary parts
//! (complex interpolation) and linear in heading. Below the table's lowest frequency X is held
//! at the lowest one, above its highest X is zero: HydroDyn's choice, which sets the
//! zero-frequency excitation to the lowest computed one and the infinite-frequency one to zero.
//!
//! Not modelled: the body's displacement (the load is that on the body at rest, so yaw and
//! offset do not move the phases) and wave spreading (one direction, as [`Waves`]).
//!
//! Two evaluations: [`ExcitationSea::load`] sums the components exactly (one sin/cos each), and
//! [`ExcitationSea::load_at`] uses [`Phasors`], e^{i(ω_i t - α_i)} advanced by a fixed step with
//! one complex multiply per component; [`super::drift::DriftSea`] reads the same phasors.

use super::Excitation;
use crate::waves::Waves;
use nalgebra::Complex;
use std::ops::{Add, Mul, Sub};

/// Arrays over components are padded to a multiple of this (zero coefficients), so the sums run
/// in fixed-width lanes that the compiler vectorises.
pub(crate) const LANES: usize = 4;

/// Steps between exact re-evaluations of the phasors: the complex products lose about 1e-16
/// rad per step, so after this many the phase is re-set from the step count.
const RESEED: u64 = 1024;

/// Tolerance when matching a heading to the table's range [deg].
const HEADING_TOL: f64 = 1e-6;

/// The phases of a sea's components at one body origin: ω_i and α_i = k_i s0 + φ_i, padded to
/// a multiple of [`LANES`] with ω = α = 0, with the sea's ramp.
#[derive(Clone, Debug)]
pub(crate) struct SeaPhases {
    pub(crate) omega: Vec<f64>,
    pub(crate) alpha: Vec<f64>,
    /// Amplitudes a_i [m] (0 for the padding).
    pub(crate) amplitude: Vec<f64>,
    /// Ramp time [s], as [`Waves::ramp`].
    ramp: f64,
    /// What a [`Phasors`] must match: the count, s0 = origin . direction [m] and the sum of
    /// the frequencies, as bits.
    key: (usize, u64, u64),
    /// Propagation direction θ [deg].
    pub(crate) direction_deg: f64,
}

impl SeaPhases {
    pub(crate) fn new(waves: &Waves, origin: [f64; 2]) -> SeaPhases {
        let (c, s) = waves.direction;
        let s0 = origin[0] * c + origin[1] * s;
        let n = waves.components.len().div_ceil(LANES) * LANES;
        let pad = |mut v: Vec<f64>| {
            v.resize(n, 0.0);
            v
        };
        let comps = &waves.components;
        SeaPhases {
            omega: pad(comps.iter().map(|w| w.omega).collect()),
            alpha: pad(comps.iter().map(|w| w.k * s0 + w.phase).collect()),
            amplitude: pad(comps.iter().map(|w| w.amplitude).collect()),
            ramp: waves.ramp,
            key: (n, s0.to_bits(), comps.iter().map(|w| w.omega).sum::<f64>().to_bits()),
            direction_deg: s.atan2(c).to_degrees(),
        }
    }

    /// The ramp factor of the sea at `t`, the same as [`Waves::ramp_factor`].
    pub(crate) fn ramp(&self, t: f64) -> f64 {
        if self.ramp > 0.0 && t < self.ramp {
            0.5 * (1.0 - (std::f64::consts::PI * t / self.ramp).cos())
        } else {
            1.0
        }
    }

    /// Real and imaginary parts of e^{i(ω_i t - α_i)}.
    pub(crate) fn exact(&self, i: usize, t: f64) -> (f64, f64) {
        let (s, c) = (self.omega[i] * t - self.alpha[i]).sin_cos();
        (c, s)
    }

    pub(crate) fn phasors(&self, t0: f64, h: f64) -> Phasors {
        let n = self.omega.len();
        let mut p = Phasors {
            re: vec![0.0; n],
            im: vec![0.0; n],
            step_re: self.omega.iter().map(|w| (w * h).cos()).collect(),
            step_im: self.omega.iter().map(|w| (w * h).sin()).collect(),
            phases: self.clone(),
            t0,
            h,
            steps: 0,
        };
        p.reseed();
        p
    }

    /// Panics unless `p` was made for these phases (the same sea at the same origin).
    pub(crate) fn check(&self, p: &Phasors) {
        assert!(p.phases.key == self.key, "phasors of another sea or body origin");
    }
}

/// The unit phasors u_i = e^{i(ω_i t - α_i)} of a sea at one body origin, advanced by a fixed
/// step `h`: one complex multiply per component and step, re-set exactly every 1024
/// steps so that round-off does not grow. One `Phasors` serves the excitation and the drift of
/// the same sea and body origin.
#[derive(Clone, Debug)]
pub struct Phasors {
    pub(crate) re: Vec<f64>,
    pub(crate) im: Vec<f64>,
    step_re: Vec<f64>,
    step_im: Vec<f64>,
    phases: SeaPhases,
    t0: f64,
    h: f64,
    steps: u64,
}

impl Phasors {
    /// The time the phasors are at [s].
    pub fn time(&self) -> f64 {
        self.t0 + self.steps as f64 * self.h
    }

    /// Move on by one step h.
    pub fn advance(&mut self) {
        self.steps += 1;
        if self.steps % RESEED == 0 {
            self.reseed();
            return;
        }
        let it = self.re.iter_mut().zip(self.im.iter_mut());
        for ((r, m), (sr, si)) in it.zip(self.step_re.iter().zip(&self.step_im)) {
            (*r, *m) = (*r * sr - *m * si, *r * si + *m * sr);
        }
    }

    fn reseed(&mut self) {
        let t = self.time();
        for i in 0..self.re.len() {
            (self.re[i], self.im[i]) = self.phases.exact(i, t);
        }
    }
}

/// Interpolation of `x` on the increasing `grid`, clamped to its ends: (lo, hi, w) with the
/// value (1 - w) v[lo] + w v[hi].
pub(crate) fn bracket(grid: &[f64], x: f64) -> (usize, usize, f64) {
    let n = grid.len();
    if n < 2 || x <= grid[0] {
        return (0, 0, 0.0);
    }
    if x >= grid[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let hi = grid.partition_point(|&g| g <= x).min(n - 1);
    let lo = hi - 1;
    (lo, hi, (x - grid[lo]) / (grid[hi] - grid[lo]))
}

/// The heading bracket of `beta` [deg] in the table's `headings`, trying β + 360 n; an error
/// when no such angle lies within the table's range.
pub(crate) fn heading_bracket(headings: &[f64], beta: f64) -> Result<(usize, usize, f64), String> {
    let (h0, h1) = (headings[0], headings[headings.len() - 1]);
    let b = h0 + (beta - h0).rem_euclid(360.0);
    let b = if b > h1 + HEADING_TOL && b - 360.0 >= h0 - HEADING_TOL {
        b - 360.0
    } else {
        b
    };
    if b > h1 + HEADING_TOL {
        return Err(format!(
            "the waves reach the body at heading {beta:.3} deg (their direction less the body's yaw), \
             outside the table's headings {h0} to {h1} deg"
        ));
    }
    Ok(bracket(headings, b.clamp(h0, h1)))
}

/// The heading bracket of the sea relative to a body yawed `yaw_deg`; any for still water.
pub(crate) fn sea_heading(headings: &[f64], p: &SeaPhases, yaw_deg: f64) -> Result<(usize, usize, f64), String> {
    if p.amplitude.iter().all(|&a| a == 0.0) {
        return Ok((0, 0, 0.0));
    }
    heading_bracket(headings, p.direction_deg - yaw_deg)
}

/// `f` (body axes, yawed by ψ with (cos ψ, sin ψ) = `cs`) in the global frame.
pub(crate) fn yaw_to_global<T>(f: [T; 6], (c, s): (f64, f64)) -> [T; 6]
where
    T: Copy + Mul<f64, Output = T> + Add<Output = T> + Sub<Output = T>,
{
    [
        f[0] * c - f[1] * s,
        f[0] * s + f[1] * c,
        f[2],
        f[3] * c - f[4] * s,
        f[3] * s + f[4] * c,
        f[5],
    ]
}

/// First-order excitation of one body at rest by one sea: per component and DOF the complex
/// coefficient G_i = R(ψ0) X(ω_i, β) a_i, so that the load is Re{Σ_i G_i u_i(t)} times the ramp.
#[derive(Clone, Debug)]
pub struct ExcitationSea {
    phases: SeaPhases,
    /// Re G and Im G per global DOF, over the (padded) components [N, N m].
    g_re: [Vec<f64>; 6],
    g_im: [Vec<f64>; 6],
}

impl ExcitationSea {
    /// The excitation of a body with origin at rest `origin` (global x, y [m]) and yaw at rest
    /// `heading_offset_deg` [deg] by `waves`. Errors when the waves' heading relative to the body
    /// lies outside the table's headings.
    pub fn new(
        x: &Excitation,
        waves: &Waves,
        origin: [f64; 2],
        heading_offset_deg: f64,
    ) -> Result<ExcitationSea, String> {
        if x.omega.is_empty() || x.headings.is_empty() || x.x.len() != x.omega.len() * x.headings.len() {
            return Err("the excitation table is empty or incomplete".into());
        }
        let phases = SeaPhases::new(waves, origin);
        let (hl, hh, wh) = sea_heading(&x.headings, &phases, heading_offset_deg)?;
        let yaw = heading_offset_deg.to_radians();
        let cs = (yaw.cos(), yaw.sin());
        let nh = x.headings.len();
        let w_top = x.omega[x.omega.len() - 1];
        let (mut g_re, mut g_im) = (
            std::array::from_fn(|_| vec![0.0; phases.omega.len()]),
            std::array::from_fn(|_| vec![0.0; phases.omega.len()]),
        );
        for (i, (&w, &a)) in phases.omega.iter().zip(&phases.amplitude).enumerate() {
            if w > w_top || a == 0.0 {
                continue;
            }
            let (fl, fh, wf) = bracket(&x.omega, w);
            let at = |f: usize, d: usize| x.x[f * nh + hl][d] * (1.0 - wh) + x.x[f * nh + hh][d] * wh;
            let xb: [Complex<f64>; 6] = std::array::from_fn(|d| at(fl, d) * (1.0 - wf) + at(fh, d) * wf);
            let g: [Complex<f64>; 6] = yaw_to_global(xb, cs);
            for d in 0..6 {
                (g_re[d][i], g_im[d][i]) = (g[d].re * a, g[d].im * a);
            }
        }
        Ok(ExcitationSea { phases, g_re, g_im })
    }

    /// The load at `t` [s] [N, N m], global frame, surge..yaw: the exact sum, one sin/cos per
    /// component.
    pub fn load(&self, t: f64) -> [f64; 6] {
        let mut f = [0.0; 6];
        for i in 0..self.phases.omega.len() {
            let (c, s) = self.phases.exact(i, t);
            for (d, fd) in f.iter_mut().enumerate() {
                *fd += self.g_re[d][i] * c - self.g_im[d][i] * s;
            }
        }
        let r = self.phases.ramp(t);
        f.map(|v| v * r)
    }

    /// Phasors of this sea at this body origin from `t0` [s] by steps `h` [s].
    pub fn phasors(&self, t0: f64, h: f64) -> Phasors {
        self.phases.phasors(t0, h)
    }

    /// The load at the phasors' time [N, N m]: [`ExcitationSea::load`] within round-off.
    pub fn load_at(&self, p: &Phasors) -> [f64; 6] {
        self.phases.check(p);
        let r = self.phases.ramp(p.time());
        std::array::from_fn(|d| r * dot_re(&self.g_re[d], &self.g_im[d], &p.re, &p.im))
    }
}

/// Σ_i (a_i x_i - b_i y_i) = Re Σ (a + i b)(x + i y), in [`LANES`] partial sums.
fn dot_re(a: &[f64], b: &[f64], x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; LANES];
    let chunks = a.chunks_exact(LANES).zip(b.chunks_exact(LANES));
    for ((a, b), (x, y)) in chunks.zip(x.chunks_exact(LANES).zip(y.chunks_exact(LANES))) {
        for l in 0..LANES {
            acc[l] += a[l] * x[l] - b[l] * y[l];
        }
    }
    acc.iter().sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vec3::V3;

    #[test]
    fn headings_wrap_and_out_of_range_is_refused() {
        let full: Vec<f64> = (-18..=18).map(|i| 10.0 * i as f64).collect();
        // 190 deg is -170 deg, -185 deg is 175 deg: midway between 170 and 180.
        let (lo, _, w) = heading_bracket(&full, 190.0).unwrap();
        assert_eq!((full[lo], w), (-170.0, 0.0));
        let (lo, hi, w) = heading_bracket(&full, -185.0).unwrap();
        assert_eq!((full[lo], full[hi]), (170.0, 180.0));
        assert!((w - 0.5).abs() < 1e-12);
        // A table over 0..90 deg: 100 deg and -10 deg lie outside, 360 deg is 0.
        let quarter = [0.0, 45.0, 90.0];
        assert!(heading_bracket(&quarter, 100.0).is_err() && heading_bracket(&quarter, -10.0).is_err());
        assert_eq!(heading_bracket(&quarter, 360.0).unwrap(), (0, 0, 0.0));
        // One heading: that heading only (within round-off).
        assert!(heading_bracket(&[0.0], 1e-9).is_ok() && heading_bracket(&[0.0], 0.1).is_err());
    }

    #[test]
    fn still_water_loads_nothing_whatever_the_table() {
        let x = Excitation {
            omega: vec![1.0],
            headings: vec![90.0],
            x: vec![[Complex::new(1.0, 0.0); 6]],
        };
        let still = Waves::still(200.0, V3::ZERO);
        let sea = ExcitationSea::new(&x, &still, [0.0; 2], 0.0).unwrap();
        assert_eq!(
            (sea.load(3.0), sea.load_at(&sea.phasors(0.0, 0.1))),
            ([0.0; 6], [0.0; 6])
        );
    }

    #[test]
    fn the_ramp_is_the_seas() {
        let w = Waves::regular(2.0, 10.0, 0.0, 200.0, 9.80665, 30.0, V3::ZERO);
        let p = SeaPhases::new(&w, [0.0; 2]);
        for t in [0.0, 7.0, 15.0, 29.9, 30.0, 100.0] {
            assert_eq!(p.ramp(t), w.ramp_factor(t));
        }
    }

    #[test]
    #[should_panic(expected = "phasors of another sea")]
    fn phasors_of_another_origin_are_refused() {
        let x = Excitation {
            omega: vec![0.5, 1.0],
            headings: vec![0.0],
            x: vec![[Complex::new(1.0, 0.0); 6]; 2],
        };
        let w = Waves::regular(2.0, 10.0, 0.0, 200.0, 9.80665, 0.0, V3::ZERO);
        let a = ExcitationSea::new(&x, &w, [0.0; 2], 0.0).unwrap();
        let b = ExcitationSea::new(&x, &w, [5.0, 0.0], 0.0).unwrap();
        a.load_at(&b.phasors(0.0, 0.1));
    }
}
