//! Explicit central-difference update of a node (docs/theory.md section 1, Eqs. 69-71). CPU twin of
//! `shaders/update.wgsl`.
//!
//! Eq. 71, `x+ = M1^-1 (2 h^2 F + M2 x - M3 x-)`, is evaluated in an algebraically identical
//! increment form. With `d- = x - x-`, `M2 - M1 = M3` gives `x+ = x + M1^-1 (2 h^2 F + M3 d-)`, and
//! `M3 = M1 - 2 xi h M I` turns that into
//!
//! ```text
//! x+ = x + d- + M1^-1 (2 h^2 F - 2 xi h M d-)
//! ```
//!
//! which needs one 3x3 solve and no product with the added mass, and keeps the millimetre
//! increments of a node hundreds of metres from the origin free of cancellation (the form the f32
//! GPU path needs too).

use crate::vec3::{Sym3, V3};

/// Advances a node: `x`, `x_prev` positions at steps n and n-1 [m], `force` F^n [N], `mass` M_j [kg],
/// `added` the node's 3x3 added mass Ma_j [kg], `xi` mass-proportional damping [1/s] acting on M_j
/// only, `h` the step [s]. Returns x^{n+1}.
#[inline(always)]
pub fn central_difference(x: V3, x_prev: V3, force: V3, mass: f64, added: Sym3, xi: f64, h: f64) -> V3 {
    x + central_difference_increment(x - x_prev, force, mass, added, xi, h)
}

/// The increment `x^{n+1} - x^n` from `d_prev = x^n - x^{n-1}` (the form the GPU kernels store).
#[inline(always)]
pub fn central_difference_increment(d_prev: V3, force: V3, mass: f64, added: Sym3, xi: f64, h: f64) -> V3 {
    let m_diag1 = (2.0 + xi * h) * mass;
    let m1 = Sym3 {
        xx: m_diag1 + 2.0 * added.xx,
        yy: m_diag1 + 2.0 * added.yy,
        zz: m_diag1 + 2.0 * added.zz,
        xy: 2.0 * added.xy,
        xz: 2.0 * added.xz,
        yz: 2.0 * added.yz,
    };
    let rhs = force * (2.0 * h * h) - d_prev * (2.0 * xi * h * mass);
    d_prev + m1.solve(rhs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_eq71_literally() {
        // The increment form against Eq. 71 written out with M1, M2, M3.
        let (mass, xi, h) = (2337.0, 0.3, 3.3e-3);
        let added = Sym3::scaled_identity(120.0).add_outer(-80.0, V3::new(0.6, 0.0, 0.8));
        let x = V3::new(853.1, -12.0, -300.2);
        let xp = V3::new(853.1004, -12.0001, -300.2003);
        let f = V3::new(1.0e4, -3.0e3, 5.0e2);
        let ours = central_difference(x, xp, f, mass, added, xi, h);
        let scale = |m: Sym3, s: f64| Sym3 {
            xx: m.xx * s,
            yy: m.yy * s,
            zz: m.zz * s,
            xy: m.xy * s,
            xz: m.xz * s,
            yz: m.yz * s,
        };
        let plus_diag = |m: Sym3, d: f64| Sym3 {
            xx: m.xx + d,
            yy: m.yy + d,
            zz: m.zz + d,
            ..m
        };
        let m1 = plus_diag(scale(added, 2.0), (2.0 + xi * h) * mass);
        let m2 = plus_diag(scale(added, 4.0), 4.0 * mass);
        let m3 = plus_diag(scale(added, 2.0), (2.0 - xi * h) * mass);
        let literal = m1.solve(f * (2.0 * h * h) + m2.mul_vec(x) - m3.mul_vec(xp));
        println!("increment form against Eq. 71: {:.2e} m", (ours - literal).norm());
        // Two roundings of the same arithmetic: measured 5.7e-14 m on positions of 850 m (one ulp
        // is 1.1e-13 m); tolerance 1e-12 m, about 10 ulps (3x would be under one ulp).
        assert!((ours - literal).norm() < 1e-12, "{ours:?} vs {literal:?}");
    }

    #[test]
    fn constant_force_gives_exact_uniform_acceleration() {
        // Central difference integrates x'' = F / (M + Ma) exactly for constant force.
        let (mass, h) = (10.0, 0.01);
        let added = Sym3::scaled_identity(5.0);
        let f = V3::new(0.0, 0.0, -150.0); // a = -10 m/s^2
        let (mut xp, mut x) = (V3::ZERO, V3::ZERO);
        // Start from rest at t = 0 with x(-h) = x(0) + a h^2 / 2 (velocity zero at t = 0 centred) ...
        xp.z = -10.0 * h * h / 2.0;
        for _ in 0..100 {
            let xn = central_difference(x, xp, f, mass, added, 0.0, h);
            xp = x;
            x = xn;
        }
        // ... then x(t) = a t^2 / 2 exactly (to round-off) at t = 1 s.
        println!(
            "uniform acceleration after 100 steps: {:.2e} m from -5 m",
            (x.z + 5.0).abs()
        );
        // Measured 1.4e-13 m after 100 steps; tolerance 1e-12 m (round-off, about 10 ulps).
        assert!((x.z - (-5.0)).abs() < 1e-12, "{}", x.z);
    }

    #[test]
    fn mass_proportional_damping_decays_at_xi_over_two() {
        // Free oscillator x'' + xi x' + w^2 x = 0 has amplitude exp(-xi t / 2) (Eq. 57 damping).
        let (mass, xi, h, w) = (1.0, 0.2, 1e-3, 2.0 * std::f64::consts::PI);
        let mut xp = V3::new(1.0, 0.0, 0.0);
        let mut x = V3::new((w * h).cos(), 0.0, 0.0);
        let steps = 10_000; // 10 s, 10 periods
        let mut peak_last = 0.0f64;
        for n in 0..steps {
            let f = x * (-w * w * mass);
            let xn = central_difference(x, xp, f, mass, Sym3::default(), xi, h);
            xp = x;
            x = xn;
            // Last crest, t in (9.4, 10] s: the crest at t = 10 s.
            if n > steps - 600 {
                peak_last = peak_last.max(x.x);
            }
        }
        let expected = (-xi * 10.0 / 2.0f64).exp();
        println!(
            "last crest {peak_last:.8} vs exp(-xi t / 2) {expected:.8} ({:.2e} relative)",
            (peak_last - expected).abs() / expected
        );
        // The envelope is the reference; the crest sits slightly off it (the damped frequency's
        // phase and the sampled crest): measured 1.26e-4; tolerance 4e-4 (3x).
        assert!(
            (peak_last - expected).abs() < 4e-4 * expected,
            "{peak_last} vs {expected}"
        );
    }
}
