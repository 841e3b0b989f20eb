//! The kinematics of one sea at points fixed in space, for many times (the undisplaced Morison
//! strips and line nodes).

use super::Waves;
use crate::vec3::V3;

/// The kinematics of one sea at points fixed in space, for many times: the undisplaced Morison
/// strips of docs/theory.md section 2, which linear (first-order) wave theory evaluates at rest.
///
/// At a fixed point, each component's depth profiles and the phase k s of its horizontal position
/// are constants, so they are computed once here. A time then costs one sin and cos per component
/// (e^{i (phase - omega t)}, shared by all points) and, per point, four short dot products over the
/// components, instead of an exponential and a sin and cos per point and component. The sum stops
/// at the same component as [`Waves::orbital`]'s depth cut-off, so the result differs from it by
/// rounding only (`tests` below: 1e-12 of the kinematics' scale).
#[derive(Clone, Debug, PartialEq)]
pub struct FixedPoints {
    /// The sea these constants belong to ([`FixedPoints::is_for`]).
    waves: Waves,
    /// The points [m], global.
    points: Vec<V3>,
    /// Per point: its first entry in the per-component arrays, and how many components it sums
    /// (those before the depth cut-off; 0 above the SWL).
    start: Vec<usize>,
    count: Vec<usize>,
    /// Per point: whether k s = 0 for every component (a point on the vertical through the origin,
    /// as the spar's strips are), which halves the work.
    on_axis: Vec<bool>,
    /// Per point and component: a w cosh(k (z + h)) / sinh(k h) and a w sinh(k (z + h)) / sinh(k h)
    /// [m/s], and cos, sin of k s.
    ch: Vec<f64>,
    sh: Vec<f64>,
    cos_ks: Vec<f64>,
    sin_ks: Vec<f64>,
    /// FNV-1a of the components' omegas and phases: the time phasors' identity.
    phasor_key: u64,
}

thread_local! {
    /// Which (sea, time) [`PHASORS`] holds, so that the strips and the line nodes of one
    /// realization at one time share them (the values are bit for bit what a new computation
    /// gives, so sharing changes nothing).
    static PHASOR_KEY: std::cell::Cell<(u64, u64)> = const { std::cell::Cell::new((0, u64::MAX)) };
    /// Per-component time phasors of [`FixedPoints::eval`]: cos, sin, omega cos, omega sin, each
    /// `components` long. Reused so that a step allocates nothing.
    static PHASORS: std::cell::RefCell<Vec<f64>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl FixedPoints {
    /// The constants of `waves` at `points`.
    pub fn new(waves: &Waves, points: &[V3]) -> FixedPoints {
        let mut fp = FixedPoints {
            waves: waves.clone(),
            points: points.to_vec(),
            start: vec![],
            count: vec![],
            on_axis: vec![],
            ch: vec![],
            sh: vec![],
            cos_ks: vec![],
            sin_ks: vec![],
            phasor_key: {
                let mut h: u64 = 0xcbf2_9ce4_8422_2325;
                for c in &waves.components {
                    for v in [c.omega, c.phase] {
                        h ^= v.to_bits();
                        h = h.wrapping_mul(0x0000_0100_0000_01b3);
                    }
                }
                h
            },
        };
        for x in points {
            fp.start.push(fp.ch.len());
            let s = x.x * waves.direction.0 + x.y * waves.direction.1;
            let mut n = 0;
            if x.z <= 0.0 {
                // The same profiles, with the same operations and cut-off, as `Waves::orbital`.
                for (c, &(e2kh, c_inv, bound)) in waves.components.iter().zip(&waves.profile) {
                    let e = (c.k * x.z).exp();
                    if 2.0 * e * c_inv * bound < 1e-14 {
                        break;
                    }
                    let tail = e2kh / e;
                    let aw1 = c.amplitude * c.omega;
                    fp.ch.push(aw1 * ((e + tail) * c_inv));
                    fp.sh.push(aw1 * ((e - tail) * c_inv));
                    let (sn, cs) = (c.k * s).sin_cos();
                    fp.cos_ks.push(cs);
                    fp.sin_ks.push(sn);
                    n += 1;
                }
            }
            fp.count.push(n);
            fp.on_axis.push(s == 0.0);
        }
        fp
    }

    /// Whether these constants belong to `waves`.
    pub fn is_for(&self, waves: &Waves) -> bool {
        self.waves == *waves
    }

    /// The points, in the order [`FixedPoints::eval`] reports them.
    pub fn points(&self) -> &[V3] {
        &self.points
    }

    /// Velocity (current included) and acceleration [m/s, m/s^2] at every point at time `t`, as
    /// [`WaterKinematics::at`] gives them: `f(point index, u, du)`, in the order of the points.
    pub fn eval(&self, t: f64, mut f: impl FnMut(usize, V3, V3)) {
        let comps = &self.waves.components;
        let n = comps.len();
        let r = self.waves.ramp_factor(t);
        let (dx, dy) = self.waves.direction;
        let current = self.waves.current;
        PHASORS.with(|cell| {
            let mut buf = cell.borrow_mut();
            let key = (self.phasor_key, t.to_bits());
            let fresh = buf.len() == 4 * n && PHASOR_KEY.get() == key;
            buf.resize(4 * n, 0.0);
            let (cos_t, rest) = buf.split_at_mut(n);
            let (sin_t, rest) = rest.split_at_mut(n);
            let (wcos_t, wsin_t) = rest.split_at_mut(n);
            PHASOR_KEY.set(key);
            for (j, c) in comps.iter().enumerate().filter(|_| !fresh) {
                // Bit for bit the argument `Waves::orbital` forms where k s = 0.
                let (sn, cs) = (c.phase - c.omega * t).sin_cos();
                cos_t[j] = cs;
                sin_t[j] = sn;
                wcos_t[j] = c.omega * cs;
                wsin_t[j] = c.omega * sn;
            }
            for (i, x) in self.points.iter().enumerate() {
                if x.z > 0.0 {
                    f(i, current, V3::ZERO);
                    continue;
                }
                let (a, m) = (self.start[i], self.count[i]);
                let (ch, sh) = (&self.ch[a..a + m], &self.sh[a..a + m]);
                let [uh, w, ah, aw] = if self.on_axis[i] {
                    sums_on_axis(ch, sh, &cos_t[..m], &sin_t[..m], &wcos_t[..m], &wsin_t[..m])
                } else {
                    let (ck, sk) = (&self.cos_ks[a..a + m], &self.sin_ks[a..a + m]);
                    sums_off_axis(ch, sh, ck, sk, &cos_t[..m], &sin_t[..m], &wcos_t[..m], &wsin_t[..m])
                };
                f(
                    i,
                    V3::new(uh * dx, uh * dy, w) * r + current,
                    V3::new(ah * dx, ah * dy, aw) * r,
                );
            }
        });
    }
}

/// Lanes of the component sums: independent partial sums that the compiler can keep in SIMD
/// registers (a single running sum would fix the order of the additions and forbid it).
const LANES: usize = 4;

/// The four sums over components j of `term(j)`, in `LANES` interleaved partial sums.
#[inline(always)]
fn lane_sums(n: usize, term: impl Fn(usize) -> [f64; 4]) -> [f64; 4] {
    let add = |acc: &mut [f64; 4], t: [f64; 4]| acc.iter_mut().zip(t).for_each(|(a, t)| *a += t);
    let mut lanes = [[0.0f64; 4]; LANES];
    let m = n / LANES * LANES;
    for b in (0..m).step_by(LANES) {
        for (l, acc) in lanes.iter_mut().enumerate() {
            add(acc, term(b + l));
        }
    }
    let mut out = [0.0f64; 4];
    for acc in lanes {
        add(&mut out, acc);
    }
    for j in m..n {
        add(&mut out, term(j));
    }
    out
}

/// u_h = sum ch cos(th), w = sum sh sin(th), a_h = sum omega ch sin(th), a_w = -sum omega sh cos(th)
/// with th = phase - omega t (k s = 0).
fn sums_on_axis(ch: &[f64], sh: &[f64], c: &[f64], s: &[f64], wc: &[f64], ws: &[f64]) -> [f64; 4] {
    let n = ch.len();
    let (sh, c, s, wc, ws) = (&sh[..n], &c[..n], &s[..n], &wc[..n], &ws[..n]);
    lane_sums(n, |j| [ch[j] * c[j], sh[j] * s[j], ch[j] * ws[j], -(sh[j] * wc[j])])
}

/// The same sums with th = k s + phase - omega t: cos(th) = cos(ks) cos(t) - sin(ks) sin(t),
/// sin(th) = sin(ks) cos(t) + cos(ks) sin(t).
#[allow(clippy::too_many_arguments)]
fn sums_off_axis(
    ch: &[f64],
    sh: &[f64],
    ck: &[f64],
    sk: &[f64],
    c: &[f64],
    s: &[f64],
    wc: &[f64],
    ws: &[f64],
) -> [f64; 4] {
    let n = ch.len();
    let (sh, ck, sk, c, s, wc, ws) = (&sh[..n], &ck[..n], &sk[..n], &c[..n], &s[..n], &wc[..n], &ws[..n]);
    lane_sums(n, |j| {
        let (cth, sth) = (ck[j] * c[j] - sk[j] * s[j], sk[j] * c[j] + ck[j] * s[j]);
        let (wcth, wsth) = (ck[j] * wc[j] - sk[j] * ws[j], sk[j] * wc[j] + ck[j] * ws[j]);
        [ch[j] * cth, sh[j] * sth, ch[j] * wsth, -(sh[j] * wcth)]
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::WaterKinematics;
    use rand_chacha::rand_core::{RngCore, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    const G: f64 = 9.80665;

    /// `FixedPoints` against the exact sum of `Waves::at`, at random points and times, to 1e-12
    /// of the point's kinematic scale: the sum of the components' amplitudes there, plus the
    /// current for the velocity (relative to the value itself would mean nothing where it crosses
    /// zero).
    fn fixed_points_match_the_exact_sum(waves: &Waves, seed: u64) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut unit = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let depth = waves.depth;
        let mut points = vec![V3::new(0.0, 0.0, 0.0), V3::new(0.0, 0.0, 1.0), V3::new(3.0, -2.0, 0.5)];
        for i in 0..60 {
            // Half on the vertical through the origin (the spar's strips), half anywhere; from the
            // surface to the seabed, denser near the surface.
            let z = -depth * unit().powi(3);
            let (x, y) = if i % 2 == 0 {
                (0.0, 0.0)
            } else {
                (200.0 * unit() - 100.0, 200.0 * unit() - 100.0)
            };
            points.push(V3::new(x, y, z));
        }
        let fp = FixedPoints::new(waves, &points);
        assert!(fp.is_for(waves));
        let scale = |x: V3| {
            let (mut u, mut a) = (0.0, 0.0);
            for c in &waves.components {
                let kz = c.k * (x.z.min(0.0) + depth);
                let p = (kz.cosh() + kz.sinh()) / (c.k * depth).sinh();
                u += c.amplitude * c.omega * p;
                a += c.amplitude * c.omega * c.omega * p;
            }
            (u + waves.current.norm(), a)
        };
        let mut worst = 0.0f64;
        let ramp = waves.ramp;
        for _ in 0..40 {
            let t = if unit() < 0.3 { ramp * unit() } else { 4000.0 * unit() };
            let mut seen = 0;
            fp.eval(t, |i, u, du| {
                let (ue, due) = waves.at(points[i], t);
                let (su, sa) = scale(points[i]);
                let eu = (u - ue).norm() / su.max(1e-300);
                let ea = (du - due).norm() / sa.max(1e-300);
                worst = worst.max(eu).max(ea);
                // Round-off of two orders of summation over up to 200 components: measured at
                // most 1.2e-13; 1e-12 stays (it depends on the machine's sin, cos and exp).
                assert!(
                    eu < 1e-12 && ea < 1e-12,
                    "point {i} {:?}, t {t}: {eu:e}, {ea:e}",
                    points[i]
                );
                seen += 1;
            });
            assert_eq!(seen, points.len());
        }
        println!("fixed points against the exact sum: worst {worst:.2e} of the scale");
    }

    #[test]
    fn fixed_points_regular_wave() {
        let current = V3::new(0.3, -0.1, 0.0);
        fixed_points_match_the_exact_sum(&Waves::regular(6.0, 10.0, 0.0, 320.0, G, 20.0, current), 1);
        fixed_points_match_the_exact_sum(&Waves::regular(4.0, 12.0, 35.0, 30.0, G, 15.0, V3::ZERO), 2);
    }

    #[test]
    fn fixed_points_jonswap() {
        let deep = Waves::jonswap(6.0, 10.0, 3.3, 200, 7, 0.0, 320.0, G, 20.0, V3::ZERO);
        fixed_points_match_the_exact_sum(&deep, 3);
        let shallow = Waves::jonswap(3.0, 8.0, 3.3, 150, 9, -60.0, 25.0, G, 30.0, V3::new(0.5, 0.0, 0.0));
        fixed_points_match_the_exact_sum(&shallow, 4);
        // Another sea is not this one.
        let other = Waves::jonswap(6.0, 10.0, 3.3, 200, 8, 0.0, 320.0, G, 20.0, V3::ZERO);
        assert!(!FixedPoints::new(&deep, &[V3::ZERO]).is_for(&other));
    }
}
