//! The linear frequency-domain response of a body with potential flow, moored: at each WAMIT
//! frequency ω and heading β, the displacement RAOs ξ of
//!
//!   [-ω² (M + A(ω) + A_o) + iω (B(ω) + B_lin) + K] ξ = X(ω, β),
//!
//! M the rigid-body mass, A(ω), B(ω) and X the WAMIT radiation and excitation about the reference
//! point, A_o the added mass the body carries besides A_inf (its strips or members), B_lin the
//! linear damping, K the restoring with the mooring linearised at the mean position. The
//! quadratic damping, the Morison drag and the rotor are not linear and are left out: the RAOs
//! are those of the body without drag (docs/rao.md says what that means near resonance).

use super::linear::natural_periods;
use super::potential::Coefficients;
use crate::hydro::{Excitation, Radiation};
use nalgebra::{Complex, Matrix6};

/// A linearised body: what its frequency-domain response needs.
pub struct LinearBody<'a> {
    /// Rigid-body mass about the reference point [kg, kg m, kg m^2].
    pub mass: Matrix6<f64>,
    /// Added mass besides the potential flow's (strips, members) [kg, kg m, kg m^2].
    pub other_added_mass: Matrix6<f64>,
    /// Linear damping [N s/m, N m s/rad].
    pub damping: Matrix6<f64>,
    /// Restoring with the mooring [N/m, N, N m/rad].
    pub stiffness: Matrix6<f64>,
    pub potential: &'a Coefficients,
}

impl LinearBody<'_> {
    /// The RAOs at the radiation table's frequency `k` for every heading of the excitation table,
    /// `None` where the excitation table lacks that frequency: per heading the six DOFs
    /// (translations [m/m], rotations [rad/m]).
    pub fn raos_at(&self, k: usize) -> Option<Vec<[Complex<f64>; 6]>> {
        let r = &self.potential.radiation;
        let x = &self.potential.excitation;
        let w = r.omega[k];
        let fx = x.omega.iter().position(|&wx| (wx - w).abs() <= 1e-9 * w)?;
        let m = self.mass + self.other_added_mass + r.added_mass[k];
        let b = r.damping[k] + self.damping;
        let lhs = Matrix6::from_fn(|i, j| Complex::new(self.stiffness[(i, j)] - w * w * m[(i, j)], w * b[(i, j)]));
        let lu = lhs.lu();
        let nh = x.headings.len();
        (0..nh)
            .map(|h| {
                let f = nalgebra::Vector6::from_fn(|d, _| x.x[fx * nh + h][d]);
                lu.solve(&f).map(|xi| std::array::from_fn(|d| xi[d]))
            })
            .collect()
    }

    /// The RAO table over every frequency both WAMIT tables share and every heading.
    pub fn rao_table(&self) -> Excitation {
        let r = &self.potential.radiation;
        let (mut omega, mut x) = (vec![], vec![]);
        for k in 0..r.omega.len() {
            if let Some(rows) = self.raos_at(k) {
                omega.push(r.omega[k]);
                x.extend(rows);
            }
        }
        Excitation {
            omega,
            headings: self.potential.excitation.headings.clone(),
            x,
        }
    }

    /// The undamped natural periods of the coupled modes, longest first [s], each with the added
    /// mass at its own frequency: A(ω_n) iterated until ω_n moves by less than 1e-10 rad/s.
    pub fn natural_periods(&self) -> Vec<f64> {
        let r = &self.potential.radiation;
        let base = self.mass + self.other_added_mass;
        let mut out = natural_periods(&(base + r.a_inf), &self.stiffness).coupled;
        for (n, t) in out.iter_mut().enumerate() {
            for _ in 0..100 {
                if !t.is_finite() {
                    break;
                }
                let w = 2.0 * std::f64::consts::PI / *t;
                let next = natural_periods(&(base + added_mass_at(r, w)), &self.stiffness).coupled[n];
                let done = (2.0 * std::f64::consts::PI / next - w).abs() < 1e-10;
                *t = next;
                if done {
                    break;
                }
            }
        }
        out
    }
}

/// A(ω) interpolated linearly in ω: between A_0 at ω = 0 and the table's first frequency, on the
/// table, and A_inf above its last frequency.
pub fn added_mass_at(r: &Radiation, w: f64) -> Matrix6<f64> {
    let n = r.omega.len();
    if n == 0 {
        return r.a_inf;
    }
    if w >= r.omega[n - 1] {
        return if w == r.omega[n - 1] {
            r.added_mass[n - 1]
        } else {
            r.a_inf
        };
    }
    if w <= r.omega[0] {
        let s = (w / r.omega[0]).max(0.0);
        return r.a_zero * (1.0 - s) + r.added_mass[0] * s;
    }
    let hi = r.omega.partition_point(|&x| x <= w);
    let s = (w - r.omega[hi - 1]) / (r.omega[hi] - r.omega[hi - 1]);
    r.added_mass[hi - 1] * (1.0 - s) + r.added_mass[hi] * s
}
