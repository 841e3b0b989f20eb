//! The platform linearised at rest: its rigid-body mass matrix, the restoring of hydrostatics,
//! gravity and buoyancy, and the undamped natural periods that follow with a mooring stiffness.
//! What `vfmoor check` prints, and what refuses a body that cannot float upright.

use super::model::PlatformModel;
use super::rigid_body::{skew, t_gb};
use nalgebra::{Matrix3, Matrix6, Vector6};

/// Undamped natural periods of the linearised body.
#[derive(Clone, Debug, PartialEq)]
pub struct NaturalPeriods {
    /// Of the coupled modes (eigenvalues of M^-1 K), longest first [s]; a mode with no positive
    /// stiffness is infinite.
    pub coupled: Vec<f64>,
    /// Per DOF alone, 2 pi sqrt(M_ii / K_ii) [s] (infinite where K_ii <= 0).
    pub uncoupled: [f64; 6],
}

impl PlatformModel {
    /// The rigid-body mass matrix about O_t at rest, rows [force; moment], columns [a; w_dot]:
    /// [[m I, -m [r_c]x], [m [r_c]x, J_O]].
    pub fn rigid_mass(&self) -> Matrix6<f64> {
        let m = self.mass.mass;
        let rc = skew(&self.mass.cm);
        let mut ms = Matrix6::zeros();
        ms.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * m));
        ms.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-rc * m));
        ms.fixed_view_mut::<3, 3>(3, 0).copy_from(&(rc * m));
        ms.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.mass.inertia);
        ms
    }

    /// The restoring matrix at rest without the mooring, in the global frame (the frame of the
    /// DOFs and of WAMIT's C): C_hs and the additional stiffness, plus -dF/dtheta of gravity at
    /// the centre of mass and the constant buoyancy, by central differences of 1e-6 rad (their
    /// loads are exact functions of the angles). The loads are the body-frame ones rotated back,
    /// so a net vertical load at rest adds no surge-pitch term, and the weight's moment gives
    /// WAMIT's C46 = m g x_g, C56 = m g y_g under yaw.
    pub fn restoring_at_rest(&self) -> Matrix6<f64> {
        let mut k = self.c_hs + self.k_extra;
        let h = 1e-6;
        for j in 3..6 {
            let load = |s: f64| {
                let mut a = [0.0; 3];
                a[j - 3] = s * h;
                let t = t_gb(a[0], a[1], a[2]);
                let b = self.gravity_load(&t) + self.buoyancy_load(&t);
                let (f, m) = (
                    t.transpose() * b.fixed_rows::<3>(0),
                    t.transpose() * b.fixed_rows::<3>(3),
                );
                Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
            };
            let d = (load(1.0) - load(-1.0)) / (2.0 * h);
            for i in 0..6 {
                k[(i, j)] -= d[i];
            }
        }
        k
    }
}

/// The natural periods of mass `m` (rigid plus added) on restoring `k`.
pub fn natural_periods(m: &Matrix6<f64>, k: &Matrix6<f64>) -> NaturalPeriods {
    let period = |w2: f64| {
        if w2 > 0.0 {
            2.0 * std::f64::consts::PI / w2.sqrt()
        } else {
            f64::INFINITY
        }
    };
    let uncoupled = std::array::from_fn(|i| period(k[(i, i)] / m[(i, i)]));
    let mut coupled: Vec<f64> = match m.try_inverse() {
        Some(mi) => (mi * k).complex_eigenvalues().iter().map(|e| period(e.re)).collect(),
        None => vec![f64::INFINITY; 6],
    };
    coupled.sort_by(|a, b| b.total_cmp(a));
    NaturalPeriods { coupled, uncoupled }
}

/// The first of heave, roll and pitch whose restoring term is not positive: its name and value.
pub fn non_positive_restoring(k: &Matrix6<f64>) -> Option<(&'static str, f64)> {
    [(2, "K33 (heave)"), (3, "K44 (roll)"), (4, "K55 (pitch)")]
        .into_iter()
        .find(|&(i, _)| k[(i, i)].is_nan() || k[(i, i)] <= 0.0)
        .map(|(i, name)| (name, k[(i, i)]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn periods_of_a_diagonal_system_are_the_closed_form() {
        // 2 pi sqrt(m / k) for each uncoupled DOF: m = 4, k = 1 gives 4 pi.
        let m = Matrix6::from_diagonal_element(4.0);
        let mut k = Matrix6::from_diagonal_element(1.0);
        k[(5, 5)] = 0.0;
        let p = natural_periods(&m, &k);
        let four_pi = 4.0 * std::f64::consts::PI;
        println!("coupled {:?}, uncoupled {:?}", p.coupled, p.uncoupled);
        assert!(p.coupled[0].is_infinite() && p.uncoupled[5].is_infinite());
        for t in p.coupled[1..].iter().chain(&p.uncoupled[..5]) {
            // Round-off of the eigenvalue solver: measured 0; 1e-12 relative.
            assert!((t - four_pi).abs() < 1e-12 * four_pi, "{t}");
        }
    }
}
